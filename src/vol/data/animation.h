#pragma once
// Time in motion (seed 2.1 "temporal", 2.2.1 "temporally varying 3D space"): `--animate COLUMN` steps
// the picture through a time or ordinal column's values. Step k draws the records whose value is at
// most the step's value (records appear); with `--track ID` each identity is drawn once, at its record
// of the latest value up to the step's (it moves). The records of a step are chosen by the record
// filters' language (data/filter.h: `"COLUMN" <= VALUE`), the same machinery as --where.
//
// Steps: the column's distinct present values in increasing order, or with `bins` N > 0 N equal
// steps over its range (step k's value: min + (max - min) (k + 1) / N, the last one the maximum).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "vol/data/table.h"

namespace vol {

/// The most steps an animation may have (a film's frames, the scrubber's positions).
inline constexpr std::size_t kMaxAnimationSteps = 100000;

struct AnimationSpec {
    std::string column;  // --animate COLUMN
    std::string track;   // --track ID ("" = none: records appear)
    int bins = 0;        // --animate-bins N (0 = each distinct value is a step)
};

class Animation {
public:
    /// @throws InputError naming --animate, --track or --animate-bins: no such column, a column that is
    /// neither time nor ordinal, no present value, more than kMaxAnimationSteps steps, bins out of
    /// 1..kMaxAnimationSteps, --track naming the animated column, or two records of one identity at one
    /// value (the identity and the value said).
    static Animation make(const Table& table, const AnimationSpec& spec);

    std::size_t steps() const { return values_.size(); }
    /// Step k's value in the column's numbers (a time column: seconds since 1970).
    double value(std::size_t k) const { return values_[k]; }
    /// Step k's value as the data shows it (a date for a time column).
    std::string valueText(std::size_t k) const;
    /// Step k for a reader: Day <= 2024-01-02 (the account of records, the panel).
    std::string stepText(std::size_t k) const { return name_ + " <= " + valueText(k); }
    /// The filter text that draws step k's records: "Day" <= '1998-06-12 00:00:00' (data/filter.h).
    std::string stepExpression(std::size_t k) const;
    /// Per record, 1 where step k draws it: the step's filter, AND `base` (--where and ranges; empty:
    /// all records), and with --track only each identity's latest record among those. Records missing the
    /// animated value (or, tracking, the identity) are never drawn.
    std::vector<std::uint8_t> keep(const Table& table, std::size_t k, std::span<const std::uint8_t> base = {}) const;
    /// How many records step k draws (before missing mapped values).
    std::size_t count(const Table& table, std::size_t k, std::span<const std::uint8_t> base = {}) const;

    std::size_t column() const { return column_; }
    const std::string& columnName() const { return name_; }
    bool tracked() const { return tracked_; }
    std::size_t trackColumn() const { return track_; }
    bool binned() const { return bins_ > 0; }

private:
    std::vector<double> values_;
    std::size_t column_ = 0, track_ = 0;
    bool tracked_ = false, time_ = false;
    int bins_ = 0;
    std::string name_;
};

/// The step a player shows after `seconds` at `stepsPerSecond`, from step `start`, wrapping past the last.
std::size_t playedStep(std::size_t start, double seconds, double stepsPerSecond, std::size_t steps);

}  // namespace vol
