#pragma once
// Helpers for render tests: scenes from 2sphere, screen boxes, isolated glyphs.
#include <glm/vec3.hpp>
#include <vector>

#include "vol/data/normalize.h"
#include "vol/data/two_sphere.h"
#include "scene/scene_test_util.h"
#include "vol/render_cpu/software_renderer.h"

namespace vol::test {

inline double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    const double n = static_cast<double>(a.size());
    double ma = 0, mb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

}  // namespace vol::test
