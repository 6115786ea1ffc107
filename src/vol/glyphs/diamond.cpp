#include "vol/glyphs/diamond.h"

#include "vol/glyphs/glyph_formulas.h"

#include <algorithm>
#include <cmath>

namespace vol {

namespace {
constexpr auto kFeatures = withAppearance(std::to_array<FeatureSpec>({
    {Feature::X, 0.5f},      {Feature::Y, 0.5f},       {Feature::Z, 0.5f},
    {Feature::Size, 0.5f},   {Feature::Pose, 0.0f},    {Feature::Heading, 0.0f}, {Feature::Spin, 0.0f}, {Feature::Shape, 0.5f},
    {Feature::Colour1, 0.5f}, {Feature::Colour2, 0.0f}}));
constexpr std::string_view kMaterials[] = {"body"};
}  // namespace

std::span<const FeatureSpec> DiamondGlyph::features() const { return kFeatures; }
std::span<const std::string_view> DiamondGlyph::materials() const { return kMaterials; }

std::uint8_t DiamondGlyph::profile(double rho2, double b, const ShapeParams& params) const {
    return profileField(1, rho2, b, params) <= 0.0 ? 1 : 0;
}

double DiamondGlyph::profileField(std::uint8_t, double rho2, double b, const ShapeParams& params) const {
    return formula::diamondField(rho2, b, params.shape);
}

Palette DiamondGlyph::palette(const FeatureValues& values, const ColourSettings& settings) const {
    const Rgb c = partColour(Feature::Colour1, Feature::Colour2, values, settings);
    Palette p{};
    p[1] = {c.r, c.g, c.b, opacityFromTransparency(values[index(Feature::Transparency)])};
    return p;
}

}  // namespace vol
