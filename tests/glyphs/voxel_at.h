#pragma once
// Voxels addressed by their centre: the voxel whose centre is (ua, ub, uc) / d in glyph units, where
// u = 2i + 1 - d (label_volume.h). Tests pick u by hand from the formulas of DESIGN 3.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "vol/volume/label_volume.h"

namespace vol::test {

/// Voxel index of centre numerator u (u = 2i + 1 - d, so u has the parity of d - 1).
inline int indexOfCentre(int u, int d) {
    const int twice = u + d - 1;
    if (twice % 2 != 0 || twice < 0 || twice > 2 * (d - 1))
        throw std::invalid_argument("no voxel centre at " + std::to_string(u) + "/" + std::to_string(d));
    return twice / 2;
}

/// Label of the voxel centred at (ua, ub, uc) / d.
inline std::uint8_t labelAt(const LabelVolume& v, int ua, int ub, int uc) {
    const int d = v.dim();
    return v.at(indexOfCentre(ua, d), indexOfCentre(ub, d), indexOfCentre(uc, d));
}

}  // namespace vol::test
