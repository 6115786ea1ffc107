#include "vol/scene/overlay/ticks.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "vol/data/time.h"

namespace vol {

namespace {

// A nice step (1, 2 or 5 times a power of ten) giving about `target` intervals from lo to hi. The span
// is taken in halves, so a range of -1e308..1e308 (whose width overflows a double) still has a step.
double niceStep(double lo, double hi, int target) {
    const double raw = (0.5 * hi - 0.5 * lo) / (0.5 * std::max(1, target));
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / p;
    return (m < 1.4 ? 1.0 : m < 2.8 ? 2.0 : m < 6.0 ? 5.0 : 10.0) * p;
}

std::string withCommas(const std::string& digits) {
    // digits: an optional '-' then the integer part, then an optional fraction
    const std::size_t start = !digits.empty() && digits.front() == '-' ? 1 : 0;
    std::size_t end = digits.find('.');
    if (end == std::string::npos) end = digits.size();
    std::string out = digits.substr(0, start);
    for (std::size_t i = start; i < end; ++i) {
        out += digits[i];
        const std::size_t left = end - i - 1;
        if (left > 0 && left % 3 == 0) out += ',';
    }
    return out + digits.substr(end);
}

// Superscript digits for powers of ten on log axes.
std::string superscript(int n) {
    static constexpr std::array<const char*, 10> kDigits{"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                                         "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
    std::string s = n < 0 ? "\u207b" : "";
    for (char c : std::to_string(std::abs(n))) s += kDigits[static_cast<std::size_t>(c - '0')];
    return s;
}

void place(std::vector<Tick>& ticks, const ColumnTransform& t) {
    for (Tick& k : ticks) k.position = static_cast<float>(t.toUnit(k.value));
    std::erase_if(ticks, [](const Tick& k) { return std::isnan(k.position); });
    std::sort(ticks.begin(), ticks.end(), [](const Tick& a, const Tick& b) { return a.position < b.position; });
}

std::vector<Tick> linearTicks(double lo, double hi, int target, bool integers) {
    std::vector<Tick> out;
    double step = niceStep(lo, hi, target);
    if (integers) step = std::max(1.0, std::round(step));
    // k * step, written as k / (1 / step) below 1 so that 3 steps of 0.1 are 0.3, not 0.30000000000000004
    const double inverse = step < 1 ? std::round(1 / step) : 0;
    auto at = [&](double k) { return inverse > 0 ? k / inverse : k * step; };
    const double k0 = std::ceil(lo / step - 1e-9);
    for (int i = 0; i < 1000; ++i) {
        double v = at(k0 + i);
        if (v > hi + step * 1e-9) break;
        if (std::abs(v) < step * 1e-9) v = 0;  // no "-0"
        out.push_back({v, formatTickNumber(v, step), 0});
    }
    return out;
}

std::vector<Tick> logTicks(double lo, double hi, int target) {
    const int e0 = static_cast<int>(std::ceil(std::log10(lo) - 1e-9)), e1 = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
    std::vector<Tick> out;
    if (e1 - e0 + 1 < 2) {
        // Within about a decade: plain numbers at 1, 2 and 5 (or every digit) times a power of ten,
        // which spread evenly along a log axis where steps of one size would crowd at its top.
        for (const std::vector<double>& ms : {std::vector<double>{1, 2, 5}, std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}}) {
            out.clear();
            for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= e1; ++e)
                for (double m : ms) {
                    const double v = m * std::pow(10.0, e);
                    if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) out.push_back({v, formatTickNumber(v, v), 0});
                }
            if (out.size() >= 3) return out;
        }
        return linearTicks(lo, hi, target, false);  // a narrow range: steps of one size
    }
    const int stride = std::max(1, (e1 - e0 + target - 1) / target);
    for (int e = e0; e <= e1; e += stride) {
        const double v = std::pow(10.0, e);
        out.push_back({v, e >= 0 && e <= 3 ? fmt::format("{}", static_cast<long long>(v)) : "10" + superscript(e), 0});
        if (e1 - e0 + 1 <= 2 && stride == 1)  // two decades: 2 and 5 between powers as well
            for (double m : {2.0, 5.0})
                if (m * v >= lo && m * v <= hi) out.push_back({m * v, formatTickNumber(m * v, m * v), 0});
    }
    return out;
}

