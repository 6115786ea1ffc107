// Cross (DESIGN 3): mask |p|,|q| <= 1/3, or |p| <= 1/3 and |q| <= f(p), or |q| <= 1/3 and |p| <= f(q),
// f(t) = 1/3 + v (2/3 - 6 t^2), on (a,b), (a,c) and (b,c). Materials 1 cube, 2 bulge.
// Voxel centres are u/d with u = 2i + 1 - d; each expected label below is worked out from f by hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>

#include "glyphs/voxel_at.h"
#include "vol/glyphs/cross.h"
#include "vol/glyphs/glyph_type.h"

using vol::LabelVolume;
using vol::test::labelAt;

namespace {

const vol::GlyphType& cross() { return *vol::findGlyphType("cross"); }

LabelVolume voxelize(float v, int d) { return cross().voxelize({.shape = v, .sand = 0.0f}, d); }

// Label at a point given on one axis (axis 0 = a, 1 = b, 2 = c) with the others at `other`.
std::uint8_t onAxis(const LabelVolume& vol, int axis, int u, int other) {
    std::array<int, 3> p{other, other, other};
    p[axis] = u;
    return labelAt(vol, p[0], p[1], p[2]);
}

}  // namespace

TEST(CrossGlyph, Registered) {
    EXPECT_EQ(cross().name(), "cross");
    EXPECT_EQ(cross().symmetry(), vol::Symmetry::ThreePlaneAnd);
    EXPECT_THAT(cross().materials(), ::testing::ElementsAre("cube", "bulge"));
    EXPECT_EQ(cross().maxLabel(), 2);
    EXPECT_FALSE(cross().accepts(vol::Feature::SandHeight));
    EXPECT_TRUE(cross().accepts(vol::Feature::Colour1));
}

TEST(CrossGlyph, FullMorphReachesTheVolumeEdgeOnEveryAxis) {
    // v = 1: f(t) = 1 - 6 t^2. At d = 128 the outermost centre is 127/128 = 0.9922 and the centre next
    // to the axis is 1/128, where f = 1 - 6/16384 = 0.99963 > 0.9922: inside, a bulge voxel.
    for (int d : {64, 128}) {
        const LabelVolume vol = voxelize(1.0f, d);
        for (int axis = 0; axis < 3; ++axis)
            for (int sign : {-1, 1})
                for (int other : {-1, 1}) {
                    SCOPED_TRACE("d " + std::to_string(d) + " axis " + std::to_string(axis));
                    EXPECT_EQ(onAxis(vol, axis, sign * (d - 1), other), 2);
                }
    }
}

TEST(CrossGlyph, FullMorphBulgeIsTheParabola) {
    const LabelVolume vol = voxelize(1.0f, 128);
    // a = 63/128 = 0.492 on the bulge along a: |b| <= 1/3 and 0.492 <= 1 - 6 b^2, so |b| <= 0.291.
    EXPECT_EQ(labelAt(vol, 63, 35, 1), 2);   // b = 0.273: f = 0.551 >= 0.492
    EXPECT_EQ(labelAt(vol, 63, 39, 1), 0);   // b = 0.305: f = 0.443 <  0.492
    EXPECT_EQ(labelAt(vol, 63, -35, 1), 2);
    EXPECT_EQ(labelAt(vol, 63, 1, -39), 0);
    // near the tip: a = 127/128, b = 43/128 > 1/3 is off the bulge
    EXPECT_EQ(labelAt(vol, 127, 43, 1), 0);
    // the corners are never inside
    EXPECT_EQ(labelAt(vol, 127, 127, 127), 0);
    EXPECT_EQ(labelAt(vol, -127, 127, -127), 0);
    // the cube keeps material 1
    EXPECT_EQ(labelAt(vol, 1, 1, 1), 1);
    EXPECT_EQ(labelAt(vol, 41, -41, 41), 1);  // 41/128 = 0.320 <= 1/3
}

TEST(CrossGlyph, BasicShapeIsTheCube) {
    // v = 0: f = 1/3, so every branch of the mask is the square |p|, |q| <= 1/3.
    // d = 64: 21/64 = 0.328 is inside, 23/64 = 0.359 outside.
    const LabelVolume vol = voxelize(0.0f, 64);
    for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1}) {
            EXPECT_EQ(onAxis(vol, axis, sign * 21, 1), 1) << axis;
            EXPECT_EQ(onAxis(vol, axis, sign * 23, 1), 0) << axis;
            EXPECT_EQ(onAxis(vol, axis, sign * 63, 1), 0) << axis;
        }
    EXPECT_EQ(labelAt(vol, 21, 21, 21), 1);
    EXPECT_EQ(labelAt(vol, -21, 21, -21), 1);
    EXPECT_EQ(labelAt(vol, 21, 21, 23), 0);
    // exactly the 22^3 voxels with |u| <= 21, all cube, no bulge
    EXPECT_EQ(vol.count(1), 22u * 22u * 22u);
    EXPECT_EQ(vol.count(2), 0u);
}

