#pragma once
// Builds one Column value by value while a source streams its records, and settles its kind
// (DESIGN 11, "types"). Shared by every source (CSV, SQLite, PostgreSQL, the generator).
//
// Inference, when neither the source nor the user says otherwise:
//   - every present value a finite number: numeric. Ordinal when the numbers are integers with few
//     distinct levels AND enough rows per level (isOrdinalLevels below): at least kOrdinalMinLevels
//     and at most kOrdinalMaxLevels levels, and at least kOrdinalRowsPerLevel present values per
//     level on average. A 0/1 code (two levels) or a small result with a handful of distinct
//     integers (ids 1..5) is Quantitative. Otherwise Quantitative.
//   - every present value a date or date-time (data/time.h): Time (seconds since 1970 UTC).
//   - anything else, or numbers mixed with dates: Nominal. A nominal column keeps its texts as
//     written: "007" stays "007", "1.50" stays "1.50", "Jun 12 1998" stays "Jun 12 1998", even when
//     the values that came before the first plain text had been read as numbers or dates.
// A declared type (SQLite's column affinity) is honoured: a TEXT column never reads its values as
// numbers (its dates are still dates); a REAL column is never ordinal. A forced kind (--kind) is
// taken as it is, and a value that does not fit it is an error (Result::Mismatch, error()).
#include <cstdint>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "vol/data/table.h"

namespace vol {

inline constexpr std::size_t kOrdinalMinLevels = 3;
inline constexpr std::size_t kOrdinalMaxLevels = 12;
inline constexpr std::size_t kOrdinalRowsPerLevel = 5;

/// The ordinal rule: `levels` distinct integer values among `present` present values.
constexpr bool isOrdinalLevels(std::size_t levels, std::size_t present) {
    return levels >= kOrdinalMinLevels && levels <= kOrdinalMaxLevels && present >= kOrdinalRowsPerLevel * levels;
}

/// True for the texts that mean "no value": empty, NA, N/A, NaN, null (any case, surrounding blanks
/// ignored unless `exact`: a quoted CSV field is taken as written).
bool isMissingMarker(std::string_view text, bool exact = false);

/// The kind named "quantitative", "ordinal", "nominal" or "time"; nullopt for any other text.
std::optional<ColumnKind> parseKindName(std::string_view name);

/// A kind the user gives a column: --kind COLUMN=KIND.
struct KindOverride {
    std::string column;
    ColumnKind kind = ColumnKind::Quantitative;
    std::string flag;  // "--kind COLUMN=KIND" as given, for messages
};

/// Parses "COLUMN=KIND" texts (the column name may hold spaces and '='; the kind follows the last '=').
/// @throws InputError naming the flag for a missing column or kind, an unknown kind (listing the
///         kinds), or a column given a kind twice.
std::vector<KindOverride> parseKindOverrides(std::span<const std::string> texts);

/// Per column name, the override that names it (nullptr for none).
/// @throws InputError naming the flag for an override whose column is not among `names` (listing them).
std::vector<const KindOverride*> matchKindOverrides(std::span<const KindOverride> overrides, std::span<const std::string> names,
                                                    std::string_view source);

/// What a typed source declares about a column's values.
enum class DeclaredType : std::uint8_t {
    None,     // no declaration (CSV, an SQLite expression, NUMERIC affinity): inferred
    Text,     // SQLite TEXT affinity (TEXT, VARCHAR, CHAR, CLOB): the values are text, never numbers
    Integer,  // SQLite INTEGER affinity: numbers (ordinal by the rule above)
    Real,     // SQLite REAL affinity: numbers, never ordinal
};

/// SQLite's affinity rules (https://sqlite.org/datatype3.html, 3.1) on a declared type name, as
/// sqlite3_column_decltype gives it (nullptr for an expression): INT -> Integer; CHAR, CLOB, TEXT ->
/// Text; REAL, FLOA, DOUB -> Real; BLOB, no type and NUMERIC -> None.
DeclaredType sqliteDeclaredType(const char* declared);

struct ColumnOptions {
    DeclaredType declared = DeclaredType::None;
    const KindOverride* forced = nullptr;  // --kind; must outlive the builder
};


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
    /// NonFinite: an infinite or out-of-range number. Mismatch: a value the forced kind cannot take
    /// (error() says which and why). Either way nothing was added.
    /// Text that reads as an infinite number ("Infinity", "-inf", "1e999") is a category among text
    /// or dates and NonFinite among numbers. Before the column's first value it is Deferred: added,
    /// and a category if the column turns out to be text; if it does not, unresolvedNonFinite() names
    /// it before finish() and the caller refuses it where it read it (so a column of names that starts
    /// with "Infinity" keeps it as a name). Only the first such value is Deferred, the rest are Ok.
    enum class Result { Ok, NonFinite, Mismatch, Deferred };

