#pragma once
// The camera of the 3D scatter plot. World space: the data's unit cube [0,1]^3, y up.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace vol {

enum class Projection : unsigned char { Orthographic, Perspective };

struct Ray {
    glm::vec3 origin{0};
    glm::vec3 direction{0, 0, -1};  // unit
};

/// A camera's frame and scale for one image size, computed once: project() as Camera::project gives,
/// without the trigonometry for every point (the renderers project many).
struct Projector {
    glm::vec3 eye{0}, forward{0}, right{0}, up{0};
    bool orthographic = true;
    float scale = 1.0f;  // orthographic: halfHeight(); perspective: perspectiveScale()
    float screenShift = 0.0f, screenShiftY = 0.0f;
    int width = 0, height = 0;

    /// Image position (px, py) and depth along forward of a world point.
    glm::vec3 project(const glm::vec3& world) const {
        const glm::vec3 rel = world - eye;
        const float depth = glm::dot(rel, forward);
        float x = glm::dot(rel, right), y = glm::dot(rel, up);
        const float t = orthographic ? scale : depth * scale;
        x /= t, y /= t;
        const float h = 0.5f * static_cast<float>(height);
        return {0.5f * static_cast<float>(width) + (x + screenShift) * h, h - (y + screenShiftY) * h, depth};
    }
};

struct Camera {
    Projection projection = Projection::Orthographic;  // the seed's default (seed 7)
    float azimuth = 35.0f;    // degrees about the world y axis, 0 = looking along -z
    float elevation = 25.0f;  // degrees above the xz plane
    float zoom = 1.0f;        // magnification; 1 fits the unit cube
    float fovY = 40.0f;       // perspective: vertical field of view, degrees
    float distance = 3.0f;    // eye distance from the target
    glm::vec3 target{0.5f};   // the point looked at
    // One eye of a stereo pair (scene/camera/stereo.h): the eye sits eyeOffset world units along right() from
    // where eye() would be, and the image is shifted right by screenShift (in half image heights), so that
    // both eyes' frusta meet at the focal plane: off-axis (asymmetric) frusta, not toe-in. 0, 0: one view.
    float eyeOffset = 0.0f;
    float screenShift = 0.0f;
    // The image shifted up by screenShiftY half image heights: with screenShift, any off-axis frustum
    // whose image plane is perpendicular to forward() (a wall of a CAVE seen from the head, scene/camera/walls.h).
    float screenShiftY = 0.0f;
    // The image turned about forward() by this many degrees (right() towards up()): the up of a display
    // wall that is neither vertical nor level with the room's x axis (a tilted wall; scene/camera/walls.h).
    float roll = 0.0f;

    glm::vec3 forward() const;  // unit, from the eye towards the target
    glm::vec3 right() const;
    glm::vec3 up() const;
    glm::vec3 eye() const;
    /// Orthographic: half the view's height in world units.
    float halfHeight() const;
    /// Perspective: tan(fovY / 2) / zoom, half the view's height per unit of depth. The one place the
    /// perspective factor is computed.
    float perspectiveScale() const;
    /// Half the view's height in world units at this depth along forward() (orthographic: any depth).
    float halfViewAt(float depth) const;
    /// Pixels per world unit at this depth for an image `height` pixels high.
    float pixelsPerUnit(float depth, int height) const { return 0.5f * static_cast<float>(height) / halfViewAt(depth); }

    /// The ray through image point (px, py) (pixels, origin top left, pixel centres at +0.5).
    Ray ray(float px, float py, int width, int height) const;
    /// Image position (px, py) and depth along forward() of a world point (projector(width, height)).
    glm::vec3 project(const glm::vec3& world, int width, int height) const { return projector(width, height).project(world); }
    /// The frame and scale project() uses, for projecting many points.
    Projector projector(int width, int height) const;
};

}  // namespace vol
