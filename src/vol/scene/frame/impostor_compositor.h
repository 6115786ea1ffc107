#pragma once
// One impostor texel composited with one glyph's packed palette, front to back: what the CPU
// renderer's impostor items and the legend's glyph samples draw (the OpenGL fragment is the same loop
// in GLSL; every step of a segment is a formula of slicing/shading, shared by both languages).
#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "vol/scene/frame/glyph_resources.h"
#include "vol/slicing/shading/shading.h"
#include "vol/slicing/shading/shading_tables.h"
#include "vol/slicing/shading/texel_layout.h"

namespace vol {

/// impostorSegmentAlpha(a / 255, t, kThicknessScale) for every 8-bit opacity a and thickness byte t:
/// a segment's opacity without an exp2 per pixel (the same formula, evaluated once).
const std::array<std::array<float, 256>, 256>& impostorAlphaTable();

class ImpostorCompositor {
public:
    /// A glyph's packed palette (texel 0 its shading parameters), the type's textured materials (bit m)
    /// and texture pattern, the impostor's shading code, whether the frame is HD (specular applies),
    /// and the frame's tables: the light per intensity byte for this shading code, the specular term.
    ImpostorCompositor(const PackedPalette& palette, std::uint32_t texturedMask, int texturePattern, int shading, bool highDetail,
                       const shading::ByteTable& light, const shading::ByteTable& specularTerm);

    /// Calls under(premultiplied colour, alpha) for each segment of the texel, front to back. features:
    /// the weight of the surface features (texture, specular) there, topRightWeight() (1: all of them).
    template <class Under>
    void composite(const ImpostorTexel& tex, float features, Under&& under) {
        const float specular = specular_ * features;
        for (int s = 0; s < tex.segments; ++s) {
            const auto u = static_cast<std::size_t>(s);
            const Material& mat = material(tex.material[u]);
            const float alpha = mat.alpha[tex.thickness[u]];
            const std::size_t i0 = tex.intensity[u][mat.shading0], i1 = tex.intensity[u][mat.shading1];
            const float light = shading::impostorLight(light_[i0] + specular * specularTerm_[i0], light_[i1] + specular * specularTerm_[i1], mat.blend);
            const glm::vec3 colour = features == 1.0f ? mat.colour : mat.plain * (1.0f + (mat.texture - 1.0f) * features);
            under(shading::litColour(colour, shading::glyphLight(params_, light)) * alpha, alpha);
        }
    }

private:
    // A material decoded when first met (most impostors of a dense frame are hidden): colour (times the
    // texture's mean brightness), its row of the opacity table, the two stored shading opacities
    // nearest its own and the weight of the second.
    struct Material {
        glm::vec3 colour, plain;  // with the texture's mean brightness, without
        float texture;            // that brightness factor (1 where the texture does not modulate it)
        const float* alpha;
        std::size_t shading0, shading1;
        float blend;
    };
    const Material& material(unsigned m) {
        if (!((decoded_ >> m) & 1u)) decode(m);
        return material_[m];
    }
    void decode(unsigned m);

    const PackedPalette& palette_;
    const shading::ByteTable& light_;
    const shading::ByteTable& specularTerm_;
    glm::vec4 params_;  // palette texel 0
    float specular_ = 0.0f, textureFactor_ = 1.0f;
    std::uint32_t texturedMask_ = 0, decoded_ = 0;
    std::array<Material, kMaxMaterials + 1> material_;
};

}  // namespace vol
