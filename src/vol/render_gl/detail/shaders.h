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

uniform usampler2DArray uSlices;  // the texture pool: r material, g intensity, b coverage
uniform int uTextureSize;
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
out vec4 fragColour;

float hash01(ivec3 c) {
    uint h = uint(c.x) * 73856093u ^ uint(c.y) * 19349663u ^ uint(c.z) * 83492791u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return float(h & 0xFFFFu) / 65535.0;
}

void main() {
    int s = uTextureSize;
    ivec3 at = ivec3(clamp(int(vTexel.x), 0, s - 1), clamp(int(vTexel.y), 0, s - 1), vLayer);
    uvec4 t = texelFetch(uSlices, at, 0);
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
