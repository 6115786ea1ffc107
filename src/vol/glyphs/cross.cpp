#include "vol/glyphs/cross.h"

#include "vol/glyphs/glyph_formulas.h"

#include <tbb/parallel_for.h>

#include <cmath>

namespace vol {

namespace {
constexpr double kThird = 1.0 / 3.0;
constexpr auto kFeatures = withAppearance(std::to_array<FeatureSpec>({
    {Feature::X, 0.5f},      {Feature::Y, 0.5f},       {Feature::Z, 0.5f},
    {Feature::Size, 0.5f},   {Feature::Pose, 0.0f},    {Feature::Heading, 0.0f}, {Feature::Spin, 0.0f}, {Feature::Shape, 0.5f},
    {Feature::Colour1, 0.5f}, {Feature::Colour2, 0.0f}}));
constexpr std::string_view kMaterials[] = {"cube", "bulge"};

bool inCube(double p, double q) { return std::abs(p) <= kThird && std::abs(q) <= kThird; }
}  // namespace

double CrossGlyph::maskField(double p, double q, double v) { return formula::crossMaskField(p, q, v); }
double CrossGlyph::cubeField(double a, double b, double c) { return formula::crossCubeField(a, b, c); }
std::uint8_t CrossGlyph::materialAt(const ShapeParams& params, double a, double b, double c) const {
    return static_cast<std::uint8_t>(formula::crossMaterial(a, b, c, params.shape));
}
double CrossGlyph::regionField(std::uint8_t material, const ShapeParams& params, double a, double b, double c) const {
    return formula::crossRegionField(material, a, b, c, params.shape);
}

std::span<const FeatureSpec> CrossGlyph::features() const { return kFeatures; }
std::span<const std::string_view> CrossGlyph::materials() const { return kMaterials; }

LabelVolume CrossGlyph::voxelize(const ShapeParams& params, int d) const {
    LabelVolume vol(d);
    tbb::parallel_for(0, d, [&](int k) {
        const double c = voxelCentre(k, d);
        for (int j = 0; j < d; ++j) {
            const double b = voxelCentre(j, d);
            for (int i = 0; i < d; ++i) {
                const double a = voxelCentre(i, d);
                vol.set(i, j, k, materialAt(params, a, b, c));
            }
        }
    });
    return vol;
}

ReducedForm CrossGlyph::reduce(const ShapeParams& params, int d) const {
    const int h = (d + 1) / 2;
    ReducedForm f{.symmetry = Symmetry::ThreePlaneAnd, .d = d, .width = h, .height = h, .slice = {}};
    f.slice.resize(static_cast<std::size_t>(h) * h);
    // Half-index x stands for the voxel centres of magnitude |u|/d, u = 2x+1 (even d) or 2x (odd d).
    auto coord = [d](int x) { return static_cast<double>(d % 2 == 0 ? 2 * x + 1 : 2 * x) / d; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < h; ++x) {
            const double p = coord(x), q = coord(y);
            f.slice[static_cast<std::size_t>(y) * h + x] = !mask(p, q, params.shape) ? 0 : inCube(p, q) ? 1 : 2;
        }
    return f;
}

Palette CrossGlyph::palette(const FeatureValues& values, const ColourSettings& settings) const {
    const Rgb c = partColour(Feature::Colour1, Feature::Colour2, values, settings);
    const float alpha = opacityFromTransparency(values[index(Feature::Transparency)]);
    Palette p{};
    p[1] = {c.r, c.g, c.b, alpha};
    // The bulges a little darker, so the cube stays readable inside the cross.
    p[2] = {0.8f * c.r, 0.8f * c.g, 0.8f * c.b, alpha};
    return p;
}

}  // namespace vol
