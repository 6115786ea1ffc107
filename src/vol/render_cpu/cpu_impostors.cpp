// The CPU backend's impostor items: each a screen-aligned square of the impostor's texels, nearest
// texel per pixel centre, its segments composited front to back with the glyph's palette
// (scene/frame/impostor_compositor.h).
#include <algorithm>
#include <cmath>
#include <optional>

#include "vol/render_cpu/detail/cpu_draw.h"
#include "vol/scene/frame/impostor_compositor.h"

namespace vol::cpu {

void drawImpostor(const FrameContext& c, const FrameItem& item, const Band& band) {
    const FrameList& f = *c.frame;
    const Impostor& im = *f.impostors[item.resource];
    if (im.occupied.empty()) return;
    const float half = im.extent * item.scale;  // the image's half side, pixels
    if (!(half > 0.0f)) return;
    const float left = item.x - half, top = item.y - half;
    const float pixelsPerTexel = 2.0f * half / static_cast<float>(im.size), texelsPerPixel = 1.0f / pixelsPerTexel;
    // Only the pixels whose centre falls on an occupied texel.
    const int x0 = std::max(0, static_cast<int>(std::floor(left + static_cast<float>(im.occupied.minX) * pixelsPerTexel)));
    const int x1 = std::min(band.width - 1, static_cast<int>(std::ceil(left + static_cast<float>(im.occupied.maxX + 1) * pixelsPerTexel)));
    const int y0 = std::max(band.rowBegin, static_cast<int>(std::floor(top + static_cast<float>(im.occupied.minY) * pixelsPerTexel)));
    const int y1 = std::min(band.rowEnd - 1, static_cast<int>(std::ceil(top + static_cast<float>(im.occupied.maxY + 1) * pixelsPerTexel)));
    if (x0 > x1 || y0 > y1) return;
    // The compositor (the glyph's palette) is made when the first visible texel needs it: most
    // impostors of a dense frame are hidden, and the palettes of a million glyphs are read in depth
    // order, at random.
    std::optional<ImpostorCompositor> compositor;
    const int shading = shadingCode(im.shading);
    for (int y = y0; y <= y1; ++y) {
        const int ty = static_cast<int>(std::floor((static_cast<float>(y) + 0.5f - top) * texelsPerPixel));
        if (ty < 0 || ty >= im.size) continue;
        glm::vec4* row = band.row(y);
        const ImpostorTexel* texels = &im.texel(0, ty);
        for (int x = x0; x <= x1; ++x) {
            glm::vec4& dst = row[x];
            if (dst.a >= kOpaque) continue;
            const float fx = (static_cast<float>(x) + 0.5f - left) * texelsPerPixel;
            const int tx = static_cast<int>(fx);
            if (fx < 0.0f || tx >= im.size) continue;
            const ImpostorTexel& tex = texels[tx];
            if (tex.segments == 0) continue;
            if (!compositor)
                compositor.emplace(f.table->palettes[item.glyph], f.table->texturedMask, static_cast<int>(f.table->texturePattern), shading,
                                   f.mode == RenderMode::HighDetail, c.light[static_cast<std::size_t>(shading)], c.specular);
            const float features = shading::topRightWeight(f.table->topRight ? 1 : 0, static_cast<float>(tx), static_cast<float>(ty), static_cast<float>(im.size));
            compositor->composite(tex, features, [&](const glm::vec3& premultiplied, float alpha) { band.under(x, dst, premultiplied, alpha); });
        }
    }
}

}  // namespace vol::cpu
