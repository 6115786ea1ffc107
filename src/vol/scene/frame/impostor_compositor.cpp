#include "vol/scene/frame/impostor_compositor.h"

#include <memory>

namespace vol {

namespace sh = vol::shading;

const std::array<std::array<float, 256>, 256>& impostorAlphaTable() {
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

ImpostorCompositor::ImpostorCompositor(const PackedPalette& palette, std::uint32_t texturedMask, int texturePattern, int shading, bool highDetail,
                                       const sh::ByteTable& light, const sh::ByteTable& specularTerm)
    : palette_(palette), light_(light), specularTerm_(specularTerm), params_(sh::decodePaletteParams(palette[0])) {
    specular_ = highDetail ? sh::shadingSpecular(shading, sh::paletteSpecular(params_)) : 0.0f;
    const float texture = sh::paletteTexture(params_);
    texturedMask_ = texture > 0.0f ? texturedMask : 0u;
    textureFactor_ = sh::meanTextureFactor(texture, texturePattern);
}

void ImpostorCompositor::decode(unsigned m) {
    decoded_ |= 1u << m;
    const std::uint32_t rgba = palette_[m];
    const float k = ((texturedMask_ >> m) & 1u) ? textureFactor_ : 1.0f;
    const glm::vec4 c = sh::unpackRgba(rgba);
    const auto k0 = static_cast<std::size_t>(sh::impostorShadingLow(c.a));
    const glm::vec3 plain(c.r, c.g, c.b);
    material_[m] = {plain * k, plain, k, impostorAlphaTable()[rgba >> 24].data(), k0, k0 + 1, sh::impostorShadingBlend(c.a)};
}

}  // namespace vol
