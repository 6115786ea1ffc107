#pragma once
// The close-up (DESIGN 8, `bench --path closeup`): one glyph of a type with its default features and
// the viewer's default preferences, filling about 300 px of a 500x500 view (0.6 of the view's smaller
// side), against a reference sampled finely from the formula, and its frame times while the camera turns.
//
// The references (three views 20 degrees apart, each compared over the pixels lit in either picture):
//   closeup_levels, closeup_over24_pct  against the glyph sampled from its formula by planes 0.25 px
//       apart (1200 samples across a 300 px glyph; the near level's planes are 1 px apart), normals
//       from the formula's field: the mean largest channel difference (0..255) and the share of pixels
//       more than 24 levels apart, percent
//   closeup_voxel_levels, closeup_voxel_over24_pct  the same against the template voxelized from the
//       formula at 512^3 (1.7 voxels a pixel; a smaller view, the power of two from 64 that gives it)
//       and sliced 0.5 px apart, normals from the voxels
//   closeup_pixels      the larger side of the glyph's lit box, pixels
//   hd_ms_p50/p95/max   HD frames (build and draw) with the camera turning 2 degrees a frame
// With Options::stopPictures NAME: NAME_000.png the first view, NAME_001.png and NAME_002.png its references.
#include "vol/backend/backend.h"
#include "vol/glyphs/glyph_type.h"
#include "vol/scene/scene.h"

namespace vol::bench {

struct Figures;
struct Options;

/// One glyph of `type` at the centre of the plot with every feature at its default.
Scene closeupScene(const GlyphType& type);
/// The largest channel difference over pixels lit in either picture: its mean and the share above 24.
struct PictureDifference {
    std::size_t lit = 0;
    double mean = 0, overPercent = 0;
};
PictureDifference litDifference(const RgbaImage& a, const RgbaImage& b);
/// The larger side of the box of lit pixels (0: none).
int litExtent(const RgbaImage& image);

/// Fills f's close-up figures, drawing with `drawer` (the reference on the CPU renderer).
void measureCloseup(Figures& f, FrameBackend& drawer, const Options& o);

}  // namespace vol::bench
