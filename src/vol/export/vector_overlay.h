#pragma once
// A frame's overlay for the vector pictures (SVG, PDF; DESIGN 11, 14): the same lines and sprites the
// raster renderers draw (scene/frame/frame_list.h), the lines projected to the picture, so that the
// axes, ticks, titles and legend come from the one layout: a vector writer draws the lines as strokes,
// text sprites as text (the string, size and colour they were rasterized from), rectangles as
// rectangles and the remaining sprites (colour ramps, sample glyphs, marks) as images.
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "vol/scene/frame/frame_list.h"

namespace vol {

/// A line on the picture, pixels (row 0 at the top; a pixel's square is [x, x+1) x [y, y+1)).
struct VectorLine {
    glm::vec2 a{0}, b{0};
    glm::vec4 premultiplied{0};  // RGBA, as the renderers blend it
};

struct VectorOverlay {
    int width = 0, height = 0;
    std::vector<VectorLine> under, over;  // under the glyphs (grid, axes, ticks), over everything (a selection box)
    SpriteLayer sprites;                  // over the glyphs, in drawing order
};

/// Takes the overlay out of a frame list: its lines (projected through the frame's camera; a line
/// reaching behind a perspective eye is left out, as the renderers leave it) and its sprites. The frame
/// keeps its glyphs only, so that a backend then draws the glyph layer the overlay goes over.
VectorOverlay takeOverlay(FrameList& frame);

}  // namespace vol
