// The viewer's GUI, driven headless (EGL) through synthesized Dear ImGui input: clicks on the
// dimension and feature buttons remap live, a click on a glyph shows its record, a drag switches to
// navigation mode and HD comes back when it stops, and a screenshot is not blank.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "app.h"
#include "script.h"
#include "viewer.h"
#include "vol/base/error.h"
#include "vol/io/png.h"
#include "vol/render_gl/egl_context.h"
#include "vol/scene/picking.h"

namespace vol::viewer {
namespace {

std::filesystem::path outputDir() {
    const auto d = std::filesystem::path(VOL_BINARY_DIR) / "test-output" / "viewer";
    std::filesystem::create_directories(d);
    return d;
}

// Share of pixels brighter than near-black, and the number of distinct colours (capped).
std::pair<double, std::size_t> litAndColours(const RgbaImage& img) {
    std::size_t lit = 0;
    std::set<std::uint32_t> colours;
    for (std::size_t i = 0; i < img.pixels.size(); i += 4) {
        if (img.pixels[i] + img.pixels[i + 1] + img.pixels[i + 2] > 30) ++lit;
        if (colours.size() < 5000) colours.insert(img.pixels[i] | img.pixels[i + 1] << 8 | img.pixels[i + 2] << 16);
    }
    return {img.pixels.empty() ? 0.0 : 100.0 * static_cast<double>(lit) / static_cast<double>(img.pixels.size() / 4), colours.size()};
}

class ViewerGui : public ::testing::Test {
protected:
    void SetUp() override {
        std::string why;
        if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
        ViewerOptions o;
        o.source.records = 200;
        o.width = 1280;
        o.height = 800;
        o.screenshotDir = outputDir().string();
        viewer_ = std::make_unique<HeadlessViewer>(o);
        ASSERT_EQ(viewer_->runScript("wait-hd\nexpect-mode hd\n"), 0);
    }
    int run(const std::string& script) { return viewer_->runScript(script, "test script"); }

