#include "vol/slicing/slice_plane.h"
#include "vol/slicing/shading/ray_cube.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <random>
#include <vector>

namespace vol {
namespace {

std::vector<glm::vec3> testDirections() {
    std::vector<glm::vec3> dirs = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {1, 1, 0}, {0, 1, -1},
                                   {1, 1, 1}, {-1, 1, 1}, {1, -2, 3}, {0.3f, 0.2f, -0.9f}};
    std::mt19937 rng(7);
    std::normal_distribution<float> g;
    for (int i = 0; i < 200; ++i) dirs.emplace_back(g(rng), g(rng), g(rng));
    for (auto& d : dirs) d = glm::normalize(d);
    return dirs;
}

// Area of the section of [-1,1]^3 by n.x = t, from the derivative of the cut-off volume
// (inclusion-exclusion over the cube's vertices); valid when no component of n is ~0.
double analyticArea(glm::dvec3 n, double t) {
    n = glm::abs(n);  // reflecting an axis maps the cube to itself
    const double tp = t + n.x + n.y + n.z;  // shift the cube to [0,2]^3
    double sum = 0;
    for (int v = 0; v < 8; ++v) {
        const glm::dvec3 corner((v & 1) ? 2 : 0, (v & 2) ? 2 : 0, (v & 4) ? 2 : 0);
        const double r = std::max(0.0, tp - glm::dot(n, corner));
        const int bits = (v & 1) + ((v >> 1) & 1) + ((v >> 2) & 1);
        sum += (bits % 2 ? -1.0 : 1.0) * r * r;
    }
    return sum / (2.0 * n.x * n.y * n.z);
}

TEST(SlicePlane, SupportExtentIsSumOfAbsoluteComponents) {
    EXPECT_FLOAT_EQ(supportExtent({1, 0, 0}), 1.0f);
    EXPECT_NEAR(supportExtent(glm::normalize(glm::vec3(1, 1, 1))), std::sqrt(3.0f), 1e-6f);
    EXPECT_NEAR(supportExtent(glm::normalize(glm::vec3(-1, 1, 0))), std::sqrt(2.0f), 1e-6f);
    // negative components count by their size (the cube's farthest corner along n)
    EXPECT_NEAR(supportExtent(glm::normalize(glm::vec3(1, -2, -2))), 5.0f / 3.0f, 1e-6f);
    EXPECT_FLOAT_EQ(supportExtent({0, 0, -1}), 1.0f);
}

TEST(SlicePlane, OffsetsWithNegativeComponentsSpanTheCubeBackToFront) {
    for (const glm::vec3 n : {glm::vec3(0, 0, -1), glm::normalize(glm::vec3(0.3f, -0.4f, -0.8f)), glm::normalize(glm::vec3(-1, -1, -1))}) {
        const auto t = planeOffsets(n, 8);
        const float L = supportExtent(n);
        ASSERT_EQ(t.size(), 8u);
        EXPECT_NEAR(t.front(), L - L / 8, 1e-5f);  // half a spacing inside the farthest corner
        EXPECT_NEAR(t.back(), -L + L / 8, 1e-5f);
        // every plane cuts the cube: the corner farthest along n lies beyond it, the nearest before it
        for (float o : t) {
            float far = -1e9f, nearest = 1e9f;
            for (int c = 0; c < 8; ++c) {
                const glm::vec3 p((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
                far = std::max(far, glm::dot(n, p)), nearest = std::min(nearest, glm::dot(n, p));
            }
            EXPECT_GT(far, o);
            EXPECT_LT(nearest, o);
            EXPECT_GE(cutCube(n, o).count, 3);
        }
    }
}

TEST(SlicePlane, RaysAreClippedToTheCube) {
    float t0 = -10.0f, t1 = 10.0f;
    ASSERT_TRUE(clipRayToCube({-3, 0.5f, 0}, {2, 0, 0}, t0, t1));  // r of length 2: t in cube units / 2
    EXPECT_FLOAT_EQ(t0, 1.0f);
    EXPECT_FLOAT_EQ(t1, 2.0f);
    t0 = -10.0f, t1 = 10.0f;
    ASSERT_TRUE(clipRayToCube({0.9f, 0.9f, 5}, glm::normalize(glm::vec3(0, 0, -1)), t0, t1));  // negative direction
    EXPECT_FLOAT_EQ(t0, 4.0f);
    EXPECT_FLOAT_EQ(t1, 6.0f);
    t0 = 0.0f, t1 = 1e30f;
    EXPECT_FALSE(clipRayToCube({0, 1.5f, 0}, {1, 0, 0}, t0, t1));  // parallel, outside
    t0 = 0.0f, t1 = 1e30f;
    EXPECT_FALSE(clipRayToCube({0, 0, -3}, glm::normalize(glm::vec3(1, 1, 0.1f)), t0, t1));  // passes beside it
    t0 = 0.0f, t1 = 0.5f;
    ASSERT_TRUE(clipRayToCube({-3, 0, 0}, {1, 0, 0}, t0, t1) == false);  // the range ends before the cube
    t0 = 0.0f, t1 = 1e30f;
    ASSERT_TRUE(clipRayToCube({0.2f, -0.3f, 0.1f}, glm::normalize(glm::vec3(1, -2, 3)), t0, t1));  // from inside
    EXPECT_FLOAT_EQ(t0, 0.0f);
    EXPECT_GT(t1, 0.0f);
}

TEST(SlicePlane, OffsetsEvenlySpacedBackToFront) {
    const glm::vec3 n = glm::normalize(glm::vec3(1, 2, 3));
    const auto t = planeOffsets(n, 16);
    ASSERT_EQ(t.size(), 16u);
    const float L = supportExtent(n), step = 2 * L / 16;
    for (std::size_t i = 0; i < t.size(); ++i) {
        EXPECT_NEAR(t[i], L - (i + 0.5f) * step, 1e-5f);
        if (i) {
            EXPECT_LT(t[i], t[i - 1]);  // farthest along n (from the viewer) first
        }
    }
}

TEST(SlicePlane, PolygonsHaveThreeToSixPlanarVerticesInsideCube) {
    for (const glm::vec3& n : testDirections()) {
        for (float t : planeOffsets(n, 33)) {
            const SlicePolygon p = cutCube(n, t);
            ASSERT_GE(p.count, 3) << "n=" << n.x << "," << n.y << "," << n.z << " t=" << t;
            ASSERT_LE(p.count, 6);
            for (int m = 0; m < p.count; ++m) {
                const glm::vec3& v = p.vertices[m];
                EXPECT_NEAR(glm::dot(n, v), t, 1e-5f);  // planar: on the plane
                EXPECT_LE(std::abs(v.x), 1.0f + 1e-5f);
                EXPECT_LE(std::abs(v.y), 1.0f + 1e-5f);
                EXPECT_LE(std::abs(v.z), 1.0f + 1e-5f);
            }
            // Sorted by angle: a convex polygon, every turn the same way round n.
            for (int m = 0; m < p.count; ++m) {
                const glm::vec3 a = p.vertices[m], b = p.vertices[(m + 1) % p.count], c = p.vertices[(m + 2) % p.count];
                EXPECT_GE(glm::dot(glm::cross(b - a, c - b), n), -1e-5f);
            }
        }
    }
}

TEST(SlicePlane, AxisAlignedSectionIsTheFullSquare) {
    const SlicePolygon p = cutCube({0, 1, 0}, 0.3f);
    EXPECT_EQ(p.count, 4);
    EXPECT_NEAR(polygonArea(p), 4.0f, 1e-5f);
}

TEST(SlicePlane, DiagonalSectionsHaveKnownShapes) {
    // Through the centre perpendicular to a main diagonal: a regular hexagon of side sqrt(2).
    const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 1));
    const SlicePolygon hex = cutCube(n, 0.0f);
    EXPECT_EQ(hex.count, 6);
    EXPECT_NEAR(polygonArea(hex), 3.0f * std::sqrt(3.0f), 1e-4f);  // (3 sqrt3 / 2) * side^2
    // Near a corner: a triangle.
    EXPECT_EQ(cutCube(n, std::sqrt(3.0f) - 0.1f).count, 3);
    // Face diagonal through the centre: a 2 x 2 sqrt2 rectangle.
    const SlicePolygon rect = cutCube(glm::normalize(glm::vec3(1, 1, 0)), 0.0f);
    EXPECT_EQ(rect.count, 4);
    EXPECT_NEAR(polygonArea(rect), 4.0f * std::sqrt(2.0f), 1e-4f);
}

TEST(SlicePlane, AreaMatchesAnalyticCrossSectionWithinOnePercent) {
    int checked = 0;
    for (const glm::vec3& n : testDirections()) {
        if (std::min({std::abs(n.x), std::abs(n.y), std::abs(n.z)}) < 0.05f) continue;
        for (float t : planeOffsets(n, 16)) {
            const double expected = analyticArea(glm::dvec3(n), t);
            EXPECT_NEAR(polygonArea(cutCube(n, t)), expected, 0.01 * expected) << "t=" << t;
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000);
}

TEST(SlicePlane, TexelCentresFollowEquation109) {
    const glm::vec3 n = glm::normalize(glm::vec3(0.2f, -0.7f, 0.4f));
    const SlicePolygon p = cutCube(n, 0.25f);
    const int s = 10;
    // Seed eq 10.7-10.9 with 1-based pixel numbers X, Y: p = (2X-1) v1/(2s) + (2Y-1) v2/(2s) + p2.
    for (int X = 1; X <= s; ++X)
        for (int Y = 1; Y <= s; ++Y) {
            const glm::vec3 expected = (2.0f * X - 1) * (p.axisX / (2.0f * s)) + (2.0f * Y - 1) * (p.axisY / (2.0f * s)) + p.origin;
            const glm::vec3 got = texelCentre(p, X - 1, Y - 1, s);
            EXPECT_NEAR(glm::length(got - expected), 0.0f, 1e-6f);
            EXPECT_NEAR(glm::dot(got, n), 0.25f, 1e-5f);  // on the plane
        }
    // The texture rectangle bounds the polygon.
    for (int m = 0; m < p.count; ++m) {
        const glm::vec3 rel = p.vertices[m] - p.origin;
        const float u = glm::dot(rel, p.axisX) / glm::dot(p.axisX, p.axisX);
        const float w = glm::dot(rel, p.axisY) / glm::dot(p.axisY, p.axisY);
        EXPECT_GE(u, -1e-5f);
        EXPECT_LE(u, 1 + 1e-5f);
        EXPECT_GE(w, -1e-5f);
        EXPECT_LE(w, 1 + 1e-5f);
    }
}

}  // namespace
}  // namespace vol
