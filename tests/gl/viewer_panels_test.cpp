// Movable panels in the viewer (apps/viewer/panel_windows.cpp), headless: a panel floated and moved
// keeps its widgets clickable at their new place; hidden, its widgets are gone and the 3D view grows;
// a floating panel let go near an edge docks there; the layout survives a restart through the layout
// file, and a corrupt one is refused with a message, the default used. And the stereo pair side by side:
// each eye half the plot at full height, one legend.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "app.h"
#include "frame_pacer.h"
#include "support/temp_dir.h"
#include "view_renderer.h"
#include "viewer.h"
#include "vol/render_gl/egl_context.h"
#include "vol/scene/overlay/plot_overlay.h"

namespace vol::viewer {
namespace {

ViewerOptions panelViewer(const std::string& layoutFile = "") {
    ViewerOptions o;
    o.source.records = 120;
    o.width = 1280;
    o.height = 800;
    o.headless = true;
    o.layoutFile = layoutFile;
    return o;
}

std::string readAll(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

#define SKIP_WITHOUT_EGL()                                                                             \
    do {                                                                                               \
        std::string why;                                                                               \
        if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why; \
    } while (0)

TEST(ViewerPanels, AFloatedPanelKeepsItsWidgetsClickableAtItsNewPlace) {
    SKIP_WITHOUT_EGL();
    HeadlessViewer viewer(panelViewer());
    App& app = viewer.app();
    ASSERT_EQ(viewer.runScript("wait 2\n"), 0);
    const auto before = app.widget("dim:Radius");
    ASSERT_TRUE(before);
    EXPECT_LT(before->x1, 471.0f);  // in the sidebar
    ASSERT_EQ(viewer.runScript("panel data float 700 90\nwait 2\nexpect-panel data float\n"), 0);
    const auto after = app.widget("dim:Radius");
    ASSERT_TRUE(after);
    EXPECT_GE(after->x0, 700.0f);
    EXPECT_FALSE(app.widget("header:data"));  // a window of its own, no header in the sidebar
    // Clicked where it now is, it maps as in the sidebar.
    EXPECT_EQ(viewer.runScript("click dim:Radius\nclick feature:head_colour2\nexpect-mapping head_colour2 Radius\n"), 0);
    // Moved by its title bar, its widgets follow.
    ASSERT_EQ(viewer.runScript("drag panel-title:data 100 60\nwait 2\nexpect-panel data float\n"), 0);
    const auto moved = app.widget("dim:Radius");
    ASSERT_TRUE(moved);
    EXPECT_NEAR(moved->x0 - after->x0, 100.0f, 2.0f);
    EXPECT_NEAR(moved->y0 - after->y0, 60.0f, 2.0f);
    EXPECT_EQ(viewer.runScript("rightclick feature:head_colour2\nexpect-mapping head_colour2 none\n"), 0);
    // Let go near the right edge: docked into a right column, the view narrowed to what is left.
    const auto title = app.widget("panel-title:data");
    ASSERT_TRUE(title);
    EXPECT_EQ(viewer.runScript(fmt::format("drag panel-title:data {} 0\nwait 2\nexpect-panel data right\n", 1275.0f - title->x1)), 0);
    EXPECT_EQ(app.viewRect().x1, 1280.0f - PanelLayout::kColumnWidth);
    ASSERT_TRUE(app.widget("header:data"));
    EXPECT_GE(app.widget("header:data")->x0, 1280.0f - PanelLayout::kColumnWidth);
    // The header's float button and its drag detach it again; the window's dock button brings it back.
    EXPECT_EQ(viewer.runScript("click panel-float:data\nwait 2\nexpect-panel data float\nclick panel-dock:data\nwait 1\nexpect-panel data left\n"
                               "drag header:source 300 150\nwait 2\nexpect-panel source float\n"),
              0);
}

TEST(ViewerPanels, AHiddenPanelsWidgetsAreGoneAndTheViewGrows) {
    SKIP_WITHOUT_EGL();
    HeadlessViewer viewer(panelViewer());
    App& app = viewer.app();
    ASSERT_EQ(viewer.runScript("panel legend right\nwait-hd\n"), 0);
    EXPECT_EQ(app.viewRect().x1, 1280.0f - PanelLayout::kColumnWidth);
    const int narrow = app.viewImage().width;
    ASSERT_EQ(viewer.runScript("panel legend hide\nwait-hd\nexpect-panel legend hidden\n"), 0);
    EXPECT_FALSE(app.widget("header:legend"));
    EXPECT_EQ(app.viewImage().width, narrow + static_cast<int>(PanelLayout::kColumnWidth));
    ASSERT_EQ(viewer.runScript("panel data hide\nwait 2\n"), 0);
    EXPECT_FALSE(app.widget("dim:Radius"));
    EXPECT_FALSE(app.widget("header:data"));
    // Every panel hidden: the Run bar alone as a strip along the top, the view the whole width below it.
    std::string hideAll;
    for (const char* p : {"time", "source", "glyphs", "selection", "find", "preferences", "run", "linked"}) hideAll += fmt::format("panel {} hide\n", p);
    ASSERT_EQ(viewer.runScript(hideAll + "wait-hd\nexpect-not-blank\n"), 0);
    EXPECT_EQ(app.viewRect().x0, 0.0f);
    EXPECT_EQ(app.viewImage().width, 1280);
    ASSERT_TRUE(app.widget("button:run"));
    EXPECT_LT(app.widget("button:run")->y1, PanelLayout::kStripHeight);
    // Shown again from the Panels menu, in its place.
    ASSERT_EQ(viewer.runScript("click button:panels\nwait 1\nclick panel-shown:data\nwait 2\nexpect-panel data left\n"), 0);
    ASSERT_TRUE(app.widget("dim:Radius"));
    EXPECT_EQ(app.viewRect().x0, PanelLayout::kColumnWidth);
}

TEST(ViewerPanels, TheLayoutSurvivesARestart) {
    SKIP_WITHOUT_EGL();
    test::TempDir dir("viewer-panels");
    const std::string file = dir.file("panels.layout").string();
    {
        HeadlessViewer first(panelViewer(file));
        ASSERT_EQ(first.runScript("panel data float 720 100\npanel legend hide\npanel sidebar right\nwait 2\n"), 0);
    }
    ASSERT_TRUE(std::filesystem::is_regular_file(file));
    HeadlessViewer second(panelViewer(file));
    App& app = second.app();
    ASSERT_EQ(second.runScript("wait 2\nexpect-panel data float\nexpect-panel legend hidden\nexpect-panel run right\n"), 0);
    EXPECT_TRUE(app.panelLayout().sidebarRight);
    ASSERT_TRUE(app.widget("dim:Radius"));
    EXPECT_GE(app.widget("dim:Radius")->x0, 720.0f);
    ASSERT_TRUE(app.widget("button:run"));
    EXPECT_GE(app.widget("button:run")->x0, 1280.0f - PanelLayout::kColumnWidth);
    EXPECT_EQ(app.viewRect().x0, 0.0f);
    EXPECT_FALSE(app.widget("header:legend"));
    // Floating over the 3D view from the first frame, the panel (not the view) takes the clicks.
    EXPECT_EQ(second.runScript("click dim:Radius\nclick feature:head_colour2\nexpect-mapping head_colour2 Radius\n"), 0);
}

TEST(ViewerPanels, ACorruptLayoutFileIsRefusedAndTheDefaultUsed) {
    SKIP_WITHOUT_EGL();
    test::TempDir dir("viewer-panels");
    const std::string bad = "volumetrics-panels 1\npanel data float 1e9 0 0 0\n";
    const std::string file = dir.file("panels.layout", bad);
    HeadlessViewer viewer(panelViewer(file));
    App& app = viewer.app();
    ASSERT_EQ(viewer.runScript("wait 2\nexpect-panel data left\npanel legend hide\nwait 1\n"), 0);
    EXPECT_NE(app.statusAlert().find(file + ": line 2"), std::string::npos) << app.statusAlert();
    EXPECT_NE(app.statusAlert().find("default panel layout"), std::string::npos);
    EXPECT_EQ(app.viewRect().x0, PanelLayout::kColumnWidth);
    EXPECT_EQ(readAll(file), bad);  // left as it was, not written over
}


// The box round the glyphs' colours (saturated pixels: not the grey axes, ticks and notes) in columns
// [x0, x1) of a picture; nullopt when none.
std::optional<Rect> glyphBox(const RgbaImage& img, int x0, int x1) {
    std::optional<Rect> box;
    for (int y = 0; y < img.height; ++y)
        for (int x = std::max(0, x0); x < std::min(x1, img.width); ++x) {
            const std::uint8_t* p = img.at(x, y);
            if (std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) < 80) continue;
            const auto fx = static_cast<float>(x), fy = static_cast<float>(y);
            if (!box) box = Rect{fx, fy, fx + 1, fy + 1};
            box->x0 = std::min(box->x0, fx), box->y0 = std::min(box->y0, fy), box->x1 = std::max(box->x1, fx + 1), box->y1 = std::max(box->y1, fy + 1);
        }
    return box;
}

RgbaImage viewOf(ViewerOptions o) {
    HeadlessViewer viewer(o);
    EXPECT_EQ(viewer.runScript("wait-hd\n"), 0);
    return viewer.app().viewImage();
}

// Side by side, each eye has half the columns left of the legend at the view's full height (not a
// half view with a legend of its own): its glyphs as large as those of a mono view of the eye's size
// with the legend elsewhere; the legend is drawn once, beside the pair, as the mono view of the whole
// size draws it.
TEST(ViewerStereo, SideBySideEyesHaveHalfThePlotAtFullHeightAndOneLegend) {
    SKIP_WITHOUT_EGL();
    ViewerOptions o = panelViewer();
    o.source.records = 200;
    o.stereo = {.mode = StereoMode::SideBySide};
    RgbaImage pair;
    int eyeW = 0, eyeH = 0, plot = 0;
    {
        HeadlessViewer stereo(o);  // one headless viewer at a time (EGL and ImGui per thread)
        App& app = stereo.app();
        ASSERT_EQ(stereo.runScript("wait-hd\n"), 0);
        pair = app.viewImage();
        stereoViewEyes(StereoMode::SideBySide, app.scene(), pair.width, pair.height, eyeW, eyeH);
        plot = glyphAreaRight(app.scene(), pair.width, pair.height);
    }
    const int W = pair.width, H = pair.height;
    EXPECT_EQ(eyeH, H);
    EXPECT_EQ(eyeW, plot / 2);
    ASSERT_LT(plot, W);  // the scene has a legend
    // A mono view of one eye's size, the legend off (the pair's is beside it), in perspective.
    ViewerOptions m = panelViewer();
    m.source.records = 200;
    m.prefs.legend = false;
    m.camera.projection = Projection::Perspective;
    m.width = static_cast<int>(PanelLayout::kColumnWidth) + eyeW;
    const RgbaImage mono = viewOf(m);
    ASSERT_EQ(mono.width, eyeW);
    const auto want = glyphBox(mono, 0, mono.width);
    ASSERT_TRUE(want);
    for (int e = 0; e < 2; ++e) {
        SCOPED_TRACE(e == 0 ? "left eye" : "right eye");
        const auto got = glyphBox(pair, e * eyeW, (e + 1) * eyeW);
        ASSERT_TRUE(got);
        EXPECT_NEAR(got->y1 - got->y0, want->y1 - want->y0, 0.1f * (want->y1 - want->y0));
        EXPECT_NEAR(got->x1 - got->x0, want->x1 - want->x0, 0.15f * (want->x1 - want->x0));
        EXPECT_GT(got->x1 - got->x0, 0.3f * static_cast<float>(eyeW));  // not shrunk to a thumbnail
    }
    // The legend, once: the pair's columns right of the eyes are the mono view's legend column.
    ViewerOptions full = panelViewer();
    full.source.records = 200;
    full.camera.projection = Projection::Perspective;
    const RgbaImage whole = viewOf(full);
    ASSERT_EQ(whole.width, W);
    RgbaImage legendPair(W - plot, H), legendMono(W - plot, H);
    for (int y = 0; y < H; ++y) {
        std::copy_n(pair.at(plot, y), static_cast<std::size_t>(W - plot) * 4, legendPair.at(0, y));
        std::copy_n(whole.at(plot, y), static_cast<std::size_t>(W - plot) * 4, legendMono.at(0, y));
    }
    const auto legendColours = glyphBox(legendPair, 0, W - plot);
    ASSERT_TRUE(legendColours);  // its ramps are there
    std::size_t differ = 0;
    for (std::size_t i = 0; i < legendPair.pixels.size(); ++i) differ += std::abs(legendPair.pixels[i] - legendMono.pixels[i]) > 8;
    EXPECT_LT(static_cast<double>(differ) / static_cast<double>(legendPair.pixels.size()), 0.01);
}

}  // namespace
}  // namespace vol::viewer

