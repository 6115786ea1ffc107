#pragma once
// Where each value of a JSON text starts, so that errors found after parsing (a missing radius, an
// exponent <= 0) can name the line and column of the field (nlohmann::json keeps no positions).
// scanJsonPositions() runs over a text nlohmann::json has accepted, and mirrors its tree: one
// JsonPosition per value, members of an object with their keys, elements of an array in order.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace vol {

struct JsonPosition {
    std::size_t offset = 0;                 // byte offset of the value's first character
    std::vector<std::string> keys;          // object: member keys (decoded), in the text's order
    std::vector<std::size_t> keyOffsets;    // object: byte offset of each key's opening quote
    std::vector<JsonPosition> children;     // object: member values, in the order of keys; array: elements

    /// The member of this key, or nullptr.
    const JsonPosition* member(std::string_view key) const;
    std::size_t keyOffset(std::string_view key) const;
};

struct LineColumn {
    std::size_t line = 1, column = 1;  // both 1-based; the column counts bytes
};
LineColumn lineColumnAt(std::string_view text, std::size_t offset);

/// The byte offset of the first '[' or '{' nested deeper than maxDepth (outside strings), or npos.
/// Linear and without recursion, so it is safe to run before any recursive pass over the text.
std::size_t findNestingBeyond(std::string_view text, int maxDepth);

/// The positions of a text that nlohmann::json parsed without error and that nests at most as deep as
/// findNestingBeyond() allowed. Sets `duplicate` to the offset of the first key repeated in its
/// object (npos when none).
JsonPosition scanJsonPositions(std::string_view text, std::size_t& duplicate);

}  // namespace vol
