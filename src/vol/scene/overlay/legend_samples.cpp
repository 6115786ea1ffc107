#include "vol/scene/overlay/legend_samples.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "vol/mapping/mapping.h"
#include "vol/scene/frame/impostor.h"
#include "vol/scene/frame/impostor_compositor.h"
#include "vol/scene/overlay/sprites.h"
#include "vol/slicing/shading/shading.h"
#include "vol/slicing/slice_plane.h"

namespace vol::legend {

namespace sh = vol::shading;

namespace {

Feature partner(Feature f) {
    switch (f) {
        case Feature::Colour1: return Feature::Colour2;
        case Feature::Colour2: return Feature::Colour1;
        case Feature::SandColour1: return Feature::SandColour2;
        case Feature::SandColour2: return Feature::SandColour1;
        case Feature::HeadColour1: return Feature::HeadColour2;
        case Feature::HeadColour2: return Feature::HeadColour1;
        case Feature::FootColour1: return Feature::FootColour2;
        case Feature::FootColour2: return Feature::FootColour1;
        default: return f;
    }
}

bool isFirst(Feature f) {
    return f == Feature::Colour1 || f == Feature::SandColour1 || f == Feature::HeadColour1 || f == Feature::FootColour1;
}

}  // namespace

// The colour a part shows at value t of a colour feature: its partner at the type's default, or at 0
// when a dimension drives the partner too (each ramp shows its own feature alone).
namespace {
// Every feature of the type at its default.
FeatureValues defaultValues(const GlyphType& type) {
    FeatureValues v{};
    for (const FeatureSpec& s : type.features()) v[index(s.feature)] = s.defaultValue;
    return v;
}
}  // namespace

Rgb rampColour(const PlotGuides& g, const GlyphType& type, const ColourSettings& cs, Feature f, float t) {
    FeatureValues v = defaultValues(type);
    const Feature other = partner(f);
    if (std::any_of(g.legend.begin(), g.legend.end(), [&](const LegendEntry& e) { return e.feature == other; })) v[index(other)] = 0.0f;
    v[index(f)] = t;
    return isFirst(f) ? partColour(f, other, v, cs) : partColour(other, f, v, cs);
}

std::optional<Feature> drivenFirstColour(const PlotGuides& g, Feature f) {
    const Feature first = partner(f);
    if (isFirst(f) || first == f) return std::nullopt;
    if (std::none_of(g.legend.begin(), g.legend.end(), [&](const LegendEntry& e) { return e.feature == first; })) return std::nullopt;
    return first;
}

Rgb mixedColour(const GlyphType& type, const ColourSettings& cs, Feature f, float t, float firstT) {
    FeatureValues v = defaultValues(type);
    const Feature first = partner(f);
    v[index(first)] = firstT;
    v[index(f)] = t;
    return partColour(first, f, v, cs);
}

namespace {

// What a legend sample stands for: the glyph with one feature at t and the others where a mapping of
// that feature alone leaves them (Mapping::defaultValue: a texture orientation sample shows a texture).
GlyphInstance sampleInstance(const GlyphType& type, Feature f, float t) {
    Mapping m(type);
    m.bind(f, {.kind = Binding::Kind::Constant, .constant = t});
    GlyphInstance gi;
    for (const FeatureSpec& s : type.features()) gi.values[index(s.feature)] = s.feature == f ? t : m.defaultValue(s.feature);
    // A heading turns the direction of the tilt: upright (the default pose), every heading looks the
    // same, so heading samples lean 45 degrees.
    if (f == Feature::Heading && type.accepts(Feature::Pose) && !(gi[Feature::Pose] > 0.0f)) gi.values[index(Feature::Pose)] = 0.5f;
    return gi;
}

// A sample's palette: its feature's colours, not a category's.
Palette samplePalette(const GlyphType& type, const GlyphInstance& gi, const ColourSettings& settings) {
    ColourSettings colours = settings;
    colours.categories = {};
    return type.palette(gi.values, colours);
}

// A sample glyph: the glyph at its type's defaults with one feature at t, seen from the default
// camera's direction, composited from its impostor with its own palette; box x box premultiplied texels.
std::vector<std::uint32_t> sampleGlyph(const Scene& scene, GlyphResources& res, Feature f, float t, int box) {
    const GlyphType& type = *scene.type;
    const ScenePreferences& p = scene.prefs;
    const GlyphInstance gi = sampleInstance(type, f, t);
    const Placement pl = placeGlyph(gi, p);
    // About a voxel per pixel, as impostors are made (a sample is small: no need for the scene's resolution).
    const TemplateKey key = TemplateCache::coarser(res.templates().keyFor(type, type.shapeOf(gi.values)), p.templateLevels,
                                                   impostorResolution(box, p.resolution));
    const TemplateSlices& ts = res.templateAt(key);
    const Camera view;  // the default direction: azimuth 35, elevation 25
    const glm::mat3 inv = glm::transpose(pl.rotation);
    const glm::vec3 dir = glm::normalize(inv * view.forward()), upHint = inv * view.up();
    const glm::vec3 right = glm::normalize(glm::cross(dir, upHint)), up = glm::cross(right, dir);
    const float extent = std::max(supportExtent(right), supportExtent(up));
    const float scale = f == Feature::Size ? (0.5f + t) / 1.5f : 1.0f;
    const float perUnit = static_cast<float>(box) / (2.0f * 1.7320508f) * scale * 1.15f;  // pixels per glyph unit
    const int size = std::clamp(static_cast<int>(std::lround(2.0f * extent * perUnit)), 4, box);
    const Shading shading = p.slicing.shading;
    const Impostor im = makeImpostor(*ts.shading, dir, upHint, size, shading);
    // Composited as the CPU renderer composites an impostor item, with the sample's own palette.
    const PackedPalette palette = packPalette(samplePalette(type, gi, p.colours), paletteParamValues(gi.values));
    const int code = shadingCode(shading);
    const sh::ByteTable light = sh::lightTables(p.ambient)[static_cast<std::size_t>(code)], specular = sh::specularTable(p.specularExponent);
    ImpostorCompositor compositor(palette, texturedMaterials(type), static_cast<int>(p.texturePattern), code, true, light, specular);
    std::vector<std::uint32_t> out(static_cast<std::size_t>(box) * box, 0u);
    const int off = (box - size) / 2;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::vec4 dst(0.0f);
            compositor.composite(im.texel(x, y), 1.0f, [&](const glm::vec3& premultiplied, float alpha) {
                const float w = 1.0f - dst.a;
                dst += glm::vec4(premultiplied * w, alpha * w);
            });
            out[static_cast<std::size_t>(y + off) * box + (x + off)] = sh::packRgba(dst.r, dst.g, dst.b, dst.a);
        }
    return out;
}

// A sample of the texture features: the pattern on a patch of the glyph's a-b plane (a quarter of the
// glyph across, seen face on, 3x3 samples per pixel), in the colour of the type's first textured material.
// (A texture orientation sample shows its turn at the texture sampleInstance gives it.)
std::vector<std::uint32_t> patternSample(const Scene& scene, Feature f, float t, int box) {
    const GlyphType& type = *scene.type;
    const GlyphInstance gi = sampleInstance(type, f, t);
    const Palette palette = samplePalette(type, gi, scene.prefs.colours);
    int material = 1;
    while (material < kMaxMaterials && !type.textured(static_cast<std::uint8_t>(material))) ++material;
    const Rgba& c = palette[material];
    const float texture = gi[Feature::Texture], orientation = gi[Feature::TextureOrientation];
    const int pattern = static_cast<int>(scene.prefs.texturePattern);
    std::vector<std::uint32_t> out(static_cast<std::size_t>(box) * box, 0u);
    auto q = [](float v) { return static_cast<std::uint32_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
    const float half = 0.25f, perPixel = 2.0f * half / static_cast<float>(box);
    for (int y = 0; y < box; ++y)
        for (int x = 0; x < box; ++x) {
            float k = 0.0f;
            for (int sy = 0; sy < 3; ++sy)
                for (int sx = 0; sx < 3; ++sx) {
                    const glm::vec3 p(-half + (static_cast<float>(x) + (static_cast<float>(sx) + 0.5f) / 3.0f) * perPixel,
                                      half - (static_cast<float>(y) + (static_cast<float>(sy) + 0.5f) / 3.0f) * perPixel, 0.0f);
                    k += texture > 0.0f ? sh::textureFactor(texture, orientation, pattern, p) : 1.0f;
                }
            k /= 9.0f;
            out[static_cast<std::size_t>(y) * box + x] = q(c.r * k) | q(c.g * k) << 8 | q(c.b * k) << 16 | 255u << 24;
        }
    return out;
}

}  // namespace

const std::vector<std::uint32_t>& cachedSample(const PlotGuides& g, const Scene& scene, GlyphResources& res, Feature f, float t, int box) {
    const ScenePreferences& p = scene.prefs;
    const ColourSettings& c = p.colours;
    std::string key = fmt::format("{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}", scene.type->name(), index(f), t, box, p.resolution, p.templateLevels,
                                  p.poseLevels, static_cast<int>(p.slicing.shading), p.ambient, p.specularExponent, static_cast<int>(c.mode),
                                  c.glassOpacity, c.quantizeSteps, static_cast<int>(p.texturePattern));
    for (const Rgb& h : c.hues) key += fmt::format("|{},{},{}", h.r, h.g, h.b);
    std::lock_guard lock(g.samples->mutex);
    auto it = g.samples->images.find(key);
    if (it == g.samples->images.end()) {
        const bool pattern = f == Feature::Texture || f == Feature::TextureOrientation;
        it = g.samples->images.emplace(key, pattern ? patternSample(scene, f, t, box) : sampleGlyph(scene, res, f, t, box)).first;
    }
    return it->second;
}

// An antialiased ring of radius r (pixels) around its image's centre, 1.5 px wide.
std::vector<std::uint32_t> ring(float r, const Rgba& colour, int& side) {
    side = static_cast<int>(std::ceil(2.0f * r + 4.0f));
    std::vector<std::uint32_t> out(static_cast<std::size_t>(side) * side, 0u);
    const float c = 0.5f * static_cast<float>(side);
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            const float d = std::hypot(static_cast<float>(x) + 0.5f - c, static_cast<float>(y) + 0.5f - c);
            const float cover = std::clamp(1.25f - std::abs(d - r), 0.0f, 1.0f);
            if (cover > 0.0f) out[static_cast<std::size_t>(y) * side + x] = premultipliedTexel({colour.r, colour.g, colour.b, colour.a * cover});
        }
    return out;
}

}  // namespace vol::legend
