// Large CSV input: the reader splits fields in blocks and converts each block column by column in
// parallel while it splits the next. What a column infers, and which error is reported, must be what
// reading the values one by one in file order gives: the earliest bad field in row-major order,
// whether the tokenizer (a ragged row) or a column (an infinite number) finds it, in any block.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "vol/base/error.h"
#include "vol/data/csv_reader.h"

using ::testing::HasSubstr;
using vol::ColumnKind;
using vol::ParseError;
using vol::Table;

namespace {

// Far more fields than one block holds (blocks are at most 2^14 fields).
constexpr std::size_t kRows = 60000;

// Rows of three numeric columns a, b, c; a row's text may be replaced.
struct Rows {
    std::vector<std::string> rows;
    Rows() {
        rows.reserve(kRows);
        for (std::size_t r = 0; r < kRows; ++r)
            rows.push_back(std::to_string(r) + "," + std::to_string(r % 17) + ".5," + std::to_string(r * 3) + "e-3");
    }
    std::string text() const {
        std::string t = "a,b,c\n";
        for (const std::string& r : rows) t += r + "\n";
        return t;
    }
};

std::optional<ParseError> errorOf(const std::string& text, const vol::CsvOptions& options = {}) {
    try {
        (void)vol::parseCsv(text, "t.csv", options);
    } catch (const ParseError& e) {
        return e;
    }
    return std::nullopt;
}

// Row r (0-based) is on line r + 2.
std::size_t lineOf(std::size_t row) { return row + 2; }

}  // namespace

TEST(CsvBlocks, LargeTableKeepsEveryValueAndItsKind) {
    std::string t = "id,x,code,gap,level\n";
    for (std::size_t r = 0; r < kRows; ++r) {
        char code[16];
        std::snprintf(code, sizeof code, "%03zu", r % 1000);  // "007": numbers until the last row
        t += std::to_string(r) + "," + std::to_string(r) + ".25," + (r + 1 == kRows ? std::string("text") : std::string(code)) + "," +
             (r % 7 == 0 ? std::string("NA") : std::to_string(r % 13)) + "," + std::to_string(r % 5) + "\n";
    }
    const Table table = vol::parseCsv(t, "t.csv");
    ASSERT_EQ(table.rows(), kRows);
    const auto& id = table.column(*table.find("id"));
    const auto& x = table.column(*table.find("x"));
    const auto& code = table.column(*table.find("code"));
    const auto& gap = table.column(*table.find("gap"));
    const auto& level = table.column(*table.find("level"));
    EXPECT_EQ(id.kind, ColumnKind::Quantitative);
    EXPECT_EQ(x.kind, ColumnKind::Quantitative);
    EXPECT_EQ(code.kind, ColumnKind::Nominal);  // turned text at the very last row, in the last block
    EXPECT_EQ(gap.kind, ColumnKind::Quantitative);  // integers, but 13 levels: too many for ordinal
    EXPECT_EQ(level.kind, ColumnKind::Ordinal);
    ASSERT_EQ(code.categories.size(), 1001u);  // "000".."999" as written, and "text"
    EXPECT_EQ(code.categories.front(), "000");
    EXPECT_EQ(code.categories.back(), "text");
    for (std::size_t r = 0; r < kRows; ++r) {
        ASSERT_EQ(id.values[r], static_cast<double>(r)) << r;
        ASSERT_EQ(x.values[r], static_cast<double>(r) + 0.25) << r;
        char expected[16];
        std::snprintf(expected, sizeof expected, "%03zu", r % 1000);
        ASSERT_EQ(code.rawText(r), r + 1 == kRows ? std::string("text") : std::string(expected)) << r;
        ASSERT_EQ(gap.isMissing(r), r % 7 == 0) << r;
        if (r % 7 != 0) ASSERT_EQ(gap.values[r], static_cast<double>(r % 13)) << r;
        ASSERT_EQ(level.values[r], static_cast<double>(r % 5)) << r;
    }
}

TEST(CsvBlocks, TheEarliestBadFieldIsReportedWhicheverFindsIt) {
    // (row of an infinite number in column c, row of a ragged row): spread over blocks, either first
    struct Case {
        std::size_t badNumberRow, raggedRow;
    };
    for (const Case& k : {Case{100, 50000}, Case{50000, 100}, Case{40000, 40001}, Case{40001, 40000}, Case{59999, 30},
                          Case{30, 59999}, Case{20000, 20000 + 1}}) {
        Rows rows;
        rows.rows[k.badNumberRow] = "1,2,1e999";
        rows.rows[k.raggedRow] = "1,2";
        const auto e = errorOf(rows.text());
        ASSERT_TRUE(e) << k.badNumberRow << " " << k.raggedRow;
        EXPECT_EQ(e->column(), 3u);
        if (k.badNumberRow < k.raggedRow) {
            EXPECT_EQ(e->line(), lineOf(k.badNumberRow));
            EXPECT_THAT(e->what(), HasSubstr("(\"c\") expected a finite number or a missing value, got \"1e999\""));
        } else {
            EXPECT_EQ(e->line(), lineOf(k.raggedRow));
            EXPECT_THAT(e->what(), HasSubstr("row has 2 fields, expected 3"));
        }
    }
}

TEST(CsvBlocks, OfTwoBadNumbersTheEarlierRowThenTheLowerColumnWins) {
    {
        Rows rows;
        rows.rows[45000] = "1e999,2,3";  // column 1, later row
        rows.rows[30000] = "1,2,-1e999";  // column 3, earlier row
        const auto e = errorOf(rows.text());
        ASSERT_TRUE(e);
        EXPECT_EQ(e->line(), lineOf(30000));
        EXPECT_EQ(e->column(), 3u);
    }
    {
        Rows rows;
        rows.rows[33333] = "1,1e999,1e999";
        const auto e = errorOf(rows.text());
        ASSERT_TRUE(e);
        EXPECT_EQ(e->line(), lineOf(33333));
        EXPECT_EQ(e->column(), 2u);
    }
}

TEST(CsvBlocks, AForcedKindsMismatchNamesItsFlagAndLineAfterAQuotedNewline) {
    Rows rows;
    rows.rows[10] = "1,\"2\n.5\",3";  // a quoted field over two lines: later rows sit one line further down
    rows.rows[52000] = "x,2,3";
    // a ragged row further on must not be the one reported
    rows.rows[52001] = "1";
    vol::CsvOptions options;
    options.kinds = vol::parseKindOverrides(std::vector<std::string>{"a=quantitative", "b=nominal"});
    const auto e = errorOf(rows.text(), options);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), lineOf(52000) + 1);
    EXPECT_EQ(e->column(), 1u);
    EXPECT_THAT(e->what(), HasSubstr("(\"a\") expected a number for --kind a=quantitative, got \"x\""));
}

TEST(CsvBlocks, ATokenizerErrorAfterManyBlocksStillComesAfterEarlierFields) {
    // A quote inside an unquoted field in the last row, and a bad number in the row before it.
    Rows rows;
    rows.rows[kRows - 2] = "1,2,1e999";
    rows.rows[kRows - 1] = "1,2\"x,3";
    auto e = errorOf(rows.text());
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), lineOf(kRows - 2));
    EXPECT_EQ(e->column(), 3u);
    // without the bad number, the quote is the error
    rows.rows[kRows - 2] = "1,2,3";
    e = errorOf(rows.text());
    ASSERT_TRUE(e);
    EXPECT_EQ(e->line(), lineOf(kRows - 1));
    EXPECT_EQ(e->column(), 2u);
    EXPECT_THAT(e->what(), HasSubstr("quote inside an unquoted field"));
}
