#pragma once
// GLSL 4.30 sources of the OpenGL backend. The shading and compositing formulas, the byte layouts'
// decoders and the slab sampler are not written here: every glyph shader is compiled with
// slicing/shading's shared texts (the same text the CPU renderer compiles as C++) in front of it, so
// the two backends apply one set of formulas.
//
// Programs are compiled in variants (glyphDefines(), impostorDefines()): what a frame needs is chosen
// by #if rather than by branching on uniforms, because llvmpipe runs both sides of a branch for every
// fragment block, and per-fragment work is what bounds its frame rate.
#include "vol/glyphs/glyph_formulas.h"
#include <string>

#include "vol/scene/frame/impostor.h"
#include "vol/slicing/shading/shading_source.h"

namespace vol::gl::detail {

/// What a glyph program variant does (the preprocessor symbols of its sources).
struct GlyphVariant {
    bool hardware = false;  // volume draws: sample the template volumes (seed 10.2.2), not uploaded slices
    int shading = 0;        // 0 none, 1 depth grading, 2 Lambert
    bool specular = false;  // Lambert with a specular term (HD, some glyph with specular > 0)
    bool textured = false;  // the texture feature modulates some material of some glyph
    bool coverage = false;  // texels carry partial slab coverage (slab samples > 1)

    int key() const { return (hardware ? 1 : 0) | shading << 1 | (specular ? 8 : 0) | (textured ? 16 : 0) | (coverage ? 32 : 0); }
};

/// What an impostor program variant does.
struct ImpostorVariant {
    int shading = 0;
    bool specular = false;
    bool textured = false;
    int key() const { return shading | (specular ? 4 : 0) | (textured ? 8 : 0); }
};

inline std::string define(const char* name, int value) { return std::string("#define ") + name + " " + std::to_string(value) + "\n"; }

/// The header of a fragment shader: version, variant symbols, then the shared formulas.
inline std::string fragmentHeader(const std::string& defines) {
    return "#version 430 core\n" + defines + shading::kGlslPrelude + shading::kGlslFormulas + "\n";
}

/// The slab sampler of hardware slicing (slab_sampler.inc), after fragmentHeader() and kGlyphVolumeFetch,
/// and the glyph formulas (glyphs/glyph_formulas.inc) that near glyphs are sampled from.
inline std::string slabSampler() {
    return std::string(shading::kGlslSlabSampler) + "\n" + formula::kGlslGlyphPrelude + formula::kGlslGlyphFormulas + "\n";
}

inline std::string glyphDefines(const GlyphVariant& v) {
    return define("HARDWARE", v.hardware) + define("SHADING", v.shading) + define("SPECULAR", v.specular) +
           define("TEXTURED", v.textured) + define("COVERAGE", v.coverage);
}

inline std::string impostorDefines(const ImpostorVariant& v) {
    return "#define THICKNESS_SCALE " + std::to_string(ImpostorTexel::kThicknessScale) + "\n" + define("SHADING", v.shading) + define("SPECULAR", v.specular) + define("TEXTURED", v.textured);
}

// After "#version 430 core" and glyphDefines().
inline constexpr const char* kGlyphVertex = R"(
// One vertex of a frame (gl_renderer.cpp's FrameVertex): the glyph's placement is already applied.
layout(location = 0) in vec3 aWorld;
layout(location = 1) in vec3 aLocal;       // the same point in the glyph frame (a, b, c)
layout(location = 2) in vec3 aDirection;   // hardware slicing: the view direction in the glyph frame
layout(location = 3) in vec2 aTexel;       // texel coordinates: dot(p - origin, axis) * s / |axis|^2
layout(location = 4) in int aLayer;        // layer in the texture pool, or (hardware slicing) the plane index
layout(location = 5) in uint aPalette;     // the glyph's first texel in uPalettes
layout(location = 6) in float aAlphaExponent;  // stack spacing / reference spacing
layout(location = 7) in int aPlanes;       // hardware slicing: planes of the proxy stack
layout(location = 8) in int aLayerBase;    // hardware slicing: first layer of the template volume
layout(location = 9) in vec4 aFormula;     // hardware slicing: the glyph formula (0: the voxels), shape, sand, reach (VolumeDraw::formula)

uniform mat4 uViewProj;
uniform vec4 uClip[6];  // sort-last: the box's faces, kept where dot(plane, (world, 1)) >= 0 (FrameList::clip)

flat out uint vPalette;
flat out float vAlphaExponent;
#if HARDWARE
out vec3 vGlyph;
flat out vec3 vDirection;
flat out int vPlane, vPlanes, vLayerBase;
flat out vec4 vFormula;
#else
out vec2 vTexel;
flat out int vLayer;
#endif
#if TEXTURED && !HARDWARE
out vec3 vGlyph;
#endif

void main() {
    gl_Position = uViewProj * vec4(aWorld, 1.0);
    const vec4 world = vec4(aWorld, 1.0);
    gl_ClipDistance[0] = dot(uClip[0], world);
    gl_ClipDistance[1] = dot(uClip[1], world);
    gl_ClipDistance[2] = dot(uClip[2], world);
    gl_ClipDistance[3] = dot(uClip[3], world);
    gl_ClipDistance[4] = dot(uClip[4], world);
    gl_ClipDistance[5] = dot(uClip[5], world);
    vPalette = aPalette;
    vAlphaExponent = aAlphaExponent;
#if HARDWARE
    vGlyph = aLocal;
    vDirection = aDirection;
    vPlane = aLayer;
    vPlanes = aPlanes;
    vLayerBase = aLayerBase;
    vFormula = aFormula;
#else
    vTexel = aTexel;
    vLayer = aLayer;
#endif
#if TEXTURED && !HARDWARE
    vGlyph = aLocal;
#endif
}
)";

