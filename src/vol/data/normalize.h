#pragma once
// Normalization of every column to [0,1], the values that drive glyph features.
#include <cstddef>
#include <span>
#include <vector>

#include "vol/data/table.h"

namespace vol {

/// Per column, values in [0,1]; NaN where the record's value is missing.
/// Quantitative and Ordinal: min-max. Nominal: code i of n categories -> i / (n - 1).
/// A column with a single distinct value (or a single category) maps to 0.5.
class NormalizedTable {
public:
    explicit NormalizedTable(const Table& table);
    /// Through one transform per column (data/scale.h: scales, inversion, ranges).
    NormalizedTable(const Table& table, std::span<const class ColumnTransform> transforms);

    std::size_t rows() const { return rows_; }
    std::size_t columnCount() const { return columns_.size(); }
    float value(std::size_t column, std::size_t row) const { return columns_[column][row]; }
    const std::vector<float>& column(std::size_t column) const { return columns_[column]; }

private:
    std::size_t rows_ = 0;
    std::vector<std::vector<float>> columns_;
};

/// Normalizes one column (see NormalizedTable).
std::vector<float> normalizeColumn(const Column& column);

}  // namespace vol
