#include "vol/scene/picking.h"

#include "vol/slicing/slice_plane.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace vol {

std::optional<PickHit> pick(const Scene& scene, const Camera& camera, GlyphResources& resources, float px, float py,
                            int width, int height) {
    if (!scene.type) return std::nullopt;
    const Ray ray = camera.ray(px, py, width, height);
    std::optional<PickHit> best;
    for (std::size_t gi = 0; gi < scene.glyphs.size(); ++gi) {
        const GlyphInstance& g = scene.glyphs[gi];
        const Placement pl = placeGlyph(g, scene.prefs);
        // The ray in the glyph frame; its parameter t stays the world distance.
        const glm::vec3 o = pl.toGlyph(ray.origin), r = pl.directionToGlyph(ray.direction);
        float t0 = 0.0f, t1 = 1e30f;
        if (!clipRayToCube(o, r, t0, t1) || (best && t0 >= best->distance)) continue;
        const LabelVolume& vol = resources.templateOf(*scene.type, g).glyph->volume;
        const Palette pal = scene.type->palette(g.values, scene.prefs.colours);
        const float step = 0.5f * (2.0f / static_cast<float>(vol.dim())) / glm::length(r);  // half a voxel
        for (float t = t0 + 0.5f * step; t < t1; t += step) {
            const glm::vec3 p = o + r * t;
            const std::uint8_t m = vol.sampleNearest(p.x, p.y, p.z);
            if (m == 0 || pal[m].a <= 0.0f) continue;
            if (!best || t < best->distance) best = PickHit{gi, g.record, m, t, ray.origin + ray.direction * t};
            break;
        }
    }
    return best;
}

}  // namespace vol
