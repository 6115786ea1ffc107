#pragma once
// What a picture is drawn against (seed 2.2.1): its background colour, the glyph rim of the opposite
// colour, and the ink of its overlay (text, axes, grid) chosen to read on it. The frame list carries the
// backdrop (FrameList::backdrop); every backend puts the picture over the background and draws the rim
// with the one formula of slicing/shading/shading_formulas.inc (rimCoverage).
#include <glm/vec3.hpp>

#include "vol/glyphs/palette.h"
#include "vol/scene/scene.h"

namespace vol {

struct Backdrop {
    glm::vec3 colour{0.0f};     // the background, behind everything (black: the picture as it always was)
    bool rim = false;           // a rim around the glyphs
    glm::vec3 rimColour{1.0f};  // the opposite of the background
    bool black() const { return colour == glm::vec3(0.0f); }
    bool operator==(const Backdrop&) const = default;
};

/// The backdrop of a scene's preferences (background, rim).
Backdrop backdropOf(const ScenePreferences& prefs);

/// The overlay's colours on a background: text, dimmer text (notes, tick labels of the legend) and the
/// colour of the grid and axis lines (drawn at their intensities).
struct OverlayInk {
    Rgba text, dimText;
    glm::vec3 line{1.0f};
};
OverlayInk overlayInk(Background background);

}  // namespace vol
