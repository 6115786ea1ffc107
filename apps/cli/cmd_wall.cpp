// `volumetrics wall`: one picture per display wall (scene/walls.h), each through the off-axis frustum
// of the wall as the head sees it, so that the walls of a CAVE join without a seam.
#include <fmt/format.h>

#include <memory>

#include "scene_options.h"
#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/base/progress.h"
#include "vol/io/png.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/scene/clusters.h"
#include "vol/scene/frame_list.h"
#include "vol/scene/walls.h"

namespace vol::cli {

void addWallCommand(CLI::App& app) {
    struct Options {
        SceneOptions scene;
        std::string config;
        std::string prefix = "wall";
        std::vector<float> head;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "wall", "Render the scene on display walls (a CAVE): one PNG per wall of a configuration file, each through the frustum of the "
                "wall as the head sees it (CPU renderer)");
    addSceneOptions(*cmd, o->scene);
    cmd->add_option("--config", o->config,
                    "FILE.json: the walls (corners in room coordinates, pixels), the head, room_to_world (README: Display walls)")
        ->required()
        ->check(nonEmpty("a configuration file"));
    cmd->add_option("-o,--out", o->prefix, "PREFIX: writes PREFIX-NAME.png for each wall NAME")->capture_default_str()
        ->check(nonEmpty("an output prefix"));
    cmd->add_option("--head", o->head, "X,Y,Z: the head in room coordinates (default: the configuration's)")
        ->delimiter(',')
        ->expected(3)
        ->check(numberIn(rules::kTarget));
    cmd->callback([o] {
        const DisplayConfig config = readDisplayConfig(o->config);
        const glm::vec3 head = o->head.empty() ? config.head : glm::vec3(o->head[0], o->head[1], o->head[2]);
        for (const Wall& w : config.walls)
            if (static_cast<long long>(w.width) * w.height > kMaxImagePixels)
                throw InputError(fmt::format("{}: wall {}: {}x{} pixels, larger than 64 megapixels", o->config, w.name, w.width, w.height));
        BuiltScene b = buildScene(o->scene);
        for (const Wall& w : config.walls) checkOutputPath(fmt::format("{}-{}.png", o->prefix, w.name), "-o");
        reportRecords(b, "wall");
        b.scene.prefs.legend = false;  // a legend on every wall would repeat; the axes and grid stay in the room
        GlyphResources resources(b.scene.prefs.resolution, b.scene.prefs.templateLevels);
        for (const Wall& w : config.walls) {
            const Camera cam = wallCamera(config, w, head);
            openClusters(b.scene, cam, w.width, w.height);
            RgbaImage img;
            {
                PhaseProgress progress(fmt::format("wall {}: drawing {} glyphs", w.name, b.scene.glyphs.size()), "stacks sliced");
                FrameOptions fo{.mode = b.mode, .grid = b.scene.prefs.grid, .progress = [&progress](std::size_t d, std::size_t t) { progress(d, t); }};
                const FrameList frame = buildFrameList(b.scene, cam, resources, w.width, w.height, fo);
                CpuTarget target(w.width, w.height);
                draw(frame, target);
                img = target.image();
            }
            const std::string path = fmt::format("{}-{}.png", o->prefix, w.name);
            writePng(path, img);
            fmt::print(stderr, "wrote {} (wall {}, {}x{}, {} glyphs)\n", path, w.name, w.width, w.height, b.scene.glyphs.size());
        }
    });
}

}  // namespace vol::cli
