#include "vol/data/column_builder.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <numeric>
#include <string>

#include "vol/base/error.h"
#include "vol/base/limits.h"
#include "vol/base/text.h"
#include "vol/data/time.h"

namespace vol {

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

bool equalsNoCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (lower(a[i]) != lower(b[i])) return false;
    return true;
}

bool containsNoCase(std::string_view text, std::string_view part) {
    if (part.size() > text.size()) return false;
    for (std::size_t i = 0; i + part.size() <= text.size(); ++i)
        if (equalsNoCase(text.substr(i, part.size()), part)) return true;
    return false;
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

// The text a number is written back as (Column::rawText): shortest round-trip form.
std::string numberText(double v) { return fmt::format("{}", v); }

// Whether `t` is how numberText writes the number it spells, seen from its characters where they
// settle it: Yes for an optional '-', an integer part without leading zeros, an optional fraction
// that does not end in 0, no exponent, at most 15 significant digits (so no shorter text names the
// same double) and a magnitude from 1e-4 up (written without an exponent); No for what numberText
// never writes (a '+', 'E', leading zeros, a fraction or mantissa ending in 0, "5.", an exponent
// in -4..15, where it writes the digits out); Unsure otherwise, to be formatted and compared.
enum class Canonical { Yes, No, Unsure };

Canonical canonicalForm(std::string_view t) {
    std::size_t i = 0;
    if (i < t.size() && t[i] == '+') return Canonical::No;
    if (i < t.size() && t[i] == '-') ++i;
    const std::size_t intStart = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    const std::size_t intDigits = i - intStart;
    if (intDigits > 1 && t[intStart] == '0') return Canonical::No;
    if (intDigits == 0) return t.substr(intStart).starts_with('.') ? Canonical::No : Canonical::Unsure;  // ".5"
    const bool zeroInt = t[intStart] == '0';
    std::size_t significant = zeroInt ? 0 : intDigits, leadingZeros = 0;
    if (i < t.size() && t[i] == '.') {
        const std::size_t fracStart = ++i;
        while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
        if (i == fracStart || t[i - 1] == '0') return Canonical::No;  // "5." or "1.50", "1.50e3"
        if (zeroInt)
            while (t[fracStart + leadingZeros] == '0') ++leadingZeros;
        significant += (i - fracStart) - leadingZeros;
    }
    if (i < t.size()) {
        if (t[i] == 'E') return Canonical::No;
        if (t[i] != 'e') return Canonical::Unsure;
        int exponent = 0;
        std::string_view e = t.substr(i + 1);
        if (!e.empty() && e.front() == '+') e.remove_prefix(1);
        const auto [p, ec] = std::from_chars(e.data(), e.data() + e.size(), exponent);
        if (ec == std::errc() && p == e.data() + e.size() && exponent >= -4 && exponent < 16) return Canonical::No;
        return Canonical::Unsure;
    }
    if (intStart == 1 && zeroInt && significant == 0) return Canonical::Unsure;  // "-0", "-0.0..."
    return significant <= 15 && leadingZeros <= 3 ? Canonical::Yes : Canonical::Unsure;
}

std::string dateText(double seconds) { return formatDateTime(seconds, timeUnitOf(seconds)); }

constexpr const char* kKindNames = "quantitative, ordinal, nominal, time";

}  // namespace

std::optional<ColumnKind> parseKindName(std::string_view name) {
    for (ColumnKind k : {ColumnKind::Quantitative, ColumnKind::Ordinal, ColumnKind::Nominal, ColumnKind::Time})
        if (kindName(k) == name) return k;
    return std::nullopt;
}

