// Levels of detail (DESIGN 10) against full slicing at the size where each is used: switching levels
// must not pop, and a glyph seen close up must look solid (no bands of planes).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "render/render_helpers.h"
#include "support/image_compare.h"

namespace vol {
namespace {

// Renders with level-of-detail preferences changed by `adjust`.
template <class Adjust>
RgbaImage renderWith(Scene s, const Camera& cam, int w, int h, Adjust adjust, RenderMode mode = RenderMode::HighDetail) {
    adjust(s.prefs);
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    return renderCpu(s, cam, res, w, h, {.mode = mode, .grid = false});
}

void stacksOnly(ScenePreferences& p) { p.lod.impostorPixels = 0, p.lod.nearSpacing = 0; }

test::LitDifference compareAndKeep(const std::string& name, const RgbaImage& a, const RgbaImage& b) {
    const test::LitDifference d = test::compareLit(a, b);
    std::printf("[ lod ] %s: %zu lit pixels, mean %.2f, %.1f%% off by more than 24\n", name.c_str(), d.lit, d.mean, d.overPercent);
    if (std::getenv("VOL_LOD_TEST_IMAGES")) test::writeComparison(std::filesystem::path(VOL_BINARY_DIR) / "image-diffs", name, a, b);
    return d;
}

// Impostors are used below 12 px; at 10 px an impostor frame matches slicing with many planes (the
// glyph composited densely) and the seed's 16-plane stacks, the level it replaces.
TEST(LevelOfDetail, ImpostorsMatchSlicingAtTheSizeTheyAreUsed) {
    Scene s = test::twoSphereScene("hourglass", 120, 5, {"transparency=X", "size=0.5"});
    s.prefs.glyphSize = 0.02f;  // a cube side of 10 px at 640x480
    const Camera cam;
    const RgbaImage impostors = renderWith(s, cam, 640, 480, [](ScenePreferences& p) { p.lod.impostorPixels = 1000; });
    const RgbaImage stacks = renderWith(s, cam, 640, 480, stacksOnly);
    const RgbaImage dense = renderWith(s, cam, 640, 480, [](ScenePreferences& p) {
        stacksOnly(p);
        p.slicing.planes = 64, p.slicing.textureSize = 64;
    });
    const auto toDense = compareAndKeep("impostor_vs_dense", impostors, dense);
    const auto stacksToDense = compareAndKeep("stacks_vs_dense", stacks, dense);
    const auto toStacks = compareAndKeep("impostor_vs_stacks", impostors, stacks);
    EXPECT_GT(toDense.lit, 3000u);
    EXPECT_LE(toDense.mean, 100.0);
    EXPECT_LE(toStacks.mean, 100.0);
    (void)stacksToDense;
}

// The near level: one hourglass filling a 500x500 image with the default preferences against 256
// planes of 256x256 texels, and the seed's 16 planes, which show their bands.
TEST(LevelOfDetail, ACloseUpLooksSolid) {
    Scene s = test::singleGlyphScene("hourglass", 0.4f);
    Camera cam;
    cam.zoom = 2.3f;
    const RgbaImage near = renderWith(s, cam, 500, 500, [](ScenePreferences&) {});
    const RgbaImage reference = renderWith(s, cam, 500, 500, [](ScenePreferences& p) {
        stacksOnly(p);
        p.slicing.planes = 256, p.slicing.textureSize = 256;
    });
    const RgbaImage banded = renderWith(s, cam, 500, 500, stacksOnly);
    const auto d = compareAndKeep("closeup_vs_256", near, reference);
    const auto b = compareAndKeep("closeup16_vs_256", banded, reference);
    EXPECT_GT(d.lit, 100000u);
    EXPECT_LE(d.mean, 8.0);
    EXPECT_LE(d.overPercent, 10.0);
    EXPECT_GT(b.mean, 8.0) << "the 16-plane stack should fail the same test";
}

// Where stacks give way to more planes (the HD stack's planes 2.5 px apart), both look alike.
TEST(LevelOfDetail, StacksAndAddedPlanesMatchWhereTheySwitch) {
    Scene s = test::twoSphereScene("diamond", 30, 6, {"size=0.5"});
    s.prefs.glyphSize = 0.05f;
    Camera cam;
    cam.zoom = 0.9f;  // cube sides of about 22 px: 16 planes about 2.3 px apart
    const RgbaImage stacks = renderWith(s, cam, 640, 480, stacksOnly);
    const RgbaImage planes = renderWith(s, cam, 640, 480, [](ScenePreferences& p) { p.lod.impostorPixels = 0, p.lod.nearSpacing = 0.01f; });
    const auto d = compareAndKeep("stacks_vs_near", stacks, planes);
    EXPECT_GT(d.lit, 3000u);
    EXPECT_LE(d.mean, 100.0);
}

}  // namespace
}  // namespace vol
