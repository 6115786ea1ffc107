#pragma once
// Helpers for render tests: scenes from 2sphere, screen boxes, isolated glyphs.
#include <glm/vec3.hpp>
#include <vector>

#include "vol/data/normalize.h"
#include "vol/data/two_sphere.h"
#include "vol/render_cpu/software_renderer.h"

namespace vol::test {

struct ScreenBox {
    float x0, y0, x1, y1;
};

inline ScreenBox screenBox(const Scene& scene, const Camera& cam, std::size_t g, int w, int h) {
    const Placement p = placeGlyph(scene.glyphs[g], scene.prefs);
    ScreenBox b{1e30f, 1e30f, -1e30f, -1e30f};
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 s = cam.project(p.toWorld(glm::vec3((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1)), w, h);
        b.x0 = std::min(b.x0, s.x), b.y0 = std::min(b.y0, s.y), b.x1 = std::max(b.x1, s.x), b.y1 = std::max(b.y1, s.y);
    }
    return b;
}

/// Glyphs whose screen box overlaps no other glyph's box and lies inside the image.
inline std::vector<std::size_t> isolatedGlyphs(const Scene& scene, const Camera& cam, int w, int h) {
    std::vector<ScreenBox> boxes;
    for (std::size_t g = 0; g < scene.glyphs.size(); ++g) boxes.push_back(screenBox(scene, cam, g, w, h));
    std::vector<std::size_t> out;
    for (std::size_t g = 0; g < boxes.size(); ++g) {
        const ScreenBox& a = boxes[g];
        bool alone = a.x0 >= 0 && a.y0 >= 0 && a.x1 < w && a.y1 < h;
        for (std::size_t o = 0; o < boxes.size() && alone; ++o) {
            const ScreenBox& b = boxes[o];
            alone = o == g || a.x1 < b.x0 || b.x1 < a.x0 || a.y1 < b.y0 || b.y1 < a.y0;
        }
        if (alone) out.push_back(g);
    }
    return out;
}

inline double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    const double n = static_cast<double>(a.size());
    double ma = 0, mb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

}  // namespace vol::test
