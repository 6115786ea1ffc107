// LabelVolume layout and sampling, and the reduced-form primitives (RadiusTable, decode) on
// hand-built slices.
#include <gtest/gtest.h>

#include "vol/volume/label_volume.h"
#include "vol/volume/reduced_form.h"

using vol::LabelVolume;
using vol::ReducedForm;

TEST(LabelVolume, EmptyOnConstruction) {
    const LabelVolume v(5);
    EXPECT_EQ(v.dim(), 5);
    EXPECT_EQ(v.voxelCount(), 125u);
    EXPECT_EQ(v.bytes(), 125u);
    EXPECT_EQ(v.count(0), 125u);
}

TEST(LabelVolume, IndexIsIFastestThenJThenK) {
    LabelVolume v(4);
    v.set(1, 0, 0, 7);
    v.set(0, 1, 0, 8);
    v.set(0, 0, 1, 9);
    v.set(3, 2, 1, 5);
    EXPECT_EQ(v.data()[1], 7);
    EXPECT_EQ(v.data()[4], 8);
    EXPECT_EQ(v.data()[16], 9);
    EXPECT_EQ(v.index(3, 2, 1), 3u + 4u * (2u + 4u * 1u));
    EXPECT_EQ(v.at(3, 2, 1), 5);
    EXPECT_EQ(v.count(5), 1u);
    EXPECT_EQ(v.count(0), 60u);
}

TEST(LabelVolume, VoxelCentres) {
    EXPECT_EQ(vol::centreTimesD(0, 4), -3);
    EXPECT_EQ(vol::centreTimesD(3, 4), 3);
    EXPECT_EQ(vol::centreTimesD(1, 3), 0);
    EXPECT_DOUBLE_EQ(vol::voxelCentre(0, 4), -0.75);
    EXPECT_DOUBLE_EQ(vol::voxelCentre(2, 4), 0.25);
    EXPECT_DOUBLE_EQ(vol::voxelCentre(63, 64), 63.0 / 64.0);
    EXPECT_EQ(vol::halfIndex(0, 4), 1);
    EXPECT_EQ(vol::halfIndex(1, 4), 0);
    EXPECT_EQ(vol::halfIndex(2, 4), 0);
    EXPECT_EQ(vol::halfIndex(3, 4), 1);
    EXPECT_EQ(vol::halfIndex(0, 3), 1);
    EXPECT_EQ(vol::halfIndex(1, 3), 0);
    EXPECT_EQ(vol::halfIndex(2, 3), 1);
}

TEST(LabelVolume, SampleNearest) {
    LabelVolume v(4);  // voxel i covers a in [-1 + i/2, -1 + (i+1)/2)
    v.set(0, 2, 3, 6);
    EXPECT_EQ(v.sampleNearest(-0.9f, 0.1f, 0.6f), 6);
    EXPECT_EQ(v.sampleNearest(-0.6f, 0.4f, 0.9f), 6);
    EXPECT_EQ(v.sampleNearest(-0.4f, 0.1f, 0.6f), 0);
    // outside the cube
    v.set(3, 3, 3, 2);
    EXPECT_EQ(v.sampleNearest(0.9f, 0.9f, 0.9f), 2);
    EXPECT_EQ(v.sampleNearest(1.1f, 0.9f, 0.9f), 0);
    EXPECT_EQ(v.sampleNearest(0.9f, -1.1f, 0.9f), 0);
}

TEST(LabelVolume, Equality) {
    LabelVolume a(3), b(3);
    EXPECT_TRUE(a == b);
    b.set(2, 2, 2, 1);
    EXPECT_FALSE(a == b);
    EXPECT_FALSE(a == LabelVolume(4));
}

