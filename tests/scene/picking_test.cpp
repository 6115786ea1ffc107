// Picking (seed 13.3.1): the ray through a pixel finds the glyph drawn there.
#include <gtest/gtest.h>

#include "scene/scene_test_util.h"
#include "vol/scene/picking.h"

namespace vol {
namespace {

TEST(Picking, ReturnsTheRecordAtItsPixelAndNothingOnTheBackground) {
    Scene s;
    s.type = findGlyphType("hourglass");
    const Table t = generateTwoSphere({.records = 50, .seed = 1});
    const NormalizedTable nt(t);
    s.glyphs = makeInstances(defaultMapping(*s.type, t), nt);
    s.prefs.glyphSize = 0.025f;
    Camera cam;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const int w = 640, h = 480;
    const auto alone = test::isolatedGlyphs(s, cam, w, h);
    ASSERT_GE(alone.size(), 5u);
    for (std::size_t g : alone) {
        // A point inside the head disc near its top, which every hourglass has at any shape;
        // the camera looks down on it, so nothing of the same glyph is in front.
        const glm::vec3 sp = cam.project(placeGlyph(s.glyphs[g], s.prefs).toWorld({0.0f, 0.97f, 0.0f}), w, h);
        const auto hit = pick(s, cam, res, sp.x, sp.y, w, h);
        ASSERT_TRUE(hit.has_value()) << "glyph " << g;
        EXPECT_EQ(hit->record, s.glyphs[g].record);
        EXPECT_EQ(hit->material, 3) << "head";
    }
    EXPECT_FALSE(pick(s, cam, res, 2.5f, 2.5f, w, h).has_value());
    EXPECT_FALSE(pick(s, cam, res, w - 3.5f, h - 3.5f, w, h).has_value());
}

// Selecting by region: exactly the glyphs whose projected centres fall inside, a box or a lasso, hidden
// ones included (the test's own projection decides, glyph by glyph), none behind a perspective camera.
TEST(Picking, GlyphsInAPolygonAreThoseWhoseCentresFallInside) {
    const Scene s = test::twoSphereScene("diamond", 1000);
    Camera cam;
    const int w = 640, h = 480;
    auto centre = [&](std::size_t g) { return glm::vec2(cam.project(placeGlyph(s.glyphs[g], s.prefs).centre, w, h)); };
    const std::vector<glm::vec2> box = {{290, 200}, {350, 200}, {350, 280}, {290, 280}};
    // a triangle: the lasso's even-odd rule on a shape that is not a box
    const std::vector<glm::vec2> triangle = {{320, 150}, {400, 300}, {250, 300}};
    auto inTriangle = [&](glm::vec2 p) {
        auto side = [](glm::vec2 a, glm::vec2 b, glm::vec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); };
        const float d1 = side(triangle[0], triangle[1], p), d2 = side(triangle[1], triangle[2], p), d3 = side(triangle[2], triangle[0], p);
        return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
    };
    std::vector<std::size_t> wantBox, wantTriangle;
    for (std::size_t g = 0; g < s.glyphs.size(); ++g) {
        const glm::vec2 c = centre(g);
        if (c.x >= 290 && c.x <= 350 && c.y >= 200 && c.y <= 280) wantBox.push_back(g);
        if (inTriangle(c)) wantTriangle.push_back(g);
    }
    ASSERT_GT(wantBox.size(), 20u);
    ASSERT_GT(wantTriangle.size(), 20u);
    ASSERT_LT(wantTriangle.size(), s.glyphs.size());
    ASSERT_LT(wantBox.size(), s.glyphs.size());
    EXPECT_EQ(glyphsInPolygon(s, cam, w, h, box), wantBox);
    EXPECT_EQ(glyphsInPolygon(s, cam, w, h, triangle), wantTriangle);
    EXPECT_TRUE(glyphsInPolygon(s, cam, w, h, std::vector<glm::vec2>{{0, 0}, {640, 480}}).empty()) << "a line holds nothing";
    // a perspective camera inside the data: the glyphs behind it project too, but are not selected
    Camera inside = cam;
    inside.projection = Projection::Perspective;
    inside.target = glm::vec3(0.5f);
    inside.distance = 0.05f;  // the eye just short of the centre
    const std::vector<glm::vec2> all = {{-1e6f, -1e6f}, {1e6f, -1e6f}, {1e6f, 1e6f}, {-1e6f, 1e6f}};
    const std::vector<std::size_t> seen = glyphsInPolygon(s, inside, w, h, all);
    std::size_t front = 0;
    for (std::size_t g = 0; g < s.glyphs.size(); ++g) front += inside.project(placeGlyph(s.glyphs[g], s.prefs).centre, w, h).z > 0.0f;
    EXPECT_EQ(seen.size(), front);
    EXPECT_LT(front, s.glyphs.size()) << "the camera is inside the data: some glyphs are behind it";
}

}  // namespace
}  // namespace vol
