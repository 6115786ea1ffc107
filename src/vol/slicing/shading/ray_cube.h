#pragma once
// The ray/cube slab test, for every caller: the slicer's rows, the impostor builder's rays, picking and
// the CPU renderer's volume items.
#include <glm/vec3.hpp>
#include <utility>

namespace vol {

/// Clips the ray o + t r (any length of r) to the glyph cube [-1,1]^3 (the slab test): narrows
/// [t0, t1] to the part inside and returns whether any is left. A ray parallel to a face and outside
/// or on it misses.
inline bool clipRayToCube(const glm::vec3& o, const glm::vec3& r, float& t0, float& t1) {
    for (int a = 0; a < 3; ++a) {
        if (r[a] > -1e-12f && r[a] < 1e-12f) {
            if (o[a] <= -1.0f || o[a] >= 1.0f) return false;
            continue;
        }
        float ta = (-1.0f - o[a]) / r[a], tb = (1.0f - o[a]) / r[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = ta > t0 ? ta : t0, t1 = tb < t1 ? tb : t1;
    }
    return t0 < t1;
}

}  // namespace vol
