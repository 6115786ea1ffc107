#include "vol/scene/frame/frame_list.h"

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

#include "vol/scene/frame/depth_sort.h"
#include "vol/scene/frame/frame_interleave.h"
#include "vol/scene/overlay/plot_overlay.h"
#include "vol/slicing/shading/shading.h"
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

namespace {

// One frame list in the making: the phases of buildFrameList (DESIGN 10), in order
//   cull()         which glyphs are in the view, where on screen, at which level of detail (parallel)
//   order()        the visible ones back to front (a parallel stable radix sort)
//   budget()       the stacks the frame will make, against the memory budget, before any is made
//   writeItems()   the items, each with the stack, impostor or volume it draws from (missing ones queued)
//   makeMissing()  the queued stacks and impostors made (parallel), their slots filled
//   finish()       empty stacks dropped, intersecting glyphs interleaved slice by slice, planes counted
// Each phase reads what the ones before it wrote into the builder.
class FrameBuilder {
public:
    FrameBuilder(FrameList& f, const Scene& scene, const Camera& cam, GlyphResources& res, const FrameOptions& o)
        : f(f), scene(scene), cam(cam), res(res), o(o), t(res.table(scene)), prefs(scene.prefs), lod(prefs.lod),
          hd(o.mode == RenderMode::HighDetail), ortho(cam.projection == Projection::Orthographic), eye(cam.eye()), fwd(cam.forward()),
          right(cam.right()), up(cam.up()), W(static_cast<float>(f.width)), H(static_cast<float>(f.height)),
          n(o.subset.empty() ? scene.glyphs.size() : o.subset.size()), stackSettings(hd ? prefs.slicing : prefs.navigation) {
        f.table = &t;
        f.counts.glyphs = n;
        // Per pose: the view direction in the glyph frame and up (orthographic: one per pose).
        poseDir.resize(t.rotations.size()), poseUp.resize(t.rotations.size());
        for (std::size_t r = 0; r < t.rotations.size(); ++r) {
            const glm::mat3 inv = glm::transpose(t.rotations[r]);
            poseDir[r] = glm::normalize(inv * fwd);
            poseUp[r] = glm::normalize(inv * up);
        }
        // Orthographic impostors: one slot per (shape, pose, size), looked up in a table (writeItems()).
        denseSize = t.shapes.size() * t.rotations.size() * kImpostorSizes.size();
        useDense = ortho && denseSize <= (std::size_t{1} << 16);
    }

    void cull();
    void order();
    void budget();
    void writeItems();
    void makeMissing();
    void finish();

private:
    FrameList& f;
    const Scene& scene;
    const Camera& cam;
    GlyphResources& res;
    const FrameOptions& o;
    const GlyphTable& t;
    const ScenePreferences& prefs;
    const LevelOfDetail& lod;
    const bool hd, ortho;
    const glm::vec3 eye, fwd, right, up;
    const float W, H;
    const std::size_t n;
    const SliceSettings& stackSettings;
    std::vector<glm::vec3> poseDir, poseUp;
    std::size_t denseSize = 0;
    bool useDense = false;

    // The per-glyph working arrays stay allocated from frame to frame (no page faults per frame): this
    // thread's, through references, so that the parallel bodies, run on any thread, use them.
    struct Work {
        std::vector<Candidate> cand, sorted;
        std::vector<std::uint32_t> keys, order, sortKeys;
        std::vector<std::uint64_t> scratch;
        std::vector<std::uint8_t> visible;
    };
    static Work& work() {
        thread_local Work w;
        return w;
    }
    Work& w = work();
    std::size_t sliced = 0;     // visible glyphs drawn from slices (stacks or volumes)
    bool onlyDense = false;     // orthographic impostors only: items written straight from the candidates
    bool makeOtherAxes = false; // navigation: the other axes of the templates whose stacks are made
    Clock::time_point sliceStart;  // budget() to makeMissing(): FrameList::sliceSeconds

