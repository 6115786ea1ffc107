#pragma once
// Linked views (glue's model, DESIGN 13): beside the 3D view, a 2D scatter of any two dimensions and a
// histogram of each mapped one (categories as bars), all showing the one selection. Brushing in any of
// them selects in all: a box in the scatter, a bar of a histogram (Shift adds, Ctrl removes), and the
// 3D view's box selection, through App::selectRecords. Drawn with ImGui's draw lists, as the panels are.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "vol/data/normalize.h"
#include "vol/data/table.h"
#include "widgets.h"

namespace vol::viewer {

class App;

class LinkedViews {
public:
    static constexpr int kBins = 20;  // histogram bars of a numeric dimension

    /// The table's values on [0, 1] per column (NaN missing), and its first two numeric columns on the axes.
    void setTable(const Table& table);
    std::size_t xColumn() const { return x_; }
    std::size_t yColumn() const { return y_; }
    /// @pre both < the table's column count
    void setAxes(std::size_t x, std::size_t y) { x_ = x, y_ = y; }

    /// The records whose scatter point lies in [x0, x1] x [y0, y1] (values on [0, 1]; a record missing
    /// either value has no point and is never in a box).
    /// `drawn` (per record, empty: all): only the records the 3D view draws count, in every view.
    std::vector<std::size_t> inScatterBox(float x0, float y0, float x1, float y1, std::span<const std::uint8_t> drawn = {}) const;
    /// The records in bar `bar` of a column's histogram: a category's (nominal), else the bin's of kBins.
    std::vector<std::size_t> inBar(const Table& table, std::size_t column, int bar, std::span<const std::uint8_t> drawn = {}) const;
    /// How many bars a column's histogram has.
    int bars(const Table& table, std::size_t column) const;

    /// The panel: the axes' choosers, the scatter and the mapped dimensions' histograms.
    void draw(App& app, WidgetMap& widgets);

private:
    void drawScatter(App& app, std::span<const std::uint8_t> selected, WidgetMap& widgets);
    void drawHistogram(App& app, std::size_t column, std::span<const std::uint8_t> selected, WidgetMap& widgets);

    /// The bar of a present value of row r of `column` (its category; else its bin of kBins).
    int barOf(const Column& c, std::size_t column, std::size_t r) const;

    std::vector<std::uint8_t> drawn_;  // this frame's: per record, 1 where the 3D view draws it

    // The views' counts, made again only when what the 3D view draws or the selection changes (at 10^5
    // records, counting every frame took the GUI frame's time): per scatter (x, y, columns, rows) or
    // histogram (column), the records per cell or bar, and those selected.
    struct Counts {
        std::vector<std::uint32_t> all, chosen;
        std::size_t missing = 0;
    };
    const Counts& counts(std::array<std::size_t, 4> key, const std::function<void(Counts&)>& make);  // made once per key
    std::map<std::array<std::size_t, 4>, Counts> counts_;
    std::vector<std::uint8_t> countedDrawn_, countedSelected_;  // what counts_ was made from
    std::size_t selectedCount_ = 0, drawnCount_ = 0;
    std::vector<std::string> titles_;  // per column: axisTitle()

    std::vector<std::vector<float>> values_;  // per column, per record, on [0, 1]; NaN missing
    std::size_t x_ = 0, y_ = 1;
};

}  // namespace vol::viewer
