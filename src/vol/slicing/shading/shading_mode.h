#pragma once
// What a texel's stored intensity means: the slicer's, the impostor builder's and every renderer's
// shading. Its code (shadingCode) is what the shared formulas switch on (shading_formulas.inc:
// storedIntensity, texelLight) and what the GLSL programs are compiled for (SHADING).
#include <cstdint>

namespace vol {

enum class Shading : std::uint8_t {
    None,          // intensity 1 (navigation stacks, seed 13.3.2)
    DepthGrading,  // plane depth grading s = n / N (seed 10.3.1): nearer planes brighter
    Lambert,       // light at the viewer: intensity = max(0, normal . toViewer) (seed 10.3.2)
};

/// The shading as the formulas' code: 0 none, 1 depth grading, 2 Lambert.
constexpr int shadingCode(Shading s) { return static_cast<int>(s); }

}  // namespace vol
