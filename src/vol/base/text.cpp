#include "vol/base/text.h"

#include <fmt/format.h>

#include <cstdint>
#include <utility>

namespace vol {

namespace {
// Length of the valid UTF-8 sequence starting at p[i], or 0 when it is not valid.
std::size_t validSequence(const unsigned char* p, std::size_t i, std::size_t n) {
    const unsigned char c = p[i];
    if (c < 0x80) return 1;
    std::size_t len = 0;
    std::uint32_t cp = 0;
    if ((c & 0xE0) == 0xC0) len = 2, cp = c & 0x1F;
    else if ((c & 0xF0) == 0xE0) len = 3, cp = c & 0x0F;
    else if ((c & 0xF8) == 0xF0) len = 4, cp = c & 0x07;
    else return 0;
    if (i + len > n) return 0;
    for (std::size_t k = 1; k < len; ++k) {
        if ((p[i + k] & 0xC0) != 0x80) return 0;
        cp = (cp << 6) | (p[i + k] & 0x3F);
    }
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) || cp > 0x10FFFF ||
        (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    return len;
}
}  // namespace

std::size_t findInvalidUtf8(std::string_view s) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    for (std::size_t i = 0; i < s.size();) {
        if (p[i] < 0x80) {
            ++i;
            continue;
        }
        const std::size_t len = validSequence(p, i, s.size());
        if (len == 0) return i;
        i += len;
    }
    return std::string_view::npos;
}

std::string describeInvalidUtf8(std::string_view text, std::string_view what) {
    const std::size_t bad = findInvalidUtf8(text);
    if (bad == std::string_view::npos) return {};
    return fmt::format("invalid UTF-8 (byte {} of the {} is 0x{:02X})", bad + 1, what, static_cast<unsigned char>(text[bad]));
}

namespace {
// The code point of a valid sequence of 1 to 4 bytes.
std::uint32_t codePointOf(const unsigned char* p, std::size_t len) {
    if (len == 1) return p[0];
    std::uint32_t cp = p[0] & (len == 2 ? 0x1Fu : len == 3 ? 0x0Fu : 0x07u);
    for (std::size_t k = 1; k < len; ++k) cp = (cp << 6) | (p[k] & 0x3Fu);
    return cp;
}

// A character that reorders or hides the text around it on a terminal: the C1 controls, the Arabic
// letter mark, the left-to-right and right-to-left marks, embeddings, overrides and isolates.
bool reordersText(std::uint32_t cp) {
    return (cp >= 0x80 && cp <= 0x9F) || cp == 0x061C || cp == 0x200E || cp == 0x200F || (cp >= 0x202A && cp <= 0x202E) ||
           (cp >= 0x2066 && cp <= 0x2069);
}

// The shown part of s and whether it was cut.
std::pair<std::string, bool> shownPart(std::string_view s, std::size_t maxBytes) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    std::string out;
    std::size_t i = 0;
    while (i < s.size()) {
        const std::size_t len = validSequence(p, i, s.size());
        const bool escaped = len == 0 || (len == 1 && (p[i] < 0x20 || p[i] == 0x7F));  // invalid or control: \xNN
        // A bidirectional override or isolate (U+202E ...) or a C1 control: \uNNNN, so a name cannot reorder a line.
        const bool format = len > 1 && reordersText(codePointOf(p + i, len));
        const std::size_t shown = escaped ? 4 : format ? 6 : len;
        if (out.size() + shown > maxBytes) break;
        if (escaped) {
            out += fmt::format("\\x{:02X}", p[i]), ++i;
        } else if (format) {
            out += fmt::format("\\u{:04X}", codePointOf(p + i, len)), i += len;
        } else {
            out.append(s.substr(i, len)), i += len;
        }
    }
    return {std::move(out), i < s.size()};
}
}  // namespace

std::string shownText(std::string_view s, std::size_t maxBytes) {
    auto [shown, cut] = shownPart(s, maxBytes);
    return cut ? fmt::format("{}... ({} bytes)", shown, s.size()) : shown;
}

std::string doubleQuotedName(std::string_view name) {
    std::string q = "\"";
    for (char c : name) {
        if (c == '"') q += '"';
        q += c;
    }
    return q + "\"";
}

std::string quotedText(std::string_view s, std::size_t maxBytes) {
    auto [shown, cut] = shownPart(s, maxBytes);
    return cut ? fmt::format("\"{}...\" ({} bytes)", shown, s.size()) : fmt::format("\"{}\"", shown);
}

std::string plural(std::size_t n, std::string_view one, std::string_view many) { return fmt::format("{} {}", n, n == 1 ? one : many); }

}  // namespace vol
