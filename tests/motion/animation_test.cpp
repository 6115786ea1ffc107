// Time in motion (data/animation.h) and self-moving glyphs (scene/motion.h) as pure functions: the
// steps of a time and an ordinal column, the records each step draws (records appear; with --track,
// each identity at its latest record), the bad inputs, the player's clock, the vibration's offset.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vol/base/error.h"
#include "vol/data/animation.h"
#include "vol/data/csv_reader.h"
#include "vol/glyphs/glyph_type.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/motion.h"

namespace vol {
namespace {

// Three days; identity a on all three, b on the first and the last, c on the last.
const char* kTrips =
    "Day,Id,X,Y,Speed\n"
    "2024-01-01,a,0.1,0.1,1\n"
    "2024-01-01,b,0.9,0.2,2\n"
    "2024-01-02,a,0.3,0.4,3\n"
    "2024-01-03,a,0.6,0.7,4\n"
    "2024-01-03,b,0.5,0.9,5\n"
    "2024-01-03,c,0.2,0.5,1\n";

std::vector<std::size_t> rowsOf(const std::vector<std::uint8_t>& keep) {
    std::vector<std::size_t> rows;
    for (std::size_t r = 0; r < keep.size(); ++r)
        if (keep[r]) rows.push_back(r);
    return rows;
}

std::string messageOf(const Table& t, const AnimationSpec& spec) {
    try {
        Animation::make(t, spec);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(Animation, StepsThroughTheDistinctDatesAndRecordsAppear) {
    const Table t = parseCsv(kTrips, "trips.csv");
    ASSERT_EQ(t.column(0).kind, ColumnKind::Time);
    const Animation a = Animation::make(t, {.column = "Day"});
    ASSERT_EQ(a.steps(), 3u);
    EXPECT_EQ(a.valueText(0), "2024-01-01");
    EXPECT_EQ(a.valueText(2), "2024-01-03");
    EXPECT_EQ(rowsOf(a.keep(t, 0)), (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(rowsOf(a.keep(t, 1)), (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_EQ(a.count(t, 2), 6u);
    // with --where's records: the step's among them
    const std::vector<std::uint8_t> where = {1, 0, 1, 1, 0, 1};
    EXPECT_EQ(rowsOf(a.keep(t, 1, where)), (std::vector<std::size_t>{0, 2}));
}

TEST(Animation, TrackDrawsEachIdentityAtItsLatestRecord) {
    const Table t = parseCsv(kTrips, "trips.csv");
    const Animation a = Animation::make(t, {.column = "Day", .track = "Id"});
    EXPECT_EQ(rowsOf(a.keep(t, 0)), (std::vector<std::size_t>{0, 1}));     // a, b on day 1
    EXPECT_EQ(rowsOf(a.keep(t, 1)), (std::vector<std::size_t>{1, 2}));     // a moved to its day-2 record; b stays
    EXPECT_EQ(rowsOf(a.keep(t, 2)), (std::vector<std::size_t>{3, 4, 5}));  // a, b moved; c appears
}

TEST(Animation, BinsAreEqualStepsOverTheRange) {
    const Table t = parseCsv(kTrips, "trips.csv");
    const Animation a = Animation::make(t, {.column = "Day", .bins = 4});
    ASSERT_EQ(a.steps(), 4u);
    EXPECT_TRUE(a.binned());
    const double day = 86400;
    EXPECT_DOUBLE_EQ(a.value(0) - a.value(0), 0.0);
    EXPECT_NEAR(a.value(1) - a.value(0), 0.5 * day, 1e-6);
    EXPECT_EQ(a.value(3), t.column(0).range()->second);
    EXPECT_EQ(a.count(t, 0), 2u);  // 0.5 day in: the first day's records
    EXPECT_EQ(a.count(t, 1), 3u);  // day 2
    EXPECT_EQ(a.count(t, 3), 6u);
}

TEST(Animation, AnOrdinalColumnSteps) {
    std::string csv = "Grade,V\n";
    for (int i = 0; i < 20; ++i) csv += fmt::format("{},{}\n", 1 + i % 4, i);
    const Table t = parseCsv(csv, "grades.csv");
    ASSERT_EQ(t.column(0).kind, ColumnKind::Ordinal);
    const Animation a = Animation::make(t, {.column = "Grade"});
    ASSERT_EQ(a.steps(), 4u);
    EXPECT_EQ(a.count(t, 0), 5u);
    EXPECT_EQ(a.count(t, 2), 15u);
    EXPECT_EQ(a.stepExpression(1), "\"Grade\" <= 2");
}

TEST(Animation, ATimeThatLooksLikeAYearIsComparedAsADate) {
    // 1970-01-01 00:00:05 is 5 seconds: a bare 5 would read as the year 5 (data/time.h)
    const Table t = parseCsv("T,V\n1970-01-01 00:00:05,1\n1970-01-01 00:00:09,2\n", "t.csv");
    const Animation a = Animation::make(t, {.column = "T"});
    EXPECT_EQ(a.count(t, 0), 1u);
    EXPECT_EQ(a.count(t, 1), 2u);
}

TEST(Animation, BadInputIsRefusedWithTheFlag) {
    const Table t = parseCsv(kTrips, "trips.csv");
    EXPECT_NE(messageOf(t, {.column = "X"}).find("--animate X: expected a time or ordinal column, \"X\" is quantitative"), std::string::npos)
        << messageOf(t, {.column = "X"});
    EXPECT_NE(messageOf(t, {.column = "Id"}).find("is nominal"), std::string::npos);
    EXPECT_NE(messageOf(t, {.column = "When"}).find("--animate When: no column"), std::string::npos);
    EXPECT_NE(messageOf(t, {.column = "Day", .track = "Who"}).find("--track Who: no column"), std::string::npos);
    EXPECT_NE(messageOf(t, {.column = "Day", .track = "Day"}).find("--track Day: the identity column must be another"), std::string::npos);
    EXPECT_NE(messageOf(t, {.column = "Day", .bins = -1}).find("--animate-bins -1"), std::string::npos);
    // identity a twice on one day
    const Table twice = parseCsv(std::string(kTrips) + "2024-01-02,a,0.4,0.4,2\n", "twice.csv");
    const std::string m = messageOf(twice, {.column = "Day", .track = "Id"});
    EXPECT_NE(m.find("--track Id: records 2 and 6 are both identity a at Day 2024-01-02"), std::string::npos) << m;
    EXPECT_NO_THROW(Animation::make(twice, {.column = "Day"}));  // without --track, two records may share a day
}

TEST(Animation, ThePlayerWrapsPastTheLastStep) {
    EXPECT_EQ(playedStep(0, 0.0, 2.0, 5), 0u);
    EXPECT_EQ(playedStep(0, 0.49, 2.0, 5), 0u);
    EXPECT_EQ(playedStep(0, 0.5, 2.0, 5), 1u);
    EXPECT_EQ(playedStep(3, 1.0, 2.0, 5), 0u);  // 3 + 2 wraps to 0
    EXPECT_EQ(playedStep(0, 100.0, 2.0, 0), 0u);
}

TEST(Motion, AVibratingGlyphMovesAtARateThatFollowsItsValue) {
    ScenePreferences prefs;
    GlyphInstance g;
    g.values[index(Feature::Size)] = 0.5f;  // half size = the preference
    g.values[index(Feature::Vibration)] = 0.0f;
    EXPECT_EQ(vibrationOffset(g, prefs, 0.3), 0.0f);  // 0: still
    g.values[index(Feature::Vibration)] = 1.0f;       // kVibrationHz cycles a second
    const double quarter = 0.25 / kVibrationHz;
    EXPECT_NEAR(vibrationOffset(g, prefs, quarter), kVibrationAmplitude * prefs.glyphSize, 1e-6);
    EXPECT_NEAR(vibrationOffset(g, prefs, 2 * quarter), 0.0, 1e-6);
    g.values[index(Feature::Vibration)] = 0.5f;  // half the rate: a quarter cycle takes twice as long
    EXPECT_NEAR(vibrationOffset(g, prefs, 2 * quarter), kVibrationAmplitude * prefs.glyphSize, 1e-6);

    std::vector<GlyphInstance> still = {g}, moved = {g};
    moveGlyphs(still, moved, prefs, 2 * quarter);
    EXPECT_NEAR(moved[0][Feature::Y] - still[0][Feature::Y], kVibrationAmplitude * prefs.glyphSize, 1e-6);
    EXPECT_EQ(moved[0][Feature::X], still[0][Feature::X]);
}

TEST(Motion, OffUnlessTheVibrationIsMapped) {
    Mapping m(*findGlyphType("cross"));
    EXPECT_FALSE(movesOnItsOwn(m));
    m.bind(Feature::Vibration, {.kind = Binding::Kind::Constant, .constant = 0.0f});
    EXPECT_FALSE(movesOnItsOwn(m));
    m.bind(Feature::Vibration, {.kind = Binding::Kind::Dimension, .column = 0});
    EXPECT_TRUE(movesOnItsOwn(m));
}

}  // namespace
}  // namespace vol
