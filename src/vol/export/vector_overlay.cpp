#include "vol/export/vector_overlay.h"

#include <cmath>
#include <utility>

namespace vol {

VectorOverlay takeOverlay(FrameList& frame) {
    VectorOverlay o;
    o.width = frame.width;
    o.height = frame.height;
    const Projector projector = frame.camera.projector(frame.width, frame.height);
    for (const LineSegment& l : frame.lines) {
        const glm::vec3 a = projector.project(l.a), b = projector.project(l.b);
        // the renderers' test (render_cpu/cpu_overlay.cpp): behind a perspective eye, or not finite
        if (!(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)) < 1e6f)) continue;
        (l.over ? o.over : o.under).push_back({{a.x, a.y}, {b.x, b.y}, l.premultiplied()});
    }
    frame.lines.clear();
    o.sprites = std::move(frame.sprites);
    frame.sprites.clear();
    return o;
}

}  // namespace vol
