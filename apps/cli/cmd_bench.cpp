// `volumetrics bench`: the seed's performance protocol (appendix H.2, DESIGN 8) on the CPU and OpenGL
// backends, one code path and one definition of each figure (bench/protocol/protocol.h). Each
// measurement runs in a child process of its own, so that its peak memory is its own.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <map>
#include <memory>
#include <thread>

#include "commands.h"
#include "scene_options.h"
#include "distributed.h"
#include "protocol.h"
#include "vol/backend/backend.h"
#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/base/standard_streams.h"
#include "vol/data/two_sphere.h"
#ifdef VOL_HAVE_MPI
#include "vol/dist/icet_compositor.h"
#include "vol/dist/session.h"
#endif

namespace vol::cli {

namespace {

// Runs one measurement in a child process; its figures come back as a JSON line through a pipe.
std::optional<bench::Figures> measureInChild(const std::string& backend, std::size_t n, const bench::Options& options, std::string& error) {
    int fds[2];
    if (pipe(fds) != 0) {
        error = "pipe failed";
        return std::nullopt;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t pid = fork();
    if (pid < 0) {
        close(fds[0]), close(fds[1]);
        error = "fork failed";
        return std::nullopt;
    }
    if (pid == 0) {
        close(fds[0]);
        int code = 0;
        std::string out;
        try {
            out = bench::measure(backend, n, options).json() + "\n";
        } catch (const std::exception& e) {
            out = std::string("error: ") + e.what() + "\n";
            code = 1;
        }
        const char* p = out.data();
        std::size_t left = out.size();
        while (left > 0) {
            const ssize_t w = write(fds[1], p, left);
            if (w <= 0) break;
            p += w, left -= static_cast<std::size_t>(w);
        }
        close(fds[1]);
        _exit(code);
    }
    close(fds[1]);
    std::string text;
    char buffer[4096];
    for (;;) {
        const ssize_t r = read(fds[0], buffer, sizeof buffer);
        if (r > 0) text.append(buffer, static_cast<std::size_t>(r));
        else if (r == 0 || errno != EINTR) break;
    }
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFSIGNALED(status)) {
        error = fmt::format("the measurement died of signal {}", WTERMSIG(status));
        return std::nullopt;
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    if (text.rfind("error: ", 0) == 0) {
        error = text.substr(7);
        return std::nullopt;
    }
    auto f = bench::Figures::fromJson(text);
    if (!f) error = "no figures came back";
    return f;
}

#ifdef VOL_HAVE_MPI
// `mpirun -np K volumetrics bench`: sort-last frames across the ranks (DESIGN 12), in this process
// (MPI ranks do not fork): HD with a still camera after a first frame that slices, then navigation
// orbiting 2 degrees a frame. Frame time is rank 0's, from a barrier to the composited 8-bit image.
void benchSortLast(dist::Session& session, const std::vector<std::size_t>& counts, const GlyphType& type, int frames, int width, int height, bool json,
                   bool rgba8) {
    if (session.root() && !json)
        fmt::print("Volumetrics bench, sort-last: {} ranks, IceT {} ({} RGBA, ordered blend), {}x{}, {} glyph, CPU renderer, {} ({} hardware "
                   "threads on rank 0's machine)\n{:>8} | {:>8} {:>8} {:>8} {:>8} | {:>8} {:>8} {:>8} | {:>9} {:>9}\n",
                   session.size(), dist::IceTCompositor::version(), rgba8 ? "8-bit" : "float", width, height, type.name(), bench::cpuName(), std::thread::hardware_concurrency(),
                   "N", "HD 1st s", "HD s", "draw s", "IceT s", "nav s", "draw s", "IceT s", "max MiB", "straddle");
    std::string why;
    const std::unique_ptr<FrameBackend> cpu = makeBackend(kReferenceBackend, width, height, why);
    SortLastRenderer renderer(session, *cpu, rgba8);
    for (std::size_t n : counts) {
        const Scene scene = bench::makeProtocolScene(type, n);
        GlyphResources resources(scene.prefs.resolution, scene.prefs.templateLevels);
        struct Mean {
            double frame = 0, draw = 0, composite = 0, split = 0, overlay = 0;
        };
        auto run = [&](RenderMode mode, int count, float turn) {
            Mean m;
            Camera cam;
            for (int f = 0; f < count; ++f) {
                session.barrier();
                renderer.render(scene, cam, resources, width, height, {.mode = mode});
                m.frame += renderer.last().frameS / count;
                m.draw += session.max(renderer.last().drawS) / count;
                m.composite += renderer.last().compositeS / count;
                m.split += renderer.last().splitS / count;
                m.overlay += renderer.last().overlayS / count;
                cam.azimuth += turn;
            }
            return m;
        };
        const Mean first = run(RenderMode::HighDetail, 1, 0.0f);
        const Mean hd = run(RenderMode::HighDetail, frames, 0.0f);
        const Mean nav = run(RenderMode::Navigation, frames, 2.0f);
        const std::vector<double> peaks = session.gather(bench::peakRssMiB());
        if (!session.root()) continue;
        double peakMax = 0;
        for (double p : peaks) peakMax = std::max(peakMax, p);
        const double straddling = static_cast<double>(renderer.last().straddling);
        if (json) {
            std::string list;
            for (double p : peaks) list += fmt::format("{}{:.1f}", list.empty() ? "" : ", ", p);
            fmt::print("{{\"bench\": \"sort-last\", \"np\": {}, \"n\": {}, \"width\": {}, \"height\": {}, \"glyph\": \"{}\", \"hd_first_s\": {:.4f}, "
                       "\"hd_frame_s\": {:.4f}, \"hd_draw_s\": {:.4f}, \"hd_composite_s\": {:.4f}, \"nav_frame_s\": {:.4f}, \"nav_draw_s\": {:.4f}, "
                       "\"nav_composite_s\": {:.4f}, \"hd_split_s\": {:.4f}, \"hd_overlay_s\": {:.4f}, \"peak_mib\": [{}], \"straddling\": {:.0f}, \"icet\": \"{}\", "
                       "\"composite\": \"{}\"}}\n",
                       session.size(), n, width, height, type.name(), first.frame, hd.frame, hd.draw, hd.composite, nav.frame, nav.draw, nav.composite,
                       hd.split, hd.overlay, list, straddling, dist::IceTCompositor::version(), rgba8 ? "rgba8" : "float");
        } else {
            fmt::print("{:>8} | {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} | {:>8.3f} {:>8.3f} {:>8.3f} | {:>9.0f} {:>9.0f}\n", n, first.frame, hd.frame,
                       hd.draw, hd.composite, nav.frame, nav.draw, nav.composite, peakMax, straddling);
        }
        std::fflush(stdout);
    }
    if (session.root() && !json)
        fmt::print("\nHD 1st s: the first frame (slicing included); HD s, nav s: mean frame (rank 0, barrier to image); draw s: the slowest rank's\n"
                   "part; IceT s: compositing on rank 0; max MiB: the largest peak memory of a rank; straddle: glyphs drawn by two parts or more.\n");
}
#endif

std::string fps(double v) { return v >= 100 ? fmt::format("{:.0f}", v) : v >= 10 ? fmt::format("{:.1f}", v) : fmt::format("{:.2f}", v); }

struct BenchOptions {
    std::vector<std::size_t> counts{50, 250, 500, 1000, 10000, 100000, 1000000};
    std::string backend = "all";
    std::string glyph = "hourglass";
    int frames = 5;
    int width = 640, height = 480;
    bool json = false, unshared = false, noLod = false, nearFormula = false;
    std::string composite = "float";
    std::string path = "overview", projection = "orthographic", stopPictures;
};

// What the table's figures are of: the machine, the protocol's settings, the path.
void printIntro(const BenchOptions& o, const bench::Options& opts) {
    fmt::print("Volumetrics bench: {} ({} hardware threads)\n", bench::cpuName(), std::thread::hardware_concurrency());
    fmt::print("window {}x{}, volumes 128^3, 16 planes, 128x128 slice textures, 2sphere data, {} glyph, default mapping "
               "(seed table H.1), {} frames per figure, levels of detail {}\n",
               o.width, o.height, opts.type->name(), o.frames, o.noLod ? "off" : "on");
    if (opts.path == bench::Path::Closeup)
        fmt::print("path closeup, {}: one glyph, default preferences (64^3 volumes), {}x{}\n", bench::projectionName(opts.projection), o.width, o.height);
    else if (opts.path != bench::Path::Overview)
        fmt::print("path {}, {}: {} frames navigating, then in HD; {} stops where HD settles\n", o.path,
                   bench::projectionName(opts.projection), bench::kPathFrames, bench::kPathStops);
}

// One row of the table (and its header before the first): path figures, or the overview protocol's.
void printFigures(const bench::Figures& fig, std::size_t n, bench::Path path, bool& header) {
    const bench::Figures* f = &fig;
    if (path == bench::Path::Closeup) {
        if (!header) {
            header = true;
            fmt::print("\n{}\n", f->renderer);
            fmt::print("{:>8} | {:>8} {:>8} | {:>8} {:>8} | {:>8} {:>8} {:>8} | {:>7} | {:>8}\n", "glyph px", "levels", "> 24 (%)", "voxels",
                       "> 24 (%)", "HD p50", "HD p95", "HD max", "volumes", "peak MiB");
        }
        fmt::print("{:>8} | {:>8.2f} {:>8.2f} | {:>8.2f} {:>8.2f} | {:>8.1f} {:>8.1f} {:>8.1f} | {:>7} | {:>8.0f}\n", f->closeupPixels, f->closeupLevels,
                   f->closeupOverPercent, f->closeupVoxelLevels, f->closeupVoxelOverPercent, f->hdMsP50, f->hdMsP95, f->hdMsMax, f->volumes, f->peakMib);
        return;
    }
    if (path != bench::Path::Overview) {
        if (!header) {
            header = true;
            fmt::print("\n{}\n", f->renderer);
            fmt::print("{:>8} | {:>8} {:>8} {:>8} | {:>8} {:>8} {:>8} | {:>9} | {:>8} {:>8} | {:>9} {:>7} {:>7} {:>7} | {:>8}\n", "N", "nav p50",
                       "nav p95", "nav max", "HD p50", "HD p95", "HD max", "settle", "HD cpu", "nav cpu", "impostors", "stacks", "volumes",
                       "culled", "peak MiB");
        }
        fmt::print("{:>8} | {:>8.1f} {:>8.1f} {:>8.1f} | {:>8.1f} {:>8.1f} {:>8.1f} | {:>9.1f} | {:>8.1f} {:>8.1f} | {:>9} {:>7} {:>7} {:>7} | {:>8.0f}\n",
                   n, f->navMsP50, f->navMsP95, f->navMsMax, f->hdMsP50, f->hdMsP95, f->hdMsMax, f->settleMsMax, f->hdCpuMs, f->navCpuMs,
                   f->impostors, f->stacks, f->volumes, f->culled, f->peakMib);
        return;
    }
    if (!header) {
        header = true;
        fmt::print("\n{}\n", f->renderer);
        fmt::print("{:>8} | {:>7} {:>8} {:>7} | {:>7} {:>8} {:>8} {:>8} {:>9} {:>8} | {:>8} {:>8} | {:>9} {:>7} {:>7} {:>8} | {:>8} {:>7}\n", "N",
                   "seed HD", "seed nav", "seed s", "size", "HD fps", "HD orbit", "nav fps", "reslice s", "first s", "HD cpu", "nav cpu",
                   "impostors", "stacks", "volumes", "nav pl.", "peak MiB", "B/glyph");
    }
    const bench::SeedPerformance* seed = bench::seedPerformance(n);
    auto seedCol = [&](double bench::SeedPerformance::*m) { return seed ? fmt::format("{:.2f}", seed->*m) : std::string("-"); };
    fmt::print("{:>8} | {:>7} {:>8} {:>7} | {:>7.4f} {:>8} {:>8} {:>8} {:>9.4f} {:>8.2f} | {:>8.1f} {:>8.1f} | {:>9} {:>7} {:>7} {:>8.1f} | {:>8.0f} {:>7.0f}\n", n,
               seedCol(&bench::SeedPerformance::hdFps), seedCol(&bench::SeedPerformance::navFps),
               seedCol(&bench::SeedPerformance::resliceS), f->glyphSize, fps(f->hdFps), fps(f->hdOrbitFps), fps(f->navFps),
               f->resliceS, f->firstFrameS, f->hdCpuMs, f->navCpuMs, f->impostors, f->stacks, f->volumes, f->navPlanes, f->peakMib, f->bytesPerGlyph);
    if (f->unsharedS >= 0)
        fmt::print("{:>8}   every glyph sliced on its own (the seed's method): {:.3f} s the first time, {:.3f} s again "
                   "({:.2f} ms a glyph)\n", "", f->unsharedFirstS, f->unsharedS, 1000.0 * f->unsharedS / static_cast<double>(n));
}

// The overview protocol's ratios measured in this run (between the backends, against VTK's reference), and what the columns mean.
void printRatios(const std::vector<std::size_t>& counts, const std::map<std::pair<std::size_t, std::size_t>, bench::Figures>& results) {
    // Ratios measured in this run.
    fmt::print("\n");
    for (std::size_t n : counts) {
        // the first backend measured against each other one
        const bench::Figures* first = nullptr;
        for (const auto& [key, f] : results) {
            if (key.first != n) continue;
            if (!first) first = &f;
            else
                fmt::print("N = {}: {} / {} frame rate, HD {:.2f}x, navigation {:.2f}x\n", n, first->backend, f.backend, first->hdFps / f.hdFps,
                           first->navFps / f.navFps);
        }
        for (const bench::VtkReference& v : bench::kVtkReference)
            if (v.n == n)
                for (const auto& [key, f] : results)
                    if (key.first == n)
                        fmt::print("N = {}: {} HD {:.1f}x VTK 9.1's ray-cast mapper ({} fps for {} small volumes, measured once on a "
                                   "2-core machine)\n", n, f.backend, f.hdFps / v.fps, v.fps, v.n);
    }
    fmt::print("\nHD fps: still camera, everything resident (the seed's HD figure); HD orbit: 2 degrees a frame, each frame reslices;\n"
               "nav fps: navigation, orbiting; reslice s: what a new view needs; first s: from nothing to the first image;\n"
               "HD cpu, nav cpu: processor ms (all threads) per frame, steadier than frame rates on a shared machine;\n"
               "impostors/stacks/volumes: glyphs at each level of detail in HD; nav pl.: mean planes of the navigation stacks;\n"
               "B/glyph: the glyph instance and its drawing table. Seed: 2 x P4 Xeon 2.4 GHz, GeForce 4, 2004.\n");
}

}  // namespace

void addBenchCommand(CLI::App& app) {
    auto o = std::make_shared<BenchOptions>();
    CLI::App* cmd = app.add_subcommand("bench", "The seed's performance test (appendix H.2: 640x480, 128^3 volumes, 16 planes, 128x128 "
                                                "slice textures, 2sphere) on the CPU and OpenGL backends");
    cmd->add_option("-n,--records", o->counts, "Glyph counts (above 1000 the glyph size shrinks as 0.04 (1000/N)^(1/3))")->capture_default_str()
        ->check(wholeNumber(kMaxTwoSphereRecords));
    std::vector<std::string> names{"all"};
    for (const BackendEntry& e : backends()) names.push_back(e.name);
    cmd->add_option("--backend", o->backend, backendNames() + " or all")->capture_default_str()->check(oneOf(names));
    cmd->add_option("--glyph", o->glyph, "Glyph type")->capture_default_str();
    cmd->add_option("--frames", o->frames, "Frames averaged per figure")->capture_default_str()->check(numberIn({1, 1000, true}));
    cmd->add_option("--width", o->width, "Image width")->capture_default_str()->check(numberIn({16, 8192, true}));
    cmd->add_option("--height", o->height, "Image height")->capture_default_str()->check(numberIn({16, 8192, true}));
    cmd->add_flag("--json", o->json, "Print one JSON object per (N, backend) instead of the table");
    cmd->add_flag("--unshared", o->unshared, "Also time slicing every glyph on its own (the seed's method; N <= 1000)");
    cmd->add_flag("--no-lod", o->noLod, "Every glyph from its slice stack: no impostors, no added planes");
    cmd->add_flag("--near-formula", o->nearFormula, "Near glyphs from their type's formula instead of their template's voxels");
    cmd->add_option("--path", o->path, "overview (the seed's protocol), orbit (2 degrees a frame) or fly (perspective, into the densest "
                                       "region and through it); orbit and fly time every frame (DESIGN 8); closeup: one glyph filling 300 px of "
                                       "500x500 against a reference sampled finely from its formula, and its frames turning")
        ->capture_default_str()->check(oneOf({"overview", "orbit", "fly", "closeup"}));
    CLI::Option* projection = cmd->add_option("--projection", o->projection, "orthographic or perspective (overview and orbit; fly is perspective)")
                                  ->capture_default_str()->check(oneOf({"orthographic", "perspective"}));
    CLI::Option* stops = cmd->add_option("--stop-pictures", o->stopPictures, "orbit, fly: write the HD picture at each stop to NAME_000.png ... "
                                                                         "NAME_004.png (one N and one backend); closeup: NAME_000.png the first view, NAME_001.png and NAME_002.png its references");
    CLI::Option* composite = addCompositeOption(*cmd, o->composite);
    CLI::Option* width = cmd->get_option("--width");
    CLI::Option* height = cmd->get_option("--height");
    CLI::Option* records = cmd->get_option("--records");
    cmd->callback([o, composite, projection, stops, width, height, records] {
        requireMpiFor(composite);
        const bench::Path path = *bench::pathNamed(o->path);
        const Projection proj = o->projection == "perspective" ? Projection::Perspective : Projection::Orthographic;
        if (path == bench::Path::Closeup) {  // one glyph, 500x500 unless asked otherwise
            if (records->count() > 0) throw InputError("-n: the closeup path draws one glyph; leave -n out");
            if (o->unshared || o->noLod) throw InputError("--unshared, --no-lod: the closeup path draws one glyph at its level of detail; leave them out");
            o->counts = {1};
            if (width->count() == 0) o->width = 500;
            if (height->count() == 0) o->height = 500;
        }
        if (path == bench::Path::Fly && projection->count() > 0 && proj != Projection::Perspective)
            throw InputError("--projection orthographic: the fly path is perspective (it goes inside the data); leave --projection out");
        if (stops->count() > 0) {
            if (path == bench::Path::Overview)
                throw InputError(fmt::format("--stop-pictures: the {} path has no stops; add --path orbit or --path fly", o->path));
            if (o->counts.size() != 1 || o->backend == "all")
                throw InputError("--stop-pictures: one glyph count (-n N) and one backend (--backend " + backendNames() + "), so that the pictures are of one measurement");
            const int pictures = path == bench::Path::Closeup ? 3 : bench::kPathStops;
            for (int k = 0; k < pictures; ++k) checkOutputPath(framePath(o->stopPictures, k, pictures), "--stop-pictures");
        }
        for (std::size_t n : o->counts)
            if (n == 0) throw InputError("-n 0: expected a glyph count of at least 1");
        const GlyphType* type = findGlyphType(o->glyph);
        if (!type) throw InputError(fmt::format("--glyph {}: unknown glyph type; glyph types: {}", o->glyph, glyphTypeNames()));
#ifdef VOL_HAVE_MPI
        if (dist::Session* session = mpiSession()) {
            if (o->backend != "all" && o->backend != kReferenceBackend)
                throw InputError(fmt::format("--backend {}: under mpirun the bench draws sort-last with the CPU renderer; leave --backend out", o->backend));
            if (o->unshared || o->noLod) throw InputError("--unshared, --no-lod: single-process measurements; run the bench without mpirun for them");
            if (path != bench::Path::Overview || proj != Projection::Orthographic)
                throw InputError("--path, --projection: single-process measurements; run the bench without mpirun for them");
            return benchSortLast(*session, o->counts, *type, o->frames, o->width, o->height, o->json, o->composite == "rgba8");
        }
#endif
        std::vector<std::string> chosen;  // in the registry's order
        for (const BackendEntry& e : backends())
            if (o->backend == "all" || o->backend == e.name) chosen.push_back(e.name);
        requirePictureMemory(static_cast<double>(o->width) * o->height * pictureBytesPerPixel(kAutoBackend),
                             fmt::format("a picture of {}x{} pixels", o->width, o->height));
        const bench::Options opts{.type = type, .width = o->width, .height = o->height, .frames = o->frames, .unshared = o->unshared, .lod = !o->noLod,
                                  .nearFormula = o->nearFormula,
                                  .path = path, .projection = path == bench::Path::Fly ? Projection::Perspective : proj,
                                  .stopPictures = o->stopPictures};
        if (!o->json) printIntro(*o, opts);
        std::map<std::pair<std::size_t, std::size_t>, bench::Figures> results;
        std::size_t failed = 0;
        for (std::size_t bi = 0; bi < chosen.size(); ++bi) {
            const std::string& b = chosen[bi];
            bool header = false;
            for (std::size_t n : o->counts) {
                std::string error;
                const auto f = measureInChild(b, n, opts, error);
                if (!f) {
                    note("bench: {} N = {}: {}\n", b, n, error);
                    ++failed;
                    continue;
                }
                results[{n, bi}] = *f;
                if (o->json) {
                    fmt::print("{}\n", f->json());
                    std::fflush(stdout);
                    continue;
                }
                printFigures(*f, n, path, header);
                std::fflush(stdout);
            }
        }
        // The figures that came are printed; the status says that some did not.
        if (failed > 0)
            throw std::runtime_error(fmt::format("{} of {} measurements failed (said above)", failed, chosen.size() * o->counts.size()));
        if (o->json) return;
        if (path == bench::Path::Closeup) {
            fmt::print("\nglyph px: the larger side of the glyph's lit box; levels: mean largest channel difference over lit pixels against\n"
                       "the glyph sampled from its formula by planes 0.25 px apart (three views 20 degrees apart); voxels: against the\n"
                       "template voxelized at 512^3 and sliced 0.5 px apart; > 24: lit pixels more than 24 levels off; HD: ms per frame\n"
                       "(build and draw), the camera turning 2 degrees a frame.\n");
            return;
        }
        if (path != bench::Path::Overview) {
            fmt::print("\nmilliseconds per frame (build and draw) along the path: p50, p95, max; settle: the longest first HD frame at a\n"
                       "stop; HD cpu, nav cpu: processor time (all threads) per frame along the path, ms; impostors/stacks/volumes/culled: the\n"
                       "HD frame with the most sliced glyphs.\n");
            return;
        }
        printRatios(o->counts, results);
    });
}

}  // namespace vol::cli
