#include "wall_draw.h"

#include <fmt/format.h>

#include "vol/base/error.h"
#include "vol/base/progress.h"
#include "vol/base/text.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/scene/cluster/clusters.h"
#include "vol/scene/frame/frame_list.h"

namespace vol::cli {

namespace {

RgbaImage drawView(BuiltScene& b, GlyphResources& resources, const Camera& cam, const Wall& w, PhaseProgress& progress) {
    openClusters(b.scene, cam, w.width, w.height);
    CpuTarget target(w.width, w.height);  // first, so that the frame list's estimates count it as held
    FrameOptions fo{.mode = b.mode, .grid = b.scene.prefs.grid, .progress = [&progress](std::size_t d, std::size_t t) { progress(d, t); }};
    const FrameList frame = buildFrameList(b.scene, cam, resources, w.width, w.height, fo);
    RgbaImage image;
    draw(frame, target, image);
    return image;
}

}  // namespace

RgbaImage drawWallPicture(BuiltScene& b, GlyphResources& resources, const DisplayConfig& config, const Wall& w, const glm::vec3& head,
                          const Navigation& n, const std::string& what) {
    PhaseProgress progress(what, "stacks sliced");
    auto eye = [&](const glm::vec3& at) { return drawView(b, resources, navigatedCamera(wallCamera(config, w, at), n), w, progress); };
    if (config.stereo.mode == StereoMode::Off) return eye(head);
    return composeStereo(eye(wallEye(config, head, -1)), eye(wallEye(config, head, +1)), config.stereo.mode);
}

void checkWallSizes(const DisplayConfig& config, const std::string& configPath) {
    const long long eyes = config.stereo.mode == StereoMode::SideBySide || config.stereo.mode == StereoMode::TopBottom ? 2 : 1;
    for (const Wall& w : config.walls)
        if (eyes * w.width * w.height > kMaxImagePixels)
            throw InputError(fmt::format("{}: wall {}: {}x{} pixels{}, larger than 64 megapixels", configPath, w.name, w.width, w.height,
                                         eyes == 2 ? " per eye" : ""));
}

void checkHeadFacesWalls(const DisplayConfig& config, const glm::vec3& h, const std::string& where) {
    // On or behind a wall's plane there is no frustum: the picture would show nothing of the data.
    if (const Wall* w = wallNotFacing(config, h))
        throw InputError(fmt::format("{}: the head {:g},{:g},{:g} is on or behind wall {}{}; expected a head in front of every wall", where, h.x,
                                     h.y, h.z, shownText(w->name, 64), config.stereo.mode != StereoMode::Off ? " (either eye)" : ""));
}

}  // namespace vol::cli