    explicit ColumnBuilder(std::string name, ColumnOptions options = {});

    /// Adds a value given as text: a missing marker, a number, a date, or a category. Blanks around the
    /// text are not part of the value, unless `exact` (a quoted CSV field: " a " is the category " a ").
    Result addText(std::string_view text, bool exact = false);
    /// Adds a number known to be numeric (from a typed source). NaN is missing.
    Result addNumber(double value);
    void addMissing();
    /// True when a typed source should give its numbers as their text (a TEXT column, --kind nominal),
    /// so that the categories are the source's own texts.
    bool wantsText() const;
    /// What the last Mismatch was: "expected a number for --kind Price=quantitative, got \"abc\"".
    const std::string& error() const { return error_; }

    std::size_t size() const { return values_.size(); }
    /// The row (0-based) of the first infinite number given as text, when the column did not turn out
    /// to be text: an error for the caller to report at the place it recorded for Result::Deferred.
    struct Unresolved {
        std::size_t row = 0;
        std::string text;
    };
    std::optional<Unresolved> unresolvedNonFinite() const {
        if (mode_ == Mode::Text || pendingRows_.empty()) return std::nullopt;
        return Unresolved{pendingRows_.front(), pendingText_};
    }
    /// Ends the column: sorts nominal categories and settles the kind.
    Column finish() &&;

private:
    enum class Mode : std::uint8_t { Empty, Number, Date, Text };

    Result addForced(std::string_view text);
    Result addForcedNumber(double value, std::string_view text);  // text: as written, or ""
    void pushNumber(double value, std::string_view text);
    void pushDate(double seconds, std::string_view text);
    void pushValue(double value);
    void keepOriginal(std::string_view text, std::string_view canonical);
    void becomeText();
    Result deferNonFinite(std::string_view text);
    void addCategory(std::string_view text);
    Result mismatch(std::string_view expected, std::string_view got);

    std::string name_;
    ColumnOptions options_;
    Mode mode_ = Mode::Empty;
    std::vector<double> values_;
    std::vector<std::uint8_t> missing_;
    std::size_t present_ = 0;
    // numbers: the distinct integer values seen, while there are at most kOrdinalMaxLevels
    std::set<double> levels_;
    bool allIntegers_ = true;
    // numbers and dates: the texts their values do not give back as written ("007", "1.50",
    // "Jun 12 1998"), by row, so that a column that turns out to be text keeps them. They cost
    // about their length plus 16 bytes each while the column is read (a column of 1.234560e-01
    // texts holds them all); numbers written in shortest form cost nothing.
    std::vector<std::size_t> originalRows_, originalEnds_;
    std::string originalText_;
    // text: category text -> provisional code (order of first appearance)
    std::unordered_map<std::string, std::uint32_t> codes_;
    std::vector<std::string> categories_;
    std::string error_;
    // rows holding an infinite number given as text (kept among the originals, marked missing until the
    // column becomes text and they become categories)
    std::vector<std::size_t> pendingRows_;
    std::string pendingText_;  // the first of them as written
};

/// For the typed sources (SQLite, PostgreSQL): refuses a result whose column names repeat (a query's
/// `SELECT a, a`; every name must say which column it is), naming both places.
void checkDistinctColumnNames(const std::vector<std::string>& names, std::string_view where);

/// For the typed sources: throws for the first column whose infinite number (given as text) stayed in
/// a numeric column, as "WHERE: row N, column "C": expected a finite number or NULL, got "inf"".
void refuseUnresolvedNonFinite(const std::vector<ColumnBuilder>& builders, const std::vector<std::string>& names, std::string_view where);

}  // namespace vol
