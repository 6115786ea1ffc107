// Time in motion and sound for groups in the viewer, driven headless (EGL, simulated time 1/30 s a
// frame): the Time panel's Play, Pause, step buttons and scrubber show each step's records (the scene's
// glyphs and the script's expect-step), --track moves an identity's glyph, a vibrating glyph moves on
// its own, a cluster glyph's click plays its records' mean pitch as loud as it is large, and the
// density sonar (off by default) counts the records ahead as the camera moves.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>

#include "app.h"
#include "viewer.h"
#include "support/temp_dir.h"
#include "vol/audio/spatial.h"
#include "vol/render_gl/egl_context.h"
#include "vol/scene/motion.h"
#include "motion/trips.h"

namespace vol::viewer {
namespace {

using vol::test::kTrips;

bool eglMissing(std::string& why) { return !gl::eglAvailable(&why); }

ViewerOptions tripsViewer(const std::string& csv) {
    ViewerOptions o;
    o.source.data = csv;
    o.width = 960;
    o.height = 640;
    o.glyph = "cross";
    return o;
}

// The glyph of a record in the scene, if drawn.
std::optional<std::size_t> glyphOfRecord(const App& app, std::uint32_t record) {
    const auto& g = app.scene().glyphs;
    for (std::size_t i = 0; i < g.size(); ++i)
        if (g[i].record == record) return i;
    return std::nullopt;
}

TEST(ViewerTime, PlayPauseStepAndScrubShowEachStepsRecords) {
    std::string why;
    if (eglMissing(why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    test::TempDir dir("viewer-time");
    ViewerOptions o = tripsViewer(dir.file("trips.csv", kTrips));
    o.animation = {.column = "Day"};
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    ASSERT_TRUE(app.timePlayer().active());
    EXPECT_EQ(app.timePlayer().animation().steps(), 3u);
    // Step 0: the first day's two records; the panel is there with its widgets.
    ASSERT_EQ(viewer.runScript("wait-hd\nexpect-step 0\nexpect-glyphs 2\nmark\n"), 0);
    ASSERT_TRUE(app.widget("button:play") && app.widget("slider:step") && app.widget("button:step-next"));
    // The scrubber to the last step: all six, and the picture changes.
    EXPECT_EQ(viewer.runScript("scrub 2\nwait-hd\nexpect-step 2\nexpect-glyphs 6\nexpect-view-changed\nscrub 0\nwait-hd\n"), 0);
    // Play at 2 steps a second: half a second later, step 1 (three records); Pause holds it.
    EXPECT_EQ(viewer.runScript("click button:play\nwait 17\nexpect-step 1\nexpect-glyphs 3\nclick button:play\nwait 40\nexpect-step 1\n"), 0);
    EXPECT_FALSE(app.timePlayer().playing());
    EXPECT_EQ(app.stepRecords(), 3u);
    // One step on: the last.
    EXPECT_EQ(viewer.runScript("click button:step-next\nwait 2\nexpect-step 2\nexpect-glyphs 6\nclick button:step-back\nwait 2\nexpect-step 1\n"), 0);
    // A failed check says which step the view shows.
    EXPECT_EQ(viewer.runScript("expect-step 0\n"), 1);
}

TEST(ViewerTime, TrackMovesAnIdentityAndAVibratingGlyphMovesOnItsOwn) {
    std::string why;
    if (eglMissing(why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    test::TempDir dir("viewer-track");
    ViewerOptions o = tripsViewer(dir.file("trips.csv", kTrips));
    o.animation = {.column = "Day", .track = "Id"};
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    ASSERT_EQ(viewer.runScript("wait-hd\nexpect-glyphs 2\n"), 0);
    const auto a0 = glyphOfRecord(app, 0);  // identity a on day 1
    ASSERT_TRUE(a0);
    const float x0 = app.scene().glyphs[*a0][Feature::X];
    ASSERT_EQ(viewer.runScript("scrub 1\nwait 2\nexpect-glyphs 2\n"), 0);
    EXPECT_FALSE(glyphOfRecord(app, 0));  // a's day-1 record gave way to its day-2 record
    const auto a1 = glyphOfRecord(app, 2);
    ASSERT_TRUE(a1);
    EXPECT_NE(app.scene().glyphs[*a1][Feature::X], x0);  // it moved
    EXPECT_TRUE(glyphOfRecord(app, 1));                 // b stays where it was

    // Still by default; with vibration mapped, a glyph's height changes from frame to frame.
    const float y = app.scene().glyphs[*a1][Feature::Y];
    ASSERT_EQ(viewer.runScript("wait 4\n"), 0);
    EXPECT_EQ(app.scene().glyphs[*a1][Feature::Y], y);
    EXPECT_FALSE(app.moving());
    Mapping m = app.mapping();
    m.bind(Feature::Vibration, {.kind = Binding::Kind::Constant, .constant = 1.0f});
    app.setMapping(m);
    ASSERT_TRUE(app.moving());
    std::vector<float> heights;
    for (int i = 0; i < 4; ++i) {
        ASSERT_EQ(viewer.runScript("wait 2\n"), 0);
        heights.push_back(app.scene().glyphs[*glyphOfRecord(app, 2)][Feature::Y]);
    }
    std::sort(heights.begin(), heights.end());
    EXPECT_GT(heights.back() - heights.front(), 0.1f * app.scene().prefs.glyphSize) << "the glyph did not move";
    EXPECT_LE(heights.back() - heights.front(), 2.0f * kVibrationAmplitude * 1.5f * app.scene().prefs.glyphSize + 1e-6f);
}

TEST(ViewerSound, AClusterGlyphHasTheToneOfItsRecordsMeanAsLoudAsItIsLarge) {
    std::string why;
    if (eglMissing(why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    ViewerOptions o;
    o.source.records = 300;
    o.width = 960;
    o.height = 640;
    o.glyph = "cross";
    o.cluster = parseClusterSpec("k-means:2");
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    ASSERT_EQ(viewer.runScript("wait-hd\nclick-view 5 5\nclick dim:Trend\nclick feature:sound\nwait-hd\n"), 0);
    ASSERT_TRUE(app.scene().clusters);
    const ClusterSet& set = *app.scene().clusters;
    ASSERT_EQ(set.groups.size(), 2u);
    for (const ClusterGroup& g : set.groups) {
        const std::size_t played = app.voicesPlayed();
        ASSERT_EQ(viewer.runScript(fmt::format("click-glyph {}\nwait 1\nexpect-selected cluster\n", g.shell)), 0);
        ASSERT_GT(app.voicesPlayed(), played);  // the pointer coming onto it, and the click
        double mean = 0;
        for (std::uint32_t m : g.members) mean += app.scene().glyphs[m][Feature::Sound];
        mean /= static_cast<double>(g.members.size());
        const audio::Voice& v = app.lastVoices().at(0);
        EXPECT_FLOAT_EQ(v.hz, audio::toneFrequency(static_cast<float>(mean), app.appliedSettings().tone));
        const std::size_t largest = std::max(set.groups[0].members.size(), set.groups[1].members.size());
        EXPECT_FLOAT_EQ(v.gain, audio::clusterGain(g.members.size(), largest));
    }
}

TEST(ViewerSound, TheDensitySonarCountsTheRecordsAheadAsTheCameraMoves) {
    std::string why;
    if (eglMissing(why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    ViewerOptions o;
    o.source.records = 300;
    o.width = 960;
    o.height = 640;
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    ASSERT_EQ(viewer.runScript("wait-hd\n"), 0);
    EXPECT_FALSE(app.settings().densitySonar);  // off by default
    const std::size_t before = app.voicesPlayed();
    ASSERT_EQ(viewer.runScript("key Right 3\nwait 2\n"), 0);  // the camera turns
    EXPECT_EQ(app.voicesPlayed(), before);
    EXPECT_FALSE(app.densityAhead());
    Settings s = app.settings();
    s.densitySonar = true;
    app.setSettings(s);
    ASSERT_EQ(viewer.runScript("wait 12\nkey Right 1\nwait 2\n"), 0);
    ASSERT_TRUE(app.densityAhead());
    EXPECT_EQ(*app.densityAhead(), audio::recordsAhead(app.scene(), app.camera()));
    EXPECT_GT(*app.densityAhead(), 0u);  // the home view looks at the data
    EXPECT_EQ(app.voicesPlayed(), before + 1);
    EXPECT_FLOAT_EQ(app.lastVoices().at(0).hz, audio::densityVoice(*app.densityAhead(), 300, app.appliedSettings().tone).hz);
    // Looking away from the data: fewer ahead, a lower pitch.
    const float hz = app.lastVoices().at(0).hz;
    app.camera().target = glm::vec3(0.5f) + (app.camera().distance + 3.0f) * app.camera().forward();  // the data behind the eye
    ASSERT_EQ(viewer.runScript("wait 12\nkey Right 1\nwait 2\n"), 0);
    EXPECT_EQ(*app.densityAhead(), audio::recordsAhead(app.scene(), app.camera()));
    EXPECT_EQ(*app.densityAhead(), 0u);
    EXPECT_LT(app.lastVoices().at(0).hz, hz);
    EXPECT_FLOAT_EQ(app.lastVoices().at(0).hz, app.appliedSettings().tone.lowHz);
}

TEST(ViewerSound, TheDensitySonarsRateModeClicksFasterWithMoreRecordsAhead) {
    std::string why;
    if (eglMissing(why)) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why;
    ViewerOptions o;
    o.source.records = 300;
    o.width = 960;
    o.height = 1600;  // tall: the sound preferences inside the window
    HeadlessViewer viewer(o);
    App& app = viewer.app();
    ASSERT_EQ(viewer.runScript("wait-hd\n"), 0);
    EXPECT_EQ(app.settings().densitySonarMode, audio::SonarMode::Pitch);  // pitch unless asked
    // the panels above folded, so that the sound preferences are inside the window
    ASSERT_EQ(viewer.runScript("click header:data\nwait 2\nclick header:glyphs\nwait 2\nclick header:selection\nwait 2\n"
                               "click header:preferences\nwait 2\nclick pref:density-sonar\nwait 2\nclick pref:density-rate\nwait 2\n"),
              0);
    ASSERT_TRUE(app.settings().densitySonar);
    ASSERT_TRUE(app.appliedSettings().densitySonar);
    ASSERT_EQ(app.appliedSettings().densitySonarMode, audio::SonarMode::Rate);
    const std::size_t voices = app.voicesPlayed();
    // The camera turns for 2 s (60 frames of simulated time): clicks at the rate of the records ahead.
    ASSERT_EQ(viewer.runScript("key Right 60\n"), 0);
    ASSERT_TRUE(app.densityAhead());
    EXPECT_GT(*app.densityAhead(), 0u);  // the home view looks at the data
    const float rate = app.densityClickRate();
    EXPECT_FLOAT_EQ(rate, audio::densityClickRate(*app.densityAhead(), 300));
    const std::size_t clicks = app.densityClicks();
    EXPECT_NEAR(static_cast<double>(clicks), 2.0 * rate, 0.25 * 2.0 * rate + 2.0);
    EXPECT_EQ(app.voicesPlayed(), voices + clicks);  // clicks only: no pitch tones
    EXPECT_FLOAT_EQ(app.lastVoices().at(0).hz, audio::densityClick(app.appliedSettings().tone).hz);
    // Still: the clicks stop.
    ASSERT_EQ(viewer.runScript("wait 30\n"), 0);
    const std::size_t still = app.densityClicks();
    ASSERT_EQ(viewer.runScript("wait 30\n"), 0);
    EXPECT_EQ(app.densityClicks(), still);
    // Looking away from the data: nothing ahead, no clicks.
    app.camera().target = glm::vec3(0.5f) + (app.camera().distance + 3.0f) * app.camera().forward();
    ASSERT_EQ(viewer.runScript("key Right 30\n"), 0);
    EXPECT_EQ(*app.densityAhead(), 0u);
    EXPECT_EQ(app.densityClickRate(), 0.0f);
    const std::size_t away = app.densityClicks();
    ASSERT_EQ(viewer.runScript("key Right 30\n"), 0);
    EXPECT_EQ(app.densityClicks(), away);
}

}  // namespace
}  // namespace vol::viewer
