#pragma once
// The OpenGL 4.3 core backend of the frame list (DESIGN 6, 10): draws a FrameList the way the CPU
// backend does (render_cpu/cpu_renderer.h), with the same formulas (slicing/shading/shading_formulas.inc,
// compiled as GLSL). The core makes every slice, impostor and proxy plane; this layer uploads and
// draws them:
// - stack items: each distinct SliceStack is uploaded once as layers of a 2D texture array of
//   (material, intensity, coverage) texels (one array per texture size), its footprints as
//   triangles; every frame, each item's triangles are written in world space into one vertex stream
//   and drawn with one glDrawElements per run of items sharing an array;
// - volume items: the template volume is uploaded as d layers (label, normal code) and sampled by the
//   fragment shader on the core's view-aligned proxy polygons (hardware slicing, seed 10.2.2);
// - impostor items: one record each (no vertices: the vertex shader makes the square), their texels
//   in one RGBA32UI array;
// items are drawn in the frame's order, premultiplied "over"; the glyph's palette, opacity and
// shading are applied in the fragment shader.
// A Renderer needs a current OpenGL 4.3 core context (gl::EglContext, or a window's) and must be used
// and destroyed on that context's thread.
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <span>
#include <string>

#include "vol/base/image.h"
#include "vol/render_gl/render_target.h"
#include "vol/scene/camera/camera.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/scene/frame/glyph_resources.h"
#include "vol/scene/scene.h"

namespace vol::gl {

// ---- options ----

struct GlDrawOptions {
    bool clear = true;                    // clear the viewport to black first
    bool opaque = false;                  // clear to alpha 1 (a window's view); false keeps premultiplied alpha
};

/// Building the frame list and drawing it, in one call: the frame list's own options (FrameOptions;
/// volumeSlicing: every sliced glyph sampled from its template volume in the shader, DESIGN 5, seed
/// 10.2.2) and how it is drawn.
struct GlRenderOptions {
    FrameOptions frame;
    bool clear = true;
    bool opaque = false;
};

// ---- statistics ----

struct FrameStats {
    std::size_t glyphs = 0;         // glyphs drawn (an interleaved one is several items)
    std::size_t drawCalls = 0;      // draws issued (one per run of items sharing a program and array)
    std::size_t uploads = 0;        // stacks, volumes and impostors uploaded this frame
    std::size_t residentStacks = 0; // stacks held as textures
    std::size_t textureBytes = 0;   // bytes of textures held
    double prepareSeconds = 0;      // building the frame list (slicing on the CPU included)
    double uploadSeconds = 0;       // palettes, new textures and the frame's buffers
    double drawSeconds = 0;         // issuing the draws (the GPU may still be working)
};

// ---- the renderer ----

class Renderer {
public:
    /// Compiles the shaders. @throws std::runtime_error when a shader fails (with its log).
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Draws a frame list into the viewport (the backend contract). Blending is premultiplied "over".
    void draw(const FrameList& frame, const Viewport& target, const GlDrawOptions& options = {});
    /// Builds the scene's frame list for the viewport's size and draws it.
    void draw(const Scene& scene, const Camera& camera, GlyphResources& resources, const Viewport& target,
              const GlRenderOptions& options = {});
    void draw(const Scene& scene, const Camera& camera, GlyphResources& resources, RenderTarget& target,
              const GlRenderOptions& options = {}) {
        draw(scene, camera, resources, target.viewport(), options);
    }

    const FrameStats& lastFrame() const { return stats_; }
    /// The frame list the last scene draw built.
    const FrameList& lastFrameList() const { return frame_; }
    /// Most bytes of textures kept resident between frames; above it, all are dropped and the next
    /// frame uploads what it draws (a single frame may exceed it).
    void setTextureBudget(std::size_t bytes) { budget_ = bytes; }
    /// Frees every texture (they are uploaded again when next drawn).
    void releaseTextures();
    /// A frame with more bytes of vertices and records than this uses one set of buffers instead of a
    /// ring of three (and frees the others), waiting for the frame before it. Default 64 MiB.
    void setLargeFrameBytes(std::size_t bytes);

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
    FrameStats stats_;
    FrameList frame_;
    std::size_t budget_ = std::size_t{1} << 30;
};

/// One frame into an offscreen RGBA32F target, read back as the CPU renderer's image
/// (opaque over black unless `opaque` is false). Needs a current context.
RgbaImage renderGl(Renderer& renderer, const Scene& scene, const Camera& camera, GlyphResources& resources, int width,
                   int height, const GlRenderOptions& options = {}, bool opaque = true);
/// A frame list into an offscreen RGBA32F target of its size, read back.
RgbaImage renderGl(Renderer& renderer, const FrameList& frame, bool opaque = true);

/// The world -> clip matrix of a camera for an image of this size: the same mapping as Camera::project,
/// with clip z = 0 (no depth buffer: items are sorted).
glm::mat4 viewProjection(const Camera& camera, int width, int height);

/// GL_RENDERER of the current context.
std::string currentRenderer();

}  // namespace vol::gl
