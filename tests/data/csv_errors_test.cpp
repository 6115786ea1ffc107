// Malformed CSV: each case is a ParseError whose line() and column() point at the problem and whose
// message, "FILE:LINE: column N: (\"NAME\") what", names them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "support/temp_dir.h"
#include "vol/base/error.h"
#include "vol/data/csv_reader.h"

using namespace std::literals;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using vol::CsvOptions;
using vol::ParseError;

namespace {

std::optional<ParseError> errorOf(std::string_view text, const CsvOptions& options = {}) {
    try {
        (void)vol::parseCsv(text, "t.csv", options);
    } catch (const ParseError& e) {
        return e;
    }
    return std::nullopt;
}

// The "t.csv:LINE: column N: " prefix the message must start with.
std::string where(std::size_t line, std::size_t column) {
    return "t.csv:" + std::to_string(line) + ": column " + std::to_string(column) + ": ";
}

}  // namespace

TEST(CsvErrors, UnterminatedQuoteExactMessage) {
    const auto e = errorOf("a,b\n1,\"abc\n2,3\n4,5\n");
    ASSERT_TRUE(e);
    // the quote opened on line 2 in field 2 is never closed
    EXPECT_EQ(e->line(), 2u);
    EXPECT_EQ(e->column(), 2u);
    EXPECT_EQ(e->file(), "t.csv");
    EXPECT_STREQ(e->what(), "t.csv:2: column 2: (\"b\") unterminated quoted field (the quote opened here is never closed)");
}

