// The viewer's GUI, driven headless (EGL) through synthesized Dear ImGui input: clicks on the
// dimension and feature buttons remap live, a click on a glyph shows its record, a drag switches to
// navigation mode and HD comes back when it stops, and a screenshot is not blank; undo and redo, the
// glyph type round trip, live remap off with Run, the turning preview, the help overlay and the tones
// chosen on hover, pick and while flying (headless, so silent: counted, not heard).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <imgui.h>
#include <chrono>

#include <cstring>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <regex>
#include <set>
#include <string>

#include "column_text.h"
#include "app.h"
#include "script.h"
#include "viewer.h"
#include <sqlite3.h>

#include "support/temp_dir.h"
#include "vol/mapping/suggest.h"
#include "vol/audio/spatial.h"
#include "vol/base/error.h"
#include "vol/data/filter.h"
#include "vol/base/limits.h"
#include "vol/io/png.h"
#include "vol/render_gl/egl_context.h"
#include "vol/render_cpu/software_renderer.h"
#include "vol/scene/picking.h"
#include "vol/scene/camera/stereo.h"
#include "support/paths.h"

namespace vol::viewer {
namespace {

std::filesystem::path outputDir() {
    const auto d = std::filesystem::path(vol::test::binaryDir()) / "test-output" / "viewer";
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


// A glyph whose own centre is not hidden behind another one (so a click or the pointer there finds it).
std::optional<std::size_t> visibleGlyph(App& app, std::size_t skip = SIZE_MAX) {
    const auto view = app.widget("view");
    if (!view) return std::nullopt;
    const int w = static_cast<int>(view->x1 - view->x0), h = static_cast<int>(view->y1 - view->y0);
    GlyphResources resources(app.scene().prefs.resolution, app.scene().prefs.templateLevels);
    for (std::size_t i = 0; i < app.scene().glyphs.size(); ++i) {
        if (i == skip) continue;
        const GlyphInstance& g = app.scene().glyphs[i];
        const glm::vec3 p = app.camera().project(glm::vec3(g[Feature::X], g[Feature::Y], g[Feature::Z]), w, h);
        const auto hit = pick(app.scene(), app.camera(), resources, std::floor(p.x) + 0.5f, std::floor(p.y) + 0.5f, w, h);
        if (hit && hit->glyph == i) return i;
    }
    return std::nullopt;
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

// A nominal dimension onto a colour feature settles like any other remap: the colour's categories are
// derived from the mapping, not edited settings, so the applied settings equal the edited ones (they
// did not: the view was rebuilt 5-7 times a second for good, "changes wait for Run", no HD).
TEST_F(ViewerGui, ColouringByACategorySettles) {
    EXPECT_EQ(run("click dim:Kind\n"
                  "click feature:sand_colour1\n"
                  "expect-mapping sand_colour1 Kind\n"
                  "expect-applied sand_colour1 Kind\n"
                  "wait 3\n"
                  "expect-pending no\n"
                  "wait-hd\n"
                  "expect-mode hd\n"
                  "wait 30\n"
                  "expect-pending no\n"
                  "expect-mode hd\n"),
              0);
    EXPECT_FALSE(viewer_->app().pending());
    EXPECT_GT(viewer_->app().scene().prefs.colours.categories[index(Feature::SandColour1)], 0) << "Kind's categories pick the colours";
}

TEST_F(ViewerGui, ClickingAGlyphShowsItsRecord) {
    App& app = viewer_->app();
    const std::optional<std::size_t> target = visibleGlyph(app);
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

// A screenshot that cannot be written (its folder gone since the start, a full disk) is said in the status
// bar and the Run panel, and the viewer goes on; in a script it is a failed check, not the end. (The key
// with a missing folder ended the viewer, exit 2 in mid-use.)
// Every dimension's name is read whole in its button (up to the width that leaves its histogram and
// range beside it), categories and dates are said as such, and a script clicks a name with blanks.
TEST(ViewerNames, DimensionButtonsFitTheirNames) {
    std::string why;
    if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    test::TempDir dir("viewer-names");
    const std::string csv = dir.file("p.csv",
                                     "Beak Length (mm),Flipper Length (mm),Body Mass (g),Species,Observed\n"
                                     "39.1,181,3750,Adelie,2007-11-11\n46.5,195,4150,Chinstrap,2008-03-02\n"
                                     "50.0,220,5700,Gentoo,2009-07-15\n38.6,190,3450,Adelie,2007-12-01\n");
    ViewerOptions o;
    o.source.data = csv;
    o.width = 1280;
    o.height = 800;
    HeadlessViewer viewer(o);
    ASSERT_EQ(viewer.runScript("wait 2\n"), 0);
    for (const char* name : {"Beak Length (mm)", "Flipper Length (mm)", "Body Mass (g)", "Species", "Observed"}) {
        SCOPED_TRACE(name);
        const auto r = viewer.app().widget(std::string("dim:") + name);
        ASSERT_TRUE(r);
        EXPECT_GE(r->x1 - r->x0, ImGui::CalcTextSize(name).x) << "the button shows the whole name";
    }
    EXPECT_EQ(viewer.runScript("click \"dim:Flipper Length (mm)\"\nclick feature:size\nexpect-mapping size \"Flipper Length (mm)\"\nwait 2\n"), 0);
    // Categories by name with their counts, dates as dates, beside the button and under the table.
    const Table& t = viewer.app().table();
    EXPECT_EQ(columnSummary(t.column(3)), "3 classes");
    EXPECT_EQ(columnDetail(t.column(3)), "Species: nominal, 0 missing; Adelie 2, Chinstrap 1, Gentoo 1");
    EXPECT_EQ(columnSummary(t.column(4)), "2007..2009");
    EXPECT_EQ(columnDetail(t.column(4)), "Observed: time, 0 missing; 2007-11-11..2009-07-15");
    EXPECT_EQ(columnDetail(t.column(3), 2), "Species: nominal, 0 missing; Adelie 2, Chinstrap 1, ... 1 more");
    EXPECT_EQ(viewer.runScript("click dim:Species\nwait 1\n"), 0);
    EXPECT_EQ(viewer.app().chosenDimensionDetail(), columnDetail(t.column(3))) << "the chosen dimension is said in full";
    const auto detail = viewer.app().widget("dim-detail");
    ASSERT_TRUE(detail);
    EXPECT_GT(detail->y1 - detail->y0, 5.0f);
    EXPECT_EQ(viewer.runScript("click dim:Observed\nwait 1\n"), 0);
    EXPECT_NE(viewer.app().chosenDimensionDetail().find("2007-11-11..2009-07-15"), std::string::npos);
}

TEST(ViewerScreenshots, AScreenshotThatCannotBeWrittenIsSaidAndTheViewerGoesOn) {
    std::string why;
    if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    const auto dir = outputDir() / "gone";
    std::filesystem::create_directories(dir);
    ViewerOptions o;
    o.source.records = 50;
    o.width = 1000;
    o.height = 700;
    o.screenshotDir = dir.string();
    HeadlessViewer viewer(o);
    ASSERT_EQ(viewer.runScript("wait 2\n"), 0);
    std::filesystem::remove_all(dir);
    EXPECT_EQ(viewer.runScript("key P\nwait 2\n"), 0);
    EXPECT_NE(viewer.app().statusAlert().find("screenshot not written"), std::string::npos) << viewer.app().statusAlert();
    EXPECT_NE(viewer.app().statusAlert().find("does not exist"), std::string::npos) << viewer.app().statusAlert();
    // a script's screenshot: one failed check, and the next command still runs
    testing::internal::CaptureStderr();
    EXPECT_EQ(viewer.runScript("screenshot " + (dir / "a.png").string() + "\nscreenshot-view /dev/null\nwait-hd\nexpect-mode hd\n"), 2);
    const std::string said = testing::internal::GetCapturedStderr();
    EXPECT_NE(said.find("screenshot not written"), std::string::npos) << said;
    // a mapping that cannot be saved: the same
    EXPECT_EQ(viewer.runScript("save-mapping " + (dir / "m.json").string() + "\nwait 1\n"), 1);
    // the folder back: the key writes, and the alert goes
    std::filesystem::create_directories(dir);
    EXPECT_EQ(viewer.runScript("key P\nwait 2\n"), 0);
    EXPECT_TRUE(std::filesystem::exists(dir / "volumetrics-001.png"));
    EXPECT_EQ(viewer.app().statusAlert(), "");
    std::filesystem::remove_all(dir);
}

// "HD while moving where it keeps up": while the camera turns, HD frames instead of navigation as long as
// the last HD frame of a new view direction took at most the budget; over it, navigation as before.
TEST_F(ViewerGui, HighDetailStaysOnWhileMovingWhereItKeepsUp) {
    App& app = viewer_->app();
    const std::string turn = "wait-hd\ncamera 30 25 1\nwait 1\ncamera 32 25 1\nwait 1\ncamera 34 25 1\n";
    EXPECT_EQ(run(turn + "expect-mode nav\n"), 0) << "off by default: navigation while moving";
    Settings s = app.settings();
    s.hdWhileMovingFits = true;
    s.hdMovingBudgetMs = 1e6f;  // any HD frame keeps up
    app.setSettings(s);
    EXPECT_EQ(run(turn + "expect-mode hd\ncamera 36 25 1\nexpect-mode hd\n"), 0);
    EXPECT_GE(app.resliceMilliseconds(), 0.0);
    s.hdMovingBudgetMs = 0.0f;  // no HD frame keeps up
    app.setSettings(s);
    EXPECT_EQ(run(turn + "expect-mode nav\n"), 0);
    EXPECT_EQ(run("wait-hd\nexpect-mode hd\n"), 0);
}

// A camera at rest with the button still held may be a pause in a drag: HD waits the preference's rest
// (0.35 s). Once the button is released the user has stopped: HD follows 0.1 s after the last motion (at
// 30 simulated frames a second, within 5 frames of the release; it waited the full rest before).
TEST_F(ViewerGui, HighDetailFollowsAReleasedDragAtOnce) {
    EXPECT_EQ(run("drag-view 300 300 380 330\nwait 5\nexpect-mode hd\n"), 0);
    EXPECT_EQ(run("wheel 2\nwait 5\nexpect-mode hd\n"), 0);
}

TEST_F(ViewerGui, DraggingNavigatesThenHighDetailReturns) {
    App& app = viewer_->app();
    const float azimuth = app.camera().azimuth;
    testing::internal::CaptureStdout();
    EXPECT_EQ(run("stats\ndrag-view 300 300 380 330\nexpect-mode nav\nstats\nwait-hd\nexpect-mode hd\n"), 0);
    const std::string stats = testing::internal::GetCapturedStdout();
    EXPECT_NE(app.camera().azimuth, azimuth);
    // `stats` reports the views the drag showed (navigating), counted since the stats before it (the
    // mode it names is the one shown when it is printed: HD may follow the released drag by then)
    const auto second = stats.find("stats: ", stats.find("stats: ") + 1);
    ASSERT_NE(second, std::string::npos) << stats;
    const std::string line = stats.substr(second, stats.find('\n', second) - second);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(line, m, std::regex(R"(\| (\d+) 3D views in [0-9.]+ s \(([0-9.]+) a second\) \| build and draw ([0-9.]+) ms a view)")))
        << line;
    EXPECT_GE(std::stoul(m[1].str()), 1u) << line;
    EXPECT_GT(std::stod(m[2].str()), 0.0) << line;
    EXPECT_GT(std::stod(m[3].str()), 0.0) << line;
    // and the GUI frames in that time (the drag's 12 at least), with the longest gap between two
    ASSERT_TRUE(std::regex_search(line, m, std::regex(R"(\| (\d+) GUI frames, the longest ([0-9.]+) ms \|)"))) << line;
    EXPECT_GE(std::stoul(m[1].str()), 12u) << line;
    EXPECT_GT(std::stod(m[2].str()), 0.0) << line;
    EXPECT_EQ(run("mark\nwheel 3\nwait-hd\nexpect-view-changed\nkey N\nwait 3\nexpect-mode nav\nkey R\nwait 2\nexpect-mode hd\n"), 0);
}

// The share of horizontal pixel pairs (x even, x + 1) that are equal: 1 for a picture enlarged 2x.
// Of the pairs of columns (0,1), (2,3), ... left of the legend's column where a pixel is strongly
// coloured (glyphs; the labels, ticks and grid are grey or white), the fraction whose two pixels are
// the same.
double pairedColumns(const RgbaImage& img) {
    auto coloured = [](const std::uint8_t* p) { return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 60; };
    std::size_t same = 0, all = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x + 1 < img.width * 65 / 100; x += 2) {
            if (!coloured(img.at(x, y)) && !coloured(img.at(x + 1, y))) continue;
            ++all;
            same += std::memcmp(img.at(x, y), img.at(x + 1, y), 4) == 0;
        }
    return all ? static_cast<double>(same) / static_cast<double>(all) : 0.0;
}

// With the CPU renderer, navigation views are drawn at half size and shown enlarged (the preference,
// on by default); HD at rest is drawn at full size; with the preference off, navigation is too.
TEST_F(ViewerGui, NavigationAtHalfResolutionIsAPreference) {
    App& app = viewer_->app();
    if (!app.cpuView()) GTEST_SKIP() << "the view is drawn by OpenGL here";
    const RgbaImage hdImage = app.viewImage();
    const double hd = pairedColumns(hdImage);
    ASSERT_EQ(run("key N\nwait 3\nexpect-mode nav\n"), 0);
    const RgbaImage navImage = app.viewImage();
    const double halfNav = pairedColumns(navImage);
    // The legend's first entry (top right, over the background) is drawn at the view's own size in both.
    std::size_t same = 0, all = 0;
    for (int y = navImage.height * 2 / 100; y < navImage.height * 12 / 100; ++y)
        for (int x = navImage.width * 80 / 100; x < navImage.width; ++x, ++all) same += std::memcmp(navImage.at(x, y), hdImage.at(x, y), 4) == 0;
    const double legendSame = static_cast<double>(same) / static_cast<double>(std::max<std::size_t>(all, 1));
    std::printf("paired columns: HD %.4f, navigation %.4f; legend as in HD: %.4f\n", hd, halfNav, legendSame);
    EXPECT_GT(halfNav, 0.999);
    EXPECT_LT(hd, 0.9);  // glyph edges are not drawn in pairs of columns
    EXPECT_GT(legendSame, 0.99);
    ASSERT_EQ(run("key R\nwait 2\nexpect-mode hd\n"), 0);
    ASSERT_TRUE(app.settings().halfNavigation);
    // the panels above folded, so that the checkbox is inside the window
    ASSERT_EQ(run("click header:data\nwait 2\nclick header:glyphs\nwait 2\nclick header:selection\nwait 2\nclick header:preferences\nwait 2\n"
                  "click pref:half-navigation\nwait 2\n"),
              0);
    EXPECT_FALSE(app.settings().halfNavigation);
    ASSERT_EQ(run("key N\nwait 3\nexpect-mode nav\n"), 0);
    EXPECT_LT(pairedColumns(app.viewImage()), 0.99);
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

TEST_F(ViewerGui, UndoRestoresAMappingAfterTwoChanges) {
    App& app = viewer_->app();
    const Column& radius = app.table().column(*app.table().find("Radius"));
    const auto range = radius.range();
    const float before = app.scene().glyphs[0][Feature::HeadColour2];
    EXPECT_EQ(run("click dim:Radius\nclick feature:head_colour2\nexpect-mapping head_colour2 Radius\nwait 2\n"
                  "click dim:Trend\nclick feature:head_colour2\nexpect-mapping head_colour2 Trend\nwait 2\n"),
              0);
    EXPECT_EQ(app.undoDepth(), 2u);
    // Ctrl+Z: back to the first change, in the panels and in the 3D view's glyphs.
    EXPECT_EQ(run("key Ctrl+Z\nwait 1\nexpect-mapping head_colour2 Radius\nexpect-applied head_colour2 Radius\n"), 0);
    const GlyphInstance& g = app.scene().glyphs[0];
    EXPECT_NEAR(g[Feature::HeadColour2], (radius.values[g.record] - range->first) / (range->second - range->first), 1e-4);
    // Again: the default mapping; Redo and Ctrl+Y go forward, the Undo button back.
    EXPECT_EQ(run("key Ctrl+Z\nwait 1\nexpect-mapping head_colour2 none\n"), 0);
    EXPECT_EQ(app.scene().glyphs[0][Feature::HeadColour2], before);
    EXPECT_EQ(app.undoDepth(), 0u);
    EXPECT_EQ(run("key Ctrl+Z\nwait 1\nexpect-mapping head_colour2 none\n"), 0);  // nothing more to undo
    EXPECT_EQ(run("click button:redo\nexpect-mapping head_colour2 Radius\nkey Ctrl+Y\nwait 1\nexpect-mapping head_colour2 Trend\n"
                  "click button:undo\nexpect-mapping head_colour2 Radius\nexpect-applied head_colour2 Radius\n"),
              0);
    // A new change after an undo drops the redo history.
    EXPECT_EQ(run("click dim:X\nclick feature:foot_colour2\nwait 1\n"), 0);
    EXPECT_EQ(app.redoDepth(), 0u);
    // Preferences are undone too (a finished edit: one step), and reach the 3D view.
    Settings s = app.settings();
    s.prefs.glyphSize = 0.08f;
    app.setSettings(s);
    EXPECT_EQ(run("wait 2\n"), 0);
    EXPECT_FLOAT_EQ(app.scene().prefs.glyphSize, 0.08f);
    EXPECT_EQ(run("mark\nkey Ctrl+Z\nwait-hd\nexpect-view-changed\n"), 0);
    EXPECT_FLOAT_EQ(app.scene().prefs.glyphSize, 0.04f);
    EXPECT_EQ(run("expect-mapping foot_colour2 X\n"), 0);  // only the preference went back
}

TEST_F(ViewerGui, GlyphTypeRoundTripKeepsTheUsersMapping) {
    App& app = viewer_->app();
    // On the hourglass: map two features the cross lacks, unmap a third; change a shared one.
    EXPECT_EQ(run("click dim:Radius\nclick feature:head_colour2\nclick dim:Trend\nclick feature:sand_colour2\n"
                  "rightclick feature:foot_colour1\nclick dim:Kind\nclick feature:size\nwait 1\n"),
              0);
    // The cross: shared features as they were, its own from its default mapping; change its own colour2.
    EXPECT_EQ(run("click glyph:cross\nwait-hd\nexpect-mapping x X\nexpect-mapping shape W\nexpect-mapping size Kind\n"
                  "expect-mapping colour2 Y\nclick dim:Radius\nclick feature:colour2\nclick dim:Z\nclick feature:x\nwait 1\n"),
              0);
    EXPECT_EQ(app.scene().type->name(), "cross");
    // Back to the hourglass: its own features as the user left them, the shared ones as changed on the cross.
    EXPECT_EQ(run("click glyph:hourglass\nwait-hd\nexpect-mapping head_colour2 Radius\nexpect-mapping sand_colour2 Trend\n"
                  "expect-mapping foot_colour1 none\nexpect-mapping size Kind\nexpect-mapping x Z\nexpect-mapping head_colour1 X\n"),
              0);
    EXPECT_EQ(app.scene().type->name(), "hourglass");
    // And the cross again keeps its colour2; the diamond (never visited, the same features as the cross)
    // starts from its default mapping with every feature it shares taken over.
    EXPECT_EQ(run("click glyph:cross\nwait 1\nexpect-mapping colour2 Radius\nexpect-mapping x Z\n"
                  "click glyph:diamond\nwait 1\nexpect-mapping colour2 Radius\nexpect-mapping x Z\nexpect-mapping colour1 X\n"),
              0);
    // Each switch is one undo step.
    EXPECT_EQ(run("key Ctrl+Z\nwait 1\n"), 0);
    EXPECT_EQ(app.mapping().type().name(), "cross");
}

TEST_F(ViewerGui, WithLiveRemapOffNothingChangesUntilRun) {
    App& app = viewer_->app();
    EXPECT_EQ(run("click button:live-remap\nwait-hd\n"), 0);
    ASSERT_FALSE(app.liveRemap());
    const std::vector<GlyphInstance> glyphs = app.scene().glyphs;
    const std::uint64_t draws = app.viewDraws();
    const RgbaImage view = app.viewImage();
    // A remap and a preference: the panels show them, the 3D view does not.
    EXPECT_EQ(run("click dim:Radius\nclick feature:head_colour2\nexpect-mapping head_colour2 Radius\n"
                  "expect-applied head_colour2 none\nexpect-pending yes\nwait 10\n"),
              0);
    Settings s = app.settings();
    s.prefs.glyphSize = 0.07f;
    app.setSettings(s);
    EXPECT_EQ(run("wait 10\nexpect-pending yes\n"), 0);
    EXPECT_EQ(changedPercent(view, app.viewImage()), 0.0);
    EXPECT_EQ(app.viewDraws(), draws);
    EXPECT_FLOAT_EQ(app.scene().prefs.glyphSize, 0.04f);
    ASSERT_EQ(app.scene().glyphs.size(), glyphs.size());
    for (std::size_t i = 0; i < glyphs.size(); ++i) ASSERT_EQ(app.scene().glyphs[i].values, glyphs[i].values) << i;
    // Run: everything at once.
    EXPECT_EQ(run("click button:run\nwait-hd\nexpect-pending no\nexpect-applied head_colour2 Radius\nexpect-view-changed\n"), 0);
    EXPECT_FLOAT_EQ(app.scene().prefs.glyphSize, 0.07f);
    EXPECT_NE(app.scene().glyphs[0][Feature::HeadColour2], glyphs[0][Feature::HeadColour2]);
    // A glyph type switch waits too; turning live remap back on applies what is pending.
    EXPECT_EQ(run("click glyph:cross\nwait 3\nexpect-pending yes\n"), 0);
    EXPECT_EQ(app.scene().type->name(), "hourglass");
    EXPECT_EQ(run("click button:live-remap\nwait-hd\nexpect-pending no\n"), 0);
    EXPECT_EQ(app.scene().type->name(), "cross");
}

TEST_F(ViewerGui, PreviewTurnsWithTheMouse) {
    App& app = viewer_->app();
    const RgbaImage before = app.previewImage();
    const float azimuth = app.camera().azimuth;
    EXPECT_EQ(run("mark\ndrag preview 60 -60\nwait 1\nexpect-view-same\n"), 0);
    EXPECT_NE(app.previewAzimuth(), 0.0f);
    EXPECT_NE(app.previewElevation(), 0.0f);
    EXPECT_EQ(app.camera().azimuth, azimuth);  // the main view did not turn
    const RgbaImage turned = app.previewImage();
    EXPECT_GT(changedPercent(before, turned), 2.0);
    // A right-click faces the main view again.
    EXPECT_EQ(run("rightclick preview\nwait 1\n"), 0);
    EXPECT_EQ(app.previewAzimuth(), 0.0f);
    EXPECT_LT(changedPercent(before, app.previewImage()), 0.5);
}

// The preview zooms with the wheel over it and moves with a right or Shift drag, as well as turning
// (seed 12.6); the main view stays as it was, and a right-click brings the preview back.
TEST_F(ViewerGui, PreviewZoomsAndPansWithTheMouse) {
    App& app = viewer_->app();
    const RgbaImage before = app.previewImage();
    const float zoom = app.camera().zoom;
    EXPECT_EQ(run("mark\nwheel 3 preview\nwait 2\nexpect-view-same\n"), 0);
    EXPECT_GT(app.previewZoom(), 1.5f);
    EXPECT_EQ(app.camera().zoom, zoom);  // the wheel over the preview is not the view's
    const RgbaImage zoomed = app.previewImage();
    EXPECT_GT(changedPercent(before, zoomed), 2.0);
    EXPECT_GT(litAndColours(zoomed).first, litAndColours(before).first);  // nearer: the glyph covers more of the preview
    EXPECT_EQ(run("drag preview 40 0 right\nwait 2\n"), 0);
    EXPECT_GT(app.previewPanX(), 5.0f);
    EXPECT_EQ(app.previewAzimuth(), 0.0f);  // moved, not turned
    const RgbaImage moved = app.previewImage();
    EXPECT_GT(changedPercent(zoomed, moved), 2.0);
    EXPECT_EQ(run("drag preview 0 30 shift\nwait 2\n"), 0);
    EXPECT_GT(app.previewPanY(), 3.0f);
    EXPECT_EQ(app.previewElevation(), 0.0f);
    EXPECT_EQ(run("rightclick preview\nwait 2\n"), 0);
    EXPECT_EQ(app.previewZoom(), 1.0f);
    EXPECT_EQ(app.previewPanX(), 0.0f);
    EXPECT_LT(changedPercent(before, app.previewImage()), 0.5);
    // A wheel over a widget that is not there is a failed check.
    EXPECT_EQ(run("wheel 1 nothing-here\n"), 1);
}

// The mapping panel's Suggest button applies the suggested mapping (mapping/suggest.h) through the live
// remap path, the view shows it, and the panel gives its reasons while the mapping is the one suggested.
TEST_F(ViewerGui, SuggestButtonAppliesTheSuggestedMapping) {
    App& app = viewer_->app();
    const MappingSuggestion s = suggestMapping(app.mapping().type(), app.table());
    ASSERT_NE(s.mapping, app.mapping());  // 2sphere opens on the seed's table H.1, not on the suggestion
    auto dim = [&](Feature f) { return app.table().column(s.mapping.binding(f).column).name; };
    EXPECT_EQ(run("mark\nclick button:suggest\nwait-hd\nexpect-view-changed\n"
                  "expect-mapping x " + dim(Feature::X) + "\nexpect-applied x " + dim(Feature::X) + "\n"
                  "expect-applied sand_colour1 " + dim(Feature::SandColour1) + "\nexpect-applied shape " + dim(Feature::Shape) + "\n"),
              0);
    EXPECT_EQ(app.mapping(), s.mapping);
    EXPECT_EQ(app.suggestionReasons().size(), s.proposals.size() + s.passedOver.size());
    EXPECT_EQ(run("rightclick feature:x\nwait 2\n"), 0);  // changed since: its reasons no longer shown
    EXPECT_TRUE(app.suggestionReasons().empty());
}

// Box selection: B, then a left drag selects the records whose glyph centres fall in the box (hidden
// ones included), instead of orbiting; Shift adds, Ctrl removes; the selection is highlighted, counted,
// and exported with every column of the source.
TEST_F(ViewerGui, ABoxSelectsTheRecordsInItAndTheyExport) {
    App& app = viewer_->app();
    const auto view = app.widget("view");
    ASSERT_TRUE(view);
    const float w = view->x1 - view->x0, h = view->y1 - view->y0;
    // what the box must hold, by the test's own projection of every glyph centre
    auto inBox = [&](float x0, float y0, float x1, float y1) {
        std::vector<std::size_t> records;
        for (const GlyphInstance& g : app.scene().glyphs) {
            const glm::vec3 p = app.camera().project(placeGlyph(g, app.scene().prefs).centre, static_cast<int>(w), static_cast<int>(h));
            if (p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1) records.push_back(g.record);
        }
        std::sort(records.begin(), records.end());
        return records;
    };
    const float ax = 0.30f * w, ay = 0.25f * h, bx = 0.60f * w, by = 0.70f * h;
    const std::vector<std::size_t> want = inBox(ax, ay, bx, by);
    ASSERT_GT(want.size(), 10u);
    ASSERT_LT(want.size(), app.scene().glyphs.size());
    const float azimuth = app.camera().azimuth;
    EXPECT_EQ(run(fmt::format("key B\nwait 1\ndrag-view {} {} {} {}\nwait 2\n", ax, ay, bx, by)), 0);
    EXPECT_TRUE(app.boxSelecting());
    EXPECT_EQ(app.camera().azimuth, azimuth) << "in box select a drag does not orbit";
    EXPECT_EQ(app.selectedRecords(), want);
    EXPECT_EQ(app.foundCount(), want.size());
    std::size_t highlighted = 0;
    for (std::uint8_t m : app.scene().marks) highlighted += (m & kMarkHighlighted) != 0;
    EXPECT_EQ(highlighted, want.size()) << "the selection is drawn highlighted";
    // Shift adds a second box, Ctrl takes the first away again
    const std::vector<std::size_t> second = inBox(0.15f * w, 0.20f * h, 0.45f * w, 0.60f * h);
    ASSERT_FALSE(second.empty());
    ASSERT_FALSE(std::includes(want.begin(), want.end(), second.begin(), second.end())) << "the second box adds records";
    std::vector<std::size_t> both = want;
    both.insert(both.end(), second.begin(), second.end());
    std::sort(both.begin(), both.end());
    both.erase(std::unique(both.begin(), both.end()), both.end());
    EXPECT_EQ(app.selectInBox(0.15f * w, 0.20f * h, 0.45f * w, 0.60f * h, App::SelectMode::Add), both.size());
    EXPECT_EQ(app.selectedRecords(), both);
    std::vector<std::size_t> rest;
    std::set_difference(both.begin(), both.end(), want.begin(), want.end(), std::back_inserter(rest));
    app.selectInBox(ax, ay, bx, by, App::SelectMode::Remove);
    EXPECT_EQ(app.selectedRecords(), rest);
    // export: the source's rows of the selection, every column
    app.selectInBox(ax, ay, bx, by, App::SelectMode::Replace);
    test::TempDir dir("box-export");
    EXPECT_EQ(app.exportSelection((dir.path() / "sel.csv").string()), "");
    const std::string csv = test::readFile(dir.path() / "sel.csv");
    EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), want.size() + 1) << csv.substr(0, 300);
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "X,Y,Z,W,Trend,Radius,Kind");
    const Column& x = app.table().column(0);
    EXPECT_NE(csv.find("\n" + x.rawText(want.front()) + ","), std::string::npos);
    EXPECT_NE(app.exportSelection((dir.path() / "sel.png").string()).find("expected a file name ending in .csv or .tsv"), std::string::npos);
    EXPECT_NE(app.exportSelection(dir.path().string()).find("export"), std::string::npos);
    // a box round nothing selects nothing: no glyph dimmed, no legend entry ("0 records: selection")
    ASSERT_TRUE(inBox(0, 0, 3, 3).empty());
    EXPECT_EQ(app.selectInBox(0, 0, 3, 3, App::SelectMode::Replace), 0u);
    EXPECT_TRUE(app.selectedRecords().empty());
    for (std::uint8_t m : app.scene().marks) EXPECT_EQ(m & (kMarkHighlighted | kMarkDimmed), 0);
    EXPECT_EQ(app.scene().guides->records.highlight, "");
    // B again: dragging orbits
    EXPECT_EQ(run(fmt::format("key B\nwait 1\ndrag-view {} {} {} {}\nwait 2\n", ax, ay, bx, ay)), 0);
    EXPECT_FALSE(app.boxSelecting());
    EXPECT_NE(app.camera().azimuth, azimuth);
}

// Linked views: a box dragged in the scatter selects the records whose points are in it, in the 3D view
// too (highlighted); a bar of a category's histogram selects its records (Shift adds); the 3D view's
// box selection shows in the scatter's mask, the one selection all views share.
// Lasso selection (L): a drag draws a path instead of orbiting, and the records inside the closed path
// are selected; B and L take turns.
TEST_F(ViewerGui, ALassoSelectsTheRecordsInsideItsPath) {
    App& app = viewer_->app();
    const float azimuth = app.camera().azimuth;
    EXPECT_EQ(run("key L\nwait 1\ndrag-view 200 200 400 300\nwait 2\n"), 0);
    EXPECT_TRUE(app.lassoSelecting());
    EXPECT_FALSE(app.boxSelecting());
    EXPECT_EQ(app.camera().azimuth, azimuth) << "in lasso select a drag does not orbit";
    const auto view = app.widget("view");
    ASSERT_TRUE(view);
    const float w = view->x1 - view->x0, h = view->y1 - view->y0;
    const std::vector<glm::vec2> triangle = {{0.5f * w, 0.1f * h}, {0.9f * w, 0.9f * h}, {0.1f * w, 0.9f * h}};
    std::vector<std::size_t> want;
    for (std::size_t g : glyphsInPolygon(app.scene(), app.camera(), static_cast<int>(w), static_cast<int>(h), triangle))
        want.push_back(app.scene().glyphs[g].record);
    std::sort(want.begin(), want.end());
    ASSERT_FALSE(want.empty());
    EXPECT_EQ(app.selectInPolygon(triangle, App::SelectMode::Replace), want.size());
    EXPECT_EQ(app.selectedRecords(), want);
    // drawn with the mouse: a drag along a path (a quadrilateral), against the test's own projection of
    // every glyph centre and its own inside test (same side of each edge of the convex path)
    const std::vector<glm::vec2> path = {{0.25f * w, 0.2f * h}, {0.7f * w, 0.3f * h}, {0.6f * w, 0.8f * h}, {0.2f * w, 0.6f * h}};
    const float azimuthBefore = app.camera().azimuth;
    std::vector<std::size_t> inPath;
    for (const GlyphInstance& g : app.scene().glyphs) {
        const glm::vec3 p = app.camera().project(placeGlyph(g, app.scene().prefs).centre, static_cast<int>(w), static_cast<int>(h));
        bool inside = true;
        for (std::size_t i = 0; i < path.size(); ++i) {
            const glm::vec2 a = path[i], b = path[(i + 1) % path.size()];
            inside = inside && (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) > 0.0f;
        }
        if (inside) inPath.push_back(g.record);
    }
    std::sort(inPath.begin(), inPath.end());
    ASSERT_GT(inPath.size(), 5u);
    ASSERT_NE(inPath, want);
    EXPECT_EQ(run(fmt::format("drag-path {} {} {} {} {} {} {} {}\nwait 2\n", path[0].x, path[0].y, path[1].x, path[1].y,
                              path[2].x, path[2].y, path[3].x, path[3].y)),
              0);
    EXPECT_TRUE(app.lassoSelecting());
    EXPECT_EQ(app.camera().azimuth, azimuthBefore) << "a lasso drag does not orbit";
    EXPECT_EQ(app.selectedRecords(), inPath);
    EXPECT_EQ(app.foundCount(), inPath.size());
    EXPECT_EQ(run("key B\nwait 1\n"), 0);
    EXPECT_TRUE(app.boxSelecting());
    EXPECT_FALSE(app.lassoSelecting());
}

// A selection is written as an expression of the filter language (its runs of rows, @row), which finds
// the same records again; one too scattered for the language's limits is not written.
TEST_F(ViewerGui, ASelectionIsAnExpressionThatFindsItAgain) {
    EXPECT_EQ(selectionExpression(std::vector<std::uint8_t>{0, 1, 1, 1, 0, 1, 0, 0, 1, 1}), "@row in 1..3 or @row == 5 or @row in 8..9");
    EXPECT_FALSE(selectionExpression(std::vector<std::uint8_t>{0, 0}));
    std::vector<std::uint8_t> scattered(2 * kMaxFilterComparisons + 4, 0);
    for (std::size_t r = 0; r < scattered.size(); r += 2) scattered[r] = 1;
    EXPECT_FALSE(selectionExpression(scattered)) << "more runs than comparisons allowed";
    App& app = viewer_->app();
    const auto view = app.widget("view");
    ASSERT_TRUE(view);
    const float w = view->x1 - view->x0, h = view->y1 - view->y0;
    app.selectInBox(0.3f * w, 0.25f * h, 0.6f * w, 0.7f * h, App::SelectMode::Replace);
    const std::vector<std::size_t> chosen = app.selectedRecords();
    ASSERT_FALSE(chosen.empty());
    const auto expr = selectionExpression(app.selectionMask());
    ASSERT_TRUE(expr);
    app.clearFind();
    EXPECT_TRUE(app.selectedRecords().empty());
    app.find(*expr);
    EXPECT_EQ(app.findError(), "");
    EXPECT_EQ(app.selectedRecords(), chosen);
}

TEST_F(ViewerGui, LinkedViewsBrushTheOneSelection) {
    App& app = viewer_->app();
    EXPECT_EQ(run("click header:data\nclick header:glyphs\nclick header:selection\nclick header:linked\nwait 2\n"), 0);
    const auto scatter = app.widget("linked:scatter");
    ASSERT_TRUE(scatter);
    LinkedViews& linked = app.linkedViews();
    const Table& t = app.table();
    EXPECT_EQ(t.column(linked.xColumn()).name, "X");
    EXPECT_EQ(t.column(linked.yColumn()).name, "Y");
    // a drag from the scatter's centre to 40% right, 30% up: the box of values [0.5, 0.9] x [0.5, 0.8]
    const float w = scatter->x1 - scatter->x0, h = scatter->y1 - scatter->y0;
    EXPECT_EQ(run(fmt::format("drag linked:scatter {} {}\nwait 2\n", 0.4f * w, -0.3f * h)), 0);
    const std::vector<std::size_t> want = linked.inScatterBox(0.5f, 0.5f, 0.9f, 0.8f);
    ASSERT_GT(want.size(), 5u);
    const NormalizedTable n(t);
    for (std::size_t r : want) {
        EXPECT_GE(n.value(linked.xColumn(), r), 0.5f - 0.01f);
        EXPECT_LE(n.value(linked.yColumn(), r), 0.8f + 0.01f);
    }
    const std::vector<std::size_t> got = app.selectedRecords();
    // the box's edges come from pixels: a record on an edge may fall either way
    std::vector<std::size_t> common;
    std::set_intersection(got.begin(), got.end(), want.begin(), want.end(), std::back_inserter(common));
    EXPECT_GE(common.size() + 2, std::max(got.size(), want.size())) << got.size() << " selected, " << want.size() << " in the box";
    std::size_t highlighted = 0;
    for (std::uint8_t m : app.scene().marks) highlighted += (m & kMarkHighlighted) != 0;
    EXPECT_EQ(highlighted, got.size()) << "the 3D view shows the scatter's selection";
    // a second box with Shift held adds its records: from 40% left, 30% down of the centre, [0.1, 0.4] x [0.2, 0.5]
    EXPECT_EQ(run(fmt::format("drag linked:scatter {} {} shift {} {}\nwait 2\n", 0.3f * w, -0.3f * h, -0.4f * w, 0.3f * h)), 0);
    const std::vector<std::size_t> second = linked.inScatterBox(0.1f, 0.2f, 0.4f, 0.5f), both = app.selectedRecords();
    ASSERT_GT(second.size(), 5u);
    EXPECT_TRUE(std::includes(both.begin(), both.end(), got.begin(), got.end())) << "Shift adds: the first box's records stay";
    EXPECT_GE(both.size() + 4, got.size() + second.size());
    EXPECT_LE(both.size(), got.size() + second.size() + 4);
    // a category's bar: exactly its records; Shift adds another's
    const std::size_t kind = *t.find("Kind");
    ASSERT_EQ(linked.bars(t, kind), static_cast<int>(t.column(kind).categories.size()));
    const std::vector<std::size_t> first = linked.inBar(t, kind, 0), other = linked.inBar(t, kind, 1);
    for (std::size_t r : first) EXPECT_EQ(t.column(kind).values[r], 0.0);
    app.selectRecords(first, App::SelectMode::Replace);
    EXPECT_EQ(app.selectedRecords(), first);
    app.selectRecords(other, App::SelectMode::Add);
    EXPECT_EQ(app.selectedRecords().size(), first.size() + other.size());
    // only the records the 3D view draws count
    std::vector<std::uint8_t> drawn(t.rows(), 0);
    drawn[first.front()] = 1;
    EXPECT_EQ(linked.inBar(t, kind, 0, drawn), std::vector<std::size_t>{first.front()});
    // the 3D view's box selection is the mask the linked views draw
    const auto view = app.widget("view");
    ASSERT_TRUE(view);
    app.selectInBox(0, 0, view->x1 - view->x0, view->y1 - view->y0, App::SelectMode::Replace);
    std::size_t inMask = 0;
    for (std::uint8_t m : app.selectionMask()) inMask += m;
    EXPECT_EQ(inMask, app.selectedRecords().size());
    EXPECT_EQ(run("wait 2\n"), 0);
}

TEST_F(ViewerGui, HelpOverlayListsKeysAndMouse) {
    App& app = viewer_->app();
    EXPECT_FALSE(app.widget("help"));
    EXPECT_EQ(run("key F1\nwait 2\n"), 0);
    EXPECT_TRUE(app.helpShown());
    EXPECT_TRUE(app.widget("help"));
    std::string all;
    for (const std::string& line : helpLines()) all += line + "\n";
    for (const char* k : {"left drag", "right or middle drag", "wheel", "click a glyph", "drag the preview", "W A S D Q E", "arrows",
                          "R:", "N:", "V:", "H or Home", "P or F12", "Ctrl+Z", "Ctrl+Y", "F1", "Esc"})
        EXPECT_NE(all.find(k), std::string::npos) << k;
    EXPECT_EQ(run("click button:help\nwait 2\n"), 0);
    EXPECT_FALSE(app.helpShown());
    EXPECT_FALSE(app.widget("help"));
}

// The pointer resting on a glyph shows its record's values beside it (after 0.3 s, one pick per rest),
// with no tone mapped; nothing over the background.
TEST_F(ViewerGui, ThePointerRestingOnAGlyphShowsItsValues) {
    App& app = viewer_->app();
    const std::optional<std::size_t> a = visibleGlyph(app);
    ASSERT_TRUE(a);
    EXPECT_EQ(run(fmt::format("hover-glyph {}\nwait 1\n", *a)), 0);
    EXPECT_FALSE(app.hoveredGlyph()) << "not before the pointer has rested";
    EXPECT_EQ(run(fmt::format("hover-glyph {}\nwait 12\n", *a)), 0);
    ASSERT_EQ(app.hoveredGlyph(), a);
    const std::size_t record = app.scene().glyphs[*a].record;
    const std::string text = app.hoverText();
    EXPECT_EQ(text.rfind(fmt::format("record {}\n", record), 0), 0u) << text;
    const Column& trend = app.table().column(*app.table().find("Trend"));
    EXPECT_NE(text.find("Trend = " + trend.rawText(record)), std::string::npos) << text;
    EXPECT_NE(text.find("Kind = "), std::string::npos) << text;
    EXPECT_EQ(app.voicesPlayed(), 0u) << "no tone is mapped";
    EXPECT_EQ(run("click-view 5 5\nwait 12\n"), 0);
    EXPECT_EQ(app.hoverText(), "") << "the background has no values";
}

TEST_F(ViewerGui, TonesOnHoverPickAndWhileFlying) {
    App& app = viewer_->app();
    EXPECT_NE(app.audioStatus().find("silent"), std::string::npos) << app.audioStatus();  // headless: no device
    const std::optional<std::size_t> a = visibleGlyph(app), b = a ? visibleGlyph(app, *a) : std::nullopt;
    ASSERT_TRUE(a && b);
    // Sound unmapped: the pointer on a glyph plays nothing.
    EXPECT_EQ(run(fmt::format("hover-glyph {}\nwait 1\n", *a)), 0);
    EXPECT_EQ(app.voicesPlayed(), 0u);
    // Mapped to Trend: the glyph's tone at its pitch, once per glyph entered.
    EXPECT_EQ(run(fmt::format("click-view 5 5\nclick dim:Trend\nclick feature:sound\nwait 2\nhover-glyph {}\nwait 1\n", *a)), 0);
    EXPECT_EQ(app.hoveredGlyph(), a);
    ASSERT_EQ(app.voicesPlayed(), 1u);
    const audio::SoundSettings tone;
    EXPECT_FLOAT_EQ(app.lastVoices().at(0).hz, audio::toneFrequency(app.scene().glyphs[*a][Feature::Sound], tone));
    EXPECT_EQ(run(fmt::format("hover-glyph {}\nwait 1\n", *a)), 0);
    EXPECT_EQ(app.voicesPlayed(), 1u);
    // A click picks it and plays it again; another glyph has its own tone, heard from where it is.
    EXPECT_EQ(run(fmt::format("click-glyph {}\nwait 1\nhover-glyph {}\nwait 1\n", *a, *b)), 0);
    EXPECT_EQ(app.voicesPlayed(), 3u);
    EXPECT_FLOAT_EQ(app.lastVoices().at(0).hz, audio::toneFrequency(app.scene().glyphs[*b][Feature::Sound], tone));
    const auto view = app.widget("view");
    const float bx = app.camera().project(glm::vec3(app.scene().glyphs[*b][Feature::X], app.scene().glyphs[*b][Feature::Y],
                                                    app.scene().glyphs[*b][Feature::Z]),
                                          static_cast<int>(view->x1 - view->x0), static_cast<int>(view->y1 - view->y0))
                         .x;
    EXPECT_EQ(app.lastVoices().at(0).direction.x < 0, bx < 0.5f * (view->x1 - view->x0));
    // Flying (W held): sonar, the nearest glyphs one after another.
    const std::size_t played = app.voicesPlayed();
    EXPECT_EQ(run("click-view 5 5\nkey W 20\nwait 1\n"), 0);
    ASSERT_FALSE(audio::nearestGlyphs(app.scene(), app.camera(), 3, 0.3f).empty());
    EXPECT_GT(app.voicesPlayed(), played);
    ASSERT_FALSE(app.lastVoices().empty());
    EXPECT_LE(app.lastVoices().size(), 3u);
    for (std::size_t i = 0; i < app.lastVoices().size(); ++i) EXPECT_FLOAT_EQ(app.lastVoices()[i].delaySeconds, 0.15f * i);
    // Turned off in the preferences: silent.
    Settings s = app.settings();
    s.sound = false;
    app.setSettings(s);
    const std::size_t now = app.voicesPlayed();
    EXPECT_EQ(run(fmt::format("hover-glyph {}\nwait 1\nkey W 20\n", *a)), 0);
    EXPECT_EQ(app.voicesPlayed(), now);
}

// With the view built off the GUI thread (the windowed viewer's way), frames keep coming while a
// slow frame is sliced, and the new picture (and, with the CPU renderer, the preview drawn with it)
// arrives when it is done.
TEST(ViewerAsync, TheGuiRunsWhileAFrameIsBuilt) {
    std::string why;
    if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    ViewerOptions o;
    o.source.records = 1000;
    o.prefs.resolution = 256;  // templates that take a while to make (about a second): the first view is slow
    o.width = 800, o.height = 500;
    o.asyncView = true;
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    EXPECT_TRUE(app.cpuView() || !gl::currentRenderer().empty());
    int framesWhileBusy = 0, frames = 0;
    double longestMs = 0;
    for (; frames < 20000 && (app.viewDraws() == 0 || app.viewBusy()); ++frames) {
        const auto f0 = std::chrono::steady_clock::now();
        viewer.frame();
        if (frames > 0) longestMs = std::max(longestMs, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count());
        if (app.viewBusy()) ++framesWhileBusy;
    }
    // (A figure, not a test: the longest GUI frame meanwhile.)
    std::printf("[ async ] %d GUI frames while the first view was built, the longest %.0f ms\n", framesWhileBusy, longestMs);
    EXPECT_GT(framesWhileBusy, 3) << "the GUI waited for the frame";
    EXPECT_GE(app.viewDraws(), 1u);
    // The picture is the scene's: HD once the camera rests.
    for (int i = 0; i < 20000 && (app.viewMode() != RenderMode::HighDetail || app.viewBusy()); ++i) viewer.frame();
    EXPECT_EQ(app.viewMode(), RenderMode::HighDetail);
    EXPECT_EQ(viewer.runScript("expect-not-blank\n"), 0);
    // The preview came with the view (the CPU renderer's worker draws it).
    EXPECT_GT(litAndColours(app.previewImage()).first, 5.0);
}

// With a window, the preview turned by the mouse is drawn off the GUI thread too (the first turn makes
// the glyph's templates for the preview: about a second at resolution 256): frames keep coming, and the
// turned glyph arrives.
TEST(ViewerAsync, TheTurnedPreviewIsDrawnOffTheGuiThread) {
    std::string why;
    if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    ViewerOptions o;
    o.source.records = 200;
    o.prefs.resolution = 256;
    o.width = 800, o.height = 500;
    o.asyncView = true;
    o.backend = "cpu";
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    for (int i = 0; i < 20000 && (app.viewMode() != RenderMode::HighDetail || app.viewBusy()); ++i) viewer.frame();
    ASSERT_EQ(app.viewMode(), RenderMode::HighDetail);
    viewer.frame();
    const RgbaImage facing = app.previewImage();
    ASSERT_GT(litAndColours(facing).first, 5.0);
    app.turnPreview(50.0f, 0.0f);
    int framesWhileBusy = 0;
    double longestMs = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 20000 && (i == 0 || app.previewBusy()); ++i) {
        const auto f0 = std::chrono::steady_clock::now();
        viewer.frame();
        longestMs = std::max(longestMs, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count());
        framesWhileBusy += app.previewBusy();
    }
    viewer.frame();
    std::printf("[ async ] %d GUI frames while the turned preview was drawn (%.2f s), the longest %.0f ms\n", framesWhileBusy,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), longestMs);
    EXPECT_GT(framesWhileBusy, 3) << "the GUI waited for the preview";
    const RgbaImage turned = app.previewImage();
    ASSERT_EQ(turned.pixels.size(), facing.pixels.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < turned.pixels.size(); i += 4)
        differ += std::abs(turned.pixels[i] - facing.pixels[i]) + std::abs(turned.pixels[i + 1] - facing.pixels[i + 1]) > 24;
    EXPECT_GT(differ, turned.pixels.size() / 4 / 50) << "the preview did not turn";
    // turned back: the facing picture again
    app.turnPreview(-app.previewAzimuth(), -app.previewElevation());
    for (int i = 0; i < 20000 && (i == 0 || app.previewBusy()); ++i) viewer.frame();
    viewer.frame();
    const RgbaImage back = app.previewImage();
    std::size_t stillDiffer = 0;
    for (std::size_t i = 0; i < back.pixels.size(); i += 4) stillDiffer += back.pixels[i] != facing.pixels[i];
    EXPECT_EQ(stillDiffer, 0u);
}

