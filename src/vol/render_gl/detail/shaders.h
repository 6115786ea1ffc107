#pragma once
// GLSL 4.30 sources of the renderer. The fragment shader repeats render_cpu/software_renderer.cpp's
// drawPolygon() line by line; keep the two in step.
namespace vol::gl::detail {

inline constexpr const char* kGlyphVertex = R"(#version 430 core
layout(location = 0) in vec3 aGlyph;  // vertex in the glyph frame (a, b, c)
layout(location = 1) in vec2 aTexel;  // texel coordinates: dot(p - origin, axis) * s / |axis|^2
layout(location = 2) in int aLayer;   // polygon index in the stack
// Per instance (one per glyph, in draw order):
layout(location = 3) in uint iGlyph;       // index into glyphs[]
layout(location = 4) in int iLayerBase;    // first layer of the glyph's stack in the texture pool
layout(location = 5) in float iAlphaExponent;  // stack spacing / (2 / 16)
layout(location = 6) in int iShading;      // 0 none, 1 depth grading, 2 Lambert
layout(location = 7) in vec3 iDirection;   // hardware slicing: the view direction in the glyph frame
layout(location = 8) in int iPlanes;       // hardware slicing: planes of the proxy stack

struct GlyphData {
    vec4 centreHalf;   // xyz: centre (world), w: half size
    vec4 rotation[3];  // columns of the pose rotation
    vec4 palette[8];   // material -> straight RGBA
    vec4 params;       // x: specular weight, y: texture granularity
};
layout(std430, binding = 0) readonly buffer Glyphs { GlyphData glyphs[]; };

uniform mat4 uViewProj;

out vec3 vGlyph;
out vec2 vTexel;
flat out int vLayer;
flat out uint vIndex;
flat out float vAlphaExponent;
flat out int vShading;
flat out vec3 vDirection;
flat out int vPlane, vPlanes, vLayerBase;

void main() {
    uint g = iGlyph;
    GlyphData d = glyphs[g];
    mat3 r = mat3(d.rotation[0].xyz, d.rotation[1].xyz, d.rotation[2].xyz);
    vec3 world = d.centreHalf.xyz + d.centreHalf.w * (r * aGlyph);
    gl_Position = uViewProj * vec4(world, 1.0);
    vGlyph = aGlyph;
    vTexel = aTexel;
    vLayer = iLayerBase + aLayer;
    vIndex = g;
    vAlphaExponent = iAlphaExponent;
    vShading = iShading;
    vDirection = iDirection;
    vPlane = aLayer;
    vPlanes = iPlanes;
    vLayerBase = iLayerBase;
}
)";

inline constexpr const char* kGlyphFragment = R"(#version 430 core
struct GlyphData {
    vec4 centreHalf;
    vec4 rotation[3];
    vec4 palette[8];
    vec4 params;
};
layout(std430, binding = 0) readonly buffer Glyphs { GlyphData glyphs[]; };

uniform usampler2DArray uSlices;  // the texture pool: CPU slices (r material, g intensity, b coverage)
                                  // or, hardware slicing, template volumes (r label, g normal code; layer = z)
uniform int uTextureSize;         // s, or the volume resolution d
uniform int uHardware;            // 1: sample the template volume at the fragment (DESIGN 5, seed 10.2.2)
uniform int uSlabSamples;         // hardware slicing: samples across the slab (eq 10.10)
uniform vec3 uNormals[256];       // hardware slicing: the normal table of slicing/shading_volume.h
uniform float uAmbient;
uniform float uSpecular[256];     // (i / 255)^m, as the CPU renderer's table
uniform float uSpecularOn;        // 0 in navigation mode
uniform uint uTexturedMask;       // bit m: the texture feature modulates material m

in vec3 vGlyph;
in vec2 vTexel;
flat in int vLayer;
flat in uint vIndex;
flat in float vAlphaExponent;
flat in int vShading;
flat in vec3 vDirection;
flat in int vPlane, vPlanes, vLayerBase;
out vec4 fragColour;

float toByte(float v) { return floor(clamp(v, 0.0, 1.0) * 255.0 + 0.5); }  // as slicer.cpp, 0..255

float hash01(ivec3 c) {
    uint h = uint(c.x) * 73856093u ^ uint(c.y) * 19349663u ^ uint(c.z) * 83492791u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return float(h & 0xFFFFu) / 65535.0;
}

// Hardware slicing: what slicer.cpp's fillPolygon() stores for a texel, computed at this fragment.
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
    if (vShading == 1) intensity = toByte(float(vPlane + 1) / float(vPlanes));
    else if (vShading == 2 && code != 0u) intensity = toByte(dot(uNormals[code], -vDirection));
    return uvec4(label, uint(intensity), uint(toByte(float(occupied) / float(k))), 0u);
}

void main() {
    int s = uTextureSize;
    uvec4 t;
    if (uHardware != 0) {
        t = sliceVolume();
    } else {
        ivec3 at = ivec3(clamp(int(vTexel.x), 0, s - 1), clamp(int(vTexel.y), 0, s - 1), vLayer);
        t = texelFetch(uSlices, at, 0);
    }
    uint m = t.r;
    if (m == 0u) discard;
    vec4 c = glyphs[vIndex].palette[m];
    vec4 params = glyphs[vIndex].params;
    float coverage = t.b == 255u ? 1.0 : float(t.b) / 255.0;
    float alpha = 1.0 - pow(max(1.0 - c.a * coverage, 0.0), vAlphaExponent);
    if (alpha <= 0.0) discard;
    float intensity = float(t.g) / 255.0;
    float light = 1.0;
    if (vShading == 2) {
        light = uAmbient + (1.0 - uAmbient) * intensity + uSpecularOn * params.x * uSpecular[t.g];
    } else if (vShading == 1) {
        light = 0.35 + 0.65 * intensity;
    }
    float texture = params.y;
    if (texture > 0.0 && ((uTexturedMask >> m) & 1u) != 0u) {
        float cells = 4.0 + 28.0 * texture;
        light *= 1.0 - 0.6 * texture * hash01(ivec3(floor(vGlyph * cells)));
    }
    vec3 rgb = min(c.rgb * light, vec3(1.0));
    fragColour = vec4(rgb * alpha, alpha);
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
