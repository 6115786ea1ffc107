// Walls of any orientation (scene/camera/walls.h): a floor, a ceiling and tilted walls have the same
// off-axis frustum as vertical ones, with the wall's own edges for the image's right and up. A closed
// box of six walls round the head sees every point of the room once, where the line from the head
// through the point meets the wall; a floor wall's picture shows a glyph there.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <random>
#include <string>

#include <fmt/format.h>

#include "vol/render_cpu/cpu_renderer.h"
#include "vol/scene/camera/walls.h"
#include "vol/scene/frame/frame_list.h"

namespace vol {
namespace {

constexpr int kPx = 200;

// Six walls 2 x 2 room units round the room's centre; the head off it, so every frustum is off-axis.
const char* kBox = R"({
  "walls": [
    {"name": "left",    "lower_left": [-1, -1, 1],  "lower_right": [-1, -1, -1], "upper_left": [-1, 1, 1],  "pixels": [200, 200]},
    {"name": "front",   "lower_left": [-1, -1, -1], "lower_right": [1, -1, -1],  "upper_left": [-1, 1, -1], "pixels": [200, 200]},
    {"name": "right",   "lower_left": [1, -1, -1],  "lower_right": [1, -1, 1],   "upper_left": [1, 1, -1],  "pixels": [200, 200]},
    {"name": "back",    "lower_left": [1, -1, 1],   "lower_right": [-1, -1, 1],  "upper_left": [1, 1, 1],   "pixels": [200, 200]},
    {"name": "floor",   "lower_left": [-1, -1, 1],  "lower_right": [1, -1, 1],   "upper_left": [-1, -1, -1], "pixels": [200, 200]},
    {"name": "ceiling", "lower_left": [-1, 1, -1],  "lower_right": [1, 1, -1],   "upper_left": [-1, 1, 1],  "pixels": [200, 200]}
  ],
  "head": [0.2, -0.3, 0.25],
  "room_to_world": {"scale": 0.5, "offset": [0.5, 0.5, 0.5]}
})";

// Where the line from the head through `room` meets the wall, in the wall's pixels (x right along the
// lower edge, y down from the upper edge); nullopt when it does not (behind, or outside the rectangle).
std::optional<glm::vec2> expectedPixel(const Wall& w, const glm::vec3& head, const glm::vec3& room) {
    const glm::vec3 x = w.lowerRight - w.lowerLeft, y = w.upperLeft - w.lowerLeft, n = glm::cross(x, y);
    const float t = glm::dot(w.lowerLeft - head, n) / glm::dot(room - head, n);
    if (!(t > 0.0f)) return std::nullopt;
    const glm::vec3 q = head + t * (room - head) - w.lowerLeft;
    const float u = glm::dot(q, x) / glm::dot(x, x), v = glm::dot(q, y) / glm::dot(y, y);
    if (u < -1e-5f || u > 1.0f + 1e-5f || v < -1e-5f || v > 1.0f + 1e-5f) return std::nullopt;
    return glm::vec2(u * static_cast<float>(w.width), (1.0f - v) * static_cast<float>(w.height));
}

TEST(WallOrientation, ASixSidedBoxSeesEveryPointOnceWhereTheLineFromTheHeadMeetsTheWall) {
    const DisplayConfig c = parseDisplayConfig(kBox, "box.json");
    ASSERT_EQ(c.walls.size(), 6u);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> in(-0.95f, 0.95f);
    int checked = 0;
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 room(in(rng), in(rng), in(rng));
        if (glm::length(room - c.head) < 0.05f) continue;
        int seen = 0;
        for (const Wall& w : c.walls) {
            const glm::vec3 p = wallCamera(c, w).project(c.toWorld(room), w.width, w.height);
            const bool inside = p.z > 0.0f && p.x >= 0.0f && p.x < static_cast<float>(w.width) && p.y >= 0.0f && p.y < static_cast<float>(w.height);
            const auto expected = expectedPixel(w, c.head, room);
            EXPECT_EQ(inside, expected.has_value() && expected->x < static_cast<float>(w.width) && expected->y < static_cast<float>(w.height))
                << w.name << " point " << i;
            if (!inside || !expected) continue;
            ++seen;
            EXPECT_NEAR(p.x, expected->x, 0.02f) << w.name << " point " << i;
            EXPECT_NEAR(p.y, expected->y, 0.02f) << w.name << " point " << i;
        }
        EXPECT_EQ(seen, 1) << "point " << i << " (" << room.x << ", " << room.y << ", " << room.z << ")";
        ++checked;
    }
    EXPECT_GT(checked, 1900);
}