// After fragmentHeader(glyphDefines()).
inline constexpr const char* kGlyphFragmentInputs = R"(
uniform usampler2DArray uSlices;  // the texture pool: CPU slices (r material, g intensity, b coverage)
                                  // or, hardware slicing, template volumes (r label, g normal code; layer = z)
uniform samplerBuffer uPalettes;  // the palette texels of slicing/shading/texel_layout.inc, per glyph from vPalette
uniform int uTextureSize;         // s, or the volume resolution d
uniform float uAmbient;
uniform float uSpecular[256];     // (i / 255)^m, as the CPU renderer's table
uniform uint uTexturedMask;       // bit m: the texture feature modulates material m
uniform int uTexturePattern;      // TexturePattern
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
flat in vec4 vFormula;
#else
in vec2 vTexel;
flat in int vLayer;
#endif
#if TEXTURED && !HARDWARE
in vec3 vGlyph;
#endif
out vec4 fragColour;

#if HARDWARE
// The slab sampler's voxel read: a template volume's texel (r label, g normal code).
uint slabVoxel(ivec3 v) {
    uvec4 t = texelFetch(uSlices, ivec3(v.x, v.y, vLayerBase + v.z), 0);
    return t.r | (t.g << 8u);
}
#endif
)";

// After kGlyphFragmentInputs and, hardware slicing, the slab sampler (glyphFragment()).
inline constexpr const char* kGlyphFragmentMain = R"(
#if HARDWARE
// What slicer.cpp's fillPolygon() stores for a texel, computed at this fragment (the CPU backend's
// drawVolume() computes the same): the slab sampler (slab_sampler.inc, which follows this text) and
// the shading switch.
// A near glyph sampled from its formula (the CPU backend's VolumeMarch does the same): inside a
// voxel of normal code 0 the voxel's material lit fully, else the formula's material, lit by its
// region's field.
uvec4 sliceFormula() {
    int formula = int(vFormula.x + 0.5);
    int d = uTextureSize;
    vec3 v = (vGlyph + 1.0) * (0.5 * float(d));
    if (v.x < 0.0 || v.y < 0.0 || v.z < 0.0 || v.x >= float(d) || v.y >= float(d) || v.z >= float(d)) return uvec4(0u);
    uint inside = slabVoxel(ivec3(v));
    uint m = inside & 255u;
    float lambert = 255.0;
    if (m == 0u || (inside >> 8u) != 0u) {
        float a = vGlyph.x, b = vGlyph.y, c = vGlyph.z, shape = vFormula.y, sand = vFormula.z, h = kFieldStep;
        int fm = formulaMaterial(formula, a, b, c, shape, sand);
        if (fm == 0) return uvec4(0u);
        m = uint(fm);
        float cosine = fieldLambert(formulaRegionField(formula, fm, a, b, c, shape, sand), formulaRegionField(formula, fm, a + h, b, c, shape, sand),
                                    formulaRegionField(formula, fm, a, b + h, c, shape, sand), formulaRegionField(formula, fm, a, b, c + h, shape, sand), h,
                                    vFormula.w, vDirection.x, vDirection.y, vDirection.z);
        lambert = cosine > 1.5 ? 255.0 : toByte(cosine);
    }
    float intensity = storedIntensity(SHADING, lambert, depthGrade(float(vPlane), float(vPlanes)));
    return uvec4(m, uint(intensity), 255u, 0u);
}

