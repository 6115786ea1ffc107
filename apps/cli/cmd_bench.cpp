// `volumetrics bench`: the seed's performance protocol (appendix H.2, DESIGN 8) on the CPU path:
// reslice time with and without slice sharing, and CPU frame times in HD and navigation mode.
#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <thread>

#include "commands.h"
#include "vol/base/error.h"
#include "vol/base/bench_support.h"
#include "vol/scene/benchmark_scene.h"
#include "vol/data/normalize.h"
#include "vol/data/two_sphere.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/render_cpu/software_renderer.h"

namespace vol::cli {

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}


}  // namespace

void addBenchCommand(CLI::App& app) {
    struct Options {
        std::vector<std::size_t> counts{50, 250, 500, 1000};
        std::string glyph = "hourglass";
        int frames = 3;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("bench", "The seed's performance test (640x480, 128^3 volumes, 16 planes, 128x128 textures, 2sphere) on the CPU renderer");
    cmd->add_option("-n,--records", o->counts, "Glyph counts")->capture_default_str()->check(wholeNumber(kMaxTwoSphereRecords));
    cmd->add_option("--glyph", o->glyph, "Glyph type")->capture_default_str();
    cmd->add_option("--frames", o->frames, "Frames averaged per measurement")->capture_default_str()->check(CLI::Range(1, 100));
    cmd->callback([o] {
        const GlyphType* type = findGlyphType(o->glyph);
        if (!type) throw InputError(fmt::format("--glyph {}: unknown glyph type; glyph types: {}", o->glyph, glyphTypeNames()));
        fmt::print("Volumetrics bench: CPU software renderer; {} ({} hardware threads)\n", cpuName(), std::thread::hardware_concurrency());
        fmt::print("window 640x480, volumes 128^3, 16 planes, 128x128 slice textures, 2sphere data, {} glyph, default mapping (seed table H.1)\n\n", type->name());
        fmt::print("{:>6} | {:>10} {:>10} {:>9} | {:>11} {:>12} {:>11} {:>10} {:>9} {:>9} {:>8} {:>9}\n", "N", "seed HD", "seed nav",
                   "seed s", "reslice s", "unshared 1st", "unshared s", "ms/glyph", "HD fps", "nav fps", "stacks", "peak MiB");
        for (std::size_t n : o->counts) {
            Scene scene = makeSeedBenchmarkScene(*type, n);
            Camera cam;
            GlyphResources res(scene.prefs.resolution, scene.prefs.templateLevels);
            // Templates, shading volumes and the axis stacks of this image size's level of detail: built once, not timed.
            res.prepare(scene, cam, RenderMode::Navigation, true, {}, 480);
            auto t0 = std::chrono::steady_clock::now();
            res.prepare(scene, cam, RenderMode::HighDetail, true);
            const double shared = seconds(t0);
            const std::size_t stacks = res.sliceStackCount();
            res.clearSlices();
            // Every glyph sliced on its own, twice: the first run also pays for fresh memory (about
            // 0.8 MB of texels per glyph), the second reslices into memory the process already has.
            t0 = std::chrono::steady_clock::now();
            res.prepare(scene, cam, RenderMode::HighDetail, false);
            const double unsharedFirst = seconds(t0);
            Camera moved = cam;
            moved.azimuth += 3.0f;
            t0 = std::chrono::steady_clock::now();
            res.prepare(scene, moved, RenderMode::HighDetail, false);
            const double unshared = seconds(t0);
            res.clearSlices();
            double hd = 0, nav = 0;
            for (int f = 0; f < o->frames; ++f) {  // orbiting camera: each HD frame reslices (shared)
                Camera c = cam;
                c.azimuth += 7.0f * static_cast<float>(f + 1);
                t0 = std::chrono::steady_clock::now();
                renderCpu(scene, c, res, 640, 480, {.mode = RenderMode::HighDetail});
                hd += seconds(t0);
                res.clearSlices();
                t0 = std::chrono::steady_clock::now();
                renderCpu(scene, c, res, 640, 480, {.mode = RenderMode::Navigation});
                nav += seconds(t0);
            }
            const SeedPerformance* seed = seedPerformance(n);
            auto seedCol = [&](double SeedPerformance::*m) { return seed ? fmt::format("{:.2f}", seed->*m) : std::string("-"); };
            fmt::print("{:>6} | {:>10} {:>10} {:>9} | {:>11.4f} {:>12.4f} {:>11.4f} {:>10.3f} {:>9.2f} {:>9.2f} {:>8} {:>9.0f}\n", n,
                       seedCol(&SeedPerformance::hdFps), seedCol(&SeedPerformance::navFps), seedCol(&SeedPerformance::resliceS), shared,
                       unsharedFirst, unshared,
                       1000.0 * unshared / static_cast<double>(n), o->frames / hd, o->frames / nav, stacks, peakRssMiB());
            std::fflush(stdout);
        }
        fmt::print("\nreslice s: view-aligned slices shared per (template, pose, view); unshared s: every glyph sliced on its own\n"
                   "(the seed's method: 78 ms per glyph); 'unshared 1st' includes fresh memory, 'unshared s' is a reslice for a moved view. HD fps includes reslicing for the new view each frame.\n");
    });
}

}  // namespace vol::cli
