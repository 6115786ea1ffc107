// The CPU backend's volume items: a glyph sliced from its template volume at draw time, ray by ray
// (each pixel samples the volume on every plane, front to back: the same sum as back to front), and
// the interleaved ones (one item per plane, glyphs that intersect) drawn together where they follow one
// another in a band's order.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <vector>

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

namespace {

// A glyph of a run: its planes in the run (front = the front-most, plane index descending to back),
// the band position of each (positions[first + front - plane]; a plane of the range that is not in
// the band, which covers none of its pixels, takes the position of the one in front of it), and the
// pixels its planes cover.
struct RunGlyph {
    std::uint32_t sliced = 0, item = 0;
    int front = 0, back = 0;
    std::uint32_t first = 0;
    int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
    VolumeMarch march;
};
// A glyph met by the pixel's ray: where it is along its planes.
struct Active {
    VolumeMarch::Ray ray;
    std::uint32_t glyph = 0;
    int plane = 0;
};
// The merge's order: an active glyph's next position, most forward first.
struct Next {
    std::int64_t position = 0;
    std::uint32_t slot = 0;
};
struct RunWork {
    std::vector<RunGlyph> glyphs;
    std::vector<std::int32_t> localOf;  // per sliced glyph: its index in glyphs, -1 none
    std::vector<std::int64_t> positions;
    std::vector<std::uint32_t> tileStart, tileGlyphs;  // per tile of kTile columns: the glyphs whose pixels reach it
    std::vector<Active> active;
    std::vector<Next> order;
};

// The run's glyphs, their planes and positions; false where a glyph's planes do not come front to back
// in plane order (then the items are drawn one by one).
bool gatherRun(const FrameContext& c, const std::vector<SlicedGlyph>& glyphs, std::span<const RunEntry> run,
               const std::vector<SliceBox>& boxes, RunWork& w) {
    w.glyphs.clear();
    if (w.localOf.size() < glyphs.size()) w.localOf.assign(glyphs.size(), -1);
    bool ordered = true;
    for (const RunEntry& e : run) {
        const int plane = c.frame->items[e.item].slice;
        std::int32_t& local = w.localOf[e.sliced];
        if (local < 0) {
            local = static_cast<std::int32_t>(w.glyphs.size());
            RunGlyph rg;
            rg.sliced = e.sliced, rg.item = e.item, rg.front = rg.back = plane;
            w.glyphs.push_back(rg);
        } else {
            RunGlyph& rg = w.glyphs[static_cast<std::size_t>(local)];
            if (plane >= rg.back) ordered = false;
            rg.back = std::min(rg.back, plane);
        }
        RunGlyph& rg = w.glyphs[static_cast<std::size_t>(local)];
        const SliceBox& b = boxes[e.item];
        if (rg.x1 < rg.x0) rg.x0 = b.x0, rg.x1 = b.x1, rg.y0 = b.y0, rg.y1 = b.y1;
        else rg.x0 = std::min(rg.x0, b.x0), rg.x1 = std::max(rg.x1, b.x1), rg.y0 = std::min(rg.y0, b.y0), rg.y1 = std::max(rg.y1, b.y1);
    }
    for (const RunGlyph& rg : w.glyphs) w.localOf[rg.sliced] = -1;
    if (!ordered) return false;
    std::size_t total = 0;
    for (RunGlyph& rg : w.glyphs) {
        rg.first = static_cast<std::uint32_t>(total);
        total += static_cast<std::size_t>(rg.front - rg.back + 1);
        rg.march = VolumeMarch(c, c.frame->volumes[c.frame->items[rg.item].resource], glyphs[rg.sliced]);
        w.localOf[rg.sliced] = static_cast<std::int32_t>(&rg - w.glyphs.data());
    }
    w.positions.assign(total, -1);
    for (const RunEntry& e : run) {
        const RunGlyph& rg = w.glyphs[static_cast<std::size_t>(w.localOf[e.sliced])];
        w.positions[rg.first + static_cast<std::size_t>(rg.front - c.frame->items[e.item].slice)] = e.position;
    }
    for (const RunGlyph& rg : w.glyphs) {
        w.localOf[rg.sliced] = -1;
        for (std::size_t p = rg.first + 1; p < rg.first + static_cast<std::size_t>(rg.front - rg.back + 1); ++p)
            if (w.positions[p] < 0) w.positions[p] = w.positions[p - 1];
    }
    return true;
}

// The glyphs whose pixels reach each tile, in run order (front-most first plane first).
void binRunTiles(const Band& band, RunWork& w) {
    const int tiles = (band.width + kTile - 1) / kTile;
    w.tileStart.assign(static_cast<std::size_t>(tiles) + 1, 0);
    auto range = [&](const RunGlyph& rg) { return std::pair(std::max(0, rg.x0) / kTile, std::min(band.width - 1, rg.x1) / kTile); };
    for (const RunGlyph& rg : w.glyphs) {
        const auto [t0, t1] = range(rg);
        for (int t = t0; t <= t1; ++t) ++w.tileStart[static_cast<std::size_t>(t) + 1];
    }
    for (int t = 0; t < tiles; ++t) w.tileStart[static_cast<std::size_t>(t) + 1] += w.tileStart[static_cast<std::size_t>(t)];
    w.tileGlyphs.resize(w.tileStart.back());
    std::vector<std::uint32_t> at(w.tileStart.begin(), w.tileStart.end() - 1);
    for (std::uint32_t k = 0; k < w.glyphs.size(); ++k) {
        const auto [t0, t1] = range(w.glyphs[k]);
        for (int t = t0; t <= t1; ++t) w.tileGlyphs[at[static_cast<std::size_t>(t)]++] = k;
    }
}

// The merge's order as a binary heap on position (the largest first): a pixel met by many glyphs
// costs log(glyphs) per change of glyph, not a walk along a sorted list. Positions of different glyphs
// differ (each is one item's place in the band's list), so the heap's order is the sorted list's.
struct MergeHeap {
    std::vector<Next>& h;
    static bool before(const Next& a, const Next& b) { return a.position > b.position; }
    void clear() { h.clear(); }
    bool empty() const { return h.empty(); }
    const Next& top() const { return h.front(); }
    /// The second largest position, or -1 with one entry.
    std::int64_t second() const {
        if (h.size() < 2) return -1;
        return h.size() < 3 ? h[1].position : std::max(h[1].position, h[2].position);
    }
    void push(const Next& e) {
        h.push_back(e);
        std::size_t at = h.size() - 1;
        while (at > 0) {
            const std::size_t up = (at - 1) / 2;
            if (!before(h[at], h[up])) break;
            std::swap(h[at], h[up]), at = up;
        }
    }
    /// The top's position lowered to p: moved down to its place.
    void lowerTop(std::int64_t p) {
        h.front().position = p;
        siftDown();
    }
    void pop() {
        h.front() = h.back();
        h.pop_back();
        if (!h.empty()) siftDown();
    }

private:
    void siftDown() {
        const std::size_t n = h.size();
        std::size_t at = 0;
        for (;;) {
            const std::size_t l = 2 * at + 1, r = l + 1;
            std::size_t best = at;
            if (l < n && before(h[l], h[best])) best = l;
            if (r < n && before(h[r], h[best])) best = r;
            if (best == at) return;
            std::swap(h[at], h[best]), at = best;
        }
    }
};

// The lowest plane from i down whose position lies beyond `bound` (the planes a glyph draws before
// another's come): its positions fall as its planes go back, so a bisection finds it.
int lastBefore(const RunWork& w, const RunGlyph& rg, int i, std::int64_t bound) {
    const auto begin = w.positions.begin() + static_cast<std::ptrdiff_t>(rg.first + static_cast<std::size_t>(rg.front - i));
    const auto end = w.positions.begin() + static_cast<std::ptrdiff_t>(rg.first + static_cast<std::size_t>(rg.front - rg.back + 1));
    const auto beyond = std::partition_point(begin, end, [bound](std::int64_t p) { return p > bound; });
    return i - static_cast<int>(beyond - begin) + 1;
}

// One pixel: the planes of the run's glyphs its ray meets, in the band's order (position descending),
// merged: the glyph whose next plane comes first steps on until another's comes before its own, and
// composites at once the planes of one voxel that come before the other's. A glyph joins when the merge
// reaches its front-most plane; the pixel stops once opaque.
void drawRunPixel(RunWork& w, const std::uint32_t* candidates, std::size_t count, const Band& band, int x, int y, glm::vec4& dst) {
    std::vector<Active>& active = w.active;
    MergeHeap order{w.order};
    active.clear(), order.clear();
    std::size_t next = 0;
    auto positionOf = [&](const RunGlyph& rg, int plane) { return w.positions[rg.first + static_cast<std::size_t>(rg.front - plane)]; };
    auto frontOf = [&](std::size_t k) { return w.positions[w.glyphs[candidates[k]].first]; };
    for (;;) {
        while (next < count && (order.empty() || frontOf(next) > order.top().position)) {
            const RunGlyph& rg = w.glyphs[candidates[next++]];
            if (x < rg.x0 || x > rg.x1 || y < rg.y0 || y > rg.y1) continue;
            Active a;
            if (!rg.march.setUp(a.ray, x, y, true)) continue;
            a.plane = std::min(rg.march.firstPlane(a.ray), rg.front);
            if (a.plane < rg.back) continue;
            a.glyph = static_cast<std::uint32_t>(&rg - w.glyphs.data());
            active.push_back(a);
            order.push(Next{positionOf(rg, a.plane), static_cast<std::uint32_t>(active.size() - 1)});
        }
        if (order.empty()) return;
        Active& top = active[order.top().slot];
        const RunGlyph& rg = w.glyphs[top.glyph];
        std::int64_t bound = order.second();
        if (next < count) bound = std::max(bound, frontOf(next));
        const bool alone = bound < 0;
        int i = top.plane;
        // Its planes before the next glyph's: runs of one voxel's planes reach no further back.
        const int runLast = alone ? rg.back : rg.march.runs ? lastBefore(w, rg, i, bound) : i;
        while (i >= rg.back && (alone || positionOf(rg, i) > bound)) {
            i = rg.march.step(top.ray, i, rg.back, runLast, band, x, dst);
            if (dst.a >= kOpaque) return;
        }
        if (i < rg.back) {
            order.pop();
        } else {
            top.plane = i;
            order.lowerTop(positionOf(rg, i));
        }
    }
}

}  // namespace

