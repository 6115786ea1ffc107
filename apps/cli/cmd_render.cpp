// `volumetrics render` and `volumetrics pick`: the headless scene, to PNG or to a picked record.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <span>
#include <mutex>
#include <memory>
#include <nlohmann/json.hpp>

#include "describe.h"
#include "distributed.h"
#include "protocol.h"
#include "render_options.h"
#include "vol/base/atomic_file.h"
#include "vol/audio/openal_output.h"
#include "vol/audio/wav.h"
#include "vol/base/error.h"
#include "vol/base/standard_streams.h"
#include "vol/base/output_path.h"
#include "vol/base/progress.h"
#include "vol/base/text.h"
#include "vol/backend/backend.h"
#include "vol/export/picture_output.h"
#include "vol/io/png.h"
#include "vol/scene/camera/stereo.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/render_cpu/software_renderer.h"
#include "vol/scene/cluster/clusters.h"
#include "vol/scene/motion.h"
#include "vol/scene/picking.h"
#ifdef VOL_HAVE_MPI
#include "vol/dist/icet_compositor.h"
#include "vol/dist/session.h"
#endif

namespace vol::cli {

namespace {

// --animate: the camera stays where the whole animation is framed, and the frames are its steps.
int animationFrames(BuiltScene& b, int stepFrames) {
    b.userCamera = b.camera;
    b.framed = false;
    const double frames = static_cast<double>(b.animation->steps()) * stepFrames;
    if (frames > 1e6) throw InputError(fmt::format("--animate {}: {} steps of {} frames, more than a million frames; give --animate-bins N",
                                                   shownText(b.animation->columnName()), b.animation->steps(), stepFrames));
    return static_cast<int>(frames);
}

}  // namespace

#ifdef VOL_HAVE_MPI
namespace {

// `mpirun -np K volumetrics render`: sort-last across the ranks, rank 0 writes (DESIGN 12).
void renderSortLast(dist::Session& session, const SceneOptions& options, const std::string& out, int orbit, const StereoSettings& pair,
                    const std::string& stereoName, const std::string& backend, bool gpuSlicing, const std::string& describe, bool rgba8) {
    if (backend != kAutoBackend && !findBackend(backend)) {
        std::string why;
        makeBackend(backend, options.width, options.height, why);
        throw InputError(fmt::format("--backend {}: {}", backend, why));
    }
    if (!describe.empty())
        throw InputError("--describe: under mpirun the glyphs are split among the ranks and no rank holds the whole frame; run without mpirun to describe it");
    std::optional<BuiltScene> built;
    together([&] {  // an input error on any rank stops them all
        built.emplace(buildScene(options));
        refuseUnmappedScales(*built, options);
        // each rank's float part and picture, and on rank 0 the composite's pictures
        const double pixels = static_cast<double>(options.width) * options.height;
        requirePictureMemory(pixels * (pictureBytesPerPixel(kReferenceBackend) - 4.0) + heldPictureBytes(pixels, pair.mode),
                             fmt::format("a picture of {}x{} pixels", options.width, options.height));
        if (session.root())
            for (int f = 0; f < orbit; ++f) checkOutputPath(framePath(out, f, orbit), "-o");
    });
    BuiltScene& b = *built;
    if (session.root()) reportRecords(b, "render");
    GlyphResources resources(b.scene.prefs.resolution, b.scene.prefs.templateLevels);
    // Each rank its own backend (on a cluster, its node's GPU); all ranks use the one asked for or the
    // CPU renderer: auto takes another where every rank starts it (OpenGL, with its own context).
    std::unique_ptr<FrameBackend> drawer;
    if (backend != kReferenceBackend) {
        std::string why;
        drawer = backend == kAutoBackend ? makeAutoBackend(options.width, options.height, gpuSlicing, why)
                                         : makeBackend(backend, options.width, options.height, why);
        if (drawer && drawer->name() == kReferenceBackend) drawer.reset();  // auto chose the CPU renderer
        const bool everywhere = session.allOk(drawer != nullptr), nowhere = session.allOk(drawer == nullptr);
        if (!everywhere && backend != kAutoBackend)
            together([&] {
                if (!drawer) throw std::runtime_error(fmt::format("--backend {}: {}", backend, why));
            });
        if (!everywhere) {
            if (session.root() && !nowhere) note("render: {} did not start on every rank; the ranks draw with the CPU renderer\n", drawer ? drawer->tag() : "a backend");
            drawer.reset();
        }
    }
    if (!drawer) {
        std::string why;
        drawer = makeBackend(kReferenceBackend, options.width, options.height, why);
    }
    const std::string drawnBy = drawer->tag();
    SortLastRenderer renderer(session, *drawer, rgba8);
    const bool gl = drawer->slicesVolumes();  // --gpu-slicing asks for it, as in one process
    const bool stereo = pair.mode != StereoMode::Off;
    for (int f = 0; f < orbit; ++f) {
        const Camera cam = b.cameraAt(360.0f * static_cast<float>(f) / static_cast<float>(orbit), options.width, options.height);
        openClusters(b.scene, cam, options.width, options.height);
        double drawMax = 0, composite = 0, frame = 0;
        auto view = [&](const Camera& c) {
            RgbaImage img = renderer.render(b.scene, c, resources, options.width, options.height, {.mode = b.mode, .volumeSlicing = gpuSlicing && gl});
            drawMax += session.max(renderer.last().drawS);
            composite += renderer.last().compositeS;
            frame += renderer.last().frameS;
            return img;
        };
        RgbaImage img;
        if (stereo) {
            RgbaImage left = view(stereoEye(cam, -1, pair)), right = view(stereoEye(cam, +1, pair));
            if (session.root()) img = composeStereo(left, right, pair.mode);
        } else {
            img = view(cam);
        }
        const double peak = session.max(bench::peakRssMiB());
        if (!session.root()) continue;
        const std::string path = framePath(out, f, orbit).string();
        writePng(path, img);
        note("wrote {} ({} {} glyphs, {}x{}, {}, {}, sort-last on {} ranks: frame {:.3f} s, slowest part {:.3f} s, IceT {} {} composite "
                           "{:.3f} s, peak memory {:.0f} MiB per rank at most, {} glyphs in two parts or more{})\n",
                   shownText(path, 256), b.scene.glyphs.size(), b.scene.type->name(), img.width, img.height, b.mode == RenderMode::Navigation ? "navigation" : "HD",
                   drawnBy, session.size(), frame, drawMax, dist::IceTCompositor::version(), rgba8 ? "rgba8" : "float", composite, peak,
                   renderer.last().straddling,
                   stereo ? fmt::format(", stereo {}", stereoName) : std::string());
    }
}

}  // namespace
#endif

void addRenderCommand(CLI::App& app) {
    struct Options {
        RenderOptions render;
        std::string composite = "float";
        int stepFrames = 1;  // --step-frames: film frames each animation step is held
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("render", "Render the scene headless to a picture (PNG, SVG, PDF) or a film (MP4), on the CPU or with OpenGL");
    addRenderOptions(*cmd, o->render);
    CLI::Option* composite = addCompositeOption(*cmd, o->composite);
    addAnimationOptions(*cmd, o->render.scene.animation);
    cmd->add_option("--step-frames", o->stepFrames, "N (with --animate): frames each step is shown (a film's steps at --fps / N a second)")
        ->group("Time in motion")->capture_default_str()->check(numberIn({1, 1000, true}));
    cmd->callback([o, composite, cmd] {
        requireMpiFor(composite);
        RenderOptions& r = o->render;
        checkAnimationFlags(r.scene.animation, *cmd);
        const bool animated = !r.scene.animation.column.empty();
        if (!animated && flagGiven(*cmd, "--step-frames")) throw InputError("--step-frames: the frames of an animation step; give --animate COLUMN too");
        if (animated && flagGiven(*cmd, "--orbit"))
            throw InputError("--orbit: --animate gives the frames (one per step); leave one of them out");
        if (animated && mpiSize() > 1) throw InputError("--animate: draws its steps in one process; run it without mpirun");
        const StereoSettings pair = checkRenderFlags(*cmd, r);
        const bool stereo = pair.mode != StereoMode::Off;
        const std::optional<PictureFormat> named = formatNamed(r.out);
        if (!r.exportPath.empty() && mpiSize() > 1) throw InputError("--export-records: writes the records in one process; run it without mpirun");
        if (mpiSize() > 1 && named != PictureFormat::Png)
            throw InputError(fmt::format("-o {}: under mpirun, render writes PNG pictures; run it without mpirun for {}", shownText(r.out, 256),
                                         named ? formatName(*named) : "others"));
#ifdef VOL_HAVE_MPI
        if (dist::Session* session = mpiSession())
            return renderSortLast(*session, r.scene, r.out, r.orbit, pair, r.stereo.mode, r.backend, r.gpuSlicing, r.describe, o->composite == "rgba8");
#endif
        BuiltScene b = buildScene(r.scene);  // every input is checked before EGL starts
        refuseUnmappedScales(b, r.scene);
        const int frames = animated ? animationFrames(b, o->stepFrames) : r.orbit;
        // Every output is checked once the inputs are open: none may replace an input or a non-file.
        const bool film = named && isFilm(*named);
        for (int f = 0; f < (film ? 1 : frames); ++f)
            checkOutputPath(film ? std::filesystem::path(r.out) : framePath(r.out, f, frames, named ? formatExtension(*named) : ".png"), "-o");
        const PictureFormat format = pictureFormatOf(r.out, "-o");
        PictureOutput output(r.out, format, frames, r.fps);
        for (int f = 0; f < frames && !r.describe.empty(); ++f) checkOutputPath(framePath(r.describe, f, frames, ".json"), "--describe");
        if (!r.exportPath.empty()) checkExportRecordsPath(r.exportPath);
        reportRecords(b, "render");
        exportRecords(b, r.exportPath, "render");
        requireRenderMemory(r, pair);  // each view's target and picture, and a pair's composed picture, before any is made
        GlyphResources resources(b.scene.prefs.resolution, b.scene.prefs.templateLevels);
        std::unique_ptr<FrameBackend> drawer = makeRenderBackend(r);
        FrameList frame;
        std::optional<VectorOverlay> overlay;  // SVG, PDF: the frame's overlay, drawn as vectors over its glyph layer
        const bool moving = movesOnItsOwn(b.mapping) && frames > 1;
        std::vector<GlyphInstance> still;  // the glyphs where they rest, when they move on their own
        for (int f = 0; f < frames; ++f) {
            if (animated && f % o->stepFrames == 0) {
                showAnimationStep(b, r.scene, static_cast<std::size_t>(f / o->stepFrames));
                still.clear();
            }
            if (moving) {
                if (still.empty()) still = b.scene.glyphs;
                moveGlyphs(still, b.scene.glyphs, b.scene.prefs, static_cast<double>(f) / r.fps);
            }
            const RgbaImage img = renderFrame(b, r, pair, *drawer, resources, animated ? 0 : f, frame, output.vector() ? &overlay : nullptr);
            const std::string path = output.pathOf(f).string();
            {
                PhaseProgress writing(isFilm(format) ? fmt::format("encoding frame {} of {} into {}", f + 1, frames, path) : fmt::format("writing {}", path));
                if (overlay) output.addVector(f, img, *overlay);
                else output.add(f, img);
            }
            if (!r.describe.empty()) {
                const std::string json = framePath(r.describe, f, frames, ".json").string();
                const std::string text = describeFrame(frame, b, path).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
                writeBytesAtomically(json, std::span<const char>(text.data(), text.size()));
            }
            if (isFilm(format) && f + 1 < frames) continue;
            if (isFilm(format)) output.finish();
            note("wrote {} ({}{} {} glyphs, {}x{}, {}, {}{}{})\n", shownText(path, 256), isFilm(format) ? output.filmDetails() + "; " : "",
                 b.scene.glyphs.size(), b.scene.type->name(), img.width, img.height, b.mode == RenderMode::Navigation ? "navigation" : "HD",
                 drawer->tag(), stereo ? fmt::format(", stereo {}", r.stereo.mode) : std::string(),
                 animated ? fmt::format(", {} steps of {}{}", b.animation->steps(), shownText(b.animation->columnName()),
                                        isFilm(format) ? "" : fmt::format(": this one {}", b.animation->valueText(*b.step)))
                          : std::string());
        }
    });
}

}  // namespace vol::cli
