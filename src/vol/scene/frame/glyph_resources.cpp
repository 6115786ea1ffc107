#include "vol/scene/frame/glyph_resources.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <cstring>
#include <tbb/blocked_range.h>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <tuple>
#include <unordered_map>

#include <fmt/format.h>

#include "vol/base/limits.h"

namespace vol {

namespace {
// What stack jobs will hold: bytes, the most planes of one, and whether any is a navigation stack.
struct StackEstimate {
    double bytes = 0;
    int most = 0;
    bool nav = false;
};
StackEstimate estimateStacks(std::span<const GlyphResources::StackJob> jobs, const SliceSettings& st, const ScenePreferences& prefs) {
    const double texels = static_cast<double>(st.textureSize) * static_cast<double>(st.textureSize);
    const double perPlane = texels * sizeof(SliceTexel) + sizeof(SlicePolygon) + sizeof(TexelBounds) + sizeof(SliceFootprint);
    StackEstimate e;
    for (const GlyphResources::StackJob& job : jobs) {
        const int planes = job.axis >= 0 ? GlyphResources::navigationPlanes(prefs, job.level) : st.planes;
        e.bytes += perPlane * planes;
        e.most = std::max(e.most, planes);
        e.nav = e.nav || job.axis >= 0;
    }
    return e;
}
}  // namespace

bool GlyphResources::stackMemoryFits(std::span<const StackJob> jobs, const SliceSettings& st, const ScenePreferences& prefs) {
    return withinMemoryBudget(estimateStacks(jobs, st, prefs).bytes);
}

// The memory the new stacks will hold, checked against the memory budget (--memory-budget, which
// counts what the process holds already) before any texel is allocated.
void GlyphResources::checkStackMemory(std::span<const StackJob> jobs, const SliceSettings& st, const ScenePreferences& prefs) {
    const auto [bytes, most, nav] = estimateStacks(jobs, st, prefs);
    requireWithinMemoryBudget(bytes,
                              fmt::format("{} {} slice stacks of up to {} planes of {}x{} texels", jobs.size(), nav ? "navigation" : "HD",
                                          most, st.textureSize, st.textureSize),
                              nav ? "lower --nav-planes or --nav-texture, or draw fewer glyphs"
                                  : "lower --planes or --texture, or draw fewer glyphs");
}

namespace {

bool sameSettings(const SliceSettings& a, const SliceSettings& b) {
    return a.planes == b.planes && a.textureSize == b.textureSize && a.shading == b.shading && a.slabSamples == b.slabSamples;
}

// A 64-bit hash of bytes: four interleaved FNV-1a lanes over 8-byte words (fast enough to run on every
// frame of a million glyphs), then the tail.
std::uint64_t hashBytes(std::uint64_t h, const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    constexpr std::uint64_t kPrime = 1099511628211ull;
    std::uint64_t lane[4] = {h, h ^ 0x9e3779b97f4a7c15ull, h ^ 0xc2b2ae3d27d4eb4full, h ^ 0x165667b19e3779f9ull};
    std::size_t i = 0;
    for (; i + 32 <= n; i += 32)
        for (int k = 0; k < 4; ++k) {
            std::uint64_t w;
            std::memcpy(&w, p + i + 8 * k, 8);
            lane[k] = (lane[k] ^ w) * kPrime;
        }
    h = lane[0] ^ (lane[1] * 3) ^ (lane[2] * 5) ^ (lane[3] * 7);
    for (; i < n; ++i) h = (h ^ p[i]) * kPrime;
    return h;
}

template <class T>
std::uint64_t hashValue(std::uint64_t h, const T& v) {
    return hashBytes(h, &v, sizeof v);
}

struct MatBits {
    std::array<std::uint32_t, 9> bits;
    bool operator==(const MatBits&) const = default;
};
struct MatBitsHash {
    std::size_t operator()(const MatBits& m) const { return static_cast<std::size_t>(hashBytes(0, m.bits.data(), sizeof m.bits)); }
};
}  // namespace

PackedPalette packPalette(const Palette& p, const std::array<float, 4>& params) {
    PackedPalette out{};
    out[0] = shading::encodePaletteParams(params);
    for (int m = 1; m <= kMaxMaterials; ++m) out[m] = packRgba(p[m].r, p[m].g, p[m].b, p[m].a);
    return out;
}

std::uint32_t texturedMaterials(const GlyphType& type) {
    std::uint32_t mask = 0;
    for (int m = 0; m <= kMaxMaterials; ++m)
        if (type.textured(static_cast<std::uint8_t>(m))) mask |= 1u << m;
    return mask;
}

Palette unpackPalette(const PackedPalette& packed) {
    Palette p{};
    for (int m = 1; m <= kMaxMaterials; ++m)
        p[m] = {channel(packed[m], 0), channel(packed[m], 1), channel(packed[m], 2), channel(packed[m], 3)};
    return p;
}

std::array<std::int16_t, 3> GlyphResources::directionKey(const glm::vec3& d, float steps) {
    return {static_cast<std::int16_t>(std::lround(d.x * steps)), static_cast<std::int16_t>(std::lround(d.y * steps)),
            static_cast<std::int16_t>(std::lround(d.z * steps))};
}

float GlyphResources::stackDirectionSteps(float extentPixels, int planes) {
    const float wanted = 1.74f * extentPixels / static_cast<float>(std::max(planes, 1));  // 0.87 / (0.5 px / spacing)
    float steps = kMinStackSteps;
    while (steps < kHdDirectionSteps && steps < wanted) steps *= 2.0f;
    return steps;
}

glm::vec3 GlyphResources::keyDirection(const std::array<std::int16_t, 3>& k) { return glm::normalize(glm::vec3(k[0], k[1], k[2])); }

GlyphResources::GlyphResources(int resolution, int templateLevels) : templates_(resolution, templateLevels) { newGeneration(); }

void GlyphResources::newGeneration() {
    static std::atomic<std::uint64_t> counter{0};
    generation_ = ++counter;
}

const TemplateSlices& GlyphResources::templateOf(const GlyphType& type, const GlyphInstance& glyph) {
    return templateAt(templates_.keyFor(type, type.shapeOf(glyph.values)));
}

const TemplateSlices* GlyphResources::findTemplate(const TemplateKey& key) const {
    std::lock_guard lock(mutex_);
    const auto it = slices_.find(key);
    return it == slices_.end() ? nullptr : &it->second;
}

const TemplateSlices& GlyphResources::templateAt(const TemplateKey& key) {
    {
        std::lock_guard lock(mutex_);
        if (auto it = slices_.find(key); it != slices_.end()) return it->second;
    }
    auto t = templates_.get(key);
    auto shading = std::make_shared<const ShadingVolume>(t->volume());
    std::lock_guard lock(mutex_);
    return slices_.try_emplace(key, TemplateSlices{t, shading, {}}).first->second;
}

void GlyphResources::prepareTemplates(std::span<const TemplateKey> keys) {
    std::vector<TemplateKey> missing;
    {
        std::lock_guard lock(mutex_);
        for (const TemplateKey& k : keys)
            if (!slices_.contains(k)) missing.push_back(k);
    }
    std::sort(missing.begin(), missing.end());
    missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
    if (missing.empty()) return;
    // The scene resolution's templates count against the template budget (TemplateCache::prepare).
    std::vector<TemplateKey> atScene;
    for (const TemplateKey& k : missing)
        if (k.d == templates_.dim()) atScene.push_back(k);
    templates_.prepare(atScene);
    tbb::parallel_for(std::size_t{0}, missing.size(), [&](std::size_t i) { templateAt(missing[i]); });
}

const GlyphTable& GlyphResources::table(const Scene& scene) {
    const ScenePreferences& p = scene.prefs;
    std::uint64_t h = 1469598103934665603ull;
    h = hashValue(h, scene.type);
    {
        // The glyphs (tens of megabytes for 10^6) in 1 MiB parts hashed in parallel, then the parts' hashes.
        const auto* bytes = reinterpret_cast<const unsigned char*>(scene.glyphs.data());
        const std::size_t size = scene.glyphs.size() * sizeof(GlyphInstance), part = std::size_t{1} << 20;
        std::vector<std::uint64_t> parts((size + part - 1) / part);
        tbb::parallel_for(std::size_t{0}, parts.size(), [&](std::size_t i) {
            parts[i] = hashBytes(i, bytes + i * part, std::min(part, size - i * part));
        });
        h = hashBytes(h, parts.data(), parts.size() * sizeof(std::uint64_t));
    }
    h = hashValue(h, scene.glyphs.size());
    h = hashValue(h, p.glyphSize);
    h = hashValue(h, p.poseLevels);
    h = hashValue(h, p.templateLevels);
    h = hashValue(h, p.resolution);
    h = hashValue(h, p.colours.mode);
    h = hashValue(h, p.colours.quantizeSteps);
    h = hashValue(h, p.colours.glassOpacity);
    h = hashValue(h, p.texturePattern);
    h = hashValue(h, p.topRight);
    h = hashBytes(h, p.colours.hues.data(), sizeof p.colours.hues);
    h = hashBytes(h, p.colours.categories.data(), sizeof p.colours.categories);
    h = hashBytes(h, scene.marks.data(), scene.marks.size());
    if (h == table_.hash && table_.places.size() == scene.glyphs.size()) return table_;
    GlyphTable t;
    t.hash = h;
    t.texturePattern = p.texturePattern;
    t.topRight = p.topRight;
    const std::size_t n = scene.glyphs.size();
    t.places.resize(n);
    t.palettes.resize(n);
    if (!scene.type) {
        table_ = std::move(t);
        return table_;
    }
    const GlyphType& type = *scene.type;
    std::vector<glm::mat3> rotation(n);
    std::vector<TemplateKey> shape(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t g = r.begin(); g != r.end(); ++g) {
            const GlyphInstance& gi = scene.glyphs[g];
            const Placement pl = placeGlyph(gi, p);
            t.places[g].centre = pl.centre;
            // A glyph of opacity 0 (a closed cluster's member) has no size: the frame list culls it.
            t.places[g].halfSize = gi.opacity > 0.0f ? pl.halfSize : 0.0f;
            rotation[g] = pl.rotation;
            shape[g] = templates_.keyFor(type, type.shapeOf(gi.values));
            Palette palette = type.palette(gi.values, p.colours);
            if (g < scene.marks.size() && (scene.marks[g] & kMarkDimmed)) palette = dimmed(palette);
            if (gi.opacity < 1.0f)
                for (Rgba& c : palette) c.a *= std::max(gi.opacity, 0.0f);
            t.palettes[g] = packPalette(palette, paletteParamValues(gi.values));
        }
    });
    // The distinct poses and shapes (most glyphs share a few: try the last one first).
    std::unordered_map<MatBits, std::uint32_t, MatBitsHash> rotations;
    std::map<TemplateKey, std::uint32_t> shapes;
    MatBits lastRotation{};
    std::uint32_t lastRotationIndex = UINT32_MAX, lastShapeIndex = UINT32_MAX;
    TemplateKey lastShape{};
    for (std::size_t g = 0; g < n; ++g) {
        MatBits bits;
        std::memcpy(bits.bits.data(), &rotation[g][0][0], sizeof bits.bits);
        if (lastRotationIndex == UINT32_MAX || !(bits == lastRotation)) {
            auto [it, added] = rotations.try_emplace(bits, static_cast<std::uint32_t>(t.rotations.size()));
            if (added) t.rotations.push_back(rotation[g]);
            lastRotation = bits;
            lastRotationIndex = it->second;
        }
        t.places[g].rotation = lastRotationIndex;
        if (lastShapeIndex == UINT32_MAX || !(shape[g] == lastShape)) {
            auto [it, added] = shapes.try_emplace(shape[g], static_cast<std::uint32_t>(t.shapes.size()));
            if (added) t.shapes.push_back(shape[g]);
            lastShape = shape[g];
            lastShapeIndex = it->second;
        }
        t.places[g].shape = lastShapeIndex;
        const GlyphInstance& gi = scene.glyphs[g];
        t.anySpecular = t.anySpecular || gi[Feature::Specular] > 0.0f;
        t.anyTexture = t.anyTexture || gi[Feature::Texture] > 0.0f;
    }
    t.texturedMask = texturedMaterials(type);
    table_ = std::move(t);
    return table_;
}

