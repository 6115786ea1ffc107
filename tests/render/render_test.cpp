#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "render/render_helpers.h"
#include "vol/io/png.h"
#include "vol/scene/picking.h"

namespace vol {
namespace {

constexpr int kW = 400, kH = 400;

// One glyph at the centre of the plot with every feature at its default unless overridden.
Scene singleGlyph(const char* typeName, float shape, float halfSize) {
    Scene s;
    s.type = findGlyphType(typeName);
    GlyphInstance g;
    for (std::size_t f = 0; f < kFeatureCount; ++f) g.values[f] = s.type->defaultValue(static_cast<Feature>(f));
    g.values[index(Feature::X)] = g.values[index(Feature::Y)] = g.values[index(Feature::Z)] = 0.5f;
    g.values[index(Feature::Shape)] = shape;
    g.values[index(Feature::Size)] = 0.5f;
    s.glyphs.push_back(g);
    s.prefs.glyphSize = halfSize;
    s.prefs.grid = false;
    s.prefs.resolution = 96;
    s.prefs.slicing = {.planes = 64, .textureSize = 128, .shading = Shading::Lambert, .slabSamples = 1};
    return s;
}

std::size_t coveredPixels(const RgbaImage& img) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < img.pixels.size(); i += 4) n += img.pixels[i] + img.pixels[i + 1] + img.pixels[i + 2] > 12;
    return n;
}

double pixelsPerUnit(const Camera& cam) { return 0.5 * kH / cam.halfHeight(); }

TEST(CpuRenderer, CylinderSeenAlongBHasADiscSilhouette) {
    Scene s = singleGlyph("diamond", 0.0f, 0.3f);  // v = 0: cylinder of radius 1
    Camera cam;
    cam.elevation = 90.0f;  // looking straight down the b axis
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const RgbaImage img = renderCpu(s, cam, res, kW, kH, {.grid = false});
    const double r = 0.3 * pixelsPerUnit(cam);
    const double expected = std::numbers::pi * r * r;
    // Tolerance 3%: the silhouette's edge pixels (about 2 pi r of them) may go either way.
    EXPECT_NEAR(static_cast<double>(coveredPixels(img)), expected, 0.03 * expected);
}

TEST(CpuRenderer, DiamondSeenFromTheSideHasARhombusSilhouette) {
    Scene s = singleGlyph("diamond", 1.0f, 0.3f);  // v = 1: rho + |b| <= 1
    Camera cam;
    cam.azimuth = 0.0f;
    cam.elevation = 0.0f;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const RgbaImage img = renderCpu(s, cam, res, kW, kH, {.grid = false});
    const double r = 0.3 * pixelsPerUnit(cam);
    const double expected = 2.0 * r * r;  // |x| + |y| <= 1 has area 2
    EXPECT_NEAR(static_cast<double>(coveredPixels(img)), expected, 0.04 * expected);
    // and the corners of its bounding square are empty
    const int cx = kW / 2, cy = kH / 2, off = static_cast<int>(0.8 * r);
    EXPECT_EQ(img.at(cx + off, cy + off)[1], 0);
    EXPECT_EQ(img.at(cx - off, cy - off)[1], 0);
}

TEST(CpuRenderer, NearerOfTwoOverlappingGlyphsDominates) {
    for (int swap = 0; swap < 2; ++swap) {
        Scene s = singleGlyph("diamond", 0.0f, 0.15f);
        s.glyphs.push_back(s.glyphs[0]);
        // glyph 0: orange (colour1), glyph 1: blue (colour2)
        s.glyphs[0].values[index(Feature::Colour1)] = 1.0f, s.glyphs[0].values[index(Feature::Colour2)] = 0.0f;
        s.glyphs[1].values[index(Feature::Colour1)] = 0.0f, s.glyphs[1].values[index(Feature::Colour2)] = 1.0f;
        s.glyphs[0].values[index(Feature::Z)] = swap ? 0.3f : 0.7f;
        s.glyphs[1].values[index(Feature::Z)] = swap ? 0.7f : 0.3f;
        Camera cam;
        cam.azimuth = 0.0f, cam.elevation = 0.0f;  // eye on +z: larger z is nearer
        GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
        const RgbaImage img = renderCpu(s, cam, res, kW, kH, {.grid = false});
        const std::uint8_t* p = img.at(kW / 2, kH / 2);
        if (!swap) EXPECT_GT(p[0], p[2] + 60) << "orange glyph in front";
        else EXPECT_GT(p[2], p[0] + 60) << "blue glyph in front";
    }
}

TEST(CpuRenderer, NavigationModeDrawsTheSameGlyphs) {
    Scene s = singleGlyph("hourglass", 0.5f, 0.3f);
    Camera cam;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const RgbaImage hd = renderCpu(s, cam, res, kW, kH, {.mode = RenderMode::HighDetail, .grid = false});
    const RgbaImage nav = renderCpu(s, cam, res, kW, kH, {.mode = RenderMode::Navigation, .grid = false});
    const double a = static_cast<double>(coveredPixels(hd)), b = static_cast<double>(coveredPixels(nav));
    EXPECT_GT(a, 1000);
    EXPECT_NEAR(b, a, 0.1 * a);  // same silhouette within 10% (axis stacks are not view-aligned)
}

