#pragma once
// Scenes for the scene tests: 2sphere tables and single glyphs.
#include <algorithm>
#include <glm/vec3.hpp>
#include <vector>

#include "vol/data/normalize.h"
#include "vol/data/two_sphere.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/camera/camera.h"
#include "vol/scene/scene.h"

namespace vol::test {

/// One glyph at (x, y, z) with every feature at its type's default.
inline GlyphInstance defaultGlyph(const GlyphType& type, glm::vec3 at = glm::vec3(0.5f)) {
    GlyphInstance g;
    for (std::size_t f = 0; f < kFeatureCount; ++f) g.values[f] = type.defaultValue(static_cast<Feature>(f));
    g.values[index(Feature::X)] = at.x, g.values[index(Feature::Y)] = at.y, g.values[index(Feature::Z)] = at.z;
    return g;
}

inline Scene singleGlyphScene(const char* type, float glyphSize, glm::vec3 at = glm::vec3(0.5f)) {
    Scene s;
    s.type = findGlyphType(type);
    s.glyphs.push_back(defaultGlyph(*s.type, at));
    s.prefs.glyphSize = glyphSize;
    return s;
}

/// N 2sphere records with the type's default mapping (seed table H.1) and extra assignments.
inline Scene twoSphereScene(const char* type, std::size_t n, std::uint64_t seed = 1, std::vector<std::string> assignments = {}) {
    Scene s;
    s.type = findGlyphType(type);
    const Table t = generateTwoSphere({.records = n, .seed = seed});
    const NormalizedTable nt(t);
    s.glyphs = makeInstances(applyAssignments(defaultMapping(*s.type, t), t, assignments), nt);
    return s;
}

/// Screen boxes of glyphs, and the glyphs that overlap no other.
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

}  // namespace vol::test
