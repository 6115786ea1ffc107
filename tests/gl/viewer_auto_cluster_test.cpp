// Automatic clustering of far regions in the viewer (ScenePreferences::autoCluster; the Preferences
// panel's "cluster far regions", off by default): turned on, the far regions close as the view is
// drawn and open as the camera flies into them; turned off, every record is drawn again; a cluster
// grouping asked for in the Find panel comes first.
#include <gtest/gtest.h>

#include <string>

#include "app.h"
#include "viewer.h"
#include "vol/render_gl/egl_context.h"
#include "vol/scene/cluster/clusters.h"

namespace vol::viewer {
namespace {

std::size_t closedRegions(const Scene& s) {
    std::size_t n = 0;
    if (s.clusters)
        for (const ClusterGroup& g : s.clusters->groups) n += s.glyphs[g.shell].opacity >= 1.0f;
    return n;
}

TEST(ViewerAutoCluster, FarRegionsCloseWithThePreferenceAndOpenNearer) {
    std::string why;
    if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    ViewerOptions o;
    o.source.records = 2000;
    o.width = 640;
    o.height = 1400;  // tall: the picture preferences inside the window
    o.glyph = "cross";
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    ASSERT_EQ(viewer.runScript("wait-hd\n"), 0);
    EXPECT_EQ(app.settings().prefs.autoCluster, 0.0f);  // off by default
    EXPECT_FALSE(app.scene().clusters);
    EXPECT_EQ(app.scene().glyphs.size(), 2000u);
    // On, from the Preferences panel (its threshold 0.5 glyphs per pixel: from the home view nothing is that
    // dense), then a threshold every region of the home view exceeds.
    ASSERT_EQ(viewer.runScript("click header:data\nwait 2\nclick header:glyphs\nwait 2\nclick header:selection\nwait 2\n"
                               "click header:preferences\nwait 2\nclick pref:auto-cluster\nwait 2\nwait-hd\n"),
              0);
    ASSERT_EQ(app.appliedSettings().prefs.autoCluster, 0.5f);
    ASSERT_TRUE(app.scene().clusters);
    EXPECT_EQ(closedRegions(app.scene()), 0u);
    Settings s = app.settings();
    s.prefs.autoCluster = 0.001f;
    app.setSettings(s);
    ASSERT_EQ(viewer.runScript("wait 2\nwait-hd\n"), 0);
    ASSERT_TRUE(app.scene().clusters);
    const std::size_t regions = app.scene().clusters->groups.size();
    EXPECT_EQ(closedRegions(app.scene()), regions);
    EXPECT_EQ(app.scene().glyphs.size(), 2000u + regions);
    // Flying in (perspective, zoomed far in on the data's middle): the near regions open, the far ones stay closed.
    app.camera().projection = Projection::Perspective;
    app.camera().distance = 0.3f;
    ASSERT_EQ(viewer.runScript("click-view 5 5\nwait 2\nwait-hd\n"), 0);
    const std::size_t closed = closedRegions(app.scene());
    EXPECT_LT(closed, regions);
    EXPECT_GT(closed, 0u);
    // Off again: every record drawn, no cluster glyph.
    s = app.settings();
    s.prefs.autoCluster = 0.0f;
    app.setSettings(s);
    ASSERT_EQ(viewer.runScript("wait 2\n"), 0);
    EXPECT_FALSE(app.scene().clusters);
    EXPECT_EQ(app.scene().glyphs.size(), 2000u);
    // A grouping from the Find panel comes first.
    s.prefs.autoCluster = 0.001f;
    app.setSettings(s);
    app.setClusters("k-means:2");
    ASSERT_EQ(viewer.runScript("wait 2\n"), 0);
    ASSERT_TRUE(app.scene().clusters);
    EXPECT_EQ(app.scene().clusters->groups.size(), 2u);
    EXPECT_EQ(app.scene().clusters->glyphsPerPixel, 0.0f);
}

}  // namespace
}  // namespace vol::viewer
