#include "vol/data/time.h"

#include <fmt/format.h>

#include <array>
#include <cctype>
#include <cmath>

namespace vol {

namespace {

constexpr std::array<std::string_view, 12> kMonths{"january", "february", "march",     "april",   "may",      "june",
                                                   "july",    "august",   "september", "october", "november", "december"};
constexpr std::array<std::string_view, 12> kShort{"Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long long daysFromCivil(long long y, unsigned m, unsigned d) {
    y -= m <= 2;
    const long long era = (y >= 0 ? y : y - 399) / 400;
    const auto yoe = static_cast<unsigned>(y - era * 400);
    const unsigned doy = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + d - 1;
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + static_cast<long long>(doe) - 719468;
}

void civilFromDays(long long z, int& year, int& month, int& day) {
    z += 719468;
    const long long era = (z >= 0 ? z : z - 146096) / 146097;
    const auto doe = static_cast<unsigned>(z - era * 146097);
    const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const unsigned mp = (5 * doy + 2) / 153;
    day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
    month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
    year = static_cast<int>(yoe + era * 400 + (month <= 2));
}

int daysInMonth(int y, int m) {
    static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    return m == 2 && leap ? 29 : kDays[m - 1];
}

// A cursor over the text.
struct Reader {
    std::string_view s;
    std::size_t i = 0;
    bool done() const { return i >= s.size(); }
    char peek() const { return done() ? '\0' : s[i]; }
    bool eat(char c) {
        if (peek() != c) return false;
        ++i;
        return true;
    }
    void blanks() {
        while (peek() == ' ' || peek() == '\t') ++i;
    }
    // Exactly `min`..`max` digits.
    bool digits(int min, int max, int& out) {
        int n = 0, v = 0;
        while (n < max && std::isdigit(static_cast<unsigned char>(peek()))) v = v * 10 + (s[i++] - '0'), ++n;
        out = v;
        return n >= min;
    }
    bool month(int& out) {
        std::size_t j = i;
        std::string word;
        while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j])))
            word += static_cast<char>(std::tolower(static_cast<unsigned char>(s[j++])));
        if (word.size() < 3) return false;
        for (std::size_t m = 0; m < kMonths.size(); ++m) {
            const std::string_view full = kMonths[m];
            // the full name, its first three letters, or "sept"
            if (word == full || word == full.substr(0, 3) || (m == 8 && word == "sept")) {
                out = static_cast<int>(m) + 1;
                i = j;
                eat('.');
                return true;
            }
        }
        return false;
    }
};

bool validDate(int y, int m, int d) { return y >= 1 && y <= 9999 && m >= 1 && m <= 12 && d >= 1 && d <= daysInMonth(y, m); }

// [T| ]HH:MM[:SS[.fff]] then an optional zone; seconds from midnight and the zone offset.
bool timeOfDay(Reader& r, double& seconds) {
    int h = 0, mi = 0, sec = 0;
    if (!r.digits(2, 2, h) || !r.eat(':') || !r.digits(2, 2, mi)) return false;
    double frac = 0;
    if (r.eat(':')) {
        if (!r.digits(2, 2, sec)) return false;
        if (r.eat('.') || r.eat(',')) {
            double scale = 0.1;
            int n = 0;
            while (std::isdigit(static_cast<unsigned char>(r.peek()))) frac += scale * (r.s[r.i++] - '0'), scale *= 0.1, ++n;
            if (n == 0) return false;
        }
    }
    if (h > 24 || mi > 59 || sec > 60 || (h == 24 && (mi || sec || frac > 0))) return false;
    seconds = h * 3600.0 + mi * 60.0 + sec + frac;
    r.blanks();
    if (r.eat('Z') || r.eat('z')) return true;
    if (r.peek() == '+' || r.peek() == '-') {
        const double sign = r.s[r.i++] == '+' ? 1.0 : -1.0;
        int zh = 0, zm = 0;
        if (!r.digits(2, 2, zh)) return false;
        r.eat(':');
        if (std::isdigit(static_cast<unsigned char>(r.peek())) && !r.digits(2, 2, zm)) return false;
        if (zh > 14 || zm > 59) return false;
        seconds -= sign * (zh * 3600.0 + zm * 60.0);
    }
    return true;
}

std::optional<double> finish(Reader& r, int y, int m, int d, bool allowTime) {
    if (!validDate(y, m, d)) return std::nullopt;
    double t = 0;
    if (allowTime && !r.done()) {
        if (!(r.eat('T') || r.eat('t') || r.eat(' '))) return std::nullopt;
        r.blanks();
        if (!timeOfDay(r, t)) return std::nullopt;
    }
    r.blanks();
    if (!r.done()) return std::nullopt;
    // A zone, a leap second or 24:00 may carry the first or last day past the calendar's years.
    const double seconds = static_cast<double>(daysFromCivil(y, static_cast<unsigned>(m), static_cast<unsigned>(d))) * 86400.0 + t;
    if (!isCalendarTime(seconds)) return std::nullopt;
    return seconds;
}

}  // namespace

