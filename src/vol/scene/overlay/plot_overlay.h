#pragma once
// The overlay of a data plot (DESIGN 11) for one camera and image: axis lines, tick marks and the grid
// at the ticks (world-space lines, under the glyphs), and as sprites over them the tick labels, axis
// titles, the legend (colour ramps, category swatches, sample glyphs) in a column on the right, the
// account of records under the plot, and rings around marked and highlighted glyphs. Built into the
// frame list by buildFrameList() when the scene has guides.
#include "vol/scene/camera/camera.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/scene/frame/glyph_resources.h"
#include "vol/scene/scene.h"

namespace vol {

/// Pixels the overlay keeps clear around the plot: the legend's column, the notes under it, room for
/// tick labels and titles.
struct OverlayMargins {
    int left = 0, right = 0, top = 0, bottom = 0;
};

/// Which of the overlay to build: all of it; the plot's part, seen from a camera (grid, axes, ticks,
/// marks round glyphs, labels); or the image's part (the legend's column and the notes under the plot),
/// drawn once over a stereo pair whose eyes show the plot (docs/viewer.md).
enum class OverlayPart : unsigned char { All, Plot, Legend };

/// The text size of an image's overlay, pixels: 6 + height / 80 (12 at 480 rows), 9..24.
int overlayTextPixels(int height);

/// The margins the overlay of this scene needs in a width x height image (Plot: none for the legend).
OverlayMargins overlayMargins(const Scene& scene, int width, int height, OverlayPart part = OverlayPart::All);

/// The columns glyphs are drawn in, [0, the value): the legend's column and the gap before it lie
/// beyond (the legend never covers a glyph); the width when the scene draws no legend, or when the
/// legend's column would take more than half the image (a thumbnail: the legend is drawn over it). Both backends
/// cut the glyphs there, and picking does not see beyond it.
int glyphAreaRight(const Scene& scene, int width, int height);

/// Writes the overlay into the frame (lines, sprites, layout), replacing what they held. Needs
/// frame.camera, width and height set. Plain labelled axes when the scene has no guides.
void buildOverlay(FrameList& frame, const Scene& scene, GlyphResources& resources, OverlayPart part = OverlayPart::All);

/// The camera with its target and zoom chosen so the plot's cube (x, y, z in [0,1], with a shelf where
/// missing positions lie), its tick labels and titles fill the image inside the legend's column and
/// the notes; the camera's azimuth, elevation, projection and field of view are kept, and its zoom
/// multiplies the framed one (1 = framed). Plot: framed as if the legend were elsewhere (a stereo eye).
Camera frameCamera(const Camera& camera, const Scene& scene, int width, int height, OverlayPart part = OverlayPart::All);

}  // namespace vol
