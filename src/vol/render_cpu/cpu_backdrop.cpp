// The CPU backend's rim (scene/overlay/backdrop.h): the glyphs of a frame drawn into a layer of their own,
// then each pixel's rim found from its neighbours' coverage (shading::rimCoverage) and the glyphs, over
// their rim, composited over the lines drawn under them.
#include <algorithm>

#include "vol/render_cpu/detail/cpu_draw.h"
#include "vol/slicing/shading/shading.h"

namespace vol::cpu {

void composeRim(const FrameContext& c, const std::vector<glm::vec4>& glyphs, int rowBegin, int rowEnd) {
    const FrameList& frame = *c.frame;
    const int w = frame.width, h = frame.height;
    const glm::vec3 rim = frame.backdrop.rimColour;
    auto alphaAt = [&](int x, int y) { return glyphs[static_cast<std::size_t>(y) * w + x].a; };
    for (int y = rowBegin; y < rowEnd; ++y) {
        const int y0 = std::max(0, y - 1), y1 = std::min(h - 1, y + 1);
        glm::vec4* dst = &c.target->pixels[static_cast<std::size_t>(y) * w];
        const glm::vec4* src = &glyphs[static_cast<std::size_t>(y) * w];
        for (int x = 0; x < w; ++x) {
            float around = 0.0f;
            for (int ny = y0; ny <= y1; ++ny)
                for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx)
                    if (nx != x || ny != y) around = std::max(around, alphaAt(nx, ny));
            const glm::vec4 g = src[x];
            const float r = shading::rimCoverage(g.a, around);
            // the glyphs over their rim over what the target holds (the lines under the glyphs)
            const glm::vec4 under = glm::vec4(rim * r, r) + dst[x] * (1.0f - r);
            dst[x] = g + under * (1.0f - g.a);
        }
    }
}

}  // namespace vol::cpu
