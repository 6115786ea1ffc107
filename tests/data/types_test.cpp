// Column types (DESIGN 11, "types"): SQLite's declared types honoured, text kept as written in a
// text column, dates recognised, the ordinal rule with the row count, and --kind overrides, on
// tables these tests write themselves.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "support/temp_dir.h"
#include "vol/base/error.h"
#include "vol/data/column_builder.h"
#include "vol/data/csv_reader.h"
#include "vol/data/source.h"
#include "vol/data/sqlite_source.h"
#include "vol/data/time.h"

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using vol::Column;
using vol::ColumnKind;
using vol::Table;

namespace {

Table parse(std::string_view text) { return vol::parseCsv(text, "t.csv"); }

const Column& col(const Table& t, std::string_view name) {
    const auto i = t.find(name);
    if (!i) throw std::runtime_error("no column " + std::string(name));
    return t.column(*i);
}

// Every present value of a column as Column::rawText gives it.
std::vector<std::string> texts(const Column& c) {
    std::vector<std::string> out;
    for (std::size_t r = 0; r < c.size(); ++r) out.push_back(c.rawText(r));
    return out;
}

// A one-column CSV text: the header, then each value `repeat` times in turn.
std::string csvColumn(const std::string& name, const std::vector<std::string>& values, std::size_t repeat = 1) {
    std::string text = name + "\n";
    for (std::size_t k = 0; k < repeat; ++k)
        for (const std::string& v : values) text += v + "\n";
    return text;
}

void exec(sqlite3* db, const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
        std::string message = err ? err : "?";
        sqlite3_free(err);
        throw std::runtime_error("sqlite: " + message + " in " + sql);
    }
}

std::string inputErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const vol::InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return {};
}

}  // namespace

// --- SQLite declared types --------------------------------------------------------------------

class DeclaredTypes : public ::testing::Test {
protected:
    void SetUp() override {
        path_ = dir_.file("types.db");
        sqlite3* db = nullptr;
        ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
        exec(db, "PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF;");
        exec(db,
             "CREATE TABLE books (title TEXT, code VARCHAR(8), note CLOB, initial CHAR(1), year INTEGER, price REAL, "
             "rating INT, released DATE, n NUMERIC);");
        // 30 rows: titles made of digits, codes with leading zeros, prices that are whole numbers
        // (a REAL column), ratings 1..3 (an INTEGER column with three levels, ten rows each)
        std::string insert;
        const char* titles[] = {"1776", "1984", "2001"};
        const char* codes[] = {"007", "0042", "1.50"};
        for (int i = 0; i < 30; ++i)
            insert += "INSERT INTO books VALUES ('" + std::string(titles[i % 3]) + "', '" + codes[i % 3] + "', '" + std::to_string(i % 2) +
                      "', '" + std::to_string(i % 3) + "', " + std::to_string(1990 + i) + ", " + std::to_string(10 + i % 4) +
                      ".0, " + std::to_string(1 + i % 3) + ", '1998-06-" + std::to_string(10 + i % 9) + "', " + std::to_string(i) +
                      ");";
        exec(db, insert);
        sqlite3_close(db);
    }
    Table read(const std::string& query = {}, std::vector<vol::KindOverride> kinds = {}) const {
        if (query.empty()) return vol::readSqlite(path_, {.table = "books", .query = {}, .kinds = std::move(kinds)});
        return vol::readSqlite(path_, {.table = {}, .query = query, .kinds = std::move(kinds)});
    }
    vol::test::TempDir dir_;
    std::filesystem::path path_;
};

TEST_F(DeclaredTypes, TextColumnsStayNominalWithTheirOwnTexts) {
    const Table t = read();
    const Column& title = col(t, "title");
    EXPECT_EQ(title.kind, ColumnKind::Nominal);  // "1776" is a title, not a year
    EXPECT_THAT(title.categories, ElementsAre("1776", "1984", "2001"));
    const Column& code = col(t, "code");  // VARCHAR: TEXT affinity
    EXPECT_EQ(code.kind, ColumnKind::Nominal);
    EXPECT_THAT(code.categories, ElementsAre("0042", "007", "1.50"));
    EXPECT_EQ(code.rawText(0), "007");
    EXPECT_EQ(col(t, "note").kind, ColumnKind::Nominal);  // CLOB
    EXPECT_THAT(col(t, "note").categories, ElementsAre("0", "1"));
    EXPECT_EQ(col(t, "initial").kind, ColumnKind::Nominal);  // CHAR(1)
}

