// Scales per dimension (DESIGN 11): linear, log, sqrt, rank, inverted, a user's range; and their flags.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "reading_test_util.h"
#include "vol/base/error.h"
#include "vol/data/scale.h"
#include "vol/data/time.h"
#include "vol/glyphs/glyph_type.h"
#include "vol/scene/overlay/guides.h"

namespace vol {
namespace {

using ::testing::HasSubstr;

TEST(ColumnTransform, EachScaleAndItsInverse) {
    const Column c = test::numberColumn("v", {1, 10, 100, 1000});
    const ColumnTransform lin(c, {}), log(c, {.kind = ScaleKind::Log}), sq(c, {.kind = ScaleKind::Sqrt}), rank(c, {.kind = ScaleKind::Rank});
    EXPECT_DOUBLE_EQ(lin.toUnit(100), 99.0 / 999.0);
    EXPECT_DOUBLE_EQ(log.toUnit(100), 2.0 / 3.0);
    EXPECT_NEAR(sq.toUnit(100), (10 - 1) / (std::sqrt(1000.0) - 1), 1e-12);
    EXPECT_DOUBLE_EQ(rank.toUnit(100), 2.0 / 3.0);
    for (const ColumnTransform* t : {&lin, &log, &sq, &rank})
        for (double v : {1.0, 10.0, 100.0, 1000.0}) EXPECT_NEAR(t->fromUnit(t->toUnit(v)), v, 1e-9 * v);
}

// The domains at their edges: a square root takes 0 (and refuses anything below it), a logarithm needs
// values above 0 (0 itself refused); both on the column's values and on a range's low end.
TEST(ColumnTransform, SqrtTakesZeroAndLogDoesNot) {
    const Column c = test::numberColumn("v", {0, 4, 9});
    const ColumnTransform sq(c, {.kind = ScaleKind::Sqrt});
    EXPECT_DOUBLE_EQ(sq.toUnit(0), 0.0);
    EXPECT_DOUBLE_EQ(sq.toUnit(4), 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(sq.toUnit(9), 1.0);
    EXPECT_THROW(ColumnTransform(c, {.kind = ScaleKind::Log}), InputError);
    EXPECT_THROW(ColumnTransform(test::numberColumn("n", {-1e-9, 4}), {.kind = ScaleKind::Sqrt}), InputError);
    EXPECT_NO_THROW(ColumnTransform(test::numberColumn("p", {1e-300, 4}), {.kind = ScaleKind::Log}));
    EXPECT_NO_THROW(ColumnTransform(c, {.kind = ScaleKind::Sqrt, .lo = 0.0, .hi = 9.0}));
    EXPECT_THROW(ColumnTransform(test::numberColumn("q", {1, 4}), {.kind = ScaleKind::Sqrt, .lo = -1.0, .hi = 9.0}), InputError);
}

TEST(ColumnTransform, RankTiesShareTheirMeanRank) {
    const Column c = test::numberColumn("v", {1, 5, 5, 9});
    const ColumnTransform t(c, {.kind = ScaleKind::Rank});
    EXPECT_DOUBLE_EQ(t.toUnit(5), 0.5);  // ranks 1 and 2 of 0..3
    EXPECT_DOUBLE_EQ(t.toUnit(9), 1.0);
}

TEST(ColumnTransform, InvertedAndRanged) {
    const Column c = test::numberColumn("v", {0, 5, 10, 20});
    const ColumnTransform t(c, {.invert = true, .lo = 0.0, .hi = 10.0});
    EXPECT_DOUBLE_EQ(t.toUnit(0), 1.0);
    EXPECT_DOUBLE_EQ(t.toUnit(10), 0.0);
    EXPECT_TRUE(std::isnan(t.toUnit(20)));  // outside the range: not a position
    const std::vector<float> n = normalizeColumn(c, t);
    EXPECT_TRUE(std::isnan(n[3]));
    EXPECT_FLOAT_EQ(n[1], 0.5f);
}

TEST(ColumnTransform, ScalesThatCannotApplySayWhy) {
    const Column withZero = test::numberColumn("Amount", {0, 1, 2});
    try {
        ColumnTransform(withZero, {.kind = ScaleKind::Log});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("--scale Amount=log"));
        EXPECT_THAT(e.what(), HasSubstr("1 value <= 0"));
    }
    EXPECT_THROW(ColumnTransform(test::numberColumn("v", {-1, 1}), {.kind = ScaleKind::Sqrt}), InputError);
    EXPECT_THROW(ColumnTransform(test::textColumn("Make", {"a", "b"}), {.kind = ScaleKind::Log}), InputError);
}

TEST(ResolveScales, ColumnNamesWithSpacesAndEquals) {
    const Table t("t.csv", {test::numberColumn("Price (USD)", {1, 2}), test::numberColumn("a=b", {1, 2})});
    const std::vector<std::string> scales{"Price (USD)=log", "a=b=sqrt"}, inv{"Price (USD)"}, ranges{"a=b=0,5"};
    const std::vector<ColumnScale> s = resolveScales(t, scales, inv, ranges);
    EXPECT_EQ(s[0].kind, ScaleKind::Log);
    EXPECT_TRUE(s[0].invert);
    EXPECT_EQ(s[1].kind, ScaleKind::Sqrt);
    EXPECT_EQ(s[1].lo, 0.0);
    EXPECT_EQ(s[1].hi, 5.0);
}

TEST(ResolveScales, BadFlagsNameTheFlag) {
    const Table t("t.csv", {test::numberColumn("Price", {1, 2})});
    auto message = [&](std::vector<std::string> sc, std::vector<std::string> inv, std::vector<std::string> rg) {
        try {
            resolveScales(t, sc, inv, rg);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_THAT(message({"Price=cubic"}, {}, {}), HasSubstr("--scale Price=cubic: unknown scale \"cubic\""));
    EXPECT_THAT(message({"Cost=log"}, {}, {}), HasSubstr("no column \"Cost\" in t.csv; columns: Price"));
    EXPECT_THAT(message({"Price"}, {}, {}), HasSubstr("--scale Price: expected COLUMN=linear|log|sqrt|rank"));
    EXPECT_THAT(message({}, {"Nope"}, {}), HasSubstr("--invert Nope: no column"));
    EXPECT_THAT(message({}, {}, {"Price=5,1"}), HasSubstr("--range Price=5,1: LO must be below HI"));
    EXPECT_THAT(message({}, {}, {"Price=a,b"}), HasSubstr("--range Price=a,b: expected two numbers"));
    EXPECT_THAT(message({"Price=log", "Price=sqrt"}, {}, {}), HasSubstr("given a scale twice"));
}

// On a time column a bound is a date in any form the column's dates take, or a number read as --kind
// reads it (a whole number 1..9999 is the year); dates may hold commas of their own.
TEST(ResolveScales, TimeRangesTakeYearsAndDatesWithCommas) {
    const Table t("t.csv", {test::textColumn("Day", {"2019-06-12", "2020-03-01", "2021-11-30", "2023-01-01"})});
    ASSERT_EQ(t.column(0).kind, ColumnKind::Time);
    auto range = [&](const std::string& spec) { return resolveScales(t, {}, {}, std::vector<std::string>{spec})[0]; };
    const ColumnScale years = range("Day=2020,2021");
    EXPECT_EQ(years.lo, parseDateTime("2020-01-01"));
    EXPECT_EQ(years.hi, parseDateTime("2021-01-01"));
    const ColumnScale english = range("Day=Jan 1, 2020,Jan 1, 2022");
    EXPECT_EQ(english.lo, parseDateTime("2020-01-01"));
    EXPECT_EQ(english.hi, parseDateTime("2022-01-01"));
    EXPECT_EQ(range("Day=June 12, 1998,2021").hi, parseDateTime("2021-01-01"));
    EXPECT_EQ(range("Day=1998-06-12, 2021-01-01").lo, parseDateTime("1998-06-12"));
    // seconds stay seconds outside 1..9999
    EXPECT_EQ(range("Day=0,1600000000").hi, 1600000000.0);
    // and a range of years draws the records in it
    const ColumnTransform in2020(t.column(0), years);
    EXPECT_TRUE(std::isnan(in2020.toUnit(*parseDateTime("2019-06-12"))));
    EXPECT_FALSE(std::isnan(in2020.toUnit(*parseDateTime("2020-03-01"))));
    auto message = [&](const std::string& spec) {
        try {
            range(spec);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_THAT(message("Day=Jan 1, 2020"), HasSubstr("expected two numbers or dates"));
    EXPECT_THAT(message("Day=2021,2020"), HasSubstr("LO must be below HI"));
    EXPECT_THAT(message("Day=1e300,1e301"), HasSubstr("within the years 1 to 9999"));
    EXPECT_THAT(message("Day=-1e300,2020"), HasSubstr("within the years 1 to 9999"));
}

// A column from -1e308 to 1e308: its width passes the largest double, half of it does not. Every value
// has a position (none is "outside --range" without a range), and the axis has ticks.
TEST(ColumnTransform, ARangeWiderThanTheLargestDoubleKeepsEveryValue) {
    const Column c = test::numberColumn("v", {-1e308, -1.0, 0.0, 5e307, 1e308});
    const ColumnTransform t(c, {});
    EXPECT_DOUBLE_EQ(t.toUnit(-1e308), 0.0);
    EXPECT_DOUBLE_EQ(t.toUnit(1e308), 1.0);
    EXPECT_NEAR(t.toUnit(0.0), 0.5, 1e-12);
    EXPECT_NEAR(t.toUnit(5e307), 0.75, 1e-12);
    EXPECT_DOUBLE_EQ(t.fromUnit(1.0), 1e308);
    EXPECT_DOUBLE_EQ(t.fromUnit(0.0), -1e308);
    EXPECT_NEAR(t.fromUnit(0.5), 0.0, 1e292);
    for (float u : normalizeColumn(c, t)) EXPECT_FALSE(std::isnan(u));
    // a range on one sign only stays exact
    const Column small = test::numberColumn("s", {-3.0, -1.0});
    EXPECT_DOUBLE_EQ(ColumnTransform(small, {}).toUnit(-2.0), 0.5);
}

// The ends of a log or square-root scale come back as themselves (pow(10, log10(hi)) rounds past hi,
// where toUnit has no t), and a legend on such a scale places every tick: the ramp's top end had no
// position (drawn at the picture's left edge, `px: null` in --describe), and the middle sample of a
// log scale of 1..901,540 was rounded to 0 at the linear span's precision.
TEST(ColumnTransform, ALegendOnALogScalePlacesEveryTick) {
    const Column pop = test::numberColumn("pop", {1.0, 37.5, 950.2, 901540.3000000009});
    for (ScaleKind k : {ScaleKind::Log, ScaleKind::Sqrt, ScaleKind::Linear}) {
        const ColumnTransform t(pop, {.kind = k});
        EXPECT_EQ(t.fromUnit(1.0), 901540.3000000009);
        EXPECT_EQ(t.fromUnit(0.0), 1.0);
        EXPECT_EQ(t.toUnit(t.fromUnit(1.0)), 1.0);
    }
    const Table table("pop.csv", {test::numberColumn("a", {0, 1, 2, 3}), pop});
    Mapping m(*findGlyphType("cross"));
    m.bind(Feature::Colour1, {.kind = Binding::Kind::Dimension, .column = 1});
    m.bind(Feature::Shape, {.kind = Binding::Kind::Dimension, .column = 1});
    const std::vector<ColumnTransform> transforms{ColumnTransform(table.column(0), {}), ColumnTransform(pop, {.kind = ScaleKind::Log})};
    const PlotGuides g = makeGuides(m, table, transforms);
    ASSERT_EQ(g.legend.size(), 2u);
    for (const LegendEntry& e : g.legend) {
        ASSERT_GE(e.ticks.size(), 2u) << featureLabel(e.feature);
        for (const Tick& k : e.ticks) {
            EXPECT_TRUE(k.position >= 0.0f && k.position <= 1.0f) << featureLabel(e.feature) << " " << k.label << " at " << k.position;
            EXPECT_GE(k.value, 1.0) << featureLabel(e.feature) << " " << k.label;
        }
        EXPECT_EQ(e.ticks.back().label, e.feature == Feature::Colour1 ? "901,540" : e.ticks.back().label);
    }
    const LegendEntry& shape = g.legend[0].feature == Feature::Shape ? g.legend[0] : g.legend[1];
    ASSERT_EQ(shape.ticks.size(), 3u);
    EXPECT_EQ(shape.ticks[1].label, "950");  // the geometric middle, 949.5, at two significant digits
    EXPECT_EQ(legendTitle(shape), "shape: pop (log scale)");  // the scale named where the values are read
}

}  // namespace
}  // namespace vol
