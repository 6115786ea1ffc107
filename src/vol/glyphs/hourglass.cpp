#include "vol/glyphs/hourglass.h"

#include "vol/glyphs/glyph_formulas.h"

#include <algorithm>
#include <cmath>

namespace vol {

namespace {
constexpr auto kFeatures = withAppearance(std::to_array<FeatureSpec>({
    {Feature::X, 0.5f},           {Feature::Y, 0.5f},           {Feature::Z, 0.5f},
    {Feature::Size, 0.5f},        {Feature::Pose, 0.0f},        {Feature::Heading, 0.0f},     {Feature::Spin, 0.0f},
    {Feature::Shape, 0.5f},
    {Feature::SandHeight, 0.5f},  {Feature::SandColour1, 0.5f}, {Feature::SandColour2, 0.0f},
    {Feature::HeadColour1, 0.5f}, {Feature::HeadColour2, 0.0f}, {Feature::FootColour1, 0.5f},
    {Feature::FootColour2, 0.0f}}));
constexpr std::string_view kMaterials[] = {"glass", "sand", "head", "foot"};
}  // namespace

std::span<const FeatureSpec> HourglassGlyph::features() const { return kFeatures; }
std::span<const std::string_view> HourglassGlyph::materials() const { return kMaterials; }

std::uint8_t HourglassGlyph::profile(double rho2, double b, const ShapeParams& params) const {
    return static_cast<std::uint8_t>(formula::hourglassMaterial(rho2, b, params.shape, params.sand));
}

double HourglassGlyph::profileField(std::uint8_t material, double rho2, double b, const ShapeParams& params) const {
    return formula::hourglassRegionField(material, rho2, b, params.shape, params.sand);
}

Palette HourglassGlyph::palette(const FeatureValues& values, const ColourSettings& settings) const {
    const float alpha = opacityFromTransparency(values[index(Feature::Transparency)]);
    const Rgb sand = partColour(Feature::SandColour1, Feature::SandColour2, values, settings);
    const Rgb head = partColour(Feature::HeadColour1, Feature::HeadColour2, values, settings);
    const Rgb foot = partColour(Feature::FootColour1, Feature::FootColour2, values, settings);
    Palette p{};
    p[Glass] = {0.85f, 0.9f, 1.0f, settings.glassOpacity * alpha};
    p[Sand] = {sand.r, sand.g, sand.b, alpha};
    p[Head] = {head.r, head.g, head.b, alpha};
    p[Foot] = {foot.r, foot.g, foot.b, alpha};
    return p;
}

}  // namespace vol
