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
// The shown part of s and whether it was cut.
std::pair<std::string, bool> shownPart(std::string_view s, std::size_t maxBytes) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    std::string out;
    std::size_t i = 0;
    while (i < s.size()) {
        const std::size_t len = validSequence(p, i, s.size());
        const bool escaped = len == 0 || (len == 1 && (p[i] < 0x20 || p[i] == 0x7F));  // invalid or control: \xNN
        const std::size_t shown = escaped ? 4 : len;
        if (out.size() + shown > maxBytes) break;
        if (escaped) out += fmt::format("\\x{:02X}", p[i]), ++i;
        else out.append(s.substr(i, len)), i += len;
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
