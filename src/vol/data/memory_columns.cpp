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

namespace {

// numberColumn's rule over rows given piece by piece (rows in order): the missing flags, and the
// ordinal rule of column_builder (whole numbers, and the distinct ones while there are few).
class NumberScan {
public:
    NumberScan(std::string name, ColumnValues values) : values_(std::move(values)), name_(std::move(name)) { missing_.resize(values_.size()); }
    std::size_t rows() const { return values_.size(); }

    void add(std::size_t from, std::size_t to, std::string_view where) {
        auto it = values_.begin() + static_cast<std::ptrdiff_t>(from);
        for (std::size_t i = from; i < to; ++i, ++it) {
            const double v = *it;
            if (v != v) {
                missing_[i] = 1;
                continue;
            }
            if (!std::isfinite(v)) refuse(where, name_, i, fmt::format("expected a finite number or NaN (missing), got {}", v));
            ++present_;
            if (!integers_) continue;
            if (v != std::floor(v)) integers_ = false;
            else if (levelCount_ <= kOrdinalMaxLevels && std::find(levels_, levels_ + levelCount_, v) == levels_ + levelCount_) levels_[levelCount_++] = v;
        }
    }

    Column finish() && {
        Column c;
        c.name = std::move(name_);
        c.kind = present_ > 0 && integers_ && isOrdinalLevels(levelCount_, present_) ? ColumnKind::Ordinal : ColumnKind::Quantitative;
        c.values = std::move(values_);
        c.missing = std::move(missing_);
        return c;
    }

private:
    ColumnValues values_;
    std::string name_;
    std::vector<std::uint8_t> missing_;
    bool integers_ = true;
    std::size_t present_ = 0;
    double levels_[kOrdinalMaxLevels + 1];
    std::size_t levelCount_ = 0;
};

}  // namespace

Column numberColumn(std::string name, ColumnValues values, std::string_view where) {
    NumberScan scan(std::move(name), std::move(values));
    const std::size_t n = scan.rows();
    scan.add(0, n, where);
    return std::move(scan).finish();
}

std::vector<Column> numberColumns(std::vector<std::pair<std::string, ColumnValues>> columns, std::string_view where) {
    std::vector<NumberScan> scans;
    std::size_t rows = 0;
    for (auto& [name, values] : columns) {
        rows = std::max(rows, values.size());
        scans.emplace_back(std::move(name), std::move(values));
    }
    // Tiles of rows across every column: the columns of a row-major block (a DataFrame over a 2D
    // array) then read each cache line of a tile from the cache, not memory, once per column.
    constexpr std::size_t kTileRows = 2048;
    for (std::size_t from = 0; from < rows; from += kTileRows)
        for (NumberScan& s : scans) s.add(std::min(from, s.rows()), std::min(from + kTileRows, s.rows()), where);
    std::vector<Column> out;
    out.reserve(scans.size());
    for (NumberScan& s : scans) out.push_back(std::move(s).finish());
    return out;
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
