#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "render/coloured_lines.h"
#include "render/render_helpers.h"
#include "support/image_compare.h"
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
    const RgbaImage img = renderCpu(s, cam, res, kW, kH, {.frame = {.grid = false}});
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
    const RgbaImage img = renderCpu(s, cam, res, kW, kH, {.frame = {.grid = false}});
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
        const RgbaImage img = renderCpu(s, cam, res, kW, kH, {.frame = {.grid = false}});
        const std::uint8_t* p = img.at(kW / 2, kH / 2);
        if (!swap) EXPECT_GT(p[0], p[2] + 60) << "orange glyph in front";
        else EXPECT_GT(p[2], p[0] + 60) << "blue glyph in front";
    }
}

TEST(CpuRenderer, NavigationModeDrawsTheSameGlyphs) {
    Scene s = singleGlyph("hourglass", 0.5f, 0.3f);
    Camera cam;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const RgbaImage hd = renderCpu(s, cam, res, kW, kH, {.frame = {.mode = RenderMode::HighDetail, .grid = false}});
    const RgbaImage nav = renderCpu(s, cam, res, kW, kH, {.frame = {.mode = RenderMode::Navigation, .grid = false}});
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
    const RgbaImage shared = renderCpu(s, cam, a, 320, 240, {.frame = {.shareSlices = true}});
    const RgbaImage unshared = renderCpu(s, cam, b, 320, 240, {.frame = {.shareSlices = false}});
    EXPECT_EQ(shared.pixels, unshared.pixels);
    EXPECT_LT(a.sliceStackCount(), 40u);
    EXPECT_EQ(b.sliceStackCount(), 40u);
}

// A stack's pixels sample their slice textures through texel coordinates set up once per polygon
// (affine in the pixel, divided by an affine W with perspective); the volume draw finds the same
// planes' points ray by ray and samples the template. One hourglass filling the image, 16 planes,
// textures as fine as the volume: the two differ only where a texel centre and the ray's point fall
// in different voxels, in both projections (a texel mapping stretched by 5% differs 4 to 5 times as much).
TEST(CpuRenderer, StackPixelsSampleWhereTheirRaysCrossThePlanes) {
    Scene s = test::singleGlyphScene("hourglass", 0.4f);
    s.prefs.resolution = 128;
    s.prefs.slicing = {.planes = 16, .textureSize = 128, .shading = Shading::Lambert, .slabSamples = 1};
    s.prefs.lod.impostorPixels = 0, s.prefs.lod.nearSpacing = 0;
    for (const Projection projection : {Projection::Orthographic, Projection::Perspective}) {
        Camera cam;
        cam.projection = projection;
        cam.azimuth = 35.0f, cam.elevation = 20.0f;
        cam.zoom = projection == Projection::Orthographic ? 2.0f : 1.6f;
        GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
        const RgbaImage stacks = renderCpu(s, cam, res, 400, 400, {.frame = {.mode = RenderMode::HighDetail, .grid = false}});
        const RgbaImage rays = renderCpu(s, cam, res, 400, 400, {.frame = {.mode = RenderMode::HighDetail, .volumeSlicing = true, .grid = false}});
        const test::LitDifference d = test::compareLit(stacks, rays);
        std::printf("[ stack vs rays ] %s: %zu lit, mean %.2f, %.2f%% > 24\n", projection == Projection::Orthographic ? "orthographic" : "perspective",
                    d.lit, d.mean, d.overPercent);
        EXPECT_GT(d.lit, 30000u);
        EXPECT_LE(d.mean, 6.0);         // measured 4.0 orthographic, 4.5 perspective (stretched 5%: 19, 20)
        EXPECT_LE(d.overPercent, 10.0);  // measured 6.3%, 6.9% (stretched: 30%, 32%)
    }
}