// The windowed loop's wait for a view on its way fills only what a frame's own work leaves of 1/30 s:
// frames of 10 ms work leave about 23 ms; one frame of 30 ms among the last eight leaves nothing, so a
// frame that shows a new view (dearer) is not stretched past the period by the wait before it.
TEST(FramePacing, TheWaitForAViewFillsOnlyWhatTheFramesWorkLeaves) {
    using namespace std::chrono_literals;
    vol::viewer::FramePacer pacer(1.0 / 30.0);
    auto t = vol::viewer::FramePacer::Clock::time_point{} + 1s;
    EXPECT_EQ(pacer.room(t), 0.0) << "no frame measured yet";
    for (int i = 0; i < 8; ++i) {
        pacer.started(t);
        t += 10ms;
        pacer.shown(t);
    }
    EXPECT_NEAR(pacer.room(t), 1.0 / 30.0 - 0.010, 1e-6);
    EXPECT_NEAR(pacer.room(t + 5ms), 1.0 / 30.0 - 0.015, 1e-6) << "the time since the last frame counts";
    pacer.started(t);
    t += 30ms;
    pacer.shown(t);
    EXPECT_NEAR(pacer.room(t), 1.0 / 30.0 - 0.030, 1e-6);
    EXPECT_EQ(pacer.room(t + 4ms), 0.0);
    for (int i = 0; i < 7; ++i) {
        pacer.started(t);
        t += 10ms;
        pacer.shown(t);
        EXPECT_NEAR(pacer.room(t), 1.0 / 30.0 - 0.030, 1e-6) << "the dear frame is remembered for eight frames";
    }
    pacer.started(t);
    t += 10ms;
    pacer.shown(t);
    EXPECT_NEAR(pacer.room(t), 1.0 / 30.0 - 0.010, 1e-6);
}