    // writeItems() -> makeMissing()
    static constexpr std::uint32_t kNoSlot = UINT32_MAX;
    std::unordered_map<ImpostorId, std::uint32_t, BytesHash<ImpostorId>> impostorIndex;
    std::unordered_map<StackId, std::uint32_t, BytesHash<StackId>> stackIndex;
    std::vector<GlyphResources::ImpostorJob> impostorJobs;
    std::vector<std::uint32_t> impostorJobSlot;  // f.impostors index of each job
    std::vector<GlyphResources::StackJob> stackJobs;
    std::vector<std::uint32_t> stackJobSlot;  // f.stacks index of each job; kNoSlot: made for later frames
    std::unordered_map<StackId, std::size_t, BytesHash<StackId>> queuedAxes;  // navigation axes queued with no slot: their job
    std::vector<std::array<std::int16_t, 3>> poseDirKey, poseUpKey;
    std::vector<std::uint32_t> dense;

    glm::vec3 glyphDirection(const GlyphPlace& g) const {
        return ortho ? poseDir[g.rotation] : glm::normalize(glm::transpose(t.rotations[g.rotation]) * (g.centre - eye));
    }
    // The direction an HD stack is sliced for: the glyph's view, snapped as finely as its size on screen
    // needs (GlyphResources::stackDirectionSteps), so that neighbours and consecutive frames share it.
    glm::vec3 stackDirection(const Candidate& c, const GlyphPlace& g) const {
        const glm::vec3 view = glyphDirection(g);
        return GlyphResources::hdDirection(view, GlyphResources::stackDirectionSteps(2.0f * c.scale * supportExtent(view), prefs.slicing.planes));
    }
    void chooseLevel(Candidate& c, const GlyphPlace& g, float side) const;
    std::uint32_t impostorSlot(std::uint32_t shape, std::uint32_t rotation, const glm::vec3& centre, int level);
    void queueOtherAxes(const TemplateSlices& ts, std::uint32_t shape, int made, int level);
    void writeDenseImpostors();
    FrameItem slicedItem(const Candidate& c);
};

// The level of detail of a visible glyph whose cube is `side` pixels wide, too large for an impostor
// (cull() makes those).
void FrameBuilder::chooseLevel(Candidate& c, const GlyphPlace& g, float side) const {
    if (hd) {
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
}

// 1. Cull and choose each glyph's level of detail (parallel).
void FrameBuilder::cull() {
    w.cand.resize(n);  // each visible one written whole below; the others are not read
    w.keys.resize(n);
    w.visible.resize(n);
    // What the loop reads, as locals: the compiler need not load them again after every store.
    Candidate* const cand = w.cand.data();
    std::uint32_t* const keys = w.keys.data();
    std::uint8_t* const visible = w.visible.data();
    const GlyphPlace* const places = t.places.data();
    const std::size_t* const subset = o.subset.empty() ? nullptr : o.subset.data();
    const glm::vec3 e = eye, forward = fwd, r = right, u = up;
    const float width = W, height = H, orthoPixels = 0.5f * H / cam.halfHeight(), perspective = cam.perspectiveScale();
    const float shiftX = cam.screenShift * 0.5f * H, shiftY = cam.screenShiftY * 0.5f * H;
    const bool orthographic = ortho;
    const float impostorPixels = lod.impostorPixels;  // 0: none
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8192), [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const auto gi = static_cast<std::uint32_t>(subset ? subset[i] : i);
            const GlyphPlace& g = places[gi];
            if (!(g.halfSize > 0.0f)) {  // not drawn (GlyphInstance::opacity 0)
                visible[i] = 0;
                continue;
            }
            const glm::vec3 rel = g.centre - e;
            const float depth = glm::dot(rel, forward);
            const float sphere = g.halfSize * kSqrt3;
            float ppu = orthoPixels, grow = 1.0f;
            if (!orthographic) {
                // Wholly in front of the eye, or not drawn (a glyph reaching behind it has no projection).
                if (!(depth > sphere * 1.001f + 1e-5f)) {
                    visible[i] = 0;
                    continue;
                }
                ppu = 0.5f * height / (depth * perspective);
                grow = 1.0f / std::sqrt(1.0f - (sphere / depth) * (sphere / depth));
            }
            Candidate c;
            c.glyph = gi;
            c.x = 0.5f * width + glm::dot(rel, r) * ppu + shiftX;
            c.y = 0.5f * height - glm::dot(rel, u) * ppu - shiftY;
            c.radius = sphere * ppu * grow;
            c.scale = g.halfSize * ppu;
            if (!(c.x + c.radius >= 0.0f && c.x - c.radius <= width && c.y + c.radius >= 0.0f && c.y - c.radius <= height)) {
                visible[i] = 0;  // NaN positions too
                continue;
            }
            visible[i] = 1;
            const float side = 2.0f * g.halfSize * ppu;  // the glyph's cube, pixels
            if (side < impostorPixels) {  // far: an impostor (the common case, without a call)
                if (o.clip && !o.clip->contains(g.centre)) {
                    visible[i] = 0;  // another box's to draw
                    continue;
                }
                c.kind = DrawKind::Impostor;
                c.level = sizeIndex(impostorSizeFor(side));
                c.dense = static_cast<std::uint32_t>((static_cast<std::size_t>(g.shape) * t.rotations.size() + g.rotation) * kImpostorSizes.size() + c.level);
            } else {
                chooseLevel(c, g, side);
            }
            keys[i] = orderedBits(-(orthographic ? depth : glm::length(rel)));
            cand[i] = c;
        }
    });
}