// A glyph type changed while a view is being built does not wait for that build (the worker is still at
// it when the change returns: it used to be waited for, up to a third of a second a change), and the
// view, made of the old shapes, is dropped: the picture that settles is the new type's, as the
// software renderer draws the scene from scratch.
TEST(ViewerAsync, AGlyphTypeChangedWhileAViewIsBuiltNeitherWaitsNorEndsOnTheOldShapes) {
    std::string why;
    if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    ViewerOptions o;
    o.source.records = 300;
    o.prefs.resolution = 256;  // templates that take a while to make: each new type's first view is slow
    o.width = 800, o.height = 500;
    o.asyncView = true;
    o.backend = "cpu";
    o.glyph = "cross";
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    auto settle = [&] {  // as a script's wait-hd, with room for a sanitizer's build: HD and nothing on its way
        for (int i = 0; i < 20000 && !(app.viewMode() == RenderMode::HighDetail && app.viewSettled()); ++i) viewer.frame();
        ASSERT_EQ(viewer.runScript("wait-hd\n"), 0);
    };
    auto typeNamed = [](std::string_view name) -> const GlyphType& {
        const GlyphType* t = findGlyphType(name);
        if (!t) throw std::runtime_error("no glyph type " + std::string(name));
        return *t;
    };
    settle();
    ASSERT_EQ(app.viewMode(), RenderMode::HighDetail);
    const RgbaImage crosses = app.viewImage();
    // The hourglasses' view on its way (many templates at resolution 256: seconds under a sanitizer; the
    // diamonds' few were made within the GUI frame that asked for them, so that their view was over
    // before the change could land during it)
    app.setGlyphType(typeNamed("hourglass"));
    for (int i = 0; i < 20000 && !app.viewBusy(); ++i) viewer.frame();
    ASSERT_TRUE(app.viewBusy());
    app.setGlyphType(typeNamed("diamond"));
    EXPECT_TRUE(app.viewBusy()) << "the change waited for the view being built";
    settle();
    ASSERT_EQ(app.viewMode(), RenderMode::HighDetail);
    ASSERT_EQ(app.scene().type, &typeNamed("diamond"));
    const RgbaImage view = app.viewImage();
    GlyphResources fresh(app.scene().prefs.resolution, app.scene().prefs.templateLevels);
    const RgbaImage expected = renderCpu(app.scene(), app.camera(), fresh, view.width, view.height, {.frame = {.mode = RenderMode::HighDetail}});
    EXPECT_LT(changedPercent(view, expected), 1.0);
    EXPECT_GT(changedPercent(view, crosses), 1.5);  // the shapes did change (diamonds against crosses: 2.7% of the pixels)
}