bool drawVolumeRun(const FrameContext& c, const std::vector<SlicedGlyph>& glyphs, std::span<const RunEntry> run,
                   const std::vector<SliceBox>& boxes, const Band& band) {
    thread_local RunWork w;
    if (!gatherRun(c, glyphs, run, boxes, w)) return false;
    binRunTiles(band, w);
    int x0 = band.width, x1 = -1, y0 = band.rowEnd, y1 = band.rowBegin - 1;
    for (const RunGlyph& rg : w.glyphs) x0 = std::min(x0, rg.x0), x1 = std::max(x1, rg.x1), y0 = std::min(y0, rg.y0), y1 = std::max(y1, rg.y1);
    x0 = std::max(x0, 0), x1 = std::min(x1, band.width - 1), y0 = std::max(y0, band.rowBegin), y1 = std::min(y1, band.rowEnd - 1);
    for (int y = y0; y <= y1; ++y) {
        glm::vec4* row = band.row(y);
        for (int x = x0; x <= x1; ++x) {
            const int tile = x / kTile;
            if ((x == x0 || x % kTile == 0) && band.opaque[tile] >= band.tilePixels(tile)) {  // opaque in every row of the band
                x = (tile + 1) * kTile - 1;
                continue;
            }
            glm::vec4& dst = row[x];
            if (dst.a >= kOpaque) continue;
            const std::uint32_t from = w.tileStart[static_cast<std::size_t>(tile)], to = w.tileStart[static_cast<std::size_t>(tile) + 1];
            drawRunPixel(w, w.tileGlyphs.data() + from, to - from, band, x, y, dst);
        }
    }
    return true;
}

}  // namespace vol::cpu
