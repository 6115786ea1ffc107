#pragma once
#include "vol/glyphs/glyph_formulas.h"
#include "vol/glyphs/glyph_type.h"

namespace vol {

/// Hourglass (seed C.9-C.13, DESIGN 3): solid of revolution about b, R = 15/16.
/// Glass outer radius r(b) = R - (13/16) v (1 - (b/R)^2) for |b| <= R, wall thickness 1/16, so that
/// at v = 1 the waist keeps an opening of radius 1/16 inside the wall (d/32 voxels, as seed C.9 asks:
/// the sand can run); sand fills the inside from b = -R up to h = -45/64 + (90/64) s; head (b > 0) and foot (b < 0)
/// are discs for 7/8 <= |b| <= 1 with the rounded rim r(b) = R + sqrt((1/16)^2 - (|b| - R)^2).
/// Materials: 1 glass, 2 sand, 3 head, 4 foot.
class HourglassGlyph final : public RevolutionGlyph {
public:
    static constexpr double kR = formula::kHourglassR;
    static constexpr double kWall = formula::kHourglassWall;
    static constexpr double kDepth = formula::kHourglassDepth;  // how far the waist moves in at v = 1: 13/16
    static constexpr double kOpening = kR - kWall - kDepth;     // inner radius of the waist at v = 1: 1/16
    enum Material : std::uint8_t { Empty = 0, Glass = 1, Sand = 2, Head = 3, Foot = 4 };

    std::string_view name() const override { return "hourglass"; }
    std::string_view description() const override { return "glass with sand, head and foot (shape: cylinder -> hourglass; sand height)"; }
    std::span<const FeatureSpec> features() const override;
    std::span<const std::string_view> materials() const override;
    std::uint8_t profile(double rho2, double b, const ShapeParams& params) const override;
    double profileField(std::uint8_t material, double rho2, double b, const ShapeParams& params) const override;
    Palette palette(const FeatureValues& values, const ColourSettings& settings) const override;
    bool textured(std::uint8_t material) const override { return material == Sand; }  // seed 9.2.3

    static double glassRadius(double b, double v) { return formula::hourglassGlassRadius(b, v); }
    static double sandTop(double s) { return formula::hourglassSandTop(s); }
    int formula() const override { return 3; }
};

}  // namespace vol
