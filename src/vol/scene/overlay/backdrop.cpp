#include "vol/scene/overlay/backdrop.h"

namespace vol {

namespace {

glm::vec3 backgroundColour(Background b) {
    switch (b) {
        case Background::Black: return glm::vec3(0.0f);
        case Background::White: return glm::vec3(1.0f);
        case Background::Grey: return glm::vec3(0.5f);
    }
    return glm::vec3(0.0f);
}

bool light(Background b) { return b != Background::Black; }

}  // namespace

Backdrop backdropOf(const ScenePreferences& prefs) {
    Backdrop d;
    d.colour = backgroundColour(prefs.background);
    d.rim = prefs.rim == Rim::On || (prefs.rim == Rim::Auto && prefs.background != Background::Black);
    // The opposite colour: a dark rim on a light background (grey counts as light: black reads better on
    // it than white does), a light rim on black.
    d.rimColour = light(prefs.background) ? glm::vec3(0.0f) : glm::vec3(1.0f);
    return d;
}

OverlayInk overlayInk(Background background) {
    if (!light(background)) return {{0.92f, 0.92f, 0.92f, 1.0f}, {0.62f, 0.62f, 0.62f, 1.0f}, glm::vec3(1.0f)};
    if (background == Background::Grey) return {{0.02f, 0.02f, 0.02f, 1.0f}, {0.14f, 0.14f, 0.14f, 1.0f}, glm::vec3(0.0f)};
    return {{0.08f, 0.08f, 0.08f, 1.0f}, {0.3f, 0.3f, 0.3f, 1.0f}, glm::vec3(0.0f)};
}

}  // namespace vol
