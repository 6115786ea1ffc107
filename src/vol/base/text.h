#pragma once
// Text that comes from the user and goes into messages, and UTF-8 checks shared by every source.
#include <cstddef>
#include <string>
#include <string_view>

namespace vol {

/// The most bytes of a user's text (a field, a flag value, a name) that a message repeats.
inline constexpr std::size_t kShownTextBytes = 64;

/// `text` for a message: cut to at most maxBytes at a UTF-8 character boundary (then "..." and its
/// size in bytes), with control characters and invalid UTF-8 bytes written as \xNN, and the characters
/// that reorder a line on a terminal (C1 controls, bidirectional marks, embeddings, overrides and
/// isolates such as U+202E) as \uNNNN. Not quoted.
std::string shownText(std::string_view text, std::size_t maxBytes = kShownTextBytes);

/// shownText in double quotes: "abc", "aaaa..." (30000000 bytes).
std::string quotedText(std::string_view text, std::size_t maxBytes = kShownTextBytes);

/// A name in double quotes with each quote inside doubled: an SQL identifier, and a column name in
/// the record filters' language (data/filter.h). Not cut: the text goes into a query, not a message.
std::string doubleQuotedName(std::string_view name);

/// Byte offset of the first invalid UTF-8 sequence (overlong forms, surrogates and values past
/// U+10FFFF included), or std::string_view::npos when the text is valid.
std::size_t findInvalidUtf8(std::string_view text);

/// A count with its noun: "1 record", "3 records" (`one` for exactly 1, else `many`).
std::string plural(std::size_t n, std::string_view one, std::string_view many);

/// "" when the text is valid UTF-8, else "invalid UTF-8 (byte N of the WHAT is 0xNN)".
std::string describeInvalidUtf8(std::string_view text, std::string_view what = "value");

}  // namespace vol
