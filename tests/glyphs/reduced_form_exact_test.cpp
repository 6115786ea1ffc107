// DESIGN 3: decoding a glyph type's reduced form reproduces its direct voxelization bit for bit,
// for every type, over a grid of shape and sand values and at even and odd resolutions.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "vol/glyphs/glyph_file.h"
#include "vol/glyphs/glyph_type.h"
#include "vol/volume/reduced_form.h"
#include "support/paths.h"

using vol::GlyphType;
using vol::LabelVolume;
using vol::ReducedForm;
using vol::ShapeParams;

namespace {

struct Grid {
    std::vector<int> resolutions;
    std::vector<float> shapes, sands;
};

std::vector<float> steps(int n) {  // 0, 1/(n-1), ..., 1
    std::vector<float> v;
    for (int i = 0; i < n; ++i) v.push_back(static_cast<float>(i) / static_cast<float>(n - 1));
    return v;
}

// Compares voxel by voxel so a failure names the first differing voxel rather than dumping volumes.
void expectBitExact(const GlyphType& type, const ShapeParams& p, int d) {
    const LabelVolume direct = type.voxelize(p, d);
    const ReducedForm form = type.reduce(p, d);
    ASSERT_EQ(form.d, d);
    ASSERT_EQ(form.symmetry, type.symmetry());
    const LabelVolume decoded = vol::decode(form);
    ASSERT_EQ(decoded.dim(), d);
    if (decoded == direct) return;
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i)
                if (decoded.at(i, j, k) != direct.at(i, j, k)) {
                    FAIL() << type.name() << " shape " << p.shape << " sand " << p.sand << " d " << d << ": voxel (" << i
                           << "," << j << "," << k << ") decodes to " << int(decoded.at(i, j, k)) << ", voxelizes to "
                           << int(direct.at(i, j, k));
                }
}

void runGrid(const GlyphType& type, const Grid& g) {
    for (int d : g.resolutions)
        for (float shape : g.shapes)
            for (float sand : g.sands) {
                expectBitExact(type, {.shape = shape, .sand = sand}, d);
                if (::testing::Test::HasFatalFailure()) return;
            }
}

// Built-in types by name; the example glyph files (glyphs/NAME.json at the repository root) are loaded
// on first use.
class ReducedFormExact : public ::testing::TestWithParam<std::string> {
protected:
    const GlyphType& type() const {
        if (const GlyphType* t = vol::findGlyphType(GetParam())) return *t;
        return vol::loadGlyphFile(vol::test::sourceDir() + "/glyphs/" + GetParam() + ".json");
    }
};

}  // namespace

TEST_P(ReducedFormExact, DenseParameterGridAtSmallResolutions) {
    runGrid(type(), {.resolutions = {1, 2, 3, 8, 9, 16, 17}, .shapes = steps(11), .sands = steps(11)});
}

TEST_P(ReducedFormExact, MediumResolutions) {
    runGrid(type(), {.resolutions = {31, 64}, .shapes = steps(11), .sands = {0.0f, 0.35f, 1.0f}});
}

TEST_P(ReducedFormExact, LargeResolutions) {
    runGrid(type(), {.resolutions = {100, 128}, .shapes = {0.0f, 0.3f, 0.5f, 0.7f, 1.0f}, .sands = {0.0f, 0.4f, 1.0f}});
}

TEST_P(ReducedFormExact, OffGridParameters) {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int n = 0; n < 20; ++n) expectBitExact(type(), {.shape = u(rng), .sand = u(rng)}, 24 + n);
}

