#pragma once
// The shared C++/GLSL texts of this directory as GLSL source, for the OpenGL renderer's shaders: each
// text is turned into a string by the preprocessor (so it arrives as one line; comments are gone).
namespace vol::shading {

#define VOL_SHADER_SOURCE(...) #__VA_ARGS__
/// The layouts' decoders and the formulas as GLSL: prepend kGlslPrelude first (it defines VOL_SHADER_FN).
inline constexpr const char* kGlslFormulas =
#include "vol/slicing/shading/texel_layout.inc"
    "\n"
#include "vol/slicing/shading/shading_formulas.inc"
    ;
/// The slab sampler (slab_sampler.inc): after the formulas and a definition of uint slabVoxel(ivec3).
inline constexpr const char* kGlslSlabSampler =
#include "vol/slicing/shading/slab_sampler.inc"
    ;
#undef VOL_SHADER_SOURCE

inline constexpr const char* kGlslPrelude = "#define VOL_SHADER_FN\n#define VOL_SHADER_UNUSED(x)\n";

}  // namespace vol::shading
