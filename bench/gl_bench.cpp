// vol_bench_gl: the seed's performance protocol (appendix H.2, DESIGN 8) on the OpenGL renderer:
// window 640x480, volumes 128^3, 16 planes per glyph, 128x128 slice textures, the 2sphere data, the
// hourglass with the default mapping (seed table H.1), N = 50, 250, 500, 1000 and 10,000.
// Measured per N (all in this run, on this machine):
//   reslice s    GlyphResources::prepare for a new view direction (CPU slicing, shared stacks)
//   HD fps       HD slices resident, drawing only (the seed's HD figure: it drew presliced glyphs and
//                resliced on request; the viewer too reslices when motion stops, then draws)
//   HD+slice     camera orbiting: every frame reslices, uploads the new stacks and draws
//   HD GPU fps   camera orbiting, hardware slicing: the template volumes sampled in the shader, no CPU slices
//   GPU/CPU      HD GPU fps over HD+slice fps (both orbiting)
//   nav fps      camera orbiting in navigation mode (the axis stacks stay resident), into an RGBA8
//                target (what a window holds)
//   nav32        the same into RGBA32F (the float target the tests compare)
//   planes       mean planes per glyph in navigation (the level of detail at this image size)
//   CPU nav fps  the CPU reference renderer in navigation mode, for the GL/CPU ratio (N <= 1000)
// Usage: vol_bench_gl [--frames F] [--counts 50,250,...] [--glyph NAME] [--size WxH]
#include <epoxy/gl.h>
#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "vol/base/bench_support.h"
#include "vol/scene/benchmark_scene.h"
#include "vol/data/normalize.h"
#include "vol/data/two_sphere.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/mapping/mapping.h"
#include "vol/render_cpu/software_renderer.h"
#include "vol/render_gl/egl_context.h"
#include "vol/render_gl/gl_renderer.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

}  // namespace

