// CSV reading that succeeds: RFC 4180 quoting, line ends, BOM, header, kind inference, missing values,
// blank lines and chunked streaming. Malformed input is in csv_errors_test.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "data/table_expect.h"
#include "support/temp_dir.h"
#include "vol/base/error.h"
#include "vol/data/column_builder.h"
#include "vol/data/csv_reader.h"

using namespace std::literals;
using ::testing::ElementsAre;
using vol::ColumnKind;
using vol::CsvOptions;
using vol::Table;

namespace {

Table parse(std::string_view text, const CsvOptions& options = {}) { return vol::parseCsv(text, "t.csv", options); }

const vol::Column& col(const Table& t, std::string_view name) {
    auto c = t.find(name);
    if (!c) throw std::runtime_error("no column " + std::string(name));
    return t.column(*c);
}

}  // namespace

TEST(CsvReader, HeaderNamesColumnsAndRowsFollow) {
    const Table t = parse("a,b,c\n1,2.5,x\n3,4.5,y\n");
    EXPECT_EQ(t.rows(), 2u);
    EXPECT_THAT(t.columnNames(), ElementsAre("a", "b", "c"));
    EXPECT_EQ(t.source(), "t.csv");
    EXPECT_EQ(col(t, "a").values, (std::vector<double>{1, 3}));
    EXPECT_EQ(col(t, "b").values, (std::vector<double>{2.5, 4.5}));
    EXPECT_THAT(col(t, "c").categories, ElementsAre("x", "y"));
}

TEST(CsvReader, HeaderOnlyGivesEmptyColumns) {
    const Table t = parse("a,b\n");
    EXPECT_EQ(t.rows(), 0u);
    EXPECT_EQ(t.columnCount(), 2u);
}

TEST(CsvReader, HeaderNamesTrimmedAndEmptyNameNumbered) {
    const Table t = parse(" a ,\t,c\n1,2,3\n");
    EXPECT_THAT(t.columnNames(), ElementsAre("a", "column 2", "c"));
}

TEST(CsvReader, NoFinalNewline) {
    const Table t = parse("a,b\n1,2\n3,4");
    ASSERT_EQ(t.rows(), 2u);
    EXPECT_EQ(col(t, "b").values[1], 4.0);
}

TEST(CsvReader, QuotedFieldWithEmbeddedComma) {
    const Table t = parse("name,v\n\"a,b\",1\n\"c\",2\n");
    ASSERT_EQ(t.rows(), 2u);
    EXPECT_EQ(col(t, "name").rawText(0), "a,b");
    EXPECT_EQ(col(t, "name").rawText(1), "c");
    EXPECT_EQ(col(t, "v").values, (std::vector<double>{1, 2}));
}

TEST(CsvReader, QuotedFieldWithDoubledQuotes) {
    const Table t = parse("q\n\"say \"\"hi\"\"\"\n\"\"\"\"\n");
    ASSERT_EQ(t.rows(), 2u);
    EXPECT_EQ(col(t, "q").rawText(0), "say \"hi\"");
    EXPECT_EQ(col(t, "q").rawText(1), "\"");
}

TEST(CsvReader, QuotedFieldWithEmbeddedNewline) {
    const Table t = parse("text,n\n\"line one\nline two\",1\nplain,2\n");
    ASSERT_EQ(t.rows(), 2u);
    EXPECT_EQ(col(t, "text").rawText(0), "line one\nline two");
    EXPECT_EQ(col(t, "text").rawText(1), "plain");
    EXPECT_EQ(col(t, "n").values, (std::vector<double>{1, 2}));
}

TEST(CsvReader, QuotedHeaderName) {
    const Table t = parse("\"x,y\",\"a \"\"b\"\"\"\n1,2\n");
    EXPECT_THAT(t.columnNames(), ElementsAre("x,y", "a \"b\""));
}

TEST(CsvReader, QuotedNumberIsStillNumeric) {
    const Table t = parse("v\n\"1.5\"\n\"2.5\"\n");
    EXPECT_EQ(col(t, "v").kind, ColumnKind::Quantitative);
    EXPECT_EQ(col(t, "v").values, (std::vector<double>{1.5, 2.5}));
}

