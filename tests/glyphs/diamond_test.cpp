// Diamond (DESIGN 3): inside where rho^2 = a^2 + c^2 <= r(b)^2, r(b) = min(1, (1 - |b|) / v).
// v = 0: the cylinder rho <= 1; v = 1: the double cone rho + |b| <= 1. d = 64: centres u/64, u odd.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "glyphs/voxel_at.h"
#include "vol/glyphs/glyph_type.h"

using vol::LabelVolume;
using vol::test::labelAt;

namespace {
const vol::GlyphType& diamond() { return *vol::findGlyphType("diamond"); }
LabelVolume voxelize(float v, int d = 64) { return diamond().voxelize({.shape = v, .sand = 0.0f}, d); }
}  // namespace

TEST(DiamondGlyph, Registered) {
    EXPECT_EQ(diamond().name(), "diamond");
    EXPECT_EQ(diamond().symmetry(), vol::Symmetry::Revolution);
    EXPECT_THAT(diamond().materials(), ::testing::ElementsAre("body"));
    EXPECT_FALSE(diamond().accepts(vol::Feature::SandHeight));
}

TEST(DiamondGlyph, BasicShapeIsTheCylinder) {
    const LabelVolume vol = voxelize(0.0f);
    for (int ub = -63; ub <= 63; ub += 2) {
        SCOPED_TRACE("b = " + std::to_string(ub) + "/64");
        EXPECT_EQ(labelAt(vol, 61, ub, 1), 1);    // rho = 0.953
        EXPECT_EQ(labelAt(vol, 45, ub, -45), 1);  // rho^2 = 4050/4096 < 1
        EXPECT_EQ(labelAt(vol, 47, ub, 47), 0);   // rho^2 = 4418/4096 > 1
        EXPECT_EQ(labelAt(vol, 1, ub, 1), 1);
    }
    // the corners of the volume are outside: rho = 1.39
    for (int sa : {-63, 63})
        for (int sb : {-63, 63})
            for (int sc : {-63, 63}) EXPECT_EQ(labelAt(vol, sa, sb, sc), 0);
    // rho 0.95 right at the top layer (b = 63/64) is still inside
    EXPECT_EQ(labelAt(vol, 61, 63, 1), 1);
    EXPECT_EQ(labelAt(vol, -61, -63, 1), 1);
}

TEST(DiamondGlyph, FullMorphIsTheDoubleCone) {
    const LabelVolume vol = voxelize(1.0f);
    // b = 33/64: r = 31/64
    EXPECT_EQ(labelAt(vol, 29, 33, 1), 1);
    EXPECT_EQ(labelAt(vol, 35, 33, 1), 0);
    EXPECT_EQ(labelAt(vol, 29, -33, 1), 1);
    EXPECT_EQ(labelAt(vol, -35, -33, 1), 0);
    // b = 1/64: r = 63/64; rho = sqrt(61^2 + 1)/64 inside
    EXPECT_EQ(labelAt(vol, 61, 1, 1), 1);
    // b = 61/64: r = 3/64; rho = sqrt(2)/64 inside, sqrt(10)/64 outside
    EXPECT_EQ(labelAt(vol, 1, 61, 1), 1);
    EXPECT_EQ(labelAt(vol, 3, 61, 1), 0);
    // b = 63/64: r = 1/64 is below the nearest centre's rho = sqrt(2)/64: the top layer is empty
    EXPECT_EQ(labelAt(vol, 1, 63, 1), 0);
    EXPECT_EQ(labelAt(vol, 61, 63, 1), 0);  // the cylinder's point near the top is gone
}

TEST(DiamondGlyph, DoubleConeVoxelByVoxel) {
    // v = 1 and even d: inside exactly when (u_a^2 + u_c^2) <= (d - |u_b|)^2, in integers.
    const int d = 40;
    const LabelVolume vol = voxelize(1.0f, d);
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i) {
                const int ua = 2 * i + 1 - d, ub = 2 * j + 1 - d, uc = 2 * k + 1 - d;
                const int top = d - std::abs(ub);
                const bool inside = ua * ua + uc * uc <= top * top;
                ASSERT_EQ(vol.at(i, j, k), inside ? 1 : 0) << i << " " << j << " " << k;
            }
}

TEST(DiamondGlyph, HalfMorph) {
    // v = 0.5: r = min(1, 2 (1 - |b|))
    const LabelVolume vol = voxelize(0.5f);
    // b = 33/64: r = 62/64
    EXPECT_EQ(labelAt(vol, 59, 33, 1), 1);
    EXPECT_EQ(labelAt(vol, 63, 33, 1), 0);
    // b = 57/64: r = 14/64
    EXPECT_EQ(labelAt(vol, 11, 57, 1), 1);
    EXPECT_EQ(labelAt(vol, 17, 57, 1), 0);
    EXPECT_EQ(labelAt(vol, 11, -57, -1), 1);
    // b = 1/64: r = 1 (the cylinder part)
    EXPECT_EQ(labelAt(vol, 61, 1, 1), 1);
    EXPECT_EQ(labelAt(vol, 47, 1, 47), 0);
}

TEST(DiamondGlyph, ShrinksWithTheMorph) {
    std::size_t previous = SIZE_MAX;
    for (float v : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
        const std::size_t inside = voxelize(v, 48).count(1);
        EXPECT_LT(inside, previous) << v;
        previous = inside;
    }
}
