#include "vol/scene/overlay/plot_overlay.h"
#include "vol/scene/motion.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "vol/base/text.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/overlay/backdrop.h"
#include "vol/scene/overlay/guides.h"
#include "vol/scene/overlay/legend_samples.h"
#include "vol/scene/overlay/plot_axes.h"
#include "vol/scene/frame/impostor.h"
#include "vol/slicing/shading/shading.h"
#include "vol/scene/overlay/text.h"
#include "vol/slicing/slice_plane.h"

namespace vol {

namespace {

namespace sh = vol::shading;

using namespace vol::plot;

// The overlay's text colours on the scene's background (scene/overlay/backdrop.h).
Rgba textInk(const Scene& scene) { return overlayInk(scene.prefs.background).text; }
Rgba dimInk(const Scene& scene) { return overlayInk(scene.prefs.background).dimText; }

// ---- legend ----

// A nominal colour's legend: at most this many categories by name (the rest counted), a column's worth
// before a second column, whose names need at least this many text heights across.
constexpr int kMaxSwatches = 24, kSwatchesPerColumn = 12, kMinSwatchColumn = 5;

// The highlight's legend entry: its count first, so that a long expression cut to the legend's width
// never takes the count with it ("432 records: Price > 4000 and ...").
std::string highlightEntryText(const RecordAccount& r) {
    return fmt::format("{}: {}", plural(r.highlighted, "record", "records"), r.highlight);
}

int legendWidth(const PlotGuides& g, const Font& font, const Metrics& m, int W) {
    const bool any = !g.legend.empty() || !g.records.highlight.empty() || g.records.marked > 0;
    if (!any) return 0;
    int w = 11 * m.text;
    for (const LegendEntry& e : g.legend) w = std::max(w, font.width(legendTitle(e), m.text));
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

// A ramp entry's bar (three rows where it is mixed with its first colour), its thinned labels and the
// rows' note, from y on.
void drawRamp(SpriteLayer& L, const Font& font, const Metrics& m, const PlotGuides& g, const Scene& scene, const LegendEntry& e,
              std::optional<Feature> mixedWith, int x0, int legendW, int& y, PlacedLegend& pe) {
    const ColourSettings& cs = scene.prefs.colours;
        const int band = std::max(6, m.text * 3 / 4), bands = mixedWith ? 3 : 1, bar = band * bands;
        std::vector<std::uint32_t> ramp(static_cast<std::size_t>(legendW) * bar);
        for (int x = 0; x < legendW; ++x) {
            const float t = (static_cast<float>(x) + 0.5f) / static_cast<float>(legendW);
            for (int k = 0; k < bands; ++k) {
                const Rgb c = mixedWith ? legend::mixedColour(*scene.type, cs, e.feature, t, static_cast<float>(k) / 2.0f)
                                        : legend::rampColour(g, *scene.type, cs, e.feature, t);
                for (int r = k * band; r < (k + 1) * band; ++r) ramp[static_cast<std::size_t>(r) * legendW + x] = premultipliedTexel({c.r, c.g, c.b, 1.0f});
            }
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
            L.addRect(static_cast<int>(std::lround(tx)), ty, 1, 3, textInk(scene));
            drawText(L, font, label.text, m.text, static_cast<int>(b.x0), static_cast<int>(b.y0), dimInk(scene));
            pe.ticks.push_back({t.value, t.label, {tx, static_cast<float>(y) + 0.5f * static_cast<float>(bar)}, {cx, 0.5f * (b.y0 + b.y1)}});
        }
        std::sort(pe.ticks.begin(), pe.ticks.end(), [](const PlacedTick& a, const PlacedTick& b) { return a.px.x < b.px.x; });
        y = ty + 3 + m.line;
        if (mixedWith) {
            pe.mixedWith = std::string(featureName(*mixedWith));
            // the rows' meaning, in as many lines as the legend's width needs
            std::string line;
            auto flush = [&] {
                drawText(L, font, fitText(font, line, m.text, legendW), m.text, x0, y, dimInk(scene));
                y += m.line;
                line.clear();
            };
            for (const std::string& word : {std::string("rows:"), featureLabel(*mixedWith), std::string("low,"), std::string("middle,"), std::string("high")}) {
                const std::string longer = line.empty() ? word : line + " " + word;
                if (!line.empty() && font.width(longer, m.text) > legendW) flush();
                line = line.empty() ? word : line + " " + word;
            }
            flush();
        }
}

// A nominal colour's swatches and names, from y on, down to `bottom`.
void drawSwatches(SpriteLayer& L, const Font& font, const Metrics& m, const PlotGuides& g, const Scene& scene, const LegendEntry& e, int x0,
                  int legendW, int bottom, int& y, PlacedLegend& pe) {
    const ColourSettings& cs = scene.prefs.colours;
        // Up to kMaxSwatches categories by name, in two columns when there are more than a
        // column's worth or more than the rows left, before "N more"; column by column.
        const int n = static_cast<int>(e.ticks.size());
        const int fit = std::max(1, (bottom - y - m.line) / m.line);
        const int columns = (n > kSwatchesPerColumn || n > fit) && legendW >= 2 * kMinSwatchColumn * m.text ? 2 : 1;
        const int capacity = std::min(kMaxSwatches, fit * columns);
        const bool cut = n > capacity;
        const int listed = cut ? capacity - 1 : n;
        const int rows = std::max(1, (listed + (cut ? 1 : 0) + columns - 1) / columns);
        const int gap = m.text / 2, columnW = columns == 2 ? (legendW - gap) / 2 : legendW;
        const int s = m.text - 2;
        auto slot = [&](int i) { return std::pair{x0 + (i / rows) * (columnW + gap), y + (i % rows) * m.line}; };
        for (int i = 0; i < listed; ++i) {
            const Tick& t = e.ticks[static_cast<std::size_t>(i)];
            const auto [sx, sy] = slot(i);
            const Rgb c = legend::rampColour(g, *scene.type, cs, e.feature, t.position);
            L.addRect(sx, sy + (m.line - s) / 2, s, s, {c.r, c.g, c.b, 1.0f});
            const std::string name = fitText(font, t.label, m.text, columnW - s - 4);
            drawText(L, font, name, m.text, sx + s + 4, sy, dimInk(scene));
            pe.ticks.push_back({t.value, t.label, {static_cast<float>(sx) + 0.5f * s, static_cast<float>(sy) + 0.5f * m.line},
                                {static_cast<float>(sx + s + 4) + 0.5f * font.width(name, m.text), static_cast<float>(sy) + 0.5f * m.line}});
        }
        if (cut) {
            pe.hiddenCategories = e.ticks.size() - static_cast<std::size_t>(listed);
            const auto [sx, sy] = slot(listed);
            drawText(L, font, fitText(font, fmt::format("\u2026 {} more", pe.hiddenCategories), m.text, columnW), m.text, sx, sy, dimInk(scene));
        }
        y += rows * m.line;
}

void drawLegend(FrameList& f, const Scene& scene, GlyphResources& res, const PlotGuides& g, const Font& font, const Metrics& m, int legendW) {
    SpriteLayer& L = f.sprites;
    const int W = f.width, H = f.height;
    const int x0 = W - m.pad - legendW;
    f.layout.legendX = x0;
    f.layout.legendWidth = legendW;
    int y = m.pad;
    const int bottom = H - m.pad;
    std::size_t shown = 0;
    for (const LegendEntry& e : g.legend) {
        PlacedLegend pe;
        pe.feature = e.feature;
        pe.dimension = e.dimension;
        pe.kind = std::string(legendKindName(e.legend));
        pe.title = legendTitle(e);
        pe.scale = std::string(scaleName(e.scale));
        pe.x = x0, pe.y = y, pe.width = legendW;
        // a second colour whose first is driven too: its ramp mixed with the first's low, middle and high values, as the picture mixes them
        const std::optional<Feature> mixedWith = e.legend == LegendKind::Ramp ? legend::drivenFirstColour(g, e.feature) : std::nullopt;
        const int needed = e.legend == LegendKind::Samples ? 3 * m.line + 3 * m.text : mixedWith ? 5 * m.line : 3 * m.line;
        if (y + needed > bottom) break;  // no room: the rest is counted below
        ++shown;
        drawText(L, font, fitText(font, pe.title, m.text, legendW), m.text, x0, y, textInk(scene));
        y += m.line + 2;
        switch (e.legend) {
            case LegendKind::Ramp: {
                drawRamp(L, font, m, g, scene, e, mixedWith, x0, legendW, y, pe);
                break;
            }
            case LegendKind::Swatches: {
                drawSwatches(L, font, m, g, scene, e, x0, legendW, bottom, y, pe);
                break;
            }
            case LegendKind::Samples: {
                const int n = static_cast<int>(e.ticks.size());
                const int box = std::max(8, std::min((legendW - 2 * 4) / 3, 3 * m.text));
                const int stride = n > 1 ? (legendW - box) / (n - 1) : 0;
                auto sampleX = [&](int i) { return n > 1 ? x0 + i * stride : x0 + (legendW - box) / 2; };
                for (int i = 0; i < n; ++i) {
                    const Tick& t = e.ticks[static_cast<std::size_t>(i)];
                    const int bx = sampleX(i), centre = bx + box / 2;
                    L.addImage(bx, y, box, box, legend::cachedSample(g, scene, res, e.feature, t.position, box));
                    // its label between the midpoints to its neighbours' samples, so that labels never run into
                    // each other; a long number in three digits and k or M (47,150 as 47.2k)
                    const int left = i == 0 ? x0 : (sampleX(i - 1) + bx) / 2 + box / 2 + 2;
                    const int right = i == n - 1 ? x0 + legendW : (bx + sampleX(i + 1)) / 2 + box / 2 - 2;
                    std::string text = t.label;
                    if (font.width(text, m.text) > right - left && e.kind != ColumnKind::Nominal && e.kind != ColumnKind::Time)
                        text = compactNumber(t.value);
                    const std::string label = fitText(font, text, m.text, std::max(1, right - left));
                    const int lw = font.width(label, m.text);
                    const int lx = std::clamp(centre - lw / 2, left, std::max(left, right - lw));
                    drawText(L, font, label, m.text, lx, y + box + 1, dimInk(scene));
                    pe.ticks.push_back({t.value, t.label, {static_cast<float>(bx) + 0.5f * box, static_cast<float>(y) + 0.5f * box},
                                        {static_cast<float>(lx) + 0.5f * lw, static_cast<float>(y + box + 1) + 0.5f * m.line}, lw});
                }
                y += box + 1 + m.line;
                break;
            }
            case LegendKind::Tones: {
                for (std::size_t i = 0; i < e.ticks.size(); ++i) {
                    const std::string s = fitText(font, e.feature == Feature::Vibration ? fmt::format("{}: {:.2g} cycles/s", e.ticks[i].label, e.ticks[i].position * kVibrationHz)
                                                                   : fmt::format("{} pitch: {}", i == 0 ? "low" : "high", e.ticks[i].label), m.text, legendW);
                    drawText(L, font, s, m.text, x0, y, dimInk(scene));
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
                 std::min(y, bottom - m.line), dimInk(scene));
        y += m.line;
    }
    // The marks' meanings.
    // (in up to three lines: a highlight's count and expression are read whole, not cut after the count)
    auto markEntry = [&](const Rgba& colour, const std::string& text, const char* kind) {
        if (y + m.line > bottom) return;
        int side = 0;
        const std::vector<std::uint32_t> r = legend::ring(0.5f * static_cast<float>(m.text) - 1.0f, colour, side);
        L.addImage(x0, y + (m.line - side) / 2, side, side, r);
        const int lines = std::clamp((bottom - y) / m.line, 1, 3);
        PlacedLegend pe;
        pe.kind = kind;
        pe.dimension = text;
        pe.x = x0, pe.y = y, pe.width = legendW;
        for (const std::string& s : wrapText(font, text, m.text, legendW - side - 4, lines)) {
            drawText(L, font, s, m.text, x0 + side + 4, y, dimInk(scene));
            pe.title += (pe.title.empty() ? "" : " ") + s;
            y += m.line;
        }
        pe.height = y - pe.y;
        f.layout.entries.push_back(std::move(pe));
    };
    if (!g.records.highlight.empty())
        markEntry(kHighlightRing, highlightEntryText(g.records), "highlight");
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
        const std::vector<std::uint32_t> img = legend::ring(r, (mark & kMarkHighlighted) ? kHighlightRing : kDefaultedRing, side);
        f.sprites.addImage(static_cast<int>(std::lround(s.x - 0.5f * static_cast<float>(side))), static_cast<int>(std::lround(s.y - 0.5f * static_cast<float>(side))),
                           side, side, img);
    }
}

// Text labels beside the labelled glyphs (--label), nearest first, each clear of the labels before it,
// of the legend's column and of the picture's edges; at most kMaxLabels.
constexpr std::size_t kMaxLabels = 300;

void drawLabels(FrameList& f, const Scene& scene, const Font& font, const Metrics& m) {
    const std::vector<std::string>& labels = scene.guides->labels;
    const Camera& cam = f.camera;
    struct Candidate {
        std::size_t glyph;
        glm::vec3 s;
        float r;
    };
    std::vector<Candidate> candidates;
    std::size_t labelled = 0;
    const std::size_t n = std::min(labels.size(), scene.glyphs.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (labels[i].empty() || !(scene.glyphs[i].opacity > 0.0f)) continue;
        ++labelled;
        const Placement p = placeGlyph(scene.glyphs[i], scene.prefs);
        const glm::vec3 s = cam.project(p.centre, f.width, f.height);
        if (!(s.z > 0.0f) && cam.projection == Projection::Perspective) continue;
        if (s.x < 0 || s.y < 0 || s.x > static_cast<float>(f.width) || s.y > static_cast<float>(f.height)) continue;
        candidates.push_back({i, s, std::max(4.0f, 1.45f * p.halfSize * cam.pixelsPerUnit(s.z, f.height))});
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.s.z < b.s.z; });
    const float right = static_cast<float>(f.layout.legendWidth > 0 ? f.layout.legendX - m.pad / 2 : f.width);
    std::vector<Box> kept;
    for (const Candidate& c : candidates) {
        if (kept.size() >= kMaxLabels) break;
        const Text t = measure(font, fitText(font, labels[c.glyph], m.text, 12 * m.text), m.text);
        // right of the glyph, else left of it, above it or below it: the first place clear of the rest
        const float w = 0.5f * static_cast<float>(t.width), h = 0.5f * static_cast<float>(t.height), d = c.r + 2.0f;
        const glm::vec2 places[] = {{c.s.x + d + w, c.s.y}, {c.s.x - d - w, c.s.y}, {c.s.x, c.s.y - d - h}, {c.s.x, c.s.y + d + h}};
        std::optional<Box> placed;
        for (const glm::vec2& at : places) {
            const Box b = boxAt(at, t);
            if (b.x0 < 0 || b.y0 < 0 || b.x1 > right || b.y1 > static_cast<float>(f.height)) continue;
            if (std::any_of(kept.begin(), kept.end(), [&](const Box& k) { return k.overlaps(b, 1.0f); })) continue;
            placed = b;
            break;
        }
        if (!placed) continue;
        const Box b = *placed;
        kept.push_back(b);
        drawText(f.sprites, font, t.text, m.text, static_cast<int>(b.x0), static_cast<int>(b.y0), textInk(scene));
        f.layout.labels.push_back({c.glyph, t.text, {0.5f * (b.x0 + b.x1), 0.5f * (b.y0 + b.y1)}});
    }
    f.layout.labelsLeftOut = labelled - f.layout.labels.size();
}

// The plain overlay of a scene without guides: the grid, the X, Y, Z axes and their stroked letters.
void plainOverlay(FrameList& f) {
    f.lines = gridAndAxes();
    const std::vector<LineSegment> labels = axisLabels(f.camera, f.width, f.height);
    f.lines.insert(f.lines.end(), labels.begin(), labels.end());
}

}  // namespace

int overlayTextPixels(int height) { return std::clamp(6 + height / 80, 9, 24); }

OverlayMargins overlayMargins(const Scene& scene, int width, int height, OverlayPart part) {
    OverlayMargins o;
    if (!scene.guides) return o;
    const Font& font = Font::standard();
    const Metrics m = metrics(font, height);
    o.left = o.top = o.right = o.bottom = m.pad;
    if (scene.prefs.legend && part != OverlayPart::Plot) {
        const int lw = legendWidth(*scene.guides, font, m, width);
        if (lw > 0) o.right += lw + m.pad;
        o.bottom += static_cast<int>(notes(*scene.guides, font, m, width, lw).size()) * m.line + m.text / 2;
    }
    return o;
}

int glyphAreaRight(const Scene& scene, int width, int height) {
    if (!scene.guides || !scene.type || !scene.prefs.legend) return width;
    const Font& font = Font::standard();
    const Metrics m = metrics(font, height);
    const int lw = legendWidth(*scene.guides, font, m, width);
    const int right = width - m.pad - lw - m.pad / 2;
    // an image too small for the legend's column beside the plot (under twice its width): not cut
    return lw > 0 && right >= width / 2 ? right : width;
}

namespace {

void drawOverlay(FrameList& f, const Scene& scene, GlyphResources& res, OverlayPart part) {
    f.lines.clear();
    f.sprites.clear();
    f.layout.clear();
    if (!scene.guides || !scene.type) {
        if (scene.prefs.grid && part != OverlayPart::Legend) plainOverlay(f);
        return;
    }
    const PlotGuides& g = *scene.guides;
    const Font& font = Font::standard();
    const Metrics m = metrics(font, f.height);
    const int W = f.width, H = f.height;
    const bool plot = part != OverlayPart::Legend, legend = scene.prefs.legend && part != OverlayPart::Plot;
    std::vector<AxisPlan> plans;
    if (scene.prefs.axes && plot) plans = planAxes(g, f.camera, W, H, font, m);
    if (plot) axisLines(f.lines, g, plans, f.camera, scene.prefs.grid);
    if (scene.prefs.legend && plot) drawMarks(f, scene);
    if (scene.prefs.axes && plot) {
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
                drawText(f.sprites, font, a.labels[i].text, m.text, static_cast<int>(b.x0), static_cast<int>(b.y0), std::isnan(a.ticks[i].value) ? dimInk(scene) : textInk(scene));
                pa.ticks.push_back({a.ticks[i].value, a.ticks[i].label, a.anchor[i], a.centre[i]});
            }
            const Box t = boxAt(a.titleCentre, a.title);
            drawText(f.sprites, font, a.title.text, m.text, static_cast<int>(t.x0), static_cast<int>(t.y0), textInk(scene));
            f.layout.axesPlaced.push_back(std::move(pa));
        }
    }
    if (legend) {
        f.layout.legend = true;
        const int lw = legendWidth(g, font, m, W);
        if (lw > 0) drawLegend(f, scene, res, g, font, m, lw);
        f.layout.notes = notes(g, font, m, W, lw);
        int y = H - m.pad - static_cast<int>(f.layout.notes.size()) * m.line;
        for (const std::string& line : f.layout.notes) {
            drawText(f.sprites, font, line, m.text, m.pad, y, dimInk(scene));
            y += m.line;
        }
    }
    if (!g.labels.empty() && plot) drawLabels(f, scene, font, m);
    f.sprites.finish();
}

}  // namespace

void buildOverlay(FrameList& f, const Scene& scene, GlyphResources& res, OverlayPart part) {
    drawOverlay(f, scene, res, part);
    // The grid and axis lines, drawn in white by default, in the background's ink.
    const glm::vec3 ink = overlayInk(scene.prefs.background).line;
    if (ink != glm::vec3(1.0f))
        for (LineSegment& l : f.lines)
            if (!l.over && l.colour == glm::vec3(1.0f)) l.colour = ink;
}

Camera frameCamera(const Camera& camera, const Scene& scene, int W, int H, OverlayPart part) {
    Camera cam = camera;
    const float userZoom = camera.zoom;
    const OverlayMargins margins = overlayMargins(scene, W, H, part);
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
