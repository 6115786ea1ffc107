#include "protocol.h"

#include "closeup.h"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "vol/base/output_path.h"
#include "vol/data/normalize.h"
#include "vol/io/png.h"
#include "vol/data/two_sphere.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/backend/backend.h"
#include "vol/scene/frame/frame_list.h"

namespace vol::bench {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }
double processSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

const SeedPerformance* seedPerformance(std::size_t n) {
    for (const SeedPerformance& r : kSeedPerformance)
        if (r.n == n) return &r;
    return nullptr;
}

double peakRssMiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

std::string cpuName() { return processorName(); }

float protocolGlyphSize(std::size_t n) { return defaultGlyphSize(n); }

Scene makeProtocolScene(const GlyphType& type, std::size_t n) {
    const Table table = generateTwoSphere({.records = n, .seed = 1});
    const NormalizedTable norm(table);
    Scene scene;
    scene.type = &type;
    scene.glyphs = makeInstances(defaultMapping(type, table), norm);
    scene.prefs.resolution = 128;
    scene.prefs.slicing = {.planes = 16, .textureSize = 128, .shading = Shading::Lambert, .slabSamples = 1};
    scene.prefs.glyphSize = protocolGlyphSize(n);
    return scene;
}

const char* pathName(Path p) { return p == Path::Overview ? "overview" : p == Path::Orbit ? "orbit" : p == Path::Fly ? "fly" : "closeup"; }
std::optional<Path> pathNamed(const std::string& name) {
    for (Path p : {Path::Overview, Path::Orbit, Path::Fly, Path::Closeup})
        if (name == pathName(p)) return p;
    return std::nullopt;
}
const char* projectionName(Projection p) { return p == Projection::Orthographic ? "orthographic" : "perspective"; }

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const auto rank = static_cast<std::size_t>(std::ceil(std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size())));
    return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

glm::vec3 densestPoint(const Scene& scene) {
    constexpr int kCells = 8;
    std::vector<std::uint32_t> count(kCells * kCells * kCells, 0);
    std::vector<glm::dvec3> sum(count.size(), glm::dvec3(0.0));
    for (const GlyphInstance& g : scene.glyphs) {
        const glm::vec3 c(g[Feature::X], g[Feature::Y], g[Feature::Z]);
        if (!(c.x >= 0.0f && c.x <= 1.0f && c.y >= 0.0f && c.y <= 1.0f && c.z >= 0.0f && c.z <= 1.0f)) continue;
        const glm::ivec3 cell = glm::min(glm::ivec3(c * static_cast<float>(kCells)), glm::ivec3(kCells - 1));
        const std::size_t k = (static_cast<std::size_t>(cell.z) * kCells + cell.y) * kCells + cell.x;
        ++count[k], sum[k] += glm::dvec3(c);
    }
    const std::size_t best = static_cast<std::size_t>(std::max_element(count.begin(), count.end()) - count.begin());
    return count[best] ? glm::vec3(sum[best] / static_cast<double>(count[best])) : glm::vec3(0.5f);
}

CameraPath pathCameras(Path path, Projection projection, const Scene& scene) {
    CameraPath p;
    for (int s = 1; s <= kPathStops; ++s) p.stops.push_back(s * kPathFrames / kPathStops - 1);
    const Camera overview;
    if (path == Path::Orbit) {
        for (int i = 0; i < kPathFrames; ++i) {
            Camera c = overview;
            c.projection = projection;
            c.azimuth += 2.0f * static_cast<float>(i);
            p.cameras.push_back(c);
        }
        return p;
    }
    if (path != Path::Fly) return p;
    // Fly: the camera looks at the densest point from the overview's direction, 1.8 units away (outside
    // the box from anywhere inside it: its diagonal is 1.73), and closes in along its view while turning
    // 90 degrees about the vertical, passes through the point at 80% of the path and ends 0.25 beyond it
    // (the point then behind the eye). The eye: the point less the view direction times the remaining way.
    const glm::vec3 densest = densestPoint(scene);
    constexpr float kStart = 1.8f, kEnd = -0.25f, kLook = 0.1f;
    for (int i = 0; i < kPathFrames; ++i) {
        const float s = static_cast<float>(i) / static_cast<float>(kPathFrames - 1);
        Camera c = overview;
        c.projection = Projection::Perspective;
        c.azimuth = overview.azimuth + 90.0f * s;
        c.elevation = overview.elevation * (1.0f - s);
        const float way = kStart + (kEnd - kStart) * s;
        const glm::vec3 eye = densest - c.forward() * way;
        c.distance = kLook;
        c.target = eye + c.forward() * kLook;
        p.cameras.push_back(c);
    }
    return p;
}