TEST(CpuRenderer, SharedAndUnsharedSlicesGiveTheSameImage) {
    Scene s;
    s.type = findGlyphType("hourglass");
    const Table t = generateTwoSphere({.records = 40, .seed = 3});
    const NormalizedTable nt(t);
    s.glyphs = makeInstances(defaultMapping(*s.type, t), nt);
    s.prefs.slicing = {.planes = 8, .textureSize = 32, .shading = Shading::Lambert, .slabSamples = 1};
    s.prefs.lod.impostorPixels = 0;  // slices, not impostors
    Camera cam;
    GlyphResources a(s.prefs.resolution, s.prefs.templateLevels), b(s.prefs.resolution, s.prefs.templateLevels);
    const RgbaImage shared = renderCpu(s, cam, a, 320, 240, {.shareSlices = true});
    const RgbaImage unshared = renderCpu(s, cam, b, 320, 240, {.shareSlices = false});
    EXPECT_EQ(shared.pixels, unshared.pixels);
    EXPECT_LT(a.sliceStackCount(), 40u);
    EXPECT_EQ(b.sliceStackCount(), 40u);
}

// Navigation level of detail (DESIGN 5): the planes of a glyph's navigation stack follow its size on
// screen, one plane per pixelsPerPlane pixels of its side, rounded up the ladder 16, 8, 4, 2.
TEST(NavigationLod, PlanesFollowTheGlyphsSizeOnScreen) {
    Scene s = singleGlyph("hourglass", 0.5f, 0.04f);
    s.prefs.navigation.planes = 16;
    s.prefs.navigationLod = {.enabled = true, .pixelsPerPlane = 3.0f, .minPlanes = 2};
    const Placement pl = placeGlyph(s.glyphs[0], s.prefs);
    Camera cam;
    const auto side = [&](const Camera& c, int h) { return pl.halfSize / c.halfHeight() * static_cast<float>(h); };
    auto planesAt = [&](const Camera& c, int h) {
        return GlyphResources::navigationPlanes(s.prefs, GlyphResources::navigationLevel(c, pl, s.prefs, h));
    };
    // 480 px high: the glyph's side is about 20 px, so 16 planes would be 1.3 px apart and 8 are 2.5 px.
    EXPECT_NEAR(side(cam, 480), 20.2f, 0.1f);
    EXPECT_EQ(planesAt(cam, 480), 8);
    EXPECT_EQ(planesAt(cam, 240), 4);   // 10 px
    EXPECT_EQ(planesAt(cam, 120), 2);   // 5 px
    EXPECT_EQ(planesAt(cam, 1080), 16); // 45 px: the most there are
    cam.zoom = 8.0f;
    EXPECT_EQ(planesAt(cam, 480), 16);
    cam.zoom = 1.0f;
    EXPECT_EQ(planesAt(cam, 0), 16);  // no image size: full detail
    s.prefs.navigationLod.minPlanes = 8;
    EXPECT_EQ(planesAt(cam, 120), 8);  // never below minPlanes
    s.prefs.navigationLod.enabled = false;
    EXPECT_EQ(planesAt(cam, 120), 16);
    // Perspective: the nearer of two equal glyphs gets at least as many planes.
    s.prefs.navigationLod = {.enabled = true, .pixelsPerPlane = 3.0f, .minPlanes = 2};
    Camera p;
    p.projection = Projection::Perspective;
    Placement nearer = pl, farther = pl;
    nearer.centre = p.eye() + p.forward() * 0.5f;
    farther.centre = p.eye() + p.forward() * 4.0f;
    const int nearPlanes = GlyphResources::navigationPlanes(s.prefs, GlyphResources::navigationLevel(p, nearer, s.prefs, 480));
    const int farPlanes = GlyphResources::navigationPlanes(s.prefs, GlyphResources::navigationLevel(p, farther, s.prefs, 480));
    EXPECT_GT(nearPlanes, farPlanes);
}

TEST(NavigationLod, PrepareGivesEachGlyphTheStackOfItsLevel) {
    Scene s;
    s.type = findGlyphType("hourglass");
    const Table t = generateTwoSphere({.records = 60, .seed = 2});
    const NormalizedTable nt(t);
    Mapping m = defaultMapping(*s.type, t);
    s.glyphs = makeInstances(applyAssignments(m, t, std::vector<std::string>{"size=Z"}), nt);  // sides of about 10 to 30 px
    s.prefs.navigation.planes = 16;
    s.prefs.navigationLod = {.enabled = true, .pixelsPerPlane = 3.0f, .minPlanes = 4};
    Camera cam;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const auto stacks = res.prepare(s, cam, RenderMode::Navigation, true, {}, 480);
    std::set<std::size_t> planes;
    for (std::size_t g = 0; g < s.glyphs.size(); ++g) {
        const int level = GlyphResources::navigationLevel(cam, placeGlyph(s.glyphs[g], s.prefs), s.prefs, 480);
        ASSERT_NE(stacks[g].stack, nullptr);
        EXPECT_EQ(stacks[g].stack->polygons.size(), static_cast<std::size_t>(GlyphResources::navigationPlanes(s.prefs, level)));
        planes.insert(stacks[g].stack->polygons.size());
    }
    EXPECT_GE(planes.size(), 2u);  // the sizes spread over more than one level
    // The stacks stay: a second frame of the same view reuses every one.
    const auto again = res.prepare(s, cam, RenderMode::Navigation, true, {}, 480);
    for (std::size_t g = 0; g < s.glyphs.size(); ++g) EXPECT_EQ(again[g].stack, stacks[g].stack);
    // Without an image size every glyph has the full planes.
    for (const auto& d : res.prepare(s, cam, RenderMode::Navigation)) EXPECT_EQ(d.stack->polygons.size(), 16u);
}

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
