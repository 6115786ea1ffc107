#pragma once
// Per-glyph palettes: material label -> colour and opacity, from the glyph's appearance features.
#include <array>
#include <cstdint>

#include "vol/glyphs/feature.h"

namespace vol {

struct Rgb {
    float r = 0, g = 0, b = 0;
    bool operator==(const Rgb&) const = default;
};

struct Rgba {
    float r = 0, g = 0, b = 0, a = 0;  // straight (not premultiplied) alpha, all in [0,1]
    bool operator==(const Rgba&) const = default;
};

inline constexpr int kMaxMaterials = 7;             // labels 1..7; 0 is empty
using Palette = std::array<Rgba, kMaxMaterials + 1>;  // index = label; [0] is fully transparent

enum class ColourMode : std::uint8_t {
    Hues,     // each colour feature is a hue whose intensity is the value; a part shows the additive
              // mix of its two hues over a dim grey base, clipped (DESIGN 2)
    Viridis,  // the part's first colour value through the viridis map (its floor lifted so the low end
              // stays visible on black), lightened by the second
};

struct ColourSettings {
    ColourMode mode = ColourMode::Hues;
    int quantizeSteps = 0;       // 0: off; 2..6: colour values snap to this many levels (seed 2.2.1)
    float glassOpacity = 0.15f;  // hourglass glass wall, times the glyph opacity; 0 hides it
    std::array<Rgb, kFeatureCount> hues = defaultHues();
    /// Per colour feature driven by a nominal dimension: its number of categories (0: not nominal). Such a
    /// feature picks a colour of the categorical palette by category, in either mode (DESIGN 11).
    std::array<std::uint16_t, kFeatureCount> categories{};
    bool operator==(const ColourSettings&) const = default;

    static std::array<Rgb, kFeatureCount> defaultHues();
};

inline constexpr float kBaseGrey = 0.2f;

/// Opacity of a glyph from its transparency feature value: 1 - 0.85 v.
constexpr float opacityFromTransparency(float v) { return 1.0f - 0.85f * v; }

/// Colour of one part from its two colour features (values in [0,1]).
Rgb partColour(Feature first, Feature second, const FeatureValues& values, const ColourSettings& settings);

/// A palette faded for glyphs outside a highlight: colours towards a dim grey, a quarter of the opacity.
Palette dimmed(const Palette& palette);

/// The viridis colour map at t in [0,1].
Rgb viridis(float t);
/// The viridis map as colour features use it: t in [0,1] over viridis [kViridisFloor, 1], so the low end
/// stays visible on black.
inline constexpr float kViridisFloor = 0.18f;
Rgb liftedViridis(float t);
/// Colour of category `code` of a nominal dimension (Tableau 10, then lighter rounds of it).
Rgb categoricalColour(int code);
inline constexpr int kCategoricalColours = 10;  // distinct colours before the lighter rounds

}  // namespace vol