std::vector<KindOverride> parseKindOverrides(std::span<const std::string> texts) {
    std::vector<KindOverride> out;
    std::map<std::string, std::string> seen;  // column -> the flag that named it
    for (const std::string& s : texts) {
        const std::string flag = fmt::format("--kind {}", shownText(s));
        const auto eq = s.rfind('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
            throw InputError(fmt::format("{}: expected COLUMN=KIND, KIND one of {}", flag, kKindNames));
        const std::string column = s.substr(0, eq), kind = s.substr(eq + 1);
        const auto k = parseKindName(kind);
        if (!k) throw InputError(fmt::format("{}: unknown kind {}; kinds: {}", flag, quotedText(kind), kKindNames));
        if (auto [it, inserted] = seen.emplace(column, flag); !inserted)
            throw InputError(fmt::format("{}: column {} is given a kind twice (also {})", flag, quotedText(column), it->second));
        out.push_back({column, *k, flag});
    }
    return out;
}

std::vector<const KindOverride*> matchKindOverrides(std::span<const KindOverride> overrides, std::span<const std::string> names,
                                                    std::string_view source) {
    std::vector<const KindOverride*> out(names.size(), nullptr);
    for (const KindOverride& o : overrides) {
        const auto it = std::find(names.begin(), names.end(), o.column);
        if (it == names.end()) {
            constexpr std::size_t kListed = 20;
            std::string list;
            for (std::size_t i = 0; i < std::min(kListed, names.size()); ++i) list += (i ? ", " : "") + shownText(names[i]);
            if (names.size() > kListed) list += fmt::format(", ... ({} more)", names.size() - kListed);
            throw InputError(fmt::format("{}: no column {} in {}; columns: {}", o.flag, quotedText(o.column), shownText(source, 256),
                                         list.empty() ? std::string("(none)") : list));
        }
        out[static_cast<std::size_t>(it - names.begin())] = &o;
    }
    return out;
}

DeclaredType sqliteDeclaredType(const char* declared) {
    if (!declared) return DeclaredType::None;
    const std::string_view t(declared);
    if (containsNoCase(t, "INT")) return DeclaredType::Integer;
    if (containsNoCase(t, "CHAR") || containsNoCase(t, "CLOB") || containsNoCase(t, "TEXT")) return DeclaredType::Text;
    if (containsNoCase(t, "BLOB") || t.empty()) return DeclaredType::None;
    if (containsNoCase(t, "REAL") || containsNoCase(t, "FLOA") || containsNoCase(t, "DOUB")) return DeclaredType::Real;
    return DeclaredType::None;  // NUMERIC affinity (NUMERIC, DECIMAL, BOOLEAN, DATE, ...): what the values say
}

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
    // The markers are at most 4 characters long: a longer text with no blanks around it is a value.
    const auto blank = [](char c) { return c == ' ' || c == '\t'; };
    if (text.size() > 4 && (exact || (!blank(text.front()) && !blank(text.back())))) return false;
    if (!exact) text = trim(text);
    return text.empty() || equalsNoCase(text, "na") || equalsNoCase(text, "n/a") || equalsNoCase(text, "nan") ||
           equalsNoCase(text, "null");
}

ColumnBuilder::ColumnBuilder(std::string name, ColumnOptions options) : name_(std::move(name)), options_(options) {
    if (options_.forced && options_.forced->kind == ColumnKind::Nominal) mode_ = Mode::Text;
}

bool ColumnBuilder::wantsText() const {
    return options_.forced ? options_.forced->kind == ColumnKind::Nominal : options_.declared == DeclaredType::Text;
}

void ColumnBuilder::addMissing() {
    values_.push_back(std::numeric_limits<double>::quiet_NaN());
    missing_.push_back(1);
}

ColumnBuilder::Result ColumnBuilder::mismatch(std::string_view expected, std::string_view got) {
    error_ = fmt::format("expected {} for {}, got {}", expected, options_.forced->flag, quotedText(got));
    return Result::Mismatch;
}

void ColumnBuilder::pushValue(double value) {
    values_.push_back(value);
    missing_.push_back(0);
    ++present_;
}

void ColumnBuilder::keepOriginal(std::string_view text, std::string_view canonical) {
    if (options_.forced || text.empty() || text == canonical) return;
    originalText_.append(text);
    originalRows_.push_back(values_.size());
    originalEnds_.push_back(originalText_.size());
}

