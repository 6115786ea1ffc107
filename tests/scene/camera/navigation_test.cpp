// Navigation in a CAVE (scene/camera/navigation.h): the viewer camera's turn, zoom and move as a world
// transform; a wall's camera moved by its inverse sees the data as the wall sees the transformed data.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "vol/scene/camera/navigation.h"
#include "vol/scene/camera/walls.h"

namespace vol {
namespace {

Camera viewerCamera(float azimuth, float elevation, float zoom, glm::vec3 target) {
    Camera c;
    c.azimuth = azimuth, c.elevation = elevation, c.zoom = zoom, c.target = target;
    return c;
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance, const char* what) {
    EXPECT_NEAR(a.x, b.x, tolerance) << what;
    EXPECT_NEAR(a.y, b.y, tolerance) << what;
    EXPECT_NEAR(a.z, b.z, tolerance) << what;
}

TEST(Navigation, TheHomeCameraIsNone) {
    const Camera home = viewerCamera(35, 25, 1.3f, glm::vec3(0.5f));
    const Navigation n = navigationBetween(home, home);
    EXPECT_TRUE(n.identity());
    Camera wall;
    wall.projection = Projection::Perspective, wall.azimuth = 90, wall.elevation = 0;
    const Camera same = navigatedCamera(wall, n);
    EXPECT_EQ(same.azimuth, wall.azimuth);
    EXPECT_EQ(same.target, wall.target);
}

TEST(Navigation, MapsWhatTheCameraSeesNowToWhereTheHomeCameraSawIt) {
    const Camera home = viewerCamera(35, 25, 1.0f, glm::vec3(0.5f));
    const Camera now = viewerCamera(80, -10, 2.0f, glm::vec3(0.3f, 0.6f, 0.5f));
    const Navigation n = navigationBetween(home, now);
    // the target now goes to the home target; a point along now's right goes along home's right, twice as far
    expectNear(n.apply(now.target), home.target, 1e-5f, "target");
    expectNear(n.apply(now.target + 0.1f * now.right()), home.target + 0.2f * home.right(), 1e-5f, "right");
    expectNear(n.apply(now.target + 0.1f * now.up()), home.target + 0.2f * home.up(), 1e-5f, "up");
    expectNear(n.apply(now.target - 0.1f * now.forward()), home.target - 0.2f * home.forward(), 1e-5f, "back");
}

TEST(Navigation, TheMovedWallCameraProjectsAsTheWallSeesTheNavigatedWorld) {
    DisplayConfig config = parseDisplayConfig(R"({"walls": [
        {"name": "front", "lower_left": [-1,-1,-1], "lower_right": [1,-1,-1], "upper_left": [-1,1,-1], "pixels": [64, 64]},
        {"name": "floor", "lower_left": [-1,-1,1], "lower_right": [1,-1,1], "upper_left": [-1,-1,-1], "pixels": [64, 64]},
        {"name": "tilted", "lower_left": [-1,-1,-1], "lower_right": [1,-1,-1], "upper_left": [-1,1,-1.5], "pixels": [64, 66]}],
        "head": [0.1, 0.2, 0.3], "room_to_world": {"scale": 0.6, "offset": [0.5, 0.5, 0.5]}})",
                                              "cave.json");
    const Camera home = viewerCamera(35, 25, 1.2f, glm::vec3(0.5f));
    for (const Camera& now : {viewerCamera(65, 25, 1.2f, glm::vec3(0.5f)), viewerCamera(-120, 70, 2.5f, glm::vec3(0.2f, 0.4f, 0.7f)),
                              viewerCamera(35, -89, 0.5f, glm::vec3(0.5f))}) {
        const Navigation n = navigationBetween(home, now);
        for (const Wall& w : config.walls) {
            const Camera wall = wallCamera(config, w);
            const Camera moved = navigatedCamera(wall, n);
            for (const glm::vec3 p : {glm::vec3(0.5f), glm::vec3(0.1f, 0.9f, 0.3f), glm::vec3(0.8f, 0.2f, 0.6f), glm::vec3(0.45f, 0.6f, 0.2f)}) {
                const glm::vec3 expected = wall.project(n.apply(p), w.width, w.height);
                const glm::vec3 actual = moved.project(p, w.width, w.height);
                EXPECT_NEAR(actual.x, expected.x, 2e-3f) << w.name;
                EXPECT_NEAR(actual.y, expected.y, 2e-3f) << w.name;
                EXPECT_NEAR(actual.z * n.scale, expected.z, 1e-4f) << w.name;  // depth in the data's units
            }
        }
    }
}

TEST(Navigation, CameraAxesGiveBackForwardAndRightAtEveryElevation) {
    for (float el : {-90.0f, -60.0f, 0.0f, 30.0f, 90.0f})
        for (float roll : {0.0f, 25.0f, -140.0f}) {
            Camera c = viewerCamera(50, el, 1, glm::vec3(0.5f));
            c.roll = roll;
            Camera d;
            setCameraAxes(d, c.forward(), c.right());
            expectNear(d.forward(), c.forward(), 1e-5f, "forward");
            expectNear(d.right(), c.right(), 1e-5f, "right");
        }
}

}  // namespace
}  // namespace vol