int main(int argc, char** argv) {
    using namespace vol;
    int frames = 5;
    int W = 640, H = 480;  // the seed's window
    std::vector<std::size_t> counts{50, 250, 500, 1000, 10000};
    std::string glyph = "hourglass";
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--frames")) frames = std::max(1, std::atoi(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--size")) std::sscanf(argv[i + 1], "%dx%d", &W, &H);
        else if (!std::strcmp(argv[i], "--glyph")) glyph = argv[i + 1];
        else if (!std::strcmp(argv[i], "--counts")) {
            counts.clear();
            for (const char* p = argv[i + 1]; *p;) {
                counts.push_back(std::strtoull(p, const_cast<char**>(&p), 10));
                if (*p == ',') ++p;
            }
        } else {
            fmt::print(stderr, "usage: vol_bench_gl [--frames F] [--counts 50,250,...] [--glyph NAME]\n");
            return 2;
        }
    }
    const GlyphType* type = findGlyphType(glyph);
    if (!type) {
        fmt::print(stderr, "vol_bench_gl: unknown glyph type {}; glyph types: {}\n", glyph, glyphTypeNames());
        return 2;
    }
    std::string why;
    auto context = gl::EglContext::create(&why);
    if (!context) {
        fmt::print(stderr, "vol_bench_gl: no OpenGL context: {}\n", why);
        return 1;
    }
    fmt::print("Volumetrics GL bench: GL_RENDERER {}; GL_VERSION {}; EGL platform {}\n", context->info().renderer,
               context->info().version, context->info().platform);
    fmt::print("CPU {} ({} hardware threads)\n", cpuName(), std::thread::hardware_concurrency());
    fmt::print("window {}x{}, volumes 128^3, 16 planes, 128x128 slice textures, 2sphere data, {} glyph, default mapping "
               "(seed table H.1), {} frames per figure\n\n", W, H, type->name(), frames);
    fmt::print("{:>6} | {:>7} {:>8} {:>7} | {:>9} {:>7} {:>8} {:>7} {:>7} {:>8} {:>7} {:>6} {:>8} {:>7} | {:>6} {:>8} {:>8}\n", "N",
               "seed HD", "seed nav", "seed s", "reslice s", "HD fps", "HD+slice", "HD GPU", "GPU/CPU", "nav fps", "nav32", "planes",
               "CPU nav", "GL/CPU", "stacks", "GPU MiB", "peak MiB");
    gl::Renderer renderer;
    std::string targets;
    gl::RenderTarget target(W, H, gl::TargetFormat::Float32), target8(W, H, gl::TargetFormat::Unorm8);
    for (std::size_t n : counts) {
        Scene scene = makeSeedBenchmarkScene(*type, n);
        Camera cam;
        GlyphResources res(scene.prefs.resolution, scene.prefs.templateLevels);
        // Templates, shading volumes and the axis stacks of this image size's level of detail: built once, not timed.
        res.prepare(scene, cam, RenderMode::Navigation, true, {}, H);

        // Reslice time for one new view.
        auto t0 = Clock::now();
        res.prepare(scene, cam, RenderMode::HighDetail);
        const double reslice = seconds(t0);
        const std::size_t stacks = res.sliceStackCount();

        // HD, still camera: draw only (the first draw uploads, not timed).
        renderer.draw(scene, cam, res, target, {.mode = RenderMode::HighDetail});
        glFinish();
        t0 = Clock::now();
        for (int f = 0; f < frames; ++f) renderer.draw(scene, cam, res, target, {.mode = RenderMode::HighDetail});
        glFinish();
        const double hdDraw = seconds(t0) / frames;
        const double gpuMiB = static_cast<double>(renderer.lastFrame().textureBytes) / (1024.0 * 1024.0);

        // HD, orbiting: every frame a new view, resliced, uploaded and drawn.
        t0 = Clock::now();
        for (int f = 0; f < frames; ++f) {
            Camera c = cam;
            c.azimuth += 7.0f * static_cast<float>(f + 1);
            res.clearSlices();
            renderer.draw(scene, c, res, target, {.mode = RenderMode::HighDetail});
        }
        glFinish();
        const double hdOrbit = seconds(t0) / frames;
        res.clearSlices();

        // HD, orbiting, hardware slicing (the first frame uploads the template volumes, not timed).
        renderer.draw(scene, cam, res, target, {.mode = RenderMode::HighDetail, .hardwareSlicing = true});
        glFinish();
        t0 = Clock::now();
        for (int f = 0; f < frames; ++f) {
            Camera c = cam;
            c.azimuth += 7.0f * static_cast<float>(f + 1);
            renderer.draw(scene, c, res, target, {.mode = RenderMode::HighDetail, .hardwareSlicing = true});
        }
        glFinish();
        const double hdGpu = seconds(t0) / frames;

        // Navigation, orbiting, RGBA32F and RGBA8.
        auto navFrames = [&](gl::RenderTarget& t) {
            renderer.draw(scene, cam, res, t, {.mode = RenderMode::Navigation});  // uploads the axis stacks
            glFinish();
            const auto s = Clock::now();
            for (int f = 0; f < frames; ++f) {
                Camera c = cam;
                c.azimuth += 7.0f * static_cast<float>(f + 1);
                renderer.draw(scene, c, res, t, {.mode = RenderMode::Navigation});
            }
            glFinish();
            return seconds(s) / frames;
        };
        const double nav32 = navFrames(target), nav = navFrames(target8);
        double planes = 0;
        for (const auto& d : res.prepare(scene, cam, RenderMode::Navigation, true, {}, H)) planes += static_cast<double>(d.stack->polygons.size());
        planes /= static_cast<double>(std::max<std::size_t>(1, n));

        double cpuNav = 0;
        if (n <= 1000) {
            const int cpuFrames = std::max(1, frames / 2);
            t0 = Clock::now();
            for (int f = 0; f < cpuFrames; ++f) {
                Camera c = cam;
                c.azimuth += 7.0f * static_cast<float>(f + 1);
                renderCpu(scene, c, res, W, H, {.mode = RenderMode::Navigation});
            }
            cpuNav = seconds(t0) / cpuFrames;
        }
        const SeedPerformance* seed = seedPerformance(n);
        auto seedCol = [&](double SeedPerformance::*m) { return seed ? fmt::format("{:.2f}", seed->*m) : std::string("-"); };
        fmt::print("{:>6} | {:>7} {:>8} {:>7} | {:>9.3f} {:>7.2f} {:>8.2f} {:>7.2f} {:>6.2f}x {:>8.2f} {:>7.2f} {:>6.1f} {:>8} {:>7} | {:>6} {:>8.1f} {:>8.0f}\n", n,
                   seedCol(&SeedPerformance::hdFps), seedCol(&SeedPerformance::navFps), seedCol(&SeedPerformance::resliceS), reslice, 1.0 / hdDraw,
                   1.0 / hdOrbit, 1.0 / hdGpu, hdOrbit / hdGpu, 1.0 / nav, 1.0 / nav32, planes,
                   cpuNav > 0 ? fmt::format("{:.2f}", 1.0 / cpuNav) : std::string("-"),
                   cpuNav > 0 ? fmt::format("{:.1f}x", cpuNav / nav) : std::string("-"), stacks, gpuMiB, peakRssMiB());
        if (n == 1000)
            targets = fmt::format("Targets on llvmpipe at N = 1000: navigation >= 60 fps: {:.1f} ({}); HD >= 20 fps: {:.1f} ({}); "
                                  "well under 1 GiB: peak {:.0f} MiB so far ({}).\n",
                                  1.0 / nav, 1.0 / nav >= 60 ? "met" : "not met", 1.0 / hdDraw, 1.0 / hdDraw >= 20 ? "met" : "not met",
                                  peakRssMiB(), peakRssMiB() < 1024 ? "met" : "not met");
        std::fflush(stdout);
    }
    fmt::print("\nHD fps: HD slices resident, drawing only (as the seed's HD figure); HD+slice: orbiting, each frame reslices (CPU),\n"
               "uploads and draws. HD GPU: orbiting with hardware slicing (template volumes sampled in the shader); GPU/CPU: its fps\n"
               "over HD+slice. nav fps: navigation, orbiting, into RGBA8; nav32: into RGBA32F; planes: mean navigation planes per\n"
               "glyph (level of detail). GL/CPU: navigation frame time of the CPU renderer over GL's. GPU MiB: slice textures held\n"
               "after the HD draw. Seed: 2 x P4 Xeon 2.4 GHz, GeForce 4, 2004.\n{}", targets);
    return 0;
}
