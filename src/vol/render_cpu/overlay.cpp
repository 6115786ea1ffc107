#include "vol/render_cpu/overlay.h"

#include <algorithm>
#include <cmath>

#include "vol/scene/overlay.h"

namespace vol {

void drawGridAndAxes(std::vector<glm::vec4>& pixels, int width, int height, const Camera& camera) {
    std::vector<LineSegment> lines = gridAndAxes();
    const std::vector<LineSegment> labels = axisLabels(camera, width, height);
    lines.insert(lines.end(), labels.begin(), labels.end());
    for (const LineSegment& l : lines) {
        const glm::vec3 a = camera.project(l.a, width, height), b = camera.project(l.b, width, height);
        const float len = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
        const int steps = std::max(1, static_cast<int>(std::ceil(len)));
        for (int i = 0; i <= steps; ++i) {  // DDA, one sample per pixel step
            const float t = static_cast<float>(i) / steps;
            const int x = static_cast<int>(std::floor(a.x + (b.x - a.x) * t));
            const int y = static_cast<int>(std::floor(a.y + (b.y - a.y) * t));
            if (x < 0 || y < 0 || x >= width || y >= height) continue;
            glm::vec4& d = pixels[static_cast<std::size_t>(y) * width + x];
            const glm::vec4 src(l.intensity * l.alpha, l.intensity * l.alpha, l.intensity * l.alpha, l.alpha);
            d = src + d * (1.0f - l.alpha);
        }
    }
}

}  // namespace vol