const SliceStack* GlyphResources::findHdStack(const TemplateKey& key, const glm::vec3& direction, const SliceSettings& settings) {
    if (!sameSettings(settings, hdSettings_)) {
        if (!hdStacks_.empty()) newGeneration();
        hdStacks_.clear();
        hdStackBytes_ = 0;
        hdSettings_ = settings;
    }
    const auto dk = directionKey(direction, kHdDirectionSteps);
    auto it = hdStacks_.find(HdKey{key, dk[0], dk[1], dk[2]});
    if (it == hdStacks_.end()) return nullptr;
    it->second.usedInFrame = frame_;
    return it->second.stack.get();
}

const SliceStack* GlyphResources::findAxisStack(const TemplateSlices& t, int axis, int level, const SliceSettings& settings) {
    if (!sameSettings(settings, navSettings_)) {
        for (auto& [k, s] : slices_) s.axisStacks = {};
        navSettings_ = settings;
        newGeneration();
    }
    return t.axisStacks[static_cast<std::size_t>(level)][static_cast<std::size_t>(axis)].get();
}

void GlyphResources::makeStacks(std::span<StackJob> jobs, const SliceSettings& settings, const ScenePreferences& prefs,
                                const Progress& progress, bool shared) {
    if (!shared && !unsharedStacks_.empty()) {  // their memory is reused for the new ones
        unsharedStacks_.clear();
        newGeneration();
    }
    checkStackMemory(jobs, settings, prefs);
    std::vector<std::shared_ptr<const SliceStack>> made(jobs.size());
    std::atomic<std::size_t> done{0};
    // The jobs of one template together, so that its volume stays in the cache.
    std::vector<std::size_t> order(jobs.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return jobs[a].glyph < jobs[b].glyph; });
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t j) {
        const StackJob& job = jobs[order[j]];
        SliceSettings levelSettings = settings;
        levelSettings.planes = navigationPlanes(prefs, job.level);
        made[order[j]] = std::make_shared<const SliceStack>(job.axis >= 0 ? axisStack(*job.glyph->shading, job.axis, levelSettings)
                                                                          : sliceVolume(*job.glyph->shading, job.direction, settings));
        const std::size_t d = ++done;
        if (progress) progress(d, jobs.size());
    });
    std::lock_guard lock(mutex_);
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        StackJob& job = jobs[j];
        job.result = made[j].get();
        if (!shared) {
            unsharedStacks_.push_back(made[j]);
        } else if (job.axis >= 0) {
            const_cast<TemplateSlices*>(job.glyph)->axisStacks[static_cast<std::size_t>(job.level)][static_cast<std::size_t>(job.axis)] =
                made[j];
        } else {
            const auto dk = directionKey(job.direction, kHdDirectionSteps);
            HeldStack& held = hdStacks_[HdKey{job.glyph->glyph->key, dk[0], dk[1], dk[2]}];
            if (held.stack) hdStackBytes_ -= held.stack->bytes();
            held = {made[j], frame_};
            hdStackBytes_ += made[j]->bytes();
        }
    }
}

