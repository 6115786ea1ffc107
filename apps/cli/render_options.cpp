#include "render_options.h"

#include "commands.h"

#include <fmt/format.h>

#include <cctype>
#include <filesystem>

#include "vol/base/error.h"
#include "vol/base/text.h"
#include "vol/export/picture_format.h"
#include "vol/base/progress.h"
#include "vol/base/standard_streams.h"
#include "vol/scene/camera/stereo.h"
#include "vol/scene/cluster/clusters.h"

namespace vol::cli {

void addRenderOptions(CLI::App& cmd, RenderOptions& o) {
    addSceneOptions(cmd, o.scene);
    cmd.add_option("-o,--out", o.out,
                   "Output picture; the extension chooses the format: .png, .svg or .pdf (axes, ticks, titles and legend as vector lines and "
                   "text over the glyphs as an image), .mp4 (a film: with --orbit K, K frames; H.264 where FFmpeg has libx264). With --orbit K "
                   "and a picture: NAME_000.png ..., numbered to sort in frame order")
        ->capture_default_str()
        ->check(nonEmpty("an output file name"));
    cmd.add_option("--orbit", o.orbit, "Write K frames orbiting the data")->capture_default_str()->check(numberIn({1, 3600, true}));
    cmd.add_option("--fps", o.fps, "Frames a second of an .mp4 film")->capture_default_str()->check(numberIn({1, 240, true}));
    cmd.add_option("--backend", o.backend, backendHelp())->capture_default_str()->check(oneOf(backendChoices()));
    cmd.add_flag("--gpu-slicing", o.gpuSlicing, "OpenGL HD: sample the template volumes in the shader (hardware slicing) instead of uploading CPU slices");
    cmd.add_option("--describe", o.describe,
                   "Write FILE.json: what the picture shows (axes with their ticks' values, labels and pixels, legend entries, records "
                   "drawn and not drawn by reason, the camera); with --orbit, one per frame (NAME_000.json ...)");
    addStereoOptions(cmd, o.stereo);
    addExportRecordsOption(cmd, o.exportPath);
}

StereoSettings checkRenderFlags(const CLI::App& cmd, RenderOptions& o) {
    // the format -o names (refused once the inputs are open when it names none render writes)
    const std::optional<PictureFormat> named = formatNamed(o.out);
    if (flagGiven(cmd, "--fps") && named && !isFilm(*named))
        throw InputError(fmt::format("--fps: the frame rate of a film, and -o {} is a {} picture; leave --fps out or name an .mp4", shownText(o.out, 256),
                                     formatName(*named)));
    refuseIgnoredSceneFlags(cmd, o.scene, SceneUse::Picture);
    if (o.gpuSlicing && o.backend == kReferenceBackend)
        throw InputError("--gpu-slicing: samples the volumes in OpenGL's shaders, and --backend is cpu; leave it out");
    const StereoSettings pair = o.stereo.resolved();
    const bool stereo = pair.mode != StereoMode::Off;
    if (stereo && named && isVector(*named))
        throw InputError(fmt::format("--stereo: a pair of views is written as PNG or MP4, and -o {} says {}", shownText(o.out, 256), formatName(*named)));
    if (stereo && !o.describe.empty()) throw InputError("--describe describes one view and --stereo draws two: leave one of them out");
    if (stereo) o.scene.perspective = true;  // an orthographic view has no parallax
    if ((pair.mode == StereoMode::SideBySide || pair.mode == StereoMode::TopBottom) && 2ll * o.scene.width * o.scene.height > kMaxImagePixels)
        throw InputError(fmt::format("--stereo {} --width {} --height {}: the pair would be larger than 64 megapixels", o.stereo.mode,
                                     o.scene.width, o.scene.height));
    if (!o.describe.empty()) {
        std::string ext = std::filesystem::path(o.describe).extension().string();
        for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (ext != ".json") throw InputError(fmt::format("--describe {}: expected a file name ending in .json", o.describe));
        if (std::filesystem::path(o.describe) == std::filesystem::path(o.out))
            throw InputError(fmt::format("--describe {}: the same file as --out", o.describe));
    }
    return pair;
}

void requireRenderMemory(const RenderOptions& o, const StereoSettings& pair) {
    // one view's target (and its picture) at a time, and the pictures held: the eyes' and the pair's
    const bool stereo = pair.mode != StereoMode::Off;
    const double pixels = static_cast<double>(o.scene.width) * o.scene.height;
    const double perView = pixels * pictureBytesPerPixel(o.backend);
    requirePictureMemory(perView - pixels * 4.0 + heldPictureBytes(pixels, pair.mode),
                         fmt::format("{} picture{} of {}x{} pixels", stereo ? "a stereo pair of" : "a", stereo ? "s" : "", o.scene.width,
                                     o.scene.height));
}

std::unique_ptr<FrameBackend> makeRenderBackend(const RenderOptions& o) {
    // The backend by name (backend/backend.h); auto: OpenGL where it runs on a GPU (or, with
    // --gpu-slicing, wherever a context starts), else the CPU renderer.
    std::unique_ptr<FrameBackend> drawer;
    std::string why;
    if (o.backend == kAutoBackend) {
        drawer = makeAutoBackend(o.scene.width, o.scene.height, o.gpuSlicing, why);
        if (drawer && drawer->name() == kReferenceBackend && !why.empty()) note("render: {}; using the CPU renderer\n", why);
    } else {
        drawer = makeBackend(o.backend, o.scene.width, o.scene.height, why);
        // a backend this build left out is the command's mistake, one that cannot start the environment's
        if (!drawer && !findBackend(o.backend)) throw InputError(fmt::format("--backend {}: {}", o.backend, why));
    }
    // the environment, not the input: exit status 4
    if (!drawer) throw std::runtime_error(fmt::format("--backend {}: {}", o.backend, why));
    return drawer;
}

RgbaImage renderFrame(BuiltScene& b, const RenderOptions& o, const StereoSettings& pair, FrameBackend& drawer, GlyphResources& resources,
                      int f, FrameList& frame, std::optional<VectorOverlay>* overlay) {
    const Camera cam = b.cameraAt(360.0f * static_cast<float>(f) / static_cast<float>(o.orbit), o.scene.width, o.scene.height);
    openClusters(b.scene, cam, o.scene.width, o.scene.height);  // cluster glyphs open as the camera nears them
    auto renderView = [&](const Camera& view) {  // one picture, of `frame`
        PhaseProgress progress(o.orbit > 1 ? fmt::format("frame {} of {}: drawing {} glyphs", f + 1, o.orbit, b.scene.glyphs.size())
                                           : fmt::format("drawing {} glyphs", b.scene.glyphs.size()),
                               "stacks sliced");
        auto onProgress = [&progress](std::size_t d, std::size_t t) { progress(d, t); };
        const FrameOptions fo{.mode = b.mode, .volumeSlicing = o.gpuSlicing && drawer.slicesVolumes(), .grid = true, .progress = onProgress};
        buildFrameList(frame, b.scene, view, resources, o.scene.width, o.scene.height, fo);
        if (!overlay) return drawer.render(frame);
        *overlay = takeOverlay(frame);
        return drawer.renderLayer(frame);
    };
    // the phase of each picture ends before anything else is printed
    if (pair.mode == StereoMode::Off) return renderView(cam);
    RgbaImage left = renderView(stereoEye(cam, -1, pair));
    return composeStereo(left, renderView(stereoEye(cam, +1, pair)), pair.mode);
}

}  // namespace vol::cli
