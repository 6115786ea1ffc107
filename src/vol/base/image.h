#pragma once
// An 8-bit RGBA image, rows top to bottom, 4 bytes per pixel.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace vol {

struct RgbaImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> pixels;  // width * height * 4

    RgbaImage() = default;
    RgbaImage(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 4, 0) {}
    std::uint8_t* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
    const std::uint8_t* at(int x, int y) const { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

/// `src` enlarged (or shrunk) to width x height into `out`: each pixel the source pixel its centre
/// falls in (nearest). An empty source gives a black image.
inline void resizeNearest(const RgbaImage& src, int width, int height, RgbaImage& out) {
    if (out.width != width || out.height != height) out = RgbaImage(width, height);
    if (src.width <= 0 || src.height <= 0) {
        std::fill(out.pixels.begin(), out.pixels.end(), std::uint8_t{0});
        return;
    }
    std::vector<int> column(static_cast<std::size_t>(width));
    for (int x = 0; x < width; ++x)
        column[static_cast<std::size_t>(x)] = static_cast<int>((2 * static_cast<long long>(x) + 1) * src.width / (2 * static_cast<long long>(width)));
    for (int y = 0; y < height; ++y) {
        const int sy = static_cast<int>((2 * static_cast<long long>(y) + 1) * src.height / (2 * static_cast<long long>(height)));
        const std::uint8_t* row = src.at(0, sy);
        std::uint8_t* dst = out.at(0, y);
        for (int x = 0; x < width; ++x) std::memcpy(dst + 4 * x, row + 4 * column[static_cast<std::size_t>(x)], 4);
    }
}

}  // namespace vol
