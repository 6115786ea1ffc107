#include "vol/data/normalize.h"

#include "vol/data/scale.h"

#include <limits>

namespace vol {

std::vector<float> normalizeColumn(const Column& column) {
    std::vector<float> out(column.size(), std::numeric_limits<float>::quiet_NaN());
    double lo = 0.0, hi = 0.0;
    if (column.kind == ColumnKind::Nominal) {
        hi = column.categories.empty() ? 0.0 : static_cast<double>(column.categories.size() - 1);
    } else if (auto r = column.range()) {
        lo = r->first;
        hi = r->second;
    }
    // In halves: a column spanning -1e308..1e308 has a span past the largest double, and halving
    // is exact (but in the subnormal range, far below any precision that matters here).
    const double halfSpan = 0.5 * hi - 0.5 * lo;
    for (std::size_t i = 0; i < column.size(); ++i) {
        if (column.missing[i]) continue;
        double v = halfSpan > 0.0 ? (0.5 * column.values[i] - 0.5 * lo) / halfSpan : 0.5;
        out[i] = static_cast<float>(v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v);
    }
    return out;
}

NormalizedTable::NormalizedTable(const Table& table) : rows_(table.rows()) {
    columns_.reserve(table.columnCount());
    for (const Column& c : table.columns()) columns_.push_back(normalizeColumn(c));
}

NormalizedTable::NormalizedTable(const Table& table, std::span<const ColumnTransform> transforms) : rows_(table.rows()) {
    columns_.reserve(table.columnCount());
    for (std::size_t c = 0; c < table.columnCount(); ++c) columns_.push_back(normalizeColumn(table.column(c), transforms[c]));
}

}  // namespace vol
