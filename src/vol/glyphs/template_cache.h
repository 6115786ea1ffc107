#pragma once
// Glyph templates (seed 11.5, DESIGN 4): shape parameters quantized to K levels, so that every glyph
// with the same quantized shape shares one label volume. Memory grows with the number of distinct
// templates, never with the number of glyphs.
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "vol/glyphs/glyph_type.h"

namespace vol {

struct TemplateKey {
    const GlyphType* type = nullptr;
    int d = 0;                     // volume resolution
    std::uint16_t shape = 0;       // quantized level in [0, levels-1]
    std::uint16_t sand = 0;
    std::uint16_t levels = 0;      // K the levels count in (the cache's, or coarser: TemplateCache::coarser)
    auto operator<=>(const TemplateKey&) const = default;
};

/// A template is held in its type's reduced form (seed 11.2.1: the basic slice and, for solids of
/// revolution, the radius lookup shared by every template of its resolution), never as a d^3 label
/// volume: its voxels are read through the form (bit-exact with voxelize(), reduced_form_exact_test),
/// and the full volume is decoded only where one is built from it (the shading volume, the GPU upload).
struct GlyphTemplate {
    TemplateKey key;
    ShapeParams params;    // the dequantized parameters it was built from
    ReducedForm form;      // the shape, reduced
    std::shared_ptr<const RadiusTable> radii;  // Revolution: the lookup of resolution d

    int dim() const { return form.d; }
    std::uint8_t at(int i, int j, int k) const { return decodeVoxel(form, radii.get(), i, j, k); }
    /// Label of the voxel holding glyph point (a,b,c); 0 outside [-1,1]^3 (as LabelVolume::sampleNearest).
    std::uint8_t sampleNearest(float a, float b, float c) const;
    /// The whole label volume, decoded.
    LabelVolume volume() const { return decode(form); }
};

struct TemplateStats {
    std::size_t templates = 0;
    std::size_t reducedBytes = 0;  // the reduced forms held (their shared radius lookups counted once per resolution)
    std::size_t volumeBytes = 0;   // what the same templates would hold as d^3 label volumes
};

/// The most label-volume memory prepare() builds: beyond it, too many templates at too high a
/// resolution (e.g. --levels 1024 -d 256: up to a million 16 MiB volumes) are an input error, not
/// an out-of-memory kill.
inline constexpr std::size_t kTemplateBudgetBytes = std::size_t{4} << 30;

class TemplateCache {
public:
    /// levels: K >= 2 quantization levels per shape parameter (the preference "template levels").
    TemplateCache(int d, int levels);

    int dim() const { return d_; }
    int levels() const { return levels_; }
    /// The key a glyph of this type and these parameters maps to.
    TemplateKey keyFor(const GlyphType& type, const ShapeParams& params) const;
    /// The same shape with its levels requantized to at most `levels` (far glyphs need no finer shapes),
    /// at resolution d.
    static TemplateKey coarser(const TemplateKey& key, int levels, int d);
    /// The shared template for a key, voxelized on first use. Thread-safe.
    std::shared_ptr<const GlyphTemplate> get(const TemplateKey& key);
    /// Builds all missing templates for these keys in parallel.
    /// @throws InputError when they would hold more than kTemplateBudgetBytes of volumes.
    void prepare(std::span<const TemplateKey> keys);
    TemplateStats stats() const;
    void clear();

private:
    std::shared_ptr<const GlyphTemplate> build(const TemplateKey& key) const;

    int d_, levels_;
    mutable std::mutex mutex_;
    std::map<TemplateKey, std::shared_ptr<const GlyphTemplate>> templates_;
};

}  // namespace vol
