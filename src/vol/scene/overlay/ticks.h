#pragma once
// Axis and legend ticks at nice values in the data's own units (DESIGN 11): numbers at 1, 2 or 5 times
// a power of ten, powers of ten on log scales, dates at whole years, months, days or hours on time
// columns, category names on nominal ones, quantiles on rank scales.
#include <string>
#include <vector>

#include "vol/data/scale.h"
#include "vol/data/table.h"

namespace vol {

struct Tick {
    double value = 0;   // in the column's numeric encoding (number, category code, seconds since 1970)
    std::string label;  // as written on the axis (UTF-8)
    float position = 0; // where it sits along the axis, t in [0,1] (the transform of value)
};

/// About `target` ticks (at least two where the column has two values) for a column through its
/// transform, in increasing position. Nominal columns get every category (the layout thins them).
std::vector<Tick> niceTicks(const Column& column, const ColumnTransform& transform, int target = 6);

/// A number written for a tick `step` apart from its neighbours: as many decimals as the step needs,
/// thousands separated by commas from 10,000, an exponent beyond 1e15 or below 1e-6.
std::string formatTickNumber(double value, double step);
/// A value of a column written in full (legend ends, descriptions): categories by name, times as dates,
/// numbers with up to 6 significant digits.
std::string formatValue(const Column& column, double value);

}  // namespace vol
