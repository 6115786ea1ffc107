#include "column_text.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "vol/data/time.h"

namespace vol::viewer {

namespace {

// A number in at most four significant digits: 38.6, 3450, 0.1183, 1.2e+05.
std::string shortValue(double v) { return std::abs(v) >= 1e4 && std::abs(v) < 1e6 ? fmt::format("{:.0f}", v) : fmt::format("{:.4g}", v); }

// The unit a time column's range reads in: years when it spans years, else days, or minutes when its
// values carry a time of day.
TimeUnit rangeUnit(double lo, double hi, bool years) {
    if (years && hi - lo > 365.25 * 86400.0) return TimeUnit::Year;
    return std::max(timeUnitOf(lo), timeUnitOf(hi)) > TimeUnit::Day ? TimeUnit::Minute : TimeUnit::Day;
}

std::string valueRange(const Column& col, bool years) {
    const auto range = col.range();
    if (!range) return "all missing";
    if (col.kind == ColumnKind::Time) {
        const TimeUnit unit = rangeUnit(range->first, range->second, years);
        return formatDateTime(range->first, unit) + ".." + formatDateTime(range->second, unit);
    }
    if (col.kind == ColumnKind::Ordinal) return fmt::format("{:g}..{:g}", range->first, range->second);
    return shortValue(range->first) + ".." + shortValue(range->second);
}

}  // namespace

std::string columnSummary(const Column& col) {
    if (col.kind == ColumnKind::Nominal) return fmt::format("{} class{}", col.categories.size(), col.categories.size() == 1 ? "" : "es");
    return valueRange(col, true);
}

std::string columnDetail(const Column& col, std::size_t maxCategories) {
    std::string text = fmt::format("{}: {}, {} missing; ", col.name, kindName(col.kind), col.missingCount());
    if (col.kind != ColumnKind::Nominal) return text + valueRange(col, false);
    std::vector<std::size_t> counts(col.categories.size(), 0);
    for (std::size_t r = 0; r < col.size(); ++r) {
        if (col.isMissing(r)) continue;
        const double code = col.values[r];
        if (code >= 0 && code < static_cast<double>(counts.size())) ++counts[static_cast<std::size_t>(code)];
    }
    const std::size_t shown = std::min(maxCategories, counts.size());
    for (std::size_t k = 0; k < shown; ++k) text += fmt::format("{}{} {}", k ? ", " : "", col.categories[k], counts[k]);
    if (counts.size() > shown) text += fmt::format(", ... {} more", counts.size() - shown);
    if (counts.empty()) text += "no categories";
    return text;
}

}  // namespace vol::viewer
