// Display walls (scene/camera/walls.h): each wall's frustum passes through its corners as the head sees them;
// a glyph crossing the seam between two walls at right angles continues on the same pixel rows, with
// no gap and no doubling; two coplanar walls side by side equal one wide wall's picture.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "vol/base/error.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/scene/camera/walls.h"

namespace vol {
namespace {

constexpr int kPx = 160;

// A CAVE of three walls 2 x 2 room units around the head at the origin: left, front, right.
const char* kCave = R"({
  "walls": [
    {"name": "left",  "lower_left": [-1, -1, 1],  "lower_right": [-1, -1, -1], "upper_left": [-1, 1, 1],  "pixels": [160, 160]},
    {"name": "front", "lower_left": [-1, -1, -1], "lower_right": [1, -1, -1],  "upper_left": [-1, 1, -1], "pixels": [160, 160]},
    {"name": "right", "lower_left": [1, -1, -1],  "lower_right": [1, -1, 1],   "upper_left": [1, 1, -1],  "pixels": [160, 160]}
  ],
  "head": [0, 0, 0],
  "room_to_world": {"scale": 0.5, "offset": [0.5, 0.5, 0.5]}
})";

Scene glyphsAt(std::initializer_list<glm::vec3> at, float size = 0.06f) {
    Scene s;
    s.type = findGlyphType("cross");
    for (const glm::vec3& p : at) {
        GlyphInstance g;
        for (std::size_t f = 0; f < kFeatureCount; ++f) g.values[f] = s.type->defaultValue(static_cast<Feature>(f));
        g.values[index(Feature::X)] = p.x, g.values[index(Feature::Y)] = p.y, g.values[index(Feature::Z)] = p.z;
        g.values[index(Feature::Colour1)] = 0.2f;
        s.glyphs.push_back(g);
    }
    s.prefs.glyphSize = size;
    s.prefs.lod.impostorPixels = 0;  // sliced, so both walls sample the same volume
    return s;
}

RgbaImage renderWall(const Scene& s, const Camera& cam, int w, int h) {
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const FrameList f = buildFrameList(s, cam, res, w, h, {.grid = false});
    CpuTarget t(w, h);
    draw(f, t);
    return t.image();
}

bool lit(const RgbaImage& img, int x, int y) {
    const std::uint8_t* p = img.at(x, y);
    return p[0] + p[1] + p[2] > 24;
}

TEST(Walls, AWallsFrustumPassesThroughItsCorners) {
    const DisplayConfig c = parseDisplayConfig(kCave, "cave.json");
    ASSERT_EQ(c.walls.size(), 3u);
    glm::vec3 head(0.3f, -0.2f, 0.25f);  // off centre: asymmetric frusta
    for (const Wall& w : c.walls) {
        SCOPED_TRACE(w.name);
        const Camera cam = wallCamera(c, w, head);
        EXPECT_NEAR(glm::length(cam.eye() - c.toWorld(head)), 0.0f, 1e-5f);
        const glm::vec3 ur = w.lowerRight + (w.upperLeft - w.lowerLeft);
        // corners project to the image's corners, the centre to its centre
        auto at = [&](const glm::vec3& room) { return cam.project(c.toWorld(room), w.width, w.height); };
        EXPECT_NEAR(at(w.lowerLeft).x, 0.0f, 1e-3f);
        EXPECT_NEAR(at(w.lowerLeft).y, static_cast<float>(w.height), 1e-3f);
        EXPECT_NEAR(at(w.lowerRight).x, static_cast<float>(w.width), 1e-3f);
        EXPECT_NEAR(at(w.upperLeft).y, 0.0f, 1e-3f);
        EXPECT_NEAR(at(ur).x, static_cast<float>(w.width), 1e-3f);
        EXPECT_NEAR(at(ur).y, 0.0f, 1e-3f);
        // and the ray through a pixel meets the wall where that pixel is
        const Ray r = cam.ray(0.25f * w.width, 0.75f * w.height, w.width, w.height);
        const glm::vec3 want = c.toWorld(w.lowerLeft + 0.25f * (w.lowerRight - w.lowerLeft) + 0.25f * (w.upperLeft - w.lowerLeft));
        const glm::vec3 dir = glm::normalize(want - r.origin);
        EXPECT_NEAR(glm::dot(dir, r.direction), 1.0f, 1e-6f);
    }
}

