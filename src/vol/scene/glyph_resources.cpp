#include "vol/scene/glyph_resources.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <tuple>

#include <fmt/format.h>

#include "vol/base/limits.h"

namespace vol {

namespace {
constexpr float kDirectionSteps = 64.0f;  // view directions are snapped to a 1/64 lattice before slicing

std::tuple<int, int, int> directionKey(const glm::vec3& d) {
    return {static_cast<int>(std::lround(d.x * kDirectionSteps)), static_cast<int>(std::lround(d.y * kDirectionSteps)),
            static_cast<int>(std::lround(d.z * kDirectionSteps))};
}

glm::vec3 keyDirection(const std::tuple<int, int, int>& k) {
    return glm::normalize(glm::vec3(std::get<0>(k), std::get<1>(k), std::get<2>(k)));
}

// The memory the new stacks will hold, checked against the memory budget (--memory-budget, which
// counts what the process holds already) before any texel is allocated.
template <class PlanesOf>
void checkSliceMemory(std::size_t jobs, const PlanesOf& planesOf, const SliceSettings& st, RenderMode mode) {
    const double texels = static_cast<double>(st.textureSize) * static_cast<double>(st.textureSize);
    const double perPlane = texels * sizeof(SliceTexel) + sizeof(SlicePolygon) + sizeof(TexelBounds) + sizeof(SliceFootprint);
    double bytes = 0;
    int most = 0;
    for (std::size_t j = 0; j < jobs; ++j) {
        bytes += perPlane * planesOf(j);
        most = std::max(most, planesOf(j));
    }
    const bool nav = mode == RenderMode::Navigation;
    requireWithinMemoryBudget(bytes,
                              fmt::format("{} {} slice stacks of up to {} planes of {}x{} texels", jobs, nav ? "navigation" : "HD",
                                          most, st.textureSize, st.textureSize),
                              nav ? "lower --nav-planes or --nav-texture, or draw fewer glyphs"
                                  : "lower --planes or --texture, or draw fewer glyphs");
}

bool sameSettings(const SliceSettings& a, const SliceSettings& b) {
    return a.planes == b.planes && a.textureSize == b.textureSize && a.shading == b.shading && a.slabSamples == b.slabSamples;
}
}  // namespace

GlyphResources::GlyphResources(int resolution, int templateLevels) : templates_(resolution, templateLevels) { newGeneration(); }

void GlyphResources::newGeneration() {
    static std::atomic<std::uint64_t> counter{0};
    generation_ = ++counter;
}

const TemplateSlices& GlyphResources::templateOf(const GlyphType& type, const GlyphInstance& glyph) {
    const TemplateKey key = templates_.keyFor(type, type.shapeOf(glyph.values));
    {
        std::lock_guard lock(mutex_);
        if (auto it = slices_.find(key); it != slices_.end() && it->second.shading) return it->second;
    }
    auto t = templates_.get(key);
    auto shading = std::make_shared<const ShadingVolume>(std::shared_ptr<const LabelVolume>(t, &t->volume));
    std::lock_guard lock(mutex_);
    TemplateSlices& entry = slices_.try_emplace(key, TemplateSlices{t, nullptr, {}}).first->second;
    if (!entry.shading) entry.shading = std::move(shading);  // prepare() makes entries before their shading volumes
    return entry;
}

glm::vec3 GlyphResources::viewInGlyph(const Camera& camera, const Placement& placement) {
    const glm::vec3 world = camera.projection == Projection::Orthographic ? camera.forward()
                                                                          : glm::normalize(placement.centre - camera.eye());
    const glm::vec3 g = glm::normalize(glm::transpose(placement.rotation) * world);
    return keyDirection(directionKey(g));
}

int GlyphResources::navigationLevel(const Camera& camera, const Placement& placement, const ScenePreferences& prefs,
                                    int viewHeight) {
    const NavigationLod& lod = prefs.navigationLod;
    if (!lod.enabled || viewHeight <= 0 || lod.pixelsPerPlane <= 0.0f) return 0;
    // Half the image height in world units at the glyph's depth.
    float halfView = camera.halfHeight();
    if (camera.projection == Projection::Perspective) {
        const float depth = glm::dot(placement.centre - camera.eye(), camera.forward());
        if (depth <= 0.0f) return 0;
        halfView = depth * std::tan(0.5f * glm::radians(camera.fovY)) / camera.zoom;
    }
    const float pixels = placement.halfSize / halfView * static_cast<float>(viewHeight);  // the glyph's side on screen
    const float needed = std::max(pixels / lod.pixelsPerPlane, static_cast<float>(lod.minPlanes));
    int level = 0;
    while (level + 1 < NavigationLod::kLevels && static_cast<float>(navigationPlanes(prefs, level + 1)) >= needed) ++level;
    return level;
}

std::vector<GlyphResources::DrawStack> GlyphResources::prepare(const Scene& scene, const Camera& camera, RenderMode mode,
                                                               bool share, const Progress& progress, int viewHeight) {
    const std::size_t n = scene.glyphs.size();
    std::vector<DrawStack> out(n);
    if (n == 0 || !scene.type) return out;
    const GlyphType& type = *scene.type;
    // 1. Templates, built in parallel, then their shading volumes.
    std::vector<TemplateKey> keys(n);
    for (std::size_t g = 0; g < n; ++g) keys[g] = templates_.keyFor(type, type.shapeOf(scene.glyphs[g].values));
    templates_.prepare(keys);
    std::vector<std::size_t> firstOfKey;
    {
        std::map<TemplateKey, std::size_t> seen;
        for (std::size_t g = 0; g < n; ++g)
            if (seen.try_emplace(keys[g], g).second) firstOfKey.push_back(g);
    }
    // Their entries now; their shading volumes (the costly part) once the memory check below has passed.
    {
        std::lock_guard lock(mutex_);
        for (std::size_t g : firstOfKey) slices_.try_emplace(keys[g], TemplateSlices{templates_.get(keys[g]), nullptr, {}});
    }
    std::vector<const TemplateSlices*> glyphTemplate(n);
    for (std::size_t g = 0; g < n; ++g) glyphTemplate[g] = &slices_.at(keys[g]);

    // 2. Stacks: collect the distinct jobs, slice them in parallel (each slice is itself parallel).
    const SliceSettings& st = mode == RenderMode::Navigation ? scene.prefs.navigation : scene.prefs.slicing;
    if (mode == RenderMode::HighDetail && !sameSettings(st, hdSettings_)) {
        if (!hdStacks_.empty()) newGeneration();
        hdStacks_.clear();
        hdSettings_ = st;
    }
    if (mode == RenderMode::Navigation && !sameSettings(st, navSettings_)) {
        for (auto& [k, t] : slices_) t.axisStacks = {};
        navSettings_ = st;
        newGeneration();
    }
    struct Job {
        TemplateSlices* t;
        glm::vec3 dir;
        int axis;   // navigation: 0..2; high detail: -1
        int level;  // navigation: level of detail
        HdKey key;
        std::shared_ptr<const SliceStack> result;
    };
    std::vector<Job> jobs;
    std::vector<std::size_t> jobOf(n, SIZE_MAX);
    std::map<std::tuple<const TemplateSlices*, int, int>, std::size_t> navJobs;
    std::map<HdKey, std::size_t> hdJobs;
    for (std::size_t g = 0; g < n; ++g) {
        TemplateSlices* t = const_cast<TemplateSlices*>(glyphTemplate[g]);
        const Placement pl = placeGlyph(scene.glyphs[g], scene.prefs);
        const glm::vec3 dir = viewInGlyph(camera, pl);
        out[g].glyph = t;
        if (mode == RenderMode::Navigation) {
            const glm::vec3 a = glm::abs(dir);
            const int axis = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
            out[g].reversed = dir[axis] < 0.0f;
            const int level = navigationLevel(camera, pl, scene.prefs, viewHeight);
            if (const auto& stack = t->axisStacks[static_cast<std::size_t>(level)][static_cast<std::size_t>(axis)]) {
                out[g].stack = stack.get();
                continue;
            }
            auto [it, added] = navJobs.try_emplace({t, axis, level}, jobs.size());
            if (added) jobs.push_back({t, dir, axis, level, {}, nullptr});
            jobOf[g] = it->second;
            continue;
        }
        const auto dk = directionKey(dir);
        HdKey key{keys[g], std::get<0>(dk), std::get<1>(dk), std::get<2>(dk)};
        if (share) {
            if (auto it = hdStacks_.find(key); it != hdStacks_.end()) {
                out[g].stack = it->second.get();
                continue;
            }
            auto [it, added] = hdJobs.try_emplace(key, jobs.size());
            if (added) jobs.push_back({t, dir, -1, 0, key, nullptr});
            jobOf[g] = it->second;
        } else {
            jobOf[g] = jobs.size();
            jobs.push_back({t, dir, -1, 0, key, nullptr});
        }
    }
    checkSliceMemory(jobs.size(), [&](std::size_t j) { return jobs[j].axis >= 0 ? navigationPlanes(scene.prefs, jobs[j].level) : st.planes; },
                     st, mode);
    tbb::parallel_for(std::size_t{0}, firstOfKey.size(), [&](std::size_t i) { templateOf(type, scene.glyphs[firstOfKey[i]]); });
    std::atomic<std::size_t> done{0};
    // Unshared stacks of the previous view are dropped first: their memory is reused for the new ones.
    if (!share && mode == RenderMode::HighDetail && !unsharedStacks_.empty()) {
        unsharedStacks_.clear();
        newGeneration();
    }
    // Slice the jobs of one template together, so that its volume stays in the cache.
    std::vector<std::size_t> jobOrder(jobs.size());
    std::iota(jobOrder.begin(), jobOrder.end(), std::size_t{0});
    std::stable_sort(jobOrder.begin(), jobOrder.end(), [&](std::size_t a, std::size_t b) { return jobs[a].t < jobs[b].t; });
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t j) {
        Job& job = jobs[jobOrder[j]];
        SliceSettings levelSettings = st;
        levelSettings.planes = navigationPlanes(scene.prefs, job.level);
        job.result = std::make_shared<const SliceStack>(job.axis >= 0 ? axisStack(*job.t->shading, job.axis, levelSettings)
                                                                      : sliceVolume(*job.t->shading, job.dir, st));
        const std::size_t d = ++done;
        if (progress) progress(d, jobs.size());
    });
    for (Job& job : jobs) {
        if (job.axis >= 0) job.t->axisStacks[static_cast<std::size_t>(job.level)][static_cast<std::size_t>(job.axis)] = job.result;
        else if (share) hdStacks_[job.key] = job.result;
        else unsharedStacks_.push_back(job.result);
    }
    for (std::size_t g = 0; g < n; ++g)
        if (jobOf[g] != SIZE_MAX) out[g].stack = jobs[jobOf[g]].result.get();
    return out;
}

std::size_t GlyphResources::sliceBytes() const {
    std::size_t b = 0;
    for (const auto& [k, s] : hdStacks_) b += s->bytes();
    for (const auto& s : unsharedStacks_) b += s->bytes();
    for (const auto& [k, t] : slices_)
        for (const auto& level : t.axisStacks)
            for (const auto& s : level)
                if (s) b += s->bytes();
    return b;
}

void GlyphResources::clearSlices() {
    newGeneration();
    hdStacks_.clear();
    unsharedStacks_.clear();
}

void GlyphResources::clear() {
    clearSlices();  // bumps the generation
    slices_.clear();
    templates_.clear();
}

}  // namespace vol
