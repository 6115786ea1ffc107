#pragma once
// Flags shared by the commands that build a scene: render, pick, bench.
#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "vol/data/animation.h"
#include "vol/data/filter.h"
#include "vol/data/normalize.h"
#include "vol/data/scale.h"
#include "vol/mapping/instances.h"
#include "vol/scene/camera/camera.h"
#include "vol/scene/overlay/guides.h"
#include "vol/scene/scene.h"
#include "vol/scene/camera/stereo.h"

namespace vol::cli {

/// The largest image a command draws (64 megapixels).
inline constexpr long long kMaxImagePixels = 64ll * 1024 * 1024;

/// @throws InputError (--memory-budget) when `pictures` (what a command holds at once: eyes, walls,
/// a composed pair), with what the process holds already, would pass the memory budget. Called before
/// the first picture is allocated, once the data is in memory.
void requirePictureMemory(double bytes, const std::string& pictures);
/// The 8-bit pictures a view of `pixels` leaves once drawn, in bytes: one, or in stereo both eyes'
/// and the pair composed of them (side by side or top and bottom: twice the pixels; anaglyph: once).
double heldPictureBytes(double pixels, StereoMode stereo);

struct SceneOptions {
    SourceSpec source{.records = 50};
    std::shared_ptr<const Table> table;  // a table already in memory (the Python module's) instead of the source flags
    std::size_t limit = 0;  // first N records of a file; 0 = all
    MappingOptions mapping;
    ScenePreferences prefs;
    bool autoGlyphSize = false;  // prefs.glyphSize from the number of glyphs (defaultGlyphSize): the CLI's choice until --glyph-size is given
    std::string shading = "lambert";
    std::string texturePattern = "noise";
    std::string colourMode = "auto";
    std::string background = "black";       // --background black|white|grey
    std::string rim = "auto";               // --rim auto|on|off
    Camera camera;
    bool perspective = false;
    std::vector<float> target;
    int width = 640, height = 480;
    std::string mode = "hd";
    bool noLod = false;
    // Reading the picture (DESIGN 11)
    std::string missing = "skip";           // --missing skip|default|shelf
    std::vector<std::string> scales;        // --scale COLUMN=linear|log|sqrt|rank
    std::vector<std::string> inverted;      // --invert COLUMN
    std::vector<std::string> ranges;        // --range COLUMN=LO,HI
    // Finding records (DESIGN 11)
    std::string where;                      // --where EXPR (data/filter.h): records not matching are not drawn; "" = all
    std::string highlight;                  // --highlight EXPR: matching records highlighted, the rest dimmed; "" = none
    std::string label;                      // --label COLUMN: its values beside the highlighted glyphs (all without a highlight); "" = none
    // Cluster glyphs (scene/cluster/clusters.h)
    std::string cluster;                    // --cluster k-means:K[:DIMS] | COLUMN; "" = none
    std::uint64_t clusterSeed = 1;          // --cluster-seed
    // Time in motion (data/animation.h): render and view only (addAnimationOptions)
    AnimationSpec animation;                // --animate COLUMN, --track ID, --animate-bins N; column "" = none
};

void addSceneOptions(CLI::App& cmd, SceneOptions& o);

/// --stereo, --focal-distance and --eye-separation (render and view).
struct StereoFlags {
    std::string mode = "off";
    StereoSettings settings;
    StereoSettings resolved() const;  // the settings with the mode parsed
};
void addStereoOptions(CLI::App& cmd, StereoFlags& s);

/// A built scene and what it was built from.
struct BuiltScene {
    Table table;
    std::unique_ptr<NormalizedTable> normalized;
    Mapping mapping;
    Scene scene;
    Camera camera;          // framed for the image (frameCamera) unless --target was given
    RenderMode mode;
    std::vector<ColumnTransform> transforms;  // per column
    std::vector<ColumnScale> scales;          // per column, as the flags set them
    MissingMode missing = MissingMode::Skip;
    InstanceReport report;  // what became of the records
    bool framed = true;     // the camera is framed (each --orbit frame is framed again)
    Camera userCamera;      // the camera the flags give (its zoom multiplies the framed one)
    std::vector<std::uint32_t> records;  // per glyph, its record (glyphs are the drawn records only)
    std::size_t limit = 0;               // --limit (0 = all records)
    std::string where, highlight;        // the expressions, empty when not given
    std::vector<std::uint8_t> keep;      // --where: per record, 1 where it matches; empty without --where
    std::vector<std::uint8_t> highlighted;  // --highlight: per record, 1 where it matches; empty without it
    std::optional<Animation> animation;     // --animate; the scene shows every step at once until showAnimationStep
    std::vector<std::uint8_t> whereKeep;    // --where alone (keep is it AND the step's records once a step is shown)
    std::string whereText;                  // --where alone
    std::optional<std::size_t> step;        // the animation step shown (showAnimationStep); none: all records

