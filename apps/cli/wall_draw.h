#pragma once
// One wall's picture (scene/camera/walls.h): the off-axis frustum of the head, moved by the navigation
// (scene/camera/navigation.h), both eyes composed in stereo. `volumetrics wall` and the walls of
// `volumetrics view --walls` draw through it, so that the two give the same picture of the same state.
#include <glm/vec3.hpp>

#include <string>

#include "scene_options.h"
#include "vol/base/image.h"
#include "vol/scene/camera/navigation.h"
#include "vol/scene/camera/walls.h"
#include "vol/scene/frame/glyph_resources.h"

namespace vol::cli {

/// The picture of wall `w` seen from `head` (room coordinates) with the world navigated by `n` (CPU renderer;
/// the legend as the scene's preferences say: walls turn it off). `progress` names the phase shown.
RgbaImage drawWallPicture(BuiltScene& b, GlyphResources& resources, const DisplayConfig& config, const Wall& w, const glm::vec3& head,
                          const Navigation& n, const std::string& progress);

/// @throws InputError naming `config` for a wall over 64 megapixels (per eye in a stereo pair).
void checkWallSizes(const DisplayConfig& config, const std::string& configPath);
/// @throws InputError naming `where` when the head (either eye in stereo) is on or behind a wall.
void checkHeadFacesWalls(const DisplayConfig& config, const glm::vec3& head, const std::string& where);

}  // namespace vol::cli
