// Levels of detail (DESIGN 10) against full slicing at the size where each is used: switching levels
// must not pop, and a glyph seen close up must look solid (no bands of planes).
//
// Tolerances. At 10 to 20 px a glyph's single pixels depend on where planes and texels happen to
// fall (two slicings with different plane counts differ by 20 levels a pixel on average), so the
// levels are compared through a 5x5 box filter (a pop changes the colour of a region): the mean over
// lit pixels of the largest channel difference. The close-up is compared pixel by pixel.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "render/render_helpers.h"
#include "support/image_compare.h"
#include "support/paths.h"

namespace vol {
namespace {

// Renders with preferences changed by `adjust`.
template <class Adjust>
RgbaImage renderWith(Scene s, const Camera& cam, int w, int h, Adjust adjust, RenderMode mode = RenderMode::HighDetail) {
    adjust(s.prefs);
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    return renderCpu(s, cam, res, w, h, {.frame = {.mode = mode, .grid = false}});
}

void stacksOnly(ScenePreferences& p) { p.lod.impostorPixels = 0, p.lod.nearSpacing = 0; }
void denseSlicing(ScenePreferences& p) {
    stacksOnly(p);
    p.slicing.planes = 64, p.slicing.textureSize = 64;
}

// The blurred difference (and, with VOL_LOD_TEST_IMAGES set, the images in build/.../image-diffs).
double blurredDifference(const std::string& name, const RgbaImage& a, const RgbaImage& b) {
    const test::LitDifference d = test::compareLit(test::boxBlurred(a, 2), test::boxBlurred(b, 2));
    std::printf("[ lod ] %s: %zu lit pixels, blurred mean difference %.2f\n", name.c_str(), d.lit, d.mean);
    if (std::getenv("VOL_LOD_TEST_IMAGES")) test::writeComparison(std::filesystem::path(vol::test::binaryDir()) / "image-diffs", name, a, b);
    EXPECT_GT(d.lit, 2000u) << name;
    return d.mean;
}

// Impostors are used below 12 px; at 10 px an impostor frame (translucent glyphs included) matches
// dense slicing (64 planes) more closely than the seed's 16-plane stacks do, the level it replaces.
TEST(LevelOfDetail, ImpostorsMatchSlicingAtTheSizeTheyAreUsed) {
    Scene s = test::twoSphereScene("hourglass", 120, 5, {"transparency=X", "size=0.5"});
    s.prefs.glyphSize = 0.02f;  // a cube side of 10 px at 640x480
    const Camera cam;
    const RgbaImage impostors = renderWith(s, cam, 640, 480, [](ScenePreferences& p) { p.lod.impostorPixels = 1000; });
    const RgbaImage stacks = renderWith(s, cam, 640, 480, stacksOnly);
    const RgbaImage dense = renderWith(s, cam, 640, 480, denseSlicing);
    const double impostorError = blurredDifference("impostor_vs_dense", impostors, dense);
    const double stackError = blurredDifference("stacks_vs_dense", stacks, dense);
    EXPECT_LE(impostorError, 5.0);  // measured 3.3
    EXPECT_LE(impostorError, stackError);
    EXPECT_LE(blurredDifference("impostor_vs_stacks", impostors, stacks), 10.0);  // the switch itself; measured 7.9
    // Navigating (unshaded) against dense view-aligned slicing, unshaded; the navigation stacks it
    // replaces (axis-aligned, whose opacity is calibrated along the axis, not the view) do worse.
    const RgbaImage navImpostors = renderWith(s, cam, 640, 480, [](ScenePreferences& p) { p.lod.impostorPixels = 1000; }, RenderMode::Navigation);
    const RgbaImage navStacks = renderWith(s, cam, 640, 480, stacksOnly, RenderMode::Navigation);
    const RgbaImage unshadedDense = renderWith(s, cam, 640, 480, [](ScenePreferences& p) {
        denseSlicing(p);
        p.slicing.shading = Shading::None;
    });
    const double navError = blurredDifference("impostor_vs_dense_nav", navImpostors, unshadedDense);
    EXPECT_LE(navError, 6.0);  // measured 4.9
    EXPECT_LE(navError, blurredDifference("navstacks_vs_dense_nav", navStacks, unshadedDense));
    // A wrong impostor fails the same test: the scene seen from elsewhere.
    Camera turned = cam;
    turned.azimuth += 4.0f;
    EXPECT_GT(blurredDifference("turned_vs_dense", renderWith(s, turned, 640, 480, [](ScenePreferences& p) { p.lod.impostorPixels = 1000; }), dense),
              2.0 * impostorError);
}

// The near level: one hourglass filling a 500x500 image with the default preferences against 256
// planes of 256x256 texels (the close-up): at most 8 levels apart on average over lit pixels,
// at most 10% of them more than 24 apart; the seed's 16 planes show their bands and fail the same test.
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
    const test::LitDifference d = test::compareLit(near, reference), b = test::compareLit(banded, reference);
    std::printf("[ lod ] close-up: mean %.2f, %.1f%% > 24; 16 planes: mean %.2f, %.1f%% > 24\n", d.mean, d.overPercent, b.mean, b.overPercent);
    if (std::getenv("VOL_LOD_TEST_IMAGES")) test::writeComparison(std::filesystem::path(vol::test::binaryDir()) / "image-diffs", "closeup", near, reference);
    EXPECT_GT(d.lit, 100000u);
    EXPECT_LE(d.mean, 8.0);
    EXPECT_LE(d.overPercent, 10.0);
    EXPECT_GT(b.mean, 8.0);
    EXPECT_GT(b.overPercent, 10.0);
}

// Near glyphs from the formula (LevelOfDetail::nearFormula): a cross, a diamond and an hourglass
// filling about 200 px of a 300x300 image, the other preferences at their defaults, against the same glyph sampled from
// its formula by planes 0.25 px apart: within 4 levels on average over lit pixels, at most 4% of them
// more than 24 apart (measured 2.3 / 2.8% for the cross, under 1.0 / 0.8% for the others; the bench's
// close-up asks 3% at 300 px). The template's voxels (64^3, 3 px a voxel) show their terraces and fail it
// (10-19 levels, 10-27%).
TEST(LevelOfDetail, ACloseUpFollowsTheFormulaNotTheVoxels) {
    for (const char* name : {"cross", "diamond", "hourglass"}) {
        Scene s = test::singleGlyphScene(name, 0.1f);
        Camera cam;
        cam.zoom = 11.0f;
        const RgbaImage near = renderWith(s, cam, 300, 300, [](ScenePreferences& p) { p.lod.nearFormula = true; });
        const RgbaImage voxels = renderWith(s, cam, 300, 300, [](ScenePreferences& p) { p.lod.nearFormula = false; });
        const RgbaImage reference = renderWith(s, cam, 300, 300, [](ScenePreferences& p) { p.lod.nearFormula = true, p.lod.planePixels = 0.25f, p.lod.maxPlanes = 4096; });
        const test::LitDifference d = test::compareLit(near, reference), v = test::compareLit(voxels, reference);
        std::printf("[ lod ] %s close-up: formula mean %.2f, %.1f%% > 24; voxels mean %.2f, %.1f%% > 24\n", name, d.mean, d.overPercent, v.mean, v.overPercent);
        if (std::getenv("VOL_LOD_TEST_IMAGES"))
            test::writeComparison(std::filesystem::path(vol::test::binaryDir()) / "image-diffs", std::string("formula_") + name, near, reference);
        EXPECT_GT(d.lit, 20000u) << name;
        EXPECT_LE(d.mean, 4.0) << name;
        EXPECT_LE(d.overPercent, 4.0) << name;
        EXPECT_TRUE(v.mean > 4.0 || v.overPercent > 4.0) << name;
    }
}

// Where stacks give way to more planes (the HD stack's planes 2.5 px apart), the glyph drawn with
// added planes matches dense slicing at least as well as the stack it replaces.
TEST(LevelOfDetail, AddedPlanesMatchSlicingWhereTheyStart) {
    Scene s = test::twoSphereScene("diamond", 30, 6, {"size=0.5", "transparency=Y"});
    s.prefs.glyphSize = 0.05f;
    Camera cam;
    cam.zoom = 0.9f;  // cube sides of about 24 px: 16 planes about 2.5 px apart
    const RgbaImage stacks = renderWith(s, cam, 640, 480, stacksOnly);
    const RgbaImage planes = renderWith(s, cam, 640, 480, [](ScenePreferences& p) { p.lod.impostorPixels = 0, p.lod.nearSpacing = 0.01f; });
    const RgbaImage dense = renderWith(s, cam, 640, 480, denseSlicing);
    const double planesError = blurredDifference("near_vs_dense", planes, dense);
    EXPECT_LE(planesError, blurredDifference("stacks_vs_dense_mid", stacks, dense) + 0.5);
    EXPECT_LE(planesError, 5.0);
    EXPECT_LE(blurredDifference("stacks_vs_near", stacks, planes), 10.0);
}

}  // namespace
}  // namespace vol