TEST(RadiusTable, DistinctSquaredRadiiEvenResolution) {
    // d = 4: |u| in {1, 3}: u_a^2 + u_c^2 in {2, 10, 18}
    const vol::RadiusTable t(4);
    EXPECT_EQ(t.half(), 2);
    EXPECT_EQ(t.radii(), (std::vector<std::uint32_t>{2, 10, 18}));
    EXPECT_EQ(t.column(0, 0), 0);
    EXPECT_EQ(t.column(0, 1), 1);
    EXPECT_EQ(t.column(1, 0), 1);
    EXPECT_EQ(t.column(1, 1), 2);
}

TEST(RadiusTable, DistinctSquaredRadiiOddResolution) {
    // d = 5: |u| in {0, 2, 4}: {0, 4, 8, 16, 20, 32}
    const vol::RadiusTable t(5);
    EXPECT_EQ(t.half(), 3);
    EXPECT_EQ(t.radii(), (std::vector<std::uint32_t>{0, 4, 8, 16, 20, 32}));
    EXPECT_EQ(t.column(2, 1), 4);  // 16 + 4 = 20
    EXPECT_EQ(t.column(0, 2), 3);  // 0 + 16
}

TEST(RadiusTable, RepeatedSumsShareAColumn) {
    // d = 10: |u| odd up to 9; 1 + 49 = 25 + 25 = 50
    const vol::RadiusTable t(10);
    EXPECT_EQ(t.column(0, 3), t.column(2, 2));
    EXPECT_NE(t.column(0, 3), t.column(1, 3));
}

TEST(RadiusTable, SharedPerResolution) {
    EXPECT_EQ(vol::RadiusTable::get(12).get(), vol::RadiusTable::get(12).get());
    EXPECT_NE(vol::RadiusTable::get(12).get(), vol::RadiusTable::get(13).get());
    EXPECT_EQ(vol::RadiusTable::get(12)->dim(), 12);
}

TEST(ReducedFormDecode, ThreePlaneAndOnAHandBuiltSlice) {
    // d = 4, half 2; slice rows y, columns x: [[1, 2], [2, 0]].
    ReducedForm f{.symmetry = vol::Symmetry::ThreePlaneAnd, .d = 4, .width = 2, .height = 2, .slice = {1, 2, 2, 0}};
    const LabelVolume v = vol::decode(f);
    // voxel (i,j,k) -> half indices; label = 0 if any of at(hi,hj), at(hi,hk), at(hj,hk) is 0, else their max
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                const int hi = vol::halfIndex(i, 4), hj = vol::halfIndex(j, 4), hk = vol::halfIndex(k, 4);
                const int ones = hi + hj + hk;  // each half index is 0 or 1
                const int expected = ones == 0 ? 1 : ones == 1 ? 2 : 0;
                ASSERT_EQ(v.at(i, j, k), expected) << i << j << k;
            }
}

TEST(ReducedFormDecode, RevolutionOnAHandBuiltSlice) {
    // d = 4: radii {2, 10, 18}; slice rows j, columns radius: row j holds labels j*3 + column
    ReducedForm f{.symmetry = vol::Symmetry::Revolution, .d = 4, .width = 3, .height = 4, .slice = {}};
    for (int j = 0; j < 4; ++j)
        for (int x = 0; x < 3; ++x) f.slice.push_back(static_cast<std::uint8_t>(j * 3 + x));
    const LabelVolume v = vol::decode(f);
    EXPECT_EQ(v.at(1, 0, 2), 0);   // |u| = 1, 1: radius column 0, row 0
    EXPECT_EQ(v.at(0, 2, 1), 7);   // |u| = 3, 1: column 1, row 2
    EXPECT_EQ(v.at(3, 3, 0), 11);  // |u| = 3, 3: column 2, row 3
    EXPECT_EQ(v.at(2, 1, 3), 4);   // |u| = 1, 3: column 1, row 1
    const auto radii = vol::RadiusTable::get(4);
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) ASSERT_EQ(vol::decodeVoxel(f, radii.get(), i, j, k), v.at(i, j, k));
}
