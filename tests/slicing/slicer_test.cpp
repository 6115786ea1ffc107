#include "vol/slicing/slicer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <string>

#include "vol/glyphs/glyph_type.h"
#include "vol/glyphs/hourglass.h"

namespace vol {
namespace {

std::shared_ptr<const LabelVolume> hourglassVolume(int d) {
    return std::make_shared<const LabelVolume>(findGlyphType("hourglass")->voxelize({.shape = 0.6f, .sand = 0.4f}, d));
}

TEST(Slicer, TexelsHoldTheVolumeLabelAtTheirCentre) {
    auto labels = hourglassVolume(48);
    const ShadingVolume vol(labels);
    const glm::vec3 n = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
    const SliceStack st = sliceVolume(vol, n, {.planes = 12, .textureSize = 40, .shading = Shading::Lambert, .slabSamples = 1});
    ASSERT_EQ(st.polygons.size(), 12u);
    ASSERT_EQ(st.texels.size(), 12u * 40 * 40);
    std::size_t occupied = 0, boundary = 0;
    for (std::size_t p = 0; p < st.polygons.size(); ++p)
        for (int y = 0; y < 40; ++y)
            for (int x = 0; x < 40; ++x) {
                const glm::vec3 c = texelCentre(st.polygons[p], x, y, 40);
                const std::uint8_t expected = labels->sampleNearest(c.x, c.y, c.z);
                if (st.texel(p, x, y).material != expected) {
                    // Only a centre on a voxel face (within float rounding) may land in the neighbour.
                    const glm::vec3 v = (c + 1.0f) * 24.0f;
                    const glm::vec3 off = glm::abs(v - glm::round(v));
                    EXPECT_LT(std::min({off.x, off.y, off.z}), 1e-4f) << p << " " << x << " " << y;
                    ++boundary;
                }
                if (st.texel(p, x, y).material) {
                    ++occupied;
                    EXPECT_EQ(st.texel(p, x, y).coverage, 255);
                } else {
                    EXPECT_EQ(st.texel(p, x, y).coverage, 0);
                }
            }
    EXPECT_GT(occupied, 1000u);
    EXPECT_LT(boundary, 20u);
}

TEST(Slicer, LambertIntensityFacesTheViewer) {
    // Seen from above (n = -b), the top face of the head faces the viewer: bright; seen from the
    // side, the same top face is edge-on.
    auto labels = hourglassVolume(64);
    const ShadingVolume vol(labels);
    const SliceStack top = sliceVolume(vol, {0, -1, 0}, {.planes = 64, .textureSize = 64, .shading = Shading::Lambert});
    // Per texel column, the front-most (last) plane that holds head material: the top face.
    int bright = 0, total = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (std::size_t p = top.polygons.size(); p-- > 0;) {
                const SliceTexel& t = top.texel(p, x, y);
                if (t.material == 0) continue;
                if (t.material == HourglassGlyph::Head) ++total, bright += t.intensity > 200;
                break;
            }
    ASSERT_GT(total, 1000);
    EXPECT_GT(bright, total * 8 / 10);
    // From the side (n = +c) the head's front is its rim, whose normal turns from the viewer
    // towards the sides: far fewer texels face the viewer fully.
    const SliceStack side = sliceVolume(vol, {0, 0, 1}, {.planes = 64, .textureSize = 64, .shading = Shading::Lambert});
    int sideBright = 0, sideTotal = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (std::size_t p = side.polygons.size(); p-- > 0;) {
                const SliceTexel& t = side.texel(p, x, y);
                if (t.material == 0) continue;
                if (t.material == HourglassGlyph::Head) ++sideTotal, sideBright += t.intensity > 250;
                break;
            }
    ASSERT_GT(sideTotal, 0);
    EXPECT_LT(sideBright, sideTotal / 2);
}

TEST(Slicer, DepthGradingBrightensTowardsTheViewer) {
    auto labels = hourglassVolume(32);
    const ShadingVolume vol(labels);
    const SliceStack st = sliceVolume(vol, {0, 0, 1}, {.planes = 8, .textureSize = 16, .shading = Shading::DepthGrading});
    auto someIntensity = [&](std::size_t p) {
        for (const SliceTexel* t = &st.texel(p, 0, 0); t != &st.texel(p, 0, 0) + 256; ++t)
            if (t->material) return static_cast<int>(t->intensity);
        return -1;
    };
    EXPECT_LT(someIntensity(1), someIntensity(6));  // plane 0 is the back
    EXPECT_EQ(someIntensity(7), 255);               // s = n / N at the front
}

TEST(Slicer, SlabIntegrationCatchesThinWallsBetweenPlanes) {
    // A single voxel layer between two planes is missed by plain slicing and caught by the slab.
    auto labels = std::make_shared<LabelVolume>(16);
    for (int i = 0; i < 16; ++i)
        for (int j = 0; j < 16; ++j) labels->set(i, j, 11, 1);  // layer at c in [0.375, 0.5)
    const ShadingVolume vol(labels);
    auto occupiedTexels = [&](int slab) {
        const SliceStack st = sliceVolume(vol, {0, 0, 1}, {.planes = 4, .textureSize = 8, .shading = Shading::None, .slabSamples = slab});
        int n = 0;
        for (const SliceTexel& t : st.texels) n += t.material != 0;
        return n;
    };
    EXPECT_EQ(occupiedTexels(1), 0);  // planes at c = +-0.75, +-0.25 miss the layer
    EXPECT_EQ(occupiedTexels(8), 64);
}

TEST(Slicer, ASlabReachesTowardsTheViewerAndItsFrontMostMaterialWins) {
    // Looking along +c (planes farthest along +c first, the viewer on the -c side): 4 planes at
    // c = +0.75, +0.25, -0.25, -0.75, each slab reaching 0.5 towards the viewer.
    auto labels = std::make_shared<LabelVolume>(16);
    auto layer = [&](int k, std::uint8_t label) {
        for (int i = 0; i < 16; ++i)
            for (int j = 0; j < 16; ++j) labels->set(i, j, k, label);
    };
    layer(9, 1);  // c in [0.125, 0.25): just in front of the plane at +0.25
    const auto materials = [&](const LabelVolume& v) {
        const ShadingVolume vol(std::make_shared<const LabelVolume>(v));
        const SliceStack st = sliceVolume(vol, {0, 0, 1}, {.planes = 4, .textureSize = 8, .shading = Shading::None, .slabSamples = 8});
        std::vector<int> m;
        for (std::size_t p = 0; p < st.polygons.size(); ++p) m.push_back(st.texel(p, 4, 4).material);
        return m;
    };
    // The layer shows in the plane it lies in front of (index 1), not in the one behind it (index 0),
    // nor in the one in front (index 2), whose slab starts at -0.25.
    EXPECT_EQ(materials(*labels), (std::vector<int>{0, 1, 0, 0}));
    // A second material nearer the viewer in the same slab (c in [0, 0.125)) wins that plane.
    layer(8, 2);
    EXPECT_EQ(materials(*labels), (std::vector<int>{0, 2, 0, 0}));
    // Looking the other way (-c; planes at c = -0.75, -0.25, +0.25, +0.75, slabs reaching towards +c):
    // both layers fall in the slab of the plane at c = -0.25, where material 1 is now the front-most.
    const ShadingVolume vol(std::make_shared<const LabelVolume>(*labels));
    const SliceStack back = sliceVolume(vol, {0, 0, -1}, {.planes = 4, .textureSize = 8, .shading = Shading::None, .slabSamples = 8});
    std::vector<int> m;
    for (std::size_t p = 0; p < back.polygons.size(); ++p) m.push_back(back.texel(p, 4, 4).material);
    EXPECT_EQ(m, (std::vector<int>{0, 1, 0, 0}));
}

TEST(Slicer, AxisStacksAreAxisAlignedAndUnshaded) {
    auto labels = hourglassVolume(32);
    const ShadingVolume vol(labels);
    for (int axis = 0; axis < 3; ++axis) {
        const SliceStack st = axisStack(vol, axis, {.planes = 10, .textureSize = 16});
        ASSERT_EQ(st.polygons.size(), 10u);
        EXPECT_EQ(st.shading, Shading::None);
        for (const SlicePolygon& p : st.polygons) EXPECT_EQ(p.count, 4);
        for (const SliceTexel& t : st.texels)
            if (t.material) {
                EXPECT_EQ(t.intensity, 255);
            }
    }
}

// Checks one stack's occupied rectangles against its texels, and its footprints against both.
void expectFootprintsCoverTheOccupiedTexels(const SliceStack& st, const std::string& what) {
    const int s = st.textureSize;
    ASSERT_EQ(st.occupied.size(), st.polygons.size()) << what;
    ASSERT_EQ(st.footprints.size(), st.polygons.size()) << what;
    for (std::size_t i = 0; i < st.polygons.size(); ++i) {
        const SlicePolygon& p = st.polygons[i];
        TexelBounds expected;
        for (int y = 0; y < s; ++y)
            for (int x = 0; x < s; ++x)
                if (st.texel(i, x, y).material) expected.addRun(y, x, x);
        const TexelBounds& b = st.occupied[i];
        EXPECT_EQ(b.minX, expected.minX) << what << " slice " << i;
        EXPECT_EQ(b.maxX, expected.maxX) << what << " slice " << i;
        EXPECT_EQ(b.minY, expected.minY) << what << " slice " << i;
        EXPECT_EQ(b.maxY, expected.maxY) << what << " slice " << i;
        const SliceFootprint& f = st.footprints[i];
        if (expected.empty()) {
            EXPECT_EQ(f.count, 0) << what << " slice " << i;
            continue;
        }
        ASSERT_EQ(f.count, 4) << what << " slice " << i;
        // In texel units of the slice texture: the rectangle holds every occupied texel's square, lies
        // inside the texture, and reaches at most the quarter-texel margin beyond the occupied texels.
        float u0 = 1e30f, u1 = -1e30f, v0 = 1e30f, v1 = -1e30f;
        for (const glm::vec3& q : f.vertices) {
            EXPECT_NEAR(glm::dot(q, st.direction), p.offset, 1e-5f) << what << ": footprint off the plane";
            const glm::vec3 rel = q - p.origin;
            const float u = glm::dot(rel, p.axisX) / glm::dot(p.axisX, p.axisX) * s, v = glm::dot(rel, p.axisY) / glm::dot(p.axisY, p.axisY) * s;
            u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
        }
        constexpr float eps = 1e-3f;
        EXPECT_LE(u0, b.minX + eps) << what << " slice " << i;
        EXPECT_GE(u1, b.maxX + 1 - eps) << what << " slice " << i;
        EXPECT_LE(v0, b.minY + eps) << what << " slice " << i;
        EXPECT_GE(v1, b.maxY + 1 - eps) << what << " slice " << i;
        EXPECT_GE(u0, std::max(0.0f, b.minX - 0.25f) - eps) << what << " slice " << i;
        EXPECT_LE(u1, std::min<float>(s, b.maxX + 1.25f) + eps) << what << " slice " << i;
        EXPECT_GE(v0, std::max(0.0f, b.minY - 0.25f) - eps) << what << " slice " << i;
        EXPECT_LE(v1, std::min<float>(s, b.maxY + 1.25f) + eps) << what << " slice " << i;
    }
}

TEST(Slicer, FootprintsHoldEveryOccupiedTexelAndLittleMore) {
    auto labels = hourglassVolume(48);
    const ShadingVolume vol(labels);
    for (const glm::vec3& dir : {glm::vec3(0.3f, -0.5f, 0.8f), glm::vec3(1, 0, 0), glm::vec3(-0.2f, 0.9f, 0.1f)})
        for (int slab : {1, 3}) {
            const SliceStack st = sliceVolume(vol, glm::normalize(dir), {.planes = 12, .textureSize = 40, .shading = Shading::Lambert, .slabSamples = slab});
            expectFootprintsCoverTheOccupiedTexels(st, "slab " + std::to_string(slab));
        }
    for (int axis = 0; axis < 3; ++axis) expectFootprintsCoverTheOccupiedTexels(axisStack(vol, axis, {.planes = 10, .textureSize = 16}), "axis");
}

TEST(Slicer, FootprintShrinksToTheOccupiedPartAndVanishesWithoutIt) {
    // One occupied voxel block near a corner: the slices through it have a footprint far smaller than
    // their polygon, and the slices missing it have none.
    auto labels = std::make_shared<LabelVolume>(16);
    for (int i = 2; i < 5; ++i)
        for (int j = 10; j < 13; ++j)
            for (int k = 0; k < 16; k += 4) labels->set(i, j, k, 1);
    const ShadingVolume vol(labels);
    const SliceStack st = sliceVolume(vol, {0, 0, 1}, {.planes = 16, .textureSize = 32, .shading = Shading::None, .slabSamples = 1});
    expectFootprintsCoverTheOccupiedTexels(st, "block");
    int drawn = 0;
    for (std::size_t i = 0; i < st.polygons.size(); ++i) {
        if (st.footprints[i].count == 0) continue;
        ++drawn;
        EXPECT_LT(footprintArea(st.footprints[i]), 0.06f * polygonArea(st.polygons[i]));  // 3 x 3 of 16 x 16 voxels, and the margin
    }
    EXPECT_EQ(drawn, 4);  // the layers k = 0, 4, 8, 12
}

// Shared bricks (a brick stored once however often it repeats) change nothing a voxel reads, nor any
// slice made from the volume, bit for bit; they only take less memory.
TEST(ShadingVolume, SharedBricksReadAndSliceAsEveryBrickStored) {
    for (const char* type : {"cross", "diamond", "hourglass"})
        for (int d : {37, 64}) {
            SCOPED_TRACE(std::string(type) + " d=" + std::to_string(d));
            const LabelVolume labels = findGlyphType(type)->voxelize({.shape = 0.6f, .sand = 0.4f}, d);
            const ShadingVolume shared(labels), dense(labels, false);
            EXPECT_EQ(dense.storedBricks(), dense.bricks());
            EXPECT_LT(shared.storedBricks(), shared.bricks());
            EXPECT_LT(shared.bytes(), dense.denseBytes());
            for (int k = 0; k < d; ++k)
                for (int j = 0; j < d; ++j)
                    for (int i = 0; i < d; ++i) {
                        ASSERT_EQ(shared.voxel(shared.brickIndex(i, j, k)), dense.voxel(dense.brickIndex(i, j, k)));
                        ASSERT_EQ(shared.label(i, j, k), labels.at(i, j, k));
                    }
            for (const glm::vec3& dir : {glm::vec3(0.3f, -0.5f, 0.8f), glm::vec3(0, 0, 1), glm::vec3(-0.7f, 0.1f, 0.2f)}) {
                const SliceSettings st{.planes = 9, .textureSize = 48, .shading = Shading::Lambert, .slabSamples = 2};
                const SliceStack a = sliceVolume(shared, glm::normalize(dir), st), b = sliceVolume(dense, glm::normalize(dir), st);
                ASSERT_EQ(a.texels.size(), b.texels.size());
                EXPECT_TRUE(std::equal(a.texels.begin(), a.texels.end(), b.texels.begin(), [](const SliceTexel& x, const SliceTexel& y) {
                    return x.material == y.material && x.intensity == y.intensity && x.coverage == y.coverage;
                }));
            }
            for (int axis = 0; axis < 3; ++axis) {
                const SliceSettings st{.planes = 8, .textureSize = 32, .shading = Shading::None};
                const SliceStack a = axisStack(shared, axis, st), b = axisStack(dense, axis, st);
                EXPECT_TRUE(std::equal(a.texels.begin(), a.texels.end(), b.texels.begin(), [](const SliceTexel& x, const SliceTexel& y) {
                    return x.material == y.material && x.intensity == y.intensity && x.coverage == y.coverage;
                }));
            }
        }
}

// How far empty space reaches round each brick (what a ray may step over at once) is each brick's
// Chebyshev distance to the nearest brick with material, counted by brute force here: so that the cube
// of 2r - 1 bricks round it holds no material and one brick r away does (or the volume ends).
TEST(ShadingVolume, EmptyReachIsTheDistanceToTheNearestBrickWithMaterial) {
    auto check = [](const LabelVolume& labels) {
        const ShadingVolume vol(labels);
        const int n = (labels.dim() + 3) / 4;
        std::vector<glm::ivec3> full;
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    bool any = false;
                    for (int z = 4 * k; z < std::min(labels.dim(), 4 * k + 4); ++z)
                        for (int y = 4 * j; y < std::min(labels.dim(), 4 * j + 4); ++y)
                            for (int x = 4 * i; x < std::min(labels.dim(), 4 * i + 4); ++x) any |= labels.at(x, y, z) != 0;
                    EXPECT_EQ(vol.emptyBrick(i, j, k), !any);
                    if (any) full.emplace_back(i, j, k);
                }
        int reached = 0;
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    int nearest = n;
                    for (const glm::ivec3& f : full) nearest = std::min(nearest, std::max({std::abs(f.x - i), std::abs(f.y - j), std::abs(f.z - k)}));
                    if (vol.emptyReach(i, j, k) != nearest) {
                        ADD_FAILURE() << "brick " << i << "," << j << "," << k << ": reach " << vol.emptyReach(i, j, k) << ", nearest " << nearest;
                        return -1;
                    }
                    reached = std::max(reached, nearest);
                }
        return reached;
    };
    for (const char* type : {"cross", "diamond", "hourglass"}) {
        SCOPED_TRACE(type);
        EXPECT_GE(check(findGlyphType(type)->voxelize({.shape = 0.6f, .sand = 0.4f}, 64)), 2);  // reaches beyond one brick
    }
    LabelVolume one(30);  // one voxel of material, bricks cut at the volume's edge
    one.set(29, 2, 17, 1);
    EXPECT_EQ(check(one), 7);
    EXPECT_EQ(check(LabelVolume(16)), 4);  // nothing: the side
}

}  // namespace
}  // namespace vol
