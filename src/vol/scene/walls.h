#pragma once
// Display walls (a CAVE, a power wall): each wall a rectangle in room coordinates with its pixel size,
// seen from a tracked head position through an off-axis (asymmetric) frustum whose image plane is
// the wall itself (generalized perspective projection), so that neighbouring walls meet without a
// seam: a glyph crossing from one to the next continues on the same pixel row.
//
// The configuration file (JSON):
//   {"walls": [{"name": "front", "lower_left": [-1,-1,-1], "lower_right": [1,-1,-1], "upper_left": [-1,1,-1],
//               "pixels": [1024, 1024]}, ...],
//    "head": [0, 0, 0],                                   // optional, default the origin
//    "room_to_world": {"scale": 0.5, "offset": [0.5, 0.5, 0.5]}}   // optional: world = offset + scale * room
// Walls are vertical (their upper-left corner straight above the lower-left one, room y up) and
// rectangular; lower-right lies to the right of lower-left as the head sees the wall; their pixels are
// square (the pixel size has the wall's aspect ratio, within 1%).
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "vol/scene/camera.h"

namespace vol {

struct Wall {
    std::string name;
    glm::vec3 lowerLeft{0}, lowerRight{0}, upperLeft{0};  // room coordinates
    int width = 0, height = 0;                            // pixels
};

struct DisplayConfig {
    std::vector<Wall> walls;
    glm::vec3 head{0.0f};               // room coordinates
    float roomScale = 1.0f;             // world = roomOffset + roomScale * room
    glm::vec3 roomOffset{0.0f};

    glm::vec3 toWorld(const glm::vec3& room) const { return roomOffset + roomScale * room; }
};

/// The most walls a configuration holds.
inline constexpr std::size_t kMaxWalls = 64;

/// Parses a configuration. @throws InputError naming the file, the wall and the field and what was expected.
DisplayConfig parseDisplayConfig(std::string_view json, const std::string& fileName);
/// Reads one through the input policy (a regular file or a pipe, at most 1 MiB).
DisplayConfig readDisplayConfig(const std::string& path);

/// The camera that shows a wall as the head sees it: the eye at the head, looking along the wall's
/// inward normal, the frustum through the wall's corners (Camera::screenShift, screenShiftY).
/// The second form takes a tracked head position (room coordinates) instead of the configuration's.
Camera wallCamera(const DisplayConfig& config, const Wall& wall);
Camera wallCamera(const DisplayConfig& config, const Wall& wall, const glm::vec3& head);

}  // namespace vol