TEST(Walls, AGlyphAcrossTheSeamLinesUp) {
    const DisplayConfig c = parseDisplayConfig(kCave, "cave.json");
    // A glyph on the diagonal between the left and the front wall (room x = z < 0), a little above the eye.
    const glm::vec3 room(-0.55f, 0.12f, -0.55f);
    const Scene s = glyphsAt({c.toWorld(room)});
    const RgbaImage left = renderWall(s, wallCamera(c, c.walls[0]), kPx, kPx);
    const RgbaImage front = renderWall(s, wallCamera(c, c.walls[1]), kPx, kPx);
    const RgbaImage right = renderWall(s, wallCamera(c, c.walls[2]), kPx, kPx);
    // The seam is the left wall's last column and the front wall's first: the same rows are lit there.
    std::vector<int> rowsLeft, rowsFront;
    for (int y = 0; y < kPx; ++y) {
        if (lit(left, kPx - 1, y)) rowsLeft.push_back(y);
        if (lit(front, 0, y)) rowsFront.push_back(y);
    }
    ASSERT_GT(rowsFront.size(), 10u) << "the glyph does not reach the seam";
    ASSERT_GT(rowsLeft.size(), 10u);
    EXPECT_LE(std::abs(rowsLeft.front() - rowsFront.front()), 1);
    EXPECT_LE(std::abs(rowsLeft.back() - rowsFront.back()), 1);
    // No gap, no doubling: the glyph's width across the seam (columns lit on its middle row, on both
    // walls) is what a wall facing it straight on would show within a few pixels... both halves are
    // about equal (it sits on the diagonal), and each half touches the seam.
    const int row = (rowsFront.front() + rowsFront.back()) / 2;
    int fromSeamLeft = 0, fromSeamFront = 0;
    while (fromSeamLeft < kPx && lit(left, kPx - 1 - fromSeamLeft, row)) ++fromSeamLeft;
    while (fromSeamFront < kPx && lit(front, fromSeamFront, row)) ++fromSeamFront;
    EXPECT_GT(fromSeamLeft, 3);
    EXPECT_GT(fromSeamFront, 3);
    EXPECT_LE(std::abs(fromSeamLeft - fromSeamFront), 2);
    // It shows on those two walls only.
    std::size_t onRight = 0;
    for (int y = 0; y < kPx; ++y)
        for (int x = 0; x < kPx; ++x) onRight += lit(right, x, y);
    EXPECT_EQ(onRight, 0u);
}

TEST(Walls, TwoCoplanarWallsEqualOneWideWall) {
    const char* split = R"({"walls": [
        {"name": "a", "lower_left": [-1, -1, -1], "lower_right": [0, -1, -1], "upper_left": [-1, 1, -1], "pixels": [80, 160]},
        {"name": "b", "lower_left": [0, -1, -1],  "lower_right": [1, -1, -1], "upper_left": [0, 1, -1],  "pixels": [80, 160]},
        {"name": "wide", "lower_left": [-1, -1, -1], "lower_right": [1, -1, -1], "upper_left": [-1, 1, -1], "pixels": [160, 160]}],
      "head": [0.2, 0.1, 0.3], "room_to_world": {"scale": 0.5, "offset": [0.5, 0.5, 0.5]}})";
    const DisplayConfig c = parseDisplayConfig(split, "split.json");
    // glyphs across the middle and elsewhere
    const Scene s = glyphsAt({c.toWorld({0.0f, 0.0f, -0.6f}), c.toWorld({-0.4f, 0.3f, -0.7f}), c.toWorld({0.35f, -0.3f, -0.5f})}, 0.05f);
    const RgbaImage a = renderWall(s, wallCamera(c, c.walls[0]), 80, 160);
    const RgbaImage b = renderWall(s, wallCamera(c, c.walls[1]), 80, 160);
    const RgbaImage wide = renderWall(s, wallCamera(c, c.walls[2]), 160, 160);
    std::size_t off = 0, litPixels = 0;
    for (int y = 0; y < 160; ++y)
        for (int x = 0; x < 160; ++x) {
            const std::uint8_t* p = wide.at(x, y);
            const std::uint8_t* q = x < 80 ? a.at(x, y) : b.at(x - 80, y);
            litPixels += lit(wide, x, y);
            for (int ch = 0; ch < 3; ++ch)
                if (std::abs(p[ch] - q[ch]) > 2) {
                    ++off;
                    break;
                }
        }
    EXPECT_GT(litPixels, 500u);
    EXPECT_LE(off, 160u * 160u / 500) << "more than 0.2% of the pixels differ by more than 2 levels";
}

