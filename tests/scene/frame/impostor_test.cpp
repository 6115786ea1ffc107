// Impostors (DESIGN 10): what a texel holds is what the ray through it meets, front to back.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <memory>

#include "vol/glyphs/glyph_type.h"
#include "vol/scene/frame/impostor.h"
#include "vol/slicing/shading/shading.h"

namespace vol {
namespace {

std::shared_ptr<const ShadingVolume> shadingOf(LabelVolume v) {
    return std::make_shared<const ShadingVolume>(std::make_shared<const LabelVolume>(std::move(v)));
}

// A cube of material 1 filling the inner half of the volume ([-0.5, 0.5]^3).
LabelVolume innerCube(int d) {
    LabelVolume v(d);
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i)
                if (std::abs(voxelCentre(i, d)) < 0.5 && std::abs(voxelCentre(j, d)) < 0.5 && std::abs(voxelCentre(k, d)) < 0.5) v.set(i, j, k, 1);
    return v;
}

float thickness(const ImpostorTexel& t, int s) { return t.thickness[static_cast<std::size_t>(s)] / ImpostorTexel::kThicknessScale; }

TEST(Impostor, ACubeSeenFaceOnIsOneSegmentAsThickAsTheCube) {
    const auto vol = shadingOf(innerCube(32));
    const Impostor im = makeImpostor(*vol, {0, 0, 1}, {0, 1, 0}, 16, Shading::Lambert);
    EXPECT_EQ(im.size, 16);
    EXPECT_NEAR(im.extent, 1.0f, 1e-6f);  // looking along c, the cube spans [-1, 1] across
    EXPECT_NEAR(glm::dot(glm::cross(im.right, im.up), im.direction), -1.0f, 1e-6f);
    const float unit = 1.0f / shading::referenceSpacing();  // reference spacings per glyph unit
    int inside = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const ImpostorTexel& t = im.texel(x, y);
            const bool centre = x >= 5 && x <= 10 && y >= 5 && y <= 10;  // texel centres inside [-0.5, 0.5]^2
            const bool outside = x <= 3 || x >= 12 || y <= 3 || y >= 12;
            if (outside) {
                EXPECT_EQ(t.segments, 0) << x << "," << y;
            }
            if (!centre) continue;
            ++inside;
            ASSERT_EQ(t.segments, 1) << x << "," << y;
            EXPECT_EQ(t.material[0], 1);
            EXPECT_NEAR(thickness(t, 0), 1.0f * unit, 0.5f);  // one glyph unit deep
            EXPECT_GT(t.intensity[0][2], 240);                // the front face looks at the viewer
        }
    EXPECT_EQ(inside, 36);
    EXPECT_EQ(im.occupied.minX, 4);
    EXPECT_EQ(im.occupied.maxX, 11);
    // Along a diagonal the middle rays cross the cube nearly corner to corner: almost sqrt(3) units (the
    // texel centres lie a little off the diagonal), more than any face-on ray.
    const Impostor diag = makeImpostor(*vol, glm::normalize(glm::vec3(1, 1, 1)), {0, 1, 0}, 32, Shading::None);
    const ImpostorTexel& mid = diag.texel(16, 16);
    ASSERT_EQ(mid.segments, 1);
    EXPECT_GT(thickness(mid, 0), 0.85f * 1.732f * unit);
    EXPECT_LE(thickness(mid, 0), 1.732f * unit + 0.5f);
    EXPECT_EQ(mid.intensity[0][0], 255);  // unshaded
}

// A glyph filling its whole cube, seen face on, fills the image to its edges: the occupied rectangle
// is every texel, the first column and row included (drawing skips what lies outside it).
TEST(Impostor, AFullCubeSeenFaceOnOccupiesTheWholeImage) {
    const int d = 16;
    LabelVolume full(d);
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i) full.set(i, j, k, 1);
    const auto vol = shadingOf(std::move(full));
    const Impostor im = makeImpostor(*vol, {0, 0, 1}, {0, 1, 0}, 16, Shading::None);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) ASSERT_EQ(im.texel(x, y).segments, 1) << x << "," << y;
    EXPECT_EQ(im.occupied.minX, 0);
    EXPECT_EQ(im.occupied.maxX, 15);
    EXPECT_EQ(im.occupied.minY, 0);
    EXPECT_EQ(im.occupied.maxY, 15);
}