// A view whose slices would pass the memory budget is said over the last picture, not thrown: on the
// windowed viewer's worker the exception ended the program. The next view that fits clears it.
// Every kind of dimension (quantitative, ordinal, nominal, time) onto every feature of every glyph
// type settles: nothing waits for Run and the view reaches HD within 60 GUI frames (2 s at 30 frames a
// second); a nominal dimension on a colour did not (it rebuilt the view for good).
TEST(ViewerRemap, EveryKindOfDimensionOnEveryFeatureSettles) {
    std::string why;
    if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    test::TempDir dir("remap-walk");
    std::string csv = "X,Y,Z,Amount,Rank,Kind,When\n";
    const char* kinds[] = {"alpha", "beta", "gamma", "delta"};
    for (int r = 0; r < 40; ++r)
        csv += fmt::format("{},{},{},{}.25,{},{},20{:02d}-0{}-15\n", (r * 7 % 40) / 40.0, (r * 13 % 40) / 40.0, (r * 17 % 40) / 40.0, r * 3 % 29, r % 5,
                           kinds[r % 4], 10 + r % 12, 1 + r % 9);
    ViewerOptions o;
    o.source.data = dir.file("k.csv", csv);
    o.prefs.resolution = 24;  // small templates: the walk is about settling, not detail
    o.width = 1280, o.height = 800;
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    ASSERT_EQ(viewer.runScript("wait 2\n"), 0);
    const Table& t = app.table();
    int remaps = 0;
    for (const char* column : {"Amount", "Rank", "Kind", "When"}) {
        const ColumnKind kind = t.column(*t.find(column)).kind;
        SCOPED_TRACE(std::string(column) + " (" + std::string(kindName(kind)) + ")");
        for (const GlyphType* type : glyphTypes()) {
            if (type->name() != "cross" && type->name() != "diamond" && type->name() != "hourglass") continue;
            app.setGlyphType(*type);
            for (const FeatureSpec& f : type->features()) {
                SCOPED_TRACE(std::string(type->name()) + " " + std::string(featureName(f.feature)));
                Mapping m = app.mapping();
                m.bind(f.feature, {.kind = Binding::Kind::Dimension, .column = *t.find(column)});
                app.setMapping(m);
                ++remaps;
                int frames = 0;
                while (frames < 60 && (app.pending() || app.viewMode() != RenderMode::HighDetail || !app.viewSettled())) viewer.frame(), ++frames;
                EXPECT_FALSE(app.pending()) << "waits for Run";
                EXPECT_EQ(app.viewMode(), RenderMode::HighDetail) << "no HD after " << frames << " frames";
                EXPECT_TRUE(app.viewSettled()) << "the view is still being rebuilt after " << frames << " frames";
            }
        }
    }
    EXPECT_GE(remaps, 4 * 3 * 15) << "four kinds onto every feature of three types";
}

