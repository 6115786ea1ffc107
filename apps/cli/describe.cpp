#include "describe.h"

#include <algorithm>
#include <cmath>

#include "vol/base/text.h"
#include "vol/data/time.h"
#include "vol/scene/cluster/clusters.h"

namespace vol::cli {

namespace {

nlohmann::ordered_json point(const glm::vec2& p) {
    // a tenth of a pixel is all a reader needs
    return {std::round(static_cast<double>(p.x) * 10.0) / 10.0, std::round(static_cast<double>(p.y) * 10.0) / 10.0};
}

nlohmann::ordered_json value(double v) { return std::isnan(v) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v); }

// A time column's ticks also give their value as ISO text ("date": "2001-01-01"), as the text output
// and pick --json write dates; "value" stays the seconds since 1970 it encodes.
nlohmann::ordered_json ticks(const std::vector<PlacedTick>& ticks, bool time = false) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const PlacedTick& t : ticks) {
        nlohmann::ordered_json tick = {{"value", value(t.value)}, {"label", t.label}, {"px", point(t.px)}, {"label_px", point(t.labelPx)}};
        if (time && std::isfinite(t.value)) tick["date"] = formatDateTime(t.value, std::max(TimeUnit::Day, timeUnitOf(t.value)));
        out.push_back(std::move(tick));
    }
    return out;
}

bool timeColumn(const Table& table, const std::string& name) {
    const auto c = table.find(name);
    return c && table.column(*c).kind == ColumnKind::Time;
}

// --animate: the step shown, its value and how many records it draws; with --track each identity's
// record and where its glyph's centre is drawn.
nlohmann::ordered_json describeStep(const FrameList& f, const BuiltScene& b) {
    const Animation& a = *b.animation;
    const std::size_t k = *b.step;
    const auto kept = static_cast<std::size_t>(std::count(b.keep.begin(), b.keep.end(), std::uint8_t{1}));
    nlohmann::ordered_json j = {{"column", a.columnName()}, {"step", k},       {"steps", a.steps()},
                                {"value", a.value(k)},      {"value_text", a.valueText(k)}, {"binned", a.binned()},
                                {"records", kept},          {"expression", a.stepExpression(k)}};
    if (!a.tracked()) return j;
    const Column& id = b.table.column(a.trackColumn());
    const Projector p = f.camera.projector(f.width, f.height);
    nlohmann::ordered_json tracks = nlohmann::ordered_json::array();
    for (const GlyphInstance& g : b.scene.glyphs) {
        if (g.record == kNoRecord) continue;
        const glm::vec3 px = p.project(glm::vec3(g[Feature::X], g[Feature::Y], g[Feature::Z]));
        tracks.push_back({{"id", id.rawText(g.record)}, {"record", g.record}, {"px", point(glm::vec2(px.x, px.y))}});
    }
    j["track"] = id.name;
    j["tracks"] = tracks;
    return j;
}

}  // namespace

