#pragma once
// Overlap done right (DESIGN 10), one phase of the frame list (scene/frame/frame_list.h): sliced glyphs whose
// bounding spheres overlap on screen and in depth are composited slice by slice, all their slices in
// depth order, so that intersecting translucent glyphs look as one volume would.
#include <cstddef>

#include "vol/scene/frame/frame_list.h"

namespace vol {

/// Interleaves the intersecting sliced items of a built frame list; a crowd needing more than
/// `maxPairs` neighbour tests, or more than `maxGlyphs` sliced glyphs, keeps glyph-by-glyph order
/// (FrameCounts::interleaveSkipped).
void interleaveOverlaps(FrameList& f, const GlyphTable& t, const Camera& cam, std::size_t maxPairs, std::size_t maxGlyphs);

}  // namespace vol
