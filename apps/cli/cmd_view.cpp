// `volumetrics view`: the interactive viewer (apps/viewer) on the scene the other commands build.
#include <fmt/format.h>

#include <memory>
#include <optional>

#include "distributed.h"
#include "scene_options.h"
#include "vol/backend/backend.h"
#include "viewer.h"
#include "panel_layout.h"
#include "remote_protocol.h"
#include "view_walls.h"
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
        std::string walls, wallFrames;  // --walls CONFIG, --wall-frames DIR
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
    // The CAVE's master under mpirun (view_walls.h; docs/viewer.md, "Display walls").
    CLI::Option* walls = cmd->add_option("--walls", o->walls,
                                         "CONFIG.json: under mpirun, drive display walls (a CAVE): rank 0 runs the viewer, the other ranks "
                                         "draw the configuration's walls from its mapping, selection and camera (the world's navigation) each frame")
                             ->check(nonEmpty("a display configuration file"));
    cmd->add_option("--wall-frames", o->wallFrames,
                    "DIR: with --walls, each frame's wall pictures (DIR/NAME-FFFFF.png) and the state they show (DIR/state-FFFFF.json, "
                    "for `wall --state`)")
        ->needs(walls)
        ->check(nonEmpty("a folder"));
    cmd->callback([o, cmd, shots, listenAddress, layout, walls] {
        const bool cave = walls->count() > 0;
        if (!cave) requireOneProcess("view");
        if (cave && o->stereo.mode != "off")
            throw InputError("--stereo: with --walls the configuration's \"stereo\" makes each wall a pair (the viewer's own view stays one)");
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
        std::optional<BuiltScene> built;
        auto build = [&] {
            built.emplace(buildScene(o->scene));  // checks the data, mapping and flags before any window opens
            // The 3D view's target and picture, the picture shown while the next is built, and the window's.
            if (mpiRank() == 0)
                requirePictureMemory(static_cast<double>(o->scene.width) * o->scene.height * (pictureBytesPerPixel(kReferenceBackend) + 3 * 4.0),
                                     fmt::format("a view of {}x{} pixels", o->scene.width, o->scene.height));
        };
        std::optional<ViewWalls> cavePart;
        if (cave) {
            cavePart.emplace(o->walls, o->wallFrames);
            together([&] {  // an input error on any rank stops them all
                cavePart->prepare();
                build();
            });
            if (mpiRank() != 0) {
                if (const int rc = cavePart->follow(o->scene, *built); rc != 0) throw CLI::RuntimeError(rc);
                return;
            }
        } else {
            build();
        }
        BuiltScene& b = *built;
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
        const int rc = cavePart ? cavePart->lead(std::move(v)) : viewer::runViewer(v);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}

}  // namespace vol::cli