// Brushing a 2D range in the scatter selects the records that the equivalent --where selects.
TEST_F(ViewerGui, BrushingARangeSelectsWhatTheEquivalentWhereSelects) {
    App& app = viewer_->app();
    LinkedViews& linked = app.linkedViews();
    const Table& t = app.table();
    const Column &x = t.column(linked.xColumn()), &y = t.column(linked.yColumn());
    const auto rx = x.range(), ry = y.range();
    ASSERT_TRUE(rx && ry);
    const float x0 = 0.2f, x1 = 0.7f, y0 = 0.35f, y1 = 0.9f;  // on [0, 1], as the scatter's axes
    auto data = [](const std::pair<double, double>& r, float u) { return r.first + static_cast<double>(u) * (r.second - r.first); };
    const std::string where = fmt::format("{} in {:.17g}..{:.17g} and {} in {:.17g}..{:.17g}", x.name, data(*rx, x0), data(*rx, x1), y.name,
                                          data(*ry, y0), data(*ry, y1));
    const std::vector<std::uint8_t> keep = RecordFilter::parse(where, t).evaluate(t);
    std::vector<std::size_t> want;
    for (std::size_t r = 0; r < keep.size(); ++r)
        if (keep[r]) want.push_back(r);
    ASSERT_GT(want.size(), 5u);
    app.selectRecords(linked.inScatterBox(x0, y0, x1, y1), App::SelectMode::Replace);
    EXPECT_EQ(app.selectedRecords(), want) << where;
}