std::optional<double> parseDateTime(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    if (text.size() < 6 || text.size() > 64) return std::nullopt;
    Reader r{text};
    int y = 0, m = 0, d = 0;
    if (std::isdigit(static_cast<unsigned char>(r.peek()))) {
        Reader q = r;
        // ISO 1998-06-12 / 1998/06/12 / 1998-06
        if (q.digits(4, 4, y) && (q.peek() == '-' || q.peek() == '/')) {
            const char sep = q.s[q.i++];
            if (!q.digits(2, 2, m)) return std::nullopt;
            if (q.done()) return m >= 1 && m <= 12 ? finish(q, y, m, 1, false) : std::nullopt;
            if (!q.eat(sep) || !q.digits(2, 2, d)) return std::nullopt;
            return finish(q, y, m, d, true);
        }
        // 12 Jun 1998, 12-Jun-1998
        q = r;
        if (!q.digits(1, 2, d)) return std::nullopt;
        if (!q.eat('-')) q.blanks();
        if (!q.month(m)) return std::nullopt;
        if (!q.eat('-')) {
            q.eat(',');
            q.blanks();
        }
        if (!q.digits(4, 4, y)) return std::nullopt;
        return finish(q, y, m, d, true);
    }
    // Jun 12 1998, June 12, 1998, Jun 1998
    if (!r.month(m)) return std::nullopt;
    r.blanks();
    Reader q = r;
    if (q.digits(4, 4, y) && (q.done() || !std::isdigit(static_cast<unsigned char>(q.peek())))) {
        q.blanks();
        if (q.done()) return finish(q, y, m, 1, false);
    }
    if (!r.digits(1, 2, d)) return std::nullopt;
    r.eat(',');
    r.blanks();
    if (!r.digits(4, 4, y)) return std::nullopt;
    return finish(r, y, m, d, true);
}

double timeFromNumber(double value) {
    if (value == std::floor(value) && value >= 1 && value <= 9999) return fromCivil({.year = static_cast<int>(value)});
    return value;
}

CivilTime civilTime(double seconds) {
    // Outside the calendar's years (or NaN) the fields would overflow: the nearest end instead.
    if (!(seconds >= kFirstCalendarSecond)) seconds = kFirstCalendarSecond;
    if (!isCalendarTime(seconds)) seconds = kLastCalendarSecond;
    const double days = std::floor(seconds / 86400.0);
    double rest = seconds - days * 86400.0;
    CivilTime t;
    civilFromDays(static_cast<long long>(days), t.year, t.month, t.day);
    t.hour = static_cast<int>(rest / 3600.0);
    rest -= t.hour * 3600.0;
    t.minute = static_cast<int>(rest / 60.0);
    t.second = rest - t.minute * 60.0;
    return t;
}

double fromCivil(const CivilTime& t) {
    // Months outside 1..12 carry into the year (tick steps add months).
    long long y = t.year, m = t.month - 1;
    y += m >= 0 ? m / 12 : -((11 - m) / 12);
    m = ((m % 12) + 12) % 12;
    return static_cast<double>(daysFromCivil(y, static_cast<unsigned>(m + 1), 1) + (t.day - 1)) * 86400.0 + t.hour * 3600.0 +
           t.minute * 60.0 + t.second;
}

TimeUnit timeUnitOf(double seconds) {
    const CivilTime t = civilTime(seconds);
    if (std::abs(t.second - std::round(t.second)) > 1e-3 || std::round(t.second) != 0) return TimeUnit::Second;
    if (t.minute != 0) return TimeUnit::Minute;
    if (t.hour != 0) return TimeUnit::Hour;
    return TimeUnit::Day;
}

std::string formatDateTime(double seconds, TimeUnit unit) {
    if (!isCalendarTime(seconds)) return fmt::format("{:g} s", seconds);
    const CivilTime t = civilTime(seconds + (unit == TimeUnit::Second ? 0.0005 : 0.0));
    switch (unit) {
        case TimeUnit::Year: return fmt::format("{}", t.year);
        case TimeUnit::Month: return fmt::format("{} {}", kShort[static_cast<std::size_t>(t.month - 1)], t.year);
        case TimeUnit::Day: return fmt::format("{:04}-{:02}-{:02}", t.year, t.month, t.day);
        case TimeUnit::Hour:
        case TimeUnit::Minute: return fmt::format("{:04}-{:02}-{:02} {:02}:{:02}", t.year, t.month, t.day, t.hour, t.minute);
        case TimeUnit::Second:
            return fmt::format("{:04}-{:02}-{:02} {:02}:{:02}:{:02}", t.year, t.month, t.day, t.hour, t.minute,
                               static_cast<int>(std::floor(t.second)));
    }
    return {};
}

}  // namespace vol
