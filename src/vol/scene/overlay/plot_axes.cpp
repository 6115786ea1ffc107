#include "vol/scene/overlay/plot_axes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "vol/base/text.h"
#include "vol/scene/overlay/plot_overlay.h"

namespace vol::plot {

// ---- text placement ----

// Half the extent of a w x h box along unit direction d.
float extentAlong(glm::vec2 d, float w, float h) { return 0.5f * (std::abs(d.x) * w + std::abs(d.y) * h); }


Text measure(const Font& font, const std::string& s, int size) { return {s, font.width(s, size), font.ascent(size) + font.descent(size)}; }

Box boxAt(glm::vec2 centre, const Text& t) {
    Box b;
    b.add(std::round(centre.x - 0.5f * static_cast<float>(t.width)), std::round(centre.y - 0.5f * static_cast<float>(t.height)));
    b.add(b.x0 + static_cast<float>(t.width), b.y0 + static_cast<float>(t.height));
    return b;
}

void drawText(SpriteLayer& layer, const Font& font, const std::string& s, int size, int x, int y, const Rgba& colour) {
    if (s.empty()) return;
    layer.addText(font.render(s, size), x, y, colour, s, size);
}

// ---- axes ----

// The cube edge an axis is drawn along: the lowest of the four on screen for x and z, the leftmost for
// y (the silhouette, in front of the data's back walls).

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

}  // namespace vol::plot
