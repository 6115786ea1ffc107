// The CPU backend's overlay: the frame list's lines (each pixel a line crosses, "over" it in the line's
// colour: under the glyphs, or last) and its sprites (each premultiplied RGBA8 texel "over" the pixel it
// covers, last, over the glyphs; scene/overlay/sprites.h).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "vol/render_cpu/detail/cpu_draw.h"

namespace vol::cpu {

namespace {

// A sprite texel (premultiplied RGBA8) "over" a premultiplied pixel.
inline void over(std::uint32_t t, glm::vec4& dst) {
    const glm::vec4 v = glm::vec4(static_cast<float>(t & 0xFF), static_cast<float>((t >> 8) & 0xFF), static_cast<float>((t >> 16) & 0xFF),
                                  static_cast<float>(t >> 24)) *
                        (1.0f / 255.0f);
    dst = v + dst * (1.0f - v.a);
}

// Every texel of the layer's sprites in rows rowBegin..rowEnd-1 of a width x height picture.
template <class Blend>
void forSpriteTexels(const SpriteLayer& layer, int width, int height, int rowBegin, int rowEnd, Blend&& blend) {
    for (const Sprite& s : layer.sprites) {
        const int x0 = std::max(0, s.x), x1 = std::min(width, s.x + s.width);
        const int y0 = std::max({0, rowBegin, s.y}), y1 = std::min({height, rowEnd, s.y + s.height});
        for (int y = y0; y < y1; ++y) {
            const std::uint32_t* src = &layer.texels[s.offset + static_cast<std::size_t>(y - s.y) * s.width];
            for (int x = x0; x < x1; ++x)
                if (const std::uint32_t t = src[x - s.x]) blend(x, y, t);
        }
    }
}

// The pixels of a line in rows rowBegin..rowEnd-1 of a width x height picture: a DDA, one sample per
// pixel step (a pixel may come twice).
template <class Blend>
void forLinePixels(const LineSegment& l, const Projector& projector, int width, int height, int rowBegin, int rowEnd, Blend&& blend) {
    const glm::vec3 a = projector.project(l.a), b = projector.project(l.b);
    const float len = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
    if (!(len < 1e6f)) return;  // behind a perspective eye, or not finite
    const int steps = std::max(1, static_cast<int>(std::ceil(len)));
    const int y0 = std::max(0, rowBegin), y1 = std::min(height, rowEnd);
    for (int i = 0; i <= steps; ++i) {
        const float t = static_cast<float>(i) / steps;
        const int x = static_cast<int>(std::floor(a.x + (b.x - a.x) * t));
        const int y = static_cast<int>(std::floor(a.y + (b.y - a.y) * t));
        if (x < 0 || y < y0 || x >= width || y >= y1) continue;
        blend(x, y);
    }
}

}  // namespace

void drawLines(const FrameContext& c, bool over, int rowBegin, int rowEnd) {
    CpuTarget& f = *c.target;
    for (const LineSegment& l : c.frame->lines) {
        if (l.over != over) continue;
        const glm::vec4 src = l.premultiplied();
        forLinePixels(l, c.projector, f.width, f.height, rowBegin, rowEnd, [&](int x, int y) {
            glm::vec4& d = f.pixels[static_cast<std::size_t>(y) * f.width + x];
            d = src + d * (1.0f - l.alpha);
        });
    }
}

void drawSprites(const FrameContext& c, int rowBegin, int rowEnd) {
    CpuTarget& f = *c.target;
    forSpriteTexels(c.frame->sprites, f.width, f.height, rowBegin, rowEnd,
                    [&](int x, int y, std::uint32_t t) { over(t, f.pixels[static_cast<std::size_t>(y) * f.width + x]); });
}

}  // namespace vol::cpu

namespace vol {

void drawLines(std::span<const LineSegment> lines, const Camera& camera, RgbaImage& image) {
    // The same "over" as on a float target, each pixel read from and rounded back to 8 bits.
    const Projector projector = camera.projector(image.width, image.height);
    for (const LineSegment& l : lines) {
        const glm::vec4 src = l.premultiplied();
        cpu::forLinePixels(l, projector, image.width, image.height, 0, image.height, [&](int x, int y) {
            std::uint8_t* p = image.at(x, y);
            const glm::vec4 d = src + glm::vec4(p[0], p[1], p[2], p[3]) * (1.0f / 255.0f) * (1.0f - l.alpha);
            for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>(std::clamp(d[k], 0.0f, 1.0f) * 255.0f + 0.5f);
        });
    }
}

void drawSprites(const SpriteLayer& layer, RgbaImage& image) {
    // The same "over" as on a float target, each pixel read from and rounded back to 8 bits; bands of
    // rows in parallel.
    constexpr int kRows = 32;
    tbb::parallel_for(0, (image.height + kRows - 1) / kRows, [&](int band) {
        cpu::forSpriteTexels(layer, image.width, image.height, band * kRows, (band + 1) * kRows, [&](int x, int y, std::uint32_t t) {
            std::uint8_t* p = image.at(x, y);
            glm::vec4 d = glm::vec4(p[0], p[1], p[2], p[3]) * (1.0f / 255.0f);
            cpu::over(t, d);
            for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>(std::clamp(d[k], 0.0f, 1.0f) * 255.0f + 0.5f);
        });
    });
}

}  // namespace vol