TEST_F(DeclaredTypes, NumericColumnsStayNumeric) {
    const Table t = read();
    EXPECT_EQ(col(t, "year").kind, ColumnKind::Quantitative);  // 30 distinct integers
    EXPECT_EQ(col(t, "year").values[29], 2019.0);
    // REAL: whole values, four levels with many rows each, and still not ordinal
    EXPECT_EQ(col(t, "price").kind, ColumnKind::Quantitative);
    EXPECT_EQ(col(t, "price").values[3], 13.0);
    // INTEGER: three levels with ten rows each is ordinal
    EXPECT_EQ(col(t, "rating").kind, ColumnKind::Ordinal);
    EXPECT_EQ(col(t, "n").kind, ColumnKind::Quantitative);  // NUMERIC affinity: inferred from the values
}

TEST_F(DeclaredTypes, DatesInATextOrDateColumnAreTime) {
    const Table t = read();
    const Column& released = col(t, "released");  // DATE: NUMERIC affinity, the values are ISO dates
    EXPECT_EQ(released.kind, ColumnKind::Time);
    EXPECT_EQ(released.values[0], *vol::parseDateTime("1998-06-10"));
    EXPECT_EQ(released.rawText(0), "1998-06-10");
}

TEST_F(DeclaredTypes, AQueryKeepsTheDeclaredTypesOfItsColumnsAndInfersExpressions) {
    const Table q = read("SELECT title, title || '' AS expression, code FROM books");
    EXPECT_EQ(col(q, "title").kind, ColumnKind::Nominal);
    EXPECT_EQ(col(q, "code").kind, ColumnKind::Nominal);
    // an expression has no declared type: its text is inferred as in a CSV file
    EXPECT_EQ(col(q, "expression").kind, ColumnKind::Ordinal);  // 1776, 1984, 2001, ten rows each
}

TEST_F(DeclaredTypes, KindOverridesReadTheSourceAgain) {
    const Table t = read({}, vol::parseKindOverrides(std::vector<std::string>{"title=quantitative", "year=nominal", "rating=time"}));
    EXPECT_EQ(col(t, "title").kind, ColumnKind::Quantitative);
    EXPECT_EQ(col(t, "title").values[0], 1776.0);
    const Column& year = col(t, "year");
    EXPECT_EQ(year.kind, ColumnKind::Nominal);
    EXPECT_EQ(year.categories.size(), 30u);
    EXPECT_EQ(year.rawText(0), "1990");  // SQLite's own text of the integer
    // a time column reads a whole number 1..9999 as a year
    EXPECT_EQ(col(t, "rating").kind, ColumnKind::Time);
    EXPECT_EQ(col(t, "rating").values[0], *vol::parseDateTime("0001-01-01"));
}

TEST_F(DeclaredTypes, AKindOverrideTheValuesCannotTakeNamesTheFlagRowAndColumn) {
    const std::string m = inputErrorOf([&] { (void)read({}, vol::parseKindOverrides(std::vector<std::string>{"code=ordinal"})); });
    EXPECT_THAT(m, HasSubstr("row 3"));  // "1.50" is not a whole number
    EXPECT_THAT(m, HasSubstr("got \"1.50\""));
    EXPECT_THAT(m, HasSubstr("\"code\""));
    EXPECT_THAT(m, HasSubstr("--kind code=ordinal"));
    const std::string u = inputErrorOf([&] { (void)read({}, vol::parseKindOverrides(std::vector<std::string>{"author=nominal"})); });
    EXPECT_THAT(u, HasSubstr("--kind author=nominal: no column \"author\""));
    EXPECT_THAT(u, HasSubstr("columns: title, code"));
}

