#pragma once
// scene/shading_formulas.inc as GLSL source text, for the OpenGL renderer's shaders: the text is
// turned into a string by the preprocessor (so it arrives as one line; comments are gone).
namespace vol::shading {

#define VOL_SHADER_SOURCE(...) #__VA_ARGS__
/// The formulas as GLSL: prepend kGlslPrelude first (it defines VOL_SHADER_FN).
inline constexpr const char* kGlslFormulas =
#include "vol/scene/shading_formulas.inc"
    ;
#undef VOL_SHADER_SOURCE

inline constexpr const char* kGlslPrelude = "#define VOL_SHADER_FN\n";

}  // namespace vol::shading
