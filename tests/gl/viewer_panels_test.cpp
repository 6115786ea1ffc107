// Movable panels in the viewer (apps/viewer/panel_windows.cpp), headless: a panel floated and moved
// keeps its widgets clickable at their new place; hidden, its widgets are gone and the 3D view grows;
// a floating panel let go near an edge docks there; the layout survives a restart through the layout
// file, and a corrupt one is refused with a message, the default used.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "app.h"
#include "support/temp_dir.h"
#include "viewer.h"
#include "vol/render_gl/egl_context.h"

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

}  // namespace
}  // namespace vol::viewer
