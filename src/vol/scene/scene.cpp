#include "vol/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vol {

int poseLevel(float pose, int levels) {
    if (!(pose >= 0.0f)) pose = 0.0f;
    return static_cast<int>(std::lround(std::min(pose, 1.0f) * static_cast<float>(std::max(levels, 2) - 1)));
}

float poseAngle(int level, int levels) {
    return 0.5f * std::numbers::pi_v<float> * static_cast<float>(level) / static_cast<float>(std::max(levels, 2) - 1);
}

Placement placeGlyph(const GlyphInstance& g, const ScenePreferences& prefs) {
    Placement p;
    p.centre = glm::vec3(g[Feature::X], g[Feature::Y], g[Feature::Z]);
    p.halfSize = prefs.glyphSize * (0.5f + g[Feature::Size]);  // 0.5x .. 1.5x (DESIGN 2)
    p.poseLevel = poseLevel(g[Feature::Pose], prefs.poseLevels);
    const float a = poseAngle(p.poseLevel, prefs.poseLevels);
    const float c = std::cos(a), s = std::sin(a);
    // Tilt about the glyph's a (x) axis; glm is column-major.
    p.rotation = glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, c, s), glm::vec3(0, -s, c));
    return p;
}

}  // namespace vol