TEST(CsvReader, CrlfLineEndsGiveTheSameTableAsLf) {
    const Table lf = parse("a,b,c\n1,x,0.5\n2,y,1.5\n");
    const Table crlf = parse("a,b,c\r\n1,x,0.5\r\n2,y,1.5\r\n");
    vol::test::expectSameTable(lf, crlf);
    // The CR is not part of the last field: "x" not "x\r", the number parses.
    EXPECT_THAT(col(crlf, "b").categories, ElementsAre("x", "y"));
    EXPECT_EQ(col(crlf, "c").kind, ColumnKind::Quantitative);
}

TEST(CsvReader, CrlfAfterQuotedField) {
    const Table t = parse("a,b\r\n1,\"q\"\r\n2,\"r\"\r\n");
    ASSERT_EQ(t.rows(), 2u);
    EXPECT_THAT(col(t, "b").categories, ElementsAre("q", "r"));
}

TEST(CsvReader, Utf8BomIsSkipped) {
    const Table t = parse("\xEF\xBB\xBF" "a,b\n1,2\n");
    EXPECT_THAT(t.columnNames(), ElementsAre("a", "b"));
    EXPECT_EQ(t.rows(), 1u);
}

TEST(CsvReader, ValidUtf8StartingLikeBomIsData) {
    // U+FF49 (fullwidth i) is EF BD 89: its first byte matches the BOM's, the rest does not.
    const Table t = parse("\xEF\xBD\x89" "d,b\n1,2\n");
    EXPECT_THAT(t.columnNames(), ElementsAre("\xEF\xBD\x89" "d", "b"));
    // U+FEC0 is EF BB 80: two bytes of the BOM, then a different continuation byte
    const Table u = parse("\xEF\xBB\x80" ",b\n1,2\n");
    EXPECT_THAT(u.columnNames(), ElementsAre("\xEF\xBB\x80", "b"));
    // the same with the bytes arriving one by one
    vol::test::TempDir dir;
    CsvOptions o;
    o.chunkBytes = 1;
    const Table w = vol::readCsv(dir.write("fw.csv", "\xEF\xBD\x89" "d,b\n1,2\n"), o);
    EXPECT_THAT(w.columnNames(), ElementsAre("\xEF\xBD\x89" "d", "b"));
}

TEST(CsvReader, MultibyteUtf8Accepted) {
    const Table t = parse("city\nZ\xC3\xBCrich\n\xE6\x9D\xB1\xE4\xBA\xAC\n\xF0\x9F\x98\x80\n");
    EXPECT_EQ(col(t, "city").kind, ColumnKind::Nominal);
    EXPECT_EQ(col(t, "city").categories.size(), 3u);
}

TEST(CsvReader, TabDelimiterOption) {
    CsvOptions o;
    o.delimiter = '\t';
    const Table t = parse("a\tb\n1,5\t2\n", o);
    EXPECT_THAT(t.columnNames(), ElementsAre("a", "b"));
    EXPECT_EQ(col(t, "a").rawText(0), "1,5");
}

TEST(CsvReader, TsvExtensionSelectsTab) {
    vol::test::TempDir dir;
    const auto path = dir.write("data.tsv", "a\tb\n1\t2\n3\t4\n");
    const Table t = vol::readCsv(path);
    EXPECT_THAT(t.columnNames(), ElementsAre("a", "b"));
    EXPECT_EQ(col(t, "b").values, (std::vector<double>{2, 4}));
}

TEST(CsvReader, IntegerColumnWithFewLevelsIsOrdinal) {
    // three levels, five rows each (the ordinal rule, column_builder.h)
    const Table t = parse("g\n3\n1\n2\n1\n3\n2\n3\n1\n2\n1\n3\n2\n3\n2\n1\n");
    EXPECT_EQ(col(t, "g").kind, ColumnKind::Ordinal);
    // the same three levels in five rows are too few rows per level
    EXPECT_EQ(col(parse("g\n3\n1\n2\n1\n3\n"), "g").kind, ColumnKind::Quantitative);
}

TEST(CsvReader, IntegerColumnAtTheLevelLimitIsOrdinal) {
    std::string text = "g\n";
    for (std::size_t k = 0; k < vol::kOrdinalRowsPerLevel; ++k)
        for (std::size_t i = 0; i < vol::kOrdinalMaxLevels; ++i) text += std::to_string(i * 10) + "\n";
    EXPECT_EQ(col(parse(text), "g").kind, ColumnKind::Ordinal);
}

