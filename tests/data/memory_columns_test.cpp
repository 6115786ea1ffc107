// Columns from values in memory (data/memory_columns.h, the Python module's tables): the kinds a CSV
// file of the same values gets, borrowed numbers that stay borrowed (column_values.h), and the
// first change to a borrowed or shared column copying it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "support/errors.h"
#include "vol/base/error.h"
#include "vol/data/csv_reader.h"
#include "vol/data/memory_columns.h"

using vol::ColumnKind;
using vol::ColumnValues;

namespace {

const double kNaN = std::nan("");

// The same numbers as a CSV column and as a column in memory.
void expectKindAsCsv(const std::vector<double>& values) {
    std::string csv = "v\n";
    for (double v : values) csv += (std::isnan(v) ? std::string("NA") : fmt::format("{}", v)) + "\n";
    const vol::Table t = vol::parseCsv(csv, "t.csv");
    const vol::Column c = vol::numberColumn("v", ColumnValues(values), "memory");
    EXPECT_EQ(c.kind, t.column(0).kind) << csv;
    EXPECT_EQ(c.missing, t.column(0).missing);
}

}  // namespace

TEST(MemoryColumns, NumbersGetTheKindsACsvFileGives) {
    std::vector<double> cylinders;
    for (int i = 0; i < 30; ++i) cylinders.push_back(4 + 2 * (i % 3));
    expectKindAsCsv(cylinders);  // ordinal: 3 levels, 10 values each
    EXPECT_EQ(vol::numberColumn("c", ColumnValues(cylinders), "m").kind, ColumnKind::Ordinal);
    cylinders[7] = 4.5;
    expectKindAsCsv(cylinders);  // not whole numbers: quantitative
    expectKindAsCsv({0, 1, 0, 1, 1, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0});  // two levels
    expectKindAsCsv({1, 2, 3, 4, 5});                                // too few values per level
    std::vector<double> many;
    for (int i = 0; i < 200; ++i) many.push_back(i % 13);  // 13 levels
    expectKindAsCsv(many);
    many.push_back(kNaN);
    expectKindAsCsv(many);
    expectKindAsCsv({kNaN, kNaN});
}

TEST(MemoryColumns, BorrowedNumbersStayBorrowedAndAlive) {
    auto owner = std::make_shared<std::vector<double>>(std::vector<double>{1.5, 100, 2.5, 200, kNaN, 300});
    // every second value: a strided view, as a column of a DataFrame over a 2D array
    const vol::Column c = vol::numberColumn("v", ColumnValues::borrow(owner->data(), 3, 2, owner), "memory");
    std::weak_ptr<std::vector<double>> alive = owner;
    owner.reset();
    ASSERT_FALSE(alive.expired());  // the column keeps it
    EXPECT_TRUE(c.values.borrowed());
    EXPECT_EQ(c.values[0], 1.5);
    EXPECT_TRUE(std::isnan(c.values[2]));
    EXPECT_EQ(c.values[1], 2.5);
    EXPECT_EQ(c.missing, (std::vector<std::uint8_t>{0, 0, 1}));
    EXPECT_EQ(c.range(), (std::pair{1.5, 2.5}));
    std::vector<double> read(c.values.begin(), c.values.end());
    EXPECT_EQ(read.size(), 3u);
    EXPECT_EQ(c.values.end() - c.values.begin(), 3);
}

TEST(MemoryColumns, AChangeCopiesABorrowedOrSharedColumnFirst) {
    auto owner = std::make_shared<std::vector<double>>(std::vector<double>{1, 2, 3});
    ColumnValues borrowed = ColumnValues::borrow(owner->data(), 3, 1, owner);
    borrowed.push_back(4);
    EXPECT_FALSE(borrowed.borrowed());
    EXPECT_EQ(*owner, (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(borrowed, (std::vector<double>{1, 2, 3, 4}));
    ColumnValues shared = borrowed;  // copies share the numbers
    EXPECT_EQ(shared.data(), borrowed.data());
    shared.set(0, 9);
    EXPECT_NE(shared.data(), borrowed.data());
    EXPECT_EQ(borrowed[0], 1);
    EXPECT_EQ(shared[0], 9);
    ColumnValues moved = std::move(shared);
    EXPECT_EQ(shared.size(), 0u);  // NOLINT(bugprone-use-after-move): a moved-from column is empty
    EXPECT_EQ(moved.size(), 4u);
}

TEST(MemoryColumns, TimesAndCategories) {
    const vol::Column t = vol::timeColumn("d", ColumnValues({0.0, kNaN, 1e9}), "m");
    EXPECT_EQ(t.kind, ColumnKind::Time);
    EXPECT_EQ(t.missing, (std::vector<std::uint8_t>{0, 1, 0}));
    EXPECT_EQ(vol::test::messageOf([] { vol::timeColumn("d", ColumnValues({1e300}), "frame"); }),
              "frame: column \"d\", row 0: a time outside the years 1 to 9999 (1e+300 s since 1970)");
    const std::vector<std::int64_t> codes{1, -1, 0, 1};
    const vol::Column n = vol::categoryColumn("s", codes, {"van", "coupe"}, "m");
    EXPECT_EQ(n.kind, ColumnKind::Nominal);
    EXPECT_EQ(n.categories, (std::vector<std::string>{"coupe", "van"}));
    EXPECT_EQ(n.rawText(0), "coupe");
    EXPECT_EQ(n.rawText(2), "van");
    EXPECT_TRUE(n.isMissing(1));
    EXPECT_EQ(vol::test::messageOf([] { vol::numberColumn("x", ColumnValues({1.0, INFINITY}), "frame"); }),
              "frame: column \"x\", row 1: expected a finite number or NaN (missing), got inf");
    EXPECT_EQ(vol::test::messageOf([] { vol::categoryColumn("s", std::vector<std::int64_t>{2}, {"a", "b"}, "frame"); }),
              "frame: column \"s\", row 0: category code 2 of 2 categories");
    EXPECT_THROW(vol::categoryColumn("s", std::vector<std::int64_t>{0}, {"a", "a"}, "frame"), vol::InputError);
}
