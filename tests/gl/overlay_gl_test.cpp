// The OpenGL renderer draws a plot's axes, ticks, text and legend as the CPU reference does: the
// sprites (text, ramps, swatches, sample glyphs, rings) at the same whole pixels, blended the same way.
// Skips when no EGL display exists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "reading/reading_test_util.h"
#include "render/coloured_lines.h"
#include "support/image_compare.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/render_gl/egl_context.h"
#include "vol/render_gl/gl_renderer.h"
#include "vol/scene/overlay/plot_overlay.h"
#include "vol/scene/plot_scene.h"
#include "support/paths.h"

namespace vol {
namespace {

// Measured on Mesa llvmpipe (LLVM 15, Mesa 22.3.6), 640x480, the ten-car plot below with axes, ticks and
// legend: the whole frame 0.18% of pixels off by more than 24 levels, mean delta 0.10 (grid and axis
// lines: GL's line rasterization against the CPU's DDA; glyph polygon edges); the sprites alone (text,
// ramps, swatches, sample glyphs) differ by at most 1 level (float blending, then rounding).
constexpr test::ImageTolerance kFrame{.pixelDelta = 24, .maxDifferingPercent = 1.0, .maxMeanDelta = 0.6};
constexpr test::ImageTolerance kSprites{.pixelDelta = 1, .maxDifferingPercent = 0.0, .maxMeanDelta = 0.01};

std::filesystem::path outputDir() { return std::filesystem::path(vol::test::binaryDir()) / "test-output" / "gl"; }

class GlOverlay : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        context_ = gl::EglContext::create(&why_).release();
        if (context_) renderer_ = new gl::Renderer();
    }
    static void TearDownTestSuite() {
        delete renderer_;
        delete context_;
        renderer_ = nullptr, context_ = nullptr;
    }
    void SetUp() override {
        if (!context_) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why_;
        context_->makeCurrent();
    }
    static test::ImageDifference check(const std::string& name, const RgbaImage& actual, const RgbaImage& expected,
                                       const test::ImageTolerance& tolerance) {
        const test::ImageDifference d = test::compareImages(actual, expected, tolerance);
        std::cout << "[ compare  ] " << name << ": " << d.differingPercent << "% of pixels differ by more than " << tolerance.pixelDelta
                  << ", mean delta " << d.meanDelta << ", max " << d.maxDelta << ", " << d.nonBlackPercent << "% lit\n";
        if (!d.within(tolerance) || std::getenv("VOL_GL_TEST_IMAGES"))
            std::cout << "[ images   ] " << test::writeComparison(outputDir(), name, actual, expected).string() << "\n";
        return d;
    }
    static gl::EglContext* context_;
    static gl::Renderer* renderer_;
    static std::string why_;
};

gl::EglContext* GlOverlay::context_ = nullptr;
gl::Renderer* GlOverlay::renderer_ = nullptr;
std::string GlOverlay::why_;

struct CarPlot {
    Table table = test::carTable();
    Scene scene;
    explicit CarPlot(MissingMode missing = MissingMode::Skip) {
        const Mapping m = applyAssignments(Mapping(*findGlyphType("diamond")), table,
                                           std::vector<std::string>{"x=Power (kW)", "y=Consumption", "z=Weight", "colour1=Make",
                                                                    "size=Price", "shape=Doors", "colour2=Price"});
        makePlotScene(scene, m, table, {.missing = missing});
    }
};

