// The seed's top-right rule (2.2.1: "the projected features should mainly be placed on the top right of
// the objects"), --top-right: a small glyph, drawn as an impostor, shows its texture and specular only in
// its top-right quarter on screen and its plain colour elsewhere; off by default, and larger glyphs
// (stacks) as without it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "render/render_helpers.h"

namespace vol {
namespace {

RgbaImage draw(const Scene& s, const Camera& cam, int w, int h) {
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    return renderCpu(s, cam, res, w, h, {.frame = {.mode = RenderMode::HighDetail, .grid = false}});
}

int channelDifference(const RgbaImage& a, const RgbaImage& b, int x, int y) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a.at(x, y)[c] - b.at(x, y)[c]));
    return d;
}

struct Quarters {
    int topRightDiffering = 0, elsewhereDiffering = 0;  // pixels differing by more than 1 level
};

// Where two pictures of one glyph centred at (cx, cy) differ: in its top-right quarter, elsewhere
// (a pixel from the centre lines left out, where a texel's side is a matter of rounding).
Quarters differences(const RgbaImage& a, const RgbaImage& b, float cx, float cy) {
    Quarters q;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const float px = static_cast<float>(x) + 0.5f, py = static_cast<float>(y) + 0.5f;
            const bool topRight = px > cx + 1.5f && py < cy - 1.5f, elsewhere = px < cx - 1.5f || py > cy + 1.5f;
            if (channelDifference(a, b, x, y) <= 1) continue;
            if (topRight) ++q.topRightDiffering;
            if (elsewhere) ++q.elsewhereDiffering;
        }
    return q;
}

TEST(TopRight, AnImpostorsTextureAndSpecularShowOnlyInItsTopRightQuarter) {
    Scene s = test::singleGlyphScene("cross", 0.25f);
    s.glyphs[0].values[index(Feature::Texture)] = 1.0f;
    s.glyphs[0].values[index(Feature::Specular)] = 1.0f;
    s.prefs.lod.impostorPixels = 10000;  // drawn as an impostor at this size
    const Camera cam;
    constexpr int kW = 240, kH = 240;
    const glm::vec3 c = cam.project(glm::vec3(0.5f), kW, kH);
    Scene plainScene = s;
    plainScene.glyphs[0].values[index(Feature::Texture)] = 0.0f;
    plainScene.glyphs[0].values[index(Feature::Specular)] = 0.0f;
    Scene rule = s;
    rule.prefs.topRight = true;
    const RgbaImage textured = draw(s, cam, kW, kH), plain = draw(plainScene, cam, kW, kH), ruled = draw(rule, cam, kW, kH);
    // The features show across the whole glyph without the rule (else this test could not fail) ...
    const Quarters features = differences(textured, plain, c.x, c.y);
    EXPECT_GT(features.topRightDiffering, 100);
    EXPECT_GT(features.elsewhereDiffering, 300);
    // ... and with it only in the top-right quarter: there as textured, elsewhere as plain.
    EXPECT_EQ(differences(ruled, textured, c.x, c.y).topRightDiffering, 0);
    EXPECT_EQ(differences(ruled, plain, c.x, c.y).elsewhereDiffering, 0);
    // A glyph drawn from its slice stack (no impostor) is as without the rule.
    s.prefs.lod.impostorPixels = 0, rule.prefs.lod.impostorPixels = 0;
    const RgbaImage stack = draw(s, cam, kW, kH), stackRuled = draw(rule, cam, kW, kH);
    EXPECT_EQ(stack.pixels, stackRuled.pixels);
}

}  // namespace
}  // namespace vol
