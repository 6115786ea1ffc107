#pragma once
// Columns made from values already in memory (the Python module's numpy arrays and pandas columns),
// of the kinds a CSV file of the same values would give (column_builder.h): numbers quantitative,
// or ordinal by the same rule; NaN missing. Numbers are taken as they are, without a copy
// (ColumnValues may borrow them); the missing flags are computed.
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "vol/data/table.h"

namespace vol {

/// A column of numbers, NaN where missing: Quantitative, or Ordinal when its present values are whole
/// numbers of kOrdinalMinLevels..kOrdinalMaxLevels levels with enough values per level (isOrdinalLevels).
/// @throws InputError naming `where`, the column and the row of an infinite value.
Column numberColumn(std::string name, ColumnValues values, std::string_view where);

/// numberColumn of each (name, values), scanned in tiles of rows across the columns (fast for the
/// strided columns of one row-major block).
std::vector<Column> numberColumns(std::vector<std::pair<std::string, ColumnValues>> columns, std::string_view where);

/// A Time column of seconds since 1970-01-01 UTC, NaN where missing.
/// @throws InputError for a time outside the years 1 to 9999 (or infinite), naming the row.
Column timeColumn(std::string name, ColumnValues seconds, std::string_view where);

/// A Nominal column from category codes (-1 where missing) into `categories` (distinct texts, in
/// any order): the categories sorted and the codes renumbered, as every source's are.
/// @throws InputError for a code outside the categories or categories that repeat.
Column categoryColumn(std::string name, std::span<const std::int64_t> codes, std::vector<std::string> categories, std::string_view where);

}  // namespace vol