TEST(CrossGlyph, BasicShapeCubeAtOddResolution) {
    // d = 63: centres u/63 with u even; 1/3 = 21/63 exactly, so |u| <= 20 is inside (21 values per side
    // and 0): 21 voxels per axis.
    const LabelVolume vol = voxelize(0.0f, 63);
    EXPECT_EQ(labelAt(vol, 20, 0, 0), 1);
    EXPECT_EQ(labelAt(vol, 22, 0, 0), 0);
    EXPECT_EQ(vol.count(1), 21u * 21u * 21u);
    EXPECT_EQ(vol.count(2), 0u);
}

TEST(CrossGlyph, HalfMorph) {
    // v = 0.5: f(t) = 2/3 - 3 t^2; on the a axis near b = c = 1/64, f = 2/3 - 3/4096 = 0.6659.
    const LabelVolume vol = voxelize(0.5f, 64);
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_EQ(onAxis(vol, axis, 41, 1), 2) << axis;   // 0.641 <= 0.666: bulge
        EXPECT_EQ(onAxis(vol, axis, -41, 1), 2) << axis;
        EXPECT_EQ(onAxis(vol, axis, 43, 1), 0) << axis;   // 0.672 >  0.666
        EXPECT_EQ(onAxis(vol, axis, 63, 1), 0) << axis;
        EXPECT_EQ(onAxis(vol, axis, 21, 1), 1) << axis;   // inside the cube
    }
    // beside the cube's edge: a = 21/64 (in the cube), b = 23/64 = 0.359 > f(0.328) = 0.344
    EXPECT_EQ(labelAt(vol, 21, 23, 1), 0);
    // over a face: a = b = 1/64 in the cube square, b just past 1/3 on the bulge
    EXPECT_EQ(labelAt(vol, 1, 23, 1), 2);
}

TEST(CrossGlyph, MaterialIsCubeInsideOneThirdElseBulge) {
    const int d = 48;
    const LabelVolume vol = voxelize(0.8f, d);
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i) {
                const std::uint8_t l = vol.at(i, j, k);
                const bool cube = 3 * std::abs(2 * i + 1 - d) <= d && 3 * std::abs(2 * j + 1 - d) <= d &&
                                  3 * std::abs(2 * k + 1 - d) <= d;
                if (cube) ASSERT_EQ(l, 1) << i << " " << j << " " << k;  // the cube is always whole
                else ASSERT_NE(l, 1) << i << " " << j << " " << k;
            }
}

TEST(CrossGlyph, SymmetricUnderAxisPermutationsAndFlips) {
    const int d = 31;
    const LabelVolume vol = voxelize(0.6f, d);
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i) {
                const std::uint8_t l = vol.at(i, j, k);
                ASSERT_EQ(l, vol.at(j, k, i));
                ASSERT_EQ(l, vol.at(j, i, k));
                ASSERT_EQ(l, vol.at(d - 1 - i, j, k));
                ASSERT_EQ(l, vol.at(i, d - 1 - j, d - 1 - k));
            }
}

TEST(CrossGlyph, GrowsWithTheMorph) {
    std::size_t previous = 0;
    for (float v : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
        const LabelVolume vol = voxelize(v, 40);
        const std::size_t inside = vol.voxelCount() - vol.count(0);
        EXPECT_GT(inside, previous) << v;
        previous = inside;
    }
}

TEST(CrossGlyph, MaskFunction) {
    using vol::CrossGlyph;
    EXPECT_TRUE(CrossGlyph::mask(0.33, 0.33, 0.0));
    EXPECT_FALSE(CrossGlyph::mask(0.34, 0.0, 0.0));
    EXPECT_TRUE(CrossGlyph::mask(0.99, 0.0, 1.0));
    EXPECT_TRUE(CrossGlyph::mask(0.0, -0.99, 1.0));
    EXPECT_FALSE(CrossGlyph::mask(0.99, 0.2, 1.0));  // f(0.2) = 1 - 0.24 = 0.76
    EXPECT_TRUE(CrossGlyph::mask(0.75, 0.2, 1.0));
}
