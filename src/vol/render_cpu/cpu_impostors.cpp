// The CPU backend's impostor items: each a screen-aligned square of the impostor's texels, nearest
// texel per pixel centre, its segments composited back to front with the glyph's palette.
#include <algorithm>
#include <cmath>
#include <memory>

#include "vol/render_cpu/detail/cpu_draw.h"
#include "vol/slicing/shading/shading.h"
#include "vol/slicing/shading/texel_layout.h"

namespace vol::cpu {

namespace sh = vol::shading;

namespace {

// slabAlpha(log2Transmittance(a / 255), t / kThicknessScale) for every 8-bit opacity a and thickness
// byte t: the impostor texel's opacity without an exp2 per pixel (the same formula, evaluated once).
const std::array<std::array<float, 256>, 256>& alphaTable() {
    static const auto table = [] {
        auto t = std::make_unique<std::array<std::array<float, 256>, 256>>();
        for (int a = 0; a < 256; ++a)
            for (int k = 0; k < 256; ++k)
                (*t)[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)] =
                    a == 0 ? 0.0f : sh::impostorSegmentAlpha(static_cast<float>(a) / 255.0f, static_cast<float>(k), ImpostorTexel::kThicknessScale);
        return t;
    }();
    return *table;
}

}  // namespace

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
    const auto& alphas = alphaTable();
    // The palette is read when the first visible texel needs it: most impostors of a dense frame are
    // hidden, and the palettes of a million glyphs are read in depth order, at random.
    const PackedPalette* packed = nullptr;
    const int shading = shadingCode(im.shading);
    glm::vec4 params(0.0f);  // palette texel 0
    float specular = 0.0f, texture = 0.0f, textureFactor = 1.0f;
    std::uint32_t texturedMask = 0;
    const std::array<float, 256>& lightBase = c.light[static_cast<std::size_t>(shading)];
    // The glyph's materials, decoded when first met (most impostors of a dense frame are hidden):
    // colour (times the texture's mean brightness) and the row of the opacity table for its opacity.
    struct Material {
        glm::vec3 colour;
        const float* alpha;
        std::size_t shading0, shading1;  // the two stored shading opacities nearest the material's
        float blend;                     // and the weight of the second
    };
    std::array<Material, kMaxMaterials + 1> material;
    std::uint32_t decoded = 0;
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
            for (int s = 0; s < tex.segments; ++s) {  // front to back
                const unsigned m = tex.material[static_cast<std::size_t>(s)];
                if (!((decoded >> m) & 1u)) {
                    if (!packed) {
                        packed = &f.table->palettes[item.glyph];
                        params = sh::decodePaletteParams((*packed)[0]);
                        specular = f.mode == RenderMode::HighDetail ? sh::shadingSpecular(shading, sh::paletteSpecular(params)) : 0.0f;
                        texture = sh::paletteTexture(params);
                        texturedMask = texture > 0.0f ? f.table->texturedMask : 0u;
                        textureFactor = sh::meanTextureFactor(texture, static_cast<int>(f.table->texturePattern));
                    }
                    decoded |= 1u << m;
                    const std::uint32_t rgba = (*packed)[m];
                    const float k = ((texturedMask >> m) & 1u) ? textureFactor : 1.0f;
                    const glm::vec4 c4 = sh::unpackRgba(rgba);
                    const auto k0 = static_cast<std::size_t>(sh::impostorShadingLow(c4.a));
                    material[m] = {glm::vec3(c4.r, c4.g, c4.b) * k, alphas[rgba >> 24].data(), k0, k0 + 1, sh::impostorShadingBlend(c4.a)};
                }
                const Material& mat = material[m];
                const float alpha = mat.alpha[tex.thickness[static_cast<std::size_t>(s)]];
                const auto& intensities = tex.intensity[static_cast<std::size_t>(s)];
                const std::size_t i0 = intensities[mat.shading0], i1 = intensities[mat.shading1];
                const float light = sh::impostorLight(lightBase[i0] + specular * c.specular[i0], lightBase[i1] + specular * c.specular[i1], mat.blend);
                band.under(x, dst, sh::litColour(mat.colour, sh::glyphLight(params, light)) * alpha, alpha);
            }
        }
    }
}

}  // namespace vol::cpu
