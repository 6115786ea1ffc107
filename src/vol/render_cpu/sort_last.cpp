#include "vol/render_cpu/sort_last.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "vol/base/assert.h"
#include "vol/scene/overlay/plot_overlay.h"

namespace vol {

KdSplit splitScene(const Scene& scene, GlyphResources& resources, int parts) {
    std::vector<glm::vec3> centres;
    std::vector<float> radii;
    if (scene.type && !scene.glyphs.empty()) {
        const GlyphTable& t = resources.table(scene);
        centres.reserve(t.places.size());
        radii.reserve(t.places.size());
        for (const GlyphPlace& p : t.places) {
            centres.push_back(p.centre);
            // not drawn (opacity 0): in no part
            radii.push_back(p.halfSize > 0.0f ? p.halfSize * 1.7320508f : std::numeric_limits<float>::quiet_NaN());
        }
    }
    return splitGlyphs(centres, radii, parts);
}

namespace {

// The overlay alone (no glyphs): its lines, its sprites, or both.
void buildOverlayOnly(FrameList& over, const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height, bool lines,
                      bool sprites) {
    over = FrameList{};
    over.camera = camera;
    over.width = width;
    over.height = height;
    over.type = scene.type;
    over.resources = &resources;
    buildOverlay(over, scene, resources);
    if (!lines) over.lines.clear();
    if (!sprites) over.sprites.clear();
}

}  // namespace

void buildPartFrame(FrameList& frame, const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height,
                    const KdSplit& split, int part, const PartOptions& options) {
    VOL_ASSERT(part >= 0 && static_cast<std::size_t>(part) < split.parts(), "buildPartFrame: no such part");
    const std::vector<int> order = split.frontToBack(camera);
    const bool lines = options.grid && order.back() == part;  // under everything: the back-most part's
    const std::vector<std::size_t>& members = split.members[static_cast<std::size_t>(part)];
    if (members.empty()) {  // (an empty subset would mean every glyph)
        buildOverlayOnly(frame, scene, camera, resources, width, height, lines, false);
        return;
    }
    FrameOptions fo{.mode = options.mode, .volumeSlicing = options.volumeSlicing, .grid = lines,
                    .subset = members, .clip = split.boxes[static_cast<std::size_t>(part)], .progress = options.progress};
    buildFrameList(frame, scene, camera, resources, width, height, fo);
    frame.sprites.clear();  // drawn over the composite (drawOverlay)
}

FrameCounts drawPart(const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height, const KdSplit& split,
                     int part, const PartOptions& options, CpuTarget& target) {
    FrameList frame;
    buildPartFrame(frame, scene, camera, resources, width, height, split, part, options);
    target.resize(width, height);
    draw(frame, target);
    return frame.counts;
}

void drawOverlay(const Scene& scene, const Camera& camera, GlyphResources& resources, CpuTarget& target) {
    FrameList over;
    buildOverlayOnly(over, scene, camera, resources, target.width, target.height, false, true);
    draw(over, target);
}

void compositeUnder(CpuTarget& acc, const CpuTarget& behind) {
    VOL_ASSERT(acc.width == behind.width && acc.height == behind.height, "compositeUnder: sizes differ");
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, acc.pixels.size(), 16384), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) acc.pixels[i] += behind.pixels[i] * (1.0f - acc.pixels[i].a);
    });
}

}  // namespace vol
