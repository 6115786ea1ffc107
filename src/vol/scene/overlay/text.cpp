#include "vol/scene/overlay/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>

namespace vol {

namespace {

struct CachedGlyph {
    int width = 0, height = 0, left = 0, top = 0;
    long advance = 0;  // 26.6
    unsigned index = 0;
    std::vector<std::uint8_t> alpha;
};

}  // namespace

struct Font::Impl {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    mutable std::mutex mutex;
    mutable std::map<std::pair<char32_t, int>, CachedGlyph> glyphs;
    mutable int size = 0;
    mutable std::size_t measured = 0;  // code points measured by width() and fit(), for tests

    void setSize(int pixels) const {
        if (size == pixels) return;
        FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixels));
        size = pixels;
    }

    const CachedGlyph& glyph(char32_t c, int pixels) const {
        auto [it, added] = glyphs.try_emplace({c, pixels});
        if (!added) return it->second;
        setSize(pixels);
        CachedGlyph& g = it->second;
        g.index = FT_Get_Char_Index(face, c);
        if (g.index == 0 && c != U'\uFFFD') g.index = FT_Get_Char_Index(face, U'\uFFFD');
        if (FT_Load_Glyph(face, g.index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) return g;
        const FT_GlyphSlot slot = face->glyph;
        const FT_Bitmap& b = slot->bitmap;
        g.width = static_cast<int>(b.width);
        g.height = static_cast<int>(b.rows);
        g.left = slot->bitmap_left;
        g.top = slot->bitmap_top;
        g.advance = slot->advance.x;
        g.alpha.resize(static_cast<std::size_t>(g.width) * g.height);
        for (int y = 0; y < g.height; ++y)
            for (int x = 0; x < g.width; ++x) {
                std::uint8_t v = b.buffer[y * b.pitch + x];
                if (b.pixel_mode == FT_PIXEL_MODE_MONO) v = (b.buffer[y * b.pitch + x / 8] >> (7 - x % 8)) & 1 ? 255 : 0;
                g.alpha[static_cast<std::size_t>(y) * g.width + x] = v;
            }
        return g;
    }

    long kerning(unsigned left, unsigned right) const {
        if (!left || !right || !FT_HAS_KERNING(face)) return 0;
        FT_Vector d{};
        FT_Get_Kerning(face, left, right, FT_KERNING_DEFAULT, &d);
        return d.x;
    }
};

Font::Font(const std::string& path) : path_(path), impl_(std::make_unique<Impl>()) {
    if (FT_Init_FreeType(&impl_->library) != 0) throw std::runtime_error("Font: FreeType failed to start");
    if (FT_New_Face(impl_->library, path.c_str(), 0, &impl_->face) != 0) {
        FT_Done_FreeType(impl_->library);
        impl_->library = nullptr;
        throw std::runtime_error(fmt::format("{}: not a font FreeType can open (install fonts-dejavu-core, or set VOL_FONT)", path));
    }
}

Font::~Font() {
    if (impl_->face) FT_Done_Face(impl_->face);
    if (impl_->library) FT_Done_FreeType(impl_->library);
}

std::string Font::standardPath() {
    if (const char* p = std::getenv("VOL_FONT"); p && *p) return p;
    return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

const Font& Font::standard() {
    static const Font font(standardPath());
    return font;
}

char32_t nextCodePoint(std::string_view s, std::size_t& i) {
    const auto b = static_cast<unsigned char>(s[i]);
    const int n = b < 0x80 ? 0 : (b >> 5) == 6 ? 1 : (b >> 4) == 14 ? 2 : (b >> 3) == 30 ? 3 : -1;
    if (n < 0 || i + static_cast<std::size_t>(n) >= s.size()) {  // a stray byte, or cut short
        ++i;
        return U'\uFFFD';
    }
    char32_t c = n == 0 ? b : n == 1 ? (b & 0x1F) : n == 2 ? (b & 0x0F) : (b & 0x07);
    for (int k = 1; k <= n; ++k) {
        const auto cb = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
        if ((cb >> 6) != 2) {
            ++i;
            return U'\uFFFD';
        }
        c = (c << 6) | (cb & 0x3F);
    }
    i += static_cast<std::size_t>(n) + 1;
    return c;
}

std::vector<char32_t> decodeUtf8(std::string_view s) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < s.size();) out.push_back(nextCodePoint(s, i));
    return out;
}

