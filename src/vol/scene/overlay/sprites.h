#pragma once
// Screen-space images drawn over a frame (DESIGN 11): axis labels and titles, the legend's ramps,
// swatches and sample glyphs, notes. The core makes every pixel of them (text through FreeType,
// scene/overlay/text.h); a backend only blends each sprite at its whole-pixel position, premultiplied "over",
// so the CPU and OpenGL renderers draw the same pixels.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vol/glyphs/palette.h"
#include "vol/scene/overlay/text.h"

namespace vol {

// What made a sprite, for the vector pictures (export/vector_overlay.h), which draw text as text and
// rectangles as rectangles from the same layer the renderers blend.
enum class SpriteKind : std::uint8_t { Image, Text, Rect };

struct Sprite {
    int x = 0, y = 0;           // top-left pixel in the image, row 0 at the top
    int width = 0, height = 0;
    std::uint32_t offset = 0;   // first texel in SpriteLayer::texels; rows top to bottom
    SpriteKind kind = SpriteKind::Image;
    std::uint32_t text = 0;     // Text: its index in SpriteLayer::texts
};

// The text a Text sprite shows, as it was rasterized.
struct SpriteText {
    std::string utf8;
    int pixels = 12;            // the em size
    Rgba colour;                // straight alpha
    int originX = 0, baseline = 0;  // the pen's start in the sprite: columns from its left, rows from its top
};

struct SpriteLayer {
    std::vector<Sprite> sprites;         // in drawing order
    std::vector<std::uint32_t> texels;   // premultiplied RGBA8, r | g << 8 | b << 16 | a << 24
    std::vector<SpriteText> texts;       // of the Text sprites
    std::uint64_t hash = 0;              // of sprites and texels (finish()): a GPU copy is remade when it changes

    bool empty() const { return sprites.empty(); }
    void clear() {
        sprites.clear();
        texels.clear();
        texts.clear();
        hash = 0;
    }
    /// Adds premultiplied texels (width * height, rows top to bottom) at (x, y).
    void addImage(int x, int y, int width, int height, std::span<const std::uint32_t> premultiplied);
    /// Adds text coverage in a colour (straight alpha), its top-left at (x, y); `utf8` and `pixels` say
    /// what was rasterized (kept for the vector pictures).
    void addText(const AlphaBitmap& text, int x, int y, const Rgba& colour, std::string_view utf8, int pixels);
    /// Adds a filled rectangle.
    void addRect(int x, int y, int width, int height, const Rgba& colour);
    /// Computes the hash.
    void finish();
};

/// Packs a straight-alpha colour as a premultiplied RGBA8 texel.
std::uint32_t premultipliedTexel(const Rgba& colour);

}  // namespace vol