const Impostor* GlyphResources::findImpostor(const ImpostorKey& key) {
    std::lock_guard lock(mutex_);
    auto it = impostors_.find(key);
    return it == impostors_.end() ? nullptr : it->second.get();
}

namespace {
constexpr std::size_t kImpostorBudget = std::size_t{256} << 20;  // beyond it, the cache starts afresh
}

void GlyphResources::beginFrame() {
    std::lock_guard lock(mutex_);
    ++frame_;
    if (hdStackBytes_ > hdStackBudget_) {
        // The stacks the last frame did not draw go (their addresses may be reused: a new generation).
        const std::size_t before = hdStacks_.size();
        std::erase_if(hdStacks_, [&](const auto& kv) {
            if (kv.second.usedInFrame + 1 >= frame_) return false;
            hdStackBytes_ -= kv.second.stack->bytes();
            return true;
        });
        if (hdStacks_.size() != before) newGeneration();
    }
    if (impostorBytes_ <= kImpostorBudget) return;
    impostors_.clear();
    impostorBytes_ = 0;
    newGeneration();
}

void GlyphResources::makeImpostors(std::span<ImpostorJob> jobs) {
    std::vector<TemplateKey> keys;
    keys.reserve(jobs.size());
    for (const ImpostorJob& j : jobs) keys.push_back(j.key.shape);
    prepareTemplates(keys);
    std::vector<std::shared_ptr<const Impostor>> made(jobs.size());
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t i) {
        const ImpostorJob& j = jobs[i];
        made[i] = std::make_shared<const Impostor>(
            makeImpostor(*templateAt(j.key.shape).shading, j.direction, j.up, kImpostorSizes[j.key.size], j.key.shading));
    });
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        auto [it, added] = impostors_.try_emplace(jobs[i].key, made[i]);
        if (added) impostorBytes_ += made[i]->bytes();
        jobs[i].result = it->second.get();
    }
}