void appendUtf8(std::string& out, char32_t v) {
    if (v < 0x80) {
        out += static_cast<char>(v);
    } else if (v < 0x800) {
        out += static_cast<char>(0xC0 | (v >> 6));
        out += static_cast<char>(0x80 | (v & 0x3F));
    } else if (v < 0x10000) {
        out += static_cast<char>(0xE0 | (v >> 12));
        out += static_cast<char>(0x80 | ((v >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (v & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (v >> 18));
        out += static_cast<char>(0x80 | ((v >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((v >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (v & 0x3F));
    }
}

int Font::ascent(int pixels) const {
    std::lock_guard lock(impl_->mutex);
    impl_->setSize(pixels);
    return static_cast<int>((impl_->face->size->metrics.ascender + 63) >> 6);
}

int Font::descent(int pixels) const {
    std::lock_guard lock(impl_->mutex);
    impl_->setSize(pixels);
    return static_cast<int>((-impl_->face->size->metrics.descender + 63) >> 6);
}

int Font::width(std::string_view utf8, int pixels) const {
    std::lock_guard lock(impl_->mutex);
    long pen = 0;
    unsigned previous = 0;
    for (std::size_t i = 0; i < utf8.size();) {
        const CachedGlyph& g = impl_->glyph(nextCodePoint(utf8, i), pixels);
        pen += impl_->kerning(previous, g.index) + g.advance;
        previous = g.index;
        ++impl_->measured;
    }
    return static_cast<int>((pen + 63) >> 6);
}

std::string Font::fit(std::string_view utf8, int pixels, int maxWidth) const {
    std::lock_guard lock(impl_->mutex);
    const long limit = static_cast<long>(maxWidth) * 64;
    const CachedGlyph& dots = impl_->glyph(U'\u2026', pixels);
    // One pass: the pen after each code point; `cut` is the longest prefix whose pen plus the
    // ellipsis (kerned after it) fits. The pass ends where the pen alone passes the width, so a
    // label of a megabyte costs what its visible part costs.
    std::string out;
    std::size_t cut = 0;  // bytes of `out` kept when the text does not fit
    long pen = 0;
    unsigned previous = 0;
    for (std::size_t i = 0; i < utf8.size();) {
        const char32_t c = nextCodePoint(utf8, i);
        const CachedGlyph& g = impl_->glyph(c, pixels);
        ++impl_->measured;
        pen += impl_->kerning(previous, g.index) + g.advance;
        previous = g.index;
        if (pen > limit) {
            out.resize(cut);
            return out + "\u2026";
        }
        appendUtf8(out, c);
        if (pen + impl_->kerning(g.index, dots.index) + dots.advance <= limit) cut = out.size();
    }
    return out;
}

std::size_t Font::measuredCodePoints() const {
    std::lock_guard lock(impl_->mutex);
    return impl_->measured;
}

AlphaBitmap Font::render(std::string_view utf8, int pixels) const {
    const int asc = ascent(pixels), desc = descent(pixels);
    std::lock_guard lock(impl_->mutex);
    const std::vector<char32_t> text = decodeUtf8(utf8);
    // Pen positions first (26.6), then the box they need.
    struct Placed {
        const CachedGlyph* glyph;
        long pen;
    };
    std::vector<Placed> placed;
    long pen = 0;
    unsigned previous = 0;
    int minX = 0, maxX = 0;
    for (char32_t c : text) {
        const CachedGlyph& g = impl_->glyph(c, pixels);
        pen += impl_->kerning(previous, g.index);
        placed.push_back({&g, pen});
        const int x = static_cast<int>(pen >> 6) + g.left;
        minX = std::min(minX, x);
        maxX = std::max(maxX, x + g.width);
        pen += g.advance;
        previous = g.index;
    }
    maxX = std::max(maxX, static_cast<int>((pen + 63) >> 6));
    AlphaBitmap out;
    out.width = maxX - minX;
    out.height = asc + desc;
    out.baseline = asc;
    out.origin = -minX;
    out.alpha.assign(static_cast<std::size_t>(std::max(0, out.width)) * out.height, 0);
    for (const Placed& p : placed) {
        const CachedGlyph& g = *p.glyph;
        const int x0 = static_cast<int>(p.pen >> 6) + g.left - minX, y0 = asc - g.top;
        for (int y = 0; y < g.height; ++y) {
            const int ty = y0 + y;
            if (ty < 0 || ty >= out.height) continue;
            for (int x = 0; x < g.width; ++x) {
                const int tx = x0 + x;
                if (tx < 0 || tx >= out.width) continue;
                std::uint8_t& d = out.alpha[static_cast<std::size_t>(ty) * out.width + tx];
                d = std::max(d, g.alpha[static_cast<std::size_t>(y) * g.width + x]);
            }
        }
    }
    return out;
}

std::string fitText(const Font& font, std::string_view utf8, int size, int pixels) { return font.fit(utf8, size, pixels); }

std::vector<std::string> wrapText(const Font& font, std::string_view utf8, int size, int pixels, int maxLines) {
    std::vector<std::string> lines;
    std::string_view rest = utf8;
    while (!rest.empty() && static_cast<int>(lines.size()) < maxLines) {
        rest.remove_prefix(std::min(rest.size(), rest.find_first_not_of(' ')));
        if (rest.empty()) break;
        if (static_cast<int>(lines.size()) == maxLines - 1 || font.width(rest, size) <= pixels) {  // the last line: the rest, cut
            lines.push_back(fitText(font, rest, size, pixels));
            break;
        }
        // the longest run of whole words that fits
        std::size_t end = 0;
        for (std::size_t blank = rest.find(' '); blank != std::string_view::npos; blank = rest.find(' ', blank + 1)) {
            if (font.width(rest.substr(0, blank), size) > pixels) break;
            end = blank;
        }
        if (end == 0) {  // one word wider than a line
            lines.push_back(fitText(font, rest.substr(0, rest.find(' ')), size, pixels));
            rest.remove_prefix(std::min(rest.size(), rest.find(' ')));
        } else {
            lines.emplace_back(rest.substr(0, end));
            rest.remove_prefix(end);
        }
    }
    return lines;
}

}  // namespace vol
