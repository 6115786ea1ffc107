// The viewer's panel layout (apps/viewer/panel_layout.h) without ImGui: the default is today's one
// sidebar on the left, columns and the view arranged from the panels' places, a floating panel let go
// near an edge docks there, the text file round-trips, and a corrupt or hostile file is refused with a
// message naming it and the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "panel_layout.h"
#include "support/errors.h"
#include "support/temp_dir.h"
#include "vol/base/error.h"

namespace vol::viewer {
namespace {

std::array<bool, kPanelCount> all() {
    std::array<bool, kPanelCount> present{};
    present.fill(true);
    return present;
}

std::string layoutError(const std::string& text) {
    return test::messageOf([&] { parseLayout(text, "p.layout"); });
}

TEST(PanelLayout, TheDefaultIsOneSidebarOnTheLeftWithTheViewBesideIt) {
    const PanelLayout d;
    for (const PanelState& s : d.panels) EXPECT_EQ(s.place, PanelPlace::Left);
    const PanelFrame f = d.arrange(1280, 800, 26, all());
    ASSERT_TRUE(f.left);
    EXPECT_FALSE(f.right);
    EXPECT_FALSE(f.strip);
    EXPECT_EQ(f.left->x1, 470.0f);
    EXPECT_EQ(f.sidebar.x0, 0.0f);
    EXPECT_EQ(f.view.x0, 470.0f);
    EXPECT_EQ(f.view.x1, 1280.0f);
    EXPECT_EQ(f.view.y1, 774.0f);
}

TEST(PanelLayout, ColumnsTakeTheirWidthAndAnEmptySidebarBecomesAStrip) {
    PanelLayout l;
    l.dock(PanelId::Legend, PanelPlace::Right);
    PanelFrame f = l.arrange(1280, 800, 26, all());
    ASSERT_TRUE(f.right);
    EXPECT_EQ(f.view.x0, 470.0f);
    EXPECT_EQ(f.view.x1, 810.0f);
    l.hide(PanelId::Legend);  // the right column empty again: the view grows
    EXPECT_EQ(l.arrange(1280, 800, 26, all()).view.x1, 1280.0f);
    for (std::size_t i = 0; i < kPanelCount; ++i) l.hide(static_cast<PanelId>(i));
    f = l.arrange(1280, 800, 26, all());
    EXPECT_TRUE(f.strip);
    EXPECT_EQ(f.view.x0, 0.0f);
    EXPECT_EQ(f.view.y0, PanelLayout::kStripHeight);
    EXPECT_EQ(f.sidebar.y1, PanelLayout::kStripHeight);
    l.show(PanelId::Legend);  // back where it was before it was hidden
    EXPECT_EQ(l[PanelId::Legend].place, PanelPlace::Right);
    // The sidebar on the right, its panels with it.
    PanelLayout r;
    r.sidebarRight = true;
    for (PanelState& s : r.panels) s.place = PanelPlace::Right;
    f = r.arrange(1280, 800, 26, all());
    EXPECT_EQ(f.sidebar.x0, 810.0f);
    EXPECT_EQ(f.view.x0, 0.0f);
    EXPECT_EQ(f.view.x1, 810.0f);
    // A panel not there this frame (the Time panel without an animation) makes no column.
    PanelLayout t;
    for (PanelState& s : t.panels) s.place = PanelPlace::Floating;
    t.dock(PanelId::Time, PanelPlace::Right);
    std::array<bool, kPanelCount> noTime = all();
    noTime[0] = false;
    EXPECT_FALSE(t.arrange(1280, 800, 26, noTime).right);
}

TEST(PanelLayout, AFloatingPanelLetGoNearAnEdgeDocksThere) {
    PanelLayout l;
    l.floatAt(PanelId::Data, 600, 100);
    l.release(PanelId::Data, 1280);
    EXPECT_EQ(l[PanelId::Data].place, PanelPlace::Floating);
    l.floatAt(PanelId::Data, 10, 100);
    l.release(PanelId::Data, 1280);
    EXPECT_EQ(l[PanelId::Data].place, PanelPlace::Left);
    l.floatAt(PanelId::Data, 1280 - 420 - 5, 100);
    l.release(PanelId::Data, 1280);
    EXPECT_EQ(l[PanelId::Data].place, PanelPlace::Right);
}

TEST(PanelLayout, TheFileRoundTrips) {
    PanelLayout l;
    l.sidebarRight = true;
    l.floatAt(PanelId::Find, 700.5f, 120);
    l[PanelId::Find].w = 380, l[PanelId::Find].h = 300;
    l.dock(PanelId::Linked, PanelPlace::Left);
    l.hide(PanelId::Legend);
    l.floatAt(PanelId::Run, 20, 30);
    l.hide(PanelId::Run);
    test::TempDir dir("panel-layout");
    const auto path = dir.path() / "sub" / "panels.layout";
    saveLayout(path, l);
    EXPECT_EQ(loadLayout(path), l);
    EXPECT_EQ(parseLayout(writeLayout(PanelLayout{}), "x"), PanelLayout{});
}

TEST(PanelLayout, ACorruptOrHostileFileIsRefusedNamingTheFileAndTheLine) {
    EXPECT_NE(layoutError("").find("p.layout: empty"), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 2\n").find("p.layout: line 1: expected \"volumetrics-panels 1\""), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\nsidebar top\n").find("line 2: expected \"sidebar left\""), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\npanel nosuch left\n").find("line 2: expected \"panel NAME"), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\npanel data up\n").find("place \"up\""), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\npanel data float 1 2 3\n").find("takes X Y W H"), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\npanel data float nan 2 300 300\n").find("X Y W H: expected numbers"), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\npanel data float 1e30 2 300 300\n").find("X Y W H"), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\npanel data float 1 2 5 300\n").find("W and H within"), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\npanel data hidden\n").find("comes back"), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\npanel data left 4\n").find("takes nothing more"), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\npanel data hidden float 1 2\n").find("takes X Y W H"), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\npanel data hidden left 1\n").find("nothing after"), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\nrm -rf /\n").find("\"rm\": expected"), std::string::npos);
    EXPECT_NE(layoutError("volumetrics-panels 1\npanel data \xff\n").find("UTF-8"), std::string::npos);
    // Comments, blank lines and CRLF are fine.
    EXPECT_EQ(parseLayout("# kept by the viewer\r\n\r\nvolumetrics-panels 1\r\npanel legend right\r\n", "x")[PanelId::Legend].place, PanelPlace::Right);
    // Not a regular file, or too large.
    test::TempDir dir("panel-layout");
    EXPECT_THROW(loadLayout(dir.path()), InputError);
    const auto big = dir.file("big.layout", "volumetrics-panels 1\n" + std::string(70000, '#'));
    EXPECT_THROW(loadLayout(big), InputError);
}

}  // namespace
}  // namespace vol::viewer
