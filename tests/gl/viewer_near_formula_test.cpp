// The viewer's preference "near glyphs from the formula" (LevelOfDetail::nearFormula, off by
// default): clicked in the Preferences panel, the HD view of glyphs larger than their voxels is drawn
// from their type's formula, no longer the voxels' picture.
#include <gtest/gtest.h>

#include <string>

#include "app.h"
#include "support/image_compare.h"
#include "viewer.h"
#include "vol/render_gl/egl_context.h"

namespace vol::viewer {
namespace {

TEST(ViewerNearFormula, ThePreferenceDrawsNearGlyphsFromTheFormula) {
    std::string why;
    if (!gl::eglAvailable(&why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    ViewerOptions o;
    o.source.records = 3;
    o.width = 1200;
    o.height = 1400;  // tall: the level-of-detail preferences inside the window
    o.glyph = "diamond";
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    EXPECT_FALSE(app.settings().prefs.lod.nearFormula);  // off by default
    Settings big = app.settings();
    big.prefs.glyphSize = 0.3f;  // glyphs of about 150 px: over 2 px a voxel
    app.setSettings(big);
    ASSERT_EQ(viewer.runScript("wait 2\nwait-hd\n"), 0);
    const RgbaImage voxels = app.viewImage();
    ASSERT_EQ(viewer.runScript("wait 2\nwait-hd\n"), 0);
    const test::ImageTolerance any{.pixelDelta = 24, .maxDifferingPercent = 100, .maxMeanDelta = 255};
    EXPECT_EQ(test::compareImages(app.viewImage(), voxels, any).differingPercent, 0.0);
    ASSERT_EQ(viewer.runScript("click header:data\nwait 2\nclick header:glyphs\nwait 2\nclick header:selection\nwait 2\n"
                               "click header:preferences\nwait 2\nclick pref:near-formula\nwait 2\nwait-hd\n"),
              0);
    ASSERT_TRUE(app.appliedSettings().prefs.lod.nearFormula);
    const RgbaImage formula = app.viewImage();
    ASSERT_EQ(formula.width, voxels.width);
    const test::ImageDifference d = test::compareImages(formula, voxels, any);
    // The same view twice draws the same picture (0%); the voxels' terraces against the formula: 0.2%
    // of the whole window (the glyphs' edges and faces) measured.
    EXPECT_GT(d.differingPercent, 0.05) << "the formula's picture is the voxels' one";
    EXPECT_GT(d.nonBlackPercent, 5.0);
}

}  // namespace
}  // namespace vol::viewer
