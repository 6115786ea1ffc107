#pragma once
// The CPU reference renderer in one call (DESIGN 6): builds the frame list of a scene
// (scene/frame/frame_list.h) and draws it with the CPU backend (render_cpu/cpu_renderer.h) into an 8-bit
// image: a white grid on the xy, xz and yz planes and labelled axes on black, glyphs composited back
// to front with premultiplied "over".
#include <cstdint>

#include "vol/base/image.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/scene/camera/camera.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/scene/frame/glyph_resources.h"
#include "vol/scene/scene.h"

namespace vol {

struct CpuRenderOptions {
    FrameOptions frame;                     // what the frame list holds (mode, shared slices, grid, subset, progress, ...)
    bool opaqueBackground = true;           // black behind everything; false keeps premultiplied alpha for compositing
    CpuDrawOptions draw;                    // how the backend draws (cpu_renderer.h)
};

/// Renders the scene into a width x height RGBA image (8 bits; premultiplied when not opaque).
RgbaImage renderCpu(const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height,
                    const CpuRenderOptions& options = {});

}  // namespace vol
