#pragma once
// The legend's pictures (scene/overlay/plot_overlay.cpp draws the legend): its colour ramps' colours,
// its sample glyphs (a small renderer of their own: each glyph's impostor composited with its palette
// through the shared formulas of slicing/shading), the texture features' pattern patches and rings.
#include <cstdint>
#include <optional>
#include <vector>

#include "vol/scene/frame/glyph_resources.h"
#include "vol/scene/overlay/guides.h"
#include "vol/scene/scene.h"

namespace vol::legend {

/// The colour a part shows at value t of a colour feature: its partner at the type's default, or at 0
/// when a dimension drives the partner too (each ramp shows its own feature alone).
Rgb rampColour(const PlotGuides& g, const GlyphType& type, const ColourSettings& cs, Feature f, float t);

/// The second colour of a pair (colour2, sand_colour2, ...) whose first a dimension drives too: that
/// first feature, for a legend that shows the two mixed as the picture does; nullopt otherwise.
std::optional<Feature> drivenFirstColour(const PlotGuides& g, Feature f);
/// The colour a part shows with the second feature f at t and its first at `firstT` (both driven).
Rgb mixedColour(const GlyphType& type, const ColourSettings& cs, Feature f, float t, float firstT);

/// The sample of feature f at t, box x box premultiplied texels: a glyph, or for the texture features a
/// patch of the pattern; made once per scene look (the guides' sample cache).
const std::vector<std::uint32_t>& cachedSample(const PlotGuides& g, const Scene& scene, GlyphResources& res, Feature f, float t, int box);

/// An antialiased ring of radius r (pixels) around its image's centre, 1.5 px wide; side: the image's.
std::vector<std::uint32_t> ring(float r, const Rgba& colour, int& side);

}  // namespace vol::legend
