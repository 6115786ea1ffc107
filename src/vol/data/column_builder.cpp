#include "vol/data/column_builder.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <limits>
#include <numeric>

#include "vol/base/error.h"
#include "vol/base/limits.h"

namespace vol {

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

bool equalsNoCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        char x = a[i], y = b[i];
        if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
        if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
        if (x != y) return false;
    }
    return true;
}

enum class NumberParse { NotNumber, Finite, NonFinite };

NumberParse parseNumber(std::string_view s, double& out) {
    if (s.empty()) return NumberParse::NotNumber;
    if (s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return NumberParse::NotNumber;
    // from_chars also accepts "inf", "infinity" and "nan": these are not data values here.
    const char c = s.front() == '-' && s.size() > 1 ? s[1] : s.front();
    const bool startsLikeNumber = (c >= '0' && c <= '9') || c == '.';
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    if (ptr != s.data() + s.size()) return NumberParse::NotNumber;
    if (ec == std::errc::result_out_of_range) {
        // from_chars reports underflow as out of range too, and leaves `out` unset either way:
        // ask strtod which it was. A tiny value is just zero; a huge one is not finite.
        out = std::strtod(std::string(s).c_str(), nullptr);
        return std::abs(out) < 1.0 ? (out = 0.0, NumberParse::Finite) : NumberParse::NonFinite;
    }
    if (ec != std::errc()) return NumberParse::NotNumber;
    if (!std::isfinite(out)) return NumberParse::NonFinite;
    return startsLikeNumber ? NumberParse::Finite : NumberParse::NotNumber;
}

}  // namespace

RowLimiter::RowLimiter(std::string where, std::size_t columns)
    : where_(std::move(where)), columns_(columns), maxRows_(resourceLimits().maxRows),
      checkEvery_(std::max<std::size_t>(1, (std::size_t{1} << 20) / std::max<std::size_t>(1, columns))), untilCheck_(checkEvery_) {}

void RowLimiter::check() {
    untilCheck_ = checkEvery_;
    if (rows_ > maxRows_)
        throw InputError(fmt::format("{}: more than {} rows (--max-rows {}); read fewer (LIMIT, --limit) or raise --max-rows",
                                     where_, maxRows_, maxRows_));
    // Each value costs a double and a missing flag; as a column grows its buffer may be copied into
    // one twice the size, so the next step can need as much again as the columns hold now.
    requireWithinMemoryBudget(static_cast<double>(rows_) * static_cast<double>(columns_) * (sizeof(double) + 1),
                              fmt::format("{}: {} rows of {} columns", where_, rows_, columns_),
                              "read fewer rows (LIMIT, --max-rows) or columns");
}

bool isMissingMarker(std::string_view text, bool exact) {
    if (!exact) text = trim(text);
    return text.empty() || equalsNoCase(text, "na") || equalsNoCase(text, "n/a") || equalsNoCase(text, "nan") ||
           equalsNoCase(text, "null");
}

void ColumnBuilder::addMissing() {
    values_.push_back(std::numeric_limits<double>::quiet_NaN());
    missing_.push_back(1);
}

ColumnBuilder::Result ColumnBuilder::addNumber(double value) {
    if (std::isnan(value)) {
        addMissing();
        return Result::Ok;
    }
    if (!std::isfinite(value)) return Result::NonFinite;
    if (nominal_) {
        addCategory(fmt::format("{}", value));
        return Result::Ok;
    }
    if (allIntegers_) {
        if (value != std::floor(value)) {
            allIntegers_ = false;
            levels_.clear();
        } else if (levels_.size() <= kOrdinalMaxLevels) {
            levels_.insert(value);
        }
    }
    values_.push_back(value);
    missing_.push_back(0);
    return Result::Ok;
}

ColumnBuilder::Result ColumnBuilder::addText(std::string_view text, bool exact) {
    if (isMissingMarker(text, exact)) {
        addMissing();
        return Result::Ok;
    }
    std::string_view t = exact ? text : trim(text);
    double v = 0.0;
    switch (parseNumber(t, v)) {
        case NumberParse::Finite: return addNumber(v);
        case NumberParse::NonFinite: return Result::NonFinite;
        case NumberParse::NotNumber: break;
    }
    if (!nominal_) becomeNominal();
    addCategory(t);
    return Result::Ok;
}

void ColumnBuilder::becomeNominal() {
    // Numbers seen so far become categories, written in shortest round-trip form.
    nominal_ = true;
    for (std::size_t i = 0; i < values_.size(); ++i) {
        if (missing_[i]) continue;
        std::string text = fmt::format("{}", values_[i]);
        auto [it, inserted] = codes_.try_emplace(text, static_cast<std::uint32_t>(categories_.size()));
        if (inserted) categories_.push_back(text);
        values_[i] = it->second;
    }
    levels_.clear();
}

void ColumnBuilder::addCategory(std::string_view text) {
    auto it = codes_.find(std::string(text));
    if (it == codes_.end()) {
        it = codes_.emplace(std::string(text), static_cast<std::uint32_t>(categories_.size())).first;
        categories_.emplace_back(text);
    }
    values_.push_back(it->second);
    missing_.push_back(0);
}

Column ColumnBuilder::finish() && {
    Column c;
    c.name = std::move(name_);
    if (nominal_) {
        c.kind = ColumnKind::Nominal;
        // Sort categories so codes do not depend on record order.
        std::vector<std::uint32_t> order(categories_.size());
        std::iota(order.begin(), order.end(), 0u);
        std::sort(order.begin(), order.end(),
                  [&](std::uint32_t a, std::uint32_t b) { return categories_[a] < categories_[b]; });
        std::vector<double> newCode(categories_.size());
        c.categories.reserve(categories_.size());
        for (std::size_t i = 0; i < order.size(); ++i) {
            newCode[order[i]] = static_cast<double>(i);
            c.categories.push_back(std::move(categories_[order[i]]));
        }
        for (std::size_t i = 0; i < values_.size(); ++i)
            if (!missing_[i]) values_[i] = newCode[static_cast<std::size_t>(values_[i])];
    } else if (allIntegers_ && levels_.size() >= 2 && levels_.size() <= kOrdinalMaxLevels) {
        c.kind = ColumnKind::Ordinal;
    } else {
        c.kind = ColumnKind::Quantitative;
    }
    c.values = std::move(values_);
    c.missing = std::move(missing_);
    return c;
}

}  // namespace vol
