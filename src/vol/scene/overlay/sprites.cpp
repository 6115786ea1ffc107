#include "vol/scene/overlay/sprites.h"

#include <algorithm>

namespace vol {

namespace {
std::uint32_t byte(float v) { return static_cast<std::uint32_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }
}  // namespace

std::uint32_t premultipliedTexel(const Rgba& c) {
    return byte(c.r * c.a) | byte(c.g * c.a) << 8 | byte(c.b * c.a) << 16 | byte(c.a) << 24;
}

void SpriteLayer::addImage(int x, int y, int width, int height, std::span<const std::uint32_t> premultiplied) {
    if (width <= 0 || height <= 0) return;
    sprites.push_back({x, y, width, height, static_cast<std::uint32_t>(texels.size())});
    texels.insert(texels.end(), premultiplied.begin(), premultiplied.begin() + static_cast<std::ptrdiff_t>(width) * height);
}

void SpriteLayer::addText(const AlphaBitmap& text, int x, int y, const Rgba& colour, std::string_view utf8, int pixels) {
    if (text.width <= 0 || text.height <= 0) return;
    sprites.push_back({x, y, text.width, text.height, static_cast<std::uint32_t>(texels.size()), SpriteKind::Text,
                       static_cast<std::uint32_t>(texts.size())});
    texts.push_back({std::string(utf8), pixels, colour, text.origin, text.baseline});
    for (std::uint8_t a : text.alpha) texels.push_back(premultipliedTexel({colour.r, colour.g, colour.b, colour.a * static_cast<float>(a) / 255.0f}));
}

void SpriteLayer::addRect(int x, int y, int width, int height, const Rgba& colour) {
    if (width <= 0 || height <= 0) return;
    sprites.push_back({x, y, width, height, static_cast<std::uint32_t>(texels.size()), SpriteKind::Rect});
    texels.insert(texels.end(), static_cast<std::size_t>(width) * height, premultipliedTexel(colour));
}

void SpriteLayer::finish() {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a
    auto mix = [&h](std::uint64_t v) {
        h ^= v;
        h *= 1099511628211ull;
    };
    for (const Sprite& s : sprites) mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(s.x)) << 32 | static_cast<std::uint32_t>(s.y)), mix(static_cast<std::uint64_t>(s.width) << 32 | s.height), mix(s.offset);
    for (std::uint32_t t : texels) mix(t);
    hash = h | 1;  // never 0 once finished
}

}  // namespace vol
