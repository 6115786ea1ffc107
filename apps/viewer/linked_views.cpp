#include "linked_views.h"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "app.h"
#include "vol/data/time.h"

namespace vol::viewer {

namespace {

constexpr ImU32 kSelectedColour = IM_COL32(255, 220, 60, 255);
constexpr ImU32 kOtherColour = IM_COL32(110, 150, 200, 255);

App::SelectMode modeOfKeys() {
    const ImGuiIO& io = ImGui::GetIO();
    return io.KeyCtrl ? App::SelectMode::Remove : io.KeyShift ? App::SelectMode::Add : App::SelectMode::Replace;
}

bool numeric(const Column& c) { return c.kind != ColumnKind::Nominal; }

// An axis title with the values at its ends, in the column's terms: "Price (3550 .. 90750)".
std::string axisTitle(const Column& c) {
    const auto range = c.range();
    if (!range) return c.name;
    auto text = [&](double v) {
        if (c.kind == ColumnKind::Time) return formatDateTime(v, timeUnitOf(v));
        return std::abs(v) >= 1e4 && std::abs(v) < 1e6 ? fmt::format("{:.0f}", v) : fmt::format("{:.4g}", v);
    };
    return fmt::format("{} ({} .. {})", c.name, text(range->first), text(range->second));
}

}  // namespace

void LinkedViews::setTable(const Table& table) {
    const NormalizedTable normalized(table);
    values_.assign(table.columnCount(), {});
    for (std::size_t c = 0; c < table.columnCount(); ++c) values_[c] = normalized.column(c);
    std::vector<std::size_t> numbers;
    for (std::size_t c = 0; c < table.columnCount(); ++c)
        if (numeric(table.column(c))) numbers.push_back(c);
    titles_.clear();
    for (std::size_t c = 0; c < table.columnCount(); ++c) titles_.push_back(axisTitle(table.column(c)));  // a range is a pass over the column
    counts_.clear(), countedDrawn_.clear(), countedSelected_.clear();
    x_ = numbers.size() > 0 ? numbers[0] : 0;
    y_ = numbers.size() > 1 ? numbers[1] : std::min<std::size_t>(1, table.columnCount() - 1);
}

std::vector<std::size_t> LinkedViews::inScatterBox(float x0, float y0, float x1, float y1, std::span<const std::uint8_t> drawn) const {
    std::vector<std::size_t> rows;
    if (x_ >= values_.size() || y_ >= values_.size()) return rows;
    const float lx = std::min(x0, x1), hx = std::max(x0, x1), ly = std::min(y0, y1), hy = std::max(y0, y1);
    const std::vector<float>&xs = values_[x_], &ys = values_[y_];
    for (std::size_t r = 0; r < xs.size(); ++r)
        if ((drawn.empty() || drawn[r]) && xs[r] >= lx && xs[r] <= hx && ys[r] >= ly && ys[r] <= hy) rows.push_back(r);  // NaN compares false
    return rows;
}

int LinkedViews::bars(const Table& table, std::size_t column) const {
    const Column& c = table.column(column);
    return c.kind == ColumnKind::Nominal ? static_cast<int>(std::max<std::size_t>(1, c.categories.size())) : kBins;
}

int LinkedViews::barOf(const Column& c, std::size_t column, std::size_t r) const {
    return c.kind == ColumnKind::Nominal ? static_cast<int>(c.values[r]) : std::min(kBins - 1, static_cast<int>(values_[column][r] * kBins));
}

std::vector<std::size_t> LinkedViews::inBar(const Table& table, std::size_t column, int bar, std::span<const std::uint8_t> drawn) const {
    std::vector<std::size_t> rows;
    const Column& c = table.column(column);
    for (std::size_t r = 0; r < c.size(); ++r) {
        if (c.isMissing(r) || (!drawn.empty() && !drawn[r])) continue;
        const int b = barOf(c, column, r);
        if (b == bar) rows.push_back(r);
    }
    return rows;
}

// (counts_ is dropped in draw() when the selection or what the 3D view draws changes)
const LinkedViews::Counts& LinkedViews::counts(std::array<std::size_t, 4> key, const std::function<void(Counts&)>& make) {
    auto [it, fresh] = counts_.try_emplace(key);
    if (fresh) make(it->second);
    return it->second;
}

void LinkedViews::draw(App& app, WidgetMap& widgets) {
    const Table& table = app.table();
    if (table.columnCount() == 0 || values_.size() != table.columnCount()) return;
    const std::vector<std::uint8_t>& mask = app.selectionMask();
    const std::span<const std::uint8_t> selected = mask.size() == table.rows() ? std::span<const std::uint8_t>(mask) : std::span<const std::uint8_t>();
    // the records the 3D view draws (filters, --where, --limit, missing values): the views show those
    drawn_.assign(table.rows(), 0);
    for (const GlyphInstance& g : app.scene().glyphs)
        if (g.record < drawn_.size()) drawn_[g.record] = 1;
    if (drawn_ != countedDrawn_ || !std::equal(selected.begin(), selected.end(), countedSelected_.begin(), countedSelected_.end())) {
        counts_.clear();
        countedDrawn_ = drawn_;
        countedSelected_.assign(selected.begin(), selected.end());
        selectedCount_ = drawnCount_ = 0;
        for (std::size_t r = 0; r < drawn_.size(); ++r)
            drawnCount_ += drawn_[r], selectedCount_ += !selected.empty() && selected[r] && drawn_[r];
    }
    ImGui::Text("%zu of %zu records selected", selectedCount_, drawnCount_);
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("drag a box in the scatter or click a bar; Shift adds, Ctrl removes");
    ImGui::PopStyleColor();
    auto chooser = [&](const char* label, std::size_t& column) {
        ImGui::SetNextItemWidth(180.0f);
        if (ImGui::BeginCombo(label, table.column(column).name.c_str())) {
            for (std::size_t c = 0; c < table.columnCount(); ++c)
                if (numeric(table.column(c)) && ImGui::Selectable(table.column(c).name.c_str(), c == column)) column = c;
            ImGui::EndCombo();
        }
    };
    chooser("x##linked", x_);
    ImGui::SameLine();
    chooser("y##linked", y_);
    drawScatter(app, selected, widgets);
    // a histogram of each dimension a feature is mapped to, once each, in the table's order
    std::vector<std::size_t> mapped;
    for (const FeatureSpec& f : app.appliedMapping().type().features()) {
        const Binding& b = app.appliedMapping().binding(f.feature);
        if (b.kind == Binding::Kind::Dimension && b.column < table.columnCount()) mapped.push_back(b.column);
    }
    std::sort(mapped.begin(), mapped.end());
    mapped.erase(std::unique(mapped.begin(), mapped.end()), mapped.end());
    for (std::size_t c : mapped) drawHistogram(app, c, selected, widgets);
}

void LinkedViews::drawScatter(App& app, std::span<const std::uint8_t> selected, WidgetMap& widgets) {
    const float w = std::min(ImGui::GetContentRegionAvail().x, 440.0f), h = 220.0f;
    const ImVec2 p0 = ImGui::GetCursorScreenPos(), p1(p0.x + w, p0.y + h);
    ImGui::InvisibleButton("scatter", ImVec2(w, h));
    widgets.remember("linked:scatter");
    ImDrawList* d = ImGui::GetWindowDrawList();
    d->AddRectFilled(p0, p1, IM_COL32(20, 20, 24, 255));
    d->AddRect(p0, p1, IM_COL32(90, 90, 100, 255));
    // Points binned to 2-pixel cells: a scatter for a few records, a density for many (a cell's
    // brightness grows with its count); a cell with a selected record is drawn selected, over the rest.
    constexpr float kCell = 2.0f;
    const int cols = std::max(1, static_cast<int>(w / kCell)), rows = std::max(1, static_cast<int>(h / kCell));
    const Counts& bins = counts({x_, y_, static_cast<std::size_t>(cols), static_cast<std::size_t>(rows)}, [&](Counts& k) {
        k.all.assign(static_cast<std::size_t>(cols) * rows, 0), k.chosen.assign(k.all.size(), 0);
        const std::vector<float>&xs = values_[x_], &ys = values_[y_];
        for (std::size_t r = 0; r < xs.size(); ++r) {
            if (!drawn_[r]) continue;
            if (!(xs[r] == xs[r]) || !(ys[r] == ys[r])) {
                ++k.missing;
                continue;
            }
            const int cx = std::min(cols - 1, static_cast<int>(xs[r] * cols)), cy = std::min(rows - 1, static_cast<int>((1.0f - ys[r]) * rows));
            const std::size_t cell = static_cast<std::size_t>(cy) * cols + cx;
            ++k.all[cell];
            if (!selected.empty() && selected[r]) ++k.chosen[cell];
        }
    });
    const std::vector<std::uint32_t>&all = bins.all, &chosen = bins.chosen;
    const std::size_t missing = bins.missing;
    for (int pass = 0; pass < 2; ++pass)
        for (std::size_t k = 0; k < all.size(); ++k) {
            const bool sel = chosen[k] > 0;
            if (all[k] == 0 || sel != (pass == 1)) continue;
            const float strength = std::min(1.0f, 0.55f + 0.15f * std::log2(static_cast<float>(sel ? chosen[k] : all[k])));
            const ImVec4 c = ImGui::ColorConvertU32ToFloat4(sel ? kSelectedColour : kOtherColour);
            const float x = p0.x + static_cast<float>(k % cols) * kCell, y = p0.y + static_cast<float>(k / cols) * kCell;
            d->AddRectFilled(ImVec2(x, y), ImVec2(x + kCell, y + kCell), ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, strength)));
        }
    const std::string xTitle = "x: " + titles_[x_], yTitle = "y: " + titles_[y_];
    d->AddText(ImVec2(p1.x - ImGui::CalcTextSize(xTitle.c_str()).x - 4, p1.y - ImGui::GetFontSize() - 2), IM_COL32(200, 200, 200, 255), xTitle.c_str());
    d->AddText(ImVec2(p0.x + 4, p0.y + 2), IM_COL32(200, 200, 200, 255), yTitle.c_str());
    if (missing > 0) {
        const std::string note = fmt::format("{} missing a value: not shown", missing);
        d->AddText(ImVec2(p1.x - ImGui::CalcTextSize(note.c_str()).x - 4, p0.y + 4 + ImGui::GetFontSize()), IM_COL32(200, 160, 120, 255),
                   note.c_str());
    }
    // brushing: a box dragged in the scatter selects the records whose points are in it
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        const ImVec2 a = io.MouseClickedPos[0], b = io.MousePos;
        d->AddRect(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)), ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)), kSelectedColour);
    }
    if (ImGui::IsItemHovered() && ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] >= 16.0f) {
        const ImVec2 a = io.MouseClickedPos[0], b = io.MousePos;
        auto ux = [&](float px) { return std::clamp((px - p0.x) / w, 0.0f, 1.0f); };
        auto uy = [&](float py) { return std::clamp(1.0f - (py - p0.y) / h, 0.0f, 1.0f); };
        app.selectRecords(inScatterBox(ux(a.x), uy(a.y), ux(b.x), uy(b.y), drawn_), modeOfKeys());
    }
}

