#pragma once
// The CPU reference renderer (DESIGN 6): glyphs sorted back to front, each slice polygon rasterized
// with its texture and the glyph's palette, composited with premultiplied "over"; a white grid on the
// xy, xz and yz planes and labelled axes on black. Deterministic, headless, parallel over image bands.
#include <cstdint>
#include <span>

#include "vol/base/image.h"
#include "vol/scene/camera.h"
#include "vol/scene/glyph_resources.h"
#include "vol/scene/scene.h"

namespace vol {

struct CpuRenderOptions {
    RenderMode mode = RenderMode::HighDetail;
    bool shareSlices = true;                // slices per (template, pose, view), not per glyph
    bool grid = true;                       // grid, axes and labels (a sort-last rank other than the first leaves them out)
    bool opaqueBackground = true;           // black behind everything; false keeps premultiplied alpha for compositing
    std::span<const std::size_t> subset;    // glyph indices to draw; empty = all
    Progress progress;                      // slicing progress
};

/// Renders the scene into a width x height RGBA image (8 bits; premultiplied when not opaque).
RgbaImage renderCpu(const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height,
                    const CpuRenderOptions& options = {});

/// Draw order: glyph indices sorted back to front along the camera (farthest first).
std::vector<std::size_t> backToFront(const Scene& scene, const Camera& camera, std::span<const std::size_t> subset = {});

}  // namespace vol