TEST(ViewerAsync, AViewOverTheMemoryBudgetIsSaidNotThrown) {
    std::string why;
    if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    const ResourceLimits before = resourceLimits();
    struct Restore {
        ResourceLimits limits;
        ~Restore() { setResourceLimits(limits); }
    } restore{before};
    // What the process holds now and 384 MiB more: HD stacks of 128 planes of 256^2 texels for 1000
    // glyphs need about 770 MiB (the navigation view's, 16 planes of 64^2, a few).
    long pages = 0, resident = 0;
    std::ifstream("/proc/self/statm") >> pages >> resident;
    ResourceLimits tight = before;
    tight.memoryBudget = static_cast<std::size_t>(resident) * static_cast<std::size_t>(sysconf(_SC_PAGESIZE)) + (std::size_t{384} << 20);
    setResourceLimits(tight);
    ViewerOptions o;
    o.source.records = 1000;
    o.width = 1280, o.height = 800;  // the window's default: glyphs large enough for those stacks
    o.asyncView = true;
    o.backend = "cpu";
    o.prefs.slicing.planes = 128;
    o.prefs.slicing.textureSize = 256;
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    for (int i = 0; i < 20000 && (app.viewError().empty() || app.viewBusy()); ++i) viewer.frame();
    EXPECT_NE(app.viewError().find("memory budget"), std::string::npos) << app.viewError();
    EXPECT_EQ(app.viewMode(), RenderMode::Navigation);  // the navigation view fitted and stays
    for (int i = 0; i < 5; ++i) viewer.frame();  // frames keep coming
    EXPECT_EQ(viewer.runScript("wait-hd\n"), 1);  // said at once, not after 600 frames
    // A view that fits (the budget lifted: under AddressSanitizer what the process holds grows past the
    // tight one by itself): HD, and the error gone.
    setResourceLimits(before);
    Settings s = app.settings();
    s.prefs.slicing.planes = 16;
    s.prefs.slicing.textureSize = 64;
    app.setSettings(s);
    EXPECT_EQ(viewer.runScript("wait-hd\n"), 0);
    EXPECT_EQ(app.viewError(), "");
    EXPECT_EQ(app.viewMode(), RenderMode::HighDetail);
}

