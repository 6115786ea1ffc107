#pragma once
// Text for axes and legends (DESIGN 11), rasterized once by the core with FreeType into coverage
// bitmaps, so every renderer draws the same pixels. The font is DejaVu Sans from Debian's
// fonts-dejavu-core (VOL_FONT names another TrueType file).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace vol {

/// 8-bit coverage, row 0 at the top.
struct AlphaBitmap {
    int width = 0, height = 0;
    int baseline = 0;                // rows from the top to the baseline
    int origin = 0;                  // columns from the left to where the pen starts (a first glyph's negative bearing)
    std::vector<std::uint8_t> alpha; // width * height

    std::uint8_t at(int x, int y) const { return alpha[static_cast<std::size_t>(y) * width + x]; }
};

class Font {
public:
    /// Opens a TrueType/OpenType file. @throws std::runtime_error naming the file when FreeType cannot.
    explicit Font(const std::string& path);
    ~Font();
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    /// The process's font: $VOL_FONT, else DejaVu Sans. @throws std::runtime_error when neither opens
    /// (install fonts-dejavu-core).
    static const Font& standard();
    /// The path standard() opens.
    static std::string standardPath();

    /// The text (UTF-8; invalid bytes show as U+FFFD) at a pixel size (the em height), with kerning;
    /// one line. Thread-safe.
    AlphaBitmap render(std::string_view utf8, int pixels) const;
    /// Advance width of the text in pixels (what render() would make, without drawing).
    int width(std::string_view utf8, int pixels) const;
    /// The longest start of the text (whole code points) that fits in `maxWidth` pixels, ending in
    /// "…" when cut; the whole text when it fits. Linear in the part measured: it stops where the
    /// text passes the width.
    std::string fit(std::string_view utf8, int pixels, int maxWidth) const;
    /// Code points measured so far by width() and fit() (tests count the work of a layout with it).
    std::size_t measuredCodePoints() const;
    /// Ascender and descender of a size, pixels (line height = ascent + descent).
    int ascent(int pixels) const;
    int descent(int pixels) const;
    const std::string& path() const { return path_; }

    struct Impl;

private:
    std::string path_;
    std::unique_ptr<Impl> impl_;
};

/// Decodes UTF-8 into code points (U+FFFD for invalid sequences).
std::vector<char32_t> decodeUtf8(std::string_view text);
/// The next code point of UTF-8 text at byte i (U+FFFD for an invalid byte), i moved past it.
char32_t nextCodePoint(std::string_view text, std::size_t& i);
/// Appends a code point as UTF-8.
void appendUtf8(std::string& out, char32_t codePoint);
/// The text cut to at most `pixels` wide, ending in "…" when cut (whole code points): font.fit().
std::string fitText(const Font& font, std::string_view utf8, int size, int pixels);
/// The text in at most `maxLines` lines of at most `pixels` wide, broken at blanks (a word wider than a
/// line is cut there); the last line ends in "…" when the text does not fit.
std::vector<std::string> wrapText(const Font& font, std::string_view utf8, int size, int pixels, int maxLines);

}  // namespace vol
