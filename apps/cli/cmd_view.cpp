// `volumetrics view`: the interactive viewer (apps/viewer) on the scene the other commands build.
#include <fmt/format.h>

#include <memory>

#include "distributed.h"
#include "scene_options.h"
#include "vol/backend/backend.h"
#include "viewer.h"
#include "panel_layout.h"
#include "remote_protocol.h"
#include "vol/io/line_link.h"
#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/base/text.h"

namespace vol::cli {

void addViewCommand(CLI::App& app) {
    struct Options {
        SceneOptions scene;
        viewer::ViewerOptions view;
        StereoFlags stereo;
        std::string tokenFile;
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
    // Remote control (apps/viewer/remote_protocol.h; docs/viewer.md): the token never on the command line.
    cmd->add_option("--listen", o->view.listenPort, "Listen for a driving viewer's commands (JSON lines) on this TCP port (0: any free port)")
        ->check(numberIn({0, 65535, true}));
    CLI::Option* listenAddress = cmd->add_option("--listen-address", o->view.listenAddress,
                                                 "The address --listen binds: 127.0.0.1 (this machine only, the default) or another; "
                                                 "off the loopback address a token is required")
                                     ->capture_default_str();
    cmd->add_option("--remote", o->view.remote, "Drive the viewer listening at HOST:PORT: its mapping, camera and selection follow this one's")
        ->check(nonEmpty("HOST:PORT"));
    cmd->add_option("--token-file", o->tokenFile,
                    "The shared secret of --listen or --remote: the first line of this file (else the environment variable VOLUMETRICS_TOKEN)")
        ->check(nonEmpty("a token file"));
    CLI::Option* layout = cmd->add_option("--layout", o->view.layoutFile,
                                          "Where the panels' layout (docked, floating, hidden; the sidebar's side) is read at start and kept; "
                                          "default with a window: $XDG_CONFIG_HOME/volumetrics/panels.layout (~/.config/...), headless: none")
                              ->check(nonEmpty("a layout file"));
    cmd->callback([o, cmd, shots, listenAddress, layout] {
        requireOneProcess("view");
        checkAnimationFlags(o->scene.animation, *cmd);
        refuseIgnoredSceneFlags(*cmd, o->scene, SceneUse::Viewer);
        // A folder named is checked at start; the default (the working folder) is said when a screenshot fails.
        if (shots->count() > 0) checkOutputDirectory(o->view.screenshotDir, "--screenshot-dir");
        if (listenAddress->count() > 0 && o->view.listenPort < 0) throw InputError("--listen-address: needs --listen PORT");
        if (!o->view.remote.empty()) parseHostPort(o->view.remote, "--remote");
        if (layout->count() > 0) checkOutputPath(o->view.layoutFile, "--layout");  // kept there: never an input, a folder or a device
        else if (!o->view.headless) o->view.layoutFile = viewer::defaultLayoutPath().string();
        o->view.token = viewer::readToken(o->tokenFile);
        if (o->view.listenPort >= 0 && o->view.token.empty() && !isLoopbackAddress(o->view.listenAddress))
            throw InputError(fmt::format("--listen-address {}: off the loopback address a token is required (--token-file FILE or the "
                                         "environment variable VOLUMETRICS_TOKEN)",
                                         shownText(o->view.listenAddress, 64)));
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