TEST(DeclaredType, SqliteAffinityRules) {
    using vol::DeclaredType;
    using vol::sqliteDeclaredType;
    EXPECT_EQ(sqliteDeclaredType(nullptr), DeclaredType::None);
    EXPECT_EQ(sqliteDeclaredType(""), DeclaredType::None);
    for (const char* t : {"INTEGER", "int", "BIGINT", "TINYINT", "UNSIGNED BIG INT", "INT8", "POINT"})  // POINT holds INT
        EXPECT_EQ(sqliteDeclaredType(t), DeclaredType::Integer) << t;
    for (const char* t : {"TEXT", "varchar(10)", "CHARACTER(20)", "NCHAR(55)", "NATIVE CHARACTER(70)", "CLOB", "nvarchar"})
        EXPECT_EQ(sqliteDeclaredType(t), DeclaredType::Text) << t;
    for (const char* t : {"REAL", "DOUBLE", "DOUBLE PRECISION", "FLOAT", "float8"}) EXPECT_EQ(sqliteDeclaredType(t), DeclaredType::Real) << t;
    for (const char* t : {"NUMERIC", "DECIMAL(10,5)", "BOOLEAN", "DATE", "DATETIME", "BLOB"})
        EXPECT_EQ(sqliteDeclaredType(t), DeclaredType::None) << t;
}

// --- CSV: a text column keeps its strings -----------------------------------------------------

TEST(TextColumn, NumberLikeTextIsKeptAsWritten) {
    // numbers before the first plain text, then after it: every one as written
    const Table t = parse(csvColumn("code", {"007", "1.50", "+3", "1e3", "-0", ".5", "abc", "0042", "2.50"}));
    const Column& c = col(t, "code");
    ASSERT_EQ(c.kind, ColumnKind::Nominal);
    EXPECT_EQ(texts(c), (std::vector<std::string>{"007", "1.50", "+3", "1e3", "-0", ".5", "abc", "0042", "2.50"}));
    EXPECT_THAT(c.categories, ElementsAre("+3", "-0", ".5", "0042", "007", "1.50", "1e3", "2.50", "abc"));
}

TEST(TextColumn, EveryNumberFormIsKeptAsWritten) {
    const std::vector<std::string> forms = {"0", "-0", "0.5", "-0.5", "100", "100.0", "0.0001", "0.00001", "1e-05", "123456789012345",
                                            "1234567890123456", "12345678901234567890", "0.1234567890123456", "3.14159265358979",
                                            "5.", "1E5", "0.30000000000000004", "9007199254740993", "-12.250", "x"};
    EXPECT_EQ(texts(col(parse(csvColumn("v", forms)), "v")), forms);
}

TEST(TextColumn, QuotedFieldsKeepTheirBlanks) {
    const Table t = parse("code\n\" 007\"\n12\nx\n");
    EXPECT_EQ(texts(col(t, "code")), (std::vector<std::string>{" 007", "12", "x"}));
}

TEST(TextColumn, SameTextsTheSameCategory) {
    // "1.50" and "1.5" are two texts (two categories); the same text twice is one
    const Table t = parse(csvColumn("v", {"1.50", "1.5", "1.50", "n/a", "x"}));
    const Column& c = col(t, "v");
    EXPECT_THAT(c.categories, ElementsAre("1.5", "1.50", "x"));
    EXPECT_EQ(c.values[0], c.values[2]);
    EXPECT_TRUE(c.isMissing(3));
}

TEST(TextColumn, ANumericColumnStillReadsItsNumbers) {
    const Table t = parse(csvColumn("v", {"007", "1.50", "+3"}));
    const Column& c = col(t, "v");
    EXPECT_EQ(c.kind, ColumnKind::Quantitative);
    EXPECT_EQ(c.values, (std::vector<double>{7, 1.5, 3}));
}

TEST(TextColumn, DatesBeforeTextKeepTheirTexts) {
    const Table t = parse(csvColumn("when", {"Jun 12 1998", "1998-06-12", "12-Jun-1998", "soon"}));
    const Column& c = col(t, "when");
    ASSERT_EQ(c.kind, ColumnKind::Nominal);
    EXPECT_EQ(texts(c), (std::vector<std::string>{"Jun 12 1998", "1998-06-12", "12-Jun-1998", "soon"}));
}

// --- dates ------------------------------------------------------------------------------------

