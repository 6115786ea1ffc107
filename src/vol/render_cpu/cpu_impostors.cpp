// The CPU backend's impostor items: each a screen-aligned square of the impostor's texels, nearest
// texel per pixel centre, its segments composited back to front with the glyph's palette.
#include <algorithm>
#include <cmath>

#include "vol/render_cpu/detail/cpu_draw.h"
#include "vol/scene/shading.h"

namespace vol::cpu {

namespace sh = vol::shading;

void drawImpostor(const FrameContext& c, const FrameItem& item, int rowBegin, int rowEnd) {
    const FrameList& f = *c.frame;
    const Impostor& im = *f.impostors[item.resource];
    CpuTarget& t = *c.target;
    const float half = im.extent * item.scale;  // the image's half side, pixels
    const float left = item.x - half, top = item.y - half;
    const int x0 = std::max(0, static_cast<int>(std::floor(left))), x1 = std::min(t.width - 1, static_cast<int>(std::ceil(item.x + half)));
    const int y0 = std::max(rowBegin, static_cast<int>(std::floor(top))), y1 = std::min(rowEnd - 1, static_cast<int>(std::ceil(item.y + half)));
    if (x0 > x1 || y0 > y1 || !(half > 0.0f)) return;
    const float texelsPerPixel = static_cast<float>(im.size) / (2.0f * half);
    const PackedPalette& packed = f.table->palettes[item.glyph];
    const float specular = f.mode == RenderMode::HighDetail ? channel(packed[0], 0) : 0.0f;
    const float texture = channel(packed[0], 1);
    const float textureFactor = sh::meanTextureFactor(texture);
    const std::uint32_t texturedMask = texture > 0.0f ? f.table->texturedMask : 0u;
    // Palette entries as the segments need them, decoded once per item.
    std::array<glm::vec3, kMaxMaterials + 1> colour;
    std::array<float, kMaxMaterials + 1> log2Transmit;
    std::uint32_t decoded = 0;
    auto material = [&](int m) {
        if (!((decoded >> m) & 1u)) {
            decoded |= 1u << m;
            colour[m] = {channel(packed[m], 0), channel(packed[m], 1), channel(packed[m], 2)};
            log2Transmit[m] = sh::log2Transmittance(channel(packed[m], 3));
        }
    };
    for (int y = y0; y <= y1; ++y) {
        const int ty = static_cast<int>(std::floor((static_cast<float>(y) + 0.5f - top) * texelsPerPixel));
        if (ty < 0 || ty >= im.size) continue;
        glm::vec4* row = &t.pixels[static_cast<std::size_t>(y) * t.width];
        for (int x = x0; x <= x1; ++x) {
            const int tx = static_cast<int>(std::floor((static_cast<float>(x) + 0.5f - left) * texelsPerPixel));
            if (tx < 0 || tx >= im.size) continue;
            const ImpostorTexel& tex = im.texel(tx, ty);
            glm::vec4& dst = row[x];
            for (int s = tex.segments - 1; s >= 0; --s) {
                const int m = tex.material[static_cast<std::size_t>(s)];
                material(m);
                const float alpha = sh::slabAlpha(log2Transmit[m], tex.thickness[static_cast<std::size_t>(s)] / ImpostorTexel::kThicknessScale);
                if (alpha <= 0.0f) continue;
                const float i = tex.intensity[static_cast<std::size_t>(s)];
                float light = im.shading == Shading::Lambert ? sh::lambertLight(f.ambient, i, specular, c.specular[static_cast<std::size_t>(i)])
                              : im.shading == Shading::DepthGrading ? sh::depthGradeLight(i)
                                                                    : 1.0f;
                if ((texturedMask >> m) & 1u) light *= textureFactor;
                const glm::vec3 rgb = sh::litColour(colour[m], light);
                dst = glm::vec4(rgb * alpha, alpha) + dst * (1.0f - alpha);
            }
        }
    }
}

}  // namespace vol::cpu