TEST(CsvErrors, UnterminatedQuoteInHeader) {
    const auto e = errorOf("a,\"b\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 1u);
    EXPECT_EQ(e->column(), 2u);
    EXPECT_THAT(e->what(), StartsWith(where(1, 2)));
}

TEST(CsvErrors, RaggedRowTooFewFields) {
    const auto e = errorOf("a,b,c\n1,2,3\n4,5\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 3u);
    EXPECT_EQ(e->column(), 3u);  // the row ends after its second field: the third is the first missing
    EXPECT_STREQ(e->what(), "t.csv:3: column 3: (\"c\") row has 2 fields, expected 3 as in the header");
}

TEST(CsvErrors, RaggedRowOneField) {
    const auto e = errorOf("a,b\n1,2\n\n7\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 4u);  // the blank line 3 still counts as a line
    EXPECT_EQ(e->column(), 2u);
    EXPECT_THAT(e->what(), StartsWith(where(4, 2) + "(\"b\") row has 1 field, expected 2"));
}

TEST(CsvErrors, RaggedRowTooManyFieldsExactMessage) {
    const auto e = errorOf("a,b\n1,2\n3,4,5\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 3u);
    EXPECT_EQ(e->column(), 3u);
    EXPECT_STREQ(e->what(), "t.csv:3: column 3: row has more fields than the header's 2");
}

TEST(CsvErrors, LineCountsNewlinesInsideQuotes) {
    const auto e = errorOf("a,b\n\"x\ny\nz\",1\n2\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 5u);  // lines 2-4 are one record; "2" sits on line 5
    EXPECT_EQ(e->column(), 2u);  // and lacks its second field
}

TEST(CsvErrors, BadUtf8) {
    const auto e = errorOf("a,b\n1,x\xFFy\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 2u);
    EXPECT_EQ(e->column(), 2u);
    EXPECT_THAT(e->what(), StartsWith(where(2, 2) + "(\"b\") invalid UTF-8"));
    EXPECT_THAT(e->what(), HasSubstr("0xFF"));
}

TEST(CsvErrors, BadUtf8Forms) {
    // truncated sequence, lone continuation byte, overlong '/', surrogate, past U+10FFFF
    for (const char* bad : {"\xC3", "\x80", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "ab\xE2\x82"}) {
        const auto e = errorOf("a,b,c\n1,2,3\n4,5," + std::string(bad) + "\n");
        ASSERT_TRUE(e) << "accepted invalid UTF-8";
        EXPECT_EQ(e->line(), 3u);
        EXPECT_EQ(e->column(), 3u);
    }
}

TEST(CsvErrors, BadUtf8InHeader) {
    const auto e = errorOf("ok,b\xC3(\n1,2\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 1u);
    EXPECT_EQ(e->column(), 2u);
    EXPECT_THAT(e->what(), StartsWith(where(1, 2) + "invalid UTF-8"));
}

TEST(CsvErrors, BrokenByteOrderMark) {
    for (std::string_view text : {"\xEF\xBB" "a,b\n"sv, "\xEF" "a,b\n"sv, "\xEF"sv, "\xEF\xBB"sv}) {
        const auto e = errorOf(text);
        ASSERT_TRUE(e);
        EXPECT_EQ(e->line(), 1u);
        EXPECT_EQ(e->column(), 1u);
        EXPECT_THAT(e->what(), StartsWith(where(1, 1) + "invalid UTF-8"));
    }
}

TEST(CsvErrors, NulByte) {
    const auto e = errorOf("a,b\n1,2\n3,x\0y\n"sv);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 3u);
    EXPECT_EQ(e->column(), 2u);
    EXPECT_THAT(e->what(), StartsWith(where(3, 2) + "(\"b\") NUL byte"));
}

TEST(CsvErrors, NulByteInsideQuotes) {
    const auto e = errorOf("a\n\"\0\"\n"sv);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 2u);
    EXPECT_EQ(e->column(), 1u);
}

TEST(CsvErrors, InfinityValue) {
    const auto e = errorOf("a,b\n1,2\n3,inf\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 3u);
    EXPECT_EQ(e->column(), 2u);
    EXPECT_STREQ(e->what(), "t.csv:3: column 2: (\"b\") expected a finite number or a missing value, got \"inf\"");
}

TEST(CsvErrors, InfinitySpellings) {
    for (const char* v : {"-inf", "Inf", "INFINITY", "+inf"}) {
        const auto e = errorOf("a\n1\n" + std::string(v) + "\n");
        ASSERT_TRUE(e) << v << " accepted";
        EXPECT_EQ(e->line(), 3u) << v;
        EXPECT_EQ(e->column(), 1u) << v;
    }
}

TEST(CsvErrors, OverflowingNumberIsNotFinite) {
    // 1e999 does not fit in a double: an error, never a silent 0 or infinity.
    for (const char* v : {"1e999", "-1e999", "2e308"}) {
        const auto e = errorOf("a,b\n1,2\n3," + std::string(v) + "\n");
        ASSERT_TRUE(e) << v << " accepted";
        EXPECT_EQ(e->line(), 3u) << v;
        EXPECT_EQ(e->column(), 2u) << v;
        EXPECT_THAT(e->what(), HasSubstr("finite number")) << v;
    }
}

TEST(CsvErrors, WordsStartingWithInfAreText) {
    // Only a whole "inf" is an infinity; "info" is a category.
    const vol::Table t = vol::parseCsv("a\ninfo\nindigo\n", "t.csv");
    EXPECT_EQ(t.column(0).kind, vol::ColumnKind::Nominal);
}

TEST(CsvErrors, DuplicateHeaderExactMessage) {
    const auto e = errorOf("a,b,a\n1,2,3\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 1u);
    EXPECT_EQ(e->column(), 3u);
    EXPECT_STREQ(e->what(), "t.csv:1: column 3: duplicate column name \"a\" (also column 1)");
}

TEST(CsvErrors, DuplicateHeaderAfterTrimming) {
    const auto e = errorOf("x, y ,y\n1,2,3\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->column(), 3u);
    EXPECT_THAT(e->what(), HasSubstr("(also column 2)"));
}

TEST(CsvErrors, EmptyFile) {
    for (std::string_view text : {""sv, "\n\n"sv, "\r\n"sv, "\xEF\xBB\xBF"sv}) {
        const auto e = errorOf(text);
        ASSERT_TRUE(e) << "accepted an empty file";
        EXPECT_EQ(e->line(), 0u);
        EXPECT_EQ(e->column(), 0u);
        EXPECT_THAT(e->what(), StartsWith("t.csv: empty file"));
    }
}

TEST(CsvErrors, QuoteInsideUnquotedField) {
    const auto e = errorOf("a,b\n1,ab\"c\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 2u);
    EXPECT_EQ(e->column(), 2u);
    EXPECT_THAT(e->what(), StartsWith(where(2, 2) + "(\"b\") quote inside an unquoted field"));
}

TEST(CsvErrors, CharacterAfterClosingQuote) {
    const auto e = errorOf("a,b\n\"x\"y,1\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 2u);
    EXPECT_EQ(e->column(), 1u);
    EXPECT_THAT(e->what(), HasSubstr("after a closing quote"));
}

TEST(CsvErrors, FieldLongerThanTheLimit) {
    CsvOptions o;
    o.maxFieldBytes = 4;
    EXPECT_NO_THROW((void)vol::parseCsv("a\nabcd\n", "t.csv", o));
    const auto e = errorOf("a\nabcd\nabcde\n", o);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), 3u);
    EXPECT_EQ(e->column(), 1u);
    EXPECT_THAT(e->what(), HasSubstr("longer than 4 bytes"));
}

TEST(CsvErrors, ReadCsvNamesTheFile) {
    vol::test::TempDir dir;
    const auto path = dir.write("broken.csv", "a,b\n1,2\n3\n");
    try {
        (void)vol::readCsv(path);
        FAIL() << "expected a ParseError";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.file(), path.string());
        EXPECT_EQ(e.line(), 3u);
        EXPECT_EQ(e.column(), 2u);
        EXPECT_THAT(e.what(), StartsWith(path.string() + ":3: column 2: "));
    }
}

TEST(CsvErrors, ParseErrorIsAnInputError) {
    try {
        (void)vol::parseCsv("a\n\"", "t.csv");
        FAIL() << "expected an error";
    } catch (const vol::InputError& e) {
        EXPECT_NE(dynamic_cast<const ParseError*>(&e), nullptr);
    }
}
