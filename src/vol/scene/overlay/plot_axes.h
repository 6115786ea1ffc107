#pragma once
// The plot overlay's text placement and axes (scene/overlay/plot_overlay.cpp builds the overlay): the
// metrics of its text, the boxes its labels take, each axis's edge, ticks, labels and title, and the
// grid and axis lines.
#include <algorithm>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "vol/scene/camera/camera.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/scene/overlay/guides.h"
#include "vol/scene/overlay/text.h"

namespace vol::plot {

inline constexpr Rgba kDefaultedRing{1.0f, 0.55f, 0.1f, 1.0f};
inline constexpr Rgba kHighlightRing{1.0f, 1.0f, 0.3f, 1.0f};
inline constexpr float kGridIntensity = 0.35f, kGridAlpha = 0.6f;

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
float extentAlong(glm::vec2 d, float w, float h);

struct Text {
    std::string text;
    int width = 0, height = 0;
};

Text measure(const Font& font, const std::string& s, int size);

Box boxAt(glm::vec2 centre, const Text& t);

void drawText(SpriteLayer& layer, const Font& font, const std::string& s, int size, int x, int y, const Rgba& colour);

// ---- axes ----

// The cube edge an axis is drawn along: the lowest of the four on screen for x and z, the leftmost for
// y (the silhouette, in front of the data's back walls).
struct AxisEdge {
    int axis = 0;
    glm::vec3 origin{0};   // the edge's point at t = 0
    glm::vec3 outward{0};  // unit, away from the cube's centre, perpendicular to the axis
};

AxisEdge chooseEdge(int a, const Camera& cam, int W, int H);

glm::vec3 edgePoint(const AxisEdge& e, float t);

glm::vec2 px(const Camera& cam, const glm::vec3& p, int W, int H);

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

Metrics metrics(const Font& font, int height);

std::string axisTitle(const AxisGuide& g);

AxisPlan planAxis(const AxisGuide& g, const Camera& cam, int W, int H, const Font& font, const Metrics& m);

std::vector<AxisPlan> planAxes(const PlotGuides& g, const Camera& cam, int W, int H, const Font& font, const Metrics& m);

// The grid on the three walls farthest from the eye, at each axis's ticks (borders always), the axis
// lines and their tick marks.
void axisLines(std::vector<LineSegment>& lines, const PlotGuides& g, const std::vector<AxisPlan>& plans, const Camera& cam, bool grid);

}  // namespace vol::plot
