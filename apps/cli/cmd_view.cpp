// `volumetrics view`: the interactive viewer (apps/viewer) on the scene the other commands build.
#include <fmt/format.h>

#include <memory>

#include "distributed.h"
#include "scene_options.h"
#include "vol/backend/backend.h"
#include "viewer.h"
#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/base/text.h"

namespace vol::cli {

void addViewCommand(CLI::App& app) {
    struct Options {
        SceneOptions scene;
        viewer::ViewerOptions view;
        StereoFlags stereo;
    };
    auto o = std::make_shared<Options>();
    o->scene.source.records = 1000;
    o->scene.width = 1280;
    o->scene.height = 800;
    CLI::App* cmd = app.add_subcommand("view", "Open the interactive viewer (GLFW window, Dear ImGui panels, OpenGL)");
    addSceneOptions(*cmd, o->scene);
    CLI::Option* script = cmd->add_option("--script", o->view.script, "Run a script of synthesized input and checks (apps/viewer/script.h), then exit")
        ->check(nonEmpty("a script file"));
    CLI::Option* shots = cmd->add_option("--screenshot-dir", o->view.screenshotDir, "Where the screenshot key (P) writes")->capture_default_str();
    CLI::Option* headless = cmd->add_flag("--headless", o->view.headless, "No window: EGL and an offscreen framebuffer (with --script, or --frames)");
    CLI::Option* frames = cmd->add_option("--frames", o->view.frames, "Headless without a script: frames to run")->check(numberIn({1, 100000, true}));
    frames->needs(headless)->excludes(script);
    cmd->add_option("--renderer", o->view.backend,
                    "The 3D view's renderer: auto (the CPU renderer where OpenGL is a software rasterizer, else OpenGL), cpu or gl")
        ->capture_default_str()->check(oneOf({"auto", "cpu", "gl"}));
    addStereoOptions(*cmd, o->stereo);
    addAnimationOptions(*cmd, o->scene.animation);
    cmd->callback([o, cmd, shots] {
        requireOneProcess("view");
        checkAnimationFlags(o->scene.animation, *cmd);
        refuseIgnoredSceneFlags(*cmd, o->scene, SceneUse::Viewer);
        // A folder named is checked at start; the default (the working folder) is said when a screenshot fails.
        if (shots->count() > 0) checkOutputDirectory(o->view.screenshotDir, "--screenshot-dir");
        BuiltScene b = buildScene(o->scene);  // checks the data, mapping and flags before any window opens
        // The 3D view's target and picture, the picture shown while the next is built, and the window's.
        requirePictureMemory(static_cast<double>(o->scene.width) * o->scene.height * (pictureBytesPerPixel(kReferenceBackend) + 3 * 4.0),
                             fmt::format("a view of {}x{} pixels", o->scene.width, o->scene.height));
        viewer::ViewerOptions v = o->view;
        v.source = o->scene.source;
        v.limit = o->scene.limit;
        v.mapping = b.mapping;
        v.table = std::move(b.table);
        v.prefs = b.scene.prefs;
        v.missing = b.missing;
        v.scales = b.scales;
        v.keep = std::move(b.keep);
        v.highlight = std::move(b.highlighted);
        v.whereText = shownText(b.where, 48);
        v.highlightText = shownText(b.highlight, 48);
        v.label = o->scene.label;
        v.animation = o->scene.animation;
        if (!o->scene.cluster.empty()) {
            v.cluster = parseClusterSpec(o->scene.cluster);
            v.cluster->seed = o->scene.clusterSeed;
        }
        v.camera = b.userCamera;
        v.frameCamera = b.framed;
        v.width = o->scene.width;
        v.height = o->scene.height;
        v.stereo = o->stereo.resolved();
        // An InputError (a bad script, an unreadable mapping) exits 2; any other failure, such as no
        // window system or OpenGL context, reaches main as what it is and exits 4.
        const int rc = viewer::runViewer(v);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}

}  // namespace vol::cli