// Time steps: seconds, minutes, hours, days, months or years, about target intervals.
std::vector<Tick> timeTicks(double lo, double hi, int target) {
    struct Step {
        double seconds;  // approximate length
        TimeUnit unit;   // what the step counts
        int count;
    };
    static constexpr Step kSteps[] = {
        {1, TimeUnit::Second, 1},          {5, TimeUnit::Second, 5},         {15, TimeUnit::Second, 15},
        {30, TimeUnit::Second, 30},        {60, TimeUnit::Minute, 1},        {300, TimeUnit::Minute, 5},
        {900, TimeUnit::Minute, 15},       {1800, TimeUnit::Minute, 30},     {3600, TimeUnit::Hour, 1},
        {3 * 3600, TimeUnit::Hour, 3},     {6 * 3600, TimeUnit::Hour, 6},    {12 * 3600, TimeUnit::Hour, 12},
        {86400, TimeUnit::Day, 1},         {2 * 86400, TimeUnit::Day, 2},    {7 * 86400, TimeUnit::Day, 7},
        {30.44 * 86400, TimeUnit::Month, 1}, {91.3 * 86400, TimeUnit::Month, 3}, {182.6 * 86400, TimeUnit::Month, 6},
        {365.25 * 86400, TimeUnit::Year, 1}};
    const double want = (hi - lo) / std::max(1, target);
    std::vector<Tick> out;
    if (want > 365.25 * 86400) {  // whole years at a nice step
        const CivilTime a = civilTime(lo), b = civilTime(hi);
        const int step = std::max(1, static_cast<int>(niceStep(0.0, static_cast<double>(b.year - a.year) + 1e-9, target)));
        for (int y = (a.year + step - 1) / step * step; y <= b.year; y += step) {
            const double v = fromCivil({.year = y});
            if (v >= lo && v <= hi) out.push_back({v, formatDateTime(v, TimeUnit::Year), 0});
        }
        if (out.size() >= 2) return out;
        out.clear();
    }
    const Step* s = &kSteps[0];
    for (const Step& k : kSteps)
        if (k.seconds <= want * 1.5) s = &k;
    CivilTime c = civilTime(lo);
    c.second = 0;
    if (s->unit <= TimeUnit::Hour) c.minute = 0;
    if (s->unit <= TimeUnit::Day) c.hour = 0;
    if (s->unit <= TimeUnit::Month) c.day = 1;
    if (s->unit == TimeUnit::Year) c.month = 1;
    // Align the counted field to its step (15 minutes: :00, :15, ...).
    switch (s->unit) {
        case TimeUnit::Second: c.second = std::floor(c.second / s->count) * s->count; break;
        case TimeUnit::Minute: c.minute = c.minute / s->count * s->count; break;
        case TimeUnit::Hour: c.hour = c.hour / s->count * s->count; break;
        case TimeUnit::Day: if (s->count < 7) c.day = (c.day - 1) / s->count * s->count + 1; break;
        case TimeUnit::Month: c.month = (c.month - 1) / s->count * s->count + 1; break;
        case TimeUnit::Year: break;
    }
    const TimeUnit label = s->unit == TimeUnit::Hour ? TimeUnit::Minute : s->unit;
    for (int i = 0; i < 2000; ++i) {
        const double v = fromCivil(c);
        if (v > hi) break;
        if (v >= lo) out.push_back({v, formatDateTime(v, label), 0});
        switch (s->unit) {
            case TimeUnit::Second: c.second += s->count; break;
            case TimeUnit::Minute: c.minute += s->count; break;
            case TimeUnit::Hour: c.hour += s->count; break;
            case TimeUnit::Day: c.day += s->count; break;
            case TimeUnit::Month: c.month += s->count; break;
            case TimeUnit::Year: c.year += s->count; break;
        }
        c = civilTime(fromCivil(c));  // carry what overflowed (fromCivil takes any field out of range)
    }
    return out;
}

}  // namespace

std::string formatTickNumber(double v, double step) {
    if (v == 0) return "0";
    const double a = std::abs(v);
    if (a >= 1e15 || a < 1e-6) return fmt::format("{:.3g}", v);
    const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(std::abs(step)) + 1e-9)), 0, 10);
    std::string s = fmt::format("{:.{}f}", v, decimals);
    return a >= 1e4 ? withCommas(s) : s;
}

std::string formatValue(const Column& column, double v) {
    if (std::isnan(v)) return "missing";
    if (column.kind == ColumnKind::Nominal) {
        const auto i = static_cast<std::size_t>(std::clamp(std::round(v), 0.0, static_cast<double>(column.categories.size()) - 1));
        return column.categories.empty() ? "" : column.categories[i];
    }
    if (column.kind == ColumnKind::Time) return formatDateTime(v, timeUnitOf(v));
    if (v == std::round(v) && std::abs(v) < 1e15) return std::abs(v) >= 1e4 ? withCommas(fmt::format("{:.0f}", v)) : fmt::format("{:.0f}", v);
    std::string s = fmt::format("{:.6g}", v);
    return s;
}

std::vector<Tick> niceTicks(const Column& column, const ColumnTransform& t, int target) {
    std::vector<Tick> out;
    const double lo = t.lo(), hi = t.hi();
    if (column.kind == ColumnKind::Nominal) {
        for (std::size_t i = 0; i < column.categories.size(); ++i) out.push_back({static_cast<double>(i), column.categories[i], 0});
    } else if (t.constant()) {
        out.push_back({lo, formatValue(column, lo), 0});
    } else if (column.kind == ColumnKind::Time) {
        out = timeTicks(lo, hi, target);
    } else if (t.kind() == ScaleKind::Log) {
        out = logTicks(lo, hi, target);
    } else if (t.kind() == ScaleKind::Rank) {
        // quantiles, labelled with the values there (to three significant digits)
        for (double q : {0.0, 0.25, 0.5, 0.75, 1.0}) {
            double v = t.fromUnit(t.inverted() ? 1.0 - q : q);
            if (v != 0) {
                const double step = std::pow(10.0, std::floor(std::log10(std::abs(v))) - 2);
                v = std::round(v / step) * step;
            }
            out.push_back({v, formatValue(column, v), 0});
        }
    } else {
        out = linearTicks(lo, hi, target, column.kind == ColumnKind::Ordinal);
    }
    place(out, t);
    // Rank quantiles may round onto one another.
    out.erase(std::unique(out.begin(), out.end(), [](const Tick& a, const Tick& b) { return a.label == b.label; }), out.end());
    return out;
}

}  // namespace vol
