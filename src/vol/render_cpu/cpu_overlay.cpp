// The CPU backend's sprites: each premultiplied RGBA8 texel "over" the pixel it covers, last, over
// the glyphs (scene/sprites.h).
#include <algorithm>

#include "vol/render_cpu/detail/cpu_draw.h"

namespace vol::cpu {

void drawSprites(const FrameContext& c, int rowBegin, int rowEnd) {
    const SpriteLayer& layer = c.frame->sprites;
    CpuTarget& f = *c.target;
    for (const Sprite& s : layer.sprites) {
        const int x0 = std::max(0, s.x), x1 = std::min(f.width, s.x + s.width);
        const int y0 = std::max({0, rowBegin, s.y}), y1 = std::min({f.height, rowEnd, s.y + s.height});
        for (int y = y0; y < y1; ++y) {
            const std::uint32_t* src = &layer.texels[s.offset + static_cast<std::size_t>(y - s.y) * s.width];
            glm::vec4* dst = &f.pixels[static_cast<std::size_t>(y) * f.width];
            for (int x = x0; x < x1; ++x) {
                const std::uint32_t t = src[x - s.x];
                if (t == 0) continue;
                const glm::vec4 p(static_cast<float>(t & 0xFF), static_cast<float>((t >> 8) & 0xFF), static_cast<float>((t >> 16) & 0xFF),
                                  static_cast<float>(t >> 24));
                const glm::vec4 v = p * (1.0f / 255.0f);
                dst[x] = v + dst[x] * (1.0f - v.a);
            }
        }
    }
}

}  // namespace vol::cpu
