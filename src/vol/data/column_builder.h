#pragma once
// Builds one Column value by value while a source streams its records, inferring the kind:
// a column whose present values all parse as finite numbers is numeric (Ordinal when they are
// integers with at most kOrdinalMaxLevels distinct values, else Quantitative); any other text
// makes it Nominal. Shared by every source (CSV, SQLite, PostgreSQL).
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "vol/data/table.h"

namespace vol {

inline constexpr std::size_t kOrdinalMaxLevels = 12;

/// True for the texts that mean "no value": empty, NA, N/A, NaN, null (any case, surrounding blanks
/// ignored unless `exact`: a quoted CSV field is taken as written).
bool isMissingMarker(std::string_view text, bool exact = false);

/// Counts the rows a source delivers and refuses, naming the source, more than
/// resourceLimits().maxRows (--max-rows) or columns whose memory would pass the memory budget.
class RowLimiter {
public:
    RowLimiter(std::string where, std::size_t columns);
    /// Call once per row, before adding its values. @throws InputError past a limit.
    void add() {
        if (++rows_ > maxRows_ || --untilCheck_ == 0) check();
    }
    std::size_t rows() const { return rows_; }

private:
    void check();
    std::string where_;
    std::size_t columns_;
    std::size_t rows_ = 0;
    std::size_t maxRows_;
    std::size_t checkEvery_;  // rows between memory checks: about a million values
    std::size_t untilCheck_;
};

class ColumnBuilder {
public:
    enum class Result { Ok, NonFinite };

    explicit ColumnBuilder(std::string name) : name_(std::move(name)) {}

    /// Adds a value given as text: a missing marker, a number, or a category. Blanks around the
    /// text are not part of the value, unless `exact` (a quoted CSV field: " a " is the category " a ").
    /// Returns NonFinite (and adds nothing) for an infinite or out-of-range number.
    Result addText(std::string_view text, bool exact = false);
    /// Adds a number known to be numeric (from a typed source). NonFinite for inf (NaN is missing).
    Result addNumber(double value);
    void addMissing();

    std::size_t size() const { return values_.size(); }
    /// Ends the column: sorts nominal categories and settles the kind.
    Column finish() &&;

private:
    void becomeNominal();
    void addCategory(std::string_view text);

    std::string name_;
    bool nominal_ = false;
    std::vector<double> values_;
    std::vector<std::uint8_t> missing_;
    // numeric: the distinct integer values seen, while there are at most kOrdinalMaxLevels
    std::set<double> levels_;
    bool allIntegers_ = true;
    // nominal: category text -> provisional code (order of first appearance)
    std::unordered_map<std::string, std::uint32_t> codes_;
    std::vector<std::string> categories_;
};

}  // namespace vol