void ColumnBuilder::pushNumber(double value, std::string_view text) {
    if (!text.empty() && !options_.forced) {
        switch (canonicalForm(text)) {
            case Canonical::Yes: break;
            case Canonical::No: keepOriginal(text, {}); break;
            case Canonical::Unsure: {
                char buffer[64];  // the shortest round-trip form of a double fits in 24 characters
                const auto end = fmt::format_to_n(buffer, sizeof buffer, "{}", value);
                keepOriginal(text, std::string_view(buffer, std::min(end.size, sizeof buffer)));
                break;
            }
        }
    }
    if (allIntegers_) {
        if (value != std::floor(value)) {
            allIntegers_ = false;
            levels_.clear();
        } else if (levels_.size() <= kOrdinalMaxLevels) {
            levels_.insert(value);
        }
    }
    mode_ = Mode::Number;
    pushValue(value);
}

void ColumnBuilder::pushDate(double seconds, std::string_view text) {
    keepOriginal(text, dateText(seconds));
    mode_ = Mode::Date;
    pushValue(seconds);
}

ColumnBuilder::Result ColumnBuilder::addForcedNumber(double value, std::string_view text) {
    switch (options_.forced->kind) {
        case ColumnKind::Nominal: addCategory(text.empty() ? numberText(value) : std::string(text)); return Result::Ok;
        case ColumnKind::Ordinal:
            if (value != std::floor(value)) return mismatch("a whole number", text.empty() ? numberText(value) : std::string(text));
            pushValue(value);
            return Result::Ok;
        case ColumnKind::Time: {
            const double seconds = timeFromNumber(value);
            if (!isCalendarTime(seconds))
                return mismatch("a date, a year or seconds since 1970 within the years 1 to 9999",
                                text.empty() ? numberText(value) : std::string(text));
            pushValue(seconds);
            return Result::Ok;
        }
        case ColumnKind::Quantitative: pushValue(value); return Result::Ok;
    }
    return Result::Ok;
}

ColumnBuilder::Result ColumnBuilder::addForced(std::string_view t) {
    const ColumnKind kind = options_.forced->kind;
    if (kind == ColumnKind::Nominal) {
        addCategory(t);
        return Result::Ok;
    }
    if (kind == ColumnKind::Time)
        if (auto seconds = parseDateTime(t)) {
            pushValue(*seconds);
            return Result::Ok;
        }
    double v = 0.0;
    switch (parseNumber(t, v)) {
        case NumberParse::Finite: return addForcedNumber(v, t);
        case NumberParse::NonFinite: return Result::NonFinite;
        case NumberParse::NotNumber: break;
    }
    return mismatch(kind == ColumnKind::Time      ? "a date, a year or seconds since 1970"
                    : kind == ColumnKind::Ordinal ? "a whole number"
                                                  : "a number",
                    t);
}

ColumnBuilder::Result ColumnBuilder::addNumber(double value) {
    if (std::isnan(value)) {
        addMissing();
        return Result::Ok;
    }
    if (!std::isfinite(value)) return Result::NonFinite;
    if (options_.forced) return addForcedNumber(value, {});
    if (options_.declared == DeclaredType::Text || mode_ == Mode::Date) becomeText();
    if (mode_ == Mode::Text) {
        addCategory(numberText(value));
        return Result::Ok;
    }
    pushNumber(value, {});
    return Result::Ok;
}

ColumnBuilder::Result ColumnBuilder::addText(std::string_view text, bool exact) {
    if (isMissingMarker(text, exact)) {
        addMissing();
        return Result::Ok;
    }
    const std::string_view t = exact ? text : trim(text);
    if (options_.forced) return addForced(t);
    if (options_.declared != DeclaredType::Text) {
        double v = 0.0;
        switch (parseNumber(t, v)) {
            case NumberParse::Finite:
                if (mode_ == Mode::Empty || mode_ == Mode::Number) {
                    pushNumber(v, t);
                    return Result::Ok;
                }
                break;  // a number among dates or text: text
            case NumberParse::NonFinite:
                // Among text or dates it is text, as a number there is; among numbers an error where it
                // stands; before any value the column's other values decide (deferNonFinite).
                if (mode_ == Mode::Text || mode_ == Mode::Date) break;
                if (mode_ == Mode::Number) return Result::NonFinite;
                return deferNonFinite(t);
            case NumberParse::NotNumber: break;
        }
    }
    // A date after an infinite number (deferred): text, as an infinite number among dates is.
    if ((mode_ == Mode::Empty && pendingRows_.empty()) || mode_ == Mode::Date)
        if (auto seconds = parseDateTime(t)) {
            pushDate(*seconds, t);
            return Result::Ok;
        }
    becomeText();
    addCategory(t);
    return Result::Ok;
}

