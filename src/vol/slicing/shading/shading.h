#pragma once
// The byte layouts' decoders (texel_layout.inc) and the shading and compositing formulas
// (shading_formulas.inc) as C++: the same text the OpenGL renderer compiles as GLSL (shading_source.h), so
// that the CPU and GPU paths cannot drift.
#include <cmath>
#include <cstdint>
#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace vol::shading {

using namespace glm;
using uint = std::uint32_t;

#define VOL_SHADER_FN inline
#define VOL_SHADER_UNUSED(x) static_cast<void>(x)
#define VOL_SHADER_SOURCE(...) __VA_ARGS__
#include "vol/slicing/shading/texel_layout.inc"
#include "vol/slicing/shading/shading_formulas.inc"
#undef VOL_SHADER_SOURCE
#undef VOL_SHADER_UNUSED
#undef VOL_SHADER_FN

}  // namespace vol::shading
