// The frame builder's item phases (DESIGN 10): each visible glyph's item written with the stack,
// impostor or volume it draws from, and what is missing made. The other phases: frame_list.cpp.
#include "vol/scene/frame/detail/frame_builder.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <numeric>

#include "vol/scene/overlay/plot_overlay.h"
#include "vol/slicing/shading/shading.h"

namespace vol::frame_detail {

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
        const TemplateSlices& ts = res.templateAt(t.shapes[g.shape]);
        const int slab = std::max(1, prefs.slicing.slabSamples);
        // Added planes (not the shader's slicing of every glyph) sample the formula where the type has one
        // and a voxel would cover more than a pixel (smaller, the voxels show no steps).
        const bool formula = prefs.lod.nearFormula && slab == 1 && c.level > prefs.slicing.planes && ts.glyph->key.type->sampledFromFormula() &&
                             2.0f * c.scale > static_cast<float>(ts.glyph->dim());
        f.volumes.push_back({ts.shading.get(), dir, c.level, slab, prefs.slicing.shading, formula ? ts.glyph.get() : nullptr});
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

}  // namespace vol::frame_detail
