// The viewer's "Find and filter" panel (DESIGN 11, seed H.3 task 5): a search field that highlights the
// records an expression matches and flies to them, and a range per dimension (brushing) whose records
// outside are not drawn. Both speak the expression language of --where and --highlight (data/filter.h),
// so the account of records and the legend say what the panel did in the same words.
#include "find_panel.h"

#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "app.h"
#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/data/csv_writer.h"
#include "vol/scene/picking.h"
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

void errorText(const std::string& text) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s", text.c_str());
    ImGui::PopTextWrapPos();
}

}  // namespace

std::vector<std::uint8_t> evaluateAgain(std::string& text, const Table& next, const char* what, std::vector<std::string>& notes) {
    if (text.empty()) return {};
    try {
        return RecordFilter::parse(text, next, what).evaluate(next);
    } catch (const InputError&) {
        notes.push_back(fmt::format("{} dropped ({})", what, text));
        text.clear();
        return {};
    }
}

void FindFilter::reevaluateWhere(const Table& next, std::vector<std::string>& notes) {
    whereKeep_ = evaluateAgain(whereText_, next, "--where", notes);
}

void FindFilter::reset(const Table& table, ViewerOptions& options) {
    brushes_.assign(table.columnCount(), {});
    for (std::size_t c = 0; c < table.columnCount(); ++c) {
        const Column& col = table.column(c);
        Brush& b = brushes_[c];
        const auto range = col.range();
        b.usable = range && col.kind != ColumnKind::Nominal;
        if (range) b.min = b.lo = range->first, b.max = b.hi = range->second;
        b.inRange = col.size() - col.missingCount();
    }
    // The ranges start again: what --where keeps (per record of this table), as given.
    const bool where = whereKeep_.size() == table.rows();
    options.keep = where ? whereKeep_ : std::vector<std::uint8_t>();
    options.whereText = where ? whereText_ : std::string();
    kept_ = where ? static_cast<std::size_t>(std::count(whereKeep_.begin(), whereKeep_.end(), std::uint8_t{1})) : table.rows();
    findError_.clear();
    const bool highlight = options.highlight.size() == table.rows();
    foundCount_ = highlight ? static_cast<std::size_t>(std::count(options.highlight.begin(), options.highlight.end(), std::uint8_t{1})) : 0;
}

bool FindFilter::setBrush(const Table& table, std::size_t column, double lo, double hi) {
    Brush& b = brushes_.at(column);
    if (!b.usable || !std::isfinite(lo) || !std::isfinite(hi)) return false;
    if (lo > hi) std::swap(lo, hi);
    lo = std::clamp(lo, b.min, b.max), hi = std::clamp(hi, b.min, b.max);
    if (lo == b.lo && hi == b.hi) return false;
    b.lo = lo, b.hi = hi;
    const Column& col = table.column(column);
    b.inRange = 0;
    for (std::size_t r = 0; r < col.size(); ++r) b.inRange += !col.isMissing(r) && col.values[r] >= lo && col.values[r] <= hi;
    return true;
}

bool FindFilter::clearBrushes(const Table& table) {
    bool any = false;
    for (std::size_t c = 0; c < brushes_.size(); ++c) {
        Brush& b = brushes_[c];
        if (!b.active()) continue;
        any = true;
        b.lo = b.min, b.hi = b.max;
        b.inRange = table.column(c).size() - table.column(c).missingCount();
    }
    return any;
}

