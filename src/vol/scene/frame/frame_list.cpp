#include "vol/scene/frame/frame_list.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <numeric>

#include "vol/scene/frame/depth_sort.h"
#include "vol/scene/frame/detail/frame_builder.h"
#include "vol/scene/frame/frame_interleave.h"
#include "vol/scene/overlay/plot_overlay.h"
#include "vol/slicing/shading/shading.h"
#include "vol/slicing/slice_plane.h"

namespace vol {

std::vector<float> volumePlaneOffsets(const glm::vec3& n, int planes) {
    std::vector<float> kept;
    for (float t : planeOffsets(n, planes))
        if (cutCube(n, t).count >= 3) kept.push_back(t);
    return kept;
}

float formulaSurfaceReach(const VolumeDraw& v) {
    return std::max(2.0f / static_cast<float>(v.volume->dim()), 2.0f * supportExtent(v.direction) / static_cast<float>(std::max(1, v.planes)));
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

namespace frame_detail {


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
    const float width = W, glyphRight = static_cast<float>(f.glyphRight), height = H, orthoPixels = 0.5f * H / cam.halfHeight(), perspective = cam.perspectiveScale();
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
            if (!(c.x + c.radius >= 0.0f && c.x - c.radius <= glyphRight && c.y + c.radius >= 0.0f && c.y - c.radius <= height)) {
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

}  // namespace frame_detail

using frame_detail::Clock;
using frame_detail::FrameBuilder;
using frame_detail::since;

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
    f.glyphRight = std::clamp(o.glyphRight ? *o.glyphRight : glyphAreaRight(scene, width, height), 0, std::max(0, width));
    f.backdrop = backdropOf(scene.prefs);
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
