#include "vol/data/scale.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include "vol/base/error.h"
#include "vol/base/text.h"
#include "vol/data/time.h"

namespace vol {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::string_view scaleName(ScaleKind kind) {
    switch (kind) {
        case ScaleKind::Linear: return "linear";
        case ScaleKind::Log: return "log";
        case ScaleKind::Sqrt: return "sqrt";
        case ScaleKind::Rank: return "rank";
    }
    return "?";
}

std::optional<ScaleKind> parseScale(std::string_view name) {
    for (ScaleKind k : {ScaleKind::Linear, ScaleKind::Log, ScaleKind::Sqrt, ScaleKind::Rank})
        if (scaleName(k) == name) return k;
    return std::nullopt;
}

ColumnTransform::ColumnTransform(const Column& column, const ColumnScale& scale) : kind_(scale.kind), invert_(scale.invert) {
    if (column.kind == ColumnKind::Nominal && kind_ != ScaleKind::Linear)
        throw InputError(fmt::format("--scale {}={}: {} is nominal (categories have no {} scale)", shownText(column.name),
                                     scaleName(kind_), quotedText(column.name), scaleName(kind_)));
    if (column.kind == ColumnKind::Nominal) {
        lo_ = 0;
        hi_ = column.categories.empty() ? 0.0 : static_cast<double>(column.categories.size() - 1);
    } else if (auto r = column.range()) {
        lo_ = r->first, hi_ = r->second;
    }
    if (scale.lo) lo_ = *scale.lo;
    if (scale.hi) hi_ = *scale.hi;
    if ((scale.lo || scale.hi) && !(hi_ > lo_))
        throw InputError(fmt::format("--range {}: the low end must be below the high end (got {} and {})", shownText(column.name), lo_, hi_));
    if (kind_ == ScaleKind::Log || kind_ == ScaleKind::Sqrt) {
        std::size_t bad = 0;
        const bool log = kind_ == ScaleKind::Log;
        for (std::size_t i = 0; i < column.size(); ++i)
            if (!column.missing[i] && (log ? !(column.values[i] > 0) : !(column.values[i] >= 0))) ++bad;
        if (bad || (log ? !(lo_ > 0) : !(lo_ >= 0)))
            throw InputError(fmt::format("--scale {}={}: {} has {} {} {} (a {} scale needs {}); try --scale \"{}=rank\"",
                                         shownText(column.name), scaleName(kind_), quotedText(column.name), bad, bad == 1 ? "value" : "values",
                                         log ? "<= 0" : "< 0", scaleName(kind_), log ? "values > 0" : "values >= 0", shownText(column.name)));
    }
    if (kind_ == ScaleKind::Rank) {
        for (std::size_t i = 0; i < column.size(); ++i)
            if (!column.missing[i] && column.values[i] >= lo_ && column.values[i] <= hi_) sorted_.push_back(column.values[i]);
        std::sort(sorted_.begin(), sorted_.end());
    }
    flo_ = forward(lo_);
    fhi_ = forward(hi_);
}

double ColumnTransform::forward(double v) const {
    switch (kind_) {
        case ScaleKind::Linear: return v;
        case ScaleKind::Log: return std::log10(v);
        case ScaleKind::Sqrt: return std::sqrt(v);
        case ScaleKind::Rank: {
            if (sorted_.empty()) return 0;
            // the mean rank of the values equal to v (0-based), interpolated between neighbours
            const auto lo = std::lower_bound(sorted_.begin(), sorted_.end(), v);
            const auto hi = std::upper_bound(sorted_.begin(), sorted_.end(), v);
            const double a = static_cast<double>(lo - sorted_.begin()), b = static_cast<double>(hi - sorted_.begin());
            if (hi > lo) return 0.5 * (a + b - 1);
            // v not present: between the ranks of its neighbours
            if (lo == sorted_.begin()) return 0;
            if (lo == sorted_.end()) return static_cast<double>(sorted_.size() - 1);
            const double x0 = *(lo - 1), x1 = *lo;
            return a - 1 + (v - x0) / (x1 - x0);
        }
    }
    return v;
}

double ColumnTransform::toUnit(double value) const {
    if (std::isnan(value)) return kNaN;
    if (value < lo_ || value > hi_) return constant() && value == lo_ ? 0.5 : kNaN;
    if (constant()) return 0.5;
    // In halves: the width of -1e308..1e308 overflows a double, half of it does not.
    const double halfSpan = 0.5 * fhi_ - 0.5 * flo_;
    double t = halfSpan > 0 ? (0.5 * forward(value) - 0.5 * flo_) / halfSpan : 0.5;
    t = std::clamp(t, 0.0, 1.0);
    return invert_ ? 1.0 - t : t;
}

double ColumnTransform::fromUnit(double t) const {
    if (invert_) t = 1.0 - t;
    if (constant()) return lo_;
    const double f = (1.0 - t) * flo_ + t * fhi_;  // no width that could overflow
    // in the range: pow(10, log10(hi)) may round past hi, where toUnit has no t
    switch (kind_) {
        case ScaleKind::Linear: return std::clamp(f, lo_, hi_);
        case ScaleKind::Log: return std::clamp(std::pow(10.0, f), lo_, hi_);
        case ScaleKind::Sqrt: return std::clamp(f * f, lo_, hi_);
        case ScaleKind::Rank: {
            if (sorted_.empty()) return lo_;
            const double r = std::clamp(f, 0.0, static_cast<double>(sorted_.size() - 1));
            const auto k = static_cast<std::size_t>(std::floor(r));
            if (k + 1 >= sorted_.size()) return sorted_.back();
            return sorted_[k] + (r - static_cast<double>(k)) * (sorted_[k + 1] - sorted_[k]);
        }
    }
    return f;
}

std::vector<float> normalizeColumn(const Column& column, const ColumnTransform& transform) {
    std::vector<float> out(column.size(), std::numeric_limits<float>::quiet_NaN());
    for (std::size_t i = 0; i < column.size(); ++i)
        if (!column.missing[i]) out[i] = static_cast<float>(transform.toUnit(column.values[i]));
    return out;
}

namespace {

std::size_t findColumn(const Table& table, std::string_view name, std::string_view flag, std::string_view whole) {
    if (auto i = table.find(name)) return *i;
    std::string names;
    for (const std::string& n : table.columnNames()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(fmt::format("{} {}: no column {} in {}; columns: {}", flag, shownText(whole), quotedText(name), shownText(table.source(), 256),
                                 shownText(names, 300)));
}

std::optional<double> parseBound(const Column& column, std::string_view text) {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    if (text.empty()) return std::nullopt;
    if (column.kind == ColumnKind::Time)
        if (auto t = parseDateTime(text)) return t;
    double v = 0;
    const char* b = text.data() + (text.front() == '+' ? 1 : 0);
    auto [p, ec] = std::from_chars(b, text.data() + text.size(), v);
    if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
    // On a time column a number is read as --kind reads it: 2020 is the year; it must lie in the calendar.
    if (column.kind != ColumnKind::Time) return v;
    const double t = timeFromNumber(v);
    if (!isCalendarTime(t)) return std::nullopt;
    return t;
}

// LO,HI split at the comma that leaves two bounds: dates may hold commas of their own
// ("Jan 1, 2020,Jan 1, 2022"). nullopt when no comma does.
std::optional<std::pair<double, double>> parseBounds(const Column& column, std::string_view value) {
    for (std::size_t comma = value.find(','); comma != std::string_view::npos; comma = value.find(',', comma + 1)) {
        const auto lo = parseBound(column, value.substr(0, comma)), hi = parseBound(column, value.substr(comma + 1));
        if (lo && hi) return std::pair{*lo, *hi};
    }
    return std::nullopt;
}

}  // namespace

std::vector<ColumnScale> resolveScales(const Table& table, std::span<const std::string> scales,
                                       std::span<const std::string> inverted, std::span<const std::string> ranges) {
    std::vector<ColumnScale> out(table.columnCount());
    std::map<std::size_t, std::string> seenScale, seenRange;
    for (const std::string& s : scales) {
        const auto eq = s.rfind('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(fmt::format("--scale {}: expected COLUMN=linear|log|sqrt|rank", shownText(s)));
        const std::size_t c = findColumn(table, std::string_view(s).substr(0, eq), "--scale", s);
        const auto kind = parseScale(std::string_view(s).substr(eq + 1));
        if (!kind) throw InputError(fmt::format("--scale {}: unknown scale {}; scales: linear, log, sqrt, rank", shownText(s), quotedText(s.substr(eq + 1))));
        if (!seenScale.emplace(c, s).second)
            throw InputError(fmt::format("--scale {}: column {} given a scale twice", shownText(s), quotedText(table.column(c).name)));
        out[c].kind = *kind;
    }
    for (const std::string& name : inverted) {
        const std::size_t c = findColumn(table, name, "--invert", name);
        out[c].invert = true;
    }
    for (const std::string& s : ranges) {
        const auto eq = s.rfind('=');
        if (eq == std::string::npos || eq == 0) throw InputError(fmt::format("--range {}: expected COLUMN=LO,HI", shownText(s)));
        const std::size_t c = findColumn(table, std::string_view(s).substr(0, eq), "--range", s);
        const Column& col = table.column(c);
        if (col.kind == ColumnKind::Nominal)
            throw InputError(fmt::format("--range {}: {} is nominal (it has no numeric range)", shownText(s), quotedText(col.name)));
        const std::string_view value = std::string_view(s).substr(eq + 1);
        if (value.find(',') == std::string_view::npos) throw InputError(fmt::format("--range {}: expected COLUMN=LO,HI", shownText(s)));
        const auto bounds = parseBounds(col, value);
        if (!bounds)
            throw InputError(fmt::format("--range {}: expected two numbers{} LO,HI", shownText(s),
                                         col.kind == ColumnKind::Time ? " or dates (a year, a date, or seconds since 1970 within the years 1 to 9999)" : ""));
        if (!(bounds->second > bounds->first)) throw InputError(fmt::format("--range {}: LO must be below HI", shownText(s)));
        if (!seenRange.emplace(c, s).second)
            throw InputError(fmt::format("--range {}: column {} given a range twice", shownText(s), quotedText(col.name)));
        out[c].lo = bounds->first, out[c].hi = bounds->second;
    }
    return out;
}

}  // namespace vol
