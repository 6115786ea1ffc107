#include "vol/scene/frame_list.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <numeric>
#include <unordered_map>

#include "vol/scene/depth_sort.h"
#include "vol/scene/plot_overlay.h"
#include "vol/scene/shading.h"
#include "vol/slicing/slice_plane.h"

namespace vol {

namespace {

constexpr float kSqrt3 = 1.7320508f;
constexpr float kImpostorStepsOrthographic = 32.0f;  // impostors per 1/32 of direction and up
constexpr float kImpostorStepsPerspective = 16.0f;   // coarser: every glyph sees its own direction

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// What one glyph becomes, before sorting.
struct Candidate {
    std::uint32_t glyph = 0;
    std::uint16_t level = 0;  // Impostor: size index; Stack: navigation level; Volume: planes
    DrawKind kind = DrawKind::Stack;
    std::uint8_t axis = 0;    // navigation: the stack's axis (bit 7: reversed)
    float x = 0, y = 0, radius = 0, scale = 0;
    std::uint32_t dense = 0;  // Impostor, orthographic: its (shape, pose, size) cell of the frame's slot table
};

struct ImpostorId {
    std::uint32_t shape;
    std::array<std::int16_t, 3> dir, up;
    std::uint8_t size;
    bool operator==(const ImpostorId&) const = default;
};
struct StackId {
    std::uint32_t shape;
    std::array<std::int16_t, 3> dir;  // HD: quantized direction; navigation: (axis, level, 0)
    bool operator==(const StackId&) const = default;
};
template <class T>
struct BytesHash {
    std::size_t operator()(const T& v) const {
        std::uint64_t h = 1469598103934665603ull;
        const auto* p = reinterpret_cast<const unsigned char*>(&v);
        for (std::size_t i = 0; i < sizeof v; ++i) h = (h ^ p[i]) * 1099511628211ull;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};
static_assert(sizeof(ImpostorId) == 20 && sizeof(StackId) == 12, "no padding bytes in the hashed keys");

std::uint8_t sizeIndex(int size) {
    for (std::size_t i = 0; i < kImpostorSizes.size(); ++i)
        if (kImpostorSizes[i] == size) return static_cast<std::uint8_t>(i);
    return static_cast<std::uint8_t>(kImpostorSizes.size() - 1);
}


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
void interleaveOverlaps(FrameList& f, const GlyphTable& t, const Camera& cam, std::size_t maxPairs, std::size_t maxGlyphs) {
    const bool ortho = cam.projection == Projection::Orthographic;
    const glm::vec3 eye = cam.eye(), fwd = cam.forward();
    auto keyOf = [&](std::uint32_t glyph) {
        const glm::vec3 rel = t.places[glyph].centre - eye;
        return ortho ? glm::dot(rel, fwd) : glm::length(rel);
    };
    // The sliced items, binned into a screen grid of cells as wide as the largest bounding circle.
    std::vector<std::uint32_t> sliced;
    float largest = 0.0f;
    for (std::uint32_t i = 0; i < f.items.size(); ++i)
        if (f.items[i].kind != DrawKind::Impostor) sliced.push_back(i), largest = std::max(largest, f.items[i].radius);
    if (sliced.size() < 2 || !(largest > 0.0f)) return;
    const float cell = std::max(2.0f * largest, 8.0f);
    const int columns = std::clamp(static_cast<int>(static_cast<float>(f.width) / cell) + 3, 1, 4096);
    const int rows = std::clamp(static_cast<int>(static_cast<float>(f.height) / cell) + 3, 1, 4096);
    auto cellOf = [&](float v, int count) { return std::clamp(static_cast<int>(std::floor(v / cell)) + 1, 0, count - 1); };
    // The grid as one list sorted by cell (counting sort): cell c holds byCell[cellStart[c]..cellStart[c+1]).
    const std::size_t cells = static_cast<std::size_t>(columns) * rows;
    std::vector<std::uint32_t> cellStart(cells + 1, 0), byCell(sliced.size()), cellOfItem(sliced.size());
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
        return;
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
    Groups groups(count);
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
    if (!any) return;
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

std::vector<float> volumePlaneOffsets(const glm::vec3& n, int planes) {
    std::vector<float> kept;
    for (float t : planeOffsets(n, planes))
        if (cutCube(n, t).count >= 3) kept.push_back(t);
    return kept;
}

float volumeAlphaExponent(const glm::vec3& n, int planes) {
    return 2.0f * supportExtent(n) / static_cast<float>(planes) / shading::referenceSpacing();
}

std::vector<std::size_t> backToFront(const Scene& scene, const Camera& camera, std::span<const std::size_t> subset) {
    std::vector<std::size_t> order;
    if (subset.empty()) {
        order.resize(scene.glyphs.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
    } else {
        order.assign(subset.begin(), subset.end());
    }
    const glm::vec3 eye = camera.eye(), fwd = camera.forward();
    std::vector<std::uint32_t> keys(order.size()), index(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        const GlyphInstance& g = scene.glyphs[order[i]];
        const glm::vec3 c(g[Feature::X], g[Feature::Y], g[Feature::Z]);
        keys[i] = orderedBits(-(camera.projection == Projection::Orthographic ? glm::dot(c - eye, fwd) : glm::length(c - eye)));
        index[i] = static_cast<std::uint32_t>(i);
    }
    std::vector<std::uint64_t> scratch;
    radixSort(keys, index, scratch);
    std::vector<std::size_t> sorted(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = order[index[i]];
    return sorted;
}

void buildFrameList(FrameList& f, const Scene& scene, const Camera& cam, GlyphResources& res, int width, int height,
                    const FrameOptions& o) {
    const auto start = Clock::now();
    f.camera = cam;
    f.width = width;
    f.height = height;
    f.mode = o.mode;
    f.type = scene.type;
    f.resources = &res;
    f.ambient = scene.prefs.ambient;
    f.specularExponent = scene.prefs.specularExponent;
    // The items are written over in place (each one whole, below), not constructed again each frame;
    // a frame that fails half-way is left with none.
    struct ItemsOnFailure {
        std::vector<FrameItem>& items;
        bool built = false;
        ~ItemsOnFailure() {
            if (!built) items.clear();
        }
    } itemsOnFailure{f.items};
    f.stacks.clear();
    f.volumes.clear();
    f.impostors.clear();
    f.clip = o.clip;
    f.lines.clear();
    f.sprites.clear();
    f.layout.clear();
    f.counts = {};
    f.sliceSeconds = 0;
    if (o.grid) buildOverlay(f, scene, res);  // scene/plot_overlay.h
    f.table = nullptr;
    if (!scene.type || scene.glyphs.empty() || width <= 0 || height <= 0) {
        f.items.clear();
        itemsOnFailure.built = true;
        f.generation = res.generation();
        f.buildSeconds = since(start);
        return;
    }
    res.beginFrame();
    const GlyphTable& t = res.table(scene);
    f.table = &t;
    const ScenePreferences& prefs = scene.prefs;
    const LevelOfDetail& lod = prefs.lod;
    const bool hd = o.mode == RenderMode::HighDetail;
    const bool ortho = cam.projection == Projection::Orthographic;
    const glm::vec3 eye = cam.eye(), fwd = cam.forward(), right = cam.right(), up = cam.up();
    const float W = static_cast<float>(width), H = static_cast<float>(height);
    const std::size_t n = o.subset.empty() ? scene.glyphs.size() : o.subset.size();
    f.counts.glyphs = n;

    // Per pose: the view direction in the glyph frame and its support (orthographic: one per pose).
    std::vector<glm::vec3> poseDir(t.rotations.size()), poseUp(t.rotations.size());
    std::vector<float> poseSupport(t.rotations.size());
    for (std::size_t r = 0; r < t.rotations.size(); ++r) {
        const glm::mat3 inv = glm::transpose(t.rotations[r]);
        poseDir[r] = glm::normalize(inv * fwd);
        poseUp[r] = glm::normalize(inv * up);
        poseSupport[r] = supportExtent(poseDir[r]);
    }
    auto glyphDirection = [&](const GlyphPlace& g) {
        return ortho ? poseDir[g.rotation] : glm::normalize(glm::transpose(t.rotations[g.rotation]) * (g.centre - eye));
    };

    // The direction an HD stack is sliced for: the glyph's view, snapped as finely as its size on screen
    // needs (GlyphResources::stackDirectionSteps), so that neighbours and consecutive frames share it.
    const int hdPlanes = prefs.slicing.planes;
    auto stackDirection = [&](const Candidate& c, const GlyphPlace& g) {
        const glm::vec3 view = glyphDirection(g);
        return GlyphResources::hdDirection(view, GlyphResources::stackDirectionSteps(2.0f * c.scale * supportExtent(view), hdPlanes));
    };

    // Orthographic impostors: one slot per (shape, pose, size), looked up in a table (filled in phase 3).
    const std::size_t denseSize = t.shapes.size() * t.rotations.size() * kImpostorSizes.size();
    const bool useDense = ortho && denseSize <= (std::size_t{1} << 16);

    // 1. Cull and choose each glyph's level of detail (parallel).
    // The per-glyph working arrays stay allocated from frame to frame (no page faults per frame): this
    // thread's, through references, so that the parallel bodies below, run on any thread, use them.
    struct Work {
        std::vector<Candidate> cand, sorted;
        std::vector<std::uint32_t> keys, order, sortKeys;
        std::vector<std::uint64_t> scratch;
        std::vector<std::uint8_t> visible;
    };
    thread_local Work work;
    std::vector<Candidate>&cand = work.cand, &sorted = work.sorted;
    std::vector<std::uint32_t>&keys = work.keys, &order = work.order, &sortKeys = work.sortKeys;
    std::vector<std::uint64_t>& scratch = work.scratch;
    std::vector<std::uint8_t>& visible = work.visible;
    cand.resize(n);  // each visible one written whole below; the others are not read
    keys.resize(n);
    visible.resize(n);
    const float orthoPixels = 0.5f * H / cam.halfHeight();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8192), [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const auto gi = static_cast<std::uint32_t>(o.subset.empty() ? i : o.subset[i]);
            const GlyphPlace& g = t.places[gi];
            if (!(g.halfSize > 0.0f)) {  // not drawn (GlyphInstance::opacity 0)
                visible[i] = 0;
                continue;
            }
            const glm::vec3 rel = g.centre - eye;
            const float depth = glm::dot(rel, fwd);
            const float sphere = g.halfSize * kSqrt3;
            float ppu = orthoPixels, grow = 1.0f;
            if (!ortho) {
                // Wholly in front of the eye, or not drawn (a glyph reaching behind it has no projection).
                if (!(depth > sphere * 1.001f + 1e-5f)) {
                    visible[i] = 0;
                    continue;
                }
                ppu = 0.5f * H / (depth * cam.perspectiveScale());
                grow = 1.0f / std::sqrt(1.0f - (sphere / depth) * (sphere / depth));
            }
            Candidate c;
            c.glyph = gi;
            c.x = 0.5f * W + glm::dot(rel, right) * ppu + cam.screenShift * 0.5f * H;
            c.y = 0.5f * H - glm::dot(rel, up) * ppu - cam.screenShiftY * 0.5f * H;
            c.radius = sphere * ppu * grow;
            c.scale = g.halfSize * ppu;
            if (!(c.x + c.radius >= 0.0f && c.x - c.radius <= W && c.y + c.radius >= 0.0f && c.y - c.radius <= H)) {
                visible[i] = 0;  // NaN positions too
                continue;
            }
            visible[i] = 1;
            const float side = 2.0f * g.halfSize * ppu;  // the glyph's cube, pixels
            if (lod.impostorPixels > 0.0f && side < lod.impostorPixels) {
                c.kind = DrawKind::Impostor;
                c.level = sizeIndex(impostorSizeFor(side));
                c.dense = static_cast<std::uint32_t>((static_cast<std::size_t>(g.shape) * t.rotations.size() + g.rotation) * kImpostorSizes.size() + c.level);
            } else if (hd) {
                const glm::vec3 dir = glyphDirection(g);
                const float extent = side * supportExtent(dir);  // the glyph's depth extent, pixels
                const int planes = prefs.slicing.planes;
                if (lod.nearSpacing > 0.0f && lod.maxPlanes > planes && extent / static_cast<float>(planes) > lod.nearSpacing) {
                    c.kind = DrawKind::Volume;
                    const float wanted = std::ceil(extent / std::max(lod.planePixels, 0.01f));
                    c.level = static_cast<std::uint16_t>(std::clamp(static_cast<int>(std::min(wanted, 65535.0f)), planes + 1, std::min(lod.maxPlanes, 4096)));
                } else if (o.volumeSlicing) {
                    c.kind = DrawKind::Volume;
                    c.level = static_cast<std::uint16_t>(planes);
                } else {
                    c.kind = DrawKind::Stack;
                }
            } else {
                c.kind = DrawKind::Stack;
                c.level = static_cast<std::uint16_t>(GlyphResources::navigationLevel(side, prefs));
                const glm::vec3 dir = glyphDirection(g);
                const glm::vec3 a = glm::abs(dir);
                const int axis = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
                c.axis = static_cast<std::uint8_t>(axis | (dir[axis] < 0.0f ? 0x80 : 0));
            }
            if (o.clip && c.kind == DrawKind::Impostor && !o.clip->contains(g.centre)) {
                visible[i] = 0;  // another box's to draw
                continue;
            }
            keys[i] = orderedBits(-(ortho ? depth : glm::length(rel)));
            cand[i] = c;
        }
    });

    // 2. The visible ones, back to front (stable: equal depths keep the glyph order). First in glyph
    // order with their keys, chunk by chunk in parallel: each chunk's count, then each chunk writes
    // from where the chunks before it end.
    constexpr std::size_t kChunk = 32768;
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    std::vector<std::size_t> chunkVisible(chunks + 1, 0), chunkSliced(chunks, 0);
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
        std::size_t count = 0, slicedHere = 0;
        for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i)
            if (visible[i]) ++count, slicedHere += cand[i].kind != DrawKind::Impostor;
        chunkVisible[c + 1] = count, chunkSliced[c] = slicedHere;
    });
    std::size_t sliced = 0;  // visible glyphs drawn from slices (stacks or volumes)
    for (std::size_t c = 0; c < chunks; ++c) chunkVisible[c + 1] += chunkVisible[c], sliced += chunkSliced[c];
    order.resize(chunkVisible[chunks]);
    sortKeys.resize(order.size());
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
        std::size_t k = chunkVisible[c];
        for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i)
            if (visible[i]) order[k] = static_cast<std::uint32_t>(i), sortKeys[k] = keys[i], ++k;
    });
    f.counts.culled = n - order.size();
    radixSort(sortKeys, order, scratch);
    // The candidates in that order, so that what follows reads them one after another; a frame of
    // orthographic impostors only reads each once, straight from where it is (below).
    const bool onlyDense = useDense && sliced == 0;
    sorted.resize(onlyDense ? 0 : order.size());
    if (!onlyDense) tbb::parallel_for(tbb::blocked_range<std::size_t>(0, order.size(), 16384), [&](const tbb::blocked_range<std::size_t>& r) {
        // Reads at random: asked for a few ahead, so that several are on their way at once.
        constexpr std::size_t kAhead = 16;
        for (std::size_t k = r.begin(); k != r.end(); ++k) {
            if (k + kAhead < r.end()) __builtin_prefetch(&cand[order[k + kAhead]]);
            sorted[k] = cand[order[k]];
        }
    });

    // 3. What each draws from: shared stacks, impostors and volumes, made where missing.
    const auto sliceStart = Clock::now();
    const SliceSettings& stackSettings = hd ? prefs.slicing : prefs.navigation;
    bool makeOtherAxes = false;  // navigation: the other axes of the templates whose stacks are made
    {
        // The stacks this frame will make, checked against the memory budget before any template or
        // shading volume is made for them (a refused frame costs next to nothing; with none, the check
        // still weighs what the process holds).
        std::vector<GlyphResources::StackJob> estimate, otherAxes;
        std::unordered_map<StackId, std::uint8_t, BytesHash<StackId>> counted;
        for (const Candidate& c : sorted) {
            if (sliced == 0) break;
            if (c.kind != DrawKind::Stack) continue;
            const GlyphPlace& g = t.places[c.glyph];
            if (hd) {
                const glm::vec3 dir = stackDirection(c, g);
                if (o.shareSlices) {
                    const StackId id{g.shape, GlyphResources::directionKey(dir, GlyphResources::kHdDirectionSteps)};
                    if (!counted.try_emplace(id, 0).second || res.findHdStack(t.shapes[g.shape], dir, stackSettings)) continue;
                }
                estimate.push_back({nullptr, dir, -1, 0, nullptr});
            } else {
                const StackId id{g.shape, {static_cast<std::int16_t>(c.axis & 3), static_cast<std::int16_t>(c.level), 0}};
                if (!counted.try_emplace(id, 0).second) continue;
                const TemplateSlices* ts = res.findTemplate(t.shapes[g.shape]);
                if (ts && res.findAxisStack(*ts, c.axis & 3, c.level, stackSettings)) continue;
                estimate.push_back({nullptr, {}, c.axis & 3, c.level, nullptr});
                for (int axis = 0; axis < 3; ++axis)  // the template's other axes, made with it where they fit (below)
                    if (axis != (c.axis & 3) && (!ts || !res.findAxisStack(*ts, axis, c.level, stackSettings)))
                        otherAxes.push_back({nullptr, {}, axis, c.level, nullptr});
            }
        }
        GlyphResources::checkStackMemory(estimate, stackSettings, prefs);
        // The other axes (overcounted where two glyphs of a template see it along different axes) only
        // where they fit with the rest: a frame is never refused for them.
        estimate.insert(estimate.end(), otherAxes.begin(), otherAxes.end());
        makeOtherAxes = !otherAxes.empty() && GlyphResources::stackMemoryFits(estimate, stackSettings, prefs);
    }
    if (sliced > 0) {
        std::vector<TemplateKey> needed;
        std::vector<std::uint8_t> seen(t.shapes.size(), 0);
        for (const Candidate& c : sorted) {
            const std::uint32_t s = t.places[c.glyph].shape;
            if (c.kind != DrawKind::Impostor && !seen[s]) seen[s] = 1, needed.push_back(t.shapes[s]);
        }
        res.prepareTemplates(needed);
    }
    const Shading hdShading = prefs.slicing.shading;
    std::unordered_map<ImpostorId, std::uint32_t, BytesHash<ImpostorId>> impostorIndex;
    std::unordered_map<StackId, std::uint32_t, BytesHash<StackId>> stackIndex;
    std::vector<GlyphResources::ImpostorJob> impostorJobs;
    std::vector<std::uint32_t> impostorJobSlot;  // f.impostors index of each job
    std::vector<GlyphResources::StackJob> stackJobs;
    std::vector<std::uint32_t> stackJobSlot;  // f.stacks index of each job; kNoSlot: made for later frames
    constexpr std::uint32_t kNoSlot = UINT32_MAX;
    std::unordered_map<StackId, std::size_t, BytesHash<StackId>> queuedAxes;  // navigation axes queued with no slot: their job
    // Navigation: a template's other axes at the level of a stack being made, so that a view turning past
    // 45 degrees finds them made (orbiting would stall on the first frame that needs one). They fill no
    // slot of this frame; a later glyph of the frame that needs one takes its job over.
    auto queueOtherAxes = [&](const TemplateSlices& ts, std::uint32_t shape, int made, int level) {
        for (int axis = 0; axis < 3; ++axis) {
            const StackId other{shape, {static_cast<std::int16_t>(axis), static_cast<std::int16_t>(level), 0}};
            if (axis == made || stackIndex.contains(other) || queuedAxes.contains(other) || res.findAxisStack(ts, axis, level, stackSettings))
                continue;
            queuedAxes.emplace(other, stackJobs.size());
            stackJobs.push_back({&ts, glm::vec3(0.0f), axis, level, nullptr});
            stackJobSlot.push_back(kNoSlot);
        }
    };
    const float impostorSteps = ortho ? kImpostorStepsOrthographic : kImpostorStepsPerspective;
    f.items.resize(order.size());
    // The impostor of a glyph: orthographic, every glyph of a pose sees the same view, so the slot is
    // looked up by (shape, pose, size) in a table; perspective, by the glyph's own quantized view.
    std::vector<std::array<std::int16_t, 3>> poseDirKey(t.rotations.size()), poseUpKey(t.rotations.size());
    for (std::size_t r = 0; r < t.rotations.size(); ++r)
        poseDirKey[r] = GlyphResources::directionKey(poseDir[r], impostorSteps), poseUpKey[r] = GlyphResources::directionKey(poseUp[r], impostorSteps);
    std::vector<std::uint32_t> dense(useDense ? denseSize : 0, UINT32_MAX);
    auto impostorSlot = [&](std::uint32_t shape, std::uint32_t rotation, const glm::vec3& centre, int level) {
        ImpostorId id{shape, {}, {}, static_cast<std::uint8_t>(level)};
        if (ortho) {
            id.dir = poseDirKey[rotation], id.up = poseUpKey[rotation];
        } else {
            const glm::mat3 inv = glm::transpose(t.rotations[rotation]);
            id.dir = GlyphResources::directionKey(glm::normalize(inv * (centre - eye)), impostorSteps);
            id.up = GlyphResources::directionKey(glm::normalize(inv * up), impostorSteps);
        }
        auto [it, added] = impostorIndex.try_emplace(id, static_cast<std::uint32_t>(f.impostors.size()));
        if (added) {
            ImpostorKey key;
            key.shape = TemplateCache::coarser(t.shapes[shape], kImpostorShapeLevels, impostorResolution(kImpostorSizes[level], prefs.resolution));
            key.dx = id.dir[0], key.dy = id.dir[1], key.dz = id.dir[2];
            key.ux = id.up[0], key.uy = id.up[1], key.uz = id.up[2];
            key.size = id.size;
            key.shading = hd ? hdShading : Shading::None;
            const Impostor* found = res.findImpostor(key);
            f.impostors.push_back(found);
            if (!found) {
                impostorJobs.push_back({key, GlyphResources::keyDirection(id.dir), GlyphResources::keyDirection(id.up), nullptr});
                impostorJobSlot.push_back(it->second);
            }
        }
        return it->second;
    };
    // Orthographic impostors: their table's slots first, then their items, in parallel. Slots are made
    // in compositing order, as the loop below would make them; in a frame of these impostors only, in
    // the order of their (shape, pose, size) cells (the cells in use marked in glyph order).
    if (useDense) {
        if (onlyDense) {
            std::vector<std::uint8_t> used(denseSize, 0);
            constexpr std::size_t kMarkChunk = 65536;
            const std::size_t markChunks = (n + kMarkChunk - 1) / kMarkChunk;
            std::vector<std::vector<std::uint32_t>> cellsOf(markChunks);  // per chunk: its cells, once each
            tbb::parallel_for(std::size_t{0}, markChunks, [&](std::size_t m) {
                std::vector<std::uint8_t> mine(denseSize, 0);
                for (std::size_t i = m * kMarkChunk; i < std::min(n, (m + 1) * kMarkChunk); ++i)
                    if (visible[i] && !mine[cand[i].dense]) mine[cand[i].dense] = 1, cellsOf[m].push_back(cand[i].dense);
            });
            for (const auto& cells : cellsOf)
                for (std::uint32_t cell : cells) used[cell] = 1;
            const std::size_t sizes = kImpostorSizes.size(), rotations = t.rotations.size();
            for (std::size_t cell = 0; cell < denseSize; ++cell)
                if (used[cell])
                    dense[cell] = impostorSlot(static_cast<std::uint32_t>(cell / sizes / rotations), static_cast<std::uint32_t>(cell / sizes % rotations),
                                               glm::vec3(0.0f), static_cast<int>(cell % sizes));
        } else {
            for (const Candidate& c : sorted)
                if (c.kind == DrawKind::Impostor && dense[c.dense] == UINT32_MAX) {
                    const GlyphPlace& g = t.places[c.glyph];
                    dense[c.dense] = impostorSlot(g.shape, g.rotation, g.centre, c.level);
                }
        }
        std::atomic<std::size_t> denseImpostors{0};
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, order.size(), 16384), [&](const tbb::blocked_range<std::size_t>& r) {
            std::size_t count = 0;
            constexpr std::size_t kAhead = 16;
            for (std::size_t k = r.begin(); k != r.end(); ++k) {
                if (onlyDense && k + kAhead < r.end()) __builtin_prefetch(&cand[order[k + kAhead]]);
                const Candidate& c = onlyDense ? cand[order[k]] : sorted[k];
                if (c.kind != DrawKind::Impostor) continue;
                FrameItem& item = f.items[k];
                item = {};
                item.glyph = c.glyph, item.kind = c.kind;
                item.x = c.x, item.y = c.y, item.radius = c.radius, item.scale = c.scale;
                item.resource = dense[c.dense];
                ++count;
            }
            denseImpostors += count;
        });
        f.counts.impostors += denseImpostors;
    }
    // The other items one by one (with the dense table, only glyphs drawn from slices are left).
    const std::size_t oneByOne = onlyDense ? 0 : sorted.size();
    for (std::size_t k = 0; k < oneByOne; ++k) {
        const Candidate& c = sorted[k];
        if (useDense && c.kind == DrawKind::Impostor) continue;
        const GlyphPlace& g = t.places[c.glyph];
        FrameItem item;
        item.glyph = c.glyph;
        item.kind = c.kind;
        item.x = c.x, item.y = c.y, item.radius = c.radius, item.scale = c.scale;
        if (c.kind == DrawKind::Impostor) {
            item.resource = impostorSlot(g.shape, g.rotation, g.centre, c.level);
            ++f.counts.impostors;
        } else if (c.kind == DrawKind::Volume) {
            const glm::vec3 dir = GlyphResources::hdDirection(glyphDirection(g));
            item.resource = static_cast<std::uint32_t>(f.volumes.size());
            f.volumes.push_back({res.templateAt(t.shapes[g.shape]).shading.get(), dir, c.level, std::max(1, prefs.slicing.slabSamples), hdShading});
            ++f.counts.volumes;
        } else {
            const TemplateSlices& ts = res.templateAt(t.shapes[g.shape]);
            StackId id{g.shape, {0, 0, 0}};
            glm::vec3 dir(0.0f);
            if (hd) {
                dir = stackDirection(c, g);
                id.dir = GlyphResources::directionKey(dir, GlyphResources::kHdDirectionSteps);
            } else {
                id.dir = {static_cast<std::int16_t>(c.axis & 3), static_cast<std::int16_t>(c.level), 0};
                item.reversed = (c.axis & 0x80) != 0;
            }
            std::uint32_t slot;
            if (hd && !o.shareSlices) {
                slot = static_cast<std::uint32_t>(f.stacks.size());
                f.stacks.push_back(nullptr);
                stackJobs.push_back({&ts, dir, -1, 0, nullptr});
                stackJobSlot.push_back(slot);
            } else {
                auto [it, added] = stackIndex.try_emplace(id, static_cast<std::uint32_t>(f.stacks.size()));
                if (added) {
                    const SliceStack* found = hd ? res.findHdStack(ts.glyph->key, dir, stackSettings)
                                                 : res.findAxisStack(ts, c.axis & 3, c.level, stackSettings);
                    f.stacks.push_back(found);
                    if (!found) {
                        if (const auto queued = queuedAxes.find(id); queued != queuedAxes.end()) {
                            stackJobSlot[queued->second] = it->second;  // queued with another axis of its template
                        } else {
                            stackJobs.push_back({&ts, dir, hd ? -1 : (c.axis & 3), hd ? 0 : c.level, nullptr});
                            stackJobSlot.push_back(it->second);
                            if (makeOtherAxes) queueOtherAxes(ts, g.shape, c.axis & 3, c.level);
                        }
                    }
                }
                slot = it->second;
            }
            item.resource = slot;
            ++f.counts.stacks;
        }
        f.items[k] = item;
    }
    if (!impostorJobs.empty()) {
        res.makeImpostors(impostorJobs);
        for (std::size_t j = 0; j < impostorJobs.size(); ++j) f.impostors[impostorJobSlot[j]] = impostorJobs[j].result;
    }
    if (!stackJobs.empty()) {
        res.makeStacks(stackJobs, stackSettings, prefs, o.progress, !hd || o.shareSlices);
        for (std::size_t j = 0; j < stackJobs.size(); ++j)
            if (stackJobSlot[j] != kNoSlot) f.stacks[stackJobSlot[j]] = stackJobs[j].result;
    }
    f.sliceSeconds = since(sliceStart);
    // Stacks with no polygon draw nothing.
    if (sliced > 0) {
        std::erase_if(f.items, [&](const FrameItem& it) { return it.kind == DrawKind::Stack && f.stacks[it.resource]->polygons.empty(); });
        if (o.interleaveOverlaps) interleaveOverlaps(f, t, cam, o.maxOverlapPairs, o.maxInterleavedGlyphs);
        for (const FrameItem& it : f.items) {
            if (it.slice != FrameItem::kWhole) ++f.counts.planes;
            else if (it.kind == DrawKind::Stack) f.counts.planes += f.stacks[it.resource]->polygons.size();
            else if (it.kind == DrawKind::Volume) f.counts.planes += static_cast<std::size_t>(f.volumes[it.resource].planes);
        }
    }
    itemsOnFailure.built = true;
    f.generation = res.generation();
    f.buildSeconds = since(start);
}

}  // namespace vol
