#include "vol/scene/picking.h"

#include "vol/scene/overlay/plot_overlay.h"

#include "vol/slicing/shading/ray_cube.h"
#include "vol/slicing/slice_plane.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace vol {

namespace {

// The ray against one glyph: its nearest visible voxel before `limit`, or nullopt.
std::optional<PickHit> marchGlyph(const Scene& scene, GlyphResources& resources, std::size_t gi, const Placement& pl, const Ray& ray,
                                  float limit) {
    const GlyphInstance& g = scene.glyphs[gi];
    if (!(g.opacity > 0.0f)) return std::nullopt;  // not drawn
    // The ray in the glyph frame; its parameter t stays the world distance.
    const glm::vec3 o = pl.toGlyph(ray.origin), r = pl.directionToGlyph(ray.direction);
    float t0 = 0.0f, t1 = 1e30f;
    if (!clipRayToCube(o, r, t0, t1) || t0 >= limit) return std::nullopt;
    const GlyphTemplate& vol = *resources.templateOf(*scene.type, g).glyph;
    const Palette pal = scene.type->palette(g.values, scene.prefs.colours);
    const float step = 0.5f * (2.0f / static_cast<float>(vol.dim())) / glm::length(r);  // half a voxel
    for (float t = t0 + 0.5f * step; t < t1; t += step) {
        const glm::vec3 p = o + r * t;
        const std::uint8_t m = vol.sampleNearest(p.x, p.y, p.z);
        if (m == 0 || pal[m].a <= 0.0f) continue;
        if (t >= limit) return std::nullopt;
        return PickHit{gi, g.record, m, t, ray.origin + ray.direction * t};
    }
    return std::nullopt;
}

struct ScreenBox {
    float x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    bool contains(float x, float y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
    bool overlaps(const ScreenBox& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
};

// The image rectangle a placed glyph's cube covers; empty when any corner is behind the eye.
ScreenBox screenBox(const Placement& pl, const Camera& camera, int width, int height) {
    ScreenBox b{1e30f, 1e30f, -1e30f, -1e30f};
    for (int k = 0; k < 8; ++k) {
        const glm::vec3 g((k & 1) ? 1.0f : -1.0f, (k & 2) ? 1.0f : -1.0f, (k & 4) ? 1.0f : -1.0f);
        const glm::vec3 p = camera.project(pl.toWorld(g), width, height);
        if (camera.projection == Projection::Perspective && p.z <= 0.0f) return {};
        b.x0 = std::min(b.x0, p.x), b.y0 = std::min(b.y0, p.y), b.x1 = std::max(b.x1, p.x), b.y1 = std::max(b.y1, p.y);
    }
    return b;
}

}  // namespace

std::optional<PickHit> pick(const Scene& scene, const Camera& camera, GlyphResources& resources, float px, float py,
                            int width, int height) {
    if (!scene.type) return std::nullopt;
    if (px >= static_cast<float>(glyphAreaRight(scene, width, height))) return std::nullopt;  // the legend's column: no glyph drawn there
    const Ray ray = camera.ray(px, py, width, height);
    std::optional<PickHit> best;
    for (std::size_t gi = 0; gi < scene.glyphs.size(); ++gi) {
        const Placement pl = placeGlyph(scene.glyphs[gi], scene.prefs);
        if (auto hit = marchGlyph(scene, resources, gi, pl, ray, best ? best->distance : 1e30f)) best = hit;
    }
    return best;
}

GlyphLocation locateGlyph(const Scene& scene, const Camera& camera, GlyphResources& resources, std::size_t glyph, int width,
                          int height) {
    GlyphLocation loc;
    if (!scene.type || glyph >= scene.glyphs.size()) return loc;
    const Placement target = placeGlyph(scene.glyphs[glyph], scene.prefs);
    const glm::vec3 centre = camera.project(target.centre, width, height);
    loc.depth = centre.z;
    if (camera.projection == Projection::Perspective && !(centre.z > 0.0f)) {
        loc.behind = true;
        return loc;
    }
    // far outside the image a pixel stays a number a caller can print
    loc.px = {std::clamp(std::floor(centre.x), -1e9f, 1e9f), std::clamp(std::floor(centre.y), -1e9f, 1e9f)};
    if (!std::isfinite(centre.x) || !std::isfinite(centre.y)) loc.px = {-1e9f, -1e9f};
    const ScreenBox box = screenBox(target, camera, width, height);
    // The pixels (their centres) the glyph's cube covers inside the image.
    const int x0 = std::max(0, static_cast<int>(std::ceil(box.x0 - 0.5f))), y0 = std::max(0, static_cast<int>(std::ceil(box.y0 - 0.5f)));
    const int x1 = std::min(glyphAreaRight(scene, width, height) - 1, static_cast<int>(std::floor(box.x1 - 0.5f))),
              y1 = std::min(height - 1, static_cast<int>(std::floor(box.y1 - 0.5f)));
    if (box.x1 < box.x0 || x1 < x0 || y1 < y0) return loc;  // off-screen
    loc.onScreen = true;
    // At most 128 x 128 pixels are tried, nearest the projected centre first.
    constexpr int kSide = 128;
    const int stride = std::max(1, (std::max(x1 - x0, y1 - y0) + kSide) / kSide);
    std::vector<std::pair<int, int>> pixels;
    for (int y = y0; y <= y1; y += stride)
        for (int x = x0; x <= x1; x += stride) pixels.emplace_back(x, y);
    auto far = [&](const std::pair<int, int>& p) {
        const float dx = static_cast<float>(p.first) + 0.5f - centre.x, dy = static_cast<float>(p.second) + 0.5f - centre.y;
        return dx * dx + dy * dy;
    };
    std::stable_sort(pixels.begin(), pixels.end(), [&](const auto& a, const auto& b) { return far(a) < far(b); });
    // The glyphs whose cubes can cover any of those pixels.
    std::vector<std::pair<std::size_t, Placement>> others;
    std::vector<ScreenBox> otherBoxes;
    for (std::size_t gi = 0; gi < scene.glyphs.size(); ++gi) {
        if (gi == glyph) continue;
        const Placement pl = placeGlyph(scene.glyphs[gi], scene.prefs);
        const ScreenBox b = screenBox(pl, camera, width, height);
        // a box behind the eye is empty: such glyphs are tested everywhere
        if (b.x1 >= b.x0 && !b.overlaps(box)) continue;
        others.emplace_back(gi, pl);
        otherBoxes.push_back(b.x1 >= b.x0 ? b : ScreenBox{-1e30f, -1e30f, 1e30f, 1e30f});
    }
    const glm::vec3 eye = camera.eye(), forward = camera.forward();
    auto depthOf = [&](const PickHit& h) { return glm::dot(h.world - eye, forward); };
    std::optional<std::pair<int, int>> firstOwn;
    std::optional<PickHit> ownHit;
    for (const auto& [x, y] : pixels) {
        const float fx = static_cast<float>(x) + 0.5f, fy = static_cast<float>(y) + 0.5f;
        const Ray ray = camera.ray(fx, fy, width, height);
        const auto own = marchGlyph(scene, resources, glyph, target, ray, 1e30f);
        if (!own) continue;
        if (!firstOwn) firstOwn = {x, y}, ownHit = own;
        bool inFront = false;
        for (std::size_t k = 0; k < others.size() && !inFront; ++k)
            if (otherBoxes[k].contains(fx, fy) && marchGlyph(scene, resources, others[k].first, others[k].second, ray, own->distance))
                inFront = true;
        if (inFront) continue;
        // What pick() itself sees there (it settles ties between equal distances by glyph order).
        const auto seen = pick(scene, camera, resources, fx, fy, width, height);
        if (!seen || seen->glyph != glyph) continue;
        loc.px = {static_cast<float>(x), static_cast<float>(y)};
        loc.depth = depthOf(*seen);
        loc.visible = true;
        return loc;
    }
    if (firstOwn) {
        loc.px = {static_cast<float>(firstOwn->first), static_cast<float>(firstOwn->second)};
        loc.depth = depthOf(*ownHit);
        loc.covers = true;
    }
    const glm::vec2 at = loc.px + glm::vec2(0.5f);
    if (at.x >= 0 && at.y >= 0 && at.x < static_cast<float>(width) && at.y < static_cast<float>(height))
        loc.front = pick(scene, camera, resources, at.x, at.y, width, height);
    if (loc.front && loc.front->glyph == glyph) loc.front.reset();
    return loc;
}

std::vector<std::size_t> glyphsInPolygon(const Scene& scene, const Camera& camera, int width, int height,
                                         std::span<const glm::vec2> polygon) {
    std::vector<std::size_t> inside;
    if (polygon.size() < 3 || width <= 0 || height <= 0) return inside;
    glm::vec2 lo = polygon[0], hi = polygon[0];
    for (const glm::vec2& p : polygon) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const Projector proj = camera.projector(width, height);
    const bool perspective = camera.projection == Projection::Perspective;
    for (std::size_t g = 0; g < scene.glyphs.size(); ++g) {
        const glm::vec3 q = proj.project(placeGlyph(scene.glyphs[g], scene.prefs).centre);
        if ((perspective && q.z <= 0.0f) || !(q.x >= lo.x && q.x <= hi.x && q.y >= lo.y && q.y <= hi.y)) continue;
        // even-odd: a ray to the right crosses the edges an odd number of times
        bool in = false;
        for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
            const glm::vec2 a = polygon[i], b = polygon[j];
            if ((a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
        }
        if (in) inside.push_back(g);
    }
    return inside;
}

}  // namespace vol
