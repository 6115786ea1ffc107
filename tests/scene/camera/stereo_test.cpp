// Stereo pairs (DESIGN 12): two eyes apart along the camera's right with off-axis frusta. The focal
// plane is seen alike by both, nearer points with crossed parallax and farther ones uncrossed, never
// with vertical parallax (no toe-in); rays and projections stay inverse; the pair goes into one image.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <random>

#include "vol/scene/camera/stereo.h"

namespace vol {
namespace {

constexpr int kW = 640, kH = 480;

Camera centre() {
    Camera c;
    c.projection = Projection::Perspective;
    c.azimuth = 30.0f, c.elevation = 15.0f, c.zoom = 1.3f;
    c.target = glm::vec3(0.45f, 0.5f, 0.55f);
    return c;
}

TEST(Stereo, EyesAreApartAlongRightAndLookTheSameWay) {
    const Camera c = centre();
    const StereoSettings s{.mode = StereoMode::Anaglyph};
    EXPECT_FLOAT_EQ(stereoFocalDistance(c, s), c.distance);
    EXPECT_FLOAT_EQ(stereoSeparation(c, s), c.distance / 30.0f);
    const Camera l = stereoEye(c, -1, s), r = stereoEye(c, +1, s);
    EXPECT_NEAR(glm::length(r.eye() - l.eye() - c.right() * stereoSeparation(c, s)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(0.5f * (l.eye() + r.eye()) - c.eye()), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(l.forward() - c.forward()), 0.0f, 1e-6f);  // parallel axes: not toe-in
    EXPECT_NEAR(glm::length(r.forward() - c.forward()), 0.0f, 1e-6f);
    const StereoSettings set{.mode = StereoMode::Anaglyph, .focalDistance = 2.0f, .separation = 0.2f};
    EXPECT_NEAR(glm::length(stereoEye(c, 1, set).eye() - stereoEye(c, -1, set).eye()), 0.2f, 1e-5f);
}

TEST(Stereo, ParallaxVanishesAtTheFocalPlaneCrossesNearerAndIsNeverVertical) {
    const Camera c = centre();
    for (float focal : {0.0f, 2.4f, 4.0f}) {
        SCOPED_TRACE(focal);
        const StereoSettings s{.mode = StereoMode::SideBySide, .focalDistance = focal, .separation = 0.15f};
        const Camera l = stereoEye(c, -1, s), r = stereoEye(c, +1, s);
        const float f = stereoFocalDistance(c, s);
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> u(-0.4f, 0.4f);
        for (int i = 0; i < 100; ++i) {
            // points at the focal depth, nearer and farther, anywhere across the view
            const glm::vec3 across = c.right() * u(rng) + c.up() * u(rng);
            const glm::vec3 onPlane = c.eye() + c.forward() * f + across;
            const glm::vec3 pl = l.project(onPlane, kW, kH), pr = r.project(onPlane, kW, kH), pc = c.project(onPlane, kW, kH);
            EXPECT_NEAR(pl.x, pr.x, 1e-2f);
            EXPECT_NEAR(pl.x, pc.x, 1e-2f);
            EXPECT_NEAR(pl.y, pc.y, 1e-2f);
            const glm::vec3 nearer = c.eye() + c.forward() * (0.7f * f) + across, farther = c.eye() + c.forward() * (1.5f * f) + across;
            EXPECT_GT(l.project(nearer, kW, kH).x, r.project(nearer, kW, kH).x + 1.0f);  // crossed: in front of the screen
            EXPECT_LT(l.project(farther, kW, kH).x, r.project(farther, kW, kH).x - 1.0f);
            EXPECT_NEAR(l.project(nearer, kW, kH).y, r.project(nearer, kW, kH).y, 1e-2f);  // no vertical parallax
            EXPECT_NEAR(l.project(farther, kW, kH).y, r.project(farther, kW, kH).y, 1e-2f);
        }
    }
}

TEST(Stereo, RaysAndProjectionsOfAnEyeStayInverse) {
    const Camera e = stereoEye(centre(), -1, {.mode = StereoMode::Anaglyph, .separation = 0.3f});
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < 100; ++i) {
        const glm::vec3 p(u(rng), u(rng), u(rng));
        const glm::vec3 s = e.project(p, kW, kH);
        const Ray r = e.ray(s.x, s.y, kW, kH);
        EXPECT_NEAR(glm::length(r.origin - e.eye()), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(glm::normalize(p - r.origin) - r.direction), 0.0f, 1e-4f) << i;
    }
}

TEST(Stereo, ThePairInOneImage) {
    RgbaImage l(4, 3), r(4, 3);
    for (std::size_t i = 0; i < l.pixels.size(); i += 4) {
        l.pixels[i] = 200, l.pixels[i + 1] = 100, l.pixels[i + 2] = 50, l.pixels[i + 3] = 255;
        r.pixels[i] = 10, r.pixels[i + 1] = 20, r.pixels[i + 2] = 30, r.pixels[i + 3] = 255;
    }
    r.at(3, 2)[1] = 77;
    const RgbaImage a = composeStereo(l, r, StereoMode::Anaglyph);
    ASSERT_EQ(a.width, 4);
    EXPECT_EQ(a.at(0, 0)[0], 124);  // the left eye's luminance: 0.299 200 + 0.587 100 + 0.114 50 = 124.2
    EXPECT_EQ(a.at(0, 0)[1], 20);
    EXPECT_EQ(a.at(0, 0)[2], 30);
    EXPECT_EQ(a.at(3, 2)[1], 77);
    const RgbaImage side = composeStereo(l, r, StereoMode::SideBySide), top = composeStereo(l, r, StereoMode::TopBottom);
    ASSERT_EQ(side.width, 8);
    ASSERT_EQ(side.height, 3);
    ASSERT_EQ(top.width, 4);
    ASSERT_EQ(top.height, 6);
    EXPECT_EQ(side.at(1, 1)[0], 200);
    EXPECT_EQ(side.at(5, 1)[0], 10);
    EXPECT_EQ(side.at(7, 2)[1], 77);
    EXPECT_EQ(top.at(1, 1)[0], 200);
    EXPECT_EQ(top.at(1, 4)[0], 10);
    EXPECT_EQ(top.at(3, 5)[1], 77);
    for (const char* name : {"off", "anaglyph", "side-by-side", "top-bottom"}) EXPECT_EQ(stereoModeName(*parseStereoMode(name)), name);
    EXPECT_FALSE(parseStereoMode("quad"));
}

}  // namespace
}  // namespace vol