// A glyph drawn from its volume (the near level) is marched front to back stepping over empty bricks
// and compositing the planes whose samples fall in one voxel as one slab: the picture of the same
// planes drawn one by one (one item per plane, as where glyphs interleave), within rounding. The
// close-up of the level-of-detail test, in both projections.
TEST(CpuRenderer, AVolumeMarchedInStridesIsTheVolumeDrawnPlaneByPlane) {
    Scene s = test::singleGlyphScene("hourglass", 0.4f);
    for (const Projection projection : {Projection::Orthographic, Projection::Perspective}) {
        Camera cam;
        cam.projection = projection;
        cam.zoom = projection == Projection::Orthographic ? 2.3f : 1.8f;
        GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
        const FrameList whole = buildFrameList(s, cam, res, 300, 300, {.mode = RenderMode::HighDetail, .grid = false});
        ASSERT_EQ(whole.items.size(), 1u);
        ASSERT_EQ(whole.items[0].kind, DrawKind::Volume);
        const int planes = whole.volumes[0].planes;
        ASSERT_GT(planes, 200);  // planes about a pixel apart: several to a voxel
        FrameList byPlane = whole;
        byPlane.items.clear();
        for (int i = 0; i < planes; ++i) {  // back to front: plane 0 is the farthest
            FrameItem it = whole.items[0];
            it.slice = static_cast<std::uint16_t>(i);
            byPlane.items.push_back(it);
        }
        CpuTarget a(300, 300), b(300, 300);
        draw(whole, a);
        draw(byPlane, b);
        const test::ImageDifference d = test::compareImages(a.image(), b.image(), {.pixelDelta = 2, .maxDifferingPercent = 0.1, .maxMeanDelta = 0.1});
        std::printf("[ volume strides ] %s: max %d, mean %.4f, %.3f%% > 2, %.1f%% lit\n", projection == Projection::Orthographic ? "orthographic" : "perspective",
                    d.maxDelta, d.meanDelta, d.differingPercent, d.nonBlackPercent);
        EXPECT_GT(d.nonBlackPercent, 20.0);
        EXPECT_TRUE(d.within({.pixelDelta = 2, .maxDifferingPercent = 0.1, .maxMeanDelta = 0.1}));
        EXPECT_LE(d.maxDelta, 4);
    }
}

// The picture converted band by band as it is drawn is the picture converted after drawing: glyphs
// of every kind, the grid's lines under them and the labels and legend (sprites) over them, opaque
// or premultiplied, into an image of another size at first.
TEST(CpuRenderer, BandByBandPictureIsThePictureAfterDrawing) {
    Scene s = test::twoSphereScene("hourglass", 300, 2);
    s.prefs.glyphSize = 0.05f;
    Camera cam;
    cam.azimuth = 20.0f;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    FrameList frame = buildFrameList(s, cam, res, 330, 250, {.mode = RenderMode::HighDetail, .grid = true});
    // Sprites across band edges and the image's edges, translucent over glyphs and lines.
    frame.sprites.addRect(100, 5, 90, 60, {0.9f, 0.2f, 0.1f, 0.5f});
    frame.sprites.addRect(-10, 230, 80, 40, {0.1f, 0.8f, 0.3f, 0.7f});
    frame.sprites.addRect(300, 117, 50, 3, {1.0f, 1.0f, 1.0f, 1.0f});
    frame.sprites.finish();
    ASSERT_FALSE(frame.lines.empty());
    for (const bool opaque : {true, false}) {
        CpuTarget a(330, 250), b(330, 250);
        draw(frame, a);
        const RgbaImage after = a.image(opaque);
        RgbaImage banded(7, 5);
        draw(frame, b, banded, opaque);
        ASSERT_EQ(banded.width, 330);
        ASSERT_EQ(banded.height, 250);
        EXPECT_EQ(banded.pixels, after.pixels) << (opaque ? "opaque" : "premultiplied");
        EXPECT_EQ(a.pixels, b.pixels);
        EXPECT_GT(coveredPixels(banded), 1000u);
    }
}

// A frame list's lines carry their colour: a red line under the glyphs and sprites, a green one over
// them all (the viewer's selection box), with a glyph in the frame (the bands' path) and without.
TEST(CpuRenderer, FrameListLinesAreDrawnInTheirColourUnderOrOverEverything) {
    const Scene s = singleGlyph("hourglass", 0.5f, 0.1f);
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    for (const bool glyphs : {true, false}) {
        FrameList frame = buildFrameList(s, Camera{}, res, 240, 200, {.mode = RenderMode::HighDetail, .grid = false});
        if (!glyphs) frame.items.clear();
        ASSERT_EQ(frame.empty(), !glyphs);
        const test::LineProbes probes = test::addColouredLines(frame);
        CpuTarget target(240, 200);
        RgbaImage banded;
        draw(frame, target, banded, true);
        test::expectColouredLines(banded, probes);
        EXPECT_EQ(banded.pixels, target.image(true).pixels);
    }
}