// Text that reads as an infinite number ("Infinity", "-inf", "1e999") is a category among text, whether
// it comes first or later; among numbers it is refused at its line. (A text column of names holding
// "Infinity" refused the whole file.)
TEST(TextColumn, InfinityAmongTextIsACategory) {
    const Table t = parse("name,v\nInfinity,1\nBob,2\n-inf,3\nAlice,4\n");
    EXPECT_EQ(col(t, "name").kind, ColumnKind::Nominal);
    EXPECT_EQ(texts(col(t, "name")), (std::vector<std::string>{"Infinity", "Bob", "-inf", "Alice"}));
    EXPECT_EQ(col(t, "name").missingCount(), 0u);
    // after text, and among dates
    EXPECT_EQ(col(parse("n\nBob\nInfinity\n"), "n").kind, ColumnKind::Nominal);
    EXPECT_EQ(col(parse("d\n2020-01-01\ninf\n"), "d").kind, ColumnKind::Nominal);
    EXPECT_EQ(texts(col(parse("d\ninf\n2020-01-01\n"), "d")), (std::vector<std::string>{"inf", "2020-01-01"}));  // either order
    // among numbers: refused where it stands, before or after them
    EXPECT_THAT(inputErrorOf([] { (void)parse("v\n1\nInfinity\n3\n"); }), HasSubstr("t.csv:3: column 1"));
    const std::string first = inputErrorOf([] { (void)parse("a,v\nx,Infinity\ny,2\nz,3\n"); });
    EXPECT_THAT(first, HasSubstr("t.csv:2: column 2"));
    EXPECT_THAT(first, HasSubstr("expected a finite number or a missing value, got \"Infinity\""));
    EXPECT_THAT(inputErrorOf([] { (void)parse("v\n1e999\n"); }), HasSubstr("t.csv:2: column 1"));
    // a missing value between them changes nothing
    EXPECT_EQ(col(parse("n\ninf\nNA\nBob\n"), "n").missingCount(), 1u);
}

TEST(TimeColumn, DatesAndDateTimesAreTime) {
    const Table t = parse("d,dt,us\n1998-06-12,1998-06-12T14:30:05Z,Jun 12 1998\n1999-01-02,1999-01-02 08:00,\"June 1, 1999\"\n,NA,NA\n");
    EXPECT_EQ(col(t, "d").kind, ColumnKind::Time);
    EXPECT_EQ(col(t, "d").values[1], *vol::parseDateTime("1999-01-02"));
    EXPECT_TRUE(col(t, "d").isMissing(2));
    EXPECT_EQ(col(t, "dt").kind, ColumnKind::Time);
    EXPECT_EQ(col(t, "dt").rawText(0), "1998-06-12 14:30:05");
    EXPECT_EQ(col(t, "us").kind, ColumnKind::Time);  // sorted by date, not by month name
    EXPECT_LT(col(t, "us").values[0], col(t, "us").values[1]);
}

TEST(TimeColumn, NumbersAmongDatesAreText) {
    const Table a = parse(csvColumn("v", {"1998-06-12", "1998"}));
    EXPECT_EQ(col(a, "v").kind, ColumnKind::Nominal);
    EXPECT_EQ(texts(col(a, "v")), (std::vector<std::string>{"1998-06-12", "1998"}));
    const Table b = parse(csvColumn("v", {"1998", "1998-06-12"}));
    EXPECT_EQ(col(b, "v").kind, ColumnKind::Nominal);
    EXPECT_EQ(texts(col(b, "v")), (std::vector<std::string>{"1998", "1998-06-12"}));
}

// --- the ordinal rule -------------------------------------------------------------------------

TEST(OrdinalRule, FewLevelsWithEnoughRowsPerLevel) {
    using vol::kOrdinalMaxLevels;
    using vol::kOrdinalMinLevels;
    using vol::kOrdinalRowsPerLevel;
    static_assert(vol::isOrdinalLevels(3, 15) && !vol::isOrdinalLevels(3, 14));
    static_assert(!vol::isOrdinalLevels(2, 1000) && !vol::isOrdinalLevels(13, 1000) && vol::isOrdinalLevels(12, 60));
    auto kindOf = [](std::size_t levels, std::size_t rows) {
        std::string text = "g\n";
        for (std::size_t i = 0; i < rows; ++i) text += std::to_string(10 * (i % levels)) + "\n";
        return col(parse(text), "g").kind;
    };
    EXPECT_EQ(kindOf(kOrdinalMinLevels, kOrdinalMinLevels * kOrdinalRowsPerLevel), ColumnKind::Ordinal);
    EXPECT_EQ(kindOf(kOrdinalMinLevels, kOrdinalMinLevels * kOrdinalRowsPerLevel - 1), ColumnKind::Quantitative);
    EXPECT_EQ(kindOf(kOrdinalMaxLevels, kOrdinalMaxLevels * kOrdinalRowsPerLevel), ColumnKind::Ordinal);
    EXPECT_EQ(kindOf(kOrdinalMaxLevels + 1, 1000), ColumnKind::Quantitative);
}