// The words the account uses ("X" >= 0.2 and "Y" in 0.1..0.4). Each range is evaluated alone, so that
// any number of them stays within the language's limits.
void FindFilter::filter(const Table& table, ViewerOptions& options) {
    std::string ranges;
    std::vector<std::uint8_t> keep = whereKeep_.size() == table.rows() ? whereKeep_ : std::vector<std::uint8_t>();
    for (std::size_t c = 0; c < brushes_.size(); ++c) {
        const Brush& b = brushes_[c];
        if (!b.active()) continue;
        const std::string name = doubleQuotedName(table.column(c).name);
        const std::string term = b.hi >= b.max   ? fmt::format("{} >= {}", name, b.lo)
                                 : b.lo <= b.min ? fmt::format("{} <= {}", name, b.hi)
                                                 : fmt::format("{} in {}..{}", name, b.lo, b.hi);
        ranges += (ranges.empty() ? "" : " and ") + term;
        std::vector<std::uint8_t> inside;
        try {
            inside = RecordFilter::parse(term, table, "range").evaluate(table);
        } catch (const InputError& e) {  // a column name beyond the language's limits: that range is not applied
            findError_ = e.what();
            continue;
        }
        if (keep.empty()) keep = std::move(inside);
        else
            for (std::size_t r = 0; r < keep.size(); ++r) keep[r] = keep[r] && inside[r];
    }
    kept_ = keep.empty() ? table.rows() : static_cast<std::size_t>(std::count(keep.begin(), keep.end(), std::uint8_t{1}));
    options.keep = std::move(keep);
    options.whereText = bothOf(whereKeep_.size() == table.rows() ? whereText_ : std::string(), ranges);
}

bool FindFilter::find(const Table& table, const std::string& expression, ViewerOptions& options) {
    std::vector<std::uint8_t> match;
    try {
        match = RecordFilter::parse(expression, table, "find").evaluate(table);
    } catch (const InputError& e) {
        findError_ = e.what();
        return false;
    }
    findError_.clear();
    findText_ = expression;
    foundCount_ = static_cast<std::size_t>(std::count(match.begin(), match.end(), std::uint8_t{1}));
    options.highlight = std::move(match);
    options.highlightText = expression;
    return true;
}

std::optional<std::string> selectionExpression(std::span<const std::uint8_t> selected) {
    std::string expr;
    std::size_t runs = 0;
    for (std::size_t r = 0; r < selected.size(); ++r) {
        if (!selected[r]) continue;
        std::size_t end = r;
        while (end + 1 < selected.size() && selected[end + 1]) ++end;
        if (++runs > kMaxFilterComparisons) return std::nullopt;
        expr += (expr.empty() ? "" : " or ") + (end == r ? fmt::format("@row == {}", r) : fmt::format("@row in {}..{}", r, end));
        if (expr.size() > kMaxFilterBytes) return std::nullopt;
        r = end;
    }
    if (expr.empty()) return std::nullopt;
    return expr;
}

void FindFilter::select(std::vector<std::uint8_t> perRecord, std::string text, ViewerOptions& options) {
    findError_.clear();
    foundCount_ = static_cast<std::size_t>(std::count(perRecord.begin(), perRecord.end(), std::uint8_t{1}));
    // the selection as an expression in the find field, where the language can hold it
    const std::optional<std::string> expr = selectionExpression(perRecord);
    findText_ = expr ? *expr : std::string();
    selectionUnwritten_ = !expr && foundCount_ > 0;
    options.highlight = std::move(perRecord);
    options.highlightText = std::move(text);
}

bool FindFilter::clearFind(ViewerOptions& options) {
    findError_.clear();
    foundCount_ = 0;
    if (options.highlight.empty()) return false;
    options.highlight.clear();
    options.highlightText.clear();
    return true;
}

void FindFilter::drawQuickFind(App& app, WidgetMap& widgets) {
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 50.0f);
    const bool enter = ImGui::InputTextWithHint("##quick-find", "find: Price > 4000", &findText_, ImGuiInputTextFlags_EnterReturnsTrue);
    widgets.remember("field:quick-find");
    if (ImGui::IsItemHovered()) {
        if (!findError_.empty()) ImGui::SetTooltip("%s", findError_.c_str());
        else ImGui::SetTooltip("highlight the records where an expression holds (Find and filter has more); %zu found", foundCount_);
    }
    ImGui::SameLine();
    if (ImGui::Button("Find##quick") || enter) app.find(findText_);
    widgets.remember("button:quick-find");
}

