#pragma once
// What renderers draw glyphs from: the shared templates, their shading volumes, their navigation
// stacks and their view-aligned slice stacks. Slices are made once per (template, pose level,
// view direction) and shared by every glyph that uses them (DESIGN 5); with sharing off (for
// benchmarks) every glyph is sliced on its own.
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <tuple>
#include <vector>

#include "vol/glyphs/template_cache.h"
#include "vol/scene/camera.h"
#include "vol/scene/scene.h"

namespace vol {

struct TemplateSlices {
    std::shared_ptr<const GlyphTemplate> glyph;
    std::shared_ptr<const ShadingVolume> shading;
    // Navigation stacks, built on demand: [LOD level][axis]; level l has navigation.planes >> l planes.
    std::array<std::array<std::shared_ptr<const SliceStack>, 3>, NavigationLod::kLevels> axisStacks;
};

/// Progress callback: (done, total) units of work.
using Progress = std::function<void(std::size_t, std::size_t)>;

class GlyphResources {
public:
    GlyphResources(int resolution, int templateLevels);

    TemplateCache& templates() { return templates_; }
    /// The template (with its shading volume) of a glyph.
    const TemplateSlices& templateOf(const GlyphType& type, const GlyphInstance& glyph);

    /// The view direction a glyph sees, in its own frame, quantized so that glyphs share slices.
    static glm::vec3 viewInGlyph(const Camera& camera, const Placement& placement);

    /// Makes sure the slices each glyph needs exist; returns, per glyph, the stack to draw.
    /// HighDetail: view-aligned stacks, shared per (template, pose, direction) unless share is false.
    /// Navigation: the axis stack nearest the view direction (drawn reversed when `reversed`), with the
    /// planes of the glyph's level of detail for an image `viewHeight` pixels high (0: full detail).
    struct DrawStack {
        const SliceStack* stack = nullptr;
        bool reversed = false;
        const TemplateSlices* glyph = nullptr;
    };
    std::vector<DrawStack> prepare(const Scene& scene, const Camera& camera, RenderMode mode, bool share = true,
                                   const Progress& progress = {}, int viewHeight = 0);

    /// The navigation level of detail of a glyph (0 = navigation.planes planes, l = planes >> l) for an
    /// image `viewHeight` pixels high.
    static int navigationLevel(const Camera& camera, const Placement& placement, const ScenePreferences& prefs, int viewHeight);
    /// Planes of a navigation level.
    static int navigationPlanes(const ScenePreferences& prefs, int level) { return std::max(1, prefs.navigation.planes >> level); }

    std::size_t sliceStackCount() const { return hdStacks_.size() + unsharedStacks_.size(); }
    std::size_t sliceBytes() const;
    /// Drops the view-aligned stacks (after the view changed a lot, or the mapping changed).
    void clearSlices();
    void clear();
    /// Changes whenever stacks are dropped, and is unique across all GlyphResources of the process, so a
    /// renderer caching by stack address (GPU textures) knows when an address may have been reused.
    std::uint64_t generation() const { return generation_; }

private:
    using HdKey = std::tuple<TemplateKey, int, int, int>;  // template, quantized direction
    TemplateCache templates_;
    std::mutex mutex_;
    std::map<TemplateKey, TemplateSlices> slices_;
    std::map<HdKey, std::shared_ptr<const SliceStack>> hdStacks_;
    std::vector<std::shared_ptr<const SliceStack>> unsharedStacks_;
    SliceSettings hdSettings_{}, navSettings_{};  // what the cached stacks were made with
    std::uint64_t generation_;
    void newGeneration();
};

}  // namespace vol