std::string Figures::json() const {
    nlohmann::ordered_json j;
    j["n"] = n;
    j["backend"] = backend;
    j["glyph_size"] = glyphSize;
    j["hd_fps"] = hdFps;
    j["nav_fps"] = navFps;
    j["reslice_s"] = resliceS;
    j["peak_mib"] = peakMib;
    j["renderer"] = renderer;
    j["hd_orbit_fps"] = hdOrbitFps;
    j["first_frame_s"] = firstFrameS;
    j["hd_cpu_ms"] = hdCpuMs;
    j["nav_cpu_ms"] = navCpuMs;
    if (unsharedS >= 0) {
        j["unshared_first_s"] = unsharedFirstS;
        j["unshared_s"] = unsharedS;
    }
    j["impostors"] = impostors;
    j["stacks"] = stacks;
    j["volumes"] = volumes;
    j["culled"] = culled;
    j["shared_stacks"] = sharedStacks;
    j["nav_planes"] = navPlanes;
    j["bytes_per_glyph"] = bytesPerGlyph;
    j["path"] = pathName(path);
    j["projection"] = projectionName(projection);
    if (path != Path::Overview) {
        j["nav_ms_p50"] = navMsP50, j["nav_ms_p95"] = navMsP95, j["nav_ms_max"] = navMsMax;
        j["hd_ms_p50"] = hdMsP50, j["hd_ms_p95"] = hdMsP95, j["hd_ms_max"] = hdMsMax;
        j["settle_ms_max"] = settleMsMax;
    }
    if (path == Path::Closeup) j["closeup_levels"] = closeupLevels, j["closeup_over24_pct"] = closeupOverPercent, j["closeup_pixels"] = closeupPixels;
    if (path == Path::Closeup) j["closeup_voxel_levels"] = closeupVoxelLevels, j["closeup_voxel_over24_pct"] = closeupVoxelOverPercent;
    return j.dump();
}

std::optional<Figures> Figures::fromJson(const std::string& line) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("n")) return std::nullopt;
    Figures f;
    f.n = j.value("n", std::size_t{0});
    f.backend = j.value("backend", std::string(kReferenceBackend));
    f.glyphSize = j.value("glyph_size", 0.0f);
    f.hdFps = j.value("hd_fps", 0.0);
    f.navFps = j.value("nav_fps", 0.0);
    f.resliceS = j.value("reslice_s", 0.0);
    f.peakMib = j.value("peak_mib", 0.0);
    f.renderer = j.value("renderer", std::string());
    f.hdOrbitFps = j.value("hd_orbit_fps", 0.0);
    f.firstFrameS = j.value("first_frame_s", 0.0);
    f.hdCpuMs = j.value("hd_cpu_ms", 0.0);
    f.navCpuMs = j.value("nav_cpu_ms", 0.0);
    f.unsharedFirstS = j.value("unshared_first_s", -1.0);
    f.unsharedS = j.value("unshared_s", -1.0);
    f.impostors = j.value("impostors", std::size_t{0});
    f.stacks = j.value("stacks", std::size_t{0});
    f.volumes = j.value("volumes", std::size_t{0});
    f.culled = j.value("culled", std::size_t{0});
    f.sharedStacks = j.value("shared_stacks", std::size_t{0});
    f.navPlanes = j.value("nav_planes", 0.0);
    f.bytesPerGlyph = j.value("bytes_per_glyph", 0.0);
    f.path = pathNamed(j.value("path", std::string("overview"))).value_or(Path::Overview);
    f.projection = j.value("projection", std::string()) == "perspective" ? Projection::Perspective : Projection::Orthographic;
    f.navMsP50 = j.value("nav_ms_p50", -1.0), f.navMsP95 = j.value("nav_ms_p95", -1.0), f.navMsMax = j.value("nav_ms_max", -1.0);
    f.hdMsP50 = j.value("hd_ms_p50", -1.0), f.hdMsP95 = j.value("hd_ms_p95", -1.0), f.hdMsMax = j.value("hd_ms_max", -1.0);
    f.settleMsMax = j.value("settle_ms_max", -1.0);
    f.closeupLevels = j.value("closeup_levels", -1.0), f.closeupOverPercent = j.value("closeup_over24_pct", -1.0);
    f.closeupPixels = j.value("closeup_pixels", 0);
    f.closeupVoxelLevels = j.value("closeup_voxel_levels", -1.0), f.closeupVoxelOverPercent = j.value("closeup_voxel_over24_pct", -1.0);
    return f;
}