void FindFilter::draw(App& app, const ViewerOptions& options, WidgetMap& widgets) {
    // The search.
    ImGui::TextDisabled("find: an expression, e.g. Price > 4000 and Make == 'Alder'");
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 110.0f);
    const bool enter = ImGui::InputText("##find", &findText_, ImGuiInputTextFlags_EnterReturnsTrue);
    widgets.remember("field:find");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("comparisons < <= > >= == != on column names, X in LO..HI, and/or/not, parentheses;\n"
                          "'text' for categories and dates; \"quoted names\" for names with spaces");
    ImGui::SameLine();
    if (ImGui::Button("Find") || enter) app.find(findText_);
    widgets.remember("button:find");
    ImGui::SameLine();
    if (ImGui::Button("Clear")) app.clearFind();
    widgets.remember("button:clear-find");
    if (!findError_.empty()) {
        errorText(findError_);
    } else if (!options.highlightText.empty()) {
        ImGui::Text("%zu of %zu records %s, highlighted", foundCount_, app.table().rows(),
                    options.highlightText == kBoxSelection ? "selected" : "match");
        if (options.highlightText == kBoxSelection && selectionUnwritten_)
            ImGui::TextDisabled("(too scattered to write as an expression: Export selection writes it)");
        ImGui::SameLine();
        if (ImGui::SmallButton("fly to them")) app.flyToHighlighted();
        widgets.remember("button:fly-to-found");
        // The highlighted records to a file, every column of the source.
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 130.0f);
        ImGui::InputText("##export", &exportPath_);
        widgets.remember("field:export");
        ImGui::SameLine();
        if (ImGui::Button("Export selection")) {
            const std::string why = app.exportSelection(exportPath_);
            exportFailed_ = !why.empty();
            exportMessage_ = exportFailed_ ? why : fmt::format("wrote {} ({} records)", exportPath_, foundCount_);
        }
        widgets.remember("button:export-selection");
    }
    if (!exportMessage_.empty()) exportFailed_ ? errorText(exportMessage_) : ImGui::TextDisabled("%s", exportMessage_.c_str());
    // Cluster glyphs.
    ImGui::Separator();
    ImGui::TextDisabled("clusters: k-means:K[:DIMS] or a column; each group one glyph");
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 140.0f);
    const bool group = ImGui::InputText("##cluster", &clusterText_, ImGuiInputTextFlags_EnterReturnsTrue);
    widgets.remember("field:cluster");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("k-means:K groups by k-means++ on the dimensions driving x, y, z (k-means:K:A,B on A and B);\n"
                          "a column name groups by its values. Zoom into a cluster glyph to see its records.");
    ImGui::SameLine();
    if (ImGui::Button("Group") || group) app.setClusters(clusterText_);
    widgets.remember("button:cluster");
    ImGui::SameLine();
    ImGui::BeginDisabled(!options.cluster);
    if (ImGui::Button("Ungroup")) app.setClusters("");
    ImGui::EndDisabled();
    widgets.remember("button:uncluster");
    if (!clusterError_.empty()) {
        errorText(clusterError_);
    } else if (const Scene& scene = app.scene(); scene.clusters) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::Text("%zu cluster glyphs, %s", scene.clusters->groups.size(), scene.clusters->method.c_str());
        ImGui::PopTextWrapPos();
    }
    drawRanges(app, widgets);
}

void FindFilter::drawRanges(App& app, WidgetMap& widgets) {
    const Table& table = app.table();
    ImGui::Separator();
    ImGui::TextDisabled("ranges: records outside are not drawn (counted)");
    std::size_t active = 0;
    for (const Brush& b : brushes_) active += b.active();
    ImGui::Text("%zu of %zu records inside every range%s", kept_, table.rows(), whereKeep_.empty() ? "" : " and --where");
    ImGui::SameLine();
    ImGui::BeginDisabled(active == 0);
    if (ImGui::SmallButton("reset ranges")) app.clearBrushes();
    ImGui::EndDisabled();
    widgets.remember("button:reset-ranges");
    const float nameWidth = 110.0f, countWidth = 48.0f;
    const float slider = std::max(40.0f, 0.5f * (ImGui::GetContentRegionAvail().x - nameWidth - countWidth - 3.0f * ImGui::GetStyle().ItemSpacing.x));
    for (std::size_t c = 0; c < brushes_.size(); ++c) {
        const Brush& b = brushes_[c];
        if (!b.usable) continue;
        const Column& col = table.column(c);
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
            widgets.remember(widget + col.name);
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
        if (lo != b.lo || hi != b.hi) app.setBrush(c, std::min(lo, hi), std::max(lo, hi));
        ImGui::PopID();
    }
}