TEST_F(GlOverlay, AxesTicksAndLegendAgreeWithTheCpuRenderer) {
    for (MissingMode mode : {MissingMode::Skip, MissingMode::Default}) {
        CarPlot p(mode);
        const Camera cam = frameCamera(Camera{}, p.scene, 640, 480);
        GlyphResources a(p.scene.prefs.resolution, p.scene.prefs.templateLevels), b(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
        const FrameList frame = buildFrameList(p.scene, cam, a, 640, 480);
        ASSERT_FALSE(frame.sprites.empty());
        ASSERT_EQ(frame.layout.axesPlaced.size(), 3u);
        CpuTarget t(640, 480);
        draw(frame, t);
        const RgbaImage cpu = t.image();
        const RgbaImage gl = gl::renderGl(*renderer_, p.scene, cam, b, 640, 480);
        const std::string name = mode == MissingMode::Skip ? "overlay_frame" : "overlay_frame_default";
        EXPECT_TRUE(check(name, gl, cpu, kFrame).within(kFrame));
    }
}

// Zoomed in so that glyphs reach the legend's column, both backends cut them at its edge: the frames
// agree, and in the column GL draws nothing of a glyph (the overlay's pixels alone, as without glyphs).
TEST_F(GlOverlay, BothBackendsKeepGlyphsOutOfTheLegendsColumn) {
    CarPlot p;
    Camera cam = frameCamera(Camera{}, p.scene, 640, 480);
    cam.zoom *= 2.5f;
    cam.target -= 0.5f * cam.right();  // the plot moved right, under where the legend is
    GlyphResources a(p.scene.prefs.resolution, p.scene.prefs.templateLevels), b(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    FrameList frame = buildFrameList(p.scene, cam, a, 640, 480);
    ASSERT_LT(frame.glyphRight, 600);
    CpuTarget t(640, 480);
    draw(frame, t);
    const RgbaImage cpu = t.image();
    const RgbaImage gl = gl::renderGl(*renderer_, p.scene, cam, b, 640, 480);
    EXPECT_TRUE(check("overlay_legend_cut", gl, cpu, kFrame).within(kFrame));
    frame.items.clear();
    const RgbaImage overlayOnly = gl::renderGl(*renderer_, frame);
    FrameList uncut = buildFrameList(p.scene, cam, b, 640, 480, {.glyphRight = 640});
    const RgbaImage glUncut = gl::renderGl(*renderer_, uncut);
    int cutDiffers = 0, uncutDiffers = 0;
    for (int y = 0; y < 480; ++y)
        for (int x = frame.glyphRight; x < 640; ++x) {
            cutDiffers += !std::equal(gl.at(x, y), gl.at(x, y) + 4, overlayOnly.at(x, y));
            uncutDiffers += !std::equal(glUncut.at(x, y), glUncut.at(x, y) + 4, overlayOnly.at(x, y));
        }
    EXPECT_EQ(cutDiffers, 0);
    EXPECT_GT(uncutDiffers, 200) << "the glyphs do reach the column uncut";
}

TEST_F(GlOverlay, SpritesAreTheSamePixels) {
    CarPlot p(MissingMode::Default);  // rings around the glyphs drawn at a default too
    const Camera cam = frameCamera(Camera{}, p.scene, 640, 480);
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    FrameList frame = buildFrameList(p.scene, cam, res, 640, 480);
    frame.items.clear();  // the sprites alone, over black
    frame.lines.clear();
    CpuTarget t(640, 480);
    draw(frame, t);
    const RgbaImage cpu = t.image();
    const RgbaImage gl = gl::renderGl(*renderer_, frame);
    const test::ImageDifference d = check("overlay_sprites", gl, cpu, kSprites);
    EXPECT_TRUE(d.within(kSprites));
    EXPECT_LE(d.maxDelta, 1);
    EXPECT_GT(d.nonBlackPercent, 1.0);  // there is text, a legend, rings
}

TEST_F(GlOverlay, AMovedLabelFailsTheTolerance) {
    // The tolerance can fail: the same sprites one pixel to the right do not pass.
    CarPlot p;
    const Camera cam = frameCamera(Camera{}, p.scene, 640, 480);
    GlyphResources res(p.scene.prefs.resolution, p.scene.prefs.templateLevels);
    FrameList frame = buildFrameList(p.scene, cam, res, 640, 480);
    frame.items.clear();
    frame.lines.clear();
    CpuTarget t(640, 480);
    draw(frame, t);
    const RgbaImage cpu = t.image();
    for (Sprite& s : frame.sprites.sprites) s.x += 1;
    frame.sprites.finish();
    const RgbaImage gl = gl::renderGl(*renderer_, frame);
    EXPECT_FALSE(test::compareImages(gl, cpu, kSprites).within(kSprites));
}

// A frame list's coloured lines, as the CPU backend draws them: a red one under the sprites, a green
// one over them (the viewer's selection box).
TEST_F(GlOverlay, FrameListLinesAreDrawnInTheirColourUnderOrOverEverything) {
    FrameList frame;
    frame.width = 240, frame.height = 200;
    const test::LineProbes probes = test::addColouredLines(frame);
    test::expectColouredLines(gl::renderGl(*renderer_, frame), probes);
}

}  // namespace
}  // namespace vol
