// The CPU backend's volume items: a glyph sliced from its template volume at draw time, ray by ray
// (each pixel samples the volume on every plane, front to back: the same sum as back to front), and
// the interleaved ones (one item per plane, glyphs that intersect) drawn together where they follow one
// another in a band's order.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "vol/render_cpu/detail/cpu_draw.h"
#include "vol/render_cpu/detail/volume_march.h"
#include "vol/slicing/slice_plane.h"

namespace vol::cpu {

SliceBox volumeSliceBox(const FrameContext& c, const FrameItem& item, const SlicedGlyph& g) {
    SliceBox b;
    if (item.slice >= g.planes.size()) return b;
    const VolumeDraw& vd = c.frame->volumes[item.resource];
    const SlicePolygon p = cutCube(vd.direction, g.planes[item.slice]);
    if (p.count < 3) return b;
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (int k = 0; k < p.count; ++k) {
        const glm::vec3 s = c.projector.project(g.placement.toWorld(p.vertices[static_cast<std::size_t>(k)]));
        x0 = std::min(x0, s.x), y0 = std::min(y0, s.y), x1 = std::max(x1, s.x), y1 = std::max(y1, s.y);
    }
    if (!(x0 <= x1 && y0 <= y1)) return b;  // NaN
    // A pixel is drawn where its centre (x + 0.5) lies in the polygon: one pixel of margin either way.
    auto clampTo = [](float v, int lo, int hi) { return static_cast<int>(std::clamp(v, static_cast<float>(lo), static_cast<float>(hi))); };
    b.x0 = clampTo(std::floor(x0) - 1.0f, g.x0, g.x1), b.x1 = clampTo(std::ceil(x1) + 1.0f, g.x0, g.x1);
    b.y0 = clampTo(std::floor(y0) - 1.0f, g.y0, g.y1), b.y1 = clampTo(std::ceil(y1) + 1.0f, g.y0, g.y1);
    return b;
}


void drawVolume(const FrameContext& c, const FrameItem& item, const SlicedGlyph& g, const Band& band, const SliceBox* box) {
    int x0 = std::max(0, g.x0), x1 = std::min(band.width - 1, g.x1);
    int y0 = std::max(band.rowBegin, g.y0), y1 = std::min(band.rowEnd - 1, g.y1);
    if (box) x0 = std::max(x0, box->x0), x1 = std::min(x1, box->x1), y0 = std::max(y0, box->y0), y1 = std::min(y1, box->y1);
    if (x0 > x1 || y0 > y1 || g.planes.empty()) return;
    const VolumeMarch march(c, c.frame->volumes[item.resource], g);
    const int planes = march.planes;
    const bool onePlane = item.slice != FrameItem::kWhole && march.k == 1;  // an interleaved item, one sample
    // An interleaved item draws one plane; a whole one walks from the first plane at or beyond the
    // ray's entry (found by bisection) until the pixel is opaque.
    const int last = item.slice == FrameItem::kWhole ? 0 : std::min<int>(item.slice, planes - 1);
    VolumeMarch::Ray ray;
    for (int y = y0; y <= y1; ++y) {
        glm::vec4* row = band.row(y);
        for (int x = x0; x <= x1; ++x) {
            if (x == x0 || x % kTile == 0) {  // a tile opaque in every row of the band: stepped over
                const int tile = x / kTile;
                if (band.opaque[tile] >= band.tilePixels(tile)) {
                    x = (tile + 1) * kTile - 1;
                    continue;
                }
            }
            glm::vec4& dst = row[x];
            if (dst.a >= kOpaque) continue;
            // One plane with one sample: its sample lies in the volume or not, which the sample's own
            // test says; otherwise the ray is narrowed to the cube.
            if (!march.setUp(ray, x, y, !onePlane)) continue;
            const int first = item.slice == FrameItem::kWhole ? march.firstPlane(ray) : last;
            for (int i = first; i >= last;) {
                i = march.step(ray, i, last, last, band, x, dst);
                if (dst.a >= kOpaque) break;
            }
        }
    }
}

}  // namespace vol::cpu
