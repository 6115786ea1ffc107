// Missing values are never drawn as data (DESIGN 11): skip (counted per dimension), default (marked),
// shelf (outside the axis); a value outside a user's range is never drawn.
#include <gtest/gtest.h>

#include <cmath>

#include "reading_test_util.h"
#include "vol/scene/plot_scene.h"

namespace vol {
namespace {

struct Fixture {
    Table table{"cars.csv",
                {test::textColumn("Power", {"90", "", "120", "150", "NA"}), test::textColumn("Consumption", {"7.1", "8.0", "", "9.4", ""}),
                 test::textColumn("Weight", {"1100", "1300", "1250", "1500", "1400"})}};
    Mapping mapping = applyAssignments(Mapping(*findGlyphType("diamond")), table,
                                       std::vector<std::string>{"x=Power", "y=Consumption", "z=Weight", "colour1=Weight"});
};

TEST(MissingValues, SkippedRecordsAreCountedPerDimension) {
    Fixture f;
    Scene s;
    const PlotData d = makePlotScene(s, f.mapping, f.table, {.missing = MissingMode::Skip});
    ASSERT_EQ(s.glyphs.size(), 2u);  // records 0 and 3 have every mapped value
    EXPECT_EQ(s.glyphs[0].record, 0u);
    EXPECT_EQ(s.glyphs[1].record, 3u);
    EXPECT_EQ(d.report.missing[0], 2u);  // Power
    EXPECT_EQ(d.report.missing[1], 2u);  // Consumption
    EXPECT_EQ(d.report.skipped, 3u);     // record 4 misses both: counted once here
    const RecordAccount& r = s.guides->records;
    EXPECT_EQ(r.total, 5u);
    EXPECT_EQ(r.drawn, 2u);
    ASSERT_EQ(r.notDrawn.size(), 2u);
    EXPECT_EQ(r.notDrawn[0], (std::pair<std::string, std::size_t>{"Power missing", 2}));
    EXPECT_EQ(r.notDrawn[1], (std::pair<std::string, std::size_t>{"Consumption missing", 2}));
    for (const GlyphInstance& g : s.glyphs)
        for (Feature p : {Feature::X, Feature::Y, Feature::Z}) EXPECT_FALSE(std::isnan(g[p]));
}

TEST(MissingValues, DefaultModeDrawsAtTheDefaultAndMarks) {
    Fixture f;
    Scene s;
    const PlotData d = makePlotScene(s, f.mapping, f.table, {.missing = MissingMode::Default});
    ASSERT_EQ(s.glyphs.size(), 5u);
    ASSERT_EQ(s.marks.size(), 5u);
    for (std::size_t g = 0; g < 5; ++g) EXPECT_EQ((s.marks[g] & kMarkDefaulted) != 0, g == 1 || g == 2 || g == 4) << g;
    EXPECT_FLOAT_EQ(s.glyphs[1][Feature::X], s.type->defaultValue(Feature::X));
    EXPECT_EQ(d.report.marked.size(), 3u);
    EXPECT_EQ(s.guides->records.drawn, 5u);
    EXPECT_TRUE(s.guides->records.notDrawn.empty());
    EXPECT_EQ(s.guides->records.drawnMissing.size(), 2u);
}

TEST(MissingValues, ShelfModePutsMissingPositionsOutsideTheAxis) {
    Fixture f;
    Scene s;
    const PlotData d = makePlotScene(s, f.mapping, f.table, {.missing = MissingMode::Shelf});
    ASSERT_EQ(s.glyphs.size(), 5u);
    EXPECT_FLOAT_EQ(s.glyphs[1][Feature::X], kShelfPosition);
    EXPECT_FLOAT_EQ(s.glyphs[2][Feature::Y], kShelfPosition);
    EXPECT_GE(s.glyphs[2][Feature::X], 0.0f);
    EXPECT_EQ(d.report.shelved, 3u);
    ASSERT_TRUE(s.guides->axes[0] && s.guides->axes[1] && s.guides->axes[2]);
    EXPECT_TRUE(s.guides->axes[0]->shelf);
    EXPECT_TRUE(s.guides->axes[1]->shelf);
    EXPECT_FALSE(s.guides->axes[2]->shelf);  // Weight is never missing
}

TEST(MissingValues, OutsideARangeIsNeverDrawn) {
    Fixture f;
    Scene s;
    const std::vector<ColumnScale> scales{{}, {}, {.lo = 1000.0, .hi = 1400.0}};
    const PlotData d = makePlotScene(s, f.mapping, f.table, {.missing = MissingMode::Default, .scales = scales});
    EXPECT_EQ(s.glyphs.size(), 4u);  // 1500 kg is outside
    EXPECT_EQ(d.report.outside[2], 1u);
    EXPECT_EQ(s.guides->records.notDrawn.front().first, "Weight outside --range");
}

TEST(MissingValues, UnmappedColumnsDoNotCount) {
    Fixture f;
    const Mapping m = applyAssignments(Mapping(*findGlyphType("diamond")), f.table, std::vector<std::string>{"x=Weight"});
    Scene s;
    makePlotScene(s, m, f.table);
    EXPECT_EQ(s.glyphs.size(), 5u);
}

}  // namespace
}  // namespace vol