TEST(OrdinalRule, ZeroOneCodesAreNotOrdinal) {
    const Table t = parse(csvColumn("flag", {"0", "1", "1", "0"}, 50));
    EXPECT_EQ(col(t, "flag").kind, ColumnKind::Quantitative);
}

TEST(OrdinalRule, ASmallResultWithAFewDistinctIntegersIsNotOrdinal) {
    const Table t = parse(csvColumn("id", {"1", "2", "3", "4", "5"}));
    EXPECT_EQ(col(t, "id").kind, ColumnKind::Quantitative);
    // the same five levels over many rows are
    EXPECT_EQ(col(parse(csvColumn("id", {"1", "2", "3", "4", "5"}, 5)), "id").kind, ColumnKind::Ordinal);
}

TEST(OrdinalRule, MissingValuesAreNotRows) {
    // 3 levels, 15 rows, but 5 of them missing: 10 values, fewer than 5 per level
    std::vector<std::string> values = {"1", "2", "3", "1", "2", "3", "1", "2", "3", "1", "NA", "NA", "NA", "NA", "NA"};
    EXPECT_EQ(col(parse(csvColumn("g", values)), "g").kind, ColumnKind::Quantitative);
    values[10] = "2", values[11] = "3", values[12] = "1", values[13] = "2", values[14] = "3";
    EXPECT_EQ(col(parse(csvColumn("g", values)), "g").kind, ColumnKind::Ordinal);
}

// --- --kind -----------------------------------------------------------------------------------

class KindFlag : public ::testing::Test {
protected:
    Table open(const std::string& csv, std::vector<std::string> kinds) const {
        const auto path = dir_.write("k.csv", csv);
        return vol::openSource({.data = path.string(), .kinds = std::move(kinds)});
    }
    std::string errorOf(const std::string& csv, std::vector<std::string> kinds) const {
        return inputErrorOf([&] { (void)open(csv, std::move(kinds)); });
    }
    vol::test::TempDir dir_;
};

TEST_F(KindFlag, EachKindOverridesTheInferredOne) {
    const std::string csv = "Release Year,code,when,score\n1998,007,1998-06-12,1.5\n2001,1.50,1999-01-01,2\n1998,12,2000-02-02,3\n";
    const Table t = open(csv, {"Release Year=nominal", "code=nominal", "when=nominal"});
    EXPECT_EQ(col(t, "Release Year").kind, ColumnKind::Nominal);  // a name with a space
    EXPECT_THAT(col(t, "Release Year").categories, ElementsAre("1998", "2001"));
    EXPECT_EQ(texts(col(t, "code")), (std::vector<std::string>{"007", "1.50", "12"}));  // each as written
    EXPECT_EQ(col(t, "when").kind, ColumnKind::Nominal);
    EXPECT_EQ(col(t, "when").rawText(1), "1999-01-01");
    EXPECT_THAT(errorOf(csv, {"score=ordinal"}), HasSubstr("expected a whole number for --kind score=ordinal, got \"1.5\""));

    const Table u = open("id,year,stamp,n\n3,1998,915148800,1\n4,2005,1e9,2\n", {"year=time", "stamp=time", "id=ordinal", "n=quantitative"});
    EXPECT_EQ(col(u, "year").kind, ColumnKind::Time);
    EXPECT_EQ(col(u, "year").rawText(0), "1998-01-01");  // a whole number 1..9999 is a year
    EXPECT_EQ(col(u, "stamp").kind, ColumnKind::Time);
    EXPECT_EQ(col(u, "stamp").values[0], *vol::parseDateTime("1999-01-01"));  // other numbers: Unix time
    EXPECT_EQ(col(u, "id").kind, ColumnKind::Ordinal);  // two rows, yet ordinal as asked
    EXPECT_EQ(col(u, "n").kind, ColumnKind::Quantitative);
}

