#include "vol/glyphs/cross.h"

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
// The solid: the AND of the three plane images (seed C.4).
double wholeField(double a, double b, double c, double v) {
    return std::max({CrossGlyph::maskField(a, b, v), CrossGlyph::maskField(a, c, v), CrossGlyph::maskField(b, c, v)});
}
}  // namespace

double CrossGlyph::maskField(double p, double q, double v) {
    p = std::abs(p);
    q = std::abs(q);
    auto f = [v](double t) { return kThird + v * (2.0 / 3.0 - 6.0 * t * t); };  // seed C.4 in glyph units
    // inside: (p <= 1/3 and q <= 1/3) or (p <= 1/3 and q <= f(p)) or (q <= 1/3 and p <= f(q))
    return std::min({std::max(p - kThird, q - kThird), std::max(p - kThird, q - f(p)), std::max(q - kThird, p - f(q))});
}

double CrossGlyph::cubeField(double a, double b, double c) { return std::max({std::abs(a), std::abs(b), std::abs(c)}) - kThird; }

std::uint8_t CrossGlyph::materialAt(const ShapeParams& params, double a, double b, double c) const {
    if (wholeField(a, b, c, params.shape) > 0.0) return 0;
    return cubeField(a, b, c) <= 0.0 ? 1 : 2;
}

double CrossGlyph::regionField(std::uint8_t material, const ShapeParams& params, double a, double b, double c) const {
    if (material == 1) return cubeField(a, b, c);
    return std::max(wholeField(a, b, c, params.shape), -cubeField(a, b, c));  // the bulges: the solid outside the cube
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
