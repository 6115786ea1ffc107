#include "vol/glyphs/file_glyph.h"

#include <tbb/parallel_for.h>

#include <set>

#include "vol/base/assert.h"

namespace vol {

namespace {

bool drivenBy(const ShapeNode& n, Param::Driver driver) {
    auto uses = [&](const Param& p) { return p.by == driver; };
    for (const Param& p : n.centre) if (uses(p)) return true;
    for (const Param& p : n.radii) if (uses(p)) return true;
    for (const Param& p : n.exponents) if (uses(p)) return true;
    for (const auto& q : n.profile) if (uses(q[0]) || uses(q[1])) return true;
    for (const ShapeNode& c : n.children) if (drivenBy(c, driver)) return true;
    return false;
}

// The default of a colour feature: the first of each pair 0.5, the second 0, as the built-in types.
float colourDefault(Feature f) {
    switch (f) {
    case Feature::Colour1: case Feature::SandColour1: case Feature::HeadColour1: case Feature::FootColour1: return 0.5f;
    default: return 0.0f;
    }
}

}  // namespace

FileGlyph::FileGlyph(FileGlyphSpec spec) : spec_(std::move(spec)) {
    VOL_ASSERT(!spec_.materials.empty() && spec_.materials.size() <= static_cast<std::size_t>(kMaxMaterials),
               "FileGlyph(): expected 1..kMaxMaterials materials");
    // The feature list follows what the file uses: shape and sand_height only when some number is
    // driven by them, the colour features its materials name, then the appearance features every type has.
    bool shape = false, sand = false;
    std::set<Feature> colours;
    for (const FileMaterial& m : spec_.materials) {
        shape = shape || drivenBy(m.solid, Param::Driver::Shape);
        sand = sand || drivenBy(m.solid, Param::Driver::SandHeight);
        if (m.colourFeatures) colours.insert(m.colourFeatures->begin(), m.colourFeatures->end());
        materialNames_.push_back(m.name);
    }
    features_ = {{Feature::X, 0.5f}, {Feature::Y, 0.5f}, {Feature::Z, 0.5f}, {Feature::Size, 0.5f},
                 {Feature::Pose, 0.0f}, {Feature::Heading, 0.0f}, {Feature::Spin, 0.0f}};
    if (shape) features_.push_back({Feature::Shape, 0.5f});
    if (sand) features_.push_back({Feature::SandHeight, 0.5f});
    for (Feature f : colours) features_.push_back({f, colourDefault(f)});  // std::set: in Feature order
    features_.insert(features_.end(), kAppearanceFeatures.begin(), kAppearanceFeatures.end());
}

LabelVolume FileGlyph::voxelize(const ShapeParams& params, int d) const {
    std::vector<ResolvedShape> solids;
    for (const FileMaterial& m : spec_.materials) solids.emplace_back(m.solid, params, d);
    LabelVolume vol(d);
    const auto n = static_cast<int>(solids.size());
    tbb::parallel_for(0, d, [&](int k) {
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i)
                for (int m = n - 1; m >= 0; --m)  // the later material wins
                    if (solids[m].contains(i, j, k)) {
                        vol.set(i, j, k, static_cast<std::uint8_t>(m + 1));
                        break;
                    }
    });
    return vol;
}

ReducedForm FileGlyph::reduce(const ShapeParams& params, int d) const { return wholeVolumeForm(voxelize(params, d)); }

Palette FileGlyph::palette(const FeatureValues& values, const ColourSettings& settings) const {
    const float alpha = opacityFromTransparency(values[index(Feature::Transparency)]);
    Palette p{};
    for (std::size_t m = 0; m < spec_.materials.size(); ++m) {
        const FileMaterial& mat = spec_.materials[m];
        const Rgb c = mat.colourFeatures ? partColour((*mat.colourFeatures)[0], (*mat.colourFeatures)[1], values, settings) : mat.fixedColour;
        p[m + 1] = {c.r, c.g, c.b, mat.opacity * alpha};
    }
    return p;
}

bool FileGlyph::textured(std::uint8_t material) const {
    return material >= 1 && material <= spec_.materials.size() && spec_.materials[material - 1].textured;
}

}  // namespace vol
