#include "vol/scene/camera/camera.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace vol {

namespace {
constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;
}

glm::vec3 Camera::forward() const {
    const float az = azimuth * kDeg, el = elevation * kDeg;
    // The eye sits at azimuth az from +z towards +x, raised by el; forward points back at the target.
    return -glm::vec3(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
}

glm::vec3 Camera::right() const {
    const float az = azimuth * kDeg;
    const glm::vec3 level(std::cos(az), 0.0f, -std::sin(az));  // horizontal: no roll
    if (roll == 0.0f) return level;
    const glm::vec3 up = glm::cross(level, forward());
    return std::cos(roll * kDeg) * level + std::sin(roll * kDeg) * up;
}

glm::vec3 Camera::up() const { return glm::cross(right(), forward()); }

glm::vec3 Camera::eye() const { return target - forward() * distance + right() * eyeOffset; }

float Camera::halfHeight() const { return 0.95f / zoom; }

float Camera::perspectiveScale() const { return std::tan(0.5f * fovY * kDeg) / zoom; }

float Camera::halfViewAt(float depth) const {
    return projection == Projection::Orthographic ? halfHeight() : depth * perspectiveScale();
}

Ray Camera::ray(float px, float py, int width, int height) const {
    const float sx = (px - 0.5f * width) / (0.5f * height) - screenShift;  // [-aspect, aspect] without the shift
    const float sy = (0.5f * height - py) / (0.5f * height) - screenShiftY;  // [-1, 1], up, without the shift
    if (projection == Projection::Orthographic) {
        const float h = halfHeight();
        return {eye() + right() * (sx * h) + up() * (sy * h), forward()};
    }
    const float t = perspectiveScale();
    return {eye(), glm::normalize(forward() + right() * (sx * t) + up() * (sy * t))};
}

Projector Camera::projector(int width, int height) const {
    Projector p;
    p.eye = eye(), p.forward = forward(), p.right = right(), p.up = up();
    p.orthographic = projection == Projection::Orthographic;
    p.scale = p.orthographic ? halfHeight() : perspectiveScale();
    p.screenShift = screenShift, p.screenShiftY = screenShiftY;
    p.width = width, p.height = height;
    return p;
}

}  // namespace vol