// Stereo per wall: each eye through the wall's own frustum, the wall the focal plane. A point behind the
// wall has uncrossed parallax (the right eye's image to the right), one in front crossed, one on the
// wall none; the size is the separation times (1 - D/d) on the wall (D the wall's distance, d the point's).
TEST(Walls, StereoPairsHaveTheParallaxOfTheEyeSeparation) {
    std::string text = kCave;
    text.insert(text.rfind('}'), R"(, "stereo": {"mode": "side-by-side", "eye_separation": 0.2, "right": [2, 0, 0]})");
    const DisplayConfig c = parseDisplayConfig(text, "cave.json");
    ASSERT_EQ(c.stereo.mode, StereoMode::SideBySide);
    EXPECT_EQ(c.stereo.right, glm::vec3(1, 0, 0));
    const Wall& front = c.walls[1];  // z = -1, 2 x 2 room units on 160 pixels: 80 pixels a unit
    const glm::vec3 head = c.head;
    const Camera left = wallCamera(c, front, wallEye(c, head, -1)), right = wallCamera(c, front, wallEye(c, head, +1));
    for (float d : {0.5f, 1.0f, 2.0f, 4.0f}) {
        const glm::vec3 p = c.toWorld(glm::vec3(0.1f, 0.2f, -d));
        const float parallax = right.project(p, kPx, kPx).x - left.project(p, kPx, kPx).x;
        EXPECT_NEAR(parallax, 0.2f * (1.0f - 1.0f / d) * 80.0f, 0.01f) << "depth " << d;
        EXPECT_NEAR(right.project(p, kPx, kPx).y, left.project(p, kPx, kPx).y, 1e-3f) << "no vertical parallax";
    }
    // Drawn: a glyph 2 units away (behind the wall) moves right by 8 pixels from the left eye to the right.
    const Scene s = glyphsAt({c.toWorld(glm::vec3(0.0f, 0.0f, -2.0f))}, 0.08f);
    auto centreX = [](const RgbaImage& img) {
        double sum = 0, n = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x)
                if (lit(img, x, y)) sum += x, n += 1;
        return n > 0 ? sum / n : -1.0;
    };
    const double l = centreX(renderWall(s, left, kPx, kPx)), r = centreX(renderWall(s, right, kPx, kPx));
    ASSERT_GT(l, 0.0);
    EXPECT_NEAR(r - l, 8.0, 1.0);
}

