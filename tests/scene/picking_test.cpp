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

}  // namespace
}  // namespace vol