// With a window, the data panel reads a source off the GUI thread: frames keep coming while a slow query
// runs, the table arrives when it is read, a script waits for it, a failed read changes nothing.
TEST(ViewerAsync, TheGuiRunsWhileDataIsRead) {
    std::string why;
    if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    test::TempDir dir;
    const std::string db = dir.file("slow.sqlite").string();
    sqlite3* h = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
    std::string sql = "CREATE TABLE t (X REAL, Y REAL, Z REAL);";
    for (int i = 0; i < 20; ++i) sql += fmt::format("INSERT INTO t VALUES ({}, {}, {});", i * 0.05, (i * 7 % 20) * 0.05, i * 0.01);
    ASSERT_EQ(sqlite3_exec(h, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    // A query that takes a while (counting to a million first): half a second or so.
    const std::string slow = "SELECT X, Y, Z FROM t WHERE (WITH RECURSIVE c(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM c WHERE i < 1000000) "
                             "SELECT count(*) FROM c) > 0";
    ViewerOptions o;
    o.source.records = 300;
    o.width = 800, o.height = 500;
    o.asyncView = true;
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    for (int i = 0; i < 20000 && (app.viewDraws() == 0 || app.viewBusy()); ++i) viewer.frame();
    ASSERT_EQ(app.table().rows(), 300u);
    app.beginOpen(SourceSpec{.data = db, .query = slow});
    EXPECT_TRUE(app.readingData());
    app.beginOpen(SourceSpec{.data = db, .table = "t"});  // one read at a time: ignored
    int framesWhileReading = 0;
    const auto start = std::chrono::steady_clock::now();
    while (app.readingData() && std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
        viewer.frame();
        if (!app.readingData()) break;
        ++framesWhileReading;
        EXPECT_EQ(app.table().rows(), 300u);  // the old table until the new one is read
    }
    std::printf("[ async ] %d GUI frames while the query ran (%.2f s)\n", framesWhileReading,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    EXPECT_FALSE(app.readingData());
    EXPECT_GT(framesWhileReading, 3) << "the GUI waited for the read";
    EXPECT_EQ(app.dataError(), "");
    EXPECT_EQ(app.table().rows(), 20u);
    EXPECT_EQ(app.scene().glyphs.size(), 20u);
    EXPECT_EQ(app.source().query, slow);
    // Reload after the table grew: the script's next line runs once the read is done.
    ASSERT_EQ(sqlite3_exec(h, "INSERT INTO t VALUES (0.5, 0.5, 0.5), (0.6, 0.6, 0.6);", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(h);
    EXPECT_EQ(viewer.runScript("click header:source\nwait 2\nclick button:reload-data\nexpect-glyphs 22\n"), 0);
    EXPECT_EQ(app.table().rows(), 22u);
    // A read that fails: its error in the panel, the table as it was.
    app.beginOpen(SourceSpec{.data = db, .table = "nothere"});
    for (int i = 0; i < 20000 && app.readingData(); ++i) viewer.frame();
    EXPECT_NE(app.dataError().find("nothere"), std::string::npos) << app.dataError();
    EXPECT_EQ(app.table().rows(), 22u);
    EXPECT_EQ(app.scene().glyphs.size(), 22u);
}

// Find and filter (seed H.3 task 5): the search field highlights the records an expression matches and
// flies to them; a range per dimension brushes the records outside it away, with counts.
constexpr const char* kOpenFindPanel = "click header:data\nwait 2\nclick header:find\nwait 2\n";  // the mapping panel folded

// The search is in the run bar too, in sight with every panel as it is (Find and filter folded, the
// mapping panel open): the same matches as the panel's field.
// A threshold at `fraction` of the Radius column's range, and how many records lie above it.
std::pair<double, std::size_t> radiusAbove(const App& app, double fraction) {
    const Column& radius = app.table().column(*app.table().find("Radius"));
    const auto range = radius.range();
    const double threshold = range->first + fraction * (range->second - range->first);
    std::size_t above = 0;
    for (double v : radius.values) above += v > threshold;
    return {threshold, above};
}

TEST_F(ViewerGui, FindIsReachableWithoutUnfoldingAPanel) {
    App& app = viewer_->app();
    const auto [threshold, expected] = radiusAbove(app, 0.7);
    ASSERT_GT(expected, 0u);
    EXPECT_EQ(run(fmt::format("click field:quick-find\ntype Radius > {}\nclick button:quick-find\nwait 3\n", threshold)), 0);
    EXPECT_EQ(app.findError(), "");
    EXPECT_EQ(app.foundCount(), expected);
}

TEST_F(ViewerGui, FindHighlightsTheMatchesAndFliesToThem) {
    App& app = viewer_->app();
    const Camera before = app.camera();
    const Column& radius = app.table().column(*app.table().find("Radius"));
    const auto [threshold, expected] = radiusAbove(app, 0.85);
    ASSERT_GT(expected, 0u);
    ASSERT_LT(expected, 100u);
    EXPECT_EQ(run(fmt::format("{}click field:find\ntype Radius > {}\nclick button:find\nwait-hd\n", kOpenFindPanel, threshold)), 0);
    EXPECT_EQ(app.findError(), "");
    EXPECT_EQ(app.foundCount(), expected);
    std::size_t highlighted = 0, dimmed = 0;
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (std::size_t g = 0; g < app.scene().glyphs.size(); ++g) {
        const std::uint8_t m = app.scene().marks.at(g);
        const bool match = radius.values[app.scene().glyphs[g].record] > threshold;
        EXPECT_EQ((m & kMarkHighlighted) != 0, match) << g;
        EXPECT_EQ((m & kMarkDimmed) != 0, !match) << g;
        highlighted += match, dimmed += !match;
        if (match) {
            const glm::vec3 c = placeGlyph(app.scene().glyphs[g], app.scene().prefs).centre;
            lo = glm::min(lo, c), hi = glm::max(hi, c);
        }
    }
    EXPECT_EQ(highlighted, expected);
    EXPECT_EQ(dimmed, 200u - expected);
    // the camera looks at the matches' middle, as closely as lets them all be seen, and has not turned
    EXPECT_LT(glm::length(app.camera().target - 0.5f * (lo + hi)), 1e-4f);
    EXPECT_GE(app.camera().zoom, before.zoom);
    EXPECT_EQ(app.camera().azimuth, before.azimuth);
    const auto view = app.widget("view");
    ASSERT_TRUE(view);
    const int w = static_cast<int>(view->x1 - view->x0), h = static_cast<int>(view->y1 - view->y0);
    for (const glm::vec3& corner : {lo, hi}) {
        const glm::vec3 p = app.camera().project(corner, w, h);
        EXPECT_GE(p.x, 0.0f);
        EXPECT_LE(p.x, static_cast<float>(w));
        EXPECT_GE(p.y, 0.0f);
        EXPECT_LE(p.y, static_cast<float>(h));
    }
    // A bad expression says what is wrong and changes nothing; Clear takes the highlight away.
    EXPECT_EQ(run("click field:find\ntype  and\nclick button:find\nwait 2\n"), 0);
    EXPECT_NE(app.findError().find("find"), std::string::npos) << app.findError();
    EXPECT_EQ(app.foundCount(), expected);
    EXPECT_EQ(run("click button:clear-find\nwait 2\n"), 0);
    for (std::uint8_t m : app.scene().marks) EXPECT_EQ(m & (kMarkHighlighted | kMarkDimmed), 0);
}

TEST_F(ViewerGui, RangesBrushTheRecordsAndCountThem) {
    App& app = viewer_->app();
    const std::size_t radius = *app.table().find("Radius"), x = *app.table().find("X");
    auto inside = [&](std::size_t column, const App::Brush& b, std::size_t row) {
        const double v = app.table().column(column).values[row];
        return v >= b.lo && v <= b.hi;
    };
    // a click on the middle of Radius's lower end puts it about halfway up
    EXPECT_EQ(run(std::string(kOpenFindPanel) + "click range-lo:Radius\nwait-hd\n"), 0);
    const App::Brush r = app.brush(radius);
    EXPECT_TRUE(r.active());
    EXPECT_GT(r.lo, r.min + 0.3 * (r.max - r.min));
    EXPECT_LT(r.lo, r.min + 0.7 * (r.max - r.min));
    EXPECT_EQ(r.hi, r.max);
    std::size_t expected = 0;
    for (std::size_t row = 0; row < app.table().rows(); ++row) expected += inside(radius, r, row);
    EXPECT_EQ(r.inRange, expected);
    EXPECT_EQ(app.keptCount(), expected);
    EXPECT_EQ(app.scene().glyphs.size(), expected);
    // a second range: records inside both are drawn
    EXPECT_EQ(run("drag range-hi:X -60 0\nwait-hd\n"), 0);
    const App::Brush b = app.brush(x);
    EXPECT_LT(b.hi, b.max);
    std::size_t both = 0;
    for (std::size_t row = 0; row < app.table().rows(); ++row) both += inside(radius, r, row) && inside(x, b, row);
    EXPECT_LT(both, expected);
    EXPECT_EQ(app.scene().glyphs.size(), both);
    for (const GlyphInstance& g : app.scene().glyphs) EXPECT_TRUE(inside(radius, r, g.record) && inside(x, b, g.record)) << g.record;
    // reset: all of them again
    EXPECT_EQ(run("click button:reset-ranges\nwait-hd\n"), 0);
    EXPECT_EQ(app.scene().glyphs.size(), 200u);
    EXPECT_FALSE(app.brush(radius).active());
}

// The data panel opens other data: a CSV file typed into the path field (the mapping keeps what the new
// table has by name), an SQLite file's table chosen from its list, a reload after the file changed; a
// path that cannot be read shows its error in the panel and changes nothing.
TEST_F(ViewerGui, DataPanelOpensReloadsAndReportsErrors) {
    App& app = viewer_->app();
    test::TempDir dir;
    std::string csv = "X,Y,Engine_displacement,Make\n";
    for (int i = 0; i < 30; ++i) csv += fmt::format("{},{},{},{}\n", i * 0.1, (i * 7 % 30) * 0.1, 1000 + 50 * i, i % 3 ? "Alder" : "Birch");
    const std::string path = dir.write("cars.csv", csv).string();
    const std::string open = "click header:source\nwait 2\nclick field:data-path\ntype " + path + "\nwait 2\nclick button:open-data\nwait-hd\n";
    EXPECT_EQ(run(open), 0);
    EXPECT_EQ(app.dataError(), "");
    EXPECT_EQ(app.table().rows(), 30u);
    EXPECT_EQ(app.scene().glyphs.size(), 30u);
    EXPECT_EQ(app.table().column(app.mapping().binding(Feature::X).column).name, "X");  // kept by name
    EXPECT_EQ(app.table().column(app.mapping().binding(Feature::Y).column).name, "Y");
    EXPECT_EQ(app.undoDepth(), 0u);
    EXPECT_NE(app.dataMessage().find("30 records"), std::string::npos) << app.dataMessage();
    // the file grows: Reload reads it again
    csv += "3.5,0.5,2600,Birch\n";
    dir.write("cars.csv", csv);
    EXPECT_EQ(run("click button:reload-data\nwait-hd\n"), 0);
    EXPECT_EQ(app.table().rows(), 31u);
    EXPECT_EQ(app.scene().glyphs.size(), 31u);
    // a path that is not there: the error names it, the table stays
    EXPECT_EQ(run("click field:data-path\ntype .missing\nclick button:open-data\nwait 2\n"), 0);
    // (the text goes in where the click put the cursor: the path is wrong, whatever it is)
    EXPECT_NE(app.dataError().find(".missing"), std::string::npos) << app.dataError();
    EXPECT_NE(app.dataError().find("no such file"), std::string::npos) << app.dataError();
    EXPECT_EQ(app.table().rows(), 31u);
    EXPECT_EQ(app.scene().glyphs.size(), 31u);
    // an SQLite file: its tables are listed; the one chosen opens
    const std::string db = dir.file("two.sqlite").string();
    sqlite3* h = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(h, "CREATE TABLE small (X REAL, Y REAL, Z REAL); INSERT INTO small VALUES (0.1, 0.2, 0.3), (0.7, 0.8, 0.9);"
                              "CREATE TABLE other (P REAL, Q REAL, R REAL); INSERT INTO other VALUES (1, 2, 3), (4, 5, 6), (7, 8, 9);",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(h);
    ASSERT_TRUE(app.openData(SourceSpec{.data = path}));  // the path field holds the CSV's path again
    EXPECT_EQ(run(fmt::format("click header:source\nwait 2\n")), 0);
    ASSERT_TRUE(app.openData(SourceSpec{.data = db, .table = "other"}));
    EXPECT_EQ(app.table().rows(), 3u);
    EXPECT_EQ(app.scene().glyphs.size(), 3u);
    EXPECT_NE(app.dataMessage().find("the default mapping for x (X), y (Y)"), std::string::npos) << app.dataMessage();  // no X, Y there
    EXPECT_EQ(app.table().column(app.mapping().binding(Feature::X).column).name, "P");
    EXPECT_FALSE(app.openData(SourceSpec{.data = db, .table = "nothere"}));
    EXPECT_NE(app.dataError().find("nothere"), std::string::npos) << app.dataError();
    EXPECT_EQ(app.table().rows(), 3u);
}

// The 3D view as a stereo pair (a preference, undoable like the others): each eye in perspective with its
// off-axis frustum, the pair put together as render --stereo does, framed for one eye's picture.
TEST_F(ViewerGui, StereoViewsShowBothEyes) {
    App& app = viewer_->app();
    const RgbaImage mono = app.viewImage();
    for (StereoMode mode : {StereoMode::Anaglyph, StereoMode::SideBySide}) {
        SCOPED_TRACE(std::string(stereoModeName(mode)));
        Settings s = app.settings();
        s.stereo = {.mode = mode, .separation = 0.2f};
        app.setSettings(s);
        EXPECT_EQ(run("wait-hd\n"), 0);
        EXPECT_EQ(app.camera().projection, Projection::Perspective);
        const RgbaImage view = app.viewImage();
        int w = 0, h = 0;
        stereoViewEyes(mode, app.scene(), view.width, view.height, w, h);
        RgbaImage eyes[2];
        for (int e = 0; e < 2; ++e) {
            GlyphResources res(app.scene().prefs.resolution, app.scene().prefs.templateLevels);
            eyes[e] = renderCpu(app.scene(), stereoEye(app.camera(), e == 0 ? -1 : 1, s.stereo), res, w, h, {.frame = {.mode = RenderMode::HighDetail}});
        }
        // Anaglyph: the two eyes' whole pictures in one (side by side, each eye's plot with one legend
        // beside the pair: ViewerStereo in viewer_panels_test.cpp).
        if (mode == StereoMode::Anaglyph) {
            EXPECT_LT(changedPercent(view, composeStereo(eyes[0], eyes[1], mode)), 1.0);
        }
        EXPECT_GT(changedPercent(eyes[0], eyes[1]), 1.0);  // the eyes differ: parallax
        EXPECT_GT(changedPercent(view, mono), 5.0);
        // A click picks what the eye's picture shows there (side by side: the right half is the right eye).
        if (mode == StereoMode::SideBySide) {
            GlyphResources res(app.scene().prefs.resolution, app.scene().prefs.templateLevels);
            const Camera right = stereoEye(app.camera(), 1, s.stereo);
            int picked = 0;
            for (std::size_t g = 0; g < app.scene().glyphs.size() && picked < 3; g += 7) {
                const glm::vec3 c = placeGlyph(app.scene().glyphs[g], app.scene().prefs).centre;
                const glm::vec3 p = right.project(c, w, h);
                const auto hit = pick(app.scene(), right, res, std::floor(p.x) + 0.5f, std::floor(p.y) + 0.5f, w, h);
                if (!hit) continue;
                app.selectAt(std::floor(p.x) + 0.5f + static_cast<float>(w), std::floor(p.y) + 0.5f);
                ASSERT_TRUE(app.selectedGlyph());
                EXPECT_EQ(*app.selectedGlyph(), hit->glyph);
                ++picked;
            }
            EXPECT_GT(picked, 0);
        }
    }
    // undo brings the single view back
    EXPECT_EQ(run("key Ctrl+Z\nwait-hd\nkey Ctrl+Z\nwait-hd\n"), 0);
    EXPECT_EQ(app.settings().stereo.mode, StereoMode::Off);
}

TEST(ViewerClusters, ClusterGlyphsOpenAsTheCameraFliesIntoThem) {
    std::string why;
    if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    ViewerOptions o;
    o.source.records = 300;
    o.width = 960;
    o.height = 640;
    o.glyph = "cross";
    o.cluster = parseClusterSpec("k-means:2");
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    ASSERT_EQ(viewer.runScript("wait-hd\n"), 0);
    ASSERT_TRUE(app.scene().clusters);
    const ClusterSet& set = *app.scene().clusters;
    ASSERT_EQ(set.groups.size(), 2u);
    EXPECT_EQ(app.scene().glyphs.size(), 302u);
    // From the home view both are closed: their members are not drawn.
    for (const ClusterGroup& g : set.groups) {
        EXPECT_EQ(app.scene().glyphs[g.shell].opacity, 1.0f);
        for (std::uint32_t m : g.members) ASSERT_EQ(app.scene().glyphs[m].opacity, 0.0f);
    }
    // A click on a cluster glyph shows its group.
    const ClusterGroup& g0 = set.groups[0];
    EXPECT_EQ(viewer.runScript(fmt::format("click-glyph {}\nexpect-selected cluster\nexpect-detail {}: {} records\n", g0.shell, g0.label,
                                           g0.members.size())),
              0);
    EXPECT_NE(app.detailText().find("k-means++ (K = 2"), std::string::npos) << app.detailText();
    // Flying into it: its members show, its shell fades out; the other stays closed.
    const RgbaImage before = app.viewImage();
    app.camera().target = placeGlyph(app.scene().glyphs[g0.shell], app.scene().prefs).centre;
    app.camera().zoom *= 6.0f;
    ASSERT_EQ(viewer.runScript("click-view 5 5\nwait 2\nwait-hd\n"), 0);
    EXPECT_EQ(app.scene().glyphs[g0.shell].opacity, 0.0f);
    for (std::uint32_t m : g0.members) EXPECT_EQ(app.scene().glyphs[m].opacity, 1.0f);
    EXPECT_GT(changedPercent(app.viewImage(), before), 5.0);
    // Out again: closed.
    app.camera().zoom /= 6.0f;
    ASSERT_EQ(viewer.runScript("click-view 5 5\nwait 2\nwait-hd\n"), 0);
    EXPECT_EQ(app.scene().glyphs[g0.shell].opacity, 1.0f);
    EXPECT_EQ(app.scene().glyphs[g0.members[0]].opacity, 0.0f);
}

TEST_F(ViewerGui, TheFindPanelGroupsRecordsIntoClusterGlyphs) {
    App& app = viewer_->app();
    EXPECT_EQ(run(std::string(kOpenFindPanel) + "click field:cluster\ntype k-means:0\nclick button:cluster\nwait 2\n"), 0);
    EXPECT_NE(app.clusterError().find("--cluster"), std::string::npos) << app.clusterError();
    EXPECT_FALSE(app.scene().clusters);
    EXPECT_EQ(app.scene().glyphs.size(), 200u);
    // A nominal dimension cannot be clustered by k-means: said, nothing changes.
    app.setClusters("k-means:2:Kind");
    EXPECT_NE(app.clusterError().find("nominal"), std::string::npos) << app.clusterError();
    EXPECT_EQ(app.scene().glyphs.size(), 200u);
    app.setClusters("k-means:3");
    EXPECT_TRUE(app.clusterError().empty()) << app.clusterError();
    ASSERT_TRUE(app.scene().clusters);
    EXPECT_EQ(app.scene().glyphs.size(), 203u);
    EXPECT_EQ(run("wait-hd\nclick button:uncluster\nwait 2\nwait-hd\n"), 0);
    EXPECT_FALSE(app.scene().clusters);
    EXPECT_EQ(app.scene().glyphs.size(), 200u);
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
