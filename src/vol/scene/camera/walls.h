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
//    "room_to_world": {"scale": 0.5, "offset": [0.5, 0.5, 0.5]},   // optional: world = offset + scale * room
//    "stereo": {"mode": "side-by-side", "eye_separation": 0.065, "right": [1, 0, 0]}}  // optional: a pair per wall
// With stereo each wall is drawn twice, from each eye (the head -+ half the separation along `right`,
// room units), each through the wall's own off-axis frustum: the wall is the focal plane.
// Walls are rectangles of any orientation: vertical ones, a floor or a ceiling (a 6-sided CAVE), or
// tilted; lower-right lies to the right of lower-left as the head sees the wall, and the image's up runs
// from lower-left to upper-left (the wall's own edges, whatever the room's up); their pixels are
// square (the pixel size has the wall's aspect ratio, within 1%).
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "vol/scene/camera/camera.h"
#include "vol/scene/camera/stereo.h"

namespace vol {

struct Wall {
    std::string name;
    glm::vec3 lowerLeft{0}, lowerRight{0}, upperLeft{0};  // room coordinates
    int width = 0, height = 0;                            // pixels
};

struct WallStereo {
    StereoMode mode = StereoMode::Off;
    float separation = 0.065f;       // room units between the eyes
    glm::vec3 right{1.0f, 0, 0};     // unit: from the left eye to the right one, in the room
};

struct DisplayConfig {
    std::vector<Wall> walls;
    WallStereo stereo;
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

/// One eye of a head (room coordinates): eye -1 the left, +1 the right (the configuration's stereo).
glm::vec3 wallEye(const DisplayConfig& config, const glm::vec3& head, int eye);

/// Whether a point of the room (a head, an eye) is in front of the wall (on the side its front faces,
/// not on its plane): a wall's frustum exists only from there.
bool headFacesWall(const Wall& wall, const glm::vec3& head);
/// The first wall the head (in stereo, either eye) is not in front of, or nullptr when it sees them all.
const Wall* wallNotFacing(const DisplayConfig& config, const glm::vec3& head);

}  // namespace vol