TEST_P(ReducedFormExact, DecodeVoxelAgreesWithDecode) {
    for (int d : {9, 16}) {
        const auto radii = vol::RadiusTable::get(d);
        for (float shape : steps(5))
            for (float sand : steps(3)) {
                const ReducedForm form = type().reduce({.shape = shape, .sand = sand}, d);
                const LabelVolume full = vol::decode(form);
                for (int k = 0; k < d; ++k)
                    for (int j = 0; j < d; ++j)
                        for (int i = 0; i < d; ++i)
                            ASSERT_EQ(vol::decodeVoxel(form, radii.get(), i, j, k), full.at(i, j, k))
                                << d << " " << shape << " " << sand << " (" << i << "," << j << "," << k << ")";
            }
    }
    // spot checks at a large resolution
    const int d = 128;
    const auto radii = vol::RadiusTable::get(d);
    const ReducedForm form = type().reduce({.shape = 0.6f, .sand = 0.3f}, d);
    const LabelVolume direct = type().voxelize({.shape = 0.6f, .sand = 0.3f}, d);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> idx(0, d - 1);
    for (int n = 0; n < 20000; ++n) {
        const int i = idx(rng), j = idx(rng), k = idx(rng);
        ASSERT_EQ(vol::decodeVoxel(form, radii.get(), i, j, k), direct.at(i, j, k)) << i << "," << j << "," << k;
    }
}

TEST_P(ReducedFormExact, SliceSizeAndCompression) {
    for (int d : {16, 17, 128}) {
        const ReducedForm form = type().reduce({.shape = 0.5f, .sand = 0.5f}, d);
        if (type().symmetry() == vol::Symmetry::Revolution) {
            EXPECT_EQ(form.width, static_cast<int>(vol::RadiusTable::get(d)->radii().size()));
            EXPECT_EQ(form.height, d);
        } else if (type().symmetry() == vol::Symmetry::None) {  // the whole volume
            EXPECT_EQ(form.width, d);
            EXPECT_EQ(form.height, d * d);
        } else {
            EXPECT_EQ(form.width, (d + 1) / 2);
            EXPECT_EQ(form.height, (d + 1) / 2);
        }
        EXPECT_EQ(form.bytes(), static_cast<std::size_t>(form.width) * form.height);
    }
    if (type().symmetry() == vol::Symmetry::None) return;  // nothing to save without a symmetry
    // at d = 128 the basic slice is a small fraction of the d^3 label volume
    const ReducedForm big = type().reduce({.shape = 0.5f, .sand = 0.5f}, 128);
    EXPECT_LT(big.bytes() * 10, 128u * 128u * 128u);
}

TEST_P(ReducedFormExact, LabelsStayWithinTheMaterials) {
    const LabelVolume v = type().voxelize({.shape = 0.5f, .sand = 0.5f}, 32);
    std::size_t counted = v.count(0);
    for (int m = 1; m <= type().maxLabel(); ++m) {
        const std::size_t n = v.count(static_cast<std::uint8_t>(m));
        EXPECT_GT(n, 0u) << "material " << m << " never appears";
        counted += n;
    }
    EXPECT_EQ(counted, v.voxelCount());
}

INSTANTIATE_TEST_SUITE_P(AllGlyphTypes, ReducedFormExact, ::testing::Values("cross", "diamond", "hourglass"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });
INSTANTIATE_TEST_SUITE_P(GlyphFiles, ReducedFormExact, ::testing::Values("superquadric", "arrow"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// The built-in types come first, in a stable order (glyph files loaded by other tests of this
// process follow them).
TEST(GlyphRegistry, ThreeTypesInStableOrder) {
    const auto types = vol::glyphTypes();
    ASSERT_GE(types.size(), 3u);
    EXPECT_EQ(types[0]->name(), "cross");
    EXPECT_EQ(types[1]->name(), "diamond");
    EXPECT_EQ(types[2]->name(), "hourglass");
    EXPECT_EQ(vol::findGlyphType("teapot"), nullptr);
    EXPECT_EQ(vol::glyphTypeNames().substr(0, 25), "cross, diamond, hourglass");
    for (std::size_t n = 3; n < types.size(); ++n) EXPECT_EQ(types[n]->symmetry(), vol::Symmetry::None);
}