TEST(CsvReader, IntegerColumnWithManyLevelsIsQuantitative) {
    std::string text = "g\n";
    for (std::size_t k = 0; k < 2 * vol::kOrdinalRowsPerLevel; ++k)
        for (std::size_t i = 0; i < vol::kOrdinalMaxLevels + 1; ++i) text += std::to_string(i) + "\n";
    EXPECT_EQ(col(parse(text), "g").kind, ColumnKind::Quantitative);
}

TEST(CsvReader, RealColumnIsQuantitative) {
    const Table t = parse("r\n1\n2.5\n3\n");
    EXPECT_EQ(col(t, "r").kind, ColumnKind::Quantitative);
}

TEST(CsvReader, NumberFormsParse) {
    const Table t = parse("v\n-1.5\n+2\n.25\n1e3\n-2.5E-1\n 7 \n");
    EXPECT_EQ(col(t, "v").kind, ColumnKind::Quantitative);
    EXPECT_EQ(col(t, "v").values, (std::vector<double>{-1.5, 2, 0.25, 1000, -0.25, 7}));
}

TEST(CsvReader, TextColumnIsNominalWithSortedCategories) {
    const Table t = parse("c\npear\napple\nfig\napple\n");
    const vol::Column& c = col(t, "c");
    EXPECT_EQ(c.kind, ColumnKind::Nominal);
    EXPECT_THAT(c.categories, ElementsAre("apple", "fig", "pear"));
    // codes index the sorted categories
    EXPECT_EQ(c.values, (std::vector<double>{2, 0, 1, 0}));
    EXPECT_EQ(c.rawText(0), "pear");
}

TEST(CsvReader, NumericColumnWithOneTextValueBecomesNominal) {
    const Table t = parse("v\n1\n2\nabc\n3\n");
    const vol::Column& c = col(t, "v");
    EXPECT_EQ(c.kind, ColumnKind::Nominal);
    // byte order: digits sort before letters
    EXPECT_THAT(c.categories, ElementsAre("1", "2", "3", "abc"));
    EXPECT_EQ(c.values, (std::vector<double>{0, 1, 3, 2}));
    EXPECT_EQ(c.rawText(2), "abc");
    EXPECT_EQ(c.rawText(3), "3");
}

TEST(CsvReader, MissingMarkersCountedAndFlagged) {
    const Table t = parse("a,b\n1,x\n,y\nNA,z\nNaN,\nnull,w\n2,NULL\nn/a,N/A\n");
    const vol::Column& a = col(t, "a");
    const vol::Column& b = col(t, "b");
    ASSERT_EQ(t.rows(), 7u);
    EXPECT_EQ(a.missing, (std::vector<std::uint8_t>{0, 1, 1, 1, 1, 0, 1}));
    EXPECT_EQ(a.missingCount(), 5u);
    EXPECT_EQ(b.missing, (std::vector<std::uint8_t>{0, 0, 0, 1, 0, 1, 1}));
    EXPECT_EQ(b.missingCount(), 3u);
    for (std::size_t r : {1, 2, 3, 4, 6}) {
        EXPECT_TRUE(std::isnan(a.values[r])) << r;
        EXPECT_TRUE(a.isMissing(r));
        EXPECT_EQ(a.rawText(r), "");
    }
    // missing values do not decide the kind, and never become categories
    EXPECT_EQ(a.kind, ColumnKind::Quantitative);  // {1, 2}: two levels are not ordinal
    EXPECT_THAT(b.categories, ElementsAre("w", "x", "y", "z"));
    auto r = a.range();
    ASSERT_TRUE(r);
    EXPECT_EQ(r->first, 1.0);
    EXPECT_EQ(r->second, 2.0);
}

TEST(CsvReader, MissingMarkersAnyCaseAndBlanks) {
    for (const char* m : {"", " ", "na", "Na", "NA", "nan", "NAN", "Null", "NULL", " NA ", "n/a"})
        EXPECT_TRUE(vol::isMissingMarker(m)) << '"' << m << '"';
    for (const char* m : {"0", "N", "NA1", "xnull", "nan1"}) EXPECT_FALSE(vol::isMissingMarker(m)) << m;
}

TEST(CsvReader, AllMissingColumn) {
    const Table t = parse("a,b\n1,\n2,NA\n");
    EXPECT_EQ(col(t, "b").missingCount(), 2u);
    EXPECT_FALSE(col(t, "b").range());
}

