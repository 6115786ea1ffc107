#include "vol/data/memory_columns.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "vol/base/error.h"
#include "vol/base/text.h"
#include "vol/data/column_builder.h"
#include "vol/data/time.h"

namespace vol {

namespace {

[[noreturn]] void refuse(std::string_view where, const std::string& name, std::size_t row, const std::string& what) {
    throw InputError(fmt::format("{}: column {}, row {}: {}", shownText(where, 200), quotedText(name), row, what));
}

}  // namespace

Column numberColumn(std::string name, ColumnValues values, std::string_view where) {
    Column c;
    const std::size_t n = values.size();
    c.missing.resize(n);
    // The ordinal rule of column_builder: whole numbers, and the distinct ones while there are few.
    bool integers = true;
    std::size_t present = 0;
    double levels[kOrdinalMaxLevels + 1];
    std::size_t levelCount = 0;
    auto it = values.begin();
    for (std::size_t i = 0; i < n; ++i, ++it) {
        const double v = *it;
        if (v != v) {
            c.missing[i] = 1;
            continue;
        }
        if (!std::isfinite(v)) refuse(where, name, i, fmt::format("expected a finite number or NaN (missing), got {}", v));
        ++present;
        if (!integers) continue;
        if (v != std::floor(v)) {
            integers = false;
        } else if (levelCount <= kOrdinalMaxLevels && std::find(levels, levels + levelCount, v) == levels + levelCount) {
            levels[levelCount++] = v;
        }
    }
    c.name = std::move(name);
    c.kind = present > 0 && integers && isOrdinalLevels(levelCount, present) ? ColumnKind::Ordinal : ColumnKind::Quantitative;
    c.values = std::move(values);
    return c;
}

Column timeColumn(std::string name, ColumnValues seconds, std::string_view where) {
    Column c;
    const std::size_t n = seconds.size();
    c.missing.resize(n);
    auto it = seconds.begin();
    for (std::size_t i = 0; i < n; ++i, ++it) {
        const double v = *it;
        if (v != v) c.missing[i] = 1;
        else if (!isCalendarTime(v)) refuse(where, name, i, fmt::format("a time outside the years 1 to 9999 ({} s since 1970)", v));
    }
    c.name = std::move(name);
    c.kind = ColumnKind::Time;
    c.values = std::move(seconds);
    return c;
}

Column categoryColumn(std::string name, std::span<const std::int64_t> codes, std::vector<std::string> categories, std::string_view where) {
    std::vector<std::uint32_t> order(categories.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return categories[a] < categories[b]; });
    std::vector<double> newCode(categories.size());
    Column c;
    c.categories.reserve(categories.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        if (i > 0 && categories[order[i]] == categories[order[i - 1]])
            throw InputError(fmt::format("{}: column {}: the category {} is given twice", shownText(where, 200), quotedText(name),
                                         quotedText(categories[order[i]])));
        newCode[order[i]] = static_cast<double>(i);
    }
    for (std::uint32_t k : order) c.categories.push_back(std::move(categories[k]));
    std::vector<double> values(codes.size());
    c.missing.resize(codes.size());
    for (std::size_t i = 0; i < codes.size(); ++i) {
        const std::int64_t k = codes[i];
        if (k < 0) {
            values[i] = std::nan(""), c.missing[i] = 1;
        } else if (static_cast<std::size_t>(k) >= newCode.size()) {
            refuse(where, name, i, fmt::format("category code {} of {} categories", k, newCode.size()));
        } else {
            values[i] = newCode[static_cast<std::size_t>(k)];
        }
    }
    c.name = std::move(name);
    c.kind = ColumnKind::Nominal;
    c.values = std::move(values);
    return c;
}

}  // namespace vol
