// Edges of the data, through the core and the built executable: numbers at the ends of the double
// range, quoted CSV fields, short rows, error messages about huge fields, SQLite queries with more
// than one statement or with text that is not UTF-8.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <string>

#include "support/errors.h"
#include "support/process.h"
#include "robustness/sqlite_fixture.h"
#include "vol/base/error.h"
#include "vol/data/csv_reader.h"
#include "vol/data/csv_writer.h"
#include "vol/data/normalize.h"
#include "vol/data/sqlite_source.h"

namespace vol {
namespace {

using test::CliResult;
using test::runCli;
using test::TempDir;

void expectInputError(const CliResult& r, const std::string& expected) { test::expectInputRefused(r, expected, 2048); }

using test::messageOf;

TEST(NumericEdges, AColumnSpanningTheWholeDoubleRangeNormalizes) {
    // max - min is past the largest double: every value used to become NaN (missing)
    const Table t = parseCsv("v\n-1e308\n0\n1e308\n-1.7976931348623157e308\n1.7976931348623157e308\n", "wide.csv");
    const std::vector<float> n = normalizeColumn(t.column(0));
    ASSERT_EQ(n.size(), 5u);
    for (float v : n) EXPECT_FALSE(std::isnan(v));
    EXPECT_NEAR(n[0], 0.5 * (1.0 - 1e308 / 1.7976931348623157e308), 1e-6);
    EXPECT_FLOAT_EQ(n[1], 0.5f);
    EXPECT_FLOAT_EQ(n[3], 0.0f);
    EXPECT_FLOAT_EQ(n[4], 1.0f);
    // and the ordinary case is unchanged
    const std::vector<float> small = normalizeColumn(parseCsv("v\n2\n4\n3\n", "s.csv").column(0));
    EXPECT_EQ(small, (std::vector<float>{0.0f, 1.0f, 0.5f}));
    // tiny spans and subnormals
    const std::vector<float> tiny = normalizeColumn(parseCsv("v\n1e-300\n3e-300\n", "t.csv").column(0));
    EXPECT_EQ(tiny, (std::vector<float>{0.0f, 1.0f}));
}

TEST(NumericEdges, HugeValuesDrawAsData) {
    TempDir dir("huge");
    const std::string csv = dir.file("huge.csv", "X,Y,Z\n-1e308,0,0\n1e308,0.5,0.5\n0,1,1\n");
    const CliResult r = runCli({"pick", "--data", csv, "--width", "64", "--height", "48", "-d", "8", "--at", "0,0", "--json"});
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    // info: the range is printed, no value is missing
    const CliResult i = runCli({"info", "--data", csv});
    EXPECT_EQ(i.exitCode, 0) << i.describe();
    EXPECT_NE(i.out.find("[-1e+308, 1e+308]"), std::string::npos) << i.describe();
}

TEST(MessageEcho, AHugeFieldIsShownShortened) {
    TempDir dir("echo");
    // a 30 MB number that overflows: the message names it without printing it
    const std::string big = dir.file("big.csv", "v\n1\n" + std::string(30u << 20, '9') + "\n");
    CliResult r = runCli({"info", "--data", big});
    expectInputError(r, "big.csv:3: column 1: (\"v\") expected a finite number or a missing value, got \"9999");
    EXPECT_NE(r.err.find("(31457280 bytes)"), std::string::npos) << r.describe();
    // a 100 kB unknown dimension in --map, a 100 kB glyph name (an argument is at most 128 KiB)
    r = runCli({"render", "-n", "5", "--map", "shape=" + std::string(100000, 'd'), "-o", dir / "x.png"});
    expectInputError(r, "unknown dimension \"ddd");
    r = runCli({"render", "-n", "5", "--glyph", std::string(100000, 'g'), "-o", dir / "x.png"});
    expectInputError(r, "unknown glyph type");
    // a mapping file whose unknown dimension is long, and a table with 100,000 columns: the list of
    // dimensions is cut too
    std::string header, row;
    for (int c = 0; c < 100000; ++c) header += (c ? ",c" : "c") + std::to_string(c), row += c ? ",1" : "1";
    const std::string wide = dir.file("wide.csv", header + "\n" + row + "\n");
    r = runCli({"render", "--data", wide, "--map", "shape=nope", "-o", dir / "x.png"});
    expectInputError(r, "unknown dimension \"nope\"; dimensions: c0, c1, ");
    EXPECT_NE(r.err.find("(99980 more)"), std::string::npos) << r.describe();
    // control characters in a value are escaped, not sent to the terminal
    r = runCli({"render", "-n", "5", "--map", std::string("shape=\x1b[2J\x07"), "-o", dir / "x.png"});
    expectInputError(r, "\\x1B[2J\\x07");
    EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "an escape sequence reached stderr";
}

TEST(QuotedCsv, QuotedFieldsKeepTheirBlanks) {
    const Table t = parseCsv("name,v\n\" a \",1\n a ,2\n\"b \",3\n\"  \",4\n\"\",5\n\" NA\",6\n\"NA\",7\n", "q.csv");
    const Column& c = t.column(0);
    ASSERT_EQ(c.kind, ColumnKind::Nominal);
    EXPECT_EQ(c.rawText(0), " a ");  // quoted: as written
    EXPECT_EQ(c.rawText(1), "a");    // unquoted: blanks around a value are not part of it
    EXPECT_EQ(c.rawText(2), "b ");
    EXPECT_EQ(c.rawText(3), "  ");
    EXPECT_TRUE(c.isMissing(4));  // "" is an empty field: missing
    EXPECT_EQ(c.rawText(5), " NA");
    EXPECT_TRUE(c.isMissing(6));  // "NA" quoted is still the marker
    // and they round-trip through the writer
    const Table back = parseCsv(formatCsv(t), "back.csv");
    EXPECT_EQ(back.column(0).categories, c.categories);
    for (std::size_t r = 0; r < t.rows(); ++r) EXPECT_EQ(back.column(0).rawText(r), c.rawText(r)) << r;
    // quoted numbers are numbers; a quoted number with blanks is text
    const Table n = parseCsv("v,w\n\"1.5\",\" 2\"\n\"2\",\"3\"\n", "n.csv");
    EXPECT_EQ(n.column(0).kind, ColumnKind::Quantitative);
    EXPECT_EQ(n.column(1).kind, ColumnKind::Nominal);
    // quoted header names are taken as written too
    const Table h = parseCsv("\" x \",y\n1,2\n", "h.csv");
    EXPECT_EQ(h.column(0).name, " x ");
}

TEST(ShortRows, TheErrorNamesTheFirstMissingColumn) {
    EXPECT_EQ(messageOf([] { parseCsv("a,b,c,d\n1,2,3,4\n5,6\n", "s.csv"); }),
              "s.csv:3: column 3: (\"c\") row has 2 fields, expected 4 as in the header");
    EXPECT_EQ(messageOf([] { parseCsv("a,b,c\n1,2,3\n4,5,", "e.csv"); }), "(no InputError thrown)");  // an empty last field is there
    EXPECT_EQ(messageOf([] { parseCsv("a,b,c\n1\n", "one.csv"); }), "one.csv:2: column 2: (\"b\") row has 1 field, expected 3 as in the header");
    EXPECT_EQ(messageOf([] { parseCsv("a,b,c\n\"x\ny\",2\n", "q.csv"); }),
              "q.csv:3: column 3: (\"c\") row has 2 fields, expected 3 as in the header");
}

std::string makeDb(const TempDir& dir, const char* sql) { return test::makeSqliteDb(dir, sql); }

TEST(SqliteEdges, OnlyOneStatementIsAccepted) {
    TempDir dir("sqlite");
    const std::string db = makeDb(dir, "CREATE TABLE t (X REAL, Y REAL, Z REAL); INSERT INTO t VALUES (0.1, 0.2, 0.3);");
    for (const char* q : {"SELECT 1; SELECT garbage", "SELECT * FROM t; SELECT * FROM t", "SELECT 1;DELETE FROM t", "SELECT 1; x",
                          "SELECT 1; /* c */ SELECT 2"}) {
        SCOPED_TRACE(q);
        expectInputError(runCli({"info", "--data", db, "--query", q}), "only one SQL statement is accepted");
    }
    // trailing semicolons, blanks and comments are not statements
    for (const char* q : {"SELECT * FROM t;", "SELECT * FROM t ; ; ", "SELECT * FROM t; -- the end", "SELECT * FROM t /* c */;\n"}) {
        SCOPED_TRACE(q);
        const CliResult r = runCli({"info", "--data", db, "--query", q});
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        EXPECT_NE(r.out.find("rows: 1"), std::string::npos) << r.describe();
    }
    // the table was not touched by the refused DELETE
    EXPECT_EQ(readSqlite(db, {.table = "t", .query = {}}).rows(), 1u);
}

TEST(SqliteEdges, TextThatIsNotUtf8IsRefusedNotFatal) {
    TempDir dir("utf8");
    // "caf\xE9" in Latin-1, as SQLite stores whatever bytes it is given
    const std::string db = makeDb(dir, "CREATE TABLE t (X REAL, Y REAL, Z REAL, name TEXT);"
                                       "INSERT INTO t VALUES (0.5, 0.5, 0.5, 'ok'), (0.5, 0.5, 0.5, CAST(X'636166E9' AS TEXT));");
    CliResult r = runCli({"pick", "--data", db, "--table", "t", "--at", "320,240", "--json"});
    expectInputError(r, "row 2, column \"name\": invalid UTF-8 (byte 4 of the value is 0xE9)");
    r = runCli({"info", "--data", db, "--query", "SELECT name FROM t"});
    expectInputError(r, "invalid UTF-8");
    // a column name that is not UTF-8
    r = runCli({"info", "--data", db, "--query", "SELECT 1 AS \"caf\xE9\""});
    expectInputError(r, "column 1: invalid UTF-8 (byte 4 of the name is 0xE9)");
    // valid text beyond ASCII is fine, and pick --json prints it
    const std::string good = makeDb(dir, "CREATE TABLE t (X REAL, Y REAL, Z REAL, name TEXT);"
                                         "INSERT INTO t VALUES (0.5, 0.5, 0.5, 'caf\xC3\xA9');");
    r = runCli({"pick", "--data", good, "--table", "t", "--width", "64", "--height", "48", "--glyph-size", "1", "--target", "0.5,0.5,0.5", "--at", "32,24",
                "--json"});
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_NE(r.out.find("caf\xC3\xA9"), std::string::npos) << r.describe();
}

}  // namespace
}  // namespace vol
