// The record filter language of --where and --highlight (data/filter.h): precedence, ranges,
// strings, quoted names, missing values, and errors that name the position and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "reading/reading_test_util.h"
#include "vol/base/error.h"
#include "vol/data/filter.h"
#include "vol/data/time.h"

namespace vol {
namespace {

// The records of `table` that `expr` matches.
std::vector<std::size_t> matching(const Table& table, const std::string& expr) {
    const std::vector<std::uint8_t> keep = RecordFilter::parse(expr, table).evaluate(table);
    std::vector<std::size_t> rows;
    for (std::size_t r = 0; r < keep.size(); ++r)
        if (keep[r]) rows.push_back(r);
    return rows;
}

std::string errorOf(const Table& table, const std::string& expr, const std::string& flag = "--where") {
    try {
        RecordFilter::parse(expr, table, flag);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

using Rows = std::vector<std::size_t>;

// Power (kW): 46 95 230 120 88 150 71 - 64 180; Price: 3550 9000 90750 18000 8000 30000 5200 11000 6100 45000;
// Doors: 3 5 5 4 5 3 5 5 4 5; Make: Alder Elkin Castell Alder Dunmore Elkin Alder Castell Elkin Dunmore
const Table& cars() {
    static const Table t = test::carTable();
    return t;
}

TEST(Filter, ComparisonsOfNumbers) {
    EXPECT_EQ(matching(cars(), "Price > 30000"), (Rows{2, 9}));
    EXPECT_EQ(matching(cars(), "Price >= 30000"), (Rows{2, 5, 9}));
    EXPECT_EQ(matching(cars(), "Price < 5200"), (Rows{0}));
    EXPECT_EQ(matching(cars(), "Price <= 5200"), (Rows{0, 6}));
    EXPECT_EQ(matching(cars(), "Doors == 4"), (Rows{3, 8}));
    EXPECT_EQ(matching(cars(), "Doors = 4"), (Rows{3, 8}));  // SQL's =
    EXPECT_EQ(matching(cars(), "Doors != 5"), (Rows{0, 3, 5, 8}));
    EXPECT_EQ(matching(cars(), "Doors <> 5"), (Rows{0, 3, 5, 8}));
    // The literal on the left: each comparison mirrored, the equal value on its side of the bound.
    EXPECT_EQ(matching(cars(), "30000 < Price"), (Rows{2, 9}));
    EXPECT_EQ(matching(cars(), "30000 <= Price"), (Rows{2, 5, 9}));
    EXPECT_EQ(matching(cars(), "5200 > Price"), (Rows{0}));
    EXPECT_EQ(matching(cars(), "5200 >= Price"), (Rows{0, 6}));
    EXPECT_EQ(matching(cars(), "4 == Doors"), (Rows{3, 8}));
    EXPECT_EQ(matching(cars(), "5 != Doors"), (Rows{0, 3, 5, 8}));
    EXPECT_EQ(matching(cars(), "Price>-1e3"), Rows({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
    EXPECT_EQ(matching(cars(), "Price > 1e308"), Rows{});
}

TEST(Filter, AndBindsTighterThanOrAndNotTighterThanAnd) {
    EXPECT_EQ(matching(cars(), "Doors == 3 or Doors == 4 and Price > 10000"), (Rows{0, 3, 5}));
    EXPECT_EQ(matching(cars(), "(Doors == 3 or Doors == 4) and Price > 10000"), (Rows{3, 5}));
    EXPECT_EQ(matching(cars(), "not Doors == 5 and Price < 10000"), (Rows{0, 8}));
    EXPECT_EQ(matching(cars(), "not (Doors == 5 and Price < 10000)"), (Rows{0, 2, 3, 5, 7, 8, 9}));
    EXPECT_EQ(matching(cars(), "Doors == 3 OR Doors == 4 AND NOT Price > 10000"), (Rows{0, 5, 8}));  // keywords in any case
    EXPECT_EQ(matching(cars(), "not not Doors == 4"), (Rows{3, 8}));
    EXPECT_EQ(matching(cars(), "((((Doors == 4))))"), (Rows{3, 8}));
}

TEST(Filter, RangesIncludeBothEnds) {
    EXPECT_EQ(matching(cars(), "Price in 5200..18000"), (Rows{1, 3, 4, 6, 7, 8}));
    EXPECT_EQ(matching(cars(), "Price in 5200 .. 5200"), (Rows{6}));
    EXPECT_EQ(matching(cars(), "Consumption in 5.6..7.1"), (Rows{0, 1, 4, 6}));
    EXPECT_EQ(matching(cars(), "Consumption in -1..6.1 or Price in 1e4..2e4"), (Rows{0, 3, 6, 7}));
}

TEST(Filter, StringsCompareWithTextColumns) {
    EXPECT_EQ(matching(cars(), "Make == 'Alder'"), (Rows{0, 3, 6}));
    EXPECT_EQ(matching(cars(), "Make != 'Alder'"), (Rows{1, 2, 4, 5, 7, 8, 9}));
    EXPECT_EQ(matching(cars(), "Make < 'D'"), (Rows{0, 2, 3, 6, 7}));  // byte order
    EXPECT_EQ(matching(cars(), "Make in 'B'..'D'"), (Rows{2, 7}));
    EXPECT_EQ(matching(cars(), "Make == 'Nobody'"), Rows{});
    EXPECT_EQ(matching(cars(), "Make == ''"), Rows{});
    EXPECT_EQ(matching(cars(), "Make == '\xff\xfe'"), Rows{});  // not UTF-8: matches nothing, does not fail
}

TEST(Filter, QuotedColumnNames) {
    EXPECT_EQ(matching(cars(), "\"Power (kW)\" > 100"), (Rows{2, 3, 5, 9}));
    EXPECT_EQ(matching(cars(), "`Power (kW)` > 100"), (Rows{2, 3, 5, 9}));
    const Table t("q.csv", {test::numberColumn("say \"hi\"", {1, 2, 3}), test::numberColumn("a`b", {3, 2, 1}),
                            test::numberColumn("and", {1, 1, 0}), test::numberColumn("Sepal.Length", {5, 6, 7})});
    EXPECT_EQ(matching(t, "\"say \"\"hi\"\"\" >= 2"), (Rows{1, 2}));  // a quote inside is doubled
    EXPECT_EQ(matching(t, "`a``b` == 3"), (Rows{0}));
    EXPECT_EQ(matching(t, "`and` == 1 and \"and\" == 1"), (Rows{0, 1}));  // a keyword as a name, quoted
    EXPECT_EQ(matching(t, "Sepal.Length in 5.5..7"), (Rows{1, 2}));
}

TEST(Filter, ColumnsCompareWithColumns) {
    const Table t("c.csv", {test::numberColumn("a", {1, 5, 3}), test::numberColumn("b", {2, 4, 3}),
                            test::textColumn("s", {"x", "y", "x"}), test::textColumn("u", {"x", "x", "y"})});
    EXPECT_EQ(matching(t, "a < b"), (Rows{0}));
    EXPECT_EQ(matching(t, "a >= b"), (Rows{1, 2}));
    EXPECT_EQ(matching(t, "s == u"), (Rows{0}));
    EXPECT_NE(errorOf(t, "a == s").find("cannot be compared"), std::string::npos) << errorOf(t, "a == s");
}

TEST(Filter, MissingValuesAreUnknown) {
    // Power is missing on record 7: neither the comparison nor its negation matches it
    EXPECT_EQ(matching(cars(), "\"Power (kW)\" <= 100"), (Rows{0, 1, 4, 6, 8}));
    EXPECT_EQ(matching(cars(), "not (\"Power (kW)\" > 100)"), (Rows{0, 1, 4, 6, 8}));
    // unknown or true is true; unknown and false is false
    EXPECT_EQ(matching(cars(), "\"Power (kW)\" > 100 or Make == 'Castell'"), (Rows{2, 3, 5, 7, 9}));
    EXPECT_EQ(matching(cars(), "not (\"Power (kW)\" > 100 and Make == 'Elkin')"), (Rows{0, 1, 2, 3, 4, 6, 7, 8, 9}));
}

TEST(Filter, DatesCompareWithTimeColumns) {
    Column sold;
    sold.name = "Sold";
    sold.kind = ColumnKind::Time;  // seconds since 1970 (data/time.h)
    for (const char* d : {"1998-06-12", "2001-01-30", "", "2010-06-12"}) {
        const auto t = parseDateTime(d);
        sold.values.push_back(t ? *t : std::nan(""));
        sold.missing.push_back(t ? 0 : 1);
    }
    const Table t("d.csv", {sold});
    EXPECT_EQ(matching(t, "Sold >= '2000-01-01'"), (Rows{1, 3}));
    EXPECT_EQ(matching(t, "Sold in '1998-01-01'..'2001-01-30'"), (Rows{0, 1}));
    EXPECT_NE(errorOf(t, "Sold > 'yesterday'").find("expected a date"), std::string::npos);
}

// A bare number against a time column is read as --kind reads it: a whole number 1..9999 is that year
// (January 1st), any other number seconds since 1970. (It was 2021 seconds after 1970: every record matched.)
TEST(Filter, ABareNumberAgainstATimeColumnIsAYear) {
    Column sold;
    sold.name = "Sold";
    sold.kind = ColumnKind::Time;
    for (const char* d : {"2019-06-12", "2020-12-31", "2021-01-01", "2021-03-05", "2022-07-01"}) {
        sold.values.push_back(*parseDateTime(d));
        sold.missing.push_back(0);
    }
    const Table t("d.csv", {sold});
    EXPECT_EQ(matching(t, "Sold >= 2021"), (Rows{2, 3, 4}));
    EXPECT_EQ(matching(t, "Sold < 2021"), (Rows{0, 1}));
    EXPECT_EQ(matching(t, "Sold in 2020..2021"), (Rows{1, 2}));  // from 2020-01-01 to 2021-01-01, both ends in
    EXPECT_EQ(matching(t, "Sold == 2021"), (Rows{2}));
    // the edges of the year rule: 1 and 9999 are years, 0, 10000 and 2021.5 are seconds
    EXPECT_EQ(matching(t, "Sold > 9999"), (Rows{}));
    EXPECT_EQ(matching(t, "Sold > 10000"), (Rows{0, 1, 2, 3, 4}));
    EXPECT_EQ(matching(t, "Sold > 1"), (Rows{0, 1, 2, 3, 4}));
    EXPECT_EQ(matching(t, "Sold > 0"), (Rows{0, 1, 2, 3, 4}));
    EXPECT_EQ(matching(t, "Sold > 2021.5"), (Rows{0, 1, 2, 3, 4}));
    EXPECT_EQ(matching(t, "Sold > 1650000000"), (Rows{4}));  // seconds: 2022-04-15
    // beyond the calendar's years a number is no time: refused naming the column, on both signs
    EXPECT_NE(errorOf(t, "Sold >= 1e300").find("the time column \"Sold\" holds the years 1 to 9999"), std::string::npos);
    EXPECT_NE(errorOf(t, "Sold < -1e300").find("holds the years 1 to 9999"), std::string::npos);
    EXPECT_NE(errorOf(t, "Sold in 0..1e13").find("found 1e13"), std::string::npos);
}

TEST(Filter, ParseErrorsNameTheFlagThePositionAndWhatWasExpected) {
    struct Case {
        const char* expr;
        const char* expected;
    } cases[] = {
        {"Price >", "at position 8: expected a column, a number or a 'string' after the operator, found the end"},
        {"Price > 3 and", "at position 14: expected a comparison"},
        {"(Price > 3", "at position 11: expected ')', and or or, found the end"},
        {"Price > 3)", "at position 10: expected and, or or the end, found ')'"},
        {"Price", "at position 6: expected a comparison (< <= > >= == != or in) after column \"Price\", found the end"},
        {"Price 3", "at position 7: expected a comparison (< <= > >= == != or in) after column \"Price\", found '3'"},
        {"", "at position 1: expected a comparison"},
        {"   ", "at position 4: expected a comparison"},
        {"Price > 3 $ 4", "at position 11: unexpected character '$'"},
        {"Price ! 3", "at position 7: expected !="},
        {"Make == 'Alder", "at position 9: a string not closed"},
        {"\"Make == 1", "at position 1: a quoted column name not closed"},
        {"Price > 1e400", "at position 9: the number 1e400 is out of range"},
        {"0.2 <= Price <= 0.5", "at position 14: expected and, or or the end (a range is written COLUMN in LO..HI)"},
        {"Price in 5..1", "at position 10: an empty range"},
        {"Price in 5 1", "at position 12: expected '..' between the ends of the range, found '1'"},
        {"Price in Doors..5", "the ends of a range are numbers or 'strings', not columns"},
        {"3 < 4", "at position 1: a comparison needs a column on one side"},
        {"Make == 3", "at position 9: column \"Make\" holds text: compare it with a string in single quotes, e.g. '3'"},
        {"Price == 'cheap'", "at position 10: column \"Price\" holds numbers"},
        {"Price > 3 and and", "at position 15: expected a comparison"},
    };
    for (const Case& c : cases) {
        const std::string e = errorOf(cars(), c.expr);
        EXPECT_EQ(e.rfind("--where \"", 0), 0u) << c.expr << ": " << e;
        EXPECT_NE(e.find(c.expected), std::string::npos) << c.expr << "\n  got: " << e << "\n  expected: " << c.expected;
    }
    EXPECT_EQ(errorOf(cars(), "Price >", "--highlight").rfind("--highlight \"Price >\": at position 8", 0), 0u);
}

TEST(Filter, UnknownColumnsAreNamed) {
    const std::string e = errorOf(cars(), "Price > 3 and Prise < 5");
    EXPECT_NE(e.find("at position 15: unknown column \"Prise\""), std::string::npos) << e;
    EXPECT_NE(e.find("columns: Power (kW), Consumption, Weight, Make, Price, Doors"), std::string::npos) << e;
    // a double-quoted string is a name: the message says how strings are written
    const std::string q = errorOf(cars(), "Make == \"Alder\"");
    EXPECT_NE(q.find("unknown column \"Alder\" (a string is written in single quotes: 'Alder')"), std::string::npos) << q;
    // a name with spaces unquoted
    const std::string s = errorOf(cars(), "Power (kW) > 3");
    EXPECT_NE(s.find("unknown column \"Power\""), std::string::npos) << s;
    EXPECT_NE(s.find("double quotes or backquotes"), std::string::npos) << s;
    // nan and inf are not numbers here
    EXPECT_NE(errorOf(cars(), "Price == nan").find("unknown column \"nan\""), std::string::npos);
    EXPECT_NE(errorOf(cars(), "Price < inf").find("unknown column \"inf\""), std::string::npos);
    // bytes that are not UTF-8 are shown escaped
    const std::string b = errorOf(cars(), "\xff\xfe > 1");
    EXPECT_NE(b.find("unknown column \"\\xFF\\xFE\""), std::string::npos) << b;
}

TEST(Filter, LimitsAgainstHostileInput) {
    // nesting
    const std::string deep = std::string(33, '(') + "Price > 3" + std::string(33, ')');
    EXPECT_NE(errorOf(cars(), deep).find("nested more than 32 levels deep"), std::string::npos) << errorOf(cars(), deep);
    const std::string ok = std::string(31, '(') + "Price > 3" + std::string(31, ')');
    EXPECT_EQ(matching(cars(), ok), Rows({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
    std::string nots;
    for (int i = 0; i < 40; ++i) nots += "not ";
    EXPECT_NE(errorOf(cars(), nots + "Price > 3").find("nested more than 32 levels deep"), std::string::npos);
    // length
    const std::string parens(100000, '(');
    EXPECT_NE(errorOf(cars(), parens).find("longer than 4096 bytes"), std::string::npos);
    // comparisons
    std::string many = "Price > 0";
    for (int i = 0; i < 300; ++i) many += " or Price > 0";
    EXPECT_NE(errorOf(cars(), many).find("more than 256 comparisons"), std::string::npos);
    // huge and tiny numbers, long digit strings
    EXPECT_NE(errorOf(cars(), "Price > " + std::string(400, '9')).find("out of range"), std::string::npos);
    EXPECT_EQ(matching(cars(), "Price > 0." + std::string(300, '0') + "1"), Rows({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
    // control characters and NUL
    EXPECT_NE(errorOf(cars(), std::string("Price > 3\0", 10)).find("unexpected character '\\x00'"), std::string::npos);
}

TEST(Filter, MatchesAgreesWithEvaluate) {
    const RecordFilter f = RecordFilter::parse("Make == 'Elkin' or Price in 0..6000", cars());
    const std::vector<std::uint8_t> keep = f.evaluate(cars());
    ASSERT_EQ(keep.size(), cars().rows());
    for (std::size_t r = 0; r < cars().rows(); ++r) EXPECT_EQ(keep[r] != 0, f.matches(cars(), r)) << r;
    EXPECT_FALSE(f.matches(cars(), cars().rows()));  // past the end
    EXPECT_EQ(f.comparisons(), 2u);
    EXPECT_EQ(f.text(), "Make == 'Elkin' or Price in 0..6000");
}

// @row names the record's row (0 first): ranges and comparisons of it pick records by position, as a
// selection written as an expression does; it is never missing; an unknown @name is refused.
TEST(Filter, RowPicksRecordsByPosition) {
    EXPECT_EQ(matching(cars(), "@row == 3"), (Rows{3}));
    EXPECT_EQ(matching(cars(), "@row in 2..4 or @row == 9"), (Rows{2, 3, 4, 9}));
    EXPECT_EQ(matching(cars(), "@ROW < 2 and Make == 'Alder'"), (Rows{0}));
    EXPECT_EQ(matching(cars(), "not @row >= 1"), (Rows{0}));
    EXPECT_EQ(matching(cars(), "@row in 6..8 and \"Power (kW)\" > 0"), (Rows{6, 8})) << "row 7 misses its power";
    EXPECT_EQ(matching(cars(), "@row > Doors"), (Rows{5, 6, 7, 8, 9})) << "against a column: doors 3 5 5 4 5 3 5 5 4 5";
    EXPECT_NE(errorOf(cars(), "@rows == 1").find("unknown @rows: the one name with @ is @row"), std::string::npos);
    EXPECT_NE(errorOf(cars(), "@row == 'x'").find("holds numbers"), std::string::npos);
}

}  // namespace
}  // namespace vol
