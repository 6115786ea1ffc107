// The shading and compositing formulas of every renderer, in one place (DESIGN 10). This file is
// both C++ and GLSL 4.30: slicing/shading/shading.h compiles it as C++ (glm types, `inline` functions) for the
// CPU renderer, the slicer and the impostor builder; slicing/shading/shading_source.h turns the same text into
// a string that the OpenGL renderer prepends to its fragment shaders. So it may use only what both
// languages share: float/int/uint scalars, vec3/ivec3 without swizzles, the functions exp2, log2, pow,
// min, max, clamp, floor, dot, cos and sin, and float literals with an f suffix. Comments must be // lines and
// there may be no preprocessor lines inside the macro call; VOL_SHADER_UNUSED(x) marks a parameter a
// formula does not read. The decoders of texel_layout.inc come before it.
VOL_SHADER_SOURCE(

// Opacity is calibrated for 16 planes across the cube: a slab of this thickness (glyph units) has
// the palette's opacity.
VOL_SHADER_FN float referenceSpacing() { return 2.0f / 16.0f; }

// log2(1 - opacity): what palettes hold for the opacity correction below. An opaque material
// (log2 0 = -inf) gets -1e30, so that exp2 of any positive multiple is exactly 0.
VOL_SHADER_FN float log2Transmittance(float opacity) { return opacity >= 1.0f ? -1e30f : max(log2(1.0f - opacity), -1e30f); }

// Opacity of a slab `exponent` reference spacings thick of a material with this log2 transmittance:
// 1 - (1 - opacity)^exponent (seed 10.2: the opacity correction for the plane spacing). Slices use
// exponent = spacing / referenceSpacing(); impostor layers their thickness in reference spacings.
VOL_SHADER_FN float slabAlpha(float log2Transmit, float exponent) { return 1.0f - exp2(exponent * log2Transmit); }

// The same for a texel only partly covered by its slab's samples (slab integration, eq 10.10).
VOL_SHADER_FN float coveredSlabAlpha(float opacity, float coverage, float exponent) {
    return 1.0f - pow(max(1.0f - opacity * coverage, 0.0f), exponent);
}

// A value in [0,1] as the byte the slicer stores, 0..255 (as a float).
VOL_SHADER_FN float toByte(float v) { return floor(clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

// Lambert intensity with the light at the viewer (seed 10.3.2): n . V, V = -viewDirection.
VOL_SHADER_FN float lambertIntensity(vec3 normal, vec3 viewDirection) { return dot(normal, -viewDirection); }

// Plane depth grading (seed 10.3.1): plane i of I, back to front, has intensity (i + 1) / I.
VOL_SHADER_FN float depthGrade(float plane, float planes) { return (plane + 1.0f) / planes; }

// Light of a texel from its stored intensity byte (0..255): Lambert (seed eq 10.20) with ambient
// term and specular weight; specularTerm is (intensity / 255)^m, looked up by the caller.
VOL_SHADER_FN float lambertLight(float ambient, float intensityByte, float specularWeight, float specularTerm) {
    return ambient + (1.0f - ambient) * (intensityByte / 255.0f) + specularWeight * specularTerm;
}

// Light of a depth-graded texel.
VOL_SHADER_FN float depthGradeLight(float intensityByte) { return 0.35f + 0.65f * (intensityByte / 255.0f); }

// The specular term (intensity / 255)^m of a stored intensity byte (renderers hold it as a table of 256).
VOL_SHADER_FN float specularTerm(float intensityByte, float exponent) { return pow(intensityByte / 255.0f, exponent); }

// The shading switch, by shading code (slicing/shading/shading_mode.h: 0 none, 1 depth grading,
// 2 Lambert). What a texel stores as its intensity byte: Lambert the front sample's byte
// lambertByte (toByte(lambertIntensity)), depth grading the grade in [0,1] as a byte, none 255.
VOL_SHADER_FN float storedIntensity(int shading, float lambertByte, float grade) {
    if (shading == 2) return lambertByte;
    if (shading == 1) return toByte(grade);
    return 255.0f;
}
// The specular weight that applies under a shading: Lambert's alone has a specular term.
VOL_SHADER_FN float shadingSpecular(int shading, float specularWeight) { return shading == 2 ? specularWeight : 0.0f; }
// And the light of a stored intensity byte under it.
VOL_SHADER_FN float texelLight(int shading, float ambient, float intensityByte, float specularWeight, float specularTerm) {
    if (shading == 2) return lambertLight(ambient, intensityByte, specularWeight, specularTerm);
    if (shading == 1) return depthGradeLight(intensityByte);
    return 1.0f;
}

// The texture feature's procedural pattern: a hash of the cell a glyph point falls in, in [0,1].
VOL_SHADER_FN float cellHash(ivec3 c) {
    uint h = uint(c.x) * 73856093u ^ uint(c.y) * 19349663u ^ uint(c.z) * 83492791u;
    h ^= h >> 13u;
    h *= 0x5bd1e995u;
    h ^= h >> 15u;
    return float(h & 0xFFFFu) / 65535.0f;
}

// Cells per glyph unit of the pattern for a texture value in (0,1] (granularity).
VOL_SHADER_FN float textureCells(float texture) { return 4.0f + 28.0f * texture; }

// The texture's patterns (ScenePreferences::texturePattern): 0 noise, a random brightness per cell;
// 1 stripes, bands one cell wide; 2 dots, a ball in every cell.
// The pattern's frame at glyph point p: p turned about the glyph's depth axis (c) by the orientation
// value times 90 degrees (0: stripes across the glyph's up axis b, 1: along it).
VOL_SHADER_FN vec3 texturePoint(float orientation, vec3 p) {
    float a = orientation * 1.5707964f;
    float c = cos(a);
    float s = sin(a);
    return vec3(c * p.x + s * p.y, c * p.y - s * p.x, p.z);
}

// How dark the pattern is at point q of its frame, in cells: 0 (none) .. 1 (the pattern's full amplitude).
VOL_SHADER_FN float patternDarkness(int pattern, vec3 q) {
    if (pattern == 1) {
        float band = floor(q.y);
        return band - 2.0f * floor(0.5f * band);
    }
    if (pattern == 2) {
        vec3 d = q - floor(q) - vec3(0.5f);
        return dot(d, d) < 0.1764f ? 1.0f : 0.0f;
    }
    return cellHash(ivec3(floor(q)));
}
// The brightness a full-texture point loses at full darkness (dots, being sparse, darken more), and the
// pattern's mean darkness over a cell: the hash and the bands average 1/2, a ball of radius 0.42 fills
// 4/3 pi 0.42^3 of its cell.
VOL_SHADER_FN float patternAmplitude(int pattern) { return pattern == 2 ? 0.8f : 0.6f; }
VOL_SHADER_FN float patternMeanDarkness(int pattern) { return pattern == 2 ? 0.31034f : 0.5f; }

// Brightness factor of the pattern at glyph point p (glyph units) for a texture value in [0,1].
VOL_SHADER_FN float textureFactor(float texture, float orientation, int pattern, vec3 p) {
    vec3 q = texturePoint(orientation, p) * textureCells(texture);
    return 1.0f - patternAmplitude(pattern) * texture * patternDarkness(pattern, q);
}

// The pattern's mean brightness factor: what a glyph too small to show its cells (an impostor) is
// drawn with.
VOL_SHADER_FN float meanTextureFactor(float texture, int pattern) { return 1.0f - patternAmplitude(pattern) * texture * patternMeanDarkness(pattern); }

// The seed's top-right rule (2.2.1: "the projected features should mainly be placed on the top right of
// the objects"): with it on (on = 1), a small glyph's surface features (texture, specular) weigh 1 in its
// top-right quarter on screen and 0 elsewhere, where it shows its plain colour. (tx, ty): an impostor
// texel, row 0 at the top; size: texels a side.
VOL_SHADER_FN float topRightWeight(int on, float tx, float ty, float size) {
    return on == 0 || (2.0f * tx >= size && 2.0f * ty < size) ? 1.0f : 0.0f;
}

// An impostor segment holds its shading for three opacities (per reference spacing): 0.15, 0.5 and 1,
// each the mean of its samples' intensities weighted by what each contributes to the composite at
// that opacity (at 1, the front sample alone). A material of opacity a reads them at this position in
// [0, 2] (linear between the nearest two).
VOL_SHADER_FN float impostorShadingOpacity(int k) { return k == 0 ? 0.15f : k == 1 ? 0.5f : 1.0f; }
VOL_SHADER_FN float impostorShadingPosition(float opacity) {
    return opacity <= 0.15f ? 0.0f : opacity <= 0.5f ? (opacity - 0.15f) / 0.35f : 1.0f + (min(opacity, 1.0f) - 0.5f) / 0.5f;
}
// The lower of the two stored shadings a material of this opacity reads (0 or 1; the upper is the next).
VOL_SHADER_FN int impostorShadingLow(float opacity) { return int(min(1.0f, floor(impostorShadingPosition(opacity)))); }
// The weight of the upper one.
VOL_SHADER_FN float impostorShadingBlend(float opacity) { return impostorShadingPosition(opacity) - float(impostorShadingLow(opacity)); }
// The light of an impostor segment from the lights of its lower and upper stored shadings.
VOL_SHADER_FN float impostorLight(float lowLight, float highLight, float blend) { return lowLight * (1.0f - blend) + highLight * blend; }
// A segment's opacity: `thickness` is its thickness byte, thicknessScale bytes per reference spacing.
VOL_SHADER_FN float impostorSegmentAlpha(float opacity, float thickness, float thicknessScale) {
    return slabAlpha(log2Transmittance(opacity), thickness / thicknessScale);
}

// The light of a glyph's texel with the glyph's own shading parameters applied (params: its palette
// texel 0, texel_layout.inc): every renderer and the legend's samples pass each texel's light through
// it, so that a parameter that scales a glyph's light is written here alone. None does yet.
VOL_SHADER_FN float glyphLight(vec4 params, float light) {
    VOL_SHADER_UNUSED(params);
    return light;
}

// Colour of a lit texel: the palette colour times the light, clipped.
VOL_SHADER_FN vec3 litColour(vec3 colour, float light) { return min(colour * light, vec3(1.0f)); }

// The glyph rim (seed 2.2.1: a dark outline on a light background, a light one on a dark): a pixel whose
// glyphs' accumulated coverage is `alpha` while the largest of its eight neighbours' is `around` gets
// this share of the rim colour under its glyphs, so the rim lies where a glyph's coverage falls off
// against what is behind it, one pixel wide, and not inside a glyph of even coverage.
VOL_SHADER_FN float rimCoverage(float alpha, float around) { return clamp(around - alpha, 0.0f, 1.0f); }

// The picture's opaque colour over its background: premultiplied colour plus the background where the
// picture lets it through.
VOL_SHADER_FN vec3 overBackground(vec3 premultiplied, float alpha, vec3 background) { return premultiplied + background * (1.0f - alpha); }

)
