#include "vol/base/validate.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "vol/base/error.h"
#include "vol/base/text.h"

namespace vol {

namespace {
std::string fail(std::string* why, std::string message) {
    if (why) *why = std::move(message);
    return {};
}
}  // namespace

std::string describeRule(const NumberRule& r) {
    if (r.integer) return fmt::format("a whole number in {}..{}", r.lo, r.hi);
    return fmt::format("a finite number in [{}, {}]", r.lo, r.hi);
}

std::optional<double> parseNumber(std::string_view text, const NumberRule& rule, std::string* why) {
    const auto expected = [&](std::string_view problem) {
        fail(why, fmt::format("expected {}, got {}{}", describeRule(rule), quotedText(text), problem));
        return std::nullopt;
    };
    std::string_view t = text;
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    if (t.empty()) return expected("");
    // Digits, a point, an exponent: from_chars alone would also take "inf", "nan" and "nan(...)".
    const char first = t.front() == '-' && t.size() > 1 ? t[1] : t.front();
    if (!((first >= '0' && first <= '9') || first == '.')) return expected(" (not a number)");
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ptr != t.data() + t.size()) return expected(" (not a number)");
    if (ec == std::errc::result_out_of_range) {
        // from_chars leaves v unset: a tiny value underflows to zero, a huge one is out of range
        if (std::abs(std::strtod(std::string(t).c_str(), nullptr)) >= 1.0) return expected(" (out of range)");
        v = 0.0;
    } else if (ec != std::errc()) {
        return expected(" (not a number)");
    }
    if (!std::isfinite(v)) return expected(" (not finite)");
    if (v < rule.lo || v > rule.hi) return expected(" (out of range)");
    if (rule.integer && v != std::floor(v)) return expected(" (not a whole number)");
    return v;
}

double requireNumber(std::string_view what, std::string_view text, const NumberRule& rule) {
    std::string why;
    const auto v = parseNumber(text, rule, &why);
    if (!v) throw InputError(fmt::format("{}: {}", what, why));
    return *v;
}

double requireInRange(std::string_view what, double value, const NumberRule& rule) {
    if (!std::isfinite(value) || value < rule.lo || value > rule.hi || (rule.integer && value != std::floor(value)))
        throw InputError(fmt::format("{}: expected {}, got {}", what, describeRule(rule), value));
    return value;
}

std::optional<unsigned long long> parseCount(std::string_view text, unsigned long long max, std::string* why) {
    const auto expected = [&](std::string_view problem) {
        const std::string range = max == std::numeric_limits<unsigned long long>::max() ? std::string("0 or more")
                                                                                          : fmt::format("in 0..{}", max);
        fail(why, fmt::format("expected a whole number {}, got {}{}", range, quotedText(text), problem));
        return std::nullopt;
    };
    if (text.empty()) return expected("");
    if (text.front() == '-') return expected(" (negative)");
    for (char c : text)
        if (c < '0' || c > '9') return expected(" (not a whole number)");
    unsigned long long v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec == std::errc::result_out_of_range || v > max) return expected(" (too large)");
    if (ec != std::errc() || ptr != text.data() + text.size()) return expected(" (not a whole number)");
    return v;
}

}  // namespace vol
