#include "vol/slicing/shading/shading_tables.h"

#include "vol/slicing/shading/shading.h"

namespace vol::shading {

ByteTable specularTable(float exponent) {
    ByteTable t{};
    for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(i)] = specularTerm(static_cast<float>(i), exponent);
    return t;
}

std::array<ByteTable, 3> lightTables(float ambient) {
    std::array<ByteTable, 3> t{};
    for (int s = 0; s < 3; ++s)
        for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(s)][static_cast<std::size_t>(i)] = texelLight(s, ambient, static_cast<float>(i), 0.0f, 0.0f);
    return t;
}

std::array<std::uint8_t, 256> lambertBytes(const std::array<glm::vec3, 256>& normals, const glm::vec3& direction) {
    std::array<std::uint8_t, 256> t{};
    t[0] = 255;
    for (int c = 1; c < 256; ++c) t[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(toByte(lambertIntensity(normals[static_cast<std::size_t>(c)], direction)));
    return t;
}

}  // namespace vol::shading
