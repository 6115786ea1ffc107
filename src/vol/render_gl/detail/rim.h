#pragma once
// The OpenGL backend's glyph rim (scene/overlay/backdrop.h): the frame's glyphs are drawn into a float layer
// of their own, then one full-screen pass puts them, over their rim (shading::rimCoverage, the CPU
// backend's formula), over what the target holds.
#include <epoxy/gl.h>
#include <glm/vec3.hpp>

#include "vol/render_gl/render_target.h"

namespace vol::gl::detail {

class RimPass {
public:
    RimPass();  // compiles the program; @throws std::runtime_error with the shader log
    ~RimPass();
    RimPass(const RimPass&) = delete;
    RimPass& operator=(const RimPass&) = delete;

    /// The glyph layer at this size (made or remade as needed), cleared to transparent and bound.
    Viewport layer(int width, int height);
    /// Composites the layer, over its rim in `rimColour`, over the target's framebuffer ("over" must be set).
    void compose(const Viewport& target, const glm::vec3& rimColour);

private:
    GLuint program_ = 0, vao_ = 0, framebuffer_ = 0, texture_ = 0;
    GLint rimColour_ = -1;
    int width_ = 0, height_ = 0;
};

}  // namespace vol::gl::detail
