#include "vol/data/table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "vol/base/assert.h"
#include "vol/data/time.h"

namespace vol {

std::string_view kindName(ColumnKind kind) {
    switch (kind) {
        case ColumnKind::Quantitative: return "quantitative";
        case ColumnKind::Ordinal: return "ordinal";
        case ColumnKind::Nominal: return "nominal";
        case ColumnKind::Time: return "time";
    }
    return "?";
}

std::size_t Column::missingCount() const {
    return static_cast<std::size_t>(std::count(missing.begin(), missing.end(), std::uint8_t{1}));
}

std::string Column::rawText(std::size_t row) const {
    if (missing[row]) return {};
    if (kind == ColumnKind::Nominal) return categories[static_cast<std::size_t>(values[row])];
    if (kind == ColumnKind::Time) return formatDateTime(values[row], timeUnitOf(values[row]));
    return fmt::format("{}", values[row]);
}

std::optional<std::pair<double, double>> Column::range() const {
    std::optional<std::pair<double, double>> r;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (missing[i]) continue;
        double v = values[i];
        if (!r) r = std::pair{v, v};
        else r = std::pair{std::min(r->first, v), std::max(r->second, v)};
    }
    return r;
}

Table::Table(std::string source, std::vector<Column> columns)
    : source_(std::move(source)), columns_(std::move(columns)) {
    rows_ = columns_.empty() ? 0 : columns_.front().size();
    for (const Column& c : columns_) {
        VOL_ASSERT(c.size() == rows_ && c.missing.size() == rows_, "Table(): columns of unequal length");
    }
}

std::optional<std::size_t> Table::find(std::string_view name) const {
    for (std::size_t i = 0; i < columns_.size(); ++i)
        if (columns_[i].name == name) return i;
    return std::nullopt;
}

std::vector<std::string> Table::columnNames() const {
    std::vector<std::string> names;
    names.reserve(columns_.size());
    for (const Column& c : columns_) names.push_back(c.name);
    return names;
}

}  // namespace vol
