#pragma once
// The OpenGL backend's sprites (scene/overlay/sprites.h): every sprite of a frame in one draw, six vertices
// each made by the vertex shader from a record (no vertex buffer, no instancing), the fragment shader
// reading the sprite's texel at its whole-pixel position, so the pixels are the CPU backend's.
#include <epoxy/gl.h>

#include <cstdint>

#include "vol/scene/overlay/sprites.h"

namespace vol::gl::detail {

class SpriteDrawer {
public:
    SpriteDrawer();  // compiles the program; @throws std::runtime_error with the shader log
    ~SpriteDrawer();
    SpriteDrawer(const SpriteDrawer&) = delete;
    SpriteDrawer& operator=(const SpriteDrawer&) = delete;

    /// Draws the layer over what the bound framebuffer holds (premultiplied "over" must be set),
    /// uploading it first when it changed.
    void draw(const SpriteLayer& layer, int width, int height);

private:
    GLuint program_ = 0, vao_ = 0, records_ = 0, texels_ = 0;
    GLint viewport_ = -1;
    std::uint64_t hash_ = 0;
    std::size_t count_ = 0;
};

}  // namespace vol::gl::detail
