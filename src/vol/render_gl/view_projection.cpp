// The camera as OpenGL's clip-space matrix: the same projection as Camera::project (orthographic or
// perspective, a stereo eye's or a wall's shifted frustum), so that GL and the CPU backend put every
// point on the same pixel.
#include <glm/geometric.hpp>

#include "vol/render_gl/gl_renderer.h"

namespace vol::gl {

glm::mat4 viewProjection(const Camera& camera, int width, int height) {
    const glm::vec3 eye = camera.eye(), right = camera.right(), up = camera.up(), fwd = camera.forward();
    const float aspect = static_cast<float>(height) / static_cast<float>(width);  // Camera::project scales x by height
    glm::vec4 rx, ry, rz(0.0f), rw;
    if (camera.projection == Projection::Orthographic) {
        const float h = camera.halfHeight();
        rx = glm::vec4(right * (aspect / h), -glm::dot(eye, right) * aspect / h);
        ry = glm::vec4(up / h, -glm::dot(eye, up) / h);
        rw = glm::vec4(0, 0, 0, 1);
    } else {
        const float t = camera.perspectiveScale();
        rx = glm::vec4(right * (aspect / t), -glm::dot(eye, right) * aspect / t);
        ry = glm::vec4(up / t, -glm::dot(eye, up) / t);
        rw = glm::vec4(fwd, -glm::dot(eye, fwd));
    }
    rx += rw * (camera.screenShift * aspect);  // a stereo eye's shifted frustum (Camera::project adds it to x)
    ry += rw * camera.screenShiftY;            // a wall's frustum (scene/camera/walls.h)
    glm::mat4 m;  // glm is column-major: m[column][row]
    for (int c = 0; c < 4; ++c) m[c] = glm::vec4(rx[c], ry[c], rz[c], rw[c]);
    return m;
}

}  // namespace vol::gl
