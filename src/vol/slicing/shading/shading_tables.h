#pragma once
// The per-frame tables of the shared formulas, made in one place: the specular term and the light per
// intensity byte, and the Lambert byte per normal code.
#include <array>
#include <glm/vec3.hpp>

#include "vol/slicing/shading/shading_mode.h"

namespace vol::shading {

using ByteTable = std::array<float, 256>;

/// specularTerm(i, exponent) for every intensity byte i.
ByteTable specularTable(float exponent);
/// texelLight(shading, ambient, i, 0, 0) for every intensity byte i, per shading code (without the specular term).
std::array<ByteTable, 3> lightTables(float ambient);
/// The Lambert intensity byte per normal code for view direction `direction` (unit): toByte(lambertIntensity);
/// code 0, a voxel deep inside a part without a propagated normal, faces the viewer (a cut face): 255.
std::array<std::uint8_t, 256> lambertBytes(const std::array<glm::vec3, 256>& normals, const glm::vec3& direction);

}  // namespace vol::shading
