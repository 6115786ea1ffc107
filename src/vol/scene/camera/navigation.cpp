#include "vol/scene/camera/navigation.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <numbers>

namespace vol {

namespace {
constexpr float kDeg = 180.0f / std::numbers::pi_v<float>;
}

bool Navigation::identity() const { return rotation == glm::mat3(1.0f) && scale == 1.0f && from == to; }

glm::mat3 cameraFrame(const Camera& c) { return glm::mat3(c.right(), c.up(), -c.forward()); }

Navigation navigationBetween(const Camera& home, const Camera& now) {
    Navigation n;
    if (home.azimuth != now.azimuth || home.elevation != now.elevation || home.roll != now.roll)
        n.rotation = cameraFrame(home) * glm::transpose(cameraFrame(now));
    n.scale = now.zoom / home.zoom;
    n.from = now.target;
    n.to = home.target;
    return n;
}

void setCameraAxes(Camera& c, const glm::vec3& forward, const glm::vec3& right) {
    const float horizontal = std::hypot(forward.x, forward.z);
    c.elevation = std::asin(std::clamp(-forward.y, -1.0f, 1.0f)) * kDeg;
    c.azimuth = horizontal > 1e-6f ? std::atan2(-forward.x, -forward.z) * kDeg : 0.0f;
    c.roll = 0.0f;
    const glm::vec3 level = c.right(), up = glm::cross(level, c.forward());
    c.roll = std::atan2(glm::dot(right, up), glm::dot(right, level)) * kDeg;
    if (std::abs(c.roll) < 1e-4f) c.roll = 0.0f;  // level: the cheaper right() of no roll
}

Camera navigatedCamera(const Camera& camera, const Navigation& n) {
    if (n.identity()) return camera;
    // The inverse navigation, applied to the camera: eye, axes, distance (a scaled world is a nearer eye).
    const glm::mat3 back = glm::transpose(n.rotation);
    auto inverse = [&](const glm::vec3& p) { return n.from + back * (p - n.to) / n.scale; };
    Camera c = camera;
    const glm::vec3 eye = inverse(camera.eye());
    setCameraAxes(c, glm::normalize(back * camera.forward()), glm::normalize(back * camera.right()));
    c.distance = camera.distance / n.scale;
    c.eyeOffset = camera.eyeOffset / n.scale;
    if (c.projection == Projection::Orthographic) c.zoom = camera.zoom * n.scale;  // perspective: the angles alone
    c.target = eye - c.right() * c.eyeOffset + c.forward() * c.distance;  // Camera::eye() = eye
    return c;
}

}  // namespace vol