// 2. The visible ones, back to front (stable: equal depths keep the glyph order). First in glyph
// order with their keys, chunk by chunk in parallel: each chunk's count, then each chunk writes
// from where the chunks before it end.
void FrameBuilder::order() {
    std::vector<Candidate>&cand = w.cand, &sorted = w.sorted;
    std::vector<std::uint32_t>&keys = w.keys, &order = w.order, &sortKeys = w.sortKeys;
    const std::vector<std::uint8_t>& visible = w.visible;
    constexpr std::size_t kChunk = 32768;
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    std::vector<std::size_t> chunkVisible(chunks + 1, 0), chunkSliced(chunks, 0);
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
        std::size_t count = 0, slicedHere = 0;
        for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i)
            if (visible[i]) ++count, slicedHere += cand[i].kind != DrawKind::Impostor;
        chunkVisible[c + 1] = count, chunkSliced[c] = slicedHere;
    });
    for (std::size_t c = 0; c < chunks; ++c) chunkVisible[c + 1] += chunkVisible[c], sliced += chunkSliced[c];
    order.resize(chunkVisible[chunks]);
    sortKeys.resize(order.size());
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
        std::size_t k = chunkVisible[c];
        for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i)
            if (visible[i]) order[k] = static_cast<std::uint32_t>(i), sortKeys[k] = keys[i], ++k;
    });
    f.counts.culled = n - order.size();
    radixSort(sortKeys, order, w.scratch);
    // The candidates in that order, so that what follows reads them one after another; a frame of
    // orthographic impostors only reads each once, straight from where it is (writeDenseImpostors()).
    onlyDense = useDense && sliced == 0;
    sorted.resize(onlyDense ? 0 : order.size());
    if (!onlyDense) tbb::parallel_for(tbb::blocked_range<std::size_t>(0, order.size(), 16384), [&](const tbb::blocked_range<std::size_t>& r) {
        // Reads at random: asked for a few ahead, so that several are on their way at once.
        constexpr std::size_t kAhead = 16;
        for (std::size_t k = r.begin(); k != r.end(); ++k) {
            if (k + kAhead < r.end()) __builtin_prefetch(&cand[order[k + kAhead]]);
            sorted[k] = cand[order[k]];
        }
    });
}

