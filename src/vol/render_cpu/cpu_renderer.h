#pragma once
// The CPU backend of the frame list (DESIGN 6, 10): the reference renderer. It composites a
// FrameList's items back to front into a premultiplied RGBA float target: slice stacks polygon by
// polygon, volume draws sampled plane by plane per pixel (front to back, the same sum; interleaved ones
// merged ray by ray), impostors
// splatted texel by texel; the lines first. Deterministic and headless; parallel over bands of rows
// (oneTBB), each band drawing its items in order.
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <vector>

#include "vol/base/image.h"
#include "vol/scene/frame/frame_list.h"

namespace vol {

/// Where the CPU renderer draws: premultiplied RGBA in float, row 0 at the top.
struct CpuTarget {
    int width = 0, height = 0;
    std::vector<glm::vec4> pixels;

    CpuTarget() = default;
    CpuTarget(int w, int h) { resize(w, h); }
    void resize(int w, int h) {
        width = w, height = h;
        pixels.assign(static_cast<std::size_t>(w) * h, glm::vec4(0.0f));
    }
    void clear() { std::fill(pixels.begin(), pixels.end(), glm::vec4(0.0f)); }
    /// 8 bits per channel, clamped and rounded (v * 255 + 0.5). opaque: alpha 1 (the colour over black);
    /// otherwise premultiplied alpha, for compositing.
    RgbaImage image(bool opaque = true) const;
    /// The same into an existing image (resized), without allocating when its size matches.
    void image(RgbaImage& out, bool opaque = true) const;
    /// Opaque over a background colour (scene/overlay/backdrop.h; black: image()).
    RgbaImage imageOver(const glm::vec3& background) const;
};

/// Draws the frame over what the target holds (premultiplied "over"). The target must have the
/// frame's size.
void draw(const FrameList& frame, CpuTarget& target);
/// Blends a frame's sprites (labels, legend, marks) over an 8-bit picture (straight colour over black,
/// or premultiplied): "over", as draw() blends them over its target, rounded to 8 bits.
void drawSprites(const SpriteLayer& layer, RgbaImage& image);
/// Blends lines (world space, seen by `camera` at the picture's size) over an 8-bit picture as draw()
/// blends a frame's lines over its target, rounded to 8 bits (the viewer's selection box over an
/// enlarged navigation view).
void drawLines(std::span<const LineSegment> lines, const Camera& camera, RgbaImage& image);
/// How the CPU backend draws (the defaults are what every caller wants; the others are references
/// that tests check the defaults against).
struct CpuDrawOptions {
    // Interleaved volume items (intersecting near glyphs, one item per plane) that follow one another in
    // a band's order drawn together, ray by ray: each glyph stepping over its empty bricks and voxels,
    // each pixel stopping once opaque. The same order as one by one (false), a fraction of the time.
    bool volumeRuns = true;
};
/// The same, and the picture in 8 bits as target.image(image, opaque) would then give it, each band of
/// rows converted as soon as it is drawn (while it is in cache) instead of in a pass of its own.
void draw(const FrameList& frame, CpuTarget& target, RgbaImage& image, bool opaque = true, const CpuDrawOptions& options = {});

}  // namespace vol
