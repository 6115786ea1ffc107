#pragma once
// What a dimension holds, in words the panels show: a short summary beside its button and the full detail
// (categories by name with their counts, dates as dates) under the table and in its tooltip. Pure: no ImGui.

#include <string>

#include "vol/data/table.h"

namespace vol::viewer {

/// Short, in its own units: "3 classes" (categories), "2007..2009" (dates), "0.1183..0.8829".
std::string columnSummary(const Column& col);

/// The whole account: "Species: nominal, 0 missing; Adelie 2, Chinstrap 1, Gentoo 1" (the first
/// `maxCategories` categories by name with their record counts, then "... N more"); a time column's first
/// and last dates ("2007-11-11..2009-07-15"); a number column's range.
std::string columnDetail(const Column& col, std::size_t maxCategories = 24);

}  // namespace vol::viewer
