// Hourglass (DESIGN 3), R = 15/16: glass radius r(b) = R - (13/16) v (1 - (b/R)^2), wall 1/16 (so the waist
// keeps an opening of radius 1/16 = d/32 voxels at v = 1, seed C.9), sand up to h = -45/64 + (90/64) s,
// head (b > 0) and foot (b < 0) for 7/8 <= |b| <= 1 with the rim r(b) = R + sqrt((1/16)^2 - (|b| - R)^2).
// d = 128: centres u/128 with u odd; R = 120/128, 7/8 = 112/128.
#include <gmock/gmock.h>
#include <cstdlib>
#include <gtest/gtest.h>

#include "glyphs/voxel_at.h"
#include "vol/glyphs/glyph_type.h"

using vol::LabelVolume;
using vol::test::labelAt;

namespace {

constexpr std::uint8_t kEmpty = 0, kGlass = 1, kSand = 2, kHead = 3, kFoot = 4;

const vol::GlyphType& hourglass() { return *vol::findGlyphType("hourglass"); }
LabelVolume voxelize(float v, float s, int d = 128) { return hourglass().voxelize({.shape = v, .sand = s}, d); }

}  // namespace

TEST(HourglassGlyph, Registered) {
    EXPECT_EQ(hourglass().name(), "hourglass");
    EXPECT_EQ(hourglass().symmetry(), vol::Symmetry::Revolution);
    EXPECT_THAT(hourglass().materials(), ::testing::ElementsAre("glass", "sand", "head", "foot"));
    EXPECT_TRUE(hourglass().accepts(vol::Feature::SandHeight));
    EXPECT_FALSE(hourglass().accepts(vol::Feature::Colour1));
}

TEST(HourglassGlyph, WaistKeepsAnOpeningAtFullMorph) {
    // v = 1, b = 1/128: outer r = 1/8 + (13/16)(1/120)^2 = 16.007/128, inner 8.007/128: the sand runs
    // through an opening of radius 8/128 = 1/16 (s = 0.5: sand below b = 0, empty above).
    const LabelVolume vol = voxelize(1.0f, 0.5f);
    for (int ub : {-1, 1}) {
        const std::uint8_t inside = ub < 0 ? kSand : kEmpty;
        EXPECT_EQ(labelAt(vol, 1, ub, 1), inside) << ub;     // rho = 1.41/128
        EXPECT_EQ(labelAt(vol, 7, ub, 1), inside) << ub;     // rho = 7.07/128
        EXPECT_EQ(labelAt(vol, -5, ub, 5), inside) << ub;    // rho = 7.07/128
        EXPECT_EQ(labelAt(vol, 9, ub, 1), kGlass) << ub;     // rho = 9.06/128: the wall
        EXPECT_EQ(labelAt(vol, 1, ub, -15), kGlass) << ub;   // rho = 15.03/128
        EXPECT_EQ(labelAt(vol, 17, ub, 1), kEmpty) << ub;    // rho = 17.03/128: outside
        EXPECT_EQ(labelAt(vol, 63, ub, 1), kEmpty) << ub;
    }
}

TEST(HourglassGlyph, WaistOpeningIsDOver32VoxelsAtEveryResolution) {
    // Along a diameter through the waist (the voxel rows next to b = 0 and c = 0), d/16 voxels are open
    // (radius d/32) and the wall around them is glass, at every resolution.
    for (int d : {32, 64, 128, 256}) {
        SCOPED_TRACE("d = " + std::to_string(d));
        const LabelVolume vol = voxelize(1.0f, 0.5f, d);
        for (int ub : {-1, 1}) {
            int open = 0, glass = 0;
            for (int ua = 1 - d; ua <= d - 1; ua += 2) {
                const std::uint8_t m = labelAt(vol, ua, ub, 1);
                if (m == kGlass) ++glass;
                else if (m == (ub < 0 ? kSand : kEmpty) && std::abs(ua) < d / 8) ++open;
            }
            EXPECT_EQ(open, d / 16) << "b = " << ub << "/" << d;
            EXPECT_GE(glass, 2 * (d / 32)) << "b = " << ub << "/" << d;  // a wall of 1/16 on each side
        }
    }
}

TEST(HourglassGlyph, CylinderRadiusFifteenSixteenthsAtNoMorph) {
    // v = 0: r = 15/16 = 120/128 for every |b| <= R; the wall is [112, 120]/128.
    const LabelVolume vol = voxelize(0.0f, 0.5f);
    for (int ub : {-101, -1, 1, 51, 111}) {
        SCOPED_TRACE("b = " + std::to_string(ub) + "/128");
        EXPECT_EQ(labelAt(vol, 119, ub, 1), kGlass);   // rho = 119.004
        EXPECT_EQ(labelAt(vol, 1, ub, -115), kGlass);  // rho = 115.004
        EXPECT_EQ(labelAt(vol, 113, ub, 1), kGlass);   // rho = 113.004
        EXPECT_EQ(labelAt(vol, 121, ub, 1), kEmpty);   // rho = 121.004
        EXPECT_EQ(labelAt(vol, 85, ub, 85), kEmpty);   // rho = 120.2
        EXPECT_NE(labelAt(vol, 111, ub, 1), kGlass);   // rho = 111.004: inside the wall
    }
}

