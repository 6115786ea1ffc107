#pragma once
// Cluster glyphs (seed 15, the expert interview; 2.2.1 "cluster when far"): records grouped by
// k-means (data/kmeans.h) or by a column's values, each group drawn as one glyph that stands for it:
// at its members' mean position, as large as the cube that holds its members' cubes, every mapped
// feature the members' mean (a nominal dimension: its most frequent category). From afar a cluster
// glyph is closed and its members are not drawn; as it comes to fill the view, or the camera enters
// it, its shell fades and its members appear inside it (clusterOpenness). Records a grouping cannot
// place (missing a clustered value) are drawn as they are, always.
// Automatic clustering of far regions (seed 15: "far regions are clustered"; ScenePreferences::autoCluster):
// the records are grouped by the cells of a world grid over their extent, and a cell's cluster glyph is
// closed while its records would be drawn denser than a set number of glyphs per pixel on screen
// (autoClusterOpenness): the far part of a perspective view, a dense region from afar; as the camera
// nears, each opens.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vol/data/normalize.h"
#include "vol/data/table.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/camera/camera.h"
#include "vol/scene/scene.h"

namespace vol {

/// The most groups --cluster COLUMN makes (beyond it, k-means is the tool).
inline constexpr std::size_t kMaxColumnGroups = 1024;
/// The most clusters k-means makes.
inline constexpr int kMaxClusters = 4096;
/// The most K x records x dimensions k-means takes on (one Lloyd iteration's distance terms; 2^30 is
/// about a second here, and there are at most 100 iterations): beyond it, an input error, not a hang.
inline constexpr double kMaxKMeansWork = 1073741824.0;

/// Automatic clustering: the most grid cells per axis, and the records per occupied cell the grid aims at.
inline constexpr int kMaxGridCells = 32;
inline constexpr double kRecordsPerGridCell = 8.0;
/// The grid's cells per axis for n records: round(cbrt(n / kRecordsPerGridCell)) within [2, kMaxGridCells].
int autoClusterGridCells(std::size_t records);

struct ClusterSpec {
    enum class Method : std::uint8_t { KMeans, Column, Grid };
    Method method = Method::KMeans;
    int k = 0;                            // KMeans: the number of clusters
    std::vector<std::string> dimensions;  // KMeans: the dimensions clustered (empty: those driving x, y, z); Column: the one
    std::uint64_t seed = 1;               // KMeans: the k-means++ seed
    float glyphsPerPixel = 0.0f;          // Grid: a cell's glyph closes where its records exceed this many per pixel
};

/// The automatic clustering of far regions above `glyphsPerPixel` (> 0).
ClusterSpec autoClusterSpec(float glyphsPerPixel);

/// Parses "k-means:K", "k-means:K:DIM,DIM,..." or "COLUMN" (the --cluster flag).
/// @throws InputError naming the flag and what was expected.
ClusterSpec parseClusterSpec(std::string_view text);

struct ClusterGroup {
    std::uint32_t shell = 0;             // index of its cluster glyph in the scene's glyphs
    std::vector<std::uint32_t> members;  // glyph indices, increasing
    std::string label;                   // "cluster 3", or "Origin = Japan" for a column's value
};

struct ClusterSet {
    std::string method;                  // "k-means++ (K = 4) on X, Y, Z" or "by Origin"
    std::vector<std::size_t> columns;    // the columns grouped by
    std::vector<ClusterGroup> groups;    // by decreasing size
    std::size_t firstShell = 0;          // the cluster glyphs are the scene's glyphs from here on
    std::size_t unclustered = 0;         // glyphs in no group (a clustered value missing): drawn always
    int iterations = 0;                  // k-means: Lloyd iterations run
    float glyphsPerPixel = 0.0f;         // automatic (Grid): closed above this density on screen; 0: by size (clusterOpenness)
    int gridCells = 0;                   // automatic: the grid's cells per axis
    std::size_t alone = 0;               // automatic: glyphs alone in their cell (no group; drawn always)

    /// The group whose cluster glyph glyph `g` is, or nullptr.
    const ClusterGroup* groupOfShell(std::size_t g) const {
        return g >= firstShell && g - firstShell < groups.size() ? &groups[g - firstShell] : nullptr;
    }
};

/// Groups the glyphs of a plot scene (made by makePlotScene from `mapping` and `table`, whose
/// normalized values are `normalized`) and appends one cluster glyph per group; sets scene.clusters.
/// @throws InputError for an unknown or nominal k-means dimension, K outside [1, kMaxClusters], or a
/// column with more than kMaxColumnGroups values.
void addClusterGlyphs(Scene& scene, const ClusterSpec& spec, const Mapping& mapping, const Table& table,
                      const NormalizedTable& normalized);

/// How open a cluster glyph looks from a camera, in eighths: 0 while its cube spans less than half
/// the image's shorter side, 1 when it spans all of it or the camera is inside it (perspective).
float clusterOpenness(const Placement& shell, const Camera& camera, int width, int height);

/// How open an automatic cluster glyph holding `members` records looks, in eighths: 1 when the camera
/// is inside its cube (perspective); else from its density on screen d = members / (the cube's side in
/// pixels)^2 against the threshold: 0 (closed) for d >= glyphsPerPixel, 1 for d <= glyphsPerPixel / 2,
/// smooth between; behind a perspective camera 0.
float autoClusterOpenness(const Placement& shell, std::size_t members, float glyphsPerPixel, const Camera& camera, int width, int height);

/// Sets the opacity of every cluster glyph (1 - openness) and of its members (openness) for a view
/// (automatic clusters by autoClusterOpenness, the others by clusterOpenness); for automatic ones the
/// account under the picture (PlotGuides) says how many regions this view closes.
/// Returns whether any opacity changed.
bool openClusters(Scene& scene, const Camera& camera, int width, int height);

/// What a cluster glyph stands for, per column of the table: count, mean and range (numeric, time),
/// most frequent category (nominal), missing values.
struct ColumnSummary {
    std::string name;
    ColumnKind kind = ColumnKind::Quantitative;
    std::size_t values = 0, missing = 0;
    double mean = 0, min = 0, max = 0;   // numeric and time columns, over the values present
    std::string mode;                    // nominal: the most frequent category
    std::size_t modeCount = 0, categories = 0;  // nominal: its count; the distinct categories among the members
};
struct GroupSummary {
    std::string label;
    std::size_t count = 0;
    std::vector<ColumnSummary> columns;
};
GroupSummary summarizeGroup(const ClusterGroup& group, const Scene& scene, const Table& table);
/// The summary as text lines: "cluster 2: 250 records", then "  X: mean 0.51 (0.12 .. 0.93)".
std::vector<std::string> describeGroup(const GroupSummary& summary);

}  // namespace vol
