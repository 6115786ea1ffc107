#include "vol/glyphs/template_cache.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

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
    return {.type = &type, .d = d_, .shape = q(params.shape), .sand = q(params.sand)};
}

std::shared_ptr<const GlyphTemplate> TemplateCache::build(const TemplateKey& key) const {
    const float scale = 1.0f / static_cast<float>(levels_ - 1);
    ShapeParams p{.shape = key.shape * scale, .sand = key.sand * scale};
    return std::make_shared<const GlyphTemplate>(GlyphTemplate{key, p, key.type->voxelize(p, key.d)});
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
    const std::size_t voxels = static_cast<std::size_t>(d_) * static_cast<std::size_t>(d_) * static_cast<std::size_t>(d_);
    const std::size_t total = stats().templates + missing.size();
    if (total > kTemplateBudgetBytes / voxels)
        throw InputError(fmt::format("{} glyph templates of {}^3 voxels would need {:.1f} GiB, more than the {} GiB allowed; "
                                     "lower the volume resolution (-d) or the template levels (--levels)",
                                     total, d_, static_cast<double>(total) * static_cast<double>(voxels) / double(1u << 30),
                                     kTemplateBudgetBytes >> 30));
    requireWithinMemoryBudget(static_cast<double>(total) * static_cast<double>(voxels),
                              fmt::format("{} glyph templates of {}^3 voxels", total, d_),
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
    for (const auto& [k, t] : templates_) s.volumeBytes += t->volume.bytes();
    return s;
}

void TemplateCache::clear() {
    std::lock_guard lock(mutex_);
    templates_.clear();
}

}  // namespace vol