// An 8-bit picture drawn over against the same drawn into the float target: the largest channel
// difference, and how many channels the drawing changed from the background (by more than 8).
std::pair<int, int> againstTarget(const RgbaImage& expected, const RgbaImage& picture, const RgbaImage& background) {
    int worst = 0, changed = 0;
    for (std::size_t i = 0; i < expected.pixels.size(); ++i) {
        worst = std::max(worst, std::abs(static_cast<int>(expected.pixels[i]) - static_cast<int>(picture.pixels[i])));
        changed += std::abs(static_cast<int>(picture.pixels[i]) - static_cast<int>(background.pixels[i])) > 8;
    }
    return {worst, changed};
}

// Lines blended over an 8-bit picture (the viewer's selection box over an enlarged navigation view)
// are the lines draw() blends over its float target, within a level of rounding.
TEST(CpuRenderer, LinesOverAPictureMatchLinesOverTheTarget) {
    FrameList frame;
    frame.width = 160, frame.height = 120;
    frame.lines.push_back({.a = {0.0f, 0.2f, 0.5f}, .b = {1.0f, 0.8f, 0.5f}, .intensity = 0.8f, .alpha = 0.6f, .colour = {1.0f, 0.2f, 0.1f}});
    frame.lines.push_back({.a = {0.2f, 0.0f, 0.3f}, .b = {0.8f, 1.0f, 0.7f}, .intensity = 1.0f, .alpha = 1.0f, .colour = {0.1f, 1.0f, 0.3f},
                           .over = true});
    CpuTarget target(160, 120);
    RgbaImage picture(160, 120);
    for (int y = 0; y < 120; ++y)  // the same opaque background in both
        for (int x = 0; x < 160; ++x) {
            const glm::vec4 c(static_cast<float>(x) / 159.0f, 0.3f, static_cast<float>(y) / 119.0f, 1.0f);
            target.pixels[static_cast<std::size_t>(y) * 160 + x] = c;
            for (int k = 0; k < 4; ++k) picture.at(x, y)[k] = static_cast<std::uint8_t>(c[k] * 255.0f + 0.5f);
        }
    const RgbaImage background = picture;
    draw(frame, target);
    drawLines(frame.lines, frame.camera, picture);
    const auto [worst, changed] = againstTarget(target.image(true), picture, background);
    EXPECT_LE(worst, 1);
    EXPECT_GT(changed, 100);  // the lines' channels that changed
}

// Sprites blended over an 8-bit picture (the viewer's labels over an enlarged navigation view) are the
// sprites draw() blends over its float target, within a level of rounding.
TEST(CpuRenderer, SpritesOverAPictureMatchSpritesOverTheTarget) {
    FrameList frame;
    frame.width = 120, frame.height = 90;
    frame.sprites.addRect(10, 5, 70, 40, {0.9f, 0.2f, 0.1f, 0.5f});
    frame.sprites.addRect(50, 30, 80, 70, {0.1f, 0.8f, 0.9f, 0.75f});
    frame.sprites.addRect(-5, 60, 20, 10, {1.0f, 1.0f, 1.0f, 1.0f});
    frame.sprites.finish();
    CpuTarget target(120, 90);
    RgbaImage picture(120, 90);
    for (int y = 0; y < 90; ++y)  // the same opaque background in both
        for (int x = 0; x < 120; ++x) {
            const glm::vec4 c(static_cast<float>(x) / 119.0f, static_cast<float>(y) / 89.0f, 0.3f, 1.0f);
            target.pixels[static_cast<std::size_t>(y) * 120 + x] = c;
            for (int k = 0; k < 4; ++k) picture.at(x, y)[k] = static_cast<std::uint8_t>(c[k] * 255.0f + 0.5f);
        }
    const RgbaImage background = picture;
    draw(frame, target);
    drawSprites(frame.sprites, picture);
    const auto [worst, changed] = againstTarget(target.image(true), picture, background);
    EXPECT_LE(worst, 1);
    EXPECT_GT(changed, 5000);  // the sprites' channels that changed
}

}  // namespace
}  // namespace vol
