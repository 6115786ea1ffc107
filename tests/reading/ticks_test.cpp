// Ticks at nice values in the data's own units (DESIGN 11), and dates as a column kind.
#include <gtest/gtest.h>

#include <cmath>

#include "reading_test_util.h"
#include "vol/data/time.h"
#include "vol/scene/ticks.h"

namespace vol {
namespace {

std::vector<std::string> labels(const std::vector<Tick>& ticks) {
    std::vector<std::string> out;
    for (const Tick& t : ticks) out.push_back(t.label);
    return out;
}

TEST(Ticks, LinearAtOneTwoOrFiveTimesAPowerOfTen) {
    const Column c = test::numberColumn("Power", {46, 95, 230});
    const ColumnTransform t(c, {});
    const std::vector<Tick> ticks = niceTicks(c, t, 6);
    EXPECT_EQ(labels(ticks), (std::vector<std::string>{"50", "100", "150", "200"}));
    for (const Tick& k : ticks) EXPECT_NEAR(k.position, (k.value - 46) / (230 - 46), 1e-6);
}

TEST(Ticks, DecimalsAsTheStepNeeds) {
    const Column c = test::numberColumn("v", {0.12, 0.88});
    const std::vector<Tick> ticks = niceTicks(c, ColumnTransform(c, {}), 6);
    EXPECT_EQ(labels(ticks), (std::vector<std::string>{"0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8"}));
    EXPECT_EQ(ticks[1].value, 0.3);  // exactly, not 0.30000000000000004
    EXPECT_EQ(formatTickNumber(25000, 5000), "25,000");
    EXPECT_EQ(formatTickNumber(-1234567, 1), "-1,234,567");
    EXPECT_EQ(formatTickNumber(0.05, 0.01), "0.05");
}

TEST(Ticks, LogScaleAsPowersOfTen) {
    const Column c = test::numberColumn("Price", {3, 120, 45000, 2e6});
    const ColumnTransform t(c, {.kind = ScaleKind::Log});
    const std::vector<Tick> ticks = niceTicks(c, t, 6);
    EXPECT_EQ(labels(ticks), (std::vector<std::string>{"10", "100", "1000", "10\u2074", "10\u2075", "10\u2076"}));
    // evenly spaced on the axis
    for (std::size_t i = 1; i + 1 < ticks.size(); ++i)
        EXPECT_NEAR(ticks[i + 1].position - ticks[i].position, ticks[i].position - ticks[i - 1].position, 1e-5);
    EXPECT_NEAR(ticks[0].position, (1 - std::log10(3.0)) / (std::log10(2e6) - std::log10(3.0)), 1e-6);
}

TEST(Ticks, LogScaleWithinADecadeAtOneTwoAndFive) {
    // 3,550 to 90,750: steps of one size (20,000 ... 80,000) would crowd the top of a log axis and
    // leave its lower half bare; 1, 2 and 5 times powers of ten spread along it.
    const Column c = test::numberColumn("Price", {3550, 12000, 90750});
    const std::vector<Tick> ticks = niceTicks(c, ColumnTransform(c, {.kind = ScaleKind::Log}), 6);
    EXPECT_EQ(labels(ticks), (std::vector<std::string>{"5000", "10,000", "20,000", "50,000"}));
    EXPECT_LT(ticks.front().position, 0.25f);  // the lower part of the axis has a tick
    // a narrower range takes every digit
    const Column n = test::numberColumn("v", {1.5, 4.5});
    EXPECT_EQ(labels(niceTicks(n, ColumnTransform(n, {.kind = ScaleKind::Log}), 6)), (std::vector<std::string>{"2", "3", "4"}));
}

TEST(Ticks, NominalAxesNameTheirCategories) {
    const Column c = test::textColumn("Make", {"Elkin", "Alder", "Castell", "Alder"});
    const std::vector<Tick> ticks = niceTicks(c, ColumnTransform(c, {}), 6);
    EXPECT_EQ(labels(ticks), (std::vector<std::string>{"Alder", "Castell", "Elkin"}));
    EXPECT_FLOAT_EQ(ticks[1].position, 0.5f);
}

TEST(Ticks, InvertedAxisPutsHighValuesLow) {
    const Column c = test::numberColumn("v", {0, 10});
    const std::vector<Tick> ticks = niceTicks(c, ColumnTransform(c, {.invert = true}), 6);
    ASSERT_FALSE(ticks.empty());
    EXPECT_EQ(ticks.front().label, "10");  // at position 0
    EXPECT_FLOAT_EQ(ticks.front().position, 0.0f);
    EXPECT_EQ(ticks.back().label, "0");
}

TEST(Ticks, DatesAtWholeYearsMonthsOrDays) {
    auto day = [](const char* s) { return *parseDateTime(s); };
    {
        Column c = test::numberColumn("d", {day("1998-06-12"), day("2011-02-01")});
        c.kind = ColumnKind::Time;
        const std::vector<Tick> ticks = niceTicks(c, ColumnTransform(c, {}), 6);
        EXPECT_EQ(labels(ticks), (std::vector<std::string>{"2000", "2002", "2004", "2006", "2008", "2010"}));
        EXPECT_EQ(ticks[0].value, day("2000-01-01"));  // the column's encoding: seconds since 1970
    }
    {
        Column c = test::numberColumn("d", {day("1998-01-20"), day("1998-07-03")});
        c.kind = ColumnKind::Time;
        EXPECT_EQ(labels(niceTicks(c, ColumnTransform(c, {}), 6)),
                  (std::vector<std::string>{"Feb 1998", "Mar 1998", "Apr 1998", "May 1998", "Jun 1998", "Jul 1998"}));
    }
    {
        Column c = test::numberColumn("d", {day("1998-06-12T00:00"), day("1998-06-12T18:00")});
        c.kind = ColumnKind::Time;
        EXPECT_EQ(labels(niceTicks(c, ColumnTransform(c, {}), 6)),
                  (std::vector<std::string>{"1998-06-12 00:00", "1998-06-12 03:00", "1998-06-12 06:00", "1998-06-12 09:00",
                                            "1998-06-12 12:00", "1998-06-12 15:00", "1998-06-12 18:00"}));
    }
}

TEST(Ticks, RankScaleAtQuantilesLabelledWithTheirValues) {
    const Column c = test::numberColumn("v", {1, 2, 3, 4, 1000});
    const std::vector<Tick> ticks = niceTicks(c, ColumnTransform(c, {.kind = ScaleKind::Rank}), 6);
    EXPECT_EQ(labels(ticks), (std::vector<std::string>{"1", "2", "3", "4", "1000"}));
    EXPECT_FLOAT_EQ(ticks[2].position, 0.5f);
}

TEST(DateTime, RecognisedForms) {
    const double d = 897609600;  // 1998-06-12 00:00 UTC
    for (const char* s : {"1998-06-12", "1998/06/12", "Jun 12 1998", "June 12, 1998", "12 Jun 1998", "12-Jun-1998", "jun 12 1998"})
        EXPECT_EQ(parseDateTime(s), d) << s;
    EXPECT_EQ(parseDateTime("1998-06-12T14:30"), d + 14 * 3600 + 30 * 60);
    EXPECT_EQ(parseDateTime("1998-06-12 14:30:05Z"), d + 14 * 3600 + 30 * 60 + 5);
    EXPECT_EQ(parseDateTime("1998-06-12T14:30:00+02:00"), d + 12 * 3600 + 30 * 60);
    EXPECT_EQ(parseDateTime("1998-06"), *parseDateTime("1998-06-01"));
    EXPECT_EQ(parseDateTime("Jun 1998"), *parseDateTime("1998-06-01"));
    EXPECT_EQ(parseDateTime("1969-12-31"), -86400);
    for (const char* s : {"1998", "19980612", "1998-13-01", "1998-02-30", "June", "12 Jun", "1998-06-12T25:00", "7", "007", "Jun 12 1998 x"})
        EXPECT_FALSE(parseDateTime(s)) << s;
}

TEST(DateTime, WrittenBack) {
    EXPECT_EQ(formatDateTime(*parseDateTime("1998-06-12"), TimeUnit::Day), "1998-06-12");
    EXPECT_EQ(formatDateTime(*parseDateTime("1998-06-12"), TimeUnit::Month), "Jun 1998");
    EXPECT_EQ(formatDateTime(*parseDateTime("1998-06-12T14:30:05"), timeUnitOf(*parseDateTime("1998-06-12T14:30:05"))), "1998-06-12 14:30:05");
    EXPECT_EQ(timeUnitOf(*parseDateTime("1998-06-12")), TimeUnit::Day);
    EXPECT_EQ(fromCivil({.year = 1999, .month = 14}), *parseDateTime("2000-02-01"));  // months carry into years
}

}  // namespace
}  // namespace vol
