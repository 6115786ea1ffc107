#pragma once
// The glyph features (DESIGN 2) that dimensions can drive. Every value is normalized to [0,1].
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace vol {

enum class Feature : std::uint8_t {
    X, Y, Z,            // position in the unit cube of the scatter plot
    Size,               // scale: 0.5x .. 1.5x the preference "glyph size"
    Pose,               // tilt 0..90 degrees of the glyph's up axis (seed 2.2.1: pan, tilt, rotation)
    Heading,            // direction of the tilt: 0..360 degrees about the vertical
    Spin,               // turn about the glyph's own up axis, 0..90 degrees (the cross's symmetry; the texture turns with it)
    Shape,              // morph: 0 basic shape, 1 full morph
    SandHeight,         // hourglass sand level
    Colour1, Colour2,   // cross, diamond: two hues mixed on the whole glyph
    SandColour1, SandColour2, HeadColour1, HeadColour2, FootColour1, FootColour2,  // hourglass parts
    Transparency,       // opacity = 1 - 0.85 v
    Texture,            // granularity of a procedural brightness pattern, 0 = smooth
    TextureOrientation, // turn of the pattern about the glyph's depth axis: 0 across the up axis .. 1 along it (90 degrees)
    Specular,           // specular weight of the Lambert model
    Sound,              // pitch of the glyph's tone (vol/audio), spatialized at its position
    Vibration,          // a self-moving glyph (seed 2.2.1): it vibrates up and down at v * kVibrationHz (scene/motion.h); 0 = still
    Count
};

/// The texture a glyph shows when texture_orientation is mapped and texture is not (the types' own
/// default, 0, has no pattern to turn).
inline constexpr float kTextureForOrientation = 0.25f;

inline constexpr std::size_t kFeatureCount = static_cast<std::size_t>(Feature::Count);

constexpr std::size_t index(Feature f) { return static_cast<std::size_t>(f); }

/// Canonical name, e.g. "sand_height", "head_colour1".
std::string_view featureName(Feature f);
/// Parses a name: canonical, or with "color" for "colour" and '-' for '_', any case.
std::optional<Feature> parseFeature(std::string_view name);

/// A feature a glyph type accepts, with the constant it takes when no dimension drives it.
struct FeatureSpec {
    Feature feature;
    float defaultValue;  // in [0,1]
};

/// The feature values of one glyph, indexed by Feature. Features a type does not use are ignored.
using FeatureValues = std::array<float, kFeatureCount>;

/// The features every glyph type accepts after its own (its look and sound), with their defaults.
inline constexpr std::array<FeatureSpec, 6> kAppearanceFeatures = {{{Feature::Transparency, 0.0f},
                                                                   {Feature::Texture, 0.0f},
                                                                   {Feature::TextureOrientation, 0.0f},
                                                                   {Feature::Specular, 0.3f},
                                                                   {Feature::Sound, 0.0f},
                                                                   {Feature::Vibration, 0.0f}}};

/// A type's own features followed by kAppearanceFeatures.
template <std::size_t N>
constexpr std::array<FeatureSpec, N + kAppearanceFeatures.size()> withAppearance(const std::array<FeatureSpec, N>& own) {
    std::array<FeatureSpec, N + kAppearanceFeatures.size()> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = own[i];
    for (std::size_t i = 0; i < kAppearanceFeatures.size(); ++i) out[N + i] = kAppearanceFeatures[i];
    return out;
}

/// The features whose values a glyph's palette carries in its texel 0, by byte (slicing/shading/texel_layout.inc
/// decodes them: paletteSpecular reads byte 0, and so on); byte 3 is free.
inline constexpr std::array<Feature, 3> kPaletteParamFeatures = {Feature::Specular, Feature::Texture, Feature::TextureOrientation};

/// The palette texel 0 values of a glyph, by byte (kPaletteParamFeatures; 0 where no feature is).
constexpr std::array<float, 4> paletteParamValues(const FeatureValues& values) {
    std::array<float, 4> out{};
    for (std::size_t i = 0; i < kPaletteParamFeatures.size(); ++i) out[i] = values[index(kPaletteParamFeatures[i])];
    return out;
}

}  // namespace vol
