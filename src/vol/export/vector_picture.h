#pragma once
// SVG and PDF pictures through Cairo (DESIGN 14): the glyph layer as an embedded image, the frame's
// overlay over it as vectors: lines as strokes, text as text in the overlay's font (DejaVu Sans), so
// that a search finds the axis titles, tick labels and legend. The layers are stacked as the raster
// renderers blend them: black, the lines under the glyphs, the glyph layer (premultiplied, its alpha
// kept: FrameBackend::renderLayer), the sprites, the lines over everything.
//
// Cairo 1.16's SVG surface writes text as glyph outlines (paths), which no search finds: the SVG's
// text is written as <text> elements instead, over the rest (sprites that are text never lie under
// another sprite). The PDF's text is Cairo's, the font embedded with its character map.
#include <filesystem>

#include "vol/base/image.h"
#include "vol/export/picture_format.h"
#include "vol/export/vector_overlay.h"

namespace vol {

/// Writes the picture atomically (temporary name, then rename). `layer` has the overlay's size.
/// @throws InputError (the path), WriteError (the disk), std::runtime_error (Cairo failed).
void writeVectorPicture(const std::filesystem::path& path, PictureFormat format, const RgbaImage& layer, const VectorOverlay& overlay);

}  // namespace vol
