#pragma once
// The byte layouts of palettes and impostor texels (texel_layout.inc, shared with the GLSL): their
// encoders and the C++ side of their decoders. One texel of a slice stack is a SliceTexel.
#include <array>
#include <cstdint>
#include <glm/vec4.hpp>

#include "vol/slicing/shading/shading.h"

namespace vol {

/// One texel of a slice stack: what the volume holds there, not a colour. Trivial, so that a stack's
/// texel array is allocated without a separate zeroing pass (the slicer writes every texel); use
/// SliceTexel{} for zero. The OpenGL renderer uploads it as it is (RGB8UI: r material, g intensity, b coverage).
struct SliceTexel {
    std::uint8_t material;   // label, 0 = empty
    std::uint8_t intensity;  // shading term in [0,1] as 0..255 (Lambert: n.V; depth grading: (i+1)/I)
    std::uint8_t coverage;   // fraction of the slab's samples that are occupied, 0..255
};

/// What the ray through one impostor texel meets, front to back.
struct ImpostorTexel {
    static constexpr int kMaxSegments = 3;
    /// Thickness unit: a segment of thickness byte t is t / kThicknessScale reference spacings
    /// (shading::referenceSpacing()) thick, which is its opacity exponent.
    static constexpr float kThicknessScale = 8.0f;
    std::uint8_t segments = 0;                             // 0 (empty) .. kMaxSegments
    std::array<std::uint8_t, kMaxSegments> material{};     // label of each segment
    std::array<std::uint8_t, kMaxSegments> thickness{};    // reference spacings * kThicknessScale, at most 255
    /// Shading intensity 0..255 of each segment at the opacities impostorShadingOpacity(0..2) (shading.h).
    std::array<std::array<std::uint8_t, 3>, kMaxSegments> intensity{};
};

namespace shading {

/// Texels per glyph palette: the empty material's (the shading parameters) and materials 1..7.
inline constexpr int kPaletteTexels = 8;
using PaletteTexels = std::array<std::uint32_t, kPaletteTexels>;

/// A colour and opacity in [0,1] (straight alpha) as an RGBA8 texel, r in the low byte.
constexpr std::uint32_t packRgba(float r, float g, float b, float a) {
    auto q = [](float v) { return static_cast<std::uint32_t>((v >= 1.0f ? 1.0f : v > 0.0f ? v : 0.0f) * 255.0f + 0.5f); };
    return q(r) | q(g) << 8 | q(b) << 16 | q(a) << 24;
}
/// Channel c (0 r .. 3 a) of an RGBA8 texel as a unorm float.
constexpr float channel(std::uint32_t rgba, int c) { return static_cast<float>((rgba >> (8 * c)) & 0xFF) / 255.0f; }
/// The texel as the GLSL reads it (a unorm vec4).
inline glm::vec4 unpackRgba(std::uint32_t rgba) { return {channel(rgba, 0), channel(rgba, 1), channel(rgba, 2), channel(rgba, 3)}; }

/// A glyph palette's texel 0 from its shading parameters, one per byte (the glyph layer's
/// kPaletteParamFeatures say which feature each is; texel_layout.inc decodes them).
constexpr std::uint32_t encodePaletteParams(const std::array<float, 4>& params) { return packRgba(params[0], params[1], params[2], params[3]); }
/// Texel 0 as the decoders of texel_layout.inc take it (paletteSpecular(decodePaletteParams(t)), ...).
inline glm::vec4 decodePaletteParams(std::uint32_t texel0) { return unpackRgba(texel0); }

/// An impostor texel as the four words texel_layout.inc decodes.
inline std::array<std::uint32_t, 4> encodeImpostorTexel(const ImpostorTexel& t) {
    std::uint32_t x = t.segments;
    for (int s = 0; s < t.segments; ++s) x |= static_cast<std::uint32_t>(t.material[static_cast<std::size_t>(s)]) << (2 + 3 * s);
    x |= static_cast<std::uint32_t>(t.thickness[0]) << 11 | static_cast<std::uint32_t>(t.thickness[1]) << 19;
    auto shadings = [&](int s) {
        const auto& v = t.intensity[static_cast<std::size_t>(s)];
        return static_cast<std::uint32_t>(v[0]) | static_cast<std::uint32_t>(v[1]) << 8 | static_cast<std::uint32_t>(v[2]) << 16;
    };
    return {x, t.thickness[2] | shadings(0) << 8, shadings(1), shadings(2)};
}

}  // namespace shading

}  // namespace vol
