#pragma once
// Record filters (DESIGN 11, finding records): the small expression language of `--where` and
// `--highlight`, parsed against a table's columns and evaluated per record.
//
//   expr       := or
//   or         := and ("or" and)*
//   and        := not ("and" not)*
//   not        := "not" not | "(" expr ")" | comparison
//   comparison := operand OP operand | operand "in" literal ".." literal
//   OP         := < <= > >= == != =  (= is ==)
//   operand    := column | literal | @row   (the record's row in the source, 0 first; never missing)
//   column     := NAME ([A-Za-z_][A-Za-z0-9_.]*, not a keyword) | "double quoted" | `back quoted`
//                 (a quote inside is doubled: "say ""hi""")
//   literal    := number (an optional sign, digits, a fraction, an exponent) | 'single quoted string'
//
// Keywords (and, or, not, in) are case-insensitive. A comparison names at least one column. Numbers
// compare with quantitative, ordinal and time columns (a time column takes a date in single quotes
// too: Day >= '1998-06-12'); strings compare with nominal columns (by their text, byte order). A range
// `X in LO..HI` includes both ends. A comparison with a missing value is unknown; `not` of unknown is
// unknown; and/or follow SQL's three-valued logic; a record matches only when the whole expression is
// true (so `not (X > 3)` does not match a record missing X).
//
// Limits, so that no input can exhaust the stack or time: at most kMaxFilterBytes of text,
// kMaxFilterDepth levels of parentheses and `not`, kMaxFilterComparisons comparisons.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vol/data/table.h"

namespace vol {

inline constexpr std::size_t kMaxFilterBytes = 4096;
inline constexpr int kMaxFilterDepth = 32;
inline constexpr std::size_t kMaxFilterComparisons = 256;

class RecordFilter {
public:
    /// Parses `text` against the columns of `table`. @throws InputError naming `flag`, the position
    /// (1-based byte) and what was expected, or the unknown column.
    static RecordFilter parse(std::string_view text, const Table& table, std::string_view flag = "--where");

    /// Per record of `table` (the one it was parsed against), 1 where the expression is true.
    std::vector<std::uint8_t> evaluate(const Table& table) const;
    /// Whether one record matches.
    bool matches(const Table& table, std::size_t row) const;
    /// How many comparisons the expression holds.
    std::size_t comparisons() const { return comparisons_; }
    const std::string& text() const { return text_; }

    enum class Op : std::uint8_t { Lt, Le, Gt, Ge, Eq, Ne };
    enum class Truth : std::uint8_t { False, True, Unknown };

    struct Node {
        enum class Kind : std::uint8_t { And, Or, Not, Compare, Range } kind = Kind::Compare;
        std::vector<std::uint32_t> children;  // And, Or: two or more; Not: one
        // Compare: column `column` OP (number or text), or column OP column `other`
        std::size_t column = 0;
        bool againstColumn = false;
        std::size_t other = 0;
        Op op = Op::Eq;
        double number = 0, hi = 0;  // Range: [number, hi]
        std::string text, hiText;   // nominal columns
        bool textual = false;       // compares texts (nominal)
        std::vector<std::uint8_t> byCategory;  // nominal against a literal: the truth per category code
    };

private:
    Truth eval(const Table& table, std::uint32_t node, std::size_t row) const;

    std::string text_;
    std::vector<Node> nodes_;
    std::uint32_t root_ = 0;
    std::size_t comparisons_ = 0;
    friend class FilterParser;
};

}  // namespace vol
