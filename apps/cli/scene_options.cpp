#include "scene_options.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/data/csv_writer.h"
#include "vol/base/limits.h"
#include "vol/base/progress.h"
#include "vol/base/text.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/scene/overlay/plot_overlay.h"
#include "vol/scene/plot_scene.h"
#include "vol/base/standard_streams.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <cmath>

namespace vol::cli {

void addSceneOptions(CLI::App& cmd, SceneOptions& o) {
    addSourceOptions(cmd, o.source);
    addMappingOptions(cmd, o.mapping);
    cmd.add_option("--limit", o.limit, "Use only the first N records of the source (0 = all)")->check(wholeNumber());
    auto* g = "Preferences";
    cmd.add_option("-d,--resolution", o.prefs.resolution, "Template volume resolution")->group(g)->capture_default_str()->check(numberIn({8, 256, true}));
    cmd.add_option("--planes", o.prefs.slicing.planes, "Slice planes per glyph (HD)")->group(g)->capture_default_str()->check(numberIn({1, 512, true}));
    cmd.add_option("--texture", o.prefs.slicing.textureSize, "Slice texture resolution (HD)")->group(g)->capture_default_str()->check(numberIn({4, 1024, true}));
    cmd.add_option("--nav-planes", o.prefs.navigation.planes, "Planes per navigation stack")->group(g)->capture_default_str()->check(numberIn({1, 512, true}));
    cmd.add_option("--nav-texture", o.prefs.navigation.textureSize, "Navigation texture resolution")->group(g)->capture_default_str()->check(numberIn({4, 1024, true}));
    cmd.add_option("--nav-lod", o.prefs.navigationLod.pixelsPerPlane,
                   "Navigation level of detail: at most this many pixels between planes across a glyph on screen, down to "
                   "--nav-min-planes (0 = off: every stack has --nav-planes)")
        ->group(g)->capture_default_str()->check(numberIn(rules::kNavigationLod));
    cmd.add_option("--nav-min-planes", o.prefs.navigationLod.minPlanes, "Fewest planes the navigation level of detail leaves")
        ->group(g)->capture_default_str()->check(numberIn({1, 512, true}));
    auto* lod = "Level of detail";
    cmd.add_option("--impostor-pixels", o.prefs.lod.impostorPixels,
                   "Far: a glyph whose cube is narrower than this on screen is drawn as an impostor (0 = never)")
        ->group(lod)->capture_default_str()->check(numberIn(rules::kLodPixels));
    cmd.add_option("--near-spacing", o.prefs.lod.nearSpacing,
                   "Near (HD): when the planes of a glyph's stack would lie more than this many pixels apart, it is sliced from its "
                   "volume with planes --plane-pixels apart (0 = never)")
        ->group(lod)->capture_default_str()->check(numberIn(rules::kLodPixels));
    cmd.add_option("--plane-pixels", o.prefs.lod.planePixels, "Near: pixels between planes")->group(lod)->capture_default_str()
        ->check(numberIn(rules::kPlanePixels));
    cmd.add_option("--max-planes", o.prefs.lod.maxPlanes, "Near: most planes per glyph")->group(lod)->capture_default_str()
        ->check(numberIn({1, 4096, true}));
    cmd.add_flag("--near-formula", o.prefs.lod.nearFormula,
                 "Near: sample the glyph type's formula (cross, diamond, hourglass: smooth at any size) instead of the template's voxels, "
                 "whose steps show close up")
        ->group(lod);
    cmd.add_flag("--no-lod", o.noLod, "Every glyph from its slice stack (the same as --impostor-pixels 0 --near-spacing 0)")->group(lod);
    cmd.add_option("--levels", o.prefs.templateLevels, "Template levels per shape parameter")->group(g)->capture_default_str()->check(numberIn({2, 1024, true}));
    cmd.add_option("--pose-levels", o.prefs.poseLevels, "Quantization levels of the pose tilt")->group(g)->capture_default_str()->check(numberIn({2, 1024, true}));
    cmd.add_option("--shading", o.shading, "lambert, depth (plane depth grading) or none")->group(g)->capture_default_str()
        ->check(oneOf({"lambert", "depth", "none"}));
    cmd.add_option("--texture-pattern", o.texturePattern, "The texture feature's pattern: noise, stripes or dots")->group(g)->capture_default_str()
        ->check(oneOf({"noise", "stripes", "dots"}));
    cmd.add_option("--slab", o.prefs.slicing.slabSamples, "Samples per texel across each slab (1 = off)")->group(g)->capture_default_str()->check(numberIn({1, 64, true}));
    o.autoGlyphSize = true;  // until --glyph-size is given
    cmd.add_option("--glyph-size", o.prefs.glyphSize, "Half-extent of a glyph of size 0.5, in units of the plot; without it 0.04 up to 1000 glyphs, "
                   "0.04 (1000/N)^(1/3) for more, so that N glyphs fill as much of the plot as 1000 do")
        ->group(g)->check(numberIn(rules::kGlyphSize))->each([&o](const std::string&) { o.autoGlyphSize = false; });
    cmd.add_option("--colour-map,--color-map", o.colourMode,
                   "auto (two hues per part on the seed's 2sphere columns X, Y, Z, W; viridis otherwise), hues or viridis (its low end "
                   "lifted to stay visible on black); a nominal dimension always picks categorical colours")
        ->group(g)->capture_default_str()->check(oneOf({"auto", "hues", "viridis"}));
    cmd.add_option("--quantize-colours,--quantize-colors", o.prefs.colours.quantizeSteps, "Snap colour values to N steps (2..6; 0 = off)")->group(g)
        ->check(numberIn({0, 6, true}));
    cmd.add_option("--glass-opacity", o.prefs.colours.glassOpacity, "Hourglass glass opacity (0 hides it)")->group(g)->capture_default_str()->check(numberIn(rules::kOpacity));
    cmd.add_flag("!--no-grid", o.prefs.grid, "Leave out the grid lines")->group(g);
    auto* r = "Reading the picture";
    cmd.add_flag("!--no-axes", o.prefs.axes, "Leave out the axis titles, ticks and tick labels")->group(r);
    cmd.add_flag("!--no-legend", o.prefs.legend, "Leave out the legend, the count of records and the rings around marked glyphs")->group(r);
    cmd.add_option("--background", o.background,
                   "The picture's background: black, white or grey; the legend, axes and text follow it, and the glyphs get a rim of "
                   "the opposite colour (--rim)")
        ->group(r)->capture_default_str()->check(oneOf({"black", "white", "grey", "gray"}));
    cmd.add_option("--rim", o.rim,
                   "A thin outline around the glyphs in the background's opposite colour: auto (on a white or grey background), on or off")
        ->group(r)->capture_default_str()->check(oneOf({"auto", "on", "off"}));
    cmd.add_flag("--top-right", o.prefs.topRight,
                 "The seed's top-right rule: a small glyph (an impostor) shows its texture and specular only in its top-right quarter on "
                 "screen, its plain colour elsewhere (larger glyphs, and the features that colour whole parts, as without)")
        ->group(r);
    cmd.add_option("--missing", o.missing,
                   "A record missing a mapped value: skip (not drawn, counted), default (drawn at the feature's default, ringed) or "
                   "shelf (a missing position on a shelf just outside its axis)")
        ->group(r)->capture_default_str()->check(oneOf({"skip", "default", "shelf"}));
    cmd.add_option("--label", o.label, "COLUMN: write its value beside each highlighted glyph (every glyph without --highlight; "
                   "nearest first, none covering another)")->group(r);
    cmd.add_option("--scale", o.scales, "COLUMN=linear|log|sqrt|rank: the scale of a dimension (repeatable; names may hold spaces)")->group(r);
    cmd.add_option("--invert", o.inverted, "COLUMN: high values low (repeatable)")->group(r);
    cmd.add_option("--range", o.ranges, "COLUMN=LO,HI: the values mapped to the ends (dates on a time column); values outside are not drawn")
        ->group(r);
    auto* find = "Finding records";
    cmd.add_option("--where", o.where,
                   "EXPR: draw only the records where EXPR holds; the others are counted as not drawn. Comparisons "
                   "(< <= > >= == !=) of columns with numbers and 'strings', COLUMN in LO..HI, and, or, not, parentheses; "
                   "names with spaces in double quotes or backquotes: \"Price (USD)\" > 1000 and Make == 'Alder'")
        ->group(find)->check(nonEmpty("an expression"));
    cmd.add_option("--highlight", o.highlight,
                   "EXPR (as --where): draw the matching records highlighted (ringed, full colour) and the others dimmed")
        ->group(find)->check(nonEmpty("an expression"));
    auto* cl = "Cluster glyphs";
    cmd.add_option("--cluster", o.cluster,
                   "k-means:K, k-means:K:DIM,DIM,... or COLUMN: group the records (k-means++ on the dimensions named, default those "
                   "driving x, y, z; or by a column's values) and draw each group as one glyph of its records' means, as large as "
                   "their extent; the records show inside it when it fills the view or the camera is inside it")
        ->group(cl)->check(nonEmpty("k-means:K or a column name"));
    cmd.add_option("--cluster-seed", o.clusterSeed, "Seed of the k-means++ initialization")->group(cl)->capture_default_str()->check(wholeNumber());
    cmd.add_option("--auto-cluster", o.prefs.autoCluster,
                   "GLYPHS_PER_PIXEL: group the records by the cells of a grid over their extent and draw a cell as one cluster glyph "
                   "while its records would be denser on screen than this (the far part of the view); nearer, it opens (off by default)")
        ->group(cl)->type_name("GLYPHS_PER_PIXEL")->check(numberIn(rules::kGlyphsPerPixel));
    auto* c = "Camera";
    cmd.add_option("--azimuth", o.camera.azimuth, "Degrees about the vertical axis")->group(c)->capture_default_str()->check(numberIn(rules::kAzimuth));
    cmd.add_option("--elevation", o.camera.elevation, "Degrees above the xz plane")->group(c)->capture_default_str()->check(numberIn(rules::kElevation));
    cmd.add_option("--zoom", o.camera.zoom, "Magnification (1: the plot, its axes and legend fill the image)")->group(c)->capture_default_str()->check(numberIn(rules::kZoom));
    cmd.add_flag("--perspective", o.perspective, "Perspective projection (default orthographic)")->group(c);
    cmd.add_option("--fov", o.camera.fovY, "Perspective vertical field of view, degrees")->group(c)->capture_default_str()->check(numberIn(rules::kFieldOfView));
    cmd.add_option("--target", o.target, "Point looked at: X,Y,Z (default: framed so the plot fills the image)")->group(c)->delimiter(',')->expected(3)->check(numberIn(rules::kTarget));
    cmd.add_option("--width", o.width, "Image width")->group(c)->capture_default_str()->check(numberIn({1, 16384, true}));
    cmd.add_option("--height", o.height, "Image height")->group(c)->capture_default_str()->check(numberIn({1, 16384, true}));
    cmd.add_option("--mode", o.mode, "hd (shaded view-aligned slices) or nav (axis stacks)")->capture_default_str()
        ->check(oneOf({"hd", "nav"}));
}

namespace {

// The seed's 2sphere columns: the two-hue colours of its table H.1 belong to them.
bool seedColumns(const Table& t) { return t.find("X") && t.find("Y") && t.find("Z") && t.find("W"); }

}  // namespace

void addStereoOptions(CLI::App& cmd, StereoFlags& s) {
    const char* g = "Stereo";
    cmd.add_option("--stereo", s.mode,
                   "A stereo pair in perspective (off-axis frusta): anaglyph (red-cyan), side-by-side (render: twice as wide) or top-bottom "
                   "(render: twice as high)")
        ->group(g)
        ->capture_default_str()
        ->check(oneOf({"off", "anaglyph", "side-by-side", "top-bottom"}));
    cmd.add_option("--focal-distance", s.settings.focalDistance,
                   "Stereo: world units from the eyes to the plane seen without parallax (0 = the distance to the target)")
        ->group(g)
        ->check(numberIn(rules::kFocalDistance));
    cmd.add_option("--eye-separation", s.settings.separation, "Stereo: world units between the eyes (0 = a thirtieth of the focal distance)")
        ->group(g)
        ->check(numberIn(rules::kEyeSeparation));
}

StereoSettings StereoFlags::resolved() const {
    StereoSettings r = settings;
    r.mode = parseStereoMode(mode).value_or(StereoMode::Off);
    return r;
}

void refuseIgnoredSceneFlags(const CLI::App& cmd, const SceneOptions& o, SceneUse use) {
    auto given = [&](const char* flag) { return flagGiven(cmd, flag); };
    auto refuse = [](const std::string& flag, const std::string& why) { throw InputError(fmt::format("{}: {}; leave it out", flag, why)); };
    if (o.table)
        for (const char* flag : {"--data", "--table", "--query", "--records", "--seed", "--kind", "--max-rows"})
            if (given(flag)) refuse(flag, "reads a source, and the table is given (" + shownText(o.table->source(), 200) + ")");
    if (!o.source.data.empty())
        for (const char* flag : {"--records", "--seed"})
            if (given(flag)) refuse(flag, "sizes and seeds the 2sphere generator, and the data come from --data " + shownText(o.source.data, 200));
    if (use == SceneUse::Viewer) return;  // it groups records by k-means later, from its panel, with the seed
    if (given("--cluster-seed") && !o.cluster.starts_with("k-means"))
        refuse("--cluster-seed", "seeds k-means, and no --cluster k-means:K is given");
    const bool perspective = o.perspective || (given("--stereo") && cmd.get_option("--stereo")->as<std::string>() != "off");
    if (given("--fov") && !perspective) refuse("--fov", "the field of view of a perspective, and the view is orthographic (--perspective)");
    if (!given("--stereo") || cmd.get_option("--stereo")->as<std::string>() == "off")
        for (const char* flag : {"--focal-distance", "--eye-separation"})
            if (given(flag)) refuse(flag, "a setting of the stereo pair, and no --stereo is given");
    const bool nav = o.mode == "nav";
    for (const char* flag : {"--planes", "--texture", "--slab", "--shading", "--near-spacing", "--plane-pixels", "--max-planes"})
        if (nav && given(flag)) refuse(flag, "sets HD slicing, and --mode nav draws the navigation stacks");
    for (const char* flag : {"--nav-planes", "--nav-texture", "--nav-lod", "--nav-min-planes"})
        if (!nav && given(flag)) refuse(flag, "sets the navigation stacks, and the picture is HD (--mode nav draws them)");
}

void refuseUnmappedScales(const BuiltScene& b, const SceneOptions& o) {
    // A scale, inversion or range of a column that neither drives a feature nor is grouped by a
    // cluster would change nothing (the flags name the column; resolveScales has checked them).
    auto used = [&](std::size_t c) {
        for (std::size_t f = 0; f < kFeatureCount; ++f) {
            const Binding& bd = b.mapping.binding(static_cast<Feature>(f));
            if (bd.kind == Binding::Kind::Dimension && bd.column == c) return true;
        }
        return b.scene.clusters && std::find(b.scene.clusters->columns.begin(), b.scene.clusters->columns.end(), c) != b.scene.clusters->columns.end();
    };
    auto check = [&](const char* flag, const std::vector<std::string>& values, bool named) {
        for (const std::string& v : values) {
            const std::string name = named ? v : v.substr(0, v.rfind('='));
            const auto c = b.table.find(name);
            if (c && !used(*c))
                throw InputError(fmt::format("{} {}: column {} drives no feature of the mapping (map it, e.g. --map x={}); leave it out", flag,
                                             shownText(v, 64), quotedText(name), shownText(name, 64)));
        }
    };
    check("--scale", o.scales, false);
    check("--invert", o.inverted, true);
    check("--range", o.ranges, false);
}

double heldPictureBytes(double pixels, StereoMode stereo) {
    switch (stereo) {
        case StereoMode::Off: return pixels * 4.0;
        case StereoMode::Anaglyph: return pixels * 4.0 * 3.0;
        default: return pixels * 4.0 * 4.0;  // two eyes, and the pair of twice their size
    }
}

void requirePictureMemory(double bytes, const std::string& pictures) {
    requireWithinMemoryBudget(bytes, pictures, "lower --width and --height (or raise --memory-budget)");
}

namespace {

// The plot scene of the records `keep` holds (all when empty), as buildScene and each animation step make it.
PlotData plotRecords(Scene& scene, const Mapping& mapping, const Table& table, const SceneOptions& o, std::span<const ColumnScale> scales,
                     MissingMode missing, std::span<const std::uint8_t> keep, std::span<const std::uint8_t> highlighted, const std::string& where) {
    std::optional<ClusterSpec> cluster;
    if (!o.cluster.empty()) {
        cluster = parseClusterSpec(o.cluster);
        cluster->seed = o.clusterSeed;
    }
    std::optional<std::size_t> label;
    if (!o.label.empty()) {
        label = table.find(o.label);
        if (!label) throw InputError(fmt::format("--label {}: no column {} in {}; columns: {}", shownText(o.label), quotedText(o.label),
                                                 shownText(table.source(), 256), shownText(fmt::format("{}", fmt::join(table.columnNames(), ", ")), 300)));
    }
    return makePlotScene(scene, mapping, table,
                         {.missing = missing, .limit = o.limit, .scales = scales, .keep = keep, .highlight = highlighted,
                          .highlightText = shownText(o.highlight, 48), .filterText = shownText(where, 48),
                          .cluster = cluster ? &*cluster : nullptr, .labelColumn = label});
}

}  // namespace

BuiltScene buildScene(const SceneOptions& o) {
    if (static_cast<long long>(o.width) * o.height > kMaxImagePixels)
        throw InputError(fmt::format("--width {} --height {}: image larger than 64 megapixels", o.width, o.height));
    const auto missing = parseMissingMode(o.missing);
    if (!missing) throw InputError(fmt::format("--missing {}: expected skip, default or shelf", o.missing));
    if (o.prefs.autoCluster > 0.0f && !o.cluster.empty())
        throw InputError(fmt::format("--auto-cluster: groups far regions by itself, and --cluster {} groups the records; give one of them",
                                     shownText(o.cluster, 64)));
    Table table = o.table ? *o.table : loadSource(o.source);  // a copy shares the columns' numbers (data/column_values.h)
    Mapping mapping = resolveMapping(o.mapping, table);
    const std::vector<ColumnScale> scales = resolveScales(table, o.scales, o.inverted, o.ranges);
    const std::size_t drawn = o.limit > 0 ? std::min(o.limit, table.rows()) : table.rows();
    requireWithinMemoryBudget(static_cast<double>(table.rows()) * static_cast<double>(table.columnCount()) * sizeof(float) +
                                  static_cast<double>(drawn) * sizeof(GlyphInstance),
                              fmt::format("{} glyphs from {} rows of {} columns", drawn, table.rows(), table.columnCount()),
                              "draw fewer records (--limit)");
    PhaseProgress progress(fmt::format("placing {} glyphs", drawn));
    Scene scene;
    scene.prefs = o.prefs;
    if (o.autoGlyphSize) scene.prefs.glyphSize = defaultGlyphSize(drawn);
    if (o.noLod) scene.prefs.lod.impostorPixels = 0, scene.prefs.lod.nearSpacing = 0;
    scene.prefs.texturePattern = parseTexturePattern(o.texturePattern).value_or(TexturePattern::Noise);
    scene.prefs.background = parseBackground(o.background).value_or(Background::Black);
    scene.prefs.rim = parseRim(o.rim).value_or(Rim::Auto);
    scene.prefs.slicing.shading = o.shading == "depth" ? Shading::DepthGrading : o.shading == "none" ? Shading::None : Shading::Lambert;
    const bool hues = o.colourMode == "hues" || (o.colourMode == "auto" && seedColumns(table));
    scene.prefs.colours.mode = hues ? ColourMode::Hues : ColourMode::Viridis;
    std::vector<std::uint8_t> keep, highlighted;
    if (!o.where.empty()) keep = RecordFilter::parse(o.where, table, "--where").evaluate(table);
    if (!o.highlight.empty()) highlighted = RecordFilter::parse(o.highlight, table, "--highlight").evaluate(table);
    std::optional<Animation> animation;
    if (!o.animation.column.empty()) animation = Animation::make(table, o.animation);
    PlotData plot = plotRecords(scene, mapping, table, o, scales, *missing, keep, highlighted, o.where);
    if (plot.report.total == 0) throw InputError(fmt::format("{}: no records to draw", table.source()));
    BuiltScene b{std::move(table), std::move(plot.normalized), std::move(mapping), std::move(scene), o.camera,
                 o.mode == "nav" ? RenderMode::Navigation : RenderMode::HighDetail};
    b.transforms = std::move(plot.transforms);
    b.scales = scales;
    b.missing = *missing;
    b.report = std::move(plot.report);
    b.records = std::move(plot.records);
    b.limit = o.limit;
    b.where = o.where;
    b.highlight = o.highlight;
    b.whereKeep = keep;
    b.whereText = o.where;
    b.keep = std::move(keep);
    b.highlighted = std::move(highlighted);
    b.animation = std::move(animation);
    b.userCamera = o.camera;
    b.userCamera.projection = o.perspective ? Projection::Perspective : Projection::Orthographic;
    b.framed = o.target.empty();
    if (!b.framed) b.userCamera.target = glm::vec3(o.target[0], o.target[1], o.target[2]);
    b.camera = b.cameraAt(0.0f, o.width, o.height);
    return b;
}

Camera BuiltScene::cameraAt(float azimuth, int width, int height) const {
    Camera c = userCamera;
    c.azimuth += azimuth;
    return framed ? frameCamera(c, scene, width, height) : c;
}

std::optional<std::size_t> BuiltScene::glyphOf(std::size_t record) const {
    const auto it = std::lower_bound(records.begin(), records.end(), static_cast<std::uint32_t>(record));
    if (it == records.end() || *it != record) return std::nullopt;
    return static_cast<std::size_t>(it - records.begin());
}

std::string BuiltScene::whyNotDrawn(std::size_t record) const {
    if (glyphOf(record)) return "";
    if (record >= table.rows()) return fmt::format("no such record (the table has {})", table.rows());
    if (limit > 0 && record >= limit) return fmt::format("beyond --limit {}", limit);
    if (!keep.empty() && !keep[record]) return "filtered out by --where " + shownText(where);
    std::string missingText, outsideText;
    std::vector<std::size_t> seen;
    for (std::size_t f = 0; f < kFeatureCount; ++f) {
        const Binding& bd = mapping.binding(static_cast<Feature>(f));
        if (bd.kind != Binding::Kind::Dimension || std::find(seen.begin(), seen.end(), bd.column) != seen.end()) continue;
        seen.push_back(bd.column);
        const Column& c = table.column(bd.column);
        if (c.isMissing(record)) missingText += fmt::format("{}{} missing", missingText.empty() ? "" : ", ", shownText(c.name));
        else if (normalized && std::isnan(normalized->value(bd.column, record)))
            outsideText += fmt::format("{}{} outside --range", outsideText.empty() ? "" : ", ", shownText(c.name));
    }
    if (!missingText.empty() || !outsideText.empty())
        return missingText + (missingText.empty() || outsideText.empty() ? "" : ", ") + outsideText;
    return "not drawn";
}

void reportRecords(const BuiltScene& b, const char* command) {
    if (!b.scene.guides) return;
    const RecordAccount& r = b.scene.guides->records;
    if (r.drawn < r.total) {
        std::string why;
        for (const auto& [reason, n] : r.notDrawn) why += fmt::format("{}{} ({})", why.empty() ? "" : ", ", reason, n);
        note("{}: {} of {} {} not drawn: {}\n", command, r.total - r.drawn, r.total, r.total == 1 ? "record" : "records", why);
    }
    if (!r.drawnMissing.empty()) {
        std::string what;
        for (const auto& [name, n] : r.drawnMissing) what += fmt::format("{}{} ({})", what.empty() ? "" : ", ", name, n);
        note("{}: drawn {} although missing: {}\n", command, r.missing == MissingMode::Shelf ? "on a shelf or at a default" : "at a default, ringed",
                   what);
    }
}

CLI::Option* addExportRecordsOption(CLI::App& cmd, std::string& path) {
    return cmd.add_option("--export-records", path,
                          "FILE.csv: write the records --where selects (all without it, within --limit), every column of the source "
                          "as it gave them (.tsv: tab-separated)")
        ->check(nonEmpty("an output file name"));
}

void checkExportRecordsPath(const std::string& path) { checkCsvOutputPath(path, "--export-records"); }

std::vector<std::size_t> selectedRecords(const BuiltScene& b) {
    const std::size_t n = b.limit > 0 ? std::min(b.limit, b.table.rows()) : b.table.rows();
    std::vector<std::size_t> rows;
    for (std::size_t r = 0; r < n; ++r)
        if (b.keep.empty() || b.keep[r]) rows.push_back(r);
    return rows;
}

void exportRecords(const BuiltScene& b, const std::string& path, const char* command) {
    if (path.empty()) return;
    const std::vector<std::size_t> rows = selectedRecords(b);
    writeCsvRows(path, b.table, rows);
    note("{}: wrote {} ({} of {} records{}, {} columns)\n", command, shownText(path, 256), rows.size(), b.table.rows(),
         b.where.empty() ? "" : fmt::format(" where {}", shownText(b.where, 200)), b.table.columnCount());
}

}  // namespace vol::cli

