#pragma once
// Navigation in a CAVE (DESIGN 12): the head is each wall's camera (scene/camera/walls.h), so the viewer's
// camera, turned, zoomed or moved by its user, cannot be the walls' camera too. It becomes a world
// transform instead, applied to the scene in front of the walls: the data turned, scaled and moved so
// that, seen from the room, it shows what the viewer's camera shows. The transform is the viewer
// camera's change since its home view: a point at frame coordinates q of the camera now (right, up,
// back, in units of its zoom, about its target) goes to the same coordinates q of the home camera, so
//   world' = home.target + (now.zoom / home.zoom) * Rhome * Rnow^T * (world - now.target),
// R the camera's frame (columns right, up, back). The camera at home is no navigation: the walls show
// what `volumetrics wall` shows.
//
// The renderers take the transform as a camera: `navigatedCamera` moves a wall's camera by its inverse,
// which sees the data as the wall's camera sees the transformed data (the same pixels; the one formula).
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "vol/scene/camera/camera.h"

namespace vol {

/// world' = to + scale * rotation * (world - from)
struct Navigation {
    glm::mat3 rotation{1.0f};
    float scale = 1.0f;
    glm::vec3 from{0.5f}, to{0.5f};

    glm::vec3 apply(const glm::vec3& world) const { return to + scale * (rotation * (world - from)); }
    bool identity() const;
};

/// The camera's frame: columns right(), up(), -forward().
glm::mat3 cameraFrame(const Camera& c);

/// The navigation of a viewer camera `now` against its home view (azimuth, elevation, roll, zoom and target; the
/// projection, distance and field of view do not navigate).
Navigation navigationBetween(const Camera& home, const Camera& now);

/// A camera that sees the world as `camera` sees the world navigated by `n`: project(navigatedCamera(c, n), p)
/// equals project(c, n.apply(p)) for every point p.
Camera navigatedCamera(const Camera& camera, const Navigation& n);

/// Azimuth, elevation and roll (degrees) of a camera whose forward and right are these (unit, orthogonal):
/// Camera::forward() and right() give them back (at elevation +-90 the azimuth is 0 and the roll turns).
void setCameraAxes(Camera& c, const glm::vec3& forward, const glm::vec3& right);

}  // namespace vol
