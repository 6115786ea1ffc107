#include "vol/glyphs/hourglass.h"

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

namespace {
// The parts of the profile (seed C.9-C.13) as fields, each <= 0 inside its bound.
struct Parts {
    double cap;    // head or foot: 7/8 <= |b| <= 1 within the rounded rim
    double span;   // |b| <= R
    double outer;  // within the glass's outer radius
    double inner;  // within its inner radius (1 where the wall closes the inside)
    double sand;   // below the sand's top
};
Parts parts(double rho2, double b, const ShapeParams& params) {
    using H = HourglassGlyph;
    const double ab = std::abs(b);
    Parts p{};
    const double e = ab - H::kR;
    const double rim = H::kWall * H::kWall - e * e;  // < 0: beyond the rim's rounding
    p.cap = std::max(0.875 - ab, ab - 1.0);
    if (rim < 0.0) p.cap = std::max(p.cap, 1.0);
    else {
        const double r = H::kR + std::sqrt(rim);
        p.cap = std::max(p.cap, rho2 - r * r);
    }
    p.span = ab - H::kR;
    const double outer = H::glassRadius(b, params.shape);
    p.outer = rho2 - outer * outer;
    const double inner = outer - H::kWall;
    p.inner = inner <= 0.0 ? 1.0 : rho2 - inner * inner;
    p.sand = b - H::sandTop(params.sand);
    return p;
}
}  // namespace

std::uint8_t HourglassGlyph::profile(double rho2, double b, const ShapeParams& params) const {
    const Parts p = parts(rho2, b, params);
    if (p.cap <= 0.0) return b > 0 ? Head : Foot;
    if (p.span > 0.0 || p.outer > 0.0) return Empty;
    if (p.inner > 0.0) return Glass;
    return p.sand <= 0.0 ? Sand : Empty;
}

double HourglassGlyph::profileField(std::uint8_t material, double rho2, double b, const ShapeParams& params) const {
    const Parts p = parts(rho2, b, params);
    switch (material) {
    case Head: return std::max(p.cap, -b);
    case Foot: return std::max(p.cap, b);
    case Glass: return std::max({-p.cap, p.span, p.outer, -p.inner});
    case Sand: return std::max({-p.cap, p.span, p.outer, p.inner, p.sand});
    default: return 1.0;
    }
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
