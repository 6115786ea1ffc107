#include "vol/glyphs/template_cache.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "vol/base/assert.h"
#include "vol/base/error.h"
#include "vol/base/limits.h"

namespace vol {

TemplateCache::TemplateCache(int d, int levels) : d_(d), levels_(levels) {
    VOL_ASSERT(levels >= 2 && levels <= 65535, "TemplateCache(): levels outside [2, 65535]");
    VOL_ASSERT(d >= kMinResolution && d <= kMaxResolution, "TemplateCache(): resolution outside [1, 1024]");
}

TemplateKey TemplateCache::keyFor(const GlyphType& type, const ShapeParams& params) const {
    auto q = [this](float v) {
        if (!(v >= 0.0f)) v = 0.0f;  // NaN too
        v = std::min(v, 1.0f);
        return static_cast<std::uint16_t>(std::lround(v * static_cast<float>(levels_ - 1)));
    };
    return {.type = &type, .d = d_, .shape = q(params.shape), .sand = q(params.sand), .levels = static_cast<std::uint16_t>(levels_)};
}

TemplateKey TemplateCache::coarser(const TemplateKey& key, int levels, int d) {
    TemplateKey k = key;
    k.d = d;
    if (key.levels > levels) {
        auto q = [&](std::uint16_t v) {
            return static_cast<std::uint16_t>(std::lround(static_cast<double>(v) * (levels - 1) / (key.levels - 1)));
        };
        k.shape = q(key.shape), k.sand = q(key.sand);
        k.levels = static_cast<std::uint16_t>(levels);
    }
    return k;
}

std::uint8_t GlyphTemplate::sampleNearest(float a, float b, float c) const {
    const int d = form.d;
    const float s = 0.5f * static_cast<float>(d);
    const float fi = std::floor((a + 1.0f) * s), fj = std::floor((b + 1.0f) * s), fk = std::floor((c + 1.0f) * s);
    if (!(fi >= 0.0f && fj >= 0.0f && fk >= 0.0f && fi < static_cast<float>(d) && fj < static_cast<float>(d) && fk < static_cast<float>(d)))
        return 0;  // NaN too
    return at(static_cast<int>(fi), static_cast<int>(fj), static_cast<int>(fk));
}

std::shared_ptr<const GlyphTemplate> TemplateCache::build(const TemplateKey& key) const {
    const float scale = 1.0f / static_cast<float>((key.levels >= 2 ? key.levels : levels_) - 1);
    ShapeParams p{.shape = key.shape * scale, .sand = key.sand * scale};
    ReducedForm form = key.type->reduce(p, key.d);
    std::shared_ptr<const RadiusTable> radii = form.symmetry == Symmetry::Revolution ? RadiusTable::get(key.d) : nullptr;
    return std::make_shared<const GlyphTemplate>(GlyphTemplate{key, p, std::move(form), std::move(radii)});
}

std::shared_ptr<const GlyphTemplate> TemplateCache::get(const TemplateKey& key) {
    {
        std::lock_guard lock(mutex_);
        if (auto it = templates_.find(key); it != templates_.end()) return it->second;
    }
    auto t = build(key);
    std::lock_guard lock(mutex_);
    return templates_.try_emplace(key, std::move(t)).first->second;
}

void TemplateCache::prepare(std::span<const TemplateKey> keys) {
    std::vector<TemplateKey> missing;
    {
        std::lock_guard lock(mutex_);
        for (const TemplateKey& k : keys)
            if (!templates_.contains(k)) missing.push_back(k);
    }
    std::sort(missing.begin(), missing.end());
    missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
    std::size_t bytes = stats().volumeBytes;
    int largest = 0;
    for (const TemplateKey& k : missing) {
        bytes += static_cast<std::size_t>(k.d) * static_cast<std::size_t>(k.d) * static_cast<std::size_t>(k.d);
        largest = std::max(largest, k.d);
    }
    if (bytes > kTemplateBudgetBytes)
        throw InputError(fmt::format("{} glyph templates of up to {}^3 voxels would need {:.1f} GiB, more than the {} GiB allowed; "
                                     "lower the volume resolution (-d) or the template levels (--levels)",
                                     stats().templates + missing.size(), largest, static_cast<double>(bytes) / double(1u << 30),
                                     kTemplateBudgetBytes >> 30));
    requireWithinMemoryBudget(static_cast<double>(bytes),
                              fmt::format("{} glyph templates of up to {}^3 voxels", stats().templates + missing.size(), largest),
                              "lower the volume resolution (-d) or the template levels (--levels)");
    std::vector<std::shared_ptr<const GlyphTemplate>> built(missing.size());
    tbb::parallel_for(std::size_t{0}, missing.size(), [&](std::size_t n) { built[n] = build(missing[n]); });
    std::lock_guard lock(mutex_);
    for (std::size_t n = 0; n < missing.size(); ++n) templates_.try_emplace(missing[n], std::move(built[n]));
}

TemplateStats TemplateCache::stats() const {
    std::lock_guard lock(mutex_);
    TemplateStats s;
    s.templates = templates_.size();
    std::set<const RadiusTable*> lookups;
    for (const auto& [k, t] : templates_) {
        s.reducedBytes += t->form.bytes();
        if (t->radii && lookups.insert(t->radii.get()).second) s.reducedBytes += t->radii->bytes();
        s.volumeBytes += static_cast<std::size_t>(t->dim()) * static_cast<std::size_t>(t->dim()) * static_cast<std::size_t>(t->dim());
    }
    return s;
}

void TemplateCache::clear() {
    std::lock_guard lock(mutex_);
    templates_.clear();
}

}  // namespace vol