namespace {

std::unique_ptr<FrameBackend> makeDrawer(const std::string& backend, int width, int height) {
    std::string why;
    auto drawer = makeBackend(backend, width, height, why);
    if (!drawer) throw std::runtime_error(why);
    return drawer;
}

double millis(Clock::time_point since) { return 1000.0 * seconds(since); }

// A path's figures: navigating along it (resting at each stop until HD shows), then HD along it.
void measurePath(Figures& f, FrameBackend& drawer, Scene& scene, GlyphResources& res, const Options& o) {
    const CameraPath path = pathCameras(o.path, o.projection, scene);
    f.projection = path.cameras.front().projection;
    FrameList frame;
    auto draw = [&](const Camera& c, RenderMode mode) {
        const auto t0 = Clock::now();
        buildFrameList(frame, scene, c, res, o.width, o.height, {.mode = mode});
        drawer.draw(frame);
        return millis(t0);
    };
    draw(path.cameras.front(), RenderMode::Navigation);  // the axis stacks the first frames need (not timed)
    std::vector<double> nav, hd, settle;
    std::size_t mostSliced = 0;
    auto countLevels = [&] {
        if (frame.counts.stacks + frame.counts.volumes < mostSliced) return;
        mostSliced = frame.counts.stacks + frame.counts.volumes;
        f.impostors = frame.counts.impostors, f.stacks = frame.counts.stacks, f.volumes = frame.counts.volumes, f.culled = frame.counts.culled;
    };
    double navCpu = 0;  // processor time of the navigation frames (not the settles)
    for (std::size_t i = 0; i < path.cameras.size(); ++i) {
        const double c0 = processSeconds();
        nav.push_back(draw(path.cameras[i], RenderMode::Navigation));
        navCpu += processSeconds() - c0;
        if (std::find(path.stops.begin(), path.stops.end(), static_cast<int>(i)) != path.stops.end()) {
            settle.push_back(draw(path.cameras[i], RenderMode::HighDetail));
            countLevels();
            if (!o.stopPictures.empty()) writePng(framePath(o.stopPictures, static_cast<int>(settle.size() - 1), kPathStops), drawer.render(frame));
        }
    }
    const double hdCpu0 = processSeconds();
    for (const Camera& c : path.cameras) {
        hd.push_back(draw(c, RenderMode::HighDetail));
        countLevels();
    }
    const double frames = static_cast<double>(path.cameras.size());
    f.hdCpuMs = 1000.0 * (processSeconds() - hdCpu0) / frames, f.navCpuMs = 1000.0 * navCpu / frames;
    f.navMsP50 = percentile(nav, 0.5), f.navMsP95 = percentile(nav, 0.95), f.navMsMax = percentile(nav, 1.0);
    f.hdMsP50 = percentile(hd, 0.5), f.hdMsP95 = percentile(hd, 0.95), f.hdMsMax = percentile(hd, 1.0);
    f.settleMsMax = percentile(settle, 1.0);
    f.hdFps = 1000.0 / f.hdMsP50, f.hdOrbitFps = f.hdFps, f.navFps = 1000.0 / f.navMsP50;
    f.sharedStacks = res.sliceStackCount();
}

}  // namespace

