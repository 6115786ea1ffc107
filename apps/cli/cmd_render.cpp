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
#include "scene_options.h"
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
#include "vol/scene/picking.h"
#ifdef VOL_HAVE_MPI
#include "vol/dist/icet_compositor.h"
#include "vol/dist/session.h"
#endif

namespace vol::cli {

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
        SceneOptions scene;
        std::string out = "volumetrics.png";
        int orbit = 1;
        std::string backend{kReferenceBackend};
        bool gpuSlicing = false;
        std::string describe;
        StereoFlags stereo;
        std::string composite = "float";
        std::string exportPath;
        int fps = 30;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("render", "Render the scene headless to a picture (PNG, SVG, PDF) or a film (MP4), on the CPU or with OpenGL");
    addSceneOptions(*cmd, o->scene);
    cmd->add_option("-o,--out", o->out,
                    "Output picture; the extension chooses the format: .png, .svg or .pdf (axes, ticks, titles and legend as vector lines and "
                    "text over the glyphs as an image), .mp4 (a film: with --orbit K, K frames; H.264 where FFmpeg has libx264). With --orbit K "
                    "and a picture: NAME_000.png ..., numbered to sort in frame order")
        ->capture_default_str()
        ->check(nonEmpty("an output file name"));
    cmd->add_option("--orbit", o->orbit, "Write K frames orbiting the data")->capture_default_str()->check(numberIn({1, 3600, true}));
    CLI::Option* fps = cmd->add_option("--fps", o->fps, "Frames a second of an .mp4 film")->capture_default_str()->check(numberIn({1, 240, true}));
    cmd->add_option("--backend", o->backend, backendHelp())->capture_default_str()->check(oneOf(backendChoices()));
    cmd->add_flag("--gpu-slicing", o->gpuSlicing, "OpenGL HD: sample the template volumes in the shader (hardware slicing) instead of uploading CPU slices");
    cmd->add_option("--describe", o->describe,
                    "Write FILE.json: what the picture shows (axes with their ticks' values, labels and pixels, legend entries, records "
                    "drawn and not drawn by reason, the camera); with --orbit, one per frame (NAME_000.json ...)");
    addStereoOptions(*cmd, o->stereo);
    CLI::Option* composite = addCompositeOption(*cmd, o->composite);
    CLI::Option* exporting = addExportRecordsOption(*cmd, o->exportPath);
    cmd->callback([o, composite, exporting, fps, cmd] {
        requireMpiFor(composite);
        // the format -o names (refused below, once the inputs are open, when it names none render writes)
        const std::optional<PictureFormat> named = formatNamed(o->out);
        if (fps->count() > 0 && named && !isFilm(*named))
            throw InputError(fmt::format("--fps: the frame rate of a film, and -o {} is a {} picture; leave --fps out or name an .mp4", shownText(o->out, 256),
                                         formatName(*named)));
        refuseIgnoredSceneFlags(*cmd, o->scene, SceneUse::Picture);
        if (o->gpuSlicing && o->backend == kReferenceBackend) throw InputError("--gpu-slicing: samples the volumes in OpenGL's shaders, and --backend is cpu; leave it out");
        const StereoSettings pair = o->stereo.resolved();
        const bool stereo = pair.mode != StereoMode::Off;
        if (stereo && named && isVector(*named))
            throw InputError(fmt::format("--stereo: a pair of views is written as PNG or MP4, and -o {} says {}", shownText(o->out, 256), formatName(*named)));
        if (stereo && !o->describe.empty())
            throw InputError("--describe describes one view and --stereo draws two: leave one of them out");
        if (stereo) o->scene.perspective = true;  // an orthographic view has no parallax
        if ((pair.mode == StereoMode::SideBySide || pair.mode == StereoMode::TopBottom) &&
            2ll * o->scene.width * o->scene.height > kMaxImagePixels)
            throw InputError(fmt::format("--stereo {} --width {} --height {}: the pair would be larger than 64 megapixels", o->stereo.mode,
                                         o->scene.width, o->scene.height));
        if (!o->describe.empty()) {
            std::string ext = std::filesystem::path(o->describe).extension().string();
            for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (ext != ".json") throw InputError(fmt::format("--describe {}: expected a file name ending in .json", o->describe));
            if (std::filesystem::path(o->describe) == std::filesystem::path(o->out))
                throw InputError(fmt::format("--describe {}: the same file as --out", o->describe));
        }
        if (exporting->count() > 0 && mpiSize() > 1) throw InputError("--export-records: writes the records in one process; run it without mpirun");
        if (mpiSize() > 1 && named != PictureFormat::Png)
            throw InputError(fmt::format("-o {}: under mpirun, render writes PNG pictures; run it without mpirun for {}", shownText(o->out, 256),
                                         named ? formatName(*named) : "others"));
#ifdef VOL_HAVE_MPI
        if (dist::Session* session = mpiSession()) return renderSortLast(*session, o->scene, o->out, o->orbit, pair, o->stereo.mode,
                                                                         o->backend, o->gpuSlicing, o->describe, o->composite == "rgba8");
#endif
        BuiltScene b = buildScene(o->scene);  // every input is checked before EGL starts
        refuseUnmappedScales(b, o->scene);
        // Every output is checked once the inputs are open: none may replace an input or a non-file.
        const bool film = named && isFilm(*named);
        for (int f = 0; f < (film ? 1 : o->orbit); ++f)
            checkOutputPath(film ? std::filesystem::path(o->out) : framePath(o->out, f, o->orbit, named ? formatExtension(*named) : ".png"), "-o");
        const PictureFormat format = pictureFormatOf(o->out, "-o");
        PictureOutput output(o->out, format, o->orbit, o->fps);
        for (int f = 0; f < o->orbit && !o->describe.empty(); ++f) checkOutputPath(framePath(o->describe, f, o->orbit, ".json"), "--describe");
        if (!o->exportPath.empty()) checkExportRecordsPath(o->exportPath);
        reportRecords(b, "render");
        exportRecords(b, o->exportPath, "render");
        {
            // Each view's target and picture, and a pair's composed picture, before any is made.
            // one view's target (and its picture) at a time, and the pictures held: the eyes' and the pair's
            const double pixels = static_cast<double>(o->scene.width) * o->scene.height;
            const double perView = pixels * pictureBytesPerPixel(o->backend);
            requirePictureMemory(perView - pixels * 4.0 + heldPictureBytes(pixels, pair.mode),
                                 fmt::format("{} picture{} of {}x{} pixels", stereo ? "a stereo pair of" : "a", stereo ? "s" : "",
                                             o->scene.width, o->scene.height));
        }
        GlyphResources resources(b.scene.prefs.resolution, b.scene.prefs.templateLevels);
        // The backend by name (backend/backend.h); auto: OpenGL where it runs on a GPU (or, with
        // --gpu-slicing, wherever a context starts), else the CPU renderer.
        std::unique_ptr<FrameBackend> drawer;
        std::string why;
        if (o->backend == kAutoBackend) {
            drawer = makeAutoBackend(o->scene.width, o->scene.height, o->gpuSlicing, why);
            if (drawer && drawer->name() == kReferenceBackend && !why.empty()) note("render: {}; using the CPU renderer\n", why);
        } else {
            drawer = makeBackend(o->backend, o->scene.width, o->scene.height, why);
            // a backend this build left out is the command's mistake, one that cannot start the environment's
            if (!drawer && !findBackend(o->backend)) throw InputError(fmt::format("--backend {}: {}", o->backend, why));
        }
        // the environment, not the input: exit status 4
        if (!drawer) throw std::runtime_error(fmt::format("--backend {}: {}", o->backend, why));
        FrameList frame;
        std::optional<VectorOverlay> overlay;  // SVG, PDF: the frame's overlay, drawn as vectors over its glyph layer
        for (int f = 0; f < o->orbit; ++f) {
            const Camera cam = b.cameraAt(360.0f * static_cast<float>(f) / static_cast<float>(o->orbit), o->scene.width, o->scene.height);
            openClusters(b.scene, cam, o->scene.width, o->scene.height);  // cluster glyphs open as the camera nears them
            auto renderView = [&](const Camera& view) {  // one picture, of `frame`
                PhaseProgress progress(o->orbit > 1 ? fmt::format("frame {} of {}: drawing {} glyphs", f + 1, o->orbit, b.scene.glyphs.size())
                                                    : fmt::format("drawing {} glyphs", b.scene.glyphs.size()),
                                       "stacks sliced");
                auto onProgress = [&progress](std::size_t d, std::size_t t) { progress(d, t); };
                const FrameOptions fo{.mode = b.mode, .volumeSlicing = o->gpuSlicing && drawer->slicesVolumes(), .grid = true, .progress = onProgress};
                buildFrameList(frame, b.scene, view, resources, o->scene.width, o->scene.height, fo);
                if (!output.vector()) return drawer->render(frame);
                overlay = takeOverlay(frame);
                return drawer->renderLayer(frame);
            };
            const std::string backend = drawer->tag();
            const FrameList* drawn = &frame;
            // the phase of each picture ends before anything else is printed
            const RgbaImage img = stereo ? composeStereo(renderView(stereoEye(cam, -1, pair)), renderView(stereoEye(cam, +1, pair)), pair.mode)
                                         : renderView(cam);
            const std::string path = output.pathOf(f).string();
            {
                PhaseProgress writing(isFilm(format) ? fmt::format("encoding frame {} of {} into {}", f + 1, o->orbit, path) : fmt::format("writing {}", path));
                if (overlay) output.addVector(f, img, *overlay);
                else output.add(f, img);
            }
            if (!o->describe.empty()) {
                const std::string json = framePath(o->describe, f, o->orbit, ".json").string();
                const std::string text = describeFrame(*drawn, b, path).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
                writeBytesAtomically(json, std::span<const char>(text.data(), text.size()));
            }
            if (isFilm(format) && f + 1 < o->orbit) continue;
            if (isFilm(format)) output.finish();
            note("wrote {} ({}{} {} glyphs, {}x{}, {}, {}{})\n", shownText(path, 256), isFilm(format) ? output.filmDetails() + "; " : "",
                 b.scene.glyphs.size(), b.scene.type->name(), img.width, img.height, b.mode == RenderMode::Navigation ? "navigation" : "HD", backend,
                 stereo ? fmt::format(", stereo {}", o->stereo.mode) : std::string());
        }
    });
}

