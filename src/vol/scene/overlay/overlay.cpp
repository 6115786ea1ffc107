#include "vol/scene/overlay/overlay.h"

namespace vol {

std::vector<LineSegment> gridAndAxes() {
    std::vector<LineSegment> s;
    constexpr int kDiv = 5;
    constexpr float kGrid = 0.35f, kAlpha = 0.6f;
    for (int i = 0; i <= kDiv; ++i) {
        const float t = static_cast<float>(i) / kDiv;
        // xy plane (z = 0)
        s.push_back({{t, 0, 0}, {t, 1, 0}, kGrid, kAlpha});
        s.push_back({{0, t, 0}, {1, t, 0}, kGrid, kAlpha});
        // xz plane (y = 0)
        s.push_back({{t, 0, 0}, {t, 0, 1}, kGrid, kAlpha});
        s.push_back({{0, 0, t}, {1, 0, t}, kGrid, kAlpha});
        // yz plane (x = 0)
        s.push_back({{0, t, 0}, {0, t, 1}, kGrid, kAlpha});
        s.push_back({{0, 0, t}, {0, 1, t}, kGrid, kAlpha});
    }
    s.push_back({{0, 0, 0}, {1.12f, 0, 0}, 1.0f, 1.0f});
    s.push_back({{0, 0, 0}, {0, 1.12f, 0}, 1.0f, 1.0f});
    s.push_back({{0, 0, 0}, {0, 0, 1.12f}, 1.0f, 1.0f});
    return s;
}

std::vector<LineSegment> axisLabels(const Camera& camera, int width, int height, float pixels) {
    (void)width;
    // World size of one pixel at the target (orthographic: exact; perspective: at the target's depth).
    const float worldPerPixel = 1.0f / camera.pixelsPerUnit(camera.distance, height);
    const float h = pixels * worldPerPixel, w = 0.7f * h;
    const glm::vec3 r = camera.right() * w, u = camera.up() * h;
    std::vector<LineSegment> s;
    auto letter = [&](glm::vec3 at, char c) {
        // Strokes in a unit box: (0,0) bottom left, (1,1) top right.
        auto P = [&](float x, float y) { return at + r * x + u * y; };
        auto add = [&](float x0, float y0, float x1, float y1) { s.push_back({P(x0, y0), P(x1, y1), 1.0f, 1.0f}); };
        if (c == 'X') add(0, 0, 1, 1), add(0, 1, 1, 0);
        if (c == 'Y') add(0, 1, 0.5f, 0.5f), add(1, 1, 0.5f, 0.5f), add(0.5f, 0.5f, 0.5f, 0);
        if (c == 'Z') add(0, 1, 1, 1), add(1, 1, 0, 0), add(0, 0, 1, 0);
    };
    letter({1.16f, 0, 0}, 'X');
    letter({0, 1.16f, 0}, 'Y');
    letter({0, 0, 1.16f}, 'Z');
    return s;
}

}  // namespace vol
