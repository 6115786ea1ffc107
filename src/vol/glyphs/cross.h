#pragma once
#include "vol/glyphs/glyph_type.h"

namespace vol {

/// Cross (seed C.1-C.5, DESIGN 3): a cube of half-width 1/3 whose faces grow parabolic bulges.
/// In a plane (p,q) the mask holds in the cube square, or where |p| <= 1/3 and |q| <= f(p), or
/// |q| <= 1/3 and |p| <= f(q), with f(t) = 1/3 + v (2/3 - 6 t^2); a voxel is inside when the mask
/// holds on (a,b), (a,c) and (b,c). Materials: 1 cube, 2 bulge.
class CrossGlyph final : public GlyphType {
public:
    std::string_view name() const override { return "cross"; }
    std::string_view description() const override { return "cube growing a bulge on each face (shape: cube -> cross)"; }
    std::span<const FeatureSpec> features() const override;
    std::span<const std::string_view> materials() const override;
    Symmetry symmetry() const override { return Symmetry::ThreePlaneAnd; }
    LabelVolume voxelize(const ShapeParams& params, int d) const override;
    ReducedForm reduce(const ShapeParams& params, int d) const override;
    Palette palette(const FeatureValues& values, const ColourSettings& settings) const override;

    /// The 2D mask: true inside (maskField <= 0).
    static bool mask(double p, double q, double v) { return maskField(p, q, v) <= 0.0; }
    /// The mask as a field, <= 0 inside: the least of its three parts' (the square, the bulges along
    /// p and along q), each the larger of its two bounds' excess.
    static double maskField(double p, double q, double v);
    /// The cube's field: <= 0 where |a|, |b|, |c| <= 1/3.
    static double cubeField(double a, double b, double c);

    bool sampledFromFormula() const override { return true; }
    int formula() const override { return 1; }
    std::uint8_t materialAt(const ShapeParams& params, double a, double b, double c) const override;
    double regionField(std::uint8_t material, const ShapeParams& params, double a, double b, double c) const override;
};

}  // namespace vol
