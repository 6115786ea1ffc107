#pragma once
// The OpenGL 4.3 core renderer (DESIGN 6): draws the same vol::Scene as the CPU reference renderer
// (render_cpu/software_renderer.h), the same way. The core makes the slices; this layer only uploads
// and draws them:
// - HD: each distinct view-aligned SliceStack (GlyphResources::prepare) is uploaded once as layers of
//   a 2D texture array of (material, intensity, coverage) texels (one array per texture size, shared
//   by the stacks), its polygons as triangles in a shared vertex buffer;
// - navigation: the same with the three axis stacks per template;
// - per glyph, palette, opacity and shading are applied in the fragment shader with the CPU
//   renderer's formulas; glyphs are drawn back to front (vol::backToFront), premultiplied "over",
//   all of them with one glMultiDrawArraysIndirect per texture array (instances keep the order);
// - HD with hardware slicing: the template volumes are uploaded instead (d layers of a texture array,
//   label and normal code) and sampled by the fragment shader on the core's view-aligned polygons.
// A Renderer needs a current OpenGL 4.3 core context (gl::EglContext, or a window's) and must be
// used and destroyed on that context's thread.
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <span>
#include <string>

#include "vol/base/image.h"
#include "vol/render_gl/render_target.h"
#include "vol/scene/camera.h"
#include "vol/scene/glyph_resources.h"
#include "vol/scene/scene.h"

namespace vol::gl {

// ---- options ----

/// A coloured line drawn over the glyphs (a highlight box, a pick marker).
struct OverlayLine {
    glm::vec3 a{0}, b{0};   // world space
    glm::vec4 colour{1};    // straight alpha
};

struct GlRenderOptions {
    RenderMode mode = RenderMode::HighDetail;
    bool shareSlices = true;              // slices per (template, pose, view), not per glyph
    bool hardwareSlicing = false;         // HD: sample the template volumes in the shader on view-aligned proxy
                                          // polygons (DESIGN 5, seed 10.2.2) instead of uploading CPU slices
    bool grid = true;                     // grid, axes and labels, under the glyphs (as the CPU renderer)
    bool clear = true;                    // clear the viewport to black first
    bool opaque = false;                  // clear to alpha 1 (a window's view); false keeps premultiplied alpha
    std::span<const std::size_t> subset;  // glyph indices to draw; empty = all
    std::span<const OverlayLine> overlay; // drawn last, over everything
    Progress progress;                    // slicing progress
};

// ---- statistics ----

struct FrameStats {
    std::size_t glyphs = 0;         // glyphs drawn
    std::size_t drawCalls = 0;      // multi-draws issued (one per texture pool used)
    std::size_t uploads = 0;        // stacks uploaded this frame
    std::size_t residentStacks = 0; // stacks held as textures
    std::size_t textureBytes = 0;   // bytes of those textures
    double prepareSeconds = 0;      // GlyphResources::prepare (slicing on the CPU)
    double uploadSeconds = 0;       // glyph data and new stacks to the GPU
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

    /// Draws the scene into the viewport. Blending is premultiplied "over" on what is there.
    void draw(const Scene& scene, const Camera& camera, GlyphResources& resources, const Viewport& target,
              const GlRenderOptions& options = {});
    void draw(const Scene& scene, const Camera& camera, GlyphResources& resources, RenderTarget& target,
              const GlRenderOptions& options = {}) {
        draw(scene, camera, resources, target.viewport(), options);
    }

    const FrameStats& lastFrame() const { return stats_; }
    /// Most bytes of slice textures kept resident between frames; above it, all are dropped and the next
    /// frame uploads what it draws (a single frame may exceed it).
    void setTextureBudget(std::size_t bytes) { budget_ = bytes; }
    /// Frees every slice texture (they are uploaded again when next drawn).
    void releaseTextures();
    /// Frames are written into a ring of three vertex buffers, so that writing one does not wait for the
    /// frames still drawing from the others; a frame with more vertex bytes than this uses one buffer
    /// instead (and frees the others), waiting for the frame before it. Default 64 MiB.
    void setLargeFrameBytes(std::size_t bytes);

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
    FrameStats stats_;
    std::size_t budget_ = std::size_t{1} << 30;
};

/// One frame into an offscreen RGBA32F target, read back as the CPU renderer's image
/// (opaque over black unless `opaque` is false). Needs a current context.
RgbaImage renderGl(Renderer& renderer, const Scene& scene, const Camera& camera, GlyphResources& resources, int width,
                   int height, const GlRenderOptions& options = {}, bool opaque = true);

/// The world -> clip matrix of a camera for an image of this size: the same mapping as Camera::project,
/// with clip z = 0 (no depth buffer: glyphs are sorted).
glm::mat4 viewProjection(const Camera& camera, int width, int height);

/// GL_RENDERER of the current context.
std::string currentRenderer();

}  // namespace vol::gl
