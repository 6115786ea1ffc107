#include "vol/scene/frame/frame_interleave.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>
#include <optional>

#include "vol/scene/frame/depth_sort.h"

namespace vol {

namespace {

constexpr float kSqrt3 = 1.7320508f;

// Union-find over item indices.
struct Groups {
    std::vector<std::uint32_t> parent;
    explicit Groups(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    std::uint32_t find(std::uint32_t a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    }
    void join(std::uint32_t a, std::uint32_t b) {
        a = find(a), b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
};

// Overlap done right (DESIGN 10): glyphs drawn from slices whose bounding spheres overlap on screen
// and whose depth ranges overlap are composited slice by slice, all their slices in depth order, so
// that intersecting translucent glyphs look as one volume would. Each such glyph's item becomes one
// item per slice, keyed by where the slice's plane crosses a ray shared by its group (orthographic:
// the view direction through the group's first glyph, so that parallel planes order exactly; with
// perspective, each glyph's own ray); then every item is sorted again.
// The depth key of a glyph's centre: along the view (orthographic) or from the eye (perspective).
struct DepthOf {
    const GlyphTable& t;
    bool ortho;
    glm::vec3 eye, fwd;
    float operator()(std::uint32_t glyph) const {
        const glm::vec3 rel = t.places[glyph].centre - eye;
        return ortho ? glm::dot(rel, fwd) : glm::length(rel);
    }
};

// The sliced items that overlap others, in groups: `sliced` lists the items drawn from slices, `byCell`
// their order in the screen grid, and `groups` joins positions in that order.
struct OverlapGroups {
    std::vector<std::uint32_t> sliced, byCell;
    Groups groups{0};
};

void sliceGroups(FrameList& f, const GlyphTable& t, const DepthOf& keyOf, OverlapGroups& og);

std::optional<OverlapGroups> overlapGroups(FrameList& f, const GlyphTable& t, const DepthOf& keyOf, std::size_t maxPairs, std::size_t maxGlyphs) {
    // The sliced items, binned into a screen grid of cells as wide as the largest bounding circle.
    OverlapGroups og;
    std::vector<std::uint32_t>&sliced = og.sliced, &byCell = og.byCell;
    float largest = 0.0f;
    for (std::uint32_t i = 0; i < f.items.size(); ++i)
        if (f.items[i].kind != DrawKind::Impostor) sliced.push_back(i), largest = std::max(largest, f.items[i].radius);
    if (sliced.size() < 2 || !(largest > 0.0f)) return std::nullopt;
    const float cell = std::max(2.0f * largest, 8.0f);
    const int columns = std::clamp(static_cast<int>(static_cast<float>(f.width) / cell) + 3, 1, 4096);
    const int rows = std::clamp(static_cast<int>(static_cast<float>(f.height) / cell) + 3, 1, 4096);
    auto cellOf = [&](float v, int count) { return std::clamp(static_cast<int>(std::floor(v / cell)) + 1, 0, count - 1); };
    // The grid as one list sorted by cell (counting sort): cell c holds byCell[cellStart[c]..cellStart[c+1]).
    const std::size_t cells = static_cast<std::size_t>(columns) * rows;
    std::vector<std::uint32_t> cellStart(cells + 1, 0), cellOfItem(sliced.size());
    byCell.resize(sliced.size());
    for (std::uint32_t k = 0; k < sliced.size(); ++k) {
        const FrameItem& it = f.items[sliced[k]];
        cellOfItem[k] = static_cast<std::uint32_t>(cellOf(it.y, rows)) * columns + static_cast<std::uint32_t>(cellOf(it.x, columns));
        ++cellStart[cellOfItem[k] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) cellStart[c + 1] += cellStart[c];
    {
        std::vector<std::uint32_t> at(cellStart.begin(), cellStart.end() - 1);
        for (std::uint32_t k = 0; k < sliced.size(); ++k) byCell[at[cellOfItem[k]]++] = k;  // ascending k in each cell
    }
    auto cellSize = [&](std::size_t c) { return static_cast<std::size_t>(cellStart[c + 1] - cellStart[c]); };
    // Dense crowds (a million glyphs drawn large) would make the pair tests quadratic, and their groups
    // one item per slice per glyph: beyond a bound the frame keeps glyph-by-glyph order (counted).
    std::size_t pairs = 0;
    for (std::size_t c = 0; c < cells; ++c) {
        const int cx = static_cast<int>(c) % columns, cy = static_cast<int>(c) / columns;
        std::size_t around = 0;
        for (int y = std::max(0, cy - 1); y <= std::min(rows - 1, cy + 1); ++y)
            for (int x = std::max(0, cx - 1); x <= std::min(columns - 1, cx + 1); ++x) around += cellSize(static_cast<std::size_t>(y) * columns + x);
        pairs += cellSize(c) * around / 2;
    }
    if (pairs > maxPairs || sliced.size() > maxGlyphs) {
        f.counts.interleaveSkipped = sliced.size();
        return std::nullopt;
    }
    // Every pair of items in one cell or in neighbouring ones, each pair once: a cell with itself and
    // with the four neighbours after it (right, and the three below). What the test reads (the bounding
    // circle, the depth and the bounding sphere) is laid out by cell, a column of floats per field, so
    // that one item is tested against a run of others at once; the groups are over those positions,
    // each group then named by its first item (in compositing order).
    const std::size_t count = sliced.size();
    std::vector<float> X(count), Y(count), R(count), D(count), S(count);
    for (std::size_t pos = 0; pos < count; ++pos) {
        const FrameItem& it = f.items[sliced[byCell[pos]]];
        X[pos] = it.x, Y[pos] = it.y, R[pos] = it.radius, D[pos] = keyOf(it.glyph), S[pos] = t.places[it.glyph].halfSize * kSqrt3;
    }
    std::size_t largestCell = 0;
    for (std::size_t c = 0; c < cells; ++c) largestCell = std::max(largestCell, cellSize(c));
    std::vector<std::uint8_t> hit(largestCell);
    og.groups = Groups(count);
    Groups& groups = og.groups;
    bool any = false;
    // Item i against items from..to-1 (positions): together on screen and in depth (the bounding spheres' depth
    // ranges overlap).
    auto test = [&](std::uint32_t i, std::uint32_t from, std::uint32_t to) {
        const float ax = X[i], ay = Y[i], ar = R[i], ad = D[i], as = S[i];
        const std::uint32_t m = to - from;
        const float *x = &X[from], *y = &Y[from], *r = &R[from], *d = &D[from], *sp = &S[from];
        for (std::uint32_t j = 0; j < m; ++j) {
            const float dx = ax - x[j], dy = ay - y[j], rr = ar + r[j];
            hit[j] = static_cast<std::uint8_t>((dx * dx + dy * dy < rr * rr) & (std::abs(ad - d[j]) < as + sp[j]));
        }
        for (std::uint32_t j = 0; j < m; ++j)
            if (hit[j]) groups.join(i, from + j), any = true;
    };
    for (int cy = 0; cy < rows; ++cy)
        for (int cx = 0; cx < columns; ++cx) {
            const std::size_t c = static_cast<std::size_t>(cy) * columns + cx;
            const std::uint32_t begin = cellStart[c], end = cellStart[c + 1];
            if (begin == end) continue;
            for (std::uint32_t i = begin; i + 1 < end; ++i) test(i, i + 1, end);
            constexpr int kAfter[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
            for (const auto& d : kAfter) {
                const int nx = cx + d[0], ny = cy + d[1];
                if (nx < 0 || nx >= columns || ny >= rows) continue;
                const std::size_t o = static_cast<std::size_t>(ny) * columns + nx;
                if (cellStart[o] == cellStart[o + 1]) continue;
                for (std::uint32_t i = begin; i < end; ++i) test(i, cellStart[o], cellStart[o + 1]);
            }
        }
    if (!any) return std::nullopt;
    return og;
}

// Each grouped item becomes one item per slice, keyed by where its plane crosses the group's ray; then
// every item is sorted again.
void sliceGroups(FrameList& f, const GlyphTable& t, const DepthOf& keyOf, OverlapGroups& og) {
    const bool ortho = keyOf.ortho;
    const glm::vec3 eye = keyOf.eye, fwd = keyOf.fwd;
    const std::vector<std::uint32_t>&sliced = og.sliced, &byCell = og.byCell;
    Groups& groups = og.groups;
    const std::size_t count = sliced.size();
    // Per group (by its root position): its size and its first item (the lowest k).
    std::vector<std::uint32_t> size(count, 0), first(count, UINT32_MAX), rootOf(count);
    for (std::uint32_t pos = 0; pos < count; ++pos) {
        const std::uint32_t root = groups.find(pos);
        rootOf[byCell[pos]] = root;
        ++size[root];
        first[root] = std::min(first[root], byCell[pos]);
    }
    // Every item with its key; grouped ones one per slice.
    std::vector<FrameItem> items;
    std::vector<std::uint32_t> keys;
    items.reserve(f.items.size());
    std::vector<std::uint8_t> split(f.items.size(), 0);
    std::vector<std::uint32_t> groupOf(f.items.size(), 0);
    for (std::uint32_t k = 0; k < count; ++k)
        if (size[rootOf[k]] > 1) split[sliced[k]] = 1, groupOf[sliced[k]] = sliced[first[rootOf[k]]];
    std::vector<float> offsets;  // the planes of a split item (glyph frame offsets along their normal)
    for (std::uint32_t i = 0; i < f.items.size(); ++i) {
        const FrameItem& it = f.items[i];
        if (!split[i]) {
            items.push_back(it);
            keys.push_back(orderedBits(-keyOf(it.glyph)));
            continue;
        }
        ++f.counts.interleaved;
        const GlyphPlace& g = t.places[it.glyph];
        const glm::mat3& rotation = t.rotations[g.rotation];
        glm::vec3 normal(0.0f);  // the planes' normal, glyph frame
        offsets.clear();
        if (it.kind == DrawKind::Stack) {
            const SliceStack& st = *f.stacks[it.resource];
            normal = st.direction;
            for (const SlicePolygon& p : st.polygons) offsets.push_back(p.offset);
        } else {
            const VolumeDraw& v = f.volumes[it.resource];
            normal = v.direction;
            offsets = volumePlaneOffsets(v.direction, v.planes);
        }
        const glm::vec3 m = rotation * normal;  // world
        const glm::vec3 reference = t.places[f.items[groupOf[i]].glyph].centre;
        const float mf = glm::dot(m, fwd);
        for (std::size_t s = 0; s < offsets.size(); ++s) {
            FrameItem slice = it;
            slice.slice = static_cast<std::uint16_t>(s);
            float key;
            if (ortho && std::abs(mf) > 1e-3f) {
                const float h = glm::dot(m, g.centre) + g.halfSize * offsets[s];  // the plane m . x = h
                key = glm::dot(reference - eye, fwd) + (h - glm::dot(m, reference)) / mf;
            } else {
                key = keyOf(it.glyph) + g.halfSize * offsets[s];
            }
            items.push_back(slice);
            keys.push_back(orderedBits(-key));
        }
    }
    std::vector<std::uint32_t> order(items.size());
    std::vector<std::uint64_t> scratch;
    std::iota(order.begin(), order.end(), 0u);
    radixSort(keys, order, scratch);
    f.items.resize(items.size());
    for (std::size_t k = 0; k < order.size(); ++k) f.items[k] = items[order[k]];
}

}  // namespace

void interleaveOverlaps(FrameList& f, const GlyphTable& t, const Camera& cam, std::size_t maxPairs, std::size_t maxGlyphs) {
    const DepthOf keyOf{t, cam.projection == Projection::Orthographic, cam.eye(), cam.forward()};
    if (auto og = overlapGroups(f, t, keyOf, maxPairs, maxGlyphs)) sliceGroups(f, t, keyOf, *og);
}

}  // namespace vol