TEST_F(KindFlag, TextForcedToNumbersOrDatesIsAnErrorWithFileLineAndFlag) {
    const std::string csv = "name,when\nalpha,1998-06-12\n1776,later\n";
    const std::string m = errorOf(csv, {"name=quantitative"});
    EXPECT_THAT(m, HasSubstr("k.csv:2: column 1"));
    EXPECT_THAT(m, HasSubstr("expected a number for --kind name=quantitative, got \"alpha\""));
    const std::string d = errorOf(csv, {"when=time"});
    EXPECT_THAT(d, HasSubstr("k.csv:3: column 2"));
    EXPECT_THAT(d, HasSubstr("--kind when=time, got \"later\""));
}

TEST_F(KindFlag, UnknownColumnKindOrATwiceGivenColumnNamesTheFlag) {
    const std::string csv = "a,b c\n1,2\n";
    EXPECT_THAT(errorOf(csv, {"z=nominal"}), HasSubstr("--kind z=nominal: no column \"z\" in "));
    EXPECT_THAT(errorOf(csv, {"z=nominal"}), HasSubstr("columns: a, b c"));
    EXPECT_THAT(errorOf(csv, {"a=category"}),
                HasSubstr("--kind a=category: unknown kind \"category\"; kinds: quantitative, ordinal, nominal, time"));
    EXPECT_THAT(errorOf(csv, {"a"}), HasSubstr("--kind a: expected COLUMN=KIND"));
    EXPECT_THAT(errorOf(csv, {"=nominal"}), HasSubstr("expected COLUMN=KIND"));
    EXPECT_THAT(errorOf(csv, {"a=nominal", "a=time"}), HasSubstr("--kind a=time: column \"a\" is given a kind twice"));
    // a name holding '=': the kind follows the last one
    EXPECT_EQ(col(open("x=y\n1\n", {"x=y=nominal"}), "x=y").kind, ColumnKind::Nominal);
}

// A time column holds the years a date is written with: a number far outside them is refused where it
// stands instead of being written as the year 2030437271 (or overflowing the calendar's fields).
TEST_F(KindFlag, ATimeOutsideTheCalendarsYearsIsRefused) {
    const std::string m = errorOf("id,stamp\n1,915148800\n2,1e300\n", {"stamp=time"});
    EXPECT_THAT(m, HasSubstr("k.csv:3: column 2"));
    EXPECT_THAT(m, HasSubstr("within the years 1 to 9999"));
    EXPECT_THAT(m, HasSubstr("\"1e300\""));
    EXPECT_THAT(errorOf("s\n-1e13\n", {"s=time"}), HasSubstr("within the years 1 to 9999"));
    // the last second of 9999 and the first of year 1 are in; one past either is out
    const Table t = open("s\n253402300799\n-62135596800\n", {"s=time"});
    EXPECT_EQ(col(t, "s").rawText(0), "9999-12-31 23:59:59");
    EXPECT_EQ(col(t, "s").rawText(1), "0001-01-01");
    EXPECT_THAT(errorOf("s\n253402300800\n", {"s=time"}), HasSubstr("within the years 1 to 9999"));
    EXPECT_THAT(errorOf("s\n-62135596801\n", {"s=time"}), HasSubstr("within the years 1 to 9999"));
}

TEST_F(KindFlag, TheGeneratorTakesKindsToo) {
    const Table t = vol::openSource({.records = 40, .seed = 3, .kinds = {"W=nominal", "Trend=quantitative"}});
    EXPECT_EQ(col(t, "W").kind, ColumnKind::Nominal);
    EXPECT_THAT(col(t, "W").categories, ElementsAre("0", "1"));
    EXPECT_THAT(inputErrorOf([] { (void)vol::openSource({.records = 5, .seed = 3, .kinds = {"X=ordinal"}}); }),
                HasSubstr("expected a whole number for --kind X=ordinal"));
    EXPECT_THAT(inputErrorOf([] { (void)vol::openSource({.records = 5, .seed = 3, .kinds = {"Q=nominal"}}); }),
                HasSubstr("--kind Q=nominal: no column \"Q\" in 2sphere"));
}
