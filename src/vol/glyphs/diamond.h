#pragma once
#include "vol/glyphs/glyph_type.h"

namespace vol {

/// Diamond (seed C.6-C.8, DESIGN 3): solid of revolution about b, inside where
/// a^2 + c^2 <= r(b)^2, r(b) = min(1, (1 - |b|) / v); v = 0 is the cylinder, v = 1 the double cone.
/// Evaluated as rho <= 1 and v rho <= 1 - |b|, so v = 0 needs no division. Material: 1 body.
class DiamondGlyph final : public RevolutionGlyph {
public:
    std::string_view name() const override { return "diamond"; }
    std::string_view description() const override { return "cylinder sharpening to a double cone (shape: cylinder -> diamond)"; }
    std::span<const FeatureSpec> features() const override;
    std::span<const std::string_view> materials() const override;
    std::uint8_t profile(double rho2, double b, const ShapeParams& params) const override;
    double profileField(std::uint8_t material, double rho2, double b, const ShapeParams& params) const override;
    int formula() const override { return 2; }
    Palette palette(const FeatureValues& values, const ColourSettings& settings) const override;
};

}  // namespace vol
