#include "vol/scene/overlay/plot_overlay.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "vol/base/text.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/overlay/guides.h"
#include "vol/scene/frame/impostor.h"
#include "vol/slicing/shading/shading.h"
#include "vol/scene/overlay/text.h"
#include "vol/slicing/slice_plane.h"

namespace vol {

namespace {

namespace sh = vol::shading;

constexpr Rgba kText{0.92f, 0.92f, 0.92f, 1.0f};
constexpr Rgba kDimText{0.62f, 0.62f, 0.62f, 1.0f};
constexpr Rgba kDefaultedRing{1.0f, 0.55f, 0.1f, 1.0f};
constexpr Rgba kHighlightRing{1.0f, 1.0f, 0.3f, 1.0f};
constexpr float kGridIntensity = 0.35f, kGridAlpha = 0.6f;

// ---- text placement ----

struct Box {
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    bool empty() const { return x0 > x1; }
    void add(float x, float y) { x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y); }
    void add(const Box& b) {
        if (!b.empty()) add(b.x0, b.y0), add(b.x1, b.y1);
    }
    bool overlaps(const Box& b, float pad) const {
        return !(x1 + pad <= b.x0 || b.x1 + pad <= x0 || y1 + pad <= b.y0 || b.y1 + pad <= y0);
    }
};

// Half the extent of a w x h box along unit direction d.
float extentAlong(glm::vec2 d, float w, float h) { return 0.5f * (std::abs(d.x) * w + std::abs(d.y) * h); }

struct Text {
    std::string text;
    int width = 0, height = 0;
};

Text measure(const Font& font, const std::string& s, int size) { return {s, font.width(s, size), font.ascent(size) + font.descent(size)}; }

Box boxAt(glm::vec2 centre, const Text& t) {
    Box b;
    b.add(std::round(centre.x - 0.5f * static_cast<float>(t.width)), std::round(centre.y - 0.5f * static_cast<float>(t.height)));
    b.add(b.x0 + static_cast<float>(t.width), b.y0 + static_cast<float>(t.height));
    return b;
}

void drawText(SpriteLayer& layer, const Font& font, const std::string& s, int size, int x, int y, const Rgba& colour) {
    if (s.empty()) return;
    layer.addText(font.render(s, size), x, y, colour);
}

// ---- axes ----

// The cube edge an axis is drawn along: the lowest of the four on screen for x and z, the leftmost for
// y (the silhouette, in front of the data's back walls).
struct AxisEdge {
    int axis = 0;
    glm::vec3 origin{0};   // the edge's point at t = 0
    glm::vec3 outward{0};  // unit, away from the cube's centre, perpendicular to the axis
};

AxisEdge chooseEdge(int a, const Camera& cam, int W, int H) {
    const int p = (a + 1) % 3, q = (a + 2) % 3;
    AxisEdge best;
    float bestScore = -1e30f;
    for (int i = 0; i < 4; ++i) {
        glm::vec3 o(0.0f);
        o[p] = static_cast<float>(i & 1);
        o[q] = static_cast<float>((i >> 1) & 1);
        glm::vec3 mid = o;
        mid[a] = 0.5f;
        const glm::vec3 s = cam.project(mid, W, H);
        // lowest (x, z) or leftmost (y); nearer the eye on a tie
        const float score = (a == 1 ? -s.x : s.y) - 1e-3f * s.z;
        if (score > bestScore) {
            bestScore = score;
            best.origin = o;
        }
    }
    best.axis = a;
    glm::vec3 out = best.origin - glm::vec3(0.5f);
    out[a] = 0.0f;
    best.outward = glm::normalize(out);
    return best;
}

glm::vec3 edgePoint(const AxisEdge& e, float t) {
    glm::vec3 p = e.origin;
    p[e.axis] = t;
    return p;
}

glm::vec2 px(const Camera& cam, const glm::vec3& p, int W, int H) {
    const glm::vec3 s = cam.project(p, W, H);
    return {s.x, s.y};
}

// What one axis draws, before any sprite: the chosen edge, the ticks kept after thinning, label and
// title boxes.
struct AxisPlan {
    const AxisGuide* guide = nullptr;
    AxisEdge edge;
    glm::vec2 outward{0, 1};  // on screen, unit
    float tickWorld = 0.02f;  // tick mark length, world units
    std::vector<Tick> ticks;  // kept (with the shelf's tick when there is one)
    std::vector<Text> labels;
    std::vector<glm::vec2> anchor, centre;  // the tick's point on the axis and its label's centre
    Text title;
    glm::vec2 titleCentre{0};
    glm::vec2 from{0}, to{0};
    Box boxes;  // every label and the title
};

struct Metrics {
    int text = 12;        // pixels
    int line = 15;        // ascent + descent
    float gap = 4;        // between a mark and its text
    float tick = 5;       // tick mark length, pixels
    int pad = 12;         // from the image's edges
};

Metrics metrics(const Font& font, int height) {
    Metrics m;
    m.text = overlayTextPixels(height);
    m.line = font.ascent(m.text) + font.descent(m.text);
    m.gap = std::max(3.0f, 0.3f * static_cast<float>(m.text));
    m.tick = std::max(4.0f, 0.45f * static_cast<float>(m.text));
    m.pad = m.text;
    return m;
}

std::string axisTitle(const AxisGuide& g) {
    std::string t = g.dimension;
    std::vector<std::string> notes;
    if (g.scale != ScaleKind::Linear) notes.push_back(fmt::format("{} scale", scaleName(g.scale)));
    if (g.inverted) notes.push_back("inverted");
    if (!notes.empty()) {
        t += " (";
        for (std::size_t i = 0; i < notes.size(); ++i) t += (i ? ", " : "") + notes[i];
        t += ")";
    }
    return t;
}

AxisPlan planAxis(const AxisGuide& g, const Camera& cam, int W, int H, const Font& font, const Metrics& m) {
    AxisPlan a;
    a.guide = &g;
    const int axis = static_cast<int>(index(g.feature));
    a.edge = chooseEdge(axis, cam, W, H);
    const glm::vec2 mid = px(cam, edgePoint(a.edge, 0.5f), W, H);
    const glm::vec2 away = px(cam, edgePoint(a.edge, 0.5f) + a.edge.outward * 0.1f, W, H) - mid;
    const float perTenth = glm::length(away);
    a.outward = perTenth > 0.5f ? away / perTenth : (axis == 1 ? glm::vec2(-1, 0) : glm::vec2(0, 1));
    a.tickWorld = perTenth > 0.5f ? 0.1f * m.tick / perTenth : 0.0f;
    a.from = px(cam, edgePoint(a.edge, 0.0f), W, H);
    a.to = px(cam, edgePoint(a.edge, 1.0f), W, H);
    std::vector<Tick> all = g.ticks;
    if (g.shelf) all.insert(all.begin(), Tick{std::nan(""), "missing", kShelfPosition});
    // Labels at most a third of the image wide (long category names are cut).
    const int maxLabel = std::max(4 * m.text, W / 3);
    std::vector<Text> labels;
    std::vector<glm::vec2> anchors, centres;
    std::vector<Box> boxes;
    for (const Tick& t : all) {
        Text label = measure(font, fitText(font, t.label, m.text, maxLabel), m.text);
        const glm::vec2 at = px(cam, edgePoint(a.edge, t.position), W, H);
        const glm::vec2 c = at + a.outward * (m.tick + m.gap + extentAlong(a.outward, static_cast<float>(label.width), static_cast<float>(label.height)));
        labels.push_back(label);
        anchors.push_back(at);
        centres.push_back(c);
        boxes.push_back(boxAt(c, label));
    }
    // Thin: the smallest stride at which no two kept labels overlap. The shelf's label stays, and a tick
    // label that would overlap it is left out on its own.
    const std::size_t first = g.shelf ? 1 : 0;
    const float padding = 0.3f * static_cast<float>(m.text);
    auto clearOfShelf = [&](std::size_t i) { return first == 0 || i == 0 || !boxes[i].overlaps(boxes[0], padding); };
    // A trial visits only the labels it keeps (n / stride of them), so all trials together cost
    // n log n, not n^2 (an axis of 10^5 categories).
    std::size_t stride = 1;
    for (; stride < std::max<std::size_t>(all.size(), 1); ++stride) {
        bool clear = true;
        std::size_t last = SIZE_MAX;
        for (std::size_t i = first; i < all.size() && clear; i += stride) {
            if (!clearOfShelf(i)) continue;
            if (last != SIZE_MAX && boxes[i].overlaps(boxes[last], padding)) clear = false;
            last = i;
        }
        if (clear) break;
    }
    for (std::size_t i = 0; i < all.size(); ++i) {
        if (!(i < first || ((i - first) % stride == 0 && clearOfShelf(i)))) continue;
        a.ticks.push_back(all[i]);
        a.labels.push_back(labels[i]);
        a.anchor.push_back(anchors[i]);
        a.centre.push_back(centres[i]);
        a.boxes.add(boxes[i]);
    }
    // The title beyond the labels (the vertical axis: above its top).
    a.title = measure(font, fitText(font, axisTitle(g), m.text, std::max(6 * m.text, W / 2)), m.text);
    if (axis == 1) {
        a.titleCentre = a.to + glm::vec2(0, -(m.gap + m.tick + 0.5f * static_cast<float>(a.title.height)));
        // and clear of the top tick's label
        const Box t = boxAt(a.titleCentre, a.title);
        for (const glm::vec2& c : a.centre)
            if (boxAt(c, a.labels.front()).overlaps(t, 0)) a.titleCentre.y = std::min(a.titleCentre.y, c.y - static_cast<float>(a.title.height) - m.gap);
    } else {
        float reach = 0;
        for (const Text& l : a.labels) reach = std::max(reach, 2.0f * extentAlong(a.outward, static_cast<float>(l.width), static_cast<float>(l.height)));
        a.titleCentre = mid + a.outward * (m.tick + 2.0f * m.gap + reach +
                                           extentAlong(a.outward, static_cast<float>(a.title.width), static_cast<float>(a.title.height)));
    }
    a.boxes.add(boxAt(a.titleCentre, a.title));
    return a;
}

std::vector<AxisPlan> planAxes(const PlotGuides& g, const Camera& cam, int W, int H, const Font& font, const Metrics& m) {
    std::vector<AxisPlan> out;
    for (const auto& a : g.axes)
        if (a) out.push_back(planAxis(*a, cam, W, H, font, m));
    // Axes meet at corners: a label over one an earlier axis keeps is left out (with its tick).
    std::vector<Box> kept;
    for (AxisPlan& a : out) {
        std::vector<Box> mine;
        for (std::size_t i = 0; i < a.ticks.size();) {
            const Box b = boxAt(a.centre[i], a.labels[i]);
            if (std::any_of(kept.begin(), kept.end(), [&](const Box& k) { return k.overlaps(b, 2.0f); })) {
                a.ticks.erase(a.ticks.begin() + static_cast<std::ptrdiff_t>(i));
                a.labels.erase(a.labels.begin() + static_cast<std::ptrdiff_t>(i));
                a.anchor.erase(a.anchor.begin() + static_cast<std::ptrdiff_t>(i));
                a.centre.erase(a.centre.begin() + static_cast<std::ptrdiff_t>(i));
                continue;
            }
            mine.push_back(b);
            ++i;
        }
        kept.insert(kept.end(), mine.begin(), mine.end());
    }
    return out;
}

// The grid on the three walls farthest from the eye, at each axis's ticks (borders always), the axis
// lines and their tick marks.
void axisLines(std::vector<LineSegment>& lines, const PlotGuides& g, const std::vector<AxisPlan>& plans, const Camera& cam, bool grid) {
    const glm::vec3 fwd = cam.forward();
    std::array<std::vector<float>, 3> at;  // grid positions per axis
    for (int a = 0; a < 3; ++a) {
        at[static_cast<std::size_t>(a)] = {0.0f, 1.0f};
        if (g.axes[static_cast<std::size_t>(a)])
            for (const AxisPlan& p : plans)
                if (p.guide == &*g.axes[static_cast<std::size_t>(a)])
                    for (const Tick& t : p.ticks)
                        if (t.position > 0.001f && t.position < 0.999f) at[static_cast<std::size_t>(a)].push_back(t.position);
    }
    if (grid) {
        for (int wall = 0; wall < 3; ++wall) {
            const float w = fwd[wall] < 0 ? 0.0f : 1.0f;  // the far side
            for (int k = 1; k <= 2; ++k) {
                const int b = (wall + k) % 3, c = (wall + 3 - k) % 3;
                for (float t : at[static_cast<std::size_t>(b)]) {
                    glm::vec3 p0(0), p1(0);
                    p0[wall] = p1[wall] = w;
                    p0[b] = p1[b] = t;
                    p0[c] = 0, p1[c] = 1;
                    lines.push_back({p0, p1, kGridIntensity, kGridAlpha});
                }
            }
        }
    }
    for (const AxisPlan& p : plans) {
        const float lo = p.guide->shelf ? kShelfPosition : 0.0f;
        if (p.guide->shelf) lines.push_back({edgePoint(p.edge, lo), edgePoint(p.edge, 0.0f), 0.5f, 0.6f});
        lines.push_back({edgePoint(p.edge, 0.0f), edgePoint(p.edge, 1.0f), 0.9f, 1.0f});
        for (const Tick& t : p.ticks) {
            const glm::vec3 q = edgePoint(p.edge, t.position);
            lines.push_back({q, q + p.edge.outward * p.tickWorld, 0.9f, 1.0f});
        }
    }
}

// ---- legend ----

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

// The colour a part shows at value t of a colour feature: its partner at the type's default, or at 0
// when a dimension drives the partner too (each ramp shows its own feature alone).
Rgb rampColour(const PlotGuides& g, const GlyphType& type, const ColourSettings& cs, Feature f, float t) {
    FeatureValues v{};
    for (const FeatureSpec& s : type.features()) v[index(s.feature)] = s.defaultValue;
    const Feature other = partner(f);
    if (std::any_of(g.legend.begin(), g.legend.end(), [&](const LegendEntry& e) { return e.feature == other; })) v[index(other)] = 0.0f;
    v[index(f)] = t;
    return isFirst(f) ? partColour(f, other, v, cs) : partColour(other, f, v, cs);
}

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
    const Palette palette = samplePalette(type, gi, p.colours);
    const int code = shadingCode(shading);
    const float specular = sh::shadingSpecular(code, gi[Feature::Specular]);
    const float texture = gi[Feature::Texture];
    std::vector<std::uint32_t> out(static_cast<std::size_t>(box) * box, 0u);
    const int off = (box - size) / 2;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const ImpostorTexel& tex = im.texel(x, y);
            glm::vec4 dst(0.0f);
            for (int s = 0; s < tex.segments; ++s) {
                const auto u = static_cast<std::size_t>(s);
                const Rgba& c = palette[tex.material[u]];
                if (c.a <= 0.0f) continue;
                const float alpha = sh::impostorSegmentAlpha(c.a, static_cast<float>(tex.thickness[u]), ImpostorTexel::kThicknessScale);
                const auto k0 = static_cast<std::size_t>(sh::impostorShadingLow(c.a));
                auto light = [&](std::uint8_t i) {
                    const float fi = static_cast<float>(i);
                    return sh::texelLight(code, p.ambient, fi, specular, sh::specularTerm(fi, p.specularExponent));
                };
                const float l = sh::impostorLight(light(tex.intensity[u][k0]), light(tex.intensity[u][k0 + 1]), sh::impostorShadingBlend(c.a));
                const float k = texture > 0.0f && type.textured(tex.material[u]) ? sh::meanTextureFactor(texture, static_cast<int>(p.texturePattern)) : 1.0f;
                const glm::vec3 lit = sh::litColour(glm::vec3(c.r, c.g, c.b) * k, l) * alpha;
                const float w = 1.0f - dst.a;
                dst += glm::vec4(lit * w, alpha * w);
            }
            auto q = [](float v) { return static_cast<std::uint32_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
            out[static_cast<std::size_t>(y + off) * box + (x + off)] = q(dst.r) | q(dst.g) << 8 | q(dst.b) << 16 | q(dst.a) << 24;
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

int legendWidth(const PlotGuides& g, const Font& font, const Metrics& m, int W) {
    const bool any = !g.legend.empty() || !g.records.highlight.empty() || g.records.marked > 0;
    if (!any) return 0;
    int w = 11 * m.text;
    for (const LegendEntry& e : g.legend) w = std::max(w, font.width(featureLabel(e.feature) + ": " + e.dimension, m.text));
    return std::clamp(w, 11 * m.text, std::max(11 * m.text, W * 30 / 100));
}

std::string compactNumber(double v) {
    const double a = std::abs(v);
    if (a >= 1e9) return fmt::format("{:.3g}G", v / 1e9);
    if (a >= 1e6) return fmt::format("{:.3g}M", v / 1e6);
    if (a >= 1e3) return fmt::format("{:.3g}k", v / 1e3);
    return fmt::format("{:.3g}", v);
}

// The lines under the plot: the records, drawn and not, and why.
std::vector<std::string> noteLines(const RecordAccount& r) {
    std::vector<std::string> out;
    out.push_back(r.drawn == r.total ? fmt::format("{} drawn", plural(r.total, "record", "records"))
                                     : fmt::format("{} of {} drawn", r.drawn, plural(r.total, "record", "records")));
    if (r.total > r.drawn) {
        std::string s = fmt::format("{} not drawn", plural(r.total - r.drawn, "record", "records"));
        for (std::size_t i = 0; i < r.notDrawn.size(); ++i) s += fmt::format("{}{} ({})", i ? ", " : ": ", r.notDrawn[i].first, r.notDrawn[i].second);
        out.push_back(s);
    }
    if (!r.clusters.empty()) out.push_back(r.clusters);
    if (!r.drawnMissing.empty()) {
        std::string s = r.missing == MissingMode::Shelf ? "missing, drawn on a shelf or at a default: " : "missing, drawn at a default (ringed): ";
        for (std::size_t i = 0; i < r.drawnMissing.size(); ++i)
            s += fmt::format("{}{} ({})", i ? ", " : "", r.drawnMissing[i].first, r.drawnMissing[i].second);
        out.push_back(s);
    }
    return out;
}

// Splits a line at ", " so that each piece fits `pixels`.
std::vector<std::string> wrap(const Font& font, const std::string& line, int size, int pixels) {
    std::vector<std::string> out;
    std::string current;
    // Each piece measured once, the line's width kept as a sum (kerning across a join is left out;
    // the last fitText keeps every line inside), so a line of many pieces costs its length.
    int currentWidth = 0;
    const int indent = font.width("  ", size), blank = font.width(" ", size);
    std::size_t start = 0;
    while (start <= line.size()) {
        std::size_t end = line.find(", ", start);
        const std::string piece = line.substr(start, end == std::string::npos ? std::string::npos : end + 1 - start);
        const int pieceWidth = font.width(font.fit(piece, size, pixels), size);
        if (!current.empty() && currentWidth + pieceWidth > pixels) {
            out.push_back(std::move(current));
            current = "  " + piece;
            currentWidth = indent + pieceWidth;
        } else {
            current += piece;
            currentWidth += pieceWidth;
        }
        if (end == std::string::npos) break;
        current += " ";
        currentWidth += blank;
        start = end + 2;
    }
    if (!current.empty()) out.push_back(current);
    for (std::string& s : out) s = fitText(font, s, size, pixels);
    return out;
}

std::vector<std::string> notes(const PlotGuides& g, const Font& font, const Metrics& m, int W, int legendW) {
    std::vector<std::string> out;
    const int width = std::max(8 * m.text, W - 2 * m.pad - (legendW > 0 ? legendW + m.pad : 0));
    for (const std::string& l : noteLines(g.records))
        for (std::string& w : wrap(font, l, m.text, width)) out.push_back(std::move(w));
    return out;
}

void drawLegend(FrameList& f, const Scene& scene, GlyphResources& res, const PlotGuides& g, const Font& font, const Metrics& m, int legendW) {
    SpriteLayer& L = f.sprites;
    const int W = f.width, H = f.height;
    const int x0 = W - m.pad - legendW;
    f.layout.legendX = x0;
    f.layout.legendWidth = legendW;
    int y = m.pad;
    const ColourSettings& cs = scene.prefs.colours;
    const int bottom = H - m.pad;
    std::size_t shown = 0;
    for (const LegendEntry& e : g.legend) {
        PlacedLegend pe;
        pe.feature = e.feature;
        pe.dimension = e.dimension;
        pe.kind = std::string(legendKindName(e.legend));
        pe.x = x0, pe.y = y, pe.width = legendW;
        const int needed = e.legend == LegendKind::Samples ? 3 * m.line + 3 * m.text : 3 * m.line;
        if (y + needed > bottom) break;  // no room: the rest is counted below
        ++shown;
        drawText(L, font, fitText(font, featureLabel(e.feature) + ": " + e.dimension, m.text, legendW), m.text, x0, y, kText);
        y += m.line + 2;
        switch (e.legend) {
            case LegendKind::Ramp: {
                const int bar = std::max(6, m.text * 3 / 4);
                std::vector<std::uint32_t> ramp(static_cast<std::size_t>(legendW) * bar);
                for (int x = 0; x < legendW; ++x) {
                    const float t = (static_cast<float>(x) + 0.5f) / static_cast<float>(legendW);
                    const Rgb c = rampColour(g, *scene.type, cs, e.feature, t);
                    for (int r = 0; r < bar; ++r) ramp[static_cast<std::size_t>(r) * legendW + x] = premultipliedTexel({c.r, c.g, c.b, 1.0f});
                }
                L.addImage(x0, y, legendW, bar, ramp);
                const int ty = y + bar;
                // Labels under the ramp, thinned; the ends always.
                std::vector<Box> kept;
                std::vector<std::size_t> order;
                if (!e.ticks.empty()) order.push_back(0);
                if (e.ticks.size() > 1) order.push_back(e.ticks.size() - 1);
                for (std::size_t i = 1; i + 1 < e.ticks.size(); ++i) order.push_back(i);
                for (std::size_t i : order) {
                    const Tick& t = e.ticks[i];
                    const float tx = static_cast<float>(x0) + t.position * static_cast<float>(legendW - 1);
                    Text label = measure(font, t.label, m.text);
                    float cx = std::clamp(tx, static_cast<float>(x0) + 0.5f * static_cast<float>(label.width),
                                          static_cast<float>(x0 + legendW) - 0.5f * static_cast<float>(label.width));
                    const Box b = boxAt({cx, static_cast<float>(ty + 3) + 0.5f * static_cast<float>(label.height)}, label);
                    if (std::any_of(kept.begin(), kept.end(), [&](const Box& k) { return k.overlaps(b, 0.4f * static_cast<float>(m.text)); })) continue;
                    kept.push_back(b);
                    L.addRect(static_cast<int>(std::lround(tx)), ty, 1, 3, kText);
                    drawText(L, font, label.text, m.text, static_cast<int>(b.x0), static_cast<int>(b.y0), kDimText);
                    pe.ticks.push_back({t.value, t.label, {tx, static_cast<float>(y) + 0.5f * static_cast<float>(bar)}, {cx, 0.5f * (b.y0 + b.y1)}});
                }
                std::sort(pe.ticks.begin(), pe.ticks.end(), [](const PlacedTick& a, const PlacedTick& b) { return a.px.x < b.px.x; });
                y = ty + 3 + m.line;
                break;
            }
            case LegendKind::Swatches: {
                const int rows = std::max(1, std::min<int>(static_cast<int>(e.ticks.size()), (bottom - y - m.line) / m.line));
                const int maxRows = std::min(rows, 10);
                const bool cut = static_cast<int>(e.ticks.size()) > maxRows;
                const int listed = cut ? maxRows - 1 : maxRows;
                for (int i = 0; i < listed; ++i) {
                    const Tick& t = e.ticks[static_cast<std::size_t>(i)];
                    const Rgb c = rampColour(g, *scene.type, cs, e.feature, t.position);
                    const int s = m.text - 2;
                    L.addRect(x0, y + (m.line - s) / 2, s, s, {c.r, c.g, c.b, 1.0f});
                    const std::string name = fitText(font, t.label, m.text, legendW - s - 4);
                    drawText(L, font, name, m.text, x0 + s + 4, y, kDimText);
                    pe.ticks.push_back({t.value, t.label, {static_cast<float>(x0) + 0.5f * s, static_cast<float>(y) + 0.5f * m.line},
                                        {static_cast<float>(x0 + s + 4) + 0.5f * font.width(name, m.text), static_cast<float>(y) + 0.5f * m.line}});
                    y += m.line;
                }
                if (cut) {
                    pe.hiddenCategories = e.ticks.size() - static_cast<std::size_t>(listed);
                    drawText(L, font, fmt::format("\u2026 {} more", pe.hiddenCategories), m.text, x0, y, kDimText);
                    y += m.line;
                }
                break;
            }
            case LegendKind::Samples: {
                const int n = static_cast<int>(e.ticks.size());
                const int box = std::max(8, std::min((legendW - 2 * 4) / 3, 3 * m.text));
                const int stride = n > 1 ? (legendW - box) / (n - 1) : 0;
                for (int i = 0; i < n; ++i) {
                    const Tick& t = e.ticks[static_cast<std::size_t>(i)];
                    const int bx = n > 1 ? x0 + i * stride : x0 + (legendW - box) / 2;
                    L.addImage(bx, y, box, box, cachedSample(g, scene, res, e.feature, t.position, box));
                    // beside its neighbours: a long number in three digits and k or M (47,150 as 47.2k)
                    std::string text = t.label;
                    if (font.width(text, m.text) > std::max(box, stride - 4) && e.kind != ColumnKind::Nominal && e.kind != ColumnKind::Time)
                        text = compactNumber(t.value);
                    const std::string label = fitText(font, text, m.text, std::max(box, stride - 4));
                    const int lw = font.width(label, m.text);
                    const int lx = std::clamp(bx + box / 2 - lw / 2, x0, x0 + legendW - lw);
                    drawText(L, font, label, m.text, lx, y + box + 1, kDimText);
                    pe.ticks.push_back({t.value, t.label, {static_cast<float>(bx) + 0.5f * box, static_cast<float>(y) + 0.5f * box},
                                        {static_cast<float>(lx) + 0.5f * lw, static_cast<float>(y + box + 1) + 0.5f * m.line}});
                }
                y += box + 1 + m.line;
                break;
            }
            case LegendKind::Tones: {
                for (std::size_t i = 0; i < e.ticks.size(); ++i) {
                    const std::string s = fitText(font, fmt::format("{} pitch: {}", i == 0 ? "low" : "high", e.ticks[i].label), m.text, legendW);
                    drawText(L, font, s, m.text, x0, y, kDimText);
                    pe.ticks.push_back({e.ticks[i].value, e.ticks[i].label, {static_cast<float>(x0), static_cast<float>(y) + 0.5f * m.line},
                                        {static_cast<float>(x0) + 0.5f * font.width(s, m.text), static_cast<float>(y) + 0.5f * m.line}});
                    y += m.line;
                }
                break;
            }
        }
        pe.height = y - pe.y;
        f.layout.entries.push_back(std::move(pe));
        y += m.line / 2;
    }
    if (shown < g.legend.size()) {
        drawText(L, font, fitText(font, fmt::format("\u2026 {} more legend entries (taller image)", g.legend.size() - shown), m.text, legendW), m.text, x0,
                 std::min(y, bottom - m.line), kDimText);
        y += m.line;
    }
    // The marks' meanings.
    auto markEntry = [&](const Rgba& colour, const std::string& text, const char* kind) {
        if (y + m.line > bottom) return;
        int side = 0;
        const std::vector<std::uint32_t> r = ring(0.5f * static_cast<float>(m.text) - 1.0f, colour, side);
        L.addImage(x0, y + (m.line - side) / 2, side, side, r);
        const std::string s = fitText(font, text, m.text, legendW - side - 4);
        drawText(L, font, s, m.text, x0 + side + 4, y, kDimText);
        PlacedLegend pe;
        pe.kind = kind;
        pe.dimension = text;
        pe.x = x0, pe.y = y, pe.width = legendW, pe.height = m.line;
        f.layout.entries.push_back(std::move(pe));
        y += m.line;
    };
    if (!g.records.highlight.empty())
        markEntry(kHighlightRing, fmt::format("{}: {}", g.records.highlight, plural(g.records.highlighted, "record", "records")), "highlight");
    if (g.records.marked > 0) markEntry(kDefaultedRing, fmt::format("at a default: {} (missing)", g.records.marked), "missing");
}

void drawMarks(FrameList& f, const Scene& scene) {
    if (scene.marks.empty()) return;
    const Camera& cam = f.camera;
    const std::size_t n = std::min(scene.marks.size(), scene.glyphs.size());
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t mark = scene.marks[i];
        if (!(mark & (kMarkDefaulted | kMarkHighlighted)) || !(scene.glyphs[i].opacity > 0.0f)) continue;
        const Placement p = placeGlyph(scene.glyphs[i], scene.prefs);
        const glm::vec3 s = cam.project(p.centre, f.width, f.height);
        if (!(s.z > 0.0f) && cam.projection == Projection::Perspective) continue;
        const float r = std::max(4.0f, 1.45f * p.halfSize * cam.pixelsPerUnit(s.z, f.height));
        if (s.x + r < 0 || s.y + r < 0 || s.x - r > static_cast<float>(f.width) || s.y - r > static_cast<float>(f.height)) continue;
        int side = 0;
        const std::vector<std::uint32_t> img = ring(r, (mark & kMarkHighlighted) ? kHighlightRing : kDefaultedRing, side);
        f.sprites.addImage(static_cast<int>(std::lround(s.x - 0.5f * static_cast<float>(side))), static_cast<int>(std::lround(s.y - 0.5f * static_cast<float>(side))),
                           side, side, img);
    }
}

// The plain overlay of a scene without guides: the grid, the X, Y, Z axes and their stroked letters.
void plainOverlay(FrameList& f) {
    f.lines = gridAndAxes();
    const std::vector<LineSegment> labels = axisLabels(f.camera, f.width, f.height);
    f.lines.insert(f.lines.end(), labels.begin(), labels.end());
}

}  // namespace

