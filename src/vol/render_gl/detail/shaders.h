#pragma once
// GLSL 4.30 sources of the renderer. The fragment shader repeats render_cpu/software_renderer.cpp's
// drawPolygon() line by line; keep the two in step.
//
// The glyph program is compiled in variants (glyphDefines()): what a frame needs is chosen by #if
// rather than by branching on uniforms, because llvmpipe runs both sides of a branch for every
// fragment block, and per-fragment work is what bounds its frame rate.
#include <string>

namespace vol::gl::detail {

/// What a glyph program variant does (the preprocessor symbols of its sources).
struct GlyphVariant {
    bool hardware = false;  // HD by sampling the template volumes (seed 10.2.2), not uploaded slices
    int shading = 0;        // 0 none, 1 depth grading, 2 Lambert
    bool specular = false;  // Lambert with a specular term (HD, some glyph with specular > 0)
    bool textured = false;  // the texture feature modulates some material of some glyph
    bool coverage = false;  // texels carry partial slab coverage (slab samples > 1)
    bool baked = false;     // unshaded, every stack with the same plane spacing: premultiplied colours with the
                            // opacity already corrected for the spacing (the second half of the palettes)

    int key() const {
        return (hardware ? 1 : 0) | shading << 1 | (specular ? 8 : 0) | (textured ? 16 : 0) | (coverage ? 32 : 0) | (baked ? 64 : 0);
    }
};

inline std::string glyphDefines(const GlyphVariant& v) {
    return "#version 430 core\n#define HARDWARE " + std::to_string(v.hardware ? 1 : 0) + "\n#define SHADING " +
           std::to_string(v.shading) + "\n#define SPECULAR " + std::to_string(v.specular ? 1 : 0) + "\n#define TEXTURED " +
           std::to_string(v.textured ? 1 : 0) + "\n#define COVERAGE " + std::to_string(v.coverage ? 1 : 0) + "\n#define BAKED " +
           std::to_string(v.baked ? 1 : 0) + "\n";
}

// After glyphDefines().
inline constexpr const char* kGlyphVertex = R"(
// One vertex of a frame (gl_renderer.cpp's FrameVertex): the glyph's placement is already applied.
layout(location = 0) in vec3 aWorld;
layout(location = 1) in vec3 aLocal;       // the same point in the glyph frame (a, b, c)
layout(location = 2) in vec3 aDirection;   // hardware slicing: the view direction in the glyph frame
layout(location = 3) in vec2 aTexel;       // texel coordinates: dot(p - origin, axis) * s / |axis|^2
layout(location = 4) in int aLayer;        // layer in the texture pool, or (hardware slicing) the plane index
layout(location = 5) in uint aPalette;     // the glyph's first texel in uPalettes
layout(location = 6) in float aAlphaExponent;  // stack spacing / (2 / 16)
layout(location = 7) in int aPlanes;       // hardware slicing: planes of the proxy stack
layout(location = 8) in int aLayerBase;    // hardware slicing: first layer of the template volume

uniform mat4 uViewProj;

flat out uint vPalette;
flat out float vAlphaExponent;
#if HARDWARE
out vec3 vGlyph;
flat out vec3 vDirection;
flat out int vPlane, vPlanes, vLayerBase;
#else
out vec2 vTexel;
flat out int vLayer;
#endif
#if TEXTURED && !HARDWARE
out vec3 vGlyph;
#endif

void main() {
    gl_Position = uViewProj * vec4(aWorld, 1.0);
    vPalette = aPalette;
    vAlphaExponent = aAlphaExponent;
#if HARDWARE
    vGlyph = aLocal;
    vDirection = aDirection;
    vPlane = aLayer;
    vPlanes = aPlanes;
    vLayerBase = aLayerBase;
#else
    vTexel = aTexel;
    vLayer = aLayer;
#endif
#if TEXTURED && !HARDWARE
    vGlyph = aLocal;
#endif
}
)";

// After glyphDefines().
inline constexpr const char* kGlyphFragment = R"(
uniform usampler2DArray uSlices;  // the texture pool: CPU slices (r material, g intensity, b coverage)
                                  // or, hardware slicing, template volumes (r label, g normal code; layer = z)
uniform samplerBuffer uPalettes;  // 8 texels per glyph from vPalette: texel m > 0 is material m as (r, g, b, log2(1 - opacity));
                                  // texel 0 (the empty material, never drawn) holds (specular weight, texture, 0, 0).
                                  // Baked palettes (BAKED): material m premultiplied, its opacity corrected for the
                                  // plane spacing of the glyph's navigation level of detail; texel 0 as above.
uniform int uTextureSize;         // s, or the volume resolution d
uniform float uAmbient;
uniform float uSpecular[256];     // (i / 255)^m, as the CPU renderer's table
uniform uint uTexturedMask;       // bit m: the texture feature modulates material m
#if HARDWARE
uniform int uSlabSamples;         // samples across the slab (eq 10.10)
uniform vec3 uNormals[256];       // the normal table of slicing/shading_volume.h
#endif

