// Ticks at nice values in the data's own units (DESIGN 11), and dates as a column kind.
#include <gtest/gtest.h>

#include <cmath>

#include "reading_test_util.h"
#include "vol/data/time.h"
#include "vol/scene/overlay/ticks.h"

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

// The calendar at its edges: leap years by all three rules, the last day of each month, dates before
// 1970 and at the ends of the years a date is written with.
TEST(DateTime, CalendarRulesAtTheirEdges) {
    for (const char* leap : {"2000-02-29", "2024-02-29", "1996-02-29", "1600-02-29", "0004-02-29"}) EXPECT_TRUE(parseDateTime(leap)) << leap;
    for (const char* notLeap : {"1900-02-29", "2023-02-29", "2100-02-29", "1700-02-29"}) EXPECT_FALSE(parseDateTime(notLeap)) << notLeap;
    for (const char* last : {"2023-01-31", "2023-04-30", "2023-06-30", "2023-09-30", "2023-11-30", "2023-12-31"})
        EXPECT_TRUE(parseDateTime(last)) << last;
    for (const char* past : {"2023-04-31", "2023-06-31", "2023-09-31", "2023-11-31", "2023-12-32", "2023-00-10", "2023-01-00"})
        EXPECT_FALSE(parseDateTime(past)) << past;
    // the day after the last of February, either side of the leap rules
    EXPECT_EQ(*parseDateTime("2000-03-01") - *parseDateTime("2000-02-28"), 2 * 86400.0);
    EXPECT_EQ(*parseDateTime("1900-03-01") - *parseDateTime("1900-02-28"), 86400.0);
    EXPECT_EQ(*parseDateTime("2001-01-01") - *parseDateTime("2000-01-01"), 366 * 86400.0);
    // before 1970 and across it, to the second
    EXPECT_EQ(parseDateTime("1969-12-31T23:59:59Z"), -1.0);
    EXPECT_EQ(formatDateTime(-1.0, TimeUnit::Second), "1969-12-31 23:59:59");
    EXPECT_EQ(formatDateTime(-86400.0 * 365, TimeUnit::Day), "1969-01-01");
    EXPECT_EQ(formatDateTime(*parseDateTime("1600-03-01"), TimeUnit::Day), "1600-03-01");
    // every day from 1890 to 2110 goes through its fields and back
    for (double day = -29220; day <= 51134; day += 1) {
        const CivilTime c = civilTime(day * 86400.0);
        ASSERT_EQ(fromCivil(c), day * 86400.0) << day;
        ASSERT_GE(c.day, 1);
        ASSERT_LE(c.day, 31);
    }
    // the ends of the calendar, and past them: no overflow, seconds written as seconds
    EXPECT_EQ(parseDateTime("0001-01-01"), kFirstCalendarSecond);
    EXPECT_FALSE(parseDateTime("0000-12-31"));
    EXPECT_EQ(formatDateTime(kFirstCalendarSecond, TimeUnit::Day), "0001-01-01");
    EXPECT_EQ(formatDateTime(kLastCalendarSecond, TimeUnit::Second), "9999-12-31 23:59:59");
    EXPECT_TRUE(isCalendarTime(kLastCalendarSecond));
    EXPECT_FALSE(isCalendarTime(kLastCalendarSecond + 1));
    EXPECT_TRUE(isCalendarTime(kLastCalendarSecond + 0.5));  // the last second, to its end
    EXPECT_EQ(parseDateTime("9999-12-31T23:59:59.5"), kLastCalendarSecond + 0.5);
    EXPECT_FALSE(isCalendarTime(kFirstCalendarSecond - 1));
    EXPECT_EQ(formatDateTime(1e300, TimeUnit::Year), "1e+300 s");
    EXPECT_EQ(formatDateTime(-1e300, TimeUnit::Day), "-1e+300 s");
    EXPECT_EQ(formatDateTime(std::nan(""), TimeUnit::Day), "nan s");
    EXPECT_EQ(civilTime(1e300).year, 9999);
    EXPECT_EQ(civilTime(-1e300).year, 1);
    // a zone, a leap second or 24:00 that carry a date past the calendar: not a date (it was accepted and
    // then written as seconds); inside the calendar they stay dates
    for (const char* past : {"9999-12-31T23:59:60Z", "9999-12-31T24:00:00Z", "9999-12-31T23:00:00-05:00", "0001-01-01T00:00:00+05:00"})
        EXPECT_FALSE(parseDateTime(past)) << past;
    EXPECT_EQ(parseDateTime("9999-12-31T23:00:00+05:00"), kLastCalendarSecond + 1 - 6 * 3600.0);
    EXPECT_EQ(parseDateTime("0001-01-01T05:00:00+05:00"), kFirstCalendarSecond);
}