uvec4 sliceVolume() {
    if (vFormula.x > 0.5) return sliceFormula();
    int k = max(1, uSlabSamples);
    vec3 step = -vDirection * (vAlphaExponent * referenceSpacing() / float(k));  // towards the viewer, up to the next plane
    uvec2 slab = sampleSlab(vGlyph, step, k, uTextureSize);
    if (slab.y == 0u) return uvec4(0u);
    uint code = slab.x >> 8u;
    float lambert = code != 0u ? toByte(lambertIntensity(uNormals[code], vDirection)) : 255.0;
    float intensity = storedIntensity(SHADING, lambert, depthGrade(float(vPlane), float(vPlanes)));
    return uvec4(slab.x & 255u, uint(intensity), uint(toByte(float(slab.y) / float(k))), 0u);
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
#if COVERAGE || HARDWARE
    float coverage = t.b == 255u ? 1.0 : float(t.b) / 255.0;
    float alpha = coveredSlabAlpha(c.a, coverage, vAlphaExponent);
#else
    float alpha = slabAlpha(log2Transmittance(c.a), vAlphaExponent);
#endif
    vec4 params = texelFetch(uPalettes, base);  // read where a formula reads it (SPECULAR, TEXTURED, glyphLight)
#if SPECULAR
    float light = texelLight(SHADING, uAmbient, float(t.g), paletteSpecular(params), uSpecular[t.g]);
#else
    float light = texelLight(SHADING, uAmbient, float(t.g), 0.0, 0.0);
#endif
#if TEXTURED
    float texture = paletteTexture(params);
    if (texture > 0.0 && ((uTexturedMask >> m) & 1u) != 0u) light *= textureFactor(texture, paletteTextureOrientation(params), uTexturePattern, vGlyph);
#endif
    fragColour = vec4(litColour(c.rgb, glyphLight(params, light)) * alpha, alpha);
}
)";

/// A glyph program's fragment shader after fragmentHeader(): inputs, the slab sampler where it slices, main.
inline std::string glyphFragment(const GlyphVariant& v) {
    return std::string(kGlyphFragmentInputs) + (v.hardware ? slabSampler() : std::string()) + kGlyphFragmentMain;
}

// After "#version 430 core". Vertex pulling: six vertices (two triangles) per impostor record.
inline constexpr const char* kImpostorVertex = R"(
struct ImpostorRecord {
    vec2 centre;           // pixels, origin top left
    float halfSide;        // half the square's side, pixels
    float texelsPerPixel;
    int layer;             // in the impostor pool
    uint palette;          // the glyph's first texel in uPalettes
    int size;              // texels per side
    int origin;            // the tile's first texel in the layer: x | y << 16
};
layout(std430, binding = 0) readonly buffer Records { ImpostorRecord records[]; };
uniform vec2 uViewport;    // width, height in pixels