std::size_t GlyphResources::impostorBytes() const { return impostorBytes_; }

std::size_t GlyphResources::templateBytes() const {
    std::lock_guard lock(mutex_);
    std::size_t b = 0;
    for (const auto& [k, t] : slices_) b += t.glyph->form.bytes() + t.shading->bytes();
    return b;
}

std::size_t GlyphResources::unsharedTemplateBytes() const {
    std::lock_guard lock(mutex_);
    std::size_t b = 0;
    for (const auto& [k, t] : slices_) {
        const auto d = static_cast<std::size_t>(t.glyph->dim());
        b += d * d * d + t.shading->denseBytes();
    }
    return b;
}

glm::vec3 GlyphResources::viewInGlyph(const Camera& camera, const Placement& placement) {
    const glm::vec3 world = camera.projection == Projection::Orthographic ? camera.forward()
                                                                          : glm::normalize(placement.centre - camera.eye());
    const glm::vec3 g = glm::normalize(glm::transpose(placement.rotation) * world);
    return hdDirection(g);
}

int GlyphResources::navigationLevel(const Camera& camera, const Placement& placement, const ScenePreferences& prefs,
                                    int viewHeight) {
    const NavigationLod& lod = prefs.navigationLod;
    if (!lod.enabled || viewHeight <= 0 || lod.pixelsPerPlane <= 0.0f) return 0;
    // Half the image height in world units at the glyph's depth.
    const float depth = glm::dot(placement.centre - camera.eye(), camera.forward());
    if (camera.projection == Projection::Perspective && depth <= 0.0f) return 0;
    const float halfView = camera.halfViewAt(depth);
    return navigationLevel(placement.halfSize / halfView * static_cast<float>(viewHeight), prefs);  // the glyph's side on screen
}

int GlyphResources::navigationLevel(float side, const ScenePreferences& prefs) {
    const NavigationLod& lod = prefs.navigationLod;
    if (!lod.enabled || lod.pixelsPerPlane <= 0.0f) return 0;
    const float needed = std::max(side / lod.pixelsPerPlane, static_cast<float>(lod.minPlanes));
    int level = 0;
    while (level + 1 < NavigationLod::kLevels && static_cast<float>(navigationPlanes(prefs, level + 1)) >= needed) ++level;
    return level;
}

std::size_t GlyphResources::sliceBytes() const {
    std::size_t b = 0;
    b += hdStackBytes_;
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
    hdStackBytes_ = 0;
    unsharedStacks_.clear();
}

void GlyphResources::clear() {
    clearSlices();  // bumps the generation
    impostors_.clear();
    impostorBytes_ = 0;
    table_ = {};
    slices_.clear();
    templates_.clear();
}

}  // namespace vol