// ---- the viewer's find and filter ----

void App::setBrush(std::size_t column, double lo, double hi) {
    if (!filter_.setBrush(table_, column, lo, hi)) return;
    filter_.filter(table_, options_);
    rebuildInstances();
}

void App::clearBrushes() {
    if (!filter_.clearBrushes(table_)) return;
    filter_.filter(table_, options_);
    rebuildInstances();
}

void App::find(const std::string& expression) {
    if (!filter_.find(table_, expression, options_)) return;
    rehighlight();
    flyToHighlighted();
}

std::size_t App::selectInBox(float x0, float y0, float x1, float y1, SelectMode mode) {
    const float lx = std::min(x0, x1), hx = std::max(x0, x1), ly = std::min(y0, y1), hy = std::max(y0, y1);
    const std::vector<glm::vec2> box = {{lx, ly}, {hx, ly}, {hx, hy}, {lx, hy}};
    std::vector<std::size_t> records;
    for (std::size_t g : glyphsInPolygon(scene_, camera_, view_.width(), view_.height(), box)) records.push_back(scene_.glyphs[g].record);
    return selectRecords(records, mode);
}

std::size_t App::selectInPolygon(std::span<const glm::vec2> polygon, SelectMode mode) {
    std::vector<std::size_t> records;
    for (std::size_t g : glyphsInPolygon(scene_, camera_, view_.width(), view_.height(), polygon)) records.push_back(scene_.glyphs[g].record);
    return selectRecords(records, mode);
}

std::size_t App::selectRecords(std::span<const std::size_t> records, SelectMode mode) {
    // a find's matches are a selection too: Shift and Ctrl change them
    std::vector<std::uint8_t> chosen = options_.highlight.size() == table_.rows() ? options_.highlight : std::vector<std::uint8_t>(table_.rows(), 0);
    if (mode == SelectMode::Replace) std::fill(chosen.begin(), chosen.end(), std::uint8_t{0});
    for (std::size_t r : records)
        if (r < chosen.size()) chosen[r] = mode == SelectMode::Remove ? 0 : 1;
    if (std::find(chosen.begin(), chosen.end(), std::uint8_t{1}) == chosen.end()) {  // nothing selected: no highlight, nothing dimmed
        if (filter_.clearFind(options_)) rehighlight();
        return 0;
    }
    filter_.select(std::move(chosen), kBoxSelection, options_);
    rehighlight();
    return filter_.found();
}

std::vector<std::size_t> App::selectedRecords() const {
    std::vector<std::size_t> rows;
    if (options_.highlight.size() != table_.rows()) return rows;
    for (std::size_t r = 0; r < options_.highlight.size(); ++r)
        if (options_.highlight[r]) rows.push_back(r);
    return rows;
}

std::string App::exportSelection(const std::string& path) {
    const std::vector<std::size_t> rows = selectedRecords();
    if (rows.empty()) return "nothing is selected: find records, or select them with a box (B and a drag in the view)";
    try {
        checkCsvOutputPath(path, "export");
        writeCsvRows(path, table_, rows);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

std::string App::selectionText() const {
    if (options_.highlight.size() != table_.rows()) return {};
    if (!options_.highlightText.empty() && options_.highlightText != kBoxSelection) return options_.highlightText;
    return selectionExpression(options_.highlight).value_or(std::string());
}

void App::clearFind() {
    if (filter_.clearFind(options_)) rehighlight();
}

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
    view_.moved(time_);
}

void App::setClusters(const std::string& text) {
    filter_.setClusterError("");
    const std::optional<ClusterSpec> before = options_.cluster;
    try {
        if (text.empty()) options_.cluster.reset();
        else {
            ClusterSpec spec = parseClusterSpec(text);
            spec.seed = before ? before->seed : 1;
            options_.cluster = spec;
        }
    } catch (const InputError& e) {
        filter_.setClusterError(e.what());
        return;
    }
    const std::string said = message_;
    rebuildInstances();
    if (options_.cluster && !scene_.clusters) {  // rebuildInstances drew the records without it, and says why
        filter_.setClusterError(message_);
        message_ = said;
        options_.cluster = before;
        rebuildInstances();
    }
}

}  // namespace vol::viewer
