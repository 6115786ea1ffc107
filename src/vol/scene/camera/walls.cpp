#include "vol/scene/camera/walls.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/json_document.h"
#include "vol/base/text.h"

namespace vol {

namespace {

using json = nlohmann::json;
constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;
constexpr float kMaxCoordinate = 1e6f;
constexpr int kMaxConfigDepth = 16;  // walls: an object of arrays of objects of corner arrays

[[noreturn]] void fail(const std::string& file, const std::string& where, const std::string& what) {
    throw InputError(fmt::format("{}: {}: {}", shownText(file, 256), where, what));
}

glm::vec3 point(const json& j, const std::string& file, const std::string& where) {
    if (!j.is_array() || j.size() != 3) fail(file, where, "expected [x, y, z], three numbers");
    glm::vec3 p;
    for (int i = 0; i < 3; ++i) {
        if (!j[i].is_number()) fail(file, where, "expected [x, y, z], three numbers");
        const double v = j[i].get<double>();
        if (!std::isfinite(v) || std::abs(v) > kMaxCoordinate)
            fail(file, where, fmt::format("expected finite coordinates within +-{:g}, got {}", kMaxCoordinate, j[i].dump()));
        p[i] = static_cast<float>(v);
    }
    return p;
}

}  // namespace

DisplayConfig parseDisplayConfig(std::string_view text, const std::string& file) {
    // Syntax errors and keys given twice (nlohmann would keep the last silently) name their line and column.
    const json doc = parseJsonDocument(text, file, kMaxConfigDepth).value;
    if (!doc.is_object()) fail(file, "the document", "expected an object with \"walls\"");
    for (const auto& [key, value] : doc.items())
        if (key != "walls" && key != "head" && key != "room_to_world" && key != "stereo")
            fail(file, quotedText(key, 64), "unknown key (expected walls, head, room_to_world, stereo)");
    DisplayConfig c;
    if (doc.contains("head")) c.head = point(doc["head"], file, "head");
    if (doc.contains("room_to_world")) {
        const json& r = doc["room_to_world"];
        if (!r.is_object()) fail(file, "room_to_world", "expected {\"scale\": S, \"offset\": [x, y, z]}");
        for (const auto& [key, value] : r.items())
            if (key != "scale" && key != "offset") fail(file, "room_to_world." + quotedText(key, 64), "unknown key (expected scale, offset)");
        if (r.contains("scale")) {
            if (!r["scale"].is_number() || !(r["scale"].get<double>() > 0.0) || !(r["scale"].get<double>() <= 1e6))
                fail(file, "room_to_world.scale", "expected a number above 0 and at most 1e6");
            c.roomScale = r["scale"].get<float>();
        }
        if (r.contains("offset")) c.roomOffset = point(r["offset"], file, "room_to_world.offset");
    }
    if (doc.contains("stereo")) {
        const json& st = doc["stereo"];
        if (!st.is_object()) fail(file, "stereo", "expected {\"mode\": M, \"eye_separation\": S, \"right\": [x, y, z]}");
        for (const auto& [key, value] : st.items())
            if (key != "mode" && key != "eye_separation" && key != "right")
                fail(file, "stereo." + quotedText(key, 64), "unknown key (expected mode, eye_separation, right)");
        if (!st.contains("mode") || !st["mode"].is_string()) fail(file, "stereo.mode", "expected anaglyph, side-by-side, top-bottom or off");
        const auto mode = parseStereoMode(st["mode"].get<std::string>());
        if (!mode) fail(file, "stereo.mode", fmt::format("{}: expected anaglyph, side-by-side, top-bottom or off", quotedText(st["mode"].get<std::string>(), 64)));
        c.stereo.mode = *mode;
        if (st.contains("eye_separation")) {
            const json& e = st["eye_separation"];
            if (!e.is_number() || !(e.get<double>() > 0.0) || !(e.get<double>() <= 1e3))
                fail(file, "stereo.eye_separation", "expected a number above 0 and at most 1000 (room units)");
            c.stereo.separation = e.get<float>();
        }
        if (st.contains("right")) {
            const glm::vec3 r = point(st["right"], file, "stereo.right");
            if (!(glm::length(r) > 1e-6f)) fail(file, "stereo.right", "expected a direction, not [0, 0, 0]");
            c.stereo.right = glm::normalize(r);
        }
    }
    if (!doc.contains("walls") || !doc["walls"].is_array() || doc["walls"].empty())
        fail(file, "walls", "expected a list of at least one wall");
    if (doc["walls"].size() > kMaxWalls) fail(file, "walls", fmt::format("at most {} walls, got {}", kMaxWalls, doc["walls"].size()));
    for (std::size_t n = 0; n < doc["walls"].size(); ++n) {
        const json& w = doc["walls"][n];
        std::string where = fmt::format("walls[{}]", n);
        if (!w.is_object()) fail(file, where, "expected an object with lower_left, lower_right, upper_left and pixels");
        Wall wall;
        if (w.contains("name")) {
            if (!w["name"].is_string() || w["name"].get<std::string>().empty() || w["name"].get<std::string>().size() > 64)
                fail(file, where + ".name", "expected a name of 1 to 64 characters");
            wall.name = w["name"].get<std::string>();
            for (char ch : wall.name)
                if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_'))
                    fail(file, where + ".name", "expected letters, digits, '-' and '_' only (it names the wall's image file)");
            for (const Wall& other : c.walls)
                if (other.name == wall.name) fail(file, where + ".name", fmt::format("\"{}\" names another wall too", wall.name));
        } else {
            wall.name = fmt::format("wall{}", n);
        }
        where += " (" + wall.name + ")";
        for (const auto& [key, value] : w.items())
            if (key != "name" && key != "lower_left" && key != "lower_right" && key != "upper_left" && key != "pixels")
                fail(file, where + "." + quotedText(key, 64), "unknown key (expected name, lower_left, lower_right, upper_left, pixels)");
        for (const char* key : {"lower_left", "lower_right", "upper_left", "pixels"})
            if (!w.contains(key)) fail(file, where, fmt::format("missing \"{}\"", key));
        wall.lowerLeft = point(w["lower_left"], file, where + ".lower_left");
        wall.lowerRight = point(w["lower_right"], file, where + ".lower_right");
        wall.upperLeft = point(w["upper_left"], file, where + ".upper_left");
        const json& px = w["pixels"];
        if (!px.is_array() || px.size() != 2 || !px[0].is_number_integer() || !px[1].is_number_integer() || px[0].get<long long>() < 1 ||
            px[1].get<long long>() < 1 || px[0].get<long long>() > 16384 || px[1].get<long long>() > 16384)
            fail(file, where + ".pixels", "expected [width, height], whole numbers from 1 to 16384");
        wall.width = px[0].get<int>(), wall.height = px[1].get<int>();
        const glm::vec3 x = wall.lowerRight - wall.lowerLeft, y = wall.upperLeft - wall.lowerLeft;
        const float w0 = glm::length(x), h0 = glm::length(y);
        if (!(w0 > 1e-6f) || !(h0 > 1e-6f)) fail(file, where, "the corners are not apart: the wall has no width or height");
        if (std::abs(glm::dot(x, y)) > 1e-3f * w0 * h0) fail(file, where, "not a rectangle: lower_right - lower_left is not at right angles to upper_left - lower_left");
        const float aspect = w0 / h0, pixels = static_cast<float>(wall.width) / static_cast<float>(wall.height);
        if (std::abs(aspect / pixels - 1.0f) > 0.01f)
            fail(file, where + ".pixels", fmt::format("{}x{} pixels are not square on a {:g} x {:g} wall (aspect {:.4f}, pixels {:.4f})", wall.width,
                                                      wall.height, w0, h0, aspect, pixels));
        // The head must see the wall's front: lower-right to the right of lower-left.
        if (!headFacesWall(wall, c.head))
            fail(file, where, "the head is behind the wall or on it (seen from the head, lower_right must lie right of lower_left)");
        c.walls.push_back(std::move(wall));
    }
    // In stereo each eye, half the separation to either side of the head, must see every wall too.
    if (const Wall* w = wallNotFacing(c, c.head))
        fail(file, "stereo.eye_separation", fmt::format("an eye of the head is on or behind wall {} ({:g} room units apart)", shownText(w->name, 64),
                                                        c.stereo.separation));
    return c;
}

DisplayConfig readDisplayConfig(const std::string& path) {
    return parseDisplayConfig(readSmallInputFile(path, "display configuration", kMaxConfigBytes), path);
}

Camera wallCamera(const DisplayConfig& config, const Wall& wall) { return wallCamera(config, wall, config.head); }

bool headFacesWall(const Wall& wall, const glm::vec3& head) {
    const glm::vec3 normal = glm::normalize(glm::cross(wall.lowerRight - wall.lowerLeft, wall.upperLeft - wall.lowerLeft));
    return glm::dot(head - wall.lowerLeft, normal) > 1e-6f;  // NaN: false
}

const Wall* wallNotFacing(const DisplayConfig& config, const glm::vec3& head) {
    for (const Wall& w : config.walls) {
        if (!headFacesWall(w, head)) return &w;
        if (config.stereo.mode != StereoMode::Off && (!headFacesWall(w, wallEye(config, head, -1)) || !headFacesWall(w, wallEye(config, head, +1))))
            return &w;
    }
    return nullptr;
}

glm::vec3 wallEye(const DisplayConfig& config, const glm::vec3& head, int eye) {
    return head + config.stereo.right * (0.5f * config.stereo.separation * static_cast<float>(eye));
}

Camera wallCamera(const DisplayConfig& config, const Wall& wall, const glm::vec3& headRoom) {
    // In world units: the corners, the head, the wall's axes and inward normal.
    const glm::vec3 ll = config.toWorld(wall.lowerLeft), lr = config.toWorld(wall.lowerRight), ul = config.toWorld(wall.upperLeft);
    const glm::vec3 head = config.toWorld(headRoom);
    const glm::vec3 x = glm::normalize(lr - ll), y = glm::normalize(ul - ll), normal = glm::cross(x, y);
    const float height = glm::length(ul - ll);
    const float distance = std::max(1e-6f, glm::dot(head - ll, normal));  // head to the wall's plane
    Camera c;
    c.projection = Projection::Perspective;
    constexpr float kDeg = 180.0f / std::numbers::pi_v<float>;
    const glm::vec3 yRoom = glm::normalize(wall.upperLeft - wall.lowerLeft), xRoom = glm::normalize(wall.lowerRight - wall.lowerLeft);
    if (std::abs(yRoom.x) <= 1e-3f && std::abs(yRoom.z) <= 1e-3f) {
        // A vertical wall: forward = -normal is horizontal, the azimuth alone turns to it (Camera::forward, right).
        c.azimuth = std::atan2(normal.x, normal.z) * kDeg;
        c.elevation = 0.0f;
    } else if (std::abs(xRoom.y) <= 1e-3f && std::abs(normal.y) >= 1.0f - 1e-6f) {
        // A floor (normal up: looked at from above) or a ceiling: straight down or up, the azimuth
        // turning the camera's level right() onto the wall's lower edge (its up then is the wall's side).
        c.azimuth = std::atan2(-x.z, x.x) * kDeg;
        c.elevation = normal.y > 0.0f ? 90.0f : -90.0f;
    } else {
        // Any other orientation: forward = -normal, and the image turned about it until right() runs
        // along the wall's lower edge (up() then along its left edge).
        c.azimuth = std::atan2(normal.x, normal.z) * kDeg;
        c.elevation = std::asin(std::clamp(normal.y, -1.0f, 1.0f)) * kDeg;
        const Camera level = c;
        c.roll = std::atan2(glm::dot(x, level.up()), glm::dot(x, level.right())) * kDeg;
    }
    c.zoom = 1.0f;
    c.fovY = 2.0f * std::atan(0.5f * height / distance) * kDeg;
    c.distance = distance;
    c.target = head - normal * distance;  // the foot of the head on the wall's plane; eye() = head
    // The wall's centre relative to that foot, in half wall heights: the image centre is the wall's.
    const glm::vec3 centre = 0.5f * (lr + ul);
    const float dx = glm::dot(centre - c.target, x), dy = glm::dot(centre - c.target, y);
    c.screenShift = -dx / (0.5f * height);
    c.screenShiftY = -dy / (0.5f * height);
    return c;
}

}  // namespace vol
