#include "protocol.h"

#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "vol/data/normalize.h"
#include "vol/data/two_sphere.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/scene/frame_list.h"
#ifdef VOL_HAVE_GL
#include <epoxy/gl.h>

#include "vol/render_gl/egl_context.h"
#include "vol/render_gl/gl_renderer.h"
#endif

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

std::string cpuName() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

float protocolGlyphSize(std::size_t n) {
    if (n <= 1000) return 0.04f;
    return 0.04f * static_cast<float>(std::cbrt(1000.0 / static_cast<double>(n)));
}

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

const char* backendName(Backend b) { return b == Backend::Cpu ? "cpu" : "gl"; }

std::string Figures::json() const {
    nlohmann::ordered_json j;
    j["n"] = n;
    j["backend"] = backendName(backend);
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
    return j.dump();
}

std::optional<Figures> Figures::fromJson(const std::string& line) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("n")) return std::nullopt;
    Figures f;
    f.n = j.value("n", std::size_t{0});
    f.backend = j.value("backend", std::string("cpu")) == "gl" ? Backend::Gl : Backend::Cpu;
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
    return f;
}

namespace {

// One backend's frame: the frame list drawn into its target and finished.
class Drawer {
public:
    virtual ~Drawer() = default;
    virtual void draw(const FrameList& frame) = 0;
    virtual std::string renderer() const = 0;
};

class CpuDrawer final : public Drawer {
public:
    CpuDrawer(int w, int h) : target_(w, h), image_(w, h) {}
    void draw(const FrameList& frame) override {
        target_.clear();
        vol::draw(frame, target_, image_);
    }
    std::string renderer() const override { return fmt::format("CPU renderer ({})", cpuName()); }

private:
    CpuTarget target_;
    RgbaImage image_;
};

#ifdef VOL_HAVE_GL
class GlDrawer final : public Drawer {
public:
    GlDrawer(int w, int h) {
        std::string why;
        context_ = gl::EglContext::create(&why);
        if (!context_) throw std::runtime_error("no OpenGL 4.3 context: " + why);
        renderer_ = std::make_unique<gl::Renderer>();
        target_ = std::make_unique<gl::RenderTarget>(w, h, gl::TargetFormat::Unorm8);
    }
    void draw(const FrameList& frame) override {
        renderer_->draw(frame, target_->viewport());
        glFinish();
    }
    std::string renderer() const override { return "OpenGL: " + context_->info().renderer; }

private:
    std::unique_ptr<gl::EglContext> context_;
    std::unique_ptr<gl::Renderer> renderer_;
    std::unique_ptr<gl::RenderTarget> target_;
};
#endif

}  // namespace

Figures measure(Backend backend, std::size_t n, const Options& o) {
    if (!o.type) throw std::runtime_error("bench: no glyph type");
    std::unique_ptr<Drawer> drawer;
    if (backend == Backend::Cpu) drawer = std::make_unique<CpuDrawer>(o.width, o.height);
#ifdef VOL_HAVE_GL
    else drawer = std::make_unique<GlDrawer>(o.width, o.height);
#else
    else throw std::runtime_error("this volumetrics was built without OpenGL");
#endif
    Figures f;
    f.n = n;
    f.backend = backend;
    f.renderer = drawer->renderer();
    const int W = o.width, H = o.height;
    auto t0 = Clock::now();
    Scene scene = makeProtocolScene(*o.type, n);
    if (!o.lod) scene.prefs.lod.impostorPixels = 0, scene.prefs.lod.nearSpacing = 0;
    f.glyphSize = scene.prefs.glyphSize;
    GlyphResources res(scene.prefs.resolution, scene.prefs.templateLevels);
    FrameList frame;
    const Camera cam;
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