    /// The camera of a frame turned `azimuth` degrees from the first.
    Camera cameraAt(float azimuth, int width, int height) const;
    /// The glyph index of a record, or nullopt when the record is not drawn.
    std::optional<std::size_t> glyphOf(std::size_t record) const;
    /// Why a record has no glyph ("filtered out by --where ...", "Power missing", "beyond --limit 10"),
    /// "" when it has one.
    std::string whyNotDrawn(std::size_t record) const;
};

/// Loads the source, resolves the mapping, makes the instances and the guides. @throws InputError.
BuiltScene buildScene(const SceneOptions& o);

/// The scene placed again from the built scene's mapping, kept records, highlight (b.highlighted, said as
/// b.highlight) and preferences, after a change of any: the camera, scales and source stay. @throws InputError.
void replotScene(BuiltScene& b, const SceneOptions& o);

/// --animate COLUMN, --track ID, --animate-bins N (render and view).
void addAnimationOptions(CLI::App& cmd, AnimationSpec& a);
/// --track or --animate-bins without --animate. @throws InputError naming the flag.
void checkAnimationFlags(const AnimationSpec& a, const CLI::App& cmd);
/// The scene of animation step k: the records of the step (data/animation.h) among those --where keeps,
/// placed again; the camera, scales and guides stay. `where` and the account say the step's expression.
/// @pre b.animation
void showAnimationStep(BuiltScene& b, const SceneOptions& o, std::size_t k);

/// What a command does with the scene flags: the viewer switches projection and mode itself and maps
/// columns later, so it takes flags a picture would ignore.
enum class SceneUse { Picture, Viewer };
/// Refuses the scene flags given on the command line that the command would ignore (README: "Empty
/// values and ignored flags"): the generator's -n and --seed with --data; --cluster-seed without
/// k-means; and for a picture (render, pick, wall) --fov without a perspective, the stereo settings
/// without --stereo, the HD slicing flags in navigation mode and the navigation flags in HD; the
/// source flags when the table is given in memory (SceneOptions::table). Called
/// before any work. @throws InputError naming the flag.
void refuseIgnoredSceneFlags(const CLI::App& cmd, const SceneOptions& o, SceneUse use);
/// For a picture: refuses a --scale, --invert or --range of a column that neither drives a feature
/// nor is grouped by --cluster.
void refuseUnmappedScales(const BuiltScene& b, const SceneOptions& o);

/// --export-records FILE.csv (render, pick): the records --where selects (all without it), within
/// --limit, written with every column of the source.
CLI::Option* addExportRecordsOption(CLI::App& cmd, std::string& path);
/// Refuses an export file that is not .csv or .tsv; checks it as an output (never an input, never a non-file).
void checkExportRecordsPath(const std::string& path);
/// The records --where selects, in source order.
std::vector<std::size_t> selectedRecords(const BuiltScene& b);
/// Writes them (when `path` is not empty) and says so on stderr, prefixed with the command's name.
void exportRecords(const BuiltScene& b, const std::string& path, const char* command);

/// "6 of 398 records not drawn: Horsepower missing (6)" on stderr when records were left out or
/// drawn at a default, prefixed with the command's name.
void reportRecords(const BuiltScene& b, const char* command);

}  // namespace vol::cli
