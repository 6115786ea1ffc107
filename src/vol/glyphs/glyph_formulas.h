#pragma once
// The built-in glyph types' formulas (glyph_formulas.inc) as C++ in double precision, and the same text
// as GLSL source for the OpenGL renderer: the voxelizers, the CPU near level and the shaders read one
// formula.
#include <algorithm>
#include <cmath>

namespace vol::formula {

using real = double;
using std::abs;
using std::max;
using std::min;
using std::sqrt;

#define VOL_SHADER_FN inline
#define VOL_SHADER_CONST constexpr
#define VOL_SHADER_SOURCE(...) __VA_ARGS__
#include "vol/glyphs/glyph_formulas.inc"
#undef VOL_SHADER_SOURCE
#undef VOL_SHADER_CONST
#undef VOL_SHADER_FN

/// The formulas as GLSL (real = float): after kGlslGlyphPrelude.
#define VOL_SHADER_SOURCE(...) #__VA_ARGS__
inline constexpr const char* kGlslGlyphFormulas =
#include "vol/glyphs/glyph_formulas.inc"
    ;
#undef VOL_SHADER_SOURCE
inline constexpr const char* kGlslGlyphPrelude = "#define real float\n#define VOL_SHADER_CONST const\n";

}  // namespace vol::formula
