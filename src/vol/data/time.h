#pragma once
// Dates and times (DESIGN 11): the text forms a time column is recognised from, and how its values
// (seconds since 1970-01-01 00:00:00 UTC, the column's numeric encoding) are written back.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace vol {

/// Seconds since 1970-01-01 UTC of a date or date-time, or nullopt when the text is not one. Accepted
/// (times optional after a date, as HH:MM or HH:MM:SS[.fff], 24-hour, then an optional Z or +HH:MM/-HH:MM):
///   ISO 8601   1998-06-12, 1998-06-12T14:30, 1998-06-12 14:30:05Z, 1998-06-12T14:30:05+02:00, 1998-06
///   slashes    1998/06/12
///   English    Jun 12 1998, June 12, 1998, 12 Jun 1998, 12-Jun-1998, Jun 1998 (month names in any case)
/// A bare number (a year such as 1998) is not a date: it stays a number.
std::optional<double> parseDateTime(std::string_view text);

/// How a number is read where a time is expected (--kind COLUMN=time, a bound of --range, a number
/// compared with a time column in --where): a whole number 1..9999 is that year (January 1st, UTC); any
/// other number is seconds since 1970-01-01 00:00:00 UTC (Unix time).
double timeFromNumber(double value);

/// The times a time column holds: from 0001-01-01 to 9999-12-31 23:59:59 UTC, the years a date is
/// written with (seconds since 1970: -62135596800 to 253402300799).
inline constexpr double kFirstCalendarSecond = -62135596800.0, kLastCalendarSecond = 253402300799.0;
/// Within the calendar's years: from its first second up to the end of its last (23:59:59.999...).
inline bool isCalendarTime(double seconds) { return seconds >= kFirstCalendarSecond && seconds < kLastCalendarSecond + 1.0; }

/// The finest unit a time value needs to be written without loss, for choosing tick labels.
enum class TimeUnit : std::uint8_t { Year, Month, Day, Hour, Minute, Second };

/// The text of a time value at a unit: Year "1998", Month "Jun 1998", Day "1998-06-12",
/// Hour and Minute "1998-06-12 14:30", Second "1998-06-12 14:30:05" (UTC). A value outside the
/// calendar's years (isCalendarTime) is written as seconds: "1e+300 s".
std::string formatDateTime(double seconds, TimeUnit unit);
/// The unit a value needs: Second when it has seconds, Minute when minutes, ..., Day at midnight.
TimeUnit timeUnitOf(double seconds);

/// Calendar fields of a time value (UTC).
struct CivilTime {
    int year = 1970, month = 1, day = 1, hour = 0, minute = 0;
    double second = 0;
};
CivilTime civilTime(double seconds);
double fromCivil(const CivilTime& t);

}  // namespace vol