namespace vol::cli {

void addAnimationOptions(CLI::App& cmd, AnimationSpec& a) {
    auto* g = "Time in motion";
    cmd.add_option("--animate", a.column,
                   "COLUMN (time or ordinal): step through its values in order; step k draws the records whose value is at most the "
                   "step's (records appear). render: one frame per step (an .mp4 film, or NAME_000.png ...)")
        ->group(g)->check(nonEmpty("a column name"));
    cmd.add_option("--track", a.track,
                   "ID (with --animate): an identity column; each identity is drawn once per step, at its record of the latest value up "
                   "to the step's (it moves)")
        ->group(g)->check(nonEmpty("a column name"));
    cmd.add_option("--animate-bins", a.bins, "N (with --animate): N equal steps over the column's range instead of one per distinct value")
        ->group(g)->check(numberIn({1, static_cast<double>(kMaxAnimationSteps), true}));
}

void checkAnimationFlags(const AnimationSpec& a, const CLI::App& cmd) {
    if (!a.column.empty()) return;
    if (flagGiven(cmd, "--track"))
        throw InputError(fmt::format("--track {}: moves the records of an animation; give --animate COLUMN (a time or ordinal column) too",
                                     shownText(a.track)));
    if (flagGiven(cmd, "--animate-bins")) throw InputError("--animate-bins: the steps of an animation; give --animate COLUMN too");
}

void showAnimationStep(BuiltScene& b, const SceneOptions& o, std::size_t k) {
    const Animation& a = *b.animation;
    b.keep = a.keep(b.table, k, b.whereKeep);
    b.where = b.whereText.empty() ? a.stepExpression(k) : fmt::format("({}) and {}", b.whereText, a.stepExpression(k));
    std::string said = b.whereText.empty() ? a.stepText(k) : fmt::format("({}) and {}", b.whereText, a.stepText(k));
    if (a.tracked()) said += fmt::format(", the latest of each {}", b.table.column(a.trackColumn()).name);
    PlotData plot = plotRecords(b.scene, b.mapping, b.table, o, b.scales, b.missing, b.keep, b.highlighted, said);
    b.transforms = std::move(plot.transforms);
    b.normalized = std::move(plot.normalized);
    b.report = std::move(plot.report);
    b.records = std::move(plot.records);
    b.step = k;
}

void replotScene(BuiltScene& b, const SceneOptions& o) {
    SceneOptions with = o;
    with.highlight = b.highlight;
    PlotData plot = plotRecords(b.scene, b.mapping, b.table, with, b.scales, b.missing, b.keep, b.highlighted, b.where);
    b.transforms = std::move(plot.transforms);
    b.normalized = std::move(plot.normalized);
    b.report = std::move(plot.report);
    b.records = std::move(plot.records);
}

}  // namespace vol::cli
