#pragma once
// The "Find and filter" panel's state (DESIGN 11, seed H.3 task 5): the search that highlights, the
// cluster field, and a range per dimension (brushing) whose records outside are not drawn, ANDed with
// --where. Both speak the expression language of --where and --highlight (data/filter.h). What it
// decides goes into the viewer's options (keep, whereText, highlight), from which the scene is made.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "viewer.h"
#include "widgets.h"

namespace vol::viewer {

class App;

/// What a selection made in a view (a box, a brush) is called where a find's expression would be (the legend's
/// highlight entry, the panel).
inline constexpr const char* kBoxSelection = "selection";

/// An expression of the filter language evaluated again on another table: per record of it; empty, with
/// `text` cleared and a note, where it names columns the table lacks ("" stays empty).
std::vector<std::uint8_t> evaluateAgain(std::string& text, const Table& next, const char* what, std::vector<std::string>& notes);

/// A selection (per record, 1 where selected) as an expression of the filter language: its runs of
/// rows, "@row in 3..7 or @row == 12"; nullopt when it has none or too many runs for the language's
/// limits (kMaxFilterComparisons, kMaxFilterBytes).
std::optional<std::string> selectionExpression(std::span<const std::uint8_t> selected);

class FindFilter {
public:
    /// A range of one column in data units: records outside any active range are not drawn (and counted,
    /// as --where counts them). inRange: the records of the column inside it (missing ones are not).
    struct Brush {
        double lo = 0, hi = 0;       // the range; the column's whole range when inactive
        double min = 0, max = 0;     // the column's range
        bool usable = false;         // a quantitative, ordinal or time column with values
        std::size_t inRange = 0;
        bool active() const { return usable && (lo > min || hi < max); }
    };

    /// --where as given (per record of the table it was evaluated on) and its text.
    void setWhere(std::vector<std::uint8_t> keep, std::string text) { whereKeep_ = std::move(keep), whereText_ = std::move(text); }
    /// --where evaluated again on another table (dropped where it names columns the table lacks); a note
    /// of what was dropped goes to `notes`.
    void reevaluateWhere(const Table& next, std::vector<std::string>& notes);
    /// The ranges start again on this table: what --where keeps, as given, into `options`.
    void reset(const Table& table, ViewerOptions& options);
    /// Sets a column's range (clamped; lo > hi swaps them); true when it changed (then: filter()).
    bool setBrush(const Table& table, std::size_t column, double lo, double hi);
    /// Every range back to its column's whole range; true when one was active (then: filter()).
    bool clearBrushes(const Table& table);
    /// The ranges, each a comparison of the filter language, ANDed with --where, into `options` (keep
    /// and whereText).
    void filter(const Table& table, ViewerOptions& options);
    /// Highlights the records where `expression` holds, into `options`; false (findError) for a bad one.
    bool find(const Table& table, const std::string& expression, ViewerOptions& options);
    /// A selection made in the view (a box): per record, 1 where selected, highlighted as a find's
    /// matches are, with `text` saying what it is.
    void select(std::vector<std::uint8_t> perRecord, std::string text, ViewerOptions& options);
    /// No highlight; true when there was one.
    bool clearFind(ViewerOptions& options);
    void setClusterError(std::string e) { clusterError_ = std::move(e); }

    const Brush& brush(std::size_t column) const { return brushes_[column]; }
    std::size_t kept() const { return kept_; }
    std::size_t found() const { return foundCount_; }
    const std::string& findError() const { return findError_; }
    const std::string& clusterError() const { return clusterError_; }

    /// The panel: its actions go through the app (find, setClusters, setBrush...).
    void draw(App& app, const ViewerOptions& options, WidgetMap& widgets);
    /// The search in the run bar, always in sight (the panel's field and this one are one text): a
    /// field and a Find button; the count or the error beside it as a tooltip.
    void drawQuickFind(App& app, WidgetMap& widgets);

private:
    void drawRanges(App& app, WidgetMap& widgets);

    std::vector<std::uint8_t> whereKeep_;
    std::string whereText_;
    std::vector<Brush> brushes_;
    std::size_t kept_ = 0;
    std::string findText_;  // the search field
    std::string findError_;
    std::string clusterText_, clusterError_;  // the cluster field and why its grouping could not be made
    std::size_t foundCount_ = 0;
    bool selectionUnwritten_ = false;           // a selection with more runs than an expression may hold
    std::string exportPath_ = "selection.csv";  // the export field
    std::string exportMessage_;                 // what the last export did
    bool exportFailed_ = false;
};

}  // namespace vol::viewer
