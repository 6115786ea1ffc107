#include "vol/scene/motion.h"

#include <cmath>
#include <numbers>

namespace vol {

float vibrationOffset(const GlyphInstance& g, const ScenePreferences& prefs, double seconds) {
    const float v = g[Feature::Vibration];
    if (!(v > 0.0f)) return 0.0f;
    const float halfSize = placeGlyph(g, prefs).halfSize;
    const double phase = 2.0 * std::numbers::pi * static_cast<double>(v) * kVibrationHz * seconds;
    return kVibrationAmplitude * halfSize * static_cast<float>(std::sin(phase));
}

bool movesOnItsOwn(const Mapping& mapping) {
    if (!mapping.type().accepts(Feature::Vibration)) return false;
    const Binding& b = mapping.binding(Feature::Vibration);
    return b.kind == Binding::Kind::Dimension || (b.kind == Binding::Kind::Constant && b.constant > 0.0f);
}

void moveGlyphs(std::span<const GlyphInstance> still, std::span<GlyphInstance> moved, const ScenePreferences& prefs, double seconds) {
    for (std::size_t i = 0; i < still.size() && i < moved.size(); ++i) {
        // only the height: what else changed since (a cluster's openness) stays
        moved[i].values[index(Feature::Y)] = still[i][Feature::Y] + vibrationOffset(still[i], prefs, seconds);
    }
}

}  // namespace vol
