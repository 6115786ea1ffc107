#pragma once
// Self-moving glyphs (seed 2.2.1, "objects in 3D space may have individual movements such as rotation
// and vibration"): the vibration feature makes a glyph move up and down on its own, at a rate that
// follows the value: v * kVibrationHz cycles a second (0: still), by kVibrationAmplitude of its half
// size either way. Off unless the feature is mapped (its default is 0). The viewer moves the glyphs by
// its clock while the animation plays or the feature is mapped; render moves them by the film's time
// (frame / --fps).
#include <span>

#include "vol/mapping/glyph_instance.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/scene.h"

namespace vol {

inline constexpr float kVibrationHz = 2.0f;          // cycles a second at value 1
inline constexpr float kVibrationAmplitude = 0.5f;  // of the glyph's half size, either way

/// How far (world units, along +y) a glyph is moved at `seconds`:
/// kVibrationAmplitude * halfSize * sin(2 pi * v * kVibrationHz * seconds).
float vibrationOffset(const GlyphInstance& g, const ScenePreferences& prefs, double seconds);

/// Whether the mapping makes glyphs move (vibration driven by a dimension or a constant above 0).
bool movesOnItsOwn(const Mapping& mapping);

/// Moves each glyph of `moved` to where `still`'s is at `seconds`: its height (y) from still's, its other
/// values as they are (a cluster glyph's openness). @pre moved.size() == still.size()
void moveGlyphs(std::span<const GlyphInstance> still, std::span<GlyphInstance> moved, const ScenePreferences& prefs, double seconds);

}  // namespace vol