// Depth grading in an impostor is the slices' own (slicer: plane n of N at (n + 1) / N, the nearest the
// brightest): a thin slab near the viewer is bright, the same slab at the back dark, each at the grade
// of its depth along the view, (L - t) / 2L.
TEST(Impostor, DepthGradingIsBrightInFrontAsInTheSlices) {
    auto slab = [](int d, double c0, double c1) {
        LabelVolume v(d);
        for (int k = 0; k < d; ++k)
            for (int j = 0; j < d; ++j)
                for (int i = 0; i < d; ++i)
                    if (voxelCentre(k, d) > c0 && voxelCentre(k, d) < c1 && std::abs(voxelCentre(i, d)) < 0.5 && std::abs(voxelCentre(j, d)) < 0.5)
                        v.set(i, j, k, 1);
        return v;
    };
    // looking along +c from the c = -1 side: the viewer's side is c < 0
    const Impostor front = makeImpostor(*shadingOf(slab(32, -0.7, -0.5)), {0, 0, 1}, {0, 1, 0}, 16, Shading::DepthGrading);
    const Impostor back = makeImpostor(*shadingOf(slab(32, 0.5, 0.7)), {0, 0, 1}, {0, 1, 0}, 16, Shading::DepthGrading);
    const ImpostorTexel &f = front.texel(8, 8), &b = back.texel(8, 8);
    ASSERT_EQ(f.segments, 1);
    ASSERT_EQ(b.segments, 1);
    EXPECT_NEAR(f.intensity[0][2], 255.0 * (1.0 + 0.6) / 2.0, 12.0);  // t = -0.6 of L = 1
    EXPECT_NEAR(b.intensity[0][2], 255.0 * (1.0 - 0.6) / 2.0, 12.0);  // t = +0.6
    EXPECT_GT(f.intensity[0][2], b.intensity[0][2] + 100);
}

TEST(Impostor, AnHourglassSeenFromTheSideHasGlassSandGlass) {
    const GlyphType& h = *findGlyphType("hourglass");
    const auto vol = shadingOf(h.voxelize({.shape = 0.0f, .sand = 0.5f}, 64));  // a cylinder half full of sand
    const Impostor im = makeImpostor(*vol, {0, 0, 1}, {0, 1, 0}, 32, Shading::Lambert);
    // Through the middle of the lower half: the front wall, the sand, the back wall.
    const ImpostorTexel& low = im.texel(16, 22);
    ASSERT_EQ(low.segments, 3);
    EXPECT_EQ(low.material[0], 1);  // glass
    EXPECT_EQ(low.material[1], 2);  // sand
    EXPECT_EQ(low.material[2], 1);
    EXPECT_GT(thickness(low, 1), 8.0f * thickness(low, 0));
    // Through the empty upper half: only the two walls.
    const ImpostorTexel& high = im.texel(16, 10);
    ASSERT_EQ(high.segments, 2);
    EXPECT_EQ(high.material[0], 1);
    EXPECT_EQ(high.material[1], 1);
    // The size the level of detail picks: texels no larger than pixels.
    EXPECT_EQ(impostorSizeFor(4.0f), 8);
    EXPECT_EQ(impostorSizeFor(5.0f), 16);
    EXPECT_EQ(impostorSizeFor(30.0f), 64);
    EXPECT_EQ(impostorResolution(8, 128), 32);
    EXPECT_EQ(impostorResolution(64, 128), 64);
    EXPECT_EQ(impostorResolution(64, 48), 48);
}

}  // namespace
}  // namespace vol
