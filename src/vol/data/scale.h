#pragma once
// Scales (DESIGN 11): how a column's values become the [0,1] values that drive glyph features.
// A scale is chosen per dimension (linear, log, sqrt or rank), may be inverted, and may have a
// range set by the user (the values mapped to 0 and 1; values outside it are not drawn). The same
// transform places axis ticks, so the ticks say what the positions mean.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vol/data/table.h"

namespace vol {

enum class ScaleKind : std::uint8_t {
    Linear,  // min-max
    Log,     // log10 of the value, min-max; every present value must be > 0
    Sqrt,    // square root, min-max; every present value must be >= 0
    Rank,    // the value's rank among the column's present values (ties share their mean rank)
};

std::string_view scaleName(ScaleKind kind);
std::optional<ScaleKind> parseScale(std::string_view name);

/// What the user asked for one column.
struct ColumnScale {
    ScaleKind kind = ScaleKind::Linear;
    bool invert = false;           // 1 - t: high values low on the axis
    std::optional<double> lo, hi;  // the values mapped to 0 and 1 (default: the column's range)
    bool operator==(const ColumnScale&) const = default;
};

/// A column's transform from raw value (the column's numeric encoding: number, category code, or
/// seconds since 1970 for time) to t in [0,1], and back.
class ColumnTransform {
public:
    ColumnTransform() = default;
    /// @throws InputError when the scale cannot apply (log of a value <= 0, sqrt of a negative value,
    /// a range whose ends are equal or reversed, a log/sqrt/rank scale on a nominal column), naming the column.
    ColumnTransform(const Column& column, const ColumnScale& scale);

    ScaleKind kind() const { return kind_; }
    bool inverted() const { return invert_; }
    double lo() const { return lo_; }  // raw value at t = 0 (before inversion)
    double hi() const { return hi_; }  // raw value at t = 1 (before inversion)
    bool constant() const { return !(hi_ > lo_); }  // a single value: everything maps to 0.5

    /// t for a raw value: NaN outside [lo, hi] (only possible with a user range).
    double toUnit(double value) const;
    /// The raw value at t (the inverse of toUnit; rank: the value at that quantile).
    double fromUnit(double t) const;

private:
    double forward(double v) const;  // the scale's monotone function (log10, sqrt, rank, identity)
    ScaleKind kind_ = ScaleKind::Linear;
    bool invert_ = false;
    double lo_ = 0, hi_ = 0, flo_ = 0, fhi_ = 0;  // range and its image under forward()
    std::vector<double> sorted_;                  // rank: the present values, sorted
};

/// The column normalized through its transform: NaN where missing or outside the range.
std::vector<float> normalizeColumn(const Column& column, const ColumnTransform& transform);

/// Scale assignments "COLUMN=KIND" (--scale), column names that are inverted (--invert) and
/// "COLUMN=LO,HI" (--range), resolved against a table: one ColumnScale per column.
/// The column name is everything before the last '=', so names may hold spaces and '='.
/// @throws InputError naming the flag, for an unknown column (listing the columns), an unknown scale,
/// a range that is not two numbers (dates allowed on a time column) with LO < HI, or a column given twice.
std::vector<ColumnScale> resolveScales(const Table& table, std::span<const std::string> scales,
                                       std::span<const std::string> inverted, std::span<const std::string> ranges);

}  // namespace vol