TEST(WallOrientation, ATiltedWallsImageRunsAlongItsOwnEdges) {
    // A wall leaning back 30 degrees whose lower edge also climbs 20 degrees: neither vertical nor level.
    const float a = 30.0f * 3.14159265f / 180.0f, b = 20.0f * 3.14159265f / 180.0f;
    const glm::vec3 x(std::cos(b), std::sin(b), 0.0f);
    const glm::vec3 lean(0.0f, std::cos(a), -std::sin(a));
    const glm::vec3 y = glm::normalize(lean - glm::dot(lean, x) * x);
    const glm::vec3 ll(-1.0f, -1.0f, -1.5f), lr = ll + 2.0f * x, ul = ll + 2.0f * y;
    const std::string json = fmt::format(R"({{"walls": [{{"lower_left": [{}, {}, {}], "lower_right": [{}, {}, {}], "upper_left": [{}, {}, {}], "pixels": [200, 200]}}]}})",
                                         ll.x, ll.y, ll.z, lr.x, lr.y, lr.z, ul.x, ul.y, ul.z);
    const DisplayConfig c = parseDisplayConfig(json, "tilted.json");
    const Wall& w = c.walls[0];
    const Camera cam = wallCamera(c, w);
    EXPECT_NEAR(glm::dot(cam.right(), x), 1.0f, 1e-4f);
    EXPECT_NEAR(glm::dot(cam.up(), y), 1.0f, 1e-4f);
    for (const glm::vec3 corner : {ll, lr, ul, lr + ul - ll}) {
        const glm::vec3 p = cam.project(c.toWorld(corner), 200, 200);
        const auto e = expectedPixel(w, c.head, corner);
        ASSERT_TRUE(e.has_value());
        EXPECT_NEAR(p.x, e->x, 0.02f);
        EXPECT_NEAR(p.y, e->y, 0.02f);
    }
}

TEST(WallOrientation, AFloorWallsPictureShowsAGlyphWhereTheHeadSeesIt) {
    const DisplayConfig c = parseDisplayConfig(kBox, "box.json");
    const Wall& floor = c.walls[4];
    ASSERT_EQ(floor.name, "floor");
    Scene s;
    s.type = findGlyphType("cross");
    const glm::vec3 room(-0.4f, -0.8f, -0.3f);  // below the head, towards the front left
    const glm::vec3 world = c.toWorld(room);
    GlyphInstance g;
    for (std::size_t f = 0; f < kFeatureCount; ++f) g.values[f] = s.type->defaultValue(static_cast<Feature>(f));
    g.values[index(Feature::X)] = world.x, g.values[index(Feature::Y)] = world.y, g.values[index(Feature::Z)] = world.z;
    s.glyphs.push_back(g);
    s.prefs.glyphSize = 0.04f;
    s.prefs.lod.impostorPixels = 0;
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const FrameList f = buildFrameList(s, wallCamera(c, floor), res, kPx, kPx, {.grid = false});
    CpuTarget t(kPx, kPx);
    draw(f, t);
    const RgbaImage img = t.image();
    // the lit pixels' centre is where the line from the head through the glyph meets the floor
    double sx = 0, sy = 0, n = 0;
    for (int py = 0; py < kPx; ++py)
        for (int px = 0; px < kPx; ++px)
            if (const std::uint8_t* p = img.at(px, py); p[0] + p[1] + p[2] > 24) sx += px + 0.5, sy += py + 0.5, ++n;
    ASSERT_GT(n, 20.0) << "the glyph is not on the floor's picture";
    const glm::vec2 e = *expectedPixel(floor, c.head, room);
    EXPECT_NEAR(sx / n, e.x, 2.0);
    EXPECT_NEAR(sy / n, e.y, 2.0);
    // and on no side wall: the front wall sees it only below its lower edge
    EXPECT_FALSE(expectedPixel(c.walls[1], c.head, room).has_value());
}

}  // namespace
}  // namespace vol