ColumnBuilder::Result ColumnBuilder::deferNonFinite(std::string_view text) {
    // Kept as an original text (never equal to a canonical form), so becomeText() finds it.
    originalText_.append(text);
    originalRows_.push_back(values_.size());
    originalEnds_.push_back(originalText_.size());
    if (pendingRows_.empty()) pendingText_ = std::string(text);
    pendingRows_.push_back(values_.size());
    addMissing();
    return pendingRows_.size() == 1 ? Result::Deferred : Result::Ok;
}

void ColumnBuilder::becomeText() {
    if (mode_ == Mode::Text) return;
    for (std::size_t row : pendingRows_) missing_[row] = 0;  // categories from here on
    present_ += pendingRows_.size();
    pendingRows_.clear();
    // The values so far become categories, each written as it was read.
    const bool dates = mode_ == Mode::Date;
    mode_ = Mode::Text;
    std::size_t next = 0;  // the next kept original
    for (std::size_t i = 0; i < values_.size(); ++i) {
        if (missing_[i]) continue;
        std::string text;
        if (next < originalRows_.size() && originalRows_[next] == i) {
            const std::size_t begin = next == 0 ? 0 : originalEnds_[next - 1];
            text = originalText_.substr(begin, originalEnds_[next] - begin);
            ++next;
        } else {
            text = dates ? dateText(values_[i]) : numberText(values_[i]);
        }
        auto [it, inserted] = codes_.try_emplace(text, static_cast<std::uint32_t>(categories_.size()));
        if (inserted) categories_.push_back(text);
        values_[i] = it->second;
    }
    levels_.clear();
    originalRows_ = {}, originalEnds_ = {}, originalText_ = {};
}

void ColumnBuilder::addCategory(std::string_view text) {
    auto it = codes_.find(std::string(text));
    if (it == codes_.end()) {
        it = codes_.emplace(std::string(text), static_cast<std::uint32_t>(categories_.size())).first;
        categories_.emplace_back(text);
    }
    values_.push_back(it->second);
    missing_.push_back(0);
    ++present_;
}

Column ColumnBuilder::finish() && {
    Column c;
    c.name = std::move(name_);
    if (mode_ == Mode::Text || (mode_ == Mode::Empty && options_.declared == DeclaredType::Text && !options_.forced)) {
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
    } else if (options_.forced) {
        c.kind = options_.forced->kind;
    } else if (mode_ == Mode::Date) {
        c.kind = ColumnKind::Time;
    } else if (options_.declared != DeclaredType::Real && allIntegers_ && isOrdinalLevels(levels_.size(), present_)) {
        c.kind = ColumnKind::Ordinal;
    } else {
        c.kind = ColumnKind::Quantitative;
    }
    c.values = std::move(values_);
    c.missing = std::move(missing_);
    return c;
}

void checkDistinctColumnNames(const std::vector<std::string>& names, std::string_view where) {
    std::unordered_map<std::string_view, std::size_t> seen;
    for (std::size_t c = 0; c < names.size(); ++c)
        if (auto [it, added] = seen.try_emplace(names[c], c); !added)
            throw InputError(fmt::format("{}: column {}: duplicate column name {} (also column {}); give each column its own name (AS)",
                                         shownText(where, 256), c + 1, quotedText(names[c]), it->second + 1));
}

void refuseUnresolvedNonFinite(const std::vector<ColumnBuilder>& builders, const std::vector<std::string>& names, std::string_view where) {
    for (std::size_t c = 0; c < builders.size(); ++c)
        if (auto u = builders[c].unresolvedNonFinite())
            throw InputError(fmt::format("{}: row {}, column {}: expected a finite number or NULL, got {}", where, u->row + 1,
                                         quotedText(names[c]), quotedText(u->text)));
}

}  // namespace vol
