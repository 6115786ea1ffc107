// Normalization to [0,1] (DESIGN 1): min-max, constant -> 0.5, nominal codes i/(n-1), missing -> NaN.
#include <gtest/gtest.h>

#include <cmath>

#include "vol/data/csv_reader.h"
#include "vol/data/normalize.h"

using vol::NormalizedTable;
using vol::Table;

namespace {
Table parse(std::string_view text) { return vol::parseCsv(text, "t.csv"); }
}  // namespace

TEST(Normalize, MinMax) {
    const NormalizedTable n(parse("q\n-2\n0\n6\n1.5\n"));
    // (v - (-2)) / 8
    EXPECT_FLOAT_EQ(n.value(0, 0), 0.0f);
    EXPECT_FLOAT_EQ(n.value(0, 1), 0.25f);
    EXPECT_FLOAT_EQ(n.value(0, 2), 1.0f);
    EXPECT_FLOAT_EQ(n.value(0, 3), 3.5f / 8.0f);
}

TEST(Normalize, OrdinalIsMinMaxToo) {
    const Table t = parse("g\n1\n3\n2\n5\n1\n3\n2\n5\n1\n3\n2\n5\n1\n3\n2\n5\n1\n3\n2\n5\n");  // 4 levels, 5 rows each
    ASSERT_EQ(t.column(0).kind, vol::ColumnKind::Ordinal);
    const auto v = vol::normalizeColumn(t.column(0));
    EXPECT_FLOAT_EQ(v[0], 0.0f);
    EXPECT_FLOAT_EQ(v[1], 0.5f);
    EXPECT_FLOAT_EQ(v[2], 0.25f);
    EXPECT_FLOAT_EQ(v[3], 1.0f);
}

TEST(Normalize, ConstantColumnIsOneHalf) {
    const NormalizedTable n(parse("c,r\n5,2.5\n5,2.5\n5,2.5\n"));
    for (std::size_t r = 0; r < 3; ++r) {
        EXPECT_FLOAT_EQ(n.value(0, r), 0.5f);
        EXPECT_FLOAT_EQ(n.value(1, r), 0.5f);
    }
}

TEST(Normalize, SingleRowIsOneHalf) {
    const NormalizedTable n(parse("a\n42\n"));
    EXPECT_FLOAT_EQ(n.value(0, 0), 0.5f);
}

TEST(Normalize, NominalCodesEvenlySpacedOverSortedCategories) {
    // categories sorted: apple 0, fig 1, kiwi 2, pear 3 -> i / 3
    const Table t = parse("c\npear\napple\nkiwi\nfig\napple\n");
    const auto v = vol::normalizeColumn(t.column(0));
    EXPECT_FLOAT_EQ(v[0], 1.0f);
    EXPECT_FLOAT_EQ(v[1], 0.0f);
    EXPECT_FLOAT_EQ(v[2], 2.0f / 3.0f);
    EXPECT_FLOAT_EQ(v[3], 1.0f / 3.0f);
    EXPECT_FLOAT_EQ(v[4], 0.0f);
}

TEST(Normalize, NominalUsesAllCategoriesNotTheRangeOfCodesPresent) {
    const Table t = parse("c\nb\na\nc\n");
    const auto v = vol::normalizeColumn(t.column(0));
    EXPECT_FLOAT_EQ(v[0], 0.5f);
    EXPECT_FLOAT_EQ(v[1], 0.0f);
    EXPECT_FLOAT_EQ(v[2], 1.0f);
}

TEST(Normalize, SingleCategoryIsOneHalf) {
    const auto v = vol::normalizeColumn(parse("c\nx\nx\n").column(0));
    EXPECT_FLOAT_EQ(v[0], 0.5f);
    EXPECT_FLOAT_EQ(v[1], 0.5f);
}

TEST(Normalize, MissingIsNaNAndDoesNotMoveTheRange) {
    const NormalizedTable n(parse("a,c\n10,x\n,NA\n20,y\nNA,\n15,x\n"));
    EXPECT_FLOAT_EQ(n.value(0, 0), 0.0f);
    EXPECT_TRUE(std::isnan(n.value(0, 1)));
    EXPECT_FLOAT_EQ(n.value(0, 2), 1.0f);
    EXPECT_TRUE(std::isnan(n.value(0, 3)));
    EXPECT_FLOAT_EQ(n.value(0, 4), 0.5f);
    EXPECT_FLOAT_EQ(n.value(1, 0), 0.0f);
    EXPECT_TRUE(std::isnan(n.value(1, 1)));
    EXPECT_FLOAT_EQ(n.value(1, 2), 1.0f);
    EXPECT_TRUE(std::isnan(n.value(1, 3)));
}

TEST(Normalize, TableShape) {
    const NormalizedTable n(parse("a,b,c\n1,2,x\n3,4,y\n5,6,z\n"));
    EXPECT_EQ(n.rows(), 3u);
    EXPECT_EQ(n.columnCount(), 3u);
    EXPECT_EQ(n.column(2).size(), 3u);
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t r = 0; r < 3; ++r) {
            EXPECT_GE(n.value(c, r), 0.0f);
            EXPECT_LE(n.value(c, r), 1.0f);
        }
}