out vec2 vTexel;
flat out int vLayer, vSize;
flat out ivec2 vOrigin;
flat out uint vPalette;

void main() {
    ImpostorRecord r = records[gl_VertexID / 6];
    int corner = gl_VertexID % 6;
    vec2 k = vec2(corner == 1 || corner == 4 || corner == 5 ? 1.0 : 0.0, corner == 2 || corner == 3 || corner == 5 ? 1.0 : 0.0);
    vec2 p = r.centre - vec2(r.halfSide) + k * (2.0 * r.halfSide);
    gl_Position = vec4(p.x / uViewport.x * 2.0 - 1.0, 1.0 - p.y / uViewport.y * 2.0, 0.0, 1.0);
    vTexel = k * (2.0 * r.halfSide * r.texelsPerPixel);
    vLayer = r.layer;
    vSize = r.size;
    vOrigin = ivec2(r.origin & 0xFFFF, r.origin >> 16);
    vPalette = r.palette;
}
)";

// After fragmentHeader(impostorDefines()).
inline constexpr const char* kImpostorFragment = R"(
uniform usampler2DArray uImpostors;  // RGBA32UI, the impostor texel layout of slicing/shading/texel_layout.inc
uniform samplerBuffer uPalettes;
uniform float uAmbient;
uniform float uSpecular[256];
uniform uint uTexturedMask;
uniform int uTexturePattern;
uniform int uTopRight;  // the seed's top-right rule (topRightWeight)

in vec2 vTexel;
flat in int vLayer, vSize;
flat in ivec2 vOrigin;
flat in uint vPalette;
out vec4 fragColour;

// The light of one stored shading byte.
float lightOf(uint i, float specular) {
#if SPECULAR
    return texelLight(SHADING, uAmbient, float(i), specular, uSpecular[i]);
#else
    return texelLight(SHADING, uAmbient, float(i), 0.0, 0.0);
#endif
}

void main() {
    ivec2 tc = ivec2(floor(vTexel));
    if (any(lessThan(tc, ivec2(0))) || any(greaterThanEqual(tc, ivec2(vSize)))) discard;
    uvec4 t = texelFetch(uImpostors, ivec3(vOrigin + tc, vLayer), 0);
    int segments = impostorSegments(t);
    if (segments == 0) discard;
    int base = int(vPalette);
    vec4 params = texelFetch(uPalettes, base);
    float features = topRightWeight(uTopRight, float(tc.x), float(tc.y), float(vSize));
    float specular = paletteSpecular(params) * features;
    vec3 sum = vec3(0.0);
    float covered = 0.0;
    for (int s = segments - 1; s >= 0; --s) {
        uint m = impostorMaterial(t, s);
        vec4 c = texelFetch(uPalettes, base + int(m));
        float alpha = impostorSegmentAlpha(c.a, float(impostorThickness(t, s)), THICKNESS_SCALE);
        if (alpha <= 0.0) continue;
        int k0 = impostorShadingLow(c.a);
        float light = impostorLight(lightOf(impostorShading(t, s, k0), specular), lightOf(impostorShading(t, s, k0 + 1), specular),
                                    impostorShadingBlend(c.a));
#if TEXTURED
        float texture = paletteTexture(params);
        if (texture > 0.0 && ((uTexturedMask >> m) & 1u) != 0u) light *= mix(1.0, meanTextureFactor(texture, uTexturePattern), features);
#endif
        sum = litColour(c.rgb, glyphLight(params, light)) * alpha + sum * (1.0 - alpha);
        covered = alpha + covered * (1.0 - alpha);
    }
    fragColour = vec4(sum, covered);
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
