// The byte layouts the renderers read, C++ and GLSL 4.30 like shading_formulas.inc: one decoder for
// both languages (the encoders, C++ only, are in texel_layout.h).
//
// Palette texels: a glyph's palette is kPaletteTexels RGBA8 texels, straight alpha; texel m > 0 is
// material m (colour, opacity). Texel 0 (the empty material, never drawn) holds the glyph's shading
// parameters, one byte each, read as unorm floats: the decoders below take that texel as a vec4.
//
// Impostor texels: an ImpostorTexel (texel_layout.h) as four 32-bit words (t):
//   x: segments (2 bits) | material s << (2 + 3 s) (3 bits each) | thickness 0 << 11 | thickness 1 << 19
//   y: thickness 2 | the three shading bytes of segment 0 << 8
//   z, w: the three shading bytes of segments 1 and 2.
VOL_SHADER_SOURCE(

// Palette texel 0: specular weight, texture, texture orientation; byte 3 (w) is free.
VOL_SHADER_FN float paletteSpecular(vec4 params) { return params.x; }
VOL_SHADER_FN float paletteTexture(vec4 params) { return params.y; }
VOL_SHADER_FN float paletteTextureOrientation(vec4 params) { return params.z; }

VOL_SHADER_FN int impostorSegments(uvec4 t) { return int(t.x & 3u); }
VOL_SHADER_FN uint impostorMaterial(uvec4 t, int s) { return (t.x >> uint(2 + 3 * s)) & 7u; }
VOL_SHADER_FN uint impostorThickness(uvec4 t, int s) { return s == 0 ? (t.x >> 11u) & 255u : s == 1 ? (t.x >> 19u) & 255u : t.y & 255u; }
// Segment s's shading byte at stored opacity k (impostorShadingOpacity(k)).
VOL_SHADER_FN uint impostorShading(uvec4 t, int s, int k) {
    uint word = s == 0 ? t.y >> 8u : s == 1 ? t.z : t.w;
    return (word >> uint(8 * k)) & 255u;
}

)
