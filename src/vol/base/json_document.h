#pragma once
// The JSON files the tool reads (glyph files, mapping files, display configurations), read one way:
// parseJsonDocument() refuses a syntax error, a number past a double, nesting deeper than the file's
// kind allows and a key given twice in one object, each as FILE:LINE: column C: what; and it keeps
// where each value starts, so that errors found after parsing (a missing radius, an exponent <= 0)
// can name the line and column of the field too (nlohmann::json keeps no positions).
// scanJsonPositions() runs over a text nlohmann::json has accepted, and mirrors its tree: one
// JsonPosition per value, members of an object with their keys, elements of an array in order.
#include <nlohmann/json.hpp>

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
/// object (npos when none), and `duplicateKey` (when given) to that key.
JsonPosition scanJsonPositions(std::string_view text, std::size_t& duplicate, std::string* duplicateKey = nullptr);

struct JsonDocument {
    nlohmann::json value;
    JsonPosition positions;
};

/// Parses the text of a JSON file. @throws ParseError "FILE:LINE: column C: not valid JSON: what the
/// parser expected", "...: JSON nested deeper than N levels" or "...: key "k" appears twice in its object".
JsonDocument parseJsonDocument(std::string_view text, const std::string& file, int maxDepth);

/// @throws ParseError "FILE:LINE: column C: what" for a byte offset of the text.
[[noreturn]] void failAt(std::string_view text, const std::string& file, std::size_t offset, const std::string& what);

}  // namespace vol