// 3. The stacks this frame will make, checked against the memory budget before any template or
// shading volume is made for them (a refused frame costs next to nothing; with none, the check still
// weighs what the process holds).
void FrameBuilder::budget() {
    sliceStart = Clock::now();
    std::vector<GlyphResources::StackJob> estimate, otherAxes;
    std::unordered_map<StackId, std::uint8_t, BytesHash<StackId>> counted;
    for (const Candidate& c : w.sorted) {
        if (sliced == 0) break;
        if (c.kind != DrawKind::Stack) continue;
        const GlyphPlace& g = t.places[c.glyph];
        if (hd) {
            const glm::vec3 dir = stackDirection(c, g);
            if (o.shareSlices) {
                StackId id{};
                id.shape = g.shape, id.dir = GlyphResources::directionKey(dir, GlyphResources::kHdDirectionSteps);
                if (!counted.try_emplace(id, 0).second || res.findHdStack(t.shapes[g.shape], dir, stackSettings)) continue;
            }
            estimate.push_back({nullptr, dir, -1, 0, nullptr});
        } else {
            StackId id{};
            id.shape = g.shape, id.dir = {static_cast<std::int16_t>(c.axis & 3), static_cast<std::int16_t>(c.level), 0};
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
    if (sliced > 0) {
        std::vector<TemplateKey> needed;
        std::vector<std::uint8_t> seen(t.shapes.size(), 0);
        for (const Candidate& c : w.sorted) {
            const std::uint32_t s = t.places[c.glyph].shape;
            if (c.kind != DrawKind::Impostor && !seen[s]) seen[s] = 1, needed.push_back(t.shapes[s]);
        }
        res.prepareTemplates(needed);
    }
}

// Navigation: a template's other axes at the level of a stack being made, so that a view turning past
// 45 degrees finds them made (orbiting would stall on the first frame that needs one). They fill no
// slot of this frame; a later glyph of the frame that needs one takes its job over.
void FrameBuilder::queueOtherAxes(const TemplateSlices& ts, std::uint32_t shape, int made, int level) {
    for (int axis = 0; axis < 3; ++axis) {
        const StackId other{shape, {static_cast<std::int16_t>(axis), static_cast<std::int16_t>(level), 0}};
        if (axis == made || stackIndex.contains(other) || queuedAxes.contains(other) || res.findAxisStack(ts, axis, level, stackSettings))
            continue;
        queuedAxes.emplace(other, stackJobs.size());
        stackJobs.push_back({&ts, glm::vec3(0.0f), axis, level, nullptr});
        stackJobSlot.push_back(kNoSlot);
    }
}

// The impostor of a glyph: orthographic, every glyph of a pose sees the same view, so the slot is
// looked up by (shape, pose, size) in a table; perspective, by the glyph's own quantized view.
std::uint32_t FrameBuilder::impostorSlot(std::uint32_t shape, std::uint32_t rotation, const glm::vec3& centre, int level) {
    const float impostorSteps = ortho ? kImpostorStepsOrthographic : kImpostorStepsPerspective;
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
        key.shading = hd ? prefs.slicing.shading : Shading::None;
        const Impostor* found = res.findImpostor(key);
        f.impostors.push_back(found);
        if (!found) {
            impostorJobs.push_back({key, GlyphResources::keyDirection(id.dir), GlyphResources::keyDirection(id.up), nullptr});
            impostorJobSlot.push_back(it->second);
        }
    }
    return it->second;
}

// Orthographic impostors: their table's slots first, then their items, in parallel. Slots are made
// in compositing order, as the items one by one would make them; in a frame of these impostors only,
// in the order of their (shape, pose, size) cells (the cells in use marked in glyph order).
void FrameBuilder::writeDenseImpostors() {
    const std::vector<Candidate>&cand = w.cand, &sorted = w.sorted;
    const std::vector<std::uint32_t>& order = w.order;
    if (onlyDense) {
        std::vector<std::uint8_t> used(denseSize, 0);
        constexpr std::size_t kMarkChunk = 65536;
        const std::size_t markChunks = (n + kMarkChunk - 1) / kMarkChunk;
        std::vector<std::vector<std::uint32_t>> cellsOf(markChunks);  // per chunk: its cells, once each
        tbb::parallel_for(std::size_t{0}, markChunks, [&](std::size_t m) {
            std::vector<std::uint8_t> mine(denseSize, 0);
            for (std::size_t i = m * kMarkChunk; i < std::min(n, (m + 1) * kMarkChunk); ++i)
                if (w.visible[i] && !mine[cand[i].dense]) mine[cand[i].dense] = 1, cellsOf[m].push_back(cand[i].dense);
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

// The item of a glyph drawn from slices (or a perspective impostor), its stack or volume found or queued.
FrameItem FrameBuilder::slicedItem(const Candidate& c) {
    const GlyphPlace& g = t.places[c.glyph];
    FrameItem item;
    item.glyph = c.glyph;
    item.kind = c.kind;
    item.x = c.x, item.y = c.y, item.radius = c.radius, item.scale = c.scale;
    if (c.kind == DrawKind::Impostor) {
        item.resource = impostorSlot(g.shape, g.rotation, g.centre, c.level);
        ++f.counts.impostors;
        return item;
    }
    if (c.kind == DrawKind::Volume) {
        const glm::vec3 dir = GlyphResources::hdDirection(glyphDirection(g));
        item.resource = static_cast<std::uint32_t>(f.volumes.size());
        f.volumes.push_back({res.templateAt(t.shapes[g.shape]).shading.get(), dir, c.level, std::max(1, prefs.slicing.slabSamples), prefs.slicing.shading});
        ++f.counts.volumes;
        return item;
    }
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
    ++f.counts.stacks;
    if (hd && !o.shareSlices) {
        item.resource = static_cast<std::uint32_t>(f.stacks.size());
        f.stacks.push_back(nullptr);
        stackJobs.push_back({&ts, dir, -1, 0, nullptr});
        stackJobSlot.push_back(item.resource);
        return item;
    }
    auto [it, added] = stackIndex.try_emplace(id, static_cast<std::uint32_t>(f.stacks.size()));
    if (added) {
        const SliceStack* found = hd ? res.findHdStack(ts.glyph->key, dir, stackSettings) : res.findAxisStack(ts, c.axis & 3, c.level, stackSettings);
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
    item.resource = it->second;
    return item;
}

// 4. Every item with what it draws from (found, or queued for makeMissing()).
void FrameBuilder::writeItems() {
    const float impostorSteps = ortho ? kImpostorStepsOrthographic : kImpostorStepsPerspective;
    f.items.resize(w.order.size());
    poseDirKey.resize(t.rotations.size()), poseUpKey.resize(t.rotations.size());
    for (std::size_t r = 0; r < t.rotations.size(); ++r)
        poseDirKey[r] = GlyphResources::directionKey(poseDir[r], impostorSteps), poseUpKey[r] = GlyphResources::directionKey(poseUp[r], impostorSteps);
    dense.assign(useDense ? denseSize : 0, UINT32_MAX);
    if (useDense) writeDenseImpostors();
    // The other items one by one (with the dense table, only glyphs drawn from slices are left).
    const std::size_t oneByOne = onlyDense ? 0 : w.sorted.size();
    for (std::size_t k = 0; k < oneByOne; ++k) {
        const Candidate& c = w.sorted[k];
        if (useDense && c.kind == DrawKind::Impostor) continue;
        f.items[k] = slicedItem(c);
    }
}

// 5. What was missing, made (in parallel), and the slots waiting for it filled.
void FrameBuilder::makeMissing() {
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
}

// 6. Stacks with no polygon draw nothing; intersecting glyphs are interleaved; the planes counted.
void FrameBuilder::finish() {
    if (sliced == 0) return;
    std::erase_if(f.items, [&](const FrameItem& it) { return it.kind == DrawKind::Stack && f.stacks[it.resource]->polygons.empty(); });
    if (o.interleaveOverlaps) interleaveOverlaps(f, t, cam, o.maxOverlapPairs, o.maxInterleavedGlyphs);
    for (const FrameItem& it : f.items) {
        if (it.slice != FrameItem::kWhole) ++f.counts.planes;
        else if (it.kind == DrawKind::Stack) f.counts.planes += f.stacks[it.resource]->polygons.size();
        else if (it.kind == DrawKind::Volume) f.counts.planes += static_cast<std::size_t>(f.volumes[it.resource].planes);
    }
}

}  // namespace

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
    // The items are written over in place (each one whole), not constructed again each frame; a frame
    // that fails half-way is left with none.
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
    if (o.grid) buildOverlay(f, scene, res);  // scene/overlay/plot_overlay.h
    f.table = nullptr;
    if (!scene.type || scene.glyphs.empty() || width <= 0 || height <= 0) {
        f.items.clear();
    } else {
        res.beginFrame();
        FrameBuilder b(f, scene, cam, res, o);
        b.cull();
        b.order();
        b.budget();
        b.writeItems();
        b.makeMissing();
        b.finish();
    }
    itemsOnFailure.built = true;
    f.generation = res.generation();
    f.buildSeconds = since(start);
}

}  // namespace vol
