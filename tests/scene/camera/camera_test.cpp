// The camera: projection and rays are inverse to each other in both projections and at any zoom, and
// the perspective factor (Camera::perspectiveScale) is the one every other figure derives from.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <random>

#include "vol/scene/camera/camera.h"

namespace vol {
namespace {

constexpr int kW = 640, kH = 480;

Camera camera(Projection p, float zoom) {
    Camera c;
    c.projection = p;
    c.zoom = zoom;
    c.azimuth = 50.0f;
    c.elevation = -20.0f;
    c.target = glm::vec3(0.4f, 0.6f, 0.5f);
    return c;
}

class CameraTest : public ::testing::TestWithParam<std::tuple<Projection, float>> {};

TEST_P(CameraTest, RayThroughAProjectedPointMeetsIt) {
    const Camera c = camera(std::get<0>(GetParam()), std::get<1>(GetParam()));
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < 200; ++i) {
        const glm::vec3 p(u(rng), u(rng), u(rng));
        const glm::vec3 s = c.project(p, kW, kH);
        ASSERT_GT(s.z, 0.0f);
        const Ray r = c.ray(s.x, s.y, kW, kH);
        // The point on the ray at the same depth along forward() is p.
        const float t = (s.z - glm::dot(r.origin - c.eye(), c.forward())) / glm::dot(r.direction, c.forward());
        const glm::vec3 q = r.origin + r.direction * t;
        EXPECT_NEAR(glm::length(q - p), 0.0f, 2e-4f) << "point " << i;
    }
}

TEST_P(CameraTest, PixelsPerUnitMatchesTheProjection) {
    const Camera c = camera(std::get<0>(GetParam()), std::get<1>(GetParam()));
    const glm::vec3 p = c.target + c.forward() * 0.3f;
    const float depth = c.project(p, kW, kH).z;
    const float dx = c.project(p + c.right() * 0.01f, kW, kH).x - c.project(p, kW, kH).x;
    const float dy = c.project(p, kW, kH).y - c.project(p + c.up() * 0.01f, kW, kH).y;
    EXPECT_NEAR(dx, 0.01f * c.pixelsPerUnit(depth, kH), 1e-3f);
    EXPECT_NEAR(dy, 0.01f * c.pixelsPerUnit(depth, kH), 1e-3f);
}

TEST_P(CameraTest, ZoomScalesDistancesFromTheCentre) {
    const Camera c = camera(std::get<0>(GetParam()), std::get<1>(GetParam()));
    Camera z = c;
    z.zoom *= 2.0f;
    const glm::vec3 p = c.target + c.right() * 0.1f - c.up() * 0.05f;
    const glm::vec3 a = c.project(p, kW, kH), b = z.project(p, kW, kH);
    EXPECT_NEAR(b.x - 0.5f * kW, 2.0f * (a.x - 0.5f * kW), 1e-3f);
    EXPECT_NEAR(b.y - 0.5f * kH, 2.0f * (a.y - 0.5f * kH), 1e-3f);
    EXPECT_NEAR(c.halfViewAt(a.z), 0.5f * kH / c.pixelsPerUnit(a.z, kH), 1e-6f);
}

INSTANTIATE_TEST_SUITE_P(Projections, CameraTest,
                         ::testing::Combine(::testing::Values(Projection::Orthographic, Projection::Perspective),
                                            ::testing::Values(1.0f, 2.5f, 0.4f)));

TEST(Camera, PerspectiveScaleIsHalfTheFieldOfViewOverZoom) {
    Camera c;
    c.fovY = 60.0f;
    c.zoom = 2.0f;
    EXPECT_NEAR(c.perspectiveScale(), std::tan(glm::radians(30.0f)) / 2.0f, 1e-6f);
    c.projection = Projection::Perspective;
    EXPECT_NEAR(c.halfViewAt(3.0f), 3.0f * c.perspectiveScale(), 1e-6f);
    c.projection = Projection::Orthographic;
    EXPECT_NEAR(c.halfViewAt(3.0f), c.halfHeight(), 1e-6f);
}

}  // namespace
}  // namespace vol