TEST(HourglassGlyph, HalfMorphWaist) {
    // v = 0.5, b = 1/128: r = 15/16 - (13/32)(1 - (1/120)^2) = 68.003/128, inner 60.003/128.
    const LabelVolume vol = voxelize(0.5f, 0.5f);
    EXPECT_EQ(labelAt(vol, 67, 1, 1), kGlass);
    EXPECT_EQ(labelAt(vol, 61, 1, 1), kGlass);
    EXPECT_EQ(labelAt(vol, 69, 1, 1), kEmpty);
    EXPECT_EQ(labelAt(vol, 59, -1, 1), kSand);   // s = 0.5: h = 0, b = -1/128 is below
    EXPECT_EQ(labelAt(vol, 59, 1, 1), kEmpty);
}

TEST(HourglassGlyph, HeadAndFoot) {
    const LabelVolume vol = voxelize(0.0f, 1.0f);
    // on the axis: |b| >= 7/8 = 112/128 is head above, foot below
    for (int ub = 113; ub <= 127; ub += 2) {
        EXPECT_EQ(labelAt(vol, 1, ub, 1), kHead) << ub;
        EXPECT_EQ(labelAt(vol, 1, -ub, 1), kFoot) << ub;
    }
    // just below the head: s = 1 puts the sand top at 90/128, so b = 111/128 is empty glass inside
    EXPECT_EQ(labelAt(vol, 1, 111, 1), kEmpty);
    EXPECT_EQ(labelAt(vol, 1, -111, 1), kSand);
    // the rim: at b = 119/128, r = (120 + sqrt(63))/128 = 127.94/128
    EXPECT_EQ(labelAt(vol, 127, 119, 1), kHead);
    EXPECT_EQ(labelAt(vol, 1, -119, -127), kFoot);
    EXPECT_EQ(labelAt(vol, 127, 119, 127), kEmpty);
    // at b = 127/128 and b = 113/128: r = (120 + sqrt(15))/128 = 123.87/128
    EXPECT_EQ(labelAt(vol, 121, 127, 1), kHead);
    EXPECT_EQ(labelAt(vol, 125, 127, 1), kEmpty);
    EXPECT_EQ(labelAt(vol, 121, 113, 1), kHead);
    EXPECT_EQ(labelAt(vol, 125, 113, 1), kEmpty);
    EXPECT_EQ(labelAt(vol, -121, -127, 1), kFoot);
    EXPECT_EQ(labelAt(vol, -125, -127, 1), kEmpty);
}

TEST(HourglassGlyph, HeadAndFootDoNotDependOnTheMorph) {
    for (float v : {0.0f, 0.5f, 1.0f})
        for (float s : {0.0f, 1.0f}) {
            const LabelVolume vol = voxelize(v, s);
            EXPECT_EQ(labelAt(vol, 1, 113, 1), kHead);
            EXPECT_EQ(labelAt(vol, 127, 119, 1), kHead);
            EXPECT_EQ(labelAt(vol, 1, -113, 1), kFoot);
            EXPECT_EQ(labelAt(vol, 1, -127, -121), kFoot);
        }
}

TEST(HourglassGlyph, SandTopMovesWithSandHeight) {
    // h = -45/64 + (90/64) s = (-90 + 180 s)/128: s = 0 -> -90/128, s = 0.5 -> 0, s = 1 -> 90/128.
    struct Case {
        float s;
        int below, above;  // b numerators of the centres just below and just above h
    };
    for (float v : {0.0f, 0.5f})
        for (const Case& c : {Case{0.0f, -91, -89}, Case{0.5f, -1, 1}, Case{1.0f, 89, 91}}) {
            SCOPED_TRACE("v " + std::to_string(v) + " s " + std::to_string(c.s));
            const LabelVolume vol = voxelize(v, c.s);
            EXPECT_EQ(labelAt(vol, 1, c.below, 1), kSand);
            EXPECT_EQ(labelAt(vol, -1, c.below, -1), kSand);
            EXPECT_EQ(labelAt(vol, 1, c.above, 1), kEmpty);
            EXPECT_EQ(labelAt(vol, 1, -111, 1), kSand);  // sand always fills from the bottom of the glass
            EXPECT_EQ(labelAt(vol, 1, 111, 1), kEmpty);
        }
}

TEST(HourglassGlyph, MoreSandMoreSandVoxels) {
    std::size_t previous = 0;
    for (float s : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
        const std::size_t sand = voxelize(0.3f, s, 48).count(kSand);
        EXPECT_GT(sand, previous) << s;
        previous = sand;
    }
}

TEST(HourglassGlyph, SolidOfRevolution) {
    const int d = 33;
    const LabelVolume vol = voxelize(0.6f, 0.3f, d);
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i) {
                ASSERT_EQ(vol.at(i, j, k), vol.at(k, j, i));
                ASSERT_EQ(vol.at(i, j, k), vol.at(d - 1 - i, j, k));
                ASSERT_EQ(vol.at(i, j, k), vol.at(i, j, d - 1 - k));
            }
}

TEST(HourglassGlyph, SandRunsThroughTheWaist) {
    // v = 1, s = 0.5: the sand top is at b = 0, so the sand reaches up into the waist's opening; with
    // s = 0 it stays in the lower bulb and the waist is open and empty.
    const LabelVolume half = voxelize(1.0f, 0.5f), none = voxelize(1.0f, 0.0f);
    EXPECT_EQ(labelAt(half, 1, -1, 1), kSand);
    EXPECT_EQ(labelAt(half, 1, 1, 1), kEmpty);
    EXPECT_EQ(labelAt(none, 1, -1, 1), kEmpty);
    EXPECT_EQ(labelAt(none, 1, 101, 1), kEmpty);
    EXPECT_EQ(labelAt(none, 1, -101, 1), kSand);
}