    std::unique_ptr<HeadlessViewer> viewer_;
};

TEST_F(ViewerGui, OpensOnTwoSphereHourglassDefaultMapping) {
    App& app = viewer_->app();
    EXPECT_EQ(app.scene().type->name(), "hourglass");
    EXPECT_EQ(app.scene().glyphs.size(), 200u);
    EXPECT_EQ(run("expect-mapping x X\nexpect-mapping shape W\nexpect-mapping sand_height Z\nexpect-mapping head_colour1 X\n"
                  "expect-mapping foot_colour1 Y\nexpect-mapping transparency none\n"),
              0);
    EXPECT_EQ(app.viewMode(), RenderMode::HighDetail);
}

TEST_F(ViewerGui, ClickingDimensionThenFeatureRemapsLive) {
    App& app = viewer_->app();
    const FeatureValues before = app.scene().glyphs[0].values;
    EXPECT_EQ(run("mark\n"
                  "click dim:Radius\n"
                  "click feature:head_colour2\n"
                  "expect-mapping head_colour2 Radius\n"
                  "wait-hd\n"
                  "expect-view-changed\n"),
              0);
    // The glyphs changed: the head's second colour now follows Radius.
    const GlyphInstance& g = app.scene().glyphs[0];
    EXPECT_NE(g[Feature::HeadColour2], before[index(Feature::HeadColour2)]);
    const Column& radius = app.table().column(*app.table().find("Radius"));
    const auto range = radius.range();
    EXPECT_NEAR(g[Feature::HeadColour2], (radius.values[g.record] - range->first) / (range->second - range->first), 1e-4);
    // Right-click unmaps, and the view goes back.
    EXPECT_EQ(run("mark\nrightclick feature:head_colour2\nexpect-mapping head_colour2 none\nwait-hd\nexpect-view-changed\n"), 0);
    EXPECT_EQ(app.scene().glyphs[0][Feature::HeadColour2], before[index(Feature::HeadColour2)]);
}

TEST_F(ViewerGui, ClickingAGlyphShowsItsRecord) {
    App& app = viewer_->app();
    const auto view = app.widget("view");
    ASSERT_TRUE(view);
    const int w = static_cast<int>(view->x1 - view->x0), h = static_cast<int>(view->y1 - view->y0);
    // A glyph whose own centre is not hidden behind another one.
    GlyphResources resources(app.scene().prefs.resolution, app.scene().prefs.templateLevels);
    std::optional<std::size_t> target;
    for (std::size_t i = 0; i < app.scene().glyphs.size() && !target; ++i) {
        const GlyphInstance& g = app.scene().glyphs[i];
        const glm::vec3 p = app.camera().project(glm::vec3(g[Feature::X], g[Feature::Y], g[Feature::Z]), w, h);
        const auto hit = pick(app.scene(), app.camera(), resources, std::floor(p.x) + 0.5f, std::floor(p.y) + 0.5f, w, h);
        if (hit && hit->glyph == i) target = i;
    }
    ASSERT_TRUE(target);
    const std::uint32_t record = app.scene().glyphs[*target].record;
    EXPECT_EQ(run(fmt::format("click-glyph {}\nexpect-selected {}\nexpect-detail record {} (hourglass glyph)\nwait-hd\n", *target,
                              record, record)),
              0);
    ASSERT_TRUE(app.selectedGlyph());
    const std::string& detail = app.detailText();
    for (const Column& c : app.table().columns())
        EXPECT_NE(detail.find("  " + c.name + " = " + c.rawText(record)), std::string::npos) << c.name << " missing from\n" << detail;
    EXPECT_NE(detail.find("W -> shape"), std::string::npos) << detail;
    // Clicking the background clears the selection.
    EXPECT_EQ(run("click-view 5 5\nexpect-selected none\n"), 0);
    EXPECT_TRUE(app.detailText().empty());
}

TEST_F(ViewerGui, ScreenshotIsNotBlank) {
    const auto path = outputDir() / "window.png";
    EXPECT_EQ(run("screenshot " + path.string() + "\nexpect-not-blank\n"), 0);
    const RgbaImage shot = readPng(path);
    EXPECT_EQ(shot.width, 1280);
    EXPECT_EQ(shot.height, 800);
    const auto [lit, colours] = litAndColours(shot);
    EXPECT_GT(lit, 5.0);
    EXPECT_GT(colours, 200u);
    // The 3D view part holds glyphs, not just the grid: many colours there.
    const RgbaImage view = viewer_->app().viewImage();
    EXPECT_GT(litAndColours(view).second, 200u);
    // The screenshot key writes one too.
    std::filesystem::remove(outputDir() / "volumetrics-000.png");
    EXPECT_EQ(run("key P\nwait 1\n"), 0);
    EXPECT_TRUE(std::filesystem::exists(outputDir() / "volumetrics-000.png"));
}

TEST_F(ViewerGui, DraggingNavigatesThenHighDetailReturns) {
    App& app = viewer_->app();
    const float azimuth = app.camera().azimuth;
    EXPECT_EQ(run("drag-view 300 300 380 330\nexpect-mode nav\nwait-hd\nexpect-mode hd\n"), 0);
    EXPECT_NE(app.camera().azimuth, azimuth);
    EXPECT_EQ(run("mark\nwheel 3\nwait-hd\nexpect-view-changed\nkey N\nwait 3\nexpect-mode nav\nkey R\nwait 2\nexpect-mode hd\n"), 0);
}

TEST_F(ViewerGui, GlyphTypesAndMappingFiles) {
    App& app = viewer_->app();
    const auto file = outputDir() / "mapping.json";
    EXPECT_EQ(run("save-mapping " + file.string() + "\nclick glyph:cross\nwait-hd\n"), 0);
    EXPECT_EQ(app.scene().type->name(), "cross");
    EXPECT_EQ(run("expect-mapping x X\nexpect-mapping shape W\nexpect-glyphs 200\n"), 0);
    EXPECT_EQ(run("load-mapping " + file.string() + "\nwait-hd\nexpect-mapping head_colour1 X\n"), 0);
    EXPECT_EQ(app.scene().type->name(), "hourglass");
}

TEST_F(ViewerGui, FailedChecksAreReported) {
    EXPECT_EQ(run("expect-mapping x Radius\nexpect-mode nav\nclick feature:no_such_feature\n"), 3);
    EXPECT_THROW(ScriptPlayer("wait 1\nfrobnicate\n", "bad.script"), InputError);
    try {
        ScriptPlayer("wait 1\nfrobnicate\n", "bad.script");
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "bad.script:2: unknown command \"frobnicate\"");
    }
}

}  // namespace
}  // namespace vol::viewer