TEST(Walls, BadConfigurationsNameTheField) {
    auto fails = [](const std::string& text, const char* says) {
        try {
            parseDisplayConfig(text, "bad.json");
            ADD_FAILURE() << text;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
    };
    const std::string wall = R"("lower_left": [-1, -1, -1], "lower_right": [1, -1, -1], "upper_left": [-1, 1, -1])";
    fails("{", "bad.json:1: column 2: not valid JSON");
    fails("[]", "expected an object");
    fails(R"({"walls": []})", "walls: expected a list of at least one wall");
    fails(R"({"walls": [{)" + wall + "}]}", "missing \"pixels\"");
    fails(R"({"walls": [{)" + wall + R"(, "pixels": [100, 50]}]})", "not square");
    fails(R"({"walls": [{)" + wall + R"(, "pixels": [0, 50]}]})", "pixels: expected [width, height]");
    fails(R"({"walls": [{"lower_left": [-1, -1, -1], "lower_right": [1, -1, -1], "upper_left": [-0.5, 1, -1], "pixels": [10, 10]}]})", "not a rectangle");
    fails(R"({"walls": [{"lower_left": [1, -1, -1], "lower_right": [-1, -1, -1], "upper_left": [1, 1, -1], "pixels": [10, 10]}]})", "behind the wall");
    fails(R"({"walls": [{"lower_left": [-1, -1, -1], "lower_right": [1e400, -1, -1], "upper_left": [-1, 1, -1], "pixels": [10, 10]}]})", "");
    fails(R"({"walls": [{"lower_left": [-1, -1, -1], "lower_right": [1, -1, -1], "upper_left": [-1, 1, -1], "pixels": [10, 10], "nmae": "x"}]})",
          "unknown key");
    fails(R"({"walls": [{"name": "a/b", )" + wall + R"(, "pixels": [10, 10]}]})", "letters, digits");
    fails(R"({"walls": [{"name": "a", )" + wall + R"(, "pixels": [10, 10]}, {"name": "a", )" + wall + R"(, "pixels": [10, 10]}]})",
          "names another wall");
    fails(R"({"walls": [{)" + wall + R"(, "pixels": [10, 10]}], "head": [0, "x", 0]})", "head: expected [x, y, z]");
    fails(R"({"walls": [{)" + wall + R"(, "pixels": [10, 10]}], "room_to_world": {"scale": -1}})", "room_to_world.scale");
    fails(R"({"walls": [{)" + wall + R"(, "pixels": [10, 10]}], "stereo": {"mode": "quad"}})", "stereo.mode");
    fails(R"({"walls": [{)" + wall + R"(, "pixels": [10, 10]}], "stereo": {"mode": "anaglyph", "eye_separation": 0}})", "stereo.eye_separation");
    fails(R"({"walls": [{)" + wall + R"(, "pixels": [10, 10]}], "stereo": {"mode": "anaglyph", "right": [0, 0, 0]}})", "stereo.right");
    fails(R"({"walls": [{)" + wall + R"(, "pixels": [10, 10]}], "stereo": {"mode": "anaglyph", "eyes": 2}})", "unknown key");
    // an eye behind a wall although the head is in front of it (the left eye passes the side wall x = 0.1)
    fails(R"({"walls": [{"name": "side", "lower_left": [0.1, -1, 1], "lower_right": [0.1, -1, -1], "upper_left": [0.1, 1, 1], "pixels": [10, 10]}],
             "head": [0.15, 0, 0], "stereo": {"mode": "anaglyph", "eye_separation": 0.2, "right": [1, 0, 0]}})",
          "an eye of the head is on or behind wall side");
}

// Syntax errors and repeated keys say the line and column, as every JSON file the tool reads does
// (they printed the parser library's own text, "[json.exception.parse_error.101] ...", and a key given
// twice silently took the second value).
TEST(Walls, JsonErrorsNameTheLineAndColumn) {
    auto message = [](const std::string& text) {
        try {
            parseDisplayConfig(text, "cave.json");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string wall = R"("lower_left": [-1, -1, -1], "lower_right": [1, -1, -1], "upper_left": [-1, 1, -1], "pixels": [10, 10])";
    EXPECT_EQ(message("{\"walls\": [\n  {" + wall + "},\n  {" + wall + " x}]}").substr(0, 53),
              "cave.json:3: column 106: not valid JSON: syntax error");
    const std::string twice = message("{\"walls\": [{" + wall + "}],\n \"head\": [0, 0, 0],\n \"head\": [1, 1, 1]}");
    EXPECT_EQ(twice, "cave.json:3: column 2: key \"head\" appears twice in its object");
    EXPECT_EQ(message("{\"walls\": [{\"name\": \"a\", \"name\": \"b\", " + wall + "}]}").substr(0, 22), "cave.json:1: column 26");
    EXPECT_NE(message("{\"walls\": [{" + wall + "}], \"head\": [0, 0, 1e400]}").find("cave.json:1: column "), std::string::npos);
    EXPECT_EQ(message(std::string(100, '[')).substr(0, 20), "cave.json:1: column ");
    for (const std::string& m : {message("{"), message("{\"walls\": 1e999}")})
        EXPECT_EQ(m.find("json.exception"), std::string::npos) << m;
}

}  // namespace
}  // namespace vol
