// The viewer's "Find and filter" panel (DESIGN 11, seed H.3 task 5): a search field that highlights the
// records an expression matches and flies to them, and a range per dimension (brushing) whose records
// outside are not drawn. Both speak the expression language of --where and --highlight (data/filter.h),
// so the account of records and the legend say what the panel did in the same words.
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "app.h"
#include "vol/base/error.h"
#include "vol/base/text.h"
#include "vol/data/filter.h"
#include "vol/scene/overlay/ticks.h"

namespace vol::viewer {

namespace {

// Two expressions that must both hold ("" is no condition).
std::string bothOf(const std::string& a, const std::string& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return "(" + a + ") and (" + b + ")";
}

// A slider's value on a grid of about a thousandth of the range, a power of ten (so that the expression
// and the account of records read 0.492, not 0.49267631769180298).
double sliderStep(double v, double range) {
    if (!(range > 0)) return v;
    const int decimals = static_cast<int>(std::floor(std::log10(range / 1000.0)));
    const double step = std::pow(10.0, decimals);
    const std::string text = fmt::format("{:.{}f}", std::round(v / step) * step, std::max(0, -decimals));
    return std::stod(text);
}

}  // namespace

void App::initBrushes() {
    brushes_.assign(table_.columnCount(), {});
    for (std::size_t c = 0; c < table_.columnCount(); ++c) {
        const Column& col = table_.column(c);
        Brush& b = brushes_[c];
        const auto range = col.range();
        b.usable = range && col.kind != ColumnKind::Nominal;
        if (range) b.min = b.lo = range->first, b.max = b.hi = range->second;
        b.inRange = col.size() - col.missingCount();
    }
    // The ranges start again: what --where keeps (per record of this table), as given.
    const bool where = whereKeep_.size() == table_.rows();
    options_.keep = where ? whereKeep_ : std::vector<std::uint8_t>();
    options_.whereText = where ? whereText_ : std::string();
    kept_ = where ? static_cast<std::size_t>(std::count(whereKeep_.begin(), whereKeep_.end(), std::uint8_t{1})) : table_.rows();
    findError_.clear();
    const bool highlight = options_.highlight.size() == table_.rows();
    foundCount_ = highlight ? static_cast<std::size_t>(std::count(options_.highlight.begin(), options_.highlight.end(), std::uint8_t{1})) : 0;
}

void App::setBrush(std::size_t column, double lo, double hi) {
    Brush& b = brushes_.at(column);
    if (!b.usable || !std::isfinite(lo) || !std::isfinite(hi)) return;
    if (lo > hi) std::swap(lo, hi);
    lo = std::clamp(lo, b.min, b.max), hi = std::clamp(hi, b.min, b.max);
    if (lo == b.lo && hi == b.hi) return;
    b.lo = lo, b.hi = hi;
    const Column& col = table_.column(column);
    b.inRange = 0;
    for (std::size_t r = 0; r < col.size(); ++r) b.inRange += !col.isMissing(r) && col.values[r] >= lo && col.values[r] <= hi;
    applyFilters();
}

void App::clearBrushes() {
    bool any = false;
    for (std::size_t c = 0; c < brushes_.size(); ++c) {
        Brush& b = brushes_[c];
        if (!b.active()) continue;
        any = true;
        b.lo = b.min, b.hi = b.max;
        b.inRange = table_.column(c).size() - table_.column(c).missingCount();
    }
    if (any) applyFilters();
}

// The ranges, each a comparison of the filter language, ANDed with --where: what is drawn, and the
// words the account uses ("X" >= 0.2 and "Y" in 0.1..0.4). Each range is evaluated alone, so that any
// number of them stays within the language's limits.
void App::applyFilters() {
    std::string ranges;
    std::vector<std::uint8_t> keep = whereKeep_.size() == table_.rows() ? whereKeep_ : std::vector<std::uint8_t>();
    for (std::size_t c = 0; c < brushes_.size(); ++c) {
        const Brush& b = brushes_[c];
        if (!b.active()) continue;
        const std::string name = doubleQuotedName(table_.column(c).name);
        const std::string term = b.hi >= b.max   ? fmt::format("{} >= {}", name, b.lo)
                                 : b.lo <= b.min ? fmt::format("{} <= {}", name, b.hi)
                                                 : fmt::format("{} in {}..{}", name, b.lo, b.hi);
        ranges += (ranges.empty() ? "" : " and ") + term;
        std::vector<std::uint8_t> inside;
        try {
            inside = RecordFilter::parse(term, table_, "range").evaluate(table_);
        } catch (const InputError& e) {  // a column name beyond the language's limits: that range is not applied
            findError_ = e.what();
            continue;
        }
        if (keep.empty()) keep = std::move(inside);
        else
            for (std::size_t r = 0; r < keep.size(); ++r) keep[r] = keep[r] && inside[r];
    }
    kept_ = keep.empty() ? table_.rows() : static_cast<std::size_t>(std::count(keep.begin(), keep.end(), std::uint8_t{1}));
    options_.keep = std::move(keep);
    options_.whereText = bothOf(whereKeep_.size() == table_.rows() ? whereText_ : std::string(), ranges);
    rebuildInstances();
}

void App::find(const std::string& expression) {
    std::vector<std::uint8_t> match;
    try {
        match = RecordFilter::parse(expression, table_, "find").evaluate(table_);
    } catch (const InputError& e) {
        findError_ = e.what();
        return;
    }
    findError_.clear();
    findText_ = expression;
    foundCount_ = static_cast<std::size_t>(std::count(match.begin(), match.end(), std::uint8_t{1}));
    options_.highlight = std::move(match);
    options_.highlightText = expression;
    rebuildInstances();
    flyToHighlighted();
}

void App::clearFind() {
    findError_.clear();
    foundCount_ = 0;
    if (options_.highlight.empty()) return;
    options_.highlight.clear();
    options_.highlightText.clear();
    rebuildInstances();
}

// Turns nothing, moves the target to the centre of the drawn matches and zooms so that they fill about
// half the view (never out beyond the framed home view, never in more than 20 times).
void App::flyToHighlighted() {
    glm::vec3 lo(1e30f), hi(-1e30f);
    std::size_t n = 0;
    float reach = 0.0f;
    for (std::size_t g = 0; g < scene_.glyphs.size(); ++g) {
        if (g >= scene_.marks.size() || !(scene_.marks[g] & kMarkHighlighted)) continue;
        const Placement p = placeGlyph(scene_.glyphs[g], scene_.prefs);
        lo = glm::min(lo, p.centre), hi = glm::max(hi, p.centre);
        reach = std::max(reach, p.halfSize);
        ++n;
    }
    if (n == 0) return;
    const Camera home = homeCamera();
    const float radius = 0.5f * glm::length(hi - lo) + 2.0f * reach;
    Camera next = camera_;
    next.target = 0.5f * (lo + hi);
    const float depth = glm::dot(next.target - next.eye(), next.forward());
    const float want = radius / 0.5f;  // half the view's height
    next.zoom = std::clamp(camera_.zoom * next.halfViewAt(depth) / want, home.zoom, 20.0f * home.zoom);
    camera_ = next;
    lastMotion_ = time_;
}

void App::setClusters(const std::string& text) {
    clusterError_.clear();
    const std::optional<ClusterSpec> before = options_.cluster;
    try {
        if (text.empty()) options_.cluster.reset();
        else {
            ClusterSpec spec = parseClusterSpec(text);
            spec.seed = before ? before->seed : 1;
            options_.cluster = spec;
        }
    } catch (const InputError& e) {
        clusterError_ = e.what();
        return;
    }
    const std::string said = message_;
    rebuildInstances();
    if (options_.cluster && !scene_.clusters) {  // rebuildInstances drew the records without it, and says why
        clusterError_ = message_;
        message_ = said;
        options_.cluster = before;
        rebuildInstances();
    }
}

void App::drawFindPanel() {
    // The search.
    ImGui::TextDisabled("find: an expression, e.g. Price > 4000 and Make == 'Alder'");
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 110.0f);
    const bool enter = ImGui::InputText("##find", &findText_, ImGuiInputTextFlags_EnterReturnsTrue);
    remember("field:find");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("comparisons < <= > >= == != on column names, X in LO..HI, and/or/not, parentheses;\n"
                          "'text' for categories and dates; \"quoted names\" for names with spaces");
    ImGui::SameLine();
    if (ImGui::Button("Find") || enter) find(findText_);
    remember("button:find");
    ImGui::SameLine();
    if (ImGui::Button("Clear")) clearFind();
    remember("button:clear-find");
    if (!findError_.empty()) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s", findError_.c_str());
        ImGui::PopTextWrapPos();
    } else if (!options_.highlightText.empty()) {
        ImGui::Text("%zu of %zu records match, highlighted", foundCount_, table_.rows());
        ImGui::SameLine();
        if (ImGui::SmallButton("fly to them")) flyToHighlighted();
        remember("button:fly-to-found");
    }
    // Cluster glyphs.
    ImGui::Separator();
    ImGui::TextDisabled("clusters: k-means:K[:DIMS] or a column; each group one glyph");
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 140.0f);
    const bool group = ImGui::InputText("##cluster", &clusterText_, ImGuiInputTextFlags_EnterReturnsTrue);
    remember("field:cluster");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("k-means:K groups by k-means++ on the dimensions driving x, y, z (k-means:K:A,B on A and B);\n"
                          "a column name groups by its values. Zoom into a cluster glyph to see its records.");
    ImGui::SameLine();
    if (ImGui::Button("Group") || group) setClusters(clusterText_);
    remember("button:cluster");
    ImGui::SameLine();
    ImGui::BeginDisabled(!options_.cluster);
    if (ImGui::Button("Ungroup")) setClusters("");
    ImGui::EndDisabled();
    remember("button:uncluster");
    if (!clusterError_.empty()) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s", clusterError_.c_str());
        ImGui::PopTextWrapPos();
    } else if (scene_.clusters) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::Text("%zu cluster glyphs, %s", scene_.clusters->groups.size(), scene_.clusters->method.c_str());
        ImGui::PopTextWrapPos();
    }
    // The ranges.
    ImGui::Separator();
    ImGui::TextDisabled("ranges: records outside are not drawn (counted)");
    std::size_t active = 0;
    for (const Brush& b : brushes_) active += b.active();
    ImGui::Text("%zu of %zu records inside every range%s", kept_, table_.rows(), whereKeep_.empty() ? "" : " and --where");
    ImGui::SameLine();
    ImGui::BeginDisabled(active == 0);
    if (ImGui::SmallButton("reset ranges")) clearBrushes();
    ImGui::EndDisabled();
    remember("button:reset-ranges");
    const float nameWidth = 110.0f, countWidth = 48.0f;
    const float slider = std::max(40.0f, 0.5f * (ImGui::GetContentRegionAvail().x - nameWidth - countWidth - 3.0f * ImGui::GetStyle().ItemSpacing.x));
    for (std::size_t c = 0; c < brushes_.size(); ++c) {
        const Brush& b = brushes_[c];
        if (!b.usable) continue;
        const Column& col = table_.column(c);
        ImGui::PushID(static_cast<int>(c));
        // the name, cut to its column (the whole name in the tooltip)
        std::string shown = col.name;
        while (shown.size() > 1 && ImGui::CalcTextSize(shown.c_str()).x > nameWidth) shown.pop_back();
        if (shown.size() < col.name.size()) shown += "~";
        ImGui::TextUnformatted(shown.c_str());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: %s .. %s", col.name.c_str(), formatValue(col, b.lo).c_str(), formatValue(col, b.hi).c_str());
        ImGui::SameLine(nameWidth + ImGui::GetStyle().WindowPadding.x);
        // sliders edit floats; an end left at the column's own end keeps its exact value
        auto edit = [&](const char* id, double value, const std::string& widget) {
            float v = static_cast<float>(value);
            ImGui::SetNextItemWidth(slider);
            const std::string label = formatValue(col, value);
            const bool changed = ImGui::SliderFloat(id, &v, static_cast<float>(b.min), static_cast<float>(b.max), label.c_str());
            remember(widget + col.name);
            if (!changed) return value;
            if (v <= static_cast<float>(b.min)) return b.min;
            if (v >= static_cast<float>(b.max)) return b.max;
            return sliderStep(static_cast<double>(v), b.max - b.min);
        };
        const double lo = edit("##lo", b.lo, "range-lo:");
        ImGui::SameLine();
        const double hi = edit("##hi", b.hi, "range-hi:");
        ImGui::SameLine();
        ImGui::TextDisabled("%zu", b.inRange);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("records of %s inside its range", col.name.c_str());
        if (lo != b.lo || hi != b.hi) setBrush(c, std::min(lo, hi), std::max(lo, hi));
        ImGui::PopID();
    }
}

}  // namespace vol::viewer