int overlayTextPixels(int height) { return std::clamp(6 + height / 80, 9, 24); }

OverlayMargins overlayMargins(const Scene& scene, int width, int height) {
    OverlayMargins o;
    if (!scene.guides) return o;
    const Font& font = Font::standard();
    const Metrics m = metrics(font, height);
    o.left = o.top = o.right = o.bottom = m.pad;
    if (scene.prefs.legend) {
        const int lw = legendWidth(*scene.guides, font, m, width);
        if (lw > 0) o.right += lw + m.pad;
        o.bottom += static_cast<int>(notes(*scene.guides, font, m, width, lw).size()) * m.line + m.text / 2;
    }
    return o;
}

void buildOverlay(FrameList& f, const Scene& scene, GlyphResources& res) {
    f.lines.clear();
    f.sprites.clear();
    f.layout.clear();
    if (!scene.guides || !scene.type) {
        if (scene.prefs.grid) plainOverlay(f);
        return;
    }
    const PlotGuides& g = *scene.guides;
    const Font& font = Font::standard();
    const Metrics m = metrics(font, f.height);
    const int W = f.width, H = f.height;
    std::vector<AxisPlan> plans;
    if (scene.prefs.axes) plans = planAxes(g, f.camera, W, H, font, m);
    axisLines(f.lines, g, plans, f.camera, scene.prefs.grid);
    if (scene.prefs.legend) drawMarks(f, scene);
    if (scene.prefs.axes) {
        f.layout.axes = true;
        for (const AxisPlan& a : plans) {
            PlacedAxis pa;
            pa.feature = a.guide->feature;
            pa.dimension = a.guide->dimension;
            pa.scale = std::string(scaleName(a.guide->scale));
            pa.kind = std::string(kindName(a.guide->kind));
            pa.inverted = a.guide->inverted;
            pa.from = a.from, pa.to = a.to;
            pa.titlePx = a.titleCentre;
            for (std::size_t i = 0; i < a.ticks.size(); ++i) {
                const Box b = boxAt(a.centre[i], a.labels[i]);
                drawText(f.sprites, font, a.labels[i].text, m.text, static_cast<int>(b.x0), static_cast<int>(b.y0), std::isnan(a.ticks[i].value) ? kDimText : kText);
                pa.ticks.push_back({a.ticks[i].value, a.ticks[i].label, a.anchor[i], a.centre[i]});
            }
            const Box t = boxAt(a.titleCentre, a.title);
            drawText(f.sprites, font, a.title.text, m.text, static_cast<int>(t.x0), static_cast<int>(t.y0), kText);
            f.layout.axesPlaced.push_back(std::move(pa));
        }
    }
    if (scene.prefs.legend) {
        f.layout.legend = true;
        const int lw = legendWidth(g, font, m, W);
        if (lw > 0) drawLegend(f, scene, res, g, font, m, lw);
        f.layout.notes = notes(g, font, m, W, lw);
        int y = H - m.pad - static_cast<int>(f.layout.notes.size()) * m.line;
        for (const std::string& line : f.layout.notes) {
            drawText(f.sprites, font, line, m.text, m.pad, y, kDimText);
            y += m.line;
        }
    }
    f.sprites.finish();
}