namespace {

// `pick --at` on a cluster glyph: the group it stands for.
void printCluster(const ClusterGroup& group, const BuiltScene& b, std::string_view material, bool json) {
    const GroupSummary s = summarizeGroup(group, b.scene, b.table);
    if (!json) {
        fmt::print("{} ({} of the {} glyph; {})\n", describeGroup(s).front(), material, b.scene.type->name(), b.scene.clusters->method);
        const std::vector<std::string> lines = describeGroup(s);
        for (std::size_t i = 1; i < lines.size(); ++i) fmt::print("{}\n", lines[i]);
        return;
    }
    nlohmann::ordered_json j;
    j["hit"] = true;
    j["cluster"] = s.label;
    j["method"] = b.scene.clusters->method;
    j["count"] = s.count;
    j["material"] = std::string(material);
    nlohmann::ordered_json columns = nlohmann::ordered_json::object();
    for (const ColumnSummary& c : s.columns) {
        nlohmann::ordered_json e;
        if (c.values == 0) e["values"] = 0;
        else if (c.kind == ColumnKind::Nominal) e = {{"mode", c.mode}, {"mode_count", c.modeCount}, {"categories", c.categories}};
        else e = {{"mean", c.mean}, {"min", c.min}, {"max", c.max}};
        e["missing"] = c.missing;
        columns[c.name] = e;
    }
    j["columns"] = columns;
    fmt::print("{}\n", j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
}

// A record's values as JSON, as the text output shows them: numbers as numbers, categories and dates
// as their text ("1971-01-01"), missing values null.
nlohmann::ordered_json recordValues(const Table& table, std::size_t record) {
    nlohmann::ordered_json values = nlohmann::ordered_json::object();
    for (const Column& c : table.columns()) {
        if (c.isMissing(record)) values[c.name] = nullptr;
        else if (c.kind == ColumnKind::Nominal || c.kind == ColumnKind::Time) values[c.name] = c.rawText(record);
        else values[c.name] = c.values[record];
    }
    return values;
}

// `pick --record N`: where record N is seen.
void pickRecord(const SceneOptions& options, std::size_t record, bool json, const std::string& sound, const std::string& exportPath) {
    if (!sound.empty()) throw InputError("--sound: goes with --at (the tone of the glyph at a pixel), not with --record");
    BuiltScene b = buildScene(options);
    refuseUnmappedScales(b, options);
    if (!exportPath.empty()) checkExportRecordsPath(exportPath);
    if (record >= b.table.rows())
        throw InputError(fmt::format("--record {}: no such record; {} has {} (0 to {})", record, b.table.source(), b.table.rows(),
                                     b.table.rows() - 1));
    exportRecords(b, exportPath, "pick");
    const auto glyph = b.glyphOf(record);
    std::optional<GlyphLocation> loc;
    openClusters(b.scene, b.camera, options.width, options.height);
    if (glyph) {
        GlyphResources resources(b.scene.prefs.resolution, b.scene.prefs.templateLevels);
        loc = locateGlyph(b.scene, b.camera, resources, *glyph, options.width, options.height);
    }
    // The cluster a record belongs to, when its glyph is one of a cluster's members.
    const ClusterGroup* cluster = nullptr;
    if (glyph && b.scene.clusters)
        for (const ClusterGroup& g : b.scene.clusters->groups)
            if (std::binary_search(g.members.begin(), g.members.end(), static_cast<std::uint32_t>(*glyph))) cluster = &g;
    // Why it cannot be seen, "" when it can (or is hidden behind another glyph).
    std::string reason;
    if (!glyph) reason = "not drawn: " + b.whyNotDrawn(record);
    else if (loc->behind) reason = "off-screen: behind the camera";
    else if (!loc->onScreen) reason = "off-screen: outside the image";
    else if (cluster && !(b.scene.glyphs[*glyph].opacity > 0.0f))
        reason = fmt::format("inside the glyph of {}, closed from this view (zoom into it)", cluster->label);
    else if (!loc->visible && !loc->covers) reason = "too small: its voxels cover no pixel centre";
    const bool hidden = loc && !loc->visible && loc->covers;
    const ClusterGroup* hiddenByCluster = hidden && loc->front && b.scene.clusters ? b.scene.clusters->groupOfShell(loc->front->glyph) : nullptr;
    const long hiddenBy = hidden && loc->front && !hiddenByCluster ? static_cast<long>(loc->front->record) : -1;  // -1: none
    if (json) {
        // one line, in the order and spacing the README shows
        const std::string px =
            loc && !loc->behind ? fmt::format("[{}, {}]", static_cast<long>(loc->px.x), static_cast<long>(loc->px.y)) : "null";
        const std::string depth = loc ? nlohmann::json(std::round(static_cast<double>(loc->depth) * 1e4) / 1e4).dump() : "null";
        const std::string why =
            reason.empty() ? "" : ", \"reason\": " + nlohmann::json(reason).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        const std::string byCluster = hiddenByCluster ? ", \"hidden_by_cluster\": " + nlohmann::json(hiddenByCluster->label).dump() : "";
        const std::string values = recordValues(b.table, record).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        fmt::print("{{\"record\": {}, \"px\": {}, \"depth\": {}, \"visible\": {}, \"hidden_by\": {}{}{}, \"values\": {}}}\n", record, px, depth,
                   loc && loc->visible, hiddenBy >= 0 ? std::to_string(hiddenBy) : "null", byCluster, why, values);
        return;
    }
    auto printValues = [&] {
        for (const Column& c : b.table.columns())
            fmt::print("  {} = {}\n", shownText(c.name, 200), c.isMissing(record) ? std::string("(missing)") : shownText(c.rawText(record), 200));
    };
    if (!glyph || loc->behind) {
        fmt::print("record {}: {}\n", record, reason);
        return printValues();
    }
    const std::string where = fmt::format("pixel {},{} (depth {:.4f})", static_cast<long>(loc->px.x), static_cast<long>(loc->px.y), loc->depth);
    if (loc->visible) fmt::print("record {}: visible at {}\n", record, where);
    else if (hiddenBy >= 0) fmt::print("record {}: hidden at {} behind record {}\n", record, where, hiddenBy);
    else if (hiddenByCluster) fmt::print("record {}: hidden at {} behind the glyph of {}\n", record, where, shownText(hiddenByCluster->label, 200));
    else fmt::print("record {}: not visible at {}: {}\n", record, where, reason);
    printValues();
}

}  // namespace

void addPickCommand(CLI::App& app) {
    struct Options {
        SceneOptions scene;
        std::vector<float> at;
        std::size_t record = 0;
        bool json = false;
        std::string sound;
        std::string timbre = "organ";
        std::string exportPath;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("pick", "Print the record drawn at an image pixel (same scene flags as render)");
    addSceneOptions(*cmd, o->scene);
    CLI::Option* at =
        cmd->add_option("--at", o->at, "Pixel PX,PY (origin top left)")->delimiter(',')->expected(2)->check(numberIn(rules::kPixel));
    CLI::Option* record = cmd->add_option("--record", o->record,
                                          "Find record N (0-based row of the source) in the picture: its pixel, depth, and whether it "
                                          "is visible or hidden (then by which record); a record not drawn is said so, with why")
                              ->check(wholeNumber())
                              ->excludes(at);
    at->excludes(record);
    cmd->add_flag("--json", o->json, "Print JSON");
    CLI::Option* sound = cmd->add_option("--sound", o->sound,
                                         "Write the picked glyph's tone (its sound feature's pitch, heard from where it is drawn) to FILE.wav: "
                                         "stereo, 16-bit, 44100 Hz, mixed by OpenAL Soft's loopback device");
    cmd->add_option("--timbre", o->timbre, "Timbre of the tone written by --sound: " + audio::timbreNames())->capture_default_str()->needs(sound);
    addExportRecordsOption(*cmd, o->exportPath);
    cmd->callback([o, record, cmd] {
        refuseIgnoredSceneFlags(*cmd, o->scene, SceneUse::Picture);
        if (!o->scene.label.empty()) throw InputError("--label: labels glyphs in a picture, and pick writes none; leave it out");
        requireOneProcess("pick");
        if (record->count() > 0) return pickRecord(o->scene, o->record, o->json, o->sound, o->exportPath);
        if (o->at.empty()) throw InputError("pick: give --at PX,PY (a pixel) or --record N (a record)");
        if (o->at[0] >= o->scene.width || o->at[1] >= o->scene.height)
            throw InputError(fmt::format("--at {},{}: outside the {}x{} image (--width, --height)", o->at[0], o->at[1], o->scene.width,
                                         o->scene.height));
        const auto timbre = audio::parseTimbre(o->timbre);
        if (!timbre) throw InputError(fmt::format("--timbre {}: unknown timbre; timbres: {}", o->timbre, audio::timbreNames()));
        if (!o->sound.empty()) {
            std::string ext = std::filesystem::path(o->sound).extension().string();
            for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (ext != ".wav") throw InputError(fmt::format("--sound {}: expected a file name ending in .wav", o->sound));
            checkOutputPath(o->sound, "--sound");
        }
        BuiltScene b = buildScene(o->scene);
        refuseUnmappedScales(b, o->scene);
        if (!o->exportPath.empty()) checkExportRecordsPath(o->exportPath);  // .csv: never the same file as --sound (.wav)
        exportRecords(b, o->exportPath, "pick");
        GlyphResources resources(b.scene.prefs.resolution, b.scene.prefs.templateLevels);
        openClusters(b.scene, b.camera, o->scene.width, o->scene.height);
        const float px = o->at[0] + 0.5f, py = o->at[1] + 0.5f;
        const auto hit = pick(b.scene, b.camera, resources, px, py, o->scene.width, o->scene.height);
        if (!hit) {
            if (o->json) fmt::print("{{\"hit\": false}}\n");
            else fmt::print("nothing at pixel {},{}\n", o->at[0], o->at[1]);
            if (!o->sound.empty()) note("pick: nothing at pixel {},{}; no sound written to {}\n", o->at[0], o->at[1], shownText(o->sound, 256));
            return;
        }
        if (const ClusterGroup* group = b.scene.clusters ? b.scene.clusters->groupOfShell(hit->glyph) : nullptr) {
            if (!o->sound.empty()) throw InputError(fmt::format("--sound {}: the glyph at pixel {},{} is a cluster's, which has no tone of its own",
                                                                o->sound, o->at[0], o->at[1]));
            printCluster(*group, b, b.scene.type->materials()[hit->material - 1], o->json);
            return;
        }
        std::optional<audio::Voice> voice;
        if (!o->sound.empty()) {
            const audio::SoundSettings settings{.timbre = *timbre};
            voice = audio::glyphVoice(b.scene, hit->glyph, b.camera, o->scene.width, o->scene.height, settings);
            std::vector<std::int16_t> samples;
            try {
                samples = audio::renderVoices(std::span(&*voice, 1), settings, 44100);
            } catch (const std::runtime_error& e) {
                throw InputError(fmt::format("--sound {}: {}", shownText(o->sound, 256), e.what()));
            }
            audio::writeWav(o->sound, {.channels = 2, .sampleRate = 44100, .samples = std::move(samples)});
            note("wrote {} (record {}: {:.1f} Hz, {}, heard from ({:.2f}, {:.2f}, {:.2f}))\n", shownText(o->sound, 256), hit->record,
                       voice->hz, o->timbre, voice->direction.x, voice->direction.y, voice->direction.z);
        }
        const std::vector<std::string> mapping = describeMapping(b.mapping, b.table);
        if (o->json) {
            nlohmann::ordered_json j;
            j["hit"] = true;
            j["record"] = hit->record;
            j["material"] = std::string(b.scene.type->materials()[hit->material - 1]);
            if (voice)
                j["sound"] = {{"file", o->sound}, {"hz", voice->hz}, {"timbre", o->timbre},
                              {"direction", {voice->direction.x, voice->direction.y, voice->direction.z}}};
            j["values"] = recordValues(b.table, hit->record);
            j["mapping"] = mapping;
            // Text that is not UTF-8 cannot reach here (the sources refuse it); should it ever, it is replaced, not fatal.
            fmt::print("{}\n", j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
            return;
        }
        fmt::print("record {} ({} of the {} glyph)\n", hit->record, b.scene.type->materials()[hit->material - 1], b.scene.type->name());
        for (const Column& c : b.table.columns())
            fmt::print("  {} = {}\n", shownText(c.name, 200),
                       c.isMissing(hit->record) ? std::string("(missing)") : shownText(c.rawText(hit->record), 200));
        fmt::print("mapping:\n");
        for (const std::string& line : mapping) fmt::print("  {}\n", line);
    });
}

}  // namespace vol::cli
