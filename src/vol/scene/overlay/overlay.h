#pragma once
// The scene's overlay geometry (seed 12.6.2): a white grid on the xy, xz and yz planes of the unit
// cube, the X, Y, Z axes, and their labels drawn as strokes. Plain line segments in world space, so
// the CPU and OpenGL renderers draw the same thing.
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "vol/scene/camera/camera.h"

namespace vol {

/// A line of a frame list, in RGBA: `colour` at `intensity` (white by default: the grid's grey), with
/// `alpha` (straight). Under the glyphs, or over everything (the glyphs and the sprites) when `over`.
struct LineSegment {
    glm::vec3 a, b;     // world space
    float intensity;    // the colour at this intensity
    float alpha;
    glm::vec3 colour{1.0f};
    bool over = false;  // drawn last (a selection box), not first

    /// The line's colour as drawn: premultiplied RGBA.
    glm::vec4 premultiplied() const { return {colour * intensity * alpha, alpha}; }
};

/// Grid (5 divisions per plane) and axes, in world space.
std::vector<LineSegment> gridAndAxes();
/// The stroked labels "X", "Y", "Z" beside the axis tips, facing the camera, about `pixels` tall.
std::vector<LineSegment> axisLabels(const Camera& camera, int width, int height, float pixels = 12.0f);

}  // namespace vol