nlohmann::ordered_json describeFrame(const FrameList& f, const BuiltScene& b, const std::string& image) {
    nlohmann::ordered_json j;
    j["image"] = {{"file", image}, {"width", f.width}, {"height", f.height}};
    j["source"] = b.table.source();
    j["glyph"] = std::string(b.scene.type->name());
    j["glyph_size"] = b.scene.prefs.glyphSize;
    nlohmann::ordered_json axes = nlohmann::ordered_json::array();
    for (const PlacedAxis& a : f.layout.axesPlaced) {
        axes.push_back({{"axis", std::string(featureName(a.feature))},
                        {"dimension", a.dimension},
                        {"kind", a.kind},
                        {"scale", a.scale},
                        {"inverted", a.inverted},
                        {"from", point(a.from)},
                        {"to", point(a.to)},
                        {"title_px", point(a.titlePx)},
                        {"ticks", ticks(a.ticks, a.kind == kindName(ColumnKind::Time))}});
    }
    j["axes"] = axes;
    nlohmann::ordered_json legend = nlohmann::ordered_json::array();
    for (const PlacedLegend& e : f.layout.entries) {
        nlohmann::ordered_json entry;
        if (e.kind == "highlight" || e.kind == "missing") {
            entry = {{"mark", e.kind}, {"text", e.dimension}, {"drawn", e.title}, {"box", {e.x, e.y, e.width, e.height}}};
        } else {
            entry = {{"feature", std::string(featureName(e.feature))}, {"dimension", e.dimension}, {"title", e.title}, {"scale", e.scale}, {"kind", e.kind},
                     {"box", {e.x, e.y, e.width, e.height}}, {"entries", ticks(e.ticks, timeColumn(b.table, e.dimension))}};
            if (e.hiddenCategories) entry["more_categories"] = e.hiddenCategories;
            if (!e.mixedWith.empty()) entry["mixed_with"] = e.mixedWith;  // rows: that feature low, middle, high
        }
        legend.push_back(entry);
    }
    j["legend"] = legend;
    if (b.scene.guides && !b.scene.guides->labels.empty()) {
        nlohmann::ordered_json labels = nlohmann::ordered_json::array();
        for (const PlacedLabel& l : f.layout.labels) {
            const std::uint32_t record = l.glyph < b.scene.glyphs.size() ? b.scene.glyphs[l.glyph].record : kNoRecord;
            labels.push_back({{"record", record}, {"text", l.text}, {"px", point(l.px)}});
        }
        j["labels"] = {{"dimension", b.scene.guides->labelDimension}, {"drawn", labels}, {"left_out", f.layout.labelsLeftOut}};
    }
    const InstanceReport& r = b.report;
    nlohmann::ordered_json notDrawn = nlohmann::ordered_json::object(), outside = nlohmann::ordered_json::object(),
                           drawnMissing = nlohmann::ordered_json::object();
    const bool skip = b.scene.guides && b.scene.guides->records.missing == MissingMode::Skip;
    for (std::size_t c = 0; c < b.table.columnCount(); ++c) {
        if (c < r.missing.size() && r.missing[c]) (skip ? notDrawn : drawnMissing)[b.table.column(c).name] = r.missing[c];
        if (c < r.outside.size() && r.outside[c]) outside[b.table.column(c).name] = r.outside[c];
    }
    if (r.filtered) notDrawn["filtered"] = r.filtered;  // by --where
    nlohmann::ordered_json records = {{"total", r.total}, {"drawn", r.drawn()}, {"not_drawn", notDrawn}};
    if (!outside.empty()) records["outside_range"] = outside;
    if (r.filtered) records["filtered"] = {{"expression", shownText(b.where, kMaxFilterBytes)}, {"count", r.filtered}};
    if (b.scene.guides) records["missing_mode"] = std::string(missingModeName(b.scene.guides->records.missing));
    if (!drawnMissing.empty()) records["drawn_missing"] = drawnMissing;
    if (!r.marked.empty()) records["marked"] = r.marked.size();
    if (r.shelved) records["on_shelf"] = r.shelved;
    if (b.scene.guides && !b.scene.guides->records.highlight.empty())
        records["highlighted"] = {{"expression", b.scene.guides->records.highlight}, {"count", b.scene.guides->records.highlighted}};
    // Cluster glyphs: each group, how open it is from this camera (0: its records are hidden inside the
    // one glyph, 1: they are drawn one by one), and how many records the closed ones hold.
    if (b.scene.clusters) {
        nlohmann::ordered_json groups = nlohmann::ordered_json::array();
        std::size_t inClosed = 0;
        for (const ClusterGroup& g : b.scene.clusters->groups) {
            const float open = g.shell < b.scene.glyphs.size() ? 1.0f - b.scene.glyphs[g.shell].opacity : 0.0f;
            if (open <= 0.0f) inClosed += g.members.size();
            groups.push_back({{"label", g.label}, {"records", g.members.size()}, {"openness", std::round(static_cast<double>(open) * 1e3) / 1e3}});
        }
        j["clusters"] = {{"method", b.scene.clusters->method}, {"groups", groups}, {"unclustered", b.scene.clusters->unclustered}};
        if (const ClusterSet& c = *b.scene.clusters; c.glyphsPerPixel > 0.0f)  // --auto-cluster: the far regions, by a grid
            j["clusters"]["automatic"] = {{"glyphs_per_pixel", c.glyphsPerPixel}, {"grid_cells", c.gridCells}, {"alone", c.alone}};
        records["in_closed_clusters"] = inClosed;  // of "drawn": shown as their cluster's glyph, not one by one
    }
    j["records"] = records;
    if (b.animation && b.step) j["animation"] = describeStep(f, b);
    j["notes"] = f.layout.notes;
    const Camera& c = f.camera;
    j["camera"] = {{"projection", c.projection == Projection::Orthographic ? "orthographic" : "perspective"},
                   {"azimuth", c.azimuth},
                   {"elevation", c.elevation},
                   {"zoom", c.zoom},
                   {"target", {c.target.x, c.target.y, c.target.z}},
                   {"fov", c.fovY},
                   {"distance", c.distance}};
    return j;
}

}  // namespace vol::cli
