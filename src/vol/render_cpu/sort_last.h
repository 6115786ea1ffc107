#pragma once
// Sort-last rendering with the CPU backend (DESIGN 12): the scene's glyphs split among K parts by a
// k-d split (scene/frame/kd_split.h); each part is drawn into premultiplied RGBA, clipped to its box; the
// parts' pictures, composited front to back in the split's visibility order, are the picture of the
// whole; the overlay (labels, legend) is drawn over the composite. The compositing itself is the
// caller's: IceT across MPI ranks (dist/), or compositeUnder() here in one process (tests).
#include <span>

#include "vol/render_cpu/cpu_renderer.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/scene/frame/kd_split.h"

namespace vol {

/// The split of a scene's glyphs (their drawn centres and bounding spheres, from the glyph table).
KdSplit splitScene(const Scene& scene, GlyphResources& resources, int parts);

struct PartOptions {
    RenderMode mode = RenderMode::HighDetail;
    bool grid = true;           // the grid and axis lines: drawn by the part furthest back (under everything)
    bool volumeSlicing = false;
    Progress progress;
};

/// The frame list of part `part` of the split: its glyphs, cut to its box, and the grid lines when it
/// is the back-most part for this camera; no labels or legend (drawOverlay draws them over the
/// composite). Any backend draws it into premultiplied RGBA over transparent black.
void buildPartFrame(FrameList& frame, const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height,
                    const KdSplit& split, int part, const PartOptions& options);

/// buildPartFrame drawn by the CPU backend into `target` (cleared, resized). @returns its frame counts.
FrameCounts drawPart(const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height, const KdSplit& split,
                     int part, const PartOptions& options, CpuTarget& target);

/// Draws the overlay (labels, ticks, legend: what is drawn over the glyphs) over a composite.
void drawOverlay(const Scene& scene, const Camera& camera, GlyphResources& resources, CpuTarget& target);

/// Composites `behind` under `acc` (premultiplied "over" with the operands swapped: the parts front to back).
void compositeUnder(CpuTarget& acc, const CpuTarget& behind);

}  // namespace vol
