#pragma once
// Field-by-field comparison of two tables for the data tests (Table has no operator==).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "vol/data/table.h"

namespace vol::test {

/// Same column names, kinds, categories, missing flags and values (bitwise, so NaN == NaN).
inline void expectSameTable(const Table& a, const Table& b) {
    ASSERT_EQ(a.rows(), b.rows());
    ASSERT_EQ(a.columnCount(), b.columnCount());
    for (std::size_t c = 0; c < a.columnCount(); ++c) {
        const Column& x = a.column(c);
        const Column& y = b.column(c);
        SCOPED_TRACE("column " + std::to_string(c) + " (" + x.name + ")");
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.kind, y.kind);
        EXPECT_EQ(x.categories, y.categories);
        EXPECT_EQ(x.missing, y.missing);
        ASSERT_EQ(x.values.size(), y.values.size());
        for (std::size_t r = 0; r < x.values.size(); ++r) {
            const double a = x.values[r], b = y.values[r];  // the bits: NaN where missing, -0 and 0 apart
            EXPECT_EQ(0, std::memcmp(&a, &b, sizeof(double))) << "row " << r << ": " << a << " vs " << b;
        }
    }
}

}  // namespace vol::test
