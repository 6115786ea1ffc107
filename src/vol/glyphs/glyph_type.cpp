#include "vol/glyphs/glyph_type.h"

#include <tbb/parallel_for.h>

namespace vol {

bool GlyphType::accepts(Feature f) const {
    for (const FeatureSpec& s : features())
        if (s.feature == f) return true;
    return false;
}

float GlyphType::defaultValue(Feature f) const {
    for (const FeatureSpec& s : features())
        if (s.feature == f) return s.defaultValue;
    return 0.0f;
}

std::uint8_t GlyphType::materialAt(const ShapeParams&, double, double, double) const { return 0; }
double GlyphType::regionField(std::uint8_t, const ShapeParams&, double, double, double) const { return 1.0; }

ShapeParams GlyphType::shapeOf(const FeatureValues& values) const {
    ShapeParams p;
    if (accepts(Feature::Shape)) p.shape = values[index(Feature::Shape)];
    if (accepts(Feature::SandHeight)) p.sand = values[index(Feature::SandHeight)];
    return p;
}

LabelVolume RevolutionGlyph::voxelize(const ShapeParams& params, int d) const {
    LabelVolume vol(d);
    const double d2 = static_cast<double>(d) * d;
    tbb::parallel_for(0, d, [&](int k) {
        const long uc = centreTimesD(k, d);
        for (int j = 0; j < d; ++j) {
            const double b = voxelCentre(j, d);
            for (int i = 0; i < d; ++i) {
                const long ua = centreTimesD(i, d);
                vol.set(i, j, k, profile(static_cast<double>(ua * ua + uc * uc) / d2, b, params));
            }
        }
    });
    return vol;
}

ReducedForm RevolutionGlyph::reduce(const ShapeParams& params, int d) const {
    const auto table = RadiusTable::get(d);
    const auto& radii = table->radii();
    ReducedForm f{.symmetry = Symmetry::Revolution, .d = d, .width = static_cast<int>(radii.size()), .height = d, .slice = {}};
    f.slice.resize(static_cast<std::size_t>(f.width) * f.height);
    const double d2 = static_cast<double>(d) * d;
    for (int j = 0; j < d; ++j) {
        const double b = voxelCentre(j, d);
        for (int x = 0; x < f.width; ++x)
            f.slice[static_cast<std::size_t>(j) * f.width + x] = profile(static_cast<double>(radii[x]) / d2, b, params);
    }
    return f;
}

}  // namespace vol