Figures measure(const std::string& backend, std::size_t n, const Options& o) {
    if (!o.type) throw std::runtime_error("bench: no glyph type");
    const std::unique_ptr<FrameBackend> drawer = makeDrawer(backend, o.width, o.height);
    Figures f;
    f.n = n;
    f.backend = backend;
    f.renderer = drawer->title();
    f.path = o.path;
    f.projection = o.projection;
    const int W = o.width, H = o.height;
    if (o.path == Path::Closeup) {
        measureCloseup(f, *drawer, o);
        f.peakMib = peakRssMiB();
        return f;
    }
    auto t0 = Clock::now();
    Scene scene = makeProtocolScene(*o.type, n);
    if (!o.lod) scene.prefs.lod.impostorPixels = 0, scene.prefs.lod.nearSpacing = 0;
    scene.prefs.lod.nearFormula = o.nearFormula;
    f.glyphSize = scene.prefs.glyphSize;
    GlyphResources res(scene.prefs.resolution, scene.prefs.templateLevels);
    if (o.path != Path::Overview) {
        f.bytesPerGlyph = static_cast<double>(res.table(scene).bytesPerGlyph() + sizeof(GlyphInstance));
        measurePath(f, *drawer, scene, res, o);
        f.peakMib = peakRssMiB();
        return f;
    }
    FrameList frame;
    Camera cam;
    cam.projection = o.projection;
    auto hd = [&](const Camera& c) {
        buildFrameList(frame, scene, c, res, W, H, {.mode = RenderMode::HighDetail});
        drawer->draw(frame);
    };
    hd(cam);
    f.firstFrameS = seconds(t0);
    f.impostors = frame.counts.impostors;
    f.stacks = frame.counts.stacks;
    f.volumes = frame.counts.volumes;
    f.culled = frame.counts.culled;
    f.sharedStacks = res.sliceStackCount();
    f.bytesPerGlyph = static_cast<double>(res.table(scene).bytesPerGlyph() + sizeof(GlyphInstance));

    // Reslicing for a new view: the stacks dropped, the camera turned.
    Camera turned = cam;
    turned.azimuth += 3.0f;
    res.clearSlices();
    t0 = Clock::now();
    buildFrameList(frame, scene, turned, res, W, H, {.mode = RenderMode::HighDetail});
    f.resliceS = seconds(t0);
    drawer->draw(frame);

    // HD, still camera, everything resident.
    t0 = Clock::now();
    double c0 = processSeconds();
    for (int i = 0; i < o.frames; ++i) hd(turned);
    f.hdFps = o.frames / seconds(t0);
    f.hdCpuMs = 1000.0 * (processSeconds() - c0) / o.frames;

    // HD, orbiting.
    t0 = Clock::now();
    for (int i = 0; i < o.frames; ++i) {
        Camera c = turned;
        c.azimuth += 2.0f * static_cast<float>(i + 1);
        hd(c);
    }
    f.hdOrbitFps = o.frames / seconds(t0);

    // Navigation, orbiting (the first frame makes the axis stacks; not timed).
    auto nav = [&](const Camera& c) {
        buildFrameList(frame, scene, c, res, W, H, {.mode = RenderMode::Navigation});
        drawer->draw(frame);
    };
    nav(cam);
    double planes = 0;
    std::size_t sliced = 0;
    for (const FrameItem& it : frame.items)
        if (it.kind == DrawKind::Stack) planes += static_cast<double>(frame.stacks[it.resource]->polygons.size()), ++sliced;
    f.navPlanes = sliced ? planes / static_cast<double>(sliced) : 0.0;
    t0 = Clock::now();
    c0 = processSeconds();
    for (int i = 0; i < o.frames; ++i) {
        Camera c = cam;
        c.azimuth += 2.0f * static_cast<float>(i + 1);
        nav(c);
    }
    f.navFps = o.frames / seconds(t0);
    f.navCpuMs = 1000.0 * (processSeconds() - c0) / o.frames;

    if (o.unshared && n <= 1000) {
        // Every glyph sliced on its own, twice: the first also pays for fresh memory (about 0.8 MB of
        // texels per glyph), the second reslices into memory the process already has.
        Scene stacksOnly = scene;
        stacksOnly.prefs.lod.impostorPixels = 0, stacksOnly.prefs.lod.nearSpacing = 0;
        t0 = Clock::now();
        buildFrameList(frame, stacksOnly, cam, res, W, H, {.mode = RenderMode::HighDetail, .shareSlices = false});
        f.unsharedFirstS = seconds(t0);
        t0 = Clock::now();
        buildFrameList(frame, stacksOnly, turned, res, W, H, {.mode = RenderMode::HighDetail, .shareSlices = false});
        f.unsharedS = seconds(t0);
    }
    f.peakMib = peakRssMiB();
    return f;
}

}  // namespace vol::bench
