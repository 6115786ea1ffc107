#pragma once
// A columnar table of records, as loaded from a source. Raw values are kept for display;
// normalize() (normalize.h) derives the [0,1] values that drive glyph features.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vol/data/column_values.h"

namespace vol {

enum class ColumnKind : std::uint8_t {
    Quantitative,  // real numbers
    Ordinal,       // integers with few distinct values (at most kOrdinalMaxLevels), ordered
    Nominal,       // text categories, no order
    Time,          // dates and times: seconds since 1970-01-01 UTC (data/time.h), ordered
};

std::string_view kindName(ColumnKind kind);

/// One dimension of the data. Rows are indexed 0..size()-1.
struct Column {
    std::string name;
    ColumnKind kind = ColumnKind::Quantitative;
    ColumnValues values;                  // the number; Nominal: the category code; Time: seconds since 1970 (UTC); NaN where missing
    std::vector<std::uint8_t> missing;    // 1 where the value is missing
    std::vector<std::string> categories;  // Nominal only: category texts, sorted, code = index

    std::size_t size() const { return values.size(); }
    bool isMissing(std::size_t row) const { return missing[row] != 0; }
    std::size_t missingCount() const;
    /// The value as the user wrote it (numbers printed in shortest round-trip form), "" when missing.
    std::string rawText(std::size_t row) const;
    /// Smallest and largest present value (codes for Nominal); nullopt when all are missing.
    std::optional<std::pair<double, double>> range() const;
};

class Table {
public:
    Table() = default;
    Table(std::string source, std::vector<Column> columns);

    const std::string& source() const { return source_; }  // where it came from, for messages
    std::size_t rows() const { return rows_; }
    std::size_t columnCount() const { return columns_.size(); }
    const Column& column(std::size_t i) const { return columns_[i]; }
    const std::vector<Column>& columns() const { return columns_; }
    /// Index of the column with this name (exact match), or nullopt.
    std::optional<std::size_t> find(std::string_view name) const;
    std::vector<std::string> columnNames() const;

private:
    std::string source_;
    std::vector<Column> columns_;
    std::size_t rows_ = 0;
};

}  // namespace vol
