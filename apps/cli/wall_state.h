#pragma once
// What the viewer as a CAVE's master (`view --walls`, view_walls.h) broadcasts to the walls' ranks each
// frame, and what `wall --state FILE.json` draws: the viewer's shared state (apps/viewer/remote_protocol.h:
// mapping, camera, selection, the remote control's serialization), its home view (the camera's change
// from it is the world's navigation, scene/camera/navigation.h), the head, the preferences that change
// the picture and the frame number. One JSON object:
//   {"frame": 12, "state": {"mapping": {...}, "camera": {...}, "selection": "X > 0.5"},
//    "home": {"azimuth": 35, "elevation": 25, "roll": 0, "zoom": 1.2, "target": [0.5, 0.5, 0.5]}, "head": [0, 0, 0.6],
//    "preferences": {"glyph_size": 0.04, "grid": true, "axes": true, "background": "black", "rim": "auto",
//                    "ambient": 0.3, "specular_exponent": 16, "texture": "noise", "shading": "lambert"}}
#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <string_view>

#include "remote_protocol.h"
#include "scene_options.h"
#include "vol/scene/camera/navigation.h"

namespace vol::cli {

/// The preferences a viewer's panels change that change a wall's picture.
struct WallPreferences {
    float glyphSize = 0.04f;
    bool grid = true, axes = true;
    Background background = Background::Black;
    Rim rim = Rim::Auto;
    float ambient = 0.3f, specularExponent = 16.0f;
    TexturePattern texture = TexturePattern::Noise;
    Shading shading = Shading::Lambert;
    bool topRight = false;
    bool nearFormula = false;  // LevelOfDetail::nearFormula
    bool operator==(const WallPreferences&) const = default;
};
WallPreferences wallPreferencesOf(const ScenePreferences& p);
void applyWallPreferences(ScenePreferences& p, const WallPreferences& w);

struct WallState {
    std::uint64_t frame = 0;
    viewer::SharedState view;  // mapping, camera, selection
    Camera home;               // the viewer's home view: azimuth, elevation, roll, zoom, target
    glm::vec3 head{0.0f};      // room coordinates
    WallPreferences prefs;
    /// The same picture: everything but the frame number.
    bool samePicture(const WallState& o) const;
    /// The same scene to draw (mapping, selection, preferences): only the camera, the head or the frame differ.
    bool sameScene(const WallState& o) const;
};

std::string wallStateToJson(const WallState& s);
/// @throws InputError naming `where` and the field for text that is not such an object.
WallState parseWallState(std::string_view json, const std::string& where);
/// A state file through the input policy (a regular file or a pipe, at most 4 MiB).
WallState readWallState(const std::string& path);

/// The world's navigation: the viewer's camera against its home view.
Navigation navigationOf(const WallState& s);

/// The state's mapping, selection (the highlight; the rest dimmed) and preferences on a scene the command's
/// flags built, which is placed again. The legend stays off (a legend on every wall would repeat).
/// @throws InputError naming `where` for a mapping or selection the table cannot take.
void applyWallState(BuiltScene& b, const SceneOptions& o, const WallState& s, const std::string& where);

}  // namespace vol::cli
