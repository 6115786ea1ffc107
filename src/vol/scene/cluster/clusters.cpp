#include "vol/scene/cluster/clusters.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <glm/geometric.hpp>

#include "vol/base/error.h"
#include "vol/base/text.h"
#include "vol/data/kmeans.h"
#include "vol/data/time.h"
#include "vol/scene/overlay/guides.h"

namespace vol {

namespace {

constexpr std::string_view kKMeans = "k-means:";

std::vector<std::string> splitNames(std::string_view s) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= s.size()) {
        const std::size_t end = std::min(s.find(',', start), s.size());
        out.emplace_back(s.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

std::size_t columnOf(const Table& table, const std::string& name) {
    if (auto c = table.find(name)) return *c;
    std::vector<std::string> names;
    for (std::size_t c = 0; c < table.columnCount(); ++c) names.push_back(table.column(c).name);
    throw InputError(fmt::format("--cluster: no dimension {} (the dimensions: {})", doubleQuotedName(name), fmt::join(names, ", ")));
}

// The members' value of a feature for their cluster glyph: the mean, or for a nominal dimension the
// most frequent value (a mean of category codes would be a category none of them has).
float groupValue(const std::vector<GlyphInstance>& glyphs, std::span<const std::uint32_t> members, Feature f, bool nominal) {
    const std::size_t fi = index(f);
    if (nominal) {
        std::map<float, std::size_t> count;
        for (std::uint32_t m : members) ++count[glyphs[m].values[fi]];
        return std::max_element(count.begin(), count.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
    }
    double s = 0;
    for (std::uint32_t m : members) s += glyphs[m].values[fi];
    return static_cast<float>(s / static_cast<double>(members.size()));
}

// Each glyph's group (UINT32_MAX: none) and the groups' labels, by one method.
struct Grouping {
    std::vector<std::uint32_t> groupOf;
    std::vector<std::string> labels;
};

void groupByColumn(Grouping& out, ClusterSet& set, const Scene& scene, const ClusterSpec& spec, const Table& table) {
    const std::size_t n = scene.glyphs.size();
    std::vector<std::uint32_t>& groupOf = out.groupOf;
    std::vector<std::string>& labels = out.labels;
    const std::size_t c = columnOf(table, spec.dimensions.at(0));
    const Column& col = table.column(c);
    set.columns = {c};
    set.method = fmt::format("by {}", col.name);
    std::map<double, std::uint32_t> codes;  // value -> a row holding it, then its group, in value order
    for (std::size_t g = 0; g < n; ++g) {
        const std::uint32_t r = scene.glyphs[g].record;
        if (r >= col.size() || col.isMissing(r)) continue;
        codes.try_emplace(col.values[r], r);
        if (codes.size() > kMaxColumnGroups)
            throw InputError(fmt::format("--cluster {}: the column has more than {} distinct values; group it with k-means:K:{} instead",
                                         doubleQuotedName(col.name), kMaxColumnGroups, col.name));
    }
    std::uint32_t next = 0;
    for (auto& [value, code] : codes) {
        labels.push_back(fmt::format("{} = {}", col.name, shownText(col.rawText(code), 80)));
        code = next++;
    }
    for (std::size_t g = 0; g < n; ++g) {
        const std::uint32_t r = scene.glyphs[g].record;
        if (r < col.size() && !col.isMissing(r)) groupOf[g] = codes.at(col.values[r]);
    }
}

void groupByKMeans(Grouping& out, ClusterSet& set, const Scene& scene, const ClusterSpec& spec, const Mapping& mapping, const Table& table,
                   const NormalizedTable& normalized) {
    const std::size_t n = scene.glyphs.size();
    std::vector<std::uint32_t>& groupOf = out.groupOf;
    std::vector<std::string>& labels = out.labels;
    std::vector<std::size_t> cols;
    if (spec.dimensions.empty()) {
        for (Feature f : {Feature::X, Feature::Y, Feature::Z}) {
            const Binding& b = mapping.binding(f);
            if (b.kind == Binding::Kind::Dimension && std::find(cols.begin(), cols.end(), b.column) == cols.end()) cols.push_back(b.column);
        }
        if (cols.empty())
            throw InputError("--cluster k-means: no dimension drives x, y or z; name the dimensions to cluster: k-means:K:DIM,DIM");
    } else {
        for (const std::string& d : spec.dimensions) cols.push_back(columnOf(table, d));
    }
    std::vector<std::string> names;
    for (std::size_t c : cols) {
        if (table.column(c).kind == ColumnKind::Nominal)
            throw InputError(fmt::format("--cluster k-means: {} is nominal (categories have no mean); group by it with --cluster {}",
                                         doubleQuotedName(table.column(c).name), table.column(c).name));
        names.push_back(table.column(c).name);
    }
    set.columns = cols;
    // The points: each glyph's normalized values (the scales the axes show), when none is missing.
    const int dims = static_cast<int>(cols.size());
    std::vector<std::uint32_t> clustered;
    std::vector<float> points;
    for (std::size_t g = 0; g < n; ++g) {
        const std::uint32_t r = scene.glyphs[g].record;
        bool ok = r < normalized.rows();
        for (std::size_t i = 0; ok && i < cols.size(); ++i) ok = std::isfinite(normalized.value(cols[i], r));
        if (!ok) continue;
        clustered.push_back(static_cast<std::uint32_t>(g));
        for (std::size_t c : cols) points.push_back(normalized.value(c, r));
    }
    if (static_cast<std::size_t>(spec.k) > clustered.size())
        throw InputError(fmt::format("--cluster k-means:{}: more clusters than the {} drawn with {} present", spec.k,
                                     plural(clustered.size(), "record", "records"), fmt::join(names, ", ")));
    const double work = static_cast<double>(spec.k) * static_cast<double>(clustered.size()) * dims;
    if (work > kMaxKMeansWork)
        throw InputError(fmt::format("--cluster k-means:{}: {} records x {} dimensions x {} clusters is too much work (more than 2^30 "
                                     "distance terms an iteration); use fewer clusters, fewer records (--limit) or group by a column",
                                     spec.k, clustered.size(), dims, spec.k));
    set.method = fmt::format("k-means++ (K = {}, seed {}) on {}", spec.k, spec.seed, fmt::join(names, ", "));
    if (!clustered.empty()) {
        const KMeansResult km = kmeans(points, dims, {.k = spec.k, .seed = spec.seed});
        set.iterations = km.iterations;
        for (std::size_t i = 0; i < clustered.size(); ++i) groupOf[clustered[i]] = km.assignment[i];
        for (int c = 0; c < spec.k; ++c) labels.push_back(fmt::format("cluster {}", c + 1));
    }
}

// Automatic: the cells of a world grid over the glyphs' centres, G cells per axis.
void groupByGrid(Grouping& out, ClusterSet& set, const Scene& scene, const ClusterSpec& spec) {
    const std::size_t n = scene.glyphs.size();
    const int cells = autoClusterGridCells(n);
    set.gridCells = cells;
    set.glyphsPerPixel = spec.glyphsPerPixel;
    set.method = fmt::format("automatic: far regions over {:g} glyphs per pixel, a {} x {} x {} grid", spec.glyphsPerPixel, cells, cells, cells);
    std::vector<glm::vec3> centres(n);
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (std::size_t g = 0; g < n; ++g) {
        centres[g] = placeGlyph(scene.glyphs[g], scene.prefs).centre;
        if (!std::isfinite(centres[g].x + centres[g].y + centres[g].z)) continue;
        lo = glm::min(lo, centres[g]), hi = glm::max(hi, centres[g]);
    }
    const glm::vec3 span = glm::max(hi - lo, glm::vec3(1e-6f));
    std::map<std::uint32_t, std::uint32_t> cellGroup;  // cell index -> group, in cell order
    std::vector<std::uint32_t> cellOf(n, UINT32_MAX);
    for (std::size_t g = 0; g < n; ++g) {
        const glm::vec3 c = centres[g];
        if (!std::isfinite(c.x + c.y + c.z)) continue;
        glm::ivec3 i;
        for (int a = 0; a < 3; ++a) i[a] = std::clamp(static_cast<int>((c[a] - lo[a]) / span[a] * static_cast<float>(cells)), 0, cells - 1);
        cellOf[g] = static_cast<std::uint32_t>((i.z * cells + i.y) * cells + i.x);
        ++cellGroup[cellOf[g]];  // counts first
    }
    for (auto& [cell, count] : cellGroup) {
        if (count < 2) {  // a record alone in its cell stays a record
            count = UINT32_MAX;
            continue;
        }
        const int x = static_cast<int>(cell) % cells, y = static_cast<int>(cell) / cells % cells, z = static_cast<int>(cell) / cells / cells;
        count = static_cast<std::uint32_t>(out.labels.size());
        out.labels.push_back(fmt::format("region ({}, {}, {}) of the {} x {} x {} grid", x + 1, y + 1, z + 1, cells, cells, cells));
    }
    for (std::size_t g = 0; g < n; ++g) {
        if (cellOf[g] == UINT32_MAX) continue;
        out.groupOf[g] = cellGroup.at(cellOf[g]);
        set.alone += out.groupOf[g] == UINT32_MAX;
    }
}

}  // namespace

int autoClusterGridCells(std::size_t records) {
    const double c = std::round(std::cbrt(static_cast<double>(records) / kRecordsPerGridCell));
    return static_cast<int>(std::clamp(c, 2.0, static_cast<double>(kMaxGridCells)));
}

ClusterSpec autoClusterSpec(float glyphsPerPixel) {
    ClusterSpec spec;
    spec.method = ClusterSpec::Method::Grid;
    spec.glyphsPerPixel = glyphsPerPixel;
    return spec;
}

ClusterSpec parseClusterSpec(std::string_view text) {
    ClusterSpec spec;
    if (text.empty()) throw InputError("--cluster: expected k-means:K, k-means:K:DIM,DIM,... or a column name, got nothing");
    if (!text.starts_with(kKMeans)) {
        spec.method = ClusterSpec::Method::Column;
        spec.dimensions = {std::string(text)};
        return spec;
    }
    std::string_view rest = text.substr(kKMeans.size());
    const std::size_t colon = rest.find(':');
    const std::string_view number = rest.substr(0, colon);
    int k = 0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), k);
    if (ec != std::errc{} || end != number.data() + number.size() || k < 1 || k > kMaxClusters)
        throw InputError(fmt::format("--cluster {}: expected the number of clusters K, a whole number in [1, {}], after \"k-means:\", got {}",
                                     quotedText(text), kMaxClusters, quotedText(number)));
    spec.k = k;
    if (colon != std::string_view::npos) {
        spec.dimensions = splitNames(rest.substr(colon + 1));
        for (const std::string& d : spec.dimensions)
            if (d.empty())
                throw InputError(fmt::format("--cluster {}: expected dimension names separated by commas after \"k-means:{}:\"",
                                             quotedText(text), k));
    }
    return spec;
}

void addClusterGlyphs(Scene& scene, const ClusterSpec& spec, const Mapping& mapping, const Table& table,
                      const NormalizedTable& normalized) {
    auto set = std::make_shared<ClusterSet>();
    const std::size_t n = scene.glyphs.size();
    Grouping grouping{std::vector<std::uint32_t>(n, UINT32_MAX), {}};
    if (spec.method == ClusterSpec::Method::Column) groupByColumn(grouping, *set, scene, spec, table);
    else if (spec.method == ClusterSpec::Method::KMeans) groupByKMeans(grouping, *set, scene, spec, mapping, table, normalized);
    else groupByGrid(grouping, *set, scene, spec);
    const std::vector<std::uint32_t>& groupOf = grouping.groupOf;
    const std::vector<std::string>& labels = grouping.labels;

    // The groups, with their members in glyph order; empty ones dropped; by decreasing size.
    std::vector<ClusterGroup> groups(labels.size());
    for (std::size_t g = 0; g < n; ++g)
        if (groupOf[g] != UINT32_MAX) groups[groupOf[g]].members.push_back(static_cast<std::uint32_t>(g));
        else if (spec.method != ClusterSpec::Method::Grid) ++set->unclustered;  // automatic: alone in its cell
    for (std::size_t i = 0; i < groups.size(); ++i) groups[i].label = labels[i];
    std::erase_if(groups, [](const ClusterGroup& c) { return c.members.empty(); });
    std::stable_sort(groups.begin(), groups.end(), [](const ClusterGroup& a, const ClusterGroup& b) { return a.members.size() > b.members.size(); });

    // One cluster glyph per group.
    const GlyphType& type = *scene.type;
    set->firstShell = n;
    scene.glyphs.reserve(n + groups.size());
    for (ClusterGroup& grp : groups) {
        GlyphInstance shell = scene.glyphs[grp.members.front()];
        shell.record = kNoRecord;
        for (const FeatureSpec& fs : type.features()) {
            const Binding& b = mapping.binding(fs.feature);
            const bool position = fs.feature == Feature::X || fs.feature == Feature::Y || fs.feature == Feature::Z;
            if (b.kind != Binding::Kind::Dimension && !position) continue;
            const bool nominal = b.kind == Binding::Kind::Dimension && table.column(b.column).kind == ColumnKind::Nominal && !position;
            shell.values[index(fs.feature)] = groupValue(scene.glyphs, grp.members, fs.feature, nominal);
        }
        shell.values[index(Feature::Size)] = 0.5f;  // the extent says how large it is
        shell.extent = 1.0f;
        shell.opacity = 1.0f;
        // The cube about the mean that holds every member's cube, at least 1.5 glyphs across.
        const Placement centre = placeGlyph(shell, scene.prefs);
        float reach = 0.0f;
        for (std::uint32_t m : grp.members) {
            const Placement p = placeGlyph(scene.glyphs[m], scene.prefs);
            const glm::vec3 d = glm::abs(p.centre - centre.centre);
            const float r = std::max({d.x, d.y, d.z}) + p.halfSize;
            if (std::isfinite(r)) reach = std::max(reach, r);
        }
        shell.extent = std::max(1.5f, reach / centre.halfSize);
        grp.shell = static_cast<std::uint32_t>(scene.glyphs.size());
        scene.glyphs.push_back(shell);
    }
    if (!scene.marks.empty()) scene.marks.resize(scene.glyphs.size(), 0);
    set->groups = std::move(groups);
    scene.clusters = std::move(set);
}

namespace {

// A cluster shell as the camera sees it: the eye inside it (perspective), behind the eye, or its side on
// screen in pixels.
struct ShellOnScreen {
    bool inside = false, behind = false;
    float side = 0.0f;
};

ShellOnScreen shellOnScreen(const Placement& shell, const Camera& camera, int width, int height) {
    constexpr float kSqrt3 = 1.7320508f;
    const bool perspective = camera.projection == Projection::Perspective;
    if (perspective && glm::length(camera.eye() - shell.centre) <= shell.halfSize * kSqrt3) return {.inside = true};
    const glm::vec3 s = camera.project(shell.centre, width, height);
    if (perspective && !(s.z > 0.0f)) return {.behind = true};
    return {.side = 2.0f * shell.halfSize * camera.pixelsPerUnit(s.z, height)};
}

float smoothEighths(float t) { return std::round(8.0f * t * t * (3.0f - 2.0f * t)) / 8.0f; }

}  // namespace

float clusterOpenness(const Placement& shell, const Camera& camera, int width, int height) {
    const ShellOnScreen on = shellOnScreen(shell, camera, width, height);
    if (on.inside) return 1.0f;
    if (on.behind) return 0.0f;
    const float f = on.side / static_cast<float>(std::max(1, std::min(width, height)));
    if (!std::isfinite(f)) return 0.0f;
    return smoothEighths(std::clamp((f - 0.5f) / 0.5f, 0.0f, 1.0f));
}

float autoClusterOpenness(const Placement& shell, std::size_t members, float glyphsPerPixel, const Camera& camera, int width, int height) {
    const ShellOnScreen on = shellOnScreen(shell, camera, width, height);
    if (on.inside) return 1.0f;
    if (on.behind) return 0.0f;
    const float density = static_cast<float>(members) / std::max(1.0f, on.side * on.side);
    if (!std::isfinite(density) || !(glyphsPerPixel > 0.0f)) return 0.0f;
    return smoothEighths(std::clamp(glyphsPerPixel / density - 1.0f, 0.0f, 1.0f));  // 0 at the threshold, 1 at half of it
}

namespace {

// The account under the picture of automatic clustering, for the view the opacities were set for.
void accountAutoClusters(Scene& scene) {
    const ClusterSet& set = *scene.clusters;
    if (!scene.guides) return;
    std::size_t closed = 0, hidden = 0;
    for (const ClusterGroup& grp : set.groups)
        if (grp.shell < scene.glyphs.size() && scene.glyphs[grp.shell].opacity >= 1.0f) ++closed, hidden += grp.members.size();
    std::string text = fmt::format("clustered over {:g} glyphs/pixel: {} of {} regions closed here, holding {}, opening nearer",
                                   set.glyphsPerPixel, closed, set.groups.size(), plural(hidden, "record", "records"));
    if (text == scene.guides->records.clusters) return;
    auto guides = std::make_shared<PlotGuides>(*scene.guides);  // a copy: a view being built may hold the old one
    guides->records.clusters = std::move(text);
    scene.guides = std::move(guides);
}

}  // namespace

bool openClusters(Scene& scene, const Camera& camera, int width, int height) {
    if (!scene.clusters) return false;
    const ClusterSet& set = *scene.clusters;
    bool changed = false;
    for (const ClusterGroup& grp : set.groups) {
        if (grp.shell >= scene.glyphs.size()) continue;
        GlyphInstance& shell = scene.glyphs[grp.shell];
        const Placement at = placeGlyph(shell, scene.prefs);
        const float open = set.glyphsPerPixel > 0.0f ? autoClusterOpenness(at, grp.members.size(), set.glyphsPerPixel, camera, width, height)
                                                     : clusterOpenness(at, camera, width, height);
        changed = changed || shell.opacity != 1.0f - open;
        shell.opacity = 1.0f - open;
        for (std::uint32_t m : grp.members) {
            changed = changed || scene.glyphs[m].opacity != open;
            scene.glyphs[m].opacity = open;
        }
    }
    if (set.glyphsPerPixel > 0.0f) accountAutoClusters(scene);
    return changed;
}

GroupSummary summarizeGroup(const ClusterGroup& group, const Scene& scene, const Table& table) {
    GroupSummary s;
    s.label = group.label;
    s.count = group.members.size();
    for (std::size_t c = 0; c < table.columnCount(); ++c) {
        const Column& col = table.column(c);
        ColumnSummary cs;
        cs.name = col.name;
        cs.kind = col.kind;
        std::map<double, std::size_t> categories;
        double sum = 0;
        for (std::uint32_t m : group.members) {
            const std::uint32_t r = scene.glyphs[m].record;
            if (r >= col.size()) continue;
            if (col.isMissing(r)) {
                ++cs.missing;
                continue;
            }
            const double v = col.values[r];
            if (cs.values == 0) cs.min = cs.max = v;
            ++cs.values;
            if (col.kind == ColumnKind::Nominal) {
                ++categories[v];
                continue;
            }
            sum += v;
            cs.min = std::min(cs.min, v), cs.max = std::max(cs.max, v);
        }
        if (cs.values > 0 && col.kind != ColumnKind::Nominal) cs.mean = sum / static_cast<double>(cs.values);
        if (!categories.empty()) {
            const auto mode = std::max_element(categories.begin(), categories.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
            cs.mode = col.categories.at(static_cast<std::size_t>(mode->first));
            cs.modeCount = mode->second;
            cs.categories = categories.size();
        }
        s.columns.push_back(std::move(cs));
    }
    return s;
}

std::vector<std::string> describeGroup(const GroupSummary& s) {
    std::vector<std::string> out;
    out.push_back(fmt::format("{}: {}", shownText(s.label, 200), plural(s.count, "record", "records")));
    for (const ColumnSummary& c : s.columns) {
        std::string line = fmt::format("  {} = ", shownText(c.name, 200));
        if (c.values == 0) line += "(all missing)";
        else if (c.kind == ColumnKind::Nominal)
            line += fmt::format("mostly {} ({} of {}), {}", shownText(c.mode, 200), c.modeCount, c.values, plural(c.categories, "category", "categories"));
        else if (c.kind == ColumnKind::Time)
            line += fmt::format("mean {} ({} .. {})", formatDateTime(c.mean, timeUnitOf(c.mean)), formatDateTime(c.min, timeUnitOf(c.min)),
                                formatDateTime(c.max, timeUnitOf(c.max)));
        else line += fmt::format("mean {:.6g} ({:.6g} .. {:.6g})", c.mean, c.min, c.max);
        if (c.missing) line += fmt::format(", {} missing", c.missing);
        out.push_back(std::move(line));
    }
    return out;
}

}  // namespace vol