Camera frameCamera(const Camera& camera, const Scene& scene, int W, int H) {
    Camera cam = camera;
    const float userZoom = camera.zoom;
    const OverlayMargins margins = overlayMargins(scene, W, H);
    // The plot's box: the unit cube, a shelf below 0 on axes that have one, half a glyph around.
    glm::vec3 lo(0.0f), hi(1.0f);
    if (scene.guides)
        for (int a = 0; a < 3; ++a)
            if (scene.guides->axes[static_cast<std::size_t>(a)] && scene.guides->axes[static_cast<std::size_t>(a)]->shelf) lo[a] = kShelfPosition;
    const float pad = scene.prefs.glyphSize * 1.5f;
    lo -= pad, hi += pad;
    const glm::vec3 centre = 0.5f * (lo + hi);
    const glm::vec3 right = cam.right(), up = cam.up();
    float minX = 1e30f, maxX = -1e30f, minY = 1e30f, maxY = -1e30f;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 p((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
        const float x = glm::dot(p - centre, right), y = glm::dot(p - centre, up);
        minX = std::min(minX, x), maxX = std::max(maxX, x), minY = std::min(minY, y), maxY = std::max(maxY, y);
    }
    // Fit that box into a rectangle of the image (pixels), then move it there.
    // A rectangle too small for the plot (an image hardly larger than its legend and labels: under 96
    // pixels and 40% of the image) gives way to the whole image: the guides then overlap the glyphs,
    // which stay in view. A narrow image keeps the legend clear of a smaller plot.
    auto fit = [&](float l, float t, float r, float b) {
        const float fw = static_cast<float>(W), fh = static_cast<float>(H);
        if (r - l < std::min(0.4f * fw, 96.0f) || b - t < std::min(0.4f * fh, 96.0f))
            l = 0.0f, t = 0.0f, r = static_cast<float>(W), b = static_cast<float>(H);
        const float aw = std::max(8.0f, r - l), ah = std::max(8.0f, b - t);
        const float h = std::max((maxX - minX) * static_cast<float>(H) / (2.0f * aw), (maxY - minY) * static_cast<float>(H) / (2.0f * ah));
        const float cx = 0.5f * (l + r), cy = 0.5f * (t + b);
        const float bx = 0.5f * (minX + maxX), by = 0.5f * (minY + maxY);
        const float sx = bx - (cx - 0.5f * static_cast<float>(W)) * 2.0f * h / static_cast<float>(H);
        const float sy = by + (cy - 0.5f * static_cast<float>(H)) * 2.0f * h / static_cast<float>(H);
        cam.target = centre + right * sx + up * sy;
        cam.zoom = cam.projection == Projection::Orthographic ? 0.95f / h : cam.distance * (cam.perspectiveScale() * cam.zoom) / (1.1f * h);
    };
    float l = static_cast<float>(margins.left), t = static_cast<float>(margins.top);
    float r = static_cast<float>(W - margins.right), b = static_cast<float>(H - margins.bottom);
    fit(l, t, r, b);
    // Labels and titles stand out of the cube by a number of pixels that does not change with the zoom:
    // measure how far, and fit the cube inside what they leave (twice: the overhang moves a little).
    if (scene.guides && scene.prefs.axes) {
        const Font& font = Font::standard();
        const Metrics m = metrics(font, H);
        for (int pass = 0; pass < 2; ++pass) {
            Box cube, all;
            for (int i = 0; i < 8; ++i) {
                const glm::vec3 s = cam.project(glm::vec3((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z), W, H);
                cube.add(s.x, s.y);
            }
            all.add(cube);
            for (const AxisPlan& a : planAxes(*scene.guides, cam, W, H, font, m)) all.add(a.boxes);
            fit(l + (cube.x0 - all.x0), t + (cube.y0 - all.y0), r - (all.x1 - cube.x1), b - (all.y1 - cube.y1));
        }
    }
    cam.zoom *= userZoom;
    return cam;
}

}  // namespace vol
