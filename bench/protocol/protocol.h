#pragma once
// The seed's performance protocol (appendix H.2, DESIGN 8), one code path for every backend: the
// scene, the measurements and their definitions, and facts about the machine. Used by
// `volumetrics bench`.
//
// The scene: N 2sphere records (seed 1) as hourglasses (or another type) with the default mapping
// (seed table H.1), 128^3 volumes, 16 planes per glyph, 128x128 slice textures, Lambert shading, a
// 640x480 image; above N = 1000 the glyph size shrinks as 0.04 (1000 / N)^(1/3), so that the glyphs
// fill the same fraction of the cube as at 1000.
//
// The figures (each measured in a process of its own, so that the peak memory is this measurement's):
//   first_frame_s  from nothing to the first HD image: generating, normalizing and mapping the data,
//                  templates, slices and impostors, drawing
//   reslice_s      making what a new view needs (HD stacks and impostors, the frame list) after the
//                  view-aligned stacks were dropped: the seed's "time to reslice all glyphs"
//   hd_fps         HD frames of a still camera, everything resident (the seed's HD figure: it drew
//                  presliced glyphs and resliced on request): frame list and drawing
//   hd_orbit_fps   HD frames with the camera orbiting 2 degrees a frame: every frame reslices what the
//                  new view needs
//   nav_fps        navigation frames with the camera orbiting 2 degrees a frame
//   peak_mib       the process's peak resident memory
//   hd_cpu_ms, nav_cpu_ms  processor time (all threads) per HD and navigation frame: on a shared
//                  machine a steadier figure than the frame rate (on an idle one with T threads the
//                  frame takes at least hd_cpu_ms / T)
// A frame ends with an 8-bit RGBA image in memory (CPU) or in an RGBA8 target (OpenGL, after glFinish).
//
// The paths (DESIGN 8, `--path`): `overview` is the protocol above. `orbit` and `fly` follow a camera
// path of kPathFrames frames twice, once navigating and once in HD, and time every frame:
//   orbit  the overview's camera orbiting 2 degrees a frame
//   fly    perspective from outside the data's box into its densest region and through it, turning
//          90 degrees on the way (pathCameras())
// Both rest at five stops (every kPathFrames / 5 frames): at each, after navigating there, the first
// HD frame is the settle time (what a user waits for HD when the camera stops). Figures:
//   nav_ms_p50/p95/max   navigation frames along the path
//   hd_ms_p50/p95/max    HD frames along the path (the camera moving: each reslices what it needs)
//   settle_ms_max        the longest settle of the five stops
//   hd_cpu_ms, nav_cpu_ms  processor time (all threads) per HD and navigation frame along the path
//   impostors, stacks, volumes, culled: of the HD frame with the most glyphs drawn from slices
// `closeup` is one glyph filling about 300 px of a 500x500 view against a reference sampled finely
// from its formula (closeup.h: closeup_levels, closeup_over24_pct, closeup_pixels, hd_ms_*).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vol/backend/backend.h"
#include "vol/glyphs/glyph_type.h"
#include "vol/scene/camera/camera.h"
#include "vol/scene/scene.h"

namespace vol::bench {

/// One row of the seed's table: hourglass glyphs, 2 x P4 Xeon 2.4 GHz, GeForce 4, 2004.
struct SeedPerformance {
    std::size_t n;
    double hdFps, navFps, resliceS;
};
inline constexpr SeedPerformance kSeedPerformance[] = {
    {50, 9.05, 145.99, 3.9}, {250, 1.80, 30.33, 19.55}, {500, 0.89, 15.13, 39.3}, {1000, 0.405, 7.5, 78.44}};
const SeedPerformance* seedPerformance(std::size_t n);

/// VTK 9.1's vtkFixedPointVolumeRayCastMapper drawing N separate small translucent volumes on the
/// development machine (2 cores), measured once, for scale (not by this program).
struct VtkReference {
    std::size_t n;
    double fps;
};
inline constexpr VtkReference kVtkReference[] = {{1000, 4.2}, {5000, 0.75}};

double peakRssMiB();
std::string cpuName();  // backend/backend.h's processorName()

/// The protocol's glyph size for N glyphs: 0.04 up to 1000, then 0.04 (1000 / N)^(1/3).
float protocolGlyphSize(std::size_t n);
/// The protocol scene for N glyphs of a type.
Scene makeProtocolScene(const GlyphType& type, std::size_t n);


enum class Path { Overview, Orbit, Fly, Closeup };
const char* pathName(Path p);
std::optional<Path> pathNamed(const std::string& name);
const char* projectionName(Projection p);

/// Frames of the orbit and fly paths, and the stops on them.
inline constexpr int kPathFrames = 60;
inline constexpr int kPathStops = 5;
struct CameraPath {
    std::vector<Camera> cameras;  // one per frame
    std::vector<int> stops;       // frame indices where the camera rests until HD shows
};
/// The point the fly path goes through: the mean of the glyph centres in the fullest cell of an 8^3
/// grid over the unit cube (the first such cell on a tie).
glm::vec3 densestPoint(const Scene& scene);
/// The cameras of a path (orbit, fly) for a scene, with the projection asked (fly: perspective).
CameraPath pathCameras(Path path, Projection projection, const Scene& scene);

struct Options {
    const GlyphType* type = nullptr;
    int width = 640, height = 480;
    int frames = 5;
    bool unshared = false;  // also time slicing every glyph on its own (the seed's method), N <= 1000
    bool lod = true;        // false: every glyph from its slice stack (no impostors, no added planes)
    bool nearFormula = false;  // true: near glyphs from their type's formula (LevelOfDetail::nearFormula)
    Path path = Path::Overview;
    Projection projection = Projection::Orthographic;
    std::string stopPictures;  // orbit, fly: the HD picture at each stop to framePath(this, stop, kPathStops); empty: none
};

/// p (0..1) of a set of values, by nearest rank (p95 of 60 frames: the 57th smallest); 0 when empty.
double percentile(std::vector<double> values, double p);

struct Figures {
    std::size_t n = 0;
    std::string backend{kReferenceBackend};  // the registry's name (backend/backend.h)
    float glyphSize = 0;
    double firstFrameS = 0, resliceS = 0, hdFps = 0, hdOrbitFps = 0, navFps = 0, peakMib = 0;
    double hdCpuMs = 0, navCpuMs = 0;
    double unsharedFirstS = -1, unsharedS = -1;  // < 0: not measured
    std::size_t impostors = 0, stacks = 0, volumes = 0, culled = 0;  // HD levels of detail of the first frame
    double navPlanes = 0;                                          // mean planes per sliced glyph navigating
    std::size_t sharedStacks = 0;                                  // distinct HD stacks
    double bytesPerGlyph = 0;                                      // the glyph table and the instances, per glyph
    Path path = Path::Overview;
    Projection projection = Projection::Orthographic;
    // orbit, fly: frame times along the path, milliseconds (< 0: not measured)
    double navMsP50 = -1, navMsP95 = -1, navMsMax = -1, hdMsP50 = -1, hdMsP95 = -1, hdMsMax = -1, settleMsMax = -1;
    // closeup: against the fine reference (closeup.h)
    double closeupLevels = -1, closeupOverPercent = -1, closeupVoxelLevels = -1, closeupVoxelOverPercent = -1;
    int closeupPixels = 0;
    std::string renderer;
    std::string json() const;
    static std::optional<Figures> fromJson(const std::string& line);
};

/// Runs one measurement in this process. @throws std::runtime_error (e.g. no OpenGL context).
Figures measure(const std::string& backend, std::size_t n, const Options& options);

}  // namespace vol::bench