TEST(CsvReader, TrailingEmptyFieldIsMissing) {
    const Table t = parse("a,b\n1,\n2,3");
    EXPECT_EQ(col(t, "b").missing, (std::vector<std::uint8_t>{1, 0}));
}

TEST(CsvReader, BlankLinesSkipped) {
    const Table t = parse("\na,b\n\n1,2\n\n\n3,4\n\n");
    ASSERT_EQ(t.rows(), 2u);
    EXPECT_EQ(col(t, "a").values, (std::vector<double>{1, 3}));
    const Table crlf = parse("a,b\r\n\r\n1,2\r\n\r\n3,4\r\n");
    vol::test::expectSameTable(t, crlf);
}

TEST(CsvReader, QuotedEmptyFieldIsNotABlankLine) {
    const Table t = parse("a\n1\n\"\"\n2\n");
    ASSERT_EQ(t.rows(), 3u);
    EXPECT_TRUE(col(t, "a").isMissing(1));
}

TEST(CsvReader, UnderflowIsZero) {
    const Table t = parse("v\n1e-999\n1\n");
    EXPECT_EQ(col(t, "v").values[0], 0.0);
}

TEST(CsvReader, ReadCsvMatchesParseCsv) {
    const std::string text = "a,b\n1,x\n2,y\n";
    vol::test::TempDir dir;
    const auto path = dir.write("a.csv", text);
    const Table fromFile = vol::readCsv(path);
    EXPECT_EQ(fromFile.source(), path.string());
    vol::test::expectSameTable(fromFile, vol::parseCsv(text, path.string()));
}

TEST(CsvReader, ReadCsvMissingFileIsInputError) {
    vol::test::TempDir dir;
    const auto path = dir.file("absent.csv");
    try {
        (void)vol::readCsv(path);
        FAIL() << "expected InputError";
    } catch (const vol::ParseError&) {
        FAIL() << "a missing file is not a parse error";
    } catch (const vol::InputError& e) {
        EXPECT_THAT(e.what(), ::testing::HasSubstr(path.string()));
    }
}

// Every quoting, line-end and BOM case at once; the table must not depend on where chunks split.
TEST(CsvReader, ChunkBoundariesDoNotChangeTheTable) {
    const std::string text =
        "\xEF\xBB\xBF" "id,\"na,me\",score,note\r\n"
        "1,\"a,b\",0.5,\"say \"\"hi\"\"\"\r\n"
        "\r\n"
        "2,plain,NA,\"two\nlines\"\n"
        "3,\"\",1.25,\xC3\xA9t\xC3\xA9\n"
        "\n"
        "4,\"x\r\ny\",-2,\"\"\"\"\r\n"
        "5,z,,last";
    vol::test::TempDir dir;
    const auto path = dir.write("chunks.csv", text);
    const Table whole = vol::readCsv(path);
    ASSERT_EQ(whole.rows(), 5u);
    EXPECT_THAT(whole.columnNames(), ElementsAre("id", "na,me", "score", "note"));
    EXPECT_EQ(col(whole, "note").rawText(0), "say \"hi\"");
    EXPECT_EQ(col(whole, "note").rawText(1), "two\nlines");
    EXPECT_EQ(col(whole, "na,me").rawText(3), "x\r\ny");
    EXPECT_EQ(col(whole, "score").missingCount(), 2u);
    vol::test::expectSameTable(whole, vol::parseCsv(text, path.string()));
    for (std::size_t chunk = 1; chunk <= 7; ++chunk) {
        SCOPED_TRACE("chunkBytes " + std::to_string(chunk));
        CsvOptions o;
        o.chunkBytes = chunk;
        vol::test::expectSameTable(whole, vol::readCsv(path, o));
    }
}

TEST(CsvReader, ChunkBoundariesDoNotChangeAnError) {
    vol::test::TempDir dir;
    const auto path = dir.write("bad.csv", "\xEF\xBB\xBF" "a,b\r\n1,2\r\n\"x\ny\",3,4\r\n");
    for (std::size_t chunk = 1; chunk <= 7; ++chunk) {
        SCOPED_TRACE("chunkBytes " + std::to_string(chunk));
        CsvOptions o;
        o.chunkBytes = chunk;
        try {
            (void)vol::readCsv(path, o);
            FAIL() << "expected a ParseError";
        } catch (const vol::ParseError& e) {
            EXPECT_EQ(e.line(), 4u);    // the third field sits on physical line 4
            EXPECT_EQ(e.column(), 3u);
        }
    }
}