flat in uint vPalette;
flat in float vAlphaExponent;
#if HARDWARE
in vec3 vGlyph;
flat in vec3 vDirection;
flat in int vPlane, vPlanes, vLayerBase;
#else
in vec2 vTexel;
flat in int vLayer;
#endif
#if TEXTURED && !HARDWARE
in vec3 vGlyph;
#endif
out vec4 fragColour;

float toByte(float v) { return floor(clamp(v, 0.0, 1.0) * 255.0 + 0.5); }  // as slicer.cpp, 0..255

float hash01(ivec3 c) {
    uint h = uint(c.x) * 73856093u ^ uint(c.y) * 19349663u ^ uint(c.z) * 83492791u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return float(h & 0xFFFFu) / 65535.0;
}

#if HARDWARE
// What slicer.cpp's fillPolygon() stores for a texel, computed at this fragment.
uvec4 sliceVolume() {
    int d = uTextureSize;
    float scale = 0.5 * float(d);
    int k = max(1, uSlabSamples);
    vec3 step = -vDirection * (vAlphaExponent * (2.0 / 16.0) / float(k));  // towards the viewer, up to the next plane
    vec3 q = vGlyph;
    int occupied = 0;
    uint label = 0u, code = 0u;
    for (int m = 0; m < k; ++m, q += step) {
        ivec3 v = ivec3(floor((q + 1.0) * scale));
        if (any(lessThan(v, ivec3(0))) || any(greaterThanEqual(v, ivec3(d)))) continue;
        uvec4 t = texelFetch(uSlices, ivec3(v.x, v.y, vLayerBase + v.z), 0);
        if (t.r == 0u) continue;
        ++occupied;
        label = t.r;  // the front-most occupied sample wins
        code = t.g;
    }
    if (occupied == 0) return uvec4(0u);
    float intensity = 255.0;
#if SHADING == 1
    intensity = toByte(float(vPlane + 1) / float(vPlanes));
#elif SHADING == 2
    if (code != 0u) intensity = toByte(dot(uNormals[code], -vDirection));
#endif
    return uvec4(label, uint(intensity), uint(toByte(float(occupied) / float(k))), 0u);
}
#endif

void main() {
#if HARDWARE
    uvec4 t = sliceVolume();
#else
    int s = uTextureSize;
    uvec4 t = texelFetch(uSlices, ivec3(clamp(ivec2(vTexel), ivec2(0), ivec2(s - 1)), vLayer), 0);
#endif
    uint m = t.r;
    if (m == 0u) discard;
    int base = int(vPalette);
    vec4 c = texelFetch(uPalettes, base + int(m));
#if BAKED
    float alpha = c.a;
#elif COVERAGE || HARDWARE
    float coverage = t.b == 255u ? 1.0 : float(t.b) / 255.0;
    float opacity = 1.0 - exp2(c.a);
    float alpha = 1.0 - pow(max(1.0 - opacity * coverage, 0.0), vAlphaExponent);
#else
    float alpha = 1.0 - exp2(vAlphaExponent * c.a);  // 1 - (1 - opacity)^exponent
#endif
    float light = 1.0;
#if SPECULAR || TEXTURED
    vec4 params = texelFetch(uPalettes, base);
#endif
#if SHADING == 2
    light = uAmbient + (1.0 - uAmbient) * (float(t.g) / 255.0);
#if SPECULAR
    light += params.x * uSpecular[t.g];
#endif
#elif SHADING == 1
    light = 0.35 + 0.65 * (float(t.g) / 255.0);
#endif
#if TEXTURED
    float texture = params.y;
    if (texture > 0.0 && ((uTexturedMask >> m) & 1u) != 0u) {
        float cells = 4.0 + 28.0 * texture;
        light *= 1.0 - 0.6 * texture * hash01(ivec3(floor(vGlyph * cells)));
    }
#endif
#if BAKED
    fragColour = vec4(c.rgb * light, alpha);  // unshaded: light <= 1, so no clamp
#else
    vec3 rgb = min(c.rgb * light, vec3(1.0));
    fragColour = vec4(rgb * alpha, alpha);
#endif
}
)";

inline constexpr const char* kLineVertex = R"(#version 430 core
layout(location = 0) in vec3 aWorld;
layout(location = 1) in vec4 aColour;  // premultiplied
uniform mat4 uViewProj;
out vec4 vColour;
void main() {
    gl_Position = uViewProj * vec4(aWorld, 1.0);
    vColour = aColour;
}
)";

inline constexpr const char* kLineFragment = R"(#version 430 core
in vec4 vColour;
out vec4 fragColour;
void main() { fragColour = vColour; }
)";

}  // namespace vol::gl::detail