// How a number is read as a time: a whole year 1..9999 on both edges, anything else seconds.
TEST(DateTime, NumbersAsTimesAtTheEdgesOfTheYearRule) {
    EXPECT_EQ(timeFromNumber(1), fromCivil({.year = 1}));
    EXPECT_EQ(timeFromNumber(9999), fromCivil({.year = 9999}));
    EXPECT_EQ(timeFromNumber(2021), *parseDateTime("2021-01-01"));
    EXPECT_EQ(timeFromNumber(0), 0.0);
    EXPECT_EQ(timeFromNumber(10000), 10000.0);
    EXPECT_EQ(timeFromNumber(-2021), -2021.0);
    EXPECT_EQ(timeFromNumber(2021.5), 2021.5);
}

// Sub-day ticks on an axis that starts between the hours: on the step's own marks (:00, :15, :30 ...),
// none before the start, the first one after it.
TEST(Ticks, SubDayTicksSitOnTheirStepsWhereverTheAxisStarts) {
    const double start = *parseDateTime("2024-03-10T14:37:12Z"), end = *parseDateTime("2024-03-10T16:05:00Z");
    Column c;
    c.name = "t";
    c.kind = ColumnKind::Time;
    c.values = {start, end};
    c.missing = {0, 0};
    const std::vector<Tick> ticks = niceTicks(c, ColumnTransform(c, {}), 6);
    ASSERT_GE(ticks.size(), 3u);
    EXPECT_EQ(ticks.front().label, "2024-03-10 14:45");
    for (const Tick& k : ticks) {
        EXPECT_GE(k.value, start);
        EXPECT_LE(k.value, end);
        const CivilTime t = civilTime(k.value);
        EXPECT_EQ(t.minute % 15, 0) << k.label;
        EXPECT_EQ(t.second, 0) << k.label;
    }
    // seconds, from a start at .4 of a second
    c.values = {start + 0.4, start + 50};
    const std::vector<Tick> fine = niceTicks(c, ColumnTransform(c, {}), 6);
    ASSERT_GE(fine.size(), 3u);
    for (const Tick& k : fine) EXPECT_EQ(std::fmod(civilTime(k.value).second, 5.0), 0.0) << k.label;
    EXPECT_EQ(fine.front().label, "2024-03-10 14:37:15");
}

// A linear axis over -1e308..1e308 still has ticks at nice values inside it.
TEST(Ticks, AnAxisWiderThanTheLargestDoubleHasTicks) {
    const Column c = test::numberColumn("v", {-1e308, 1e308});
    const std::vector<Tick> ticks = niceTicks(c, ColumnTransform(c, {}), 6);
    ASSERT_GE(ticks.size(), 3u);
    for (const Tick& k : ticks) {
        EXPECT_TRUE(std::isfinite(k.value));
        EXPECT_GE(k.position, 0.0f);
        EXPECT_LE(k.position, 1.0f);
    }
    EXPECT_EQ(ticks[ticks.size() / 2].label, "0");
}

}  // namespace
}  // namespace vol
