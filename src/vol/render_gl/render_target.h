#pragma once
// An offscreen framebuffer to draw into and read back (DESIGN 6). Needs a current OpenGL context.
#include <cstdint>

#include <glm/vec4.hpp>
#include <vector>

#include "vol/base/image.h"

namespace vol::gl {

enum class TargetFormat : std::uint8_t {
    Float32,  // RGBA32F: blending in float like the CPU renderer (the reference in tests)
    Unorm8,   // RGBA8: what a window's framebuffer holds; faster on llvmpipe
};

/// Where a frame is drawn: a framebuffer object (0 = the window's) and its size in pixels.
struct Viewport {
    unsigned framebuffer = 0;
    int width = 0, height = 0;
};

class RenderTarget {
public:
    RenderTarget(int width, int height, TargetFormat format = TargetFormat::Float32);
    ~RenderTarget();
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }
    TargetFormat format() const { return format_; }
    Viewport viewport() const { return {framebuffer_, width_, height_}; }
    /// The colour texture (GL_TEXTURE_2D, row 0 at the bottom), e.g. to show the frame in a GUI.
    unsigned texture() const { return colour_; }
    /// Reads the frame back, rows top to bottom (RgbaImage's order), quantized as the CPU renderer does
    /// (clamp, then round v * 255 + 0.5). opaque: alpha set to 1 (the colour over black);
    /// otherwise premultiplied alpha, for compositing.
    RgbaImage read(bool opaque = true) const;
    /// Reads the frame back as premultiplied float RGBA, rows top to bottom (as CpuTarget holds it).
    void readFloat(std::vector<glm::vec4>& out) const;

private:
    int width_, height_;
    TargetFormat format_;
    unsigned framebuffer_ = 0, colour_ = 0;
};

/// Reads a region of the currently bound read framebuffer as 8-bit RGBA, rows top to bottom.
RgbaImage readFramebuffer(unsigned framebuffer, int width, int height, bool opaque = true);

}  // namespace vol::gl