void LinkedViews::drawHistogram(App& app, std::size_t column, std::span<const std::uint8_t> selected, WidgetMap& widgets) {
    const Table& table = app.table();
    const Column& col = table.column(column);
    const int n = bars(table, column);
    const Counts& counted = counts({column, SIZE_MAX, static_cast<std::size_t>(n), 0}, [&](Counts& k) {
        k.all.assign(static_cast<std::size_t>(n), 0), k.chosen.assign(k.all.size(), 0);
        for (std::size_t r = 0; r < col.size(); ++r) {
            if (col.isMissing(r) || !drawn_[r]) continue;
            const int b = barOf(col, column, r);
            if (b < 0 || b >= n) continue;
            ++k.all[static_cast<std::size_t>(b)];
            if (!selected.empty() && selected[r]) ++k.chosen[static_cast<std::size_t>(b)];
        }
    });
    const std::vector<std::uint32_t>&all = counted.all, &chosen = counted.chosen;
    const std::size_t peak = std::max<std::size_t>(1, *std::max_element(all.begin(), all.end()));
    ImGui::TextUnformatted(col.kind == ColumnKind::Nominal ? col.name.c_str() : titles_[column].c_str());
    const float w = std::min(ImGui::GetContentRegionAvail().x, 440.0f), h = 44.0f;
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::PushID(static_cast<int>(column));
    ImGui::InvisibleButton("histogram", ImVec2(w, h));
    widgets.remember("linked:histogram:" + col.name);
    ImGui::PopID();
    ImDrawList* d = ImGui::GetWindowDrawList();
    const float barW = w / static_cast<float>(n);
    int hovered = -1;
    if (ImGui::IsItemHovered()) hovered = std::clamp(static_cast<int>((ImGui::GetIO().MousePos.x - p0.x) / barW), 0, n - 1);
    for (int b = 0; b < n; ++b) {
        const float x0 = p0.x + b * barW + 1, x1 = p0.x + (b + 1) * barW - 1;
        const float hAll = h * static_cast<float>(all[b]) / static_cast<float>(peak), hSel = h * static_cast<float>(chosen[b]) / static_cast<float>(peak);
        d->AddRectFilled(ImVec2(x0, p0.y + h - hAll), ImVec2(x1, p0.y + h), b == hovered ? IM_COL32(150, 190, 240, 255) : kOtherColour);
        if (hSel > 0) d->AddRectFilled(ImVec2(x0, p0.y + h - hSel), ImVec2(x1, p0.y + h), kSelectedColour);
    }
    if (hovered >= 0) {
        const std::string what = col.kind == ColumnKind::Nominal && static_cast<std::size_t>(hovered) < col.categories.size()
                                     ? col.categories[static_cast<std::size_t>(hovered)]
                                     : fmt::format("bar {} of {}", hovered + 1, n);
        ImGui::SetTooltip("%s: %s\n%zu records, %zu selected", col.name.c_str(), what.c_str(),
                          static_cast<std::size_t>(all[static_cast<std::size_t>(hovered)]),
                          static_cast<std::size_t>(chosen[static_cast<std::size_t>(hovered)]));
        if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) app.selectRecords(inBar(table, column, hovered, drawn_), modeOfKeys());
    }
}

}  // namespace vol::viewer
