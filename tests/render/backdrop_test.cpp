// The picture's background and the glyph rim (seed 2.2.1, scene/overlay/backdrop.h): a white background
// behind the glyphs, a dark rim where their coverage falls off against it, the legend's text dark; black
// stays the picture it always was.
#include <gtest/gtest.h>

#include <algorithm>

#include "vol/data/source.h"
#include "vol/mapping/mapping.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/render_cpu/software_renderer.h"
#include "vol/scene/overlay/plot_overlay.h"
#include "vol/scene/plot_scene.h"

namespace vol {
namespace {

constexpr int kW = 480, kH = 360;

struct Plot {
    Table table = openSource(SourceSpec{.records = 50});
    Scene scene;
    PlotData data;
    Plot() { data = makePlotScene(scene, defaultMapping(*findGlyphType("hourglass"), table), table); }
    RgbaImage render(Background background, Rim rim, bool grid = true) {
        scene.prefs.background = background;
        scene.prefs.rim = rim;
        GlyphResources res(scene.prefs.resolution, scene.prefs.templateLevels);
        return renderCpu(scene, frameCamera(Camera{}, scene, kW, kH), res, kW, kH, {.frame = {.grid = grid}});
    }
};

int luminance(const RgbaImage& img, int x, int y) {
    const std::uint8_t* p = img.at(x, y);
    return (p[0] + p[1] + p[2]) / 3;
}

TEST(Backdrop, ChoicesByName) {
    EXPECT_EQ(parseBackground("white"), Background::White);
    EXPECT_EQ(parseBackground("gray"), Background::Grey);
    EXPECT_FALSE(parseBackground("pink"));
    EXPECT_EQ(parseRim("off"), Rim::Off);
    EXPECT_FALSE(backdropOf(ScenePreferences{}).rim);  // black: no rim by default, the picture as it was
    ScenePreferences white;
    white.background = Background::White;
    EXPECT_TRUE(backdropOf(white).rim);
    EXPECT_EQ(backdropOf(white).rimColour, glm::vec3(0.0f));
    EXPECT_EQ(overlayInk(Background::White).line, glm::vec3(0.0f));
}

TEST(Backdrop, WhiteBackgroundWithADarkRimAndDarkText) {
    Plot p;
    const RgbaImage rimmed = p.render(Background::White, Rim::Auto, false);
    const RgbaImage plain = p.render(Background::White, Rim::Off, false);
    // the background is white where nothing is drawn
    EXPECT_EQ(luminance(rimmed, 2, 2), 255);
    EXPECT_EQ(luminance(plain, kW / 2, 2), 255);
    // the rim: pixels darker with it than without, next to a glyph; on average much darker than the glyph's
    // own edge pixel beside them
    std::size_t rim = 0, darkRim = 0;
    double rimLum = 0, edgeLum = 0;
    for (int y = 1; y + 1 < kH; ++y)
        for (int x = 1; x + 1 < kW; ++x) {
            const int on = luminance(rimmed, x, y), off = luminance(plain, x, y);
            if (on + 8 >= off) continue;
            ++rim;
            if (on < 128) ++darkRim;
            rimLum += on;
            int darkest = 255;  // the glyph beside it: the neighbour that differs most from the background
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) darkest = std::min(darkest, luminance(plain, x + dx, y + dy));
            edgeLum += darkest;
        }
    ASSERT_GT(rim, 300u) << "no rim drawn";
    EXPECT_GT(static_cast<double>(darkRim) / static_cast<double>(rim), 0.5);
    EXPECT_LT(rimLum / static_cast<double>(rim), edgeLum / static_cast<double>(rim));
    // The legend's and the notes' text is dark on white, light on black.
    const RgbaImage white = p.render(Background::White, Rim::Auto), black = p.render(Background::Black, Rim::Auto);
    int darkest = 255, lightest = 0;
    for (int y = kH - 30; y < kH; ++y)
        for (int x = 0; x < kW / 3; ++x) darkest = std::min(darkest, luminance(white, x, y)), lightest = std::max(lightest, luminance(black, x, y));
    EXPECT_LT(darkest, 110) << "the notes under the plot (\"50 records drawn\") are not dark on white";
    EXPECT_GT(lightest, 150);
}

// Black, with the rim left to its default, draws exactly what no backdrop drew; a rim asked for on black is
// light; grey lies between.
TEST(Backdrop, BlackIsTheDefaultPictureAndARimOnBlackIsLight) {
    Plot p;
    const RgbaImage black = p.render(Background::Black, Rim::Auto, false);
    const RgbaImage off = p.render(Background::Black, Rim::Off, false);
    EXPECT_EQ(black.pixels, off.pixels);
    const RgbaImage lit = p.render(Background::Black, Rim::On, false);
    std::size_t lighter = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) lighter += luminance(lit, x, y) > luminance(black, x, y) + 8;
    EXPECT_GT(lighter, 300u);
    const RgbaImage grey = p.render(Background::Grey, Rim::Off, false);
    EXPECT_NEAR(luminance(grey, 2, 2), 128, 1);
}

}  // namespace
}  // namespace vol
