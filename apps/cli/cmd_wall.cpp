// `volumetrics wall`: one picture per display wall (scene/camera/walls.h), each through the off-axis frustum
// of the wall as the head sees it, so that the walls of a CAVE join without a seam. Under mpirun each
// rank draws its walls (wall i on rank i mod K): rank 0 reads the head position of each frame (from
// --head, a file or a UDP stream) and broadcasts it, and every rank waits for the others (a barrier,
// the frame lock) before writing its frame.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>

#include "distributed.h"
#include "scene_options.h"
#include "wall_draw.h"
#ifdef VOL_HAVE_VIEWER
#include "wall_state.h"
#endif
#include "vol/backend/backend.h"
#include "vol/base/error.h"
#include "vol/base/standard_streams.h"
#include "vol/base/output_path.h"
#include "vol/base/progress.h"
#include "vol/base/text.h"
#include "vol/io/head_tracking.h"
#include "vol/io/png.h"
#include "vol/scene/camera/walls.h"

namespace vol::cli {

namespace {

struct WallOptions {
    SceneOptions scene;
    std::string config;
    std::string prefix = "wall";
    std::vector<float> head;
    std::string headFile;
    int headUdp = -1;
    std::string headUdpAddress = kLoopbackAddress;
    int frames = 1;
    double headWait = 10.0;
    std::string state;  // --state FILE.json: a viewer's state (the walls of `view --walls`)
};

// What a wall command reads before drawing.
struct WallInputs {
    DisplayConfig config;
    std::optional<BuiltScene> built;
    std::vector<glm::vec3> heads;  // rank 0's, from --head-file
    std::unique_ptr<UdpHeadReceiver> receiver;
    int frames = 1;
    Navigation navigation;  // --state's (none without)
    std::optional<glm::vec3> stateHead;  // --state's head, unless --head is given
};

// --state FILE.json (a viewer's state, as `view --walls --wall-frames` writes it each frame): its mapping,
// selection and preferences on the scene, its navigation, its head unless --head is given.
void readStateInto([[maybe_unused]] const WallOptions& o, [[maybe_unused]] WallInputs& in) {
#ifdef VOL_HAVE_VIEWER
    const WallState s = readWallState(o.state);
    applyWallState(*in.built, o.scene, s, "--state " + shownText(o.state, 256));
    in.navigation = navigationOf(s);
    if (o.head.empty()) {
        checkHeadFacesWalls(in.config, s.head, fmt::format("--state {}: head", shownText(o.state, 256)));
        in.stateHead = s.head;
    }
#else
    throw InputError("--state: this build has no viewer, whose state it reads");
#endif
}

// The walls, the scene, the heads (a file's, rank 0's) and the UDP receiver (rank 0's); the pictures'
// memory checked. An input error on any rank stops them all.
WallInputs readWallInputs(const WallOptions& o, bool udp) {
    const int rank = mpiRank(), ranks = mpiSize();
    WallInputs in;
    in.frames = o.frames;
    together([&] {  // an input error on any rank stops them all
        in.config = readDisplayConfig(o.config);
        checkWallSizes(in.config, o.config);
        auto facing = [&](const glm::vec3& h, const std::string& where) { checkHeadFacesWalls(in.config, h, where); };
        if (!o.head.empty()) facing(glm::vec3(o.head[0], o.head[1], o.head[2]), "--head");
        if (!o.headFile.empty()) {
            if (rank == 0) in.heads = readHeadFile(o.headFile);
            for (std::size_t k = 0; k < in.heads.size(); ++k) facing(in.heads[k], fmt::format("{}: position {}", shownText(o.headFile, 256), k + 1));
            in.frames = static_cast<int>(in.heads.size());
        }
        if (rank == 0 && udp) {
            in.receiver = std::make_unique<UdpHeadReceiver>(o.headUdp, o.headUdpAddress);
            note("wall: listening for head positions on UDP port {} of {}{}\n", in.receiver->port(), in.receiver->address(),
                 in.receiver->address() == kLoopbackAddress ? " (this machine only; --head-udp-address for a tracker elsewhere)" : "");
        }
        in.built.emplace(buildScene(o.scene));
        refuseUnmappedScales(*in.built, o.scene);
        if (!o.state.empty()) readStateInto(o, in);
        // This rank's walls are all drawn before any is written (the frame lock): each one's picture
        // (both eyes' and the pair's in stereo) held at once, and one float target at a time.
        double held = 0, target = 0;
        std::size_t walls = 0;
        for (std::size_t i = 0; i < in.config.walls.size(); ++i) {
            if (static_cast<int>(i % static_cast<std::size_t>(ranks)) != rank) continue;
            const double pixels = static_cast<double>(in.config.walls[i].width) * in.config.walls[i].height;
            held += heldPictureBytes(pixels, in.config.stereo.mode);
            target = std::max(target, pixels * (pictureBytesPerPixel(kReferenceBackend) - 4.0));
            ++walls;
        }
        requirePictureMemory(held + target, fmt::format("the pictures of {} wall{}{}", walls, walls == 1 ? "" : "s",
                                                        ranks > 1 ? " on this rank" : ""));
    });
    return in;
}

// Every frame: the head (rank 0's, broadcast), this rank's walls drawn, the frame lock, the walls written.
void drawWallFrames(const WallOptions& o, WallInputs& in) {
    const int rank = mpiRank(), ranks = mpiSize();
    const int frames = in.frames;
    const DisplayConfig& config = in.config;
    BuiltScene& b = *in.built;
    auto mine = [&](std::size_t wall) { return static_cast<int>(wall % static_cast<std::size_t>(ranks)) == rank; };
    auto outPath = [&](const Wall& w, int f) { return framePath(fmt::format("{}-{}.png", o.prefix, w.name), f, frames).string(); };
    together([&] {
        for (std::size_t i = 0; i < config.walls.size(); ++i)
            if (mine(i))
                for (int f = 0; f < frames; ++f) checkOutputPath(outPath(config.walls[i], f), "-o");
    });
    if (rank == 0) {
        reportRecords(b, "wall");
        if (ranks > static_cast<int>(config.walls.size()))
            note("wall: {} ranks for {} walls: ranks {} to {} have no wall\n", ranks, config.walls.size(), config.walls.size(), ranks - 1);
    }
    b.scene.prefs.legend = false;  // a legend on every wall would repeat; the axes and grid stay in the room
    GlyphResources resources(b.scene.prefs.resolution, b.scene.prefs.templateLevels);
    const glm::vec3 configured = !o.head.empty() ? glm::vec3(o.head[0], o.head[1], o.head[2]) : in.stateHead.value_or(config.head);
    const bool stereo = config.stereo.mode != StereoMode::Off;
    std::size_t behind = 0;  // UDP positions on or behind a wall, not used
    glm::vec3 lastTracked = configured;
    for (int f = 0; f < frames; ++f) {
        glm::vec3 at = in.receiver ? lastTracked : configured;
        if (rank == 0 && !in.heads.empty()) at = in.heads[static_cast<std::size_t>(f)];
        if (rank == 0 && in.receiver) {
            const auto p = in.receiver->newest(f == 0 ? static_cast<int>(o.headWait * 1000.0) : 0);
            if (!p && f == 0) {
                note("wall: no head position on UDP port {} within {:g} s; the configuration's until one comes\n", in.receiver->port(),
                           o.headWait);
            }
            if (p && !wallNotFacing(config, *p)) at = *p;
            else if (p) ++behind;  // a tracker's sample behind a wall: the last good head stays
        }
        lastTracked = at;
        at = fromRoot(at);
        const auto start = std::chrono::steady_clock::now();
        std::vector<std::pair<std::string, RgbaImage>> drawn;
        for (std::size_t i = 0; i < config.walls.size(); ++i) {
            if (!mine(i)) continue;
            const Wall& w = config.walls[i];
            drawn.emplace_back(w.name, drawWallPicture(b, resources, config, w, at, in.navigation,
                                                       fmt::format("wall {}: drawing {} glyphs", w.name, b.scene.glyphs.size())));
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        frameLock();  // every wall's frame is ready: all are shown (written) together
        for (std::size_t k = 0, i = 0; i < config.walls.size(); ++i) {
            if (!mine(i)) continue;
            const std::string path = outPath(config.walls[i], f);
            writePng(path, drawn[k].second);
            note("wrote {} (wall {}, {}x{}, {} glyphs, head {:g},{:g},{:g}{}{}, {:.2f} s)\n", shownText(path, 256), shownText(config.walls[i].name, 64),
                       drawn[k].second.width, drawn[k].second.height, b.scene.glyphs.size(), at.x, at.y, at.z,
                       stereo ? fmt::format(", stereo {}", stereoModeName(config.stereo.mode)) : std::string(),
                       ranks > 1 ? fmt::format(", rank {}", rank) : std::string(), seconds);
            ++k;
        }
    }
    if (behind > 0)
        note("wall: {} frame{} had a head position on or behind a wall and kept the last one in front of them all\n", behind,
             behind == 1 ? "" : "s");
    if (in.receiver && in.receiver->ignored() > 0)
        note("wall: {} of {} UDP datagrams were not head positions (expected \"X Y Z\")\n", in.receiver->ignored(), in.receiver->received());
}

}  // namespace

void addWallCommand(CLI::App& app) {
    auto o = std::make_shared<WallOptions>();
    CLI::App* cmd = app.add_subcommand(
        "wall", "Render the scene on display walls (a CAVE): one PNG per wall of a configuration file, each through the frustum of the "
                "wall as the head sees it (CPU renderer); under mpirun, one rank per wall with the head broadcast and frames locked");
    addSceneOptions(*cmd, o->scene);
    // Each wall's frustum and pixels come from the configuration and the head: the camera and image
    // flags would be ignored, so they are not taken.
    for (const char* flag : {"--azimuth", "--elevation", "--zoom", "--perspective", "--fov", "--target", "--width", "--height"})
        cmd->remove_option(cmd->get_option(flag));
    cmd->add_option("--config", o->config,
                    "FILE.json: the walls (corners in room coordinates, pixels), the head, room_to_world, stereo (README: Display walls)")
        ->required()
        ->check(nonEmpty("a configuration file"));
    cmd->add_option("-o,--out", o->prefix, "PREFIX: writes PREFIX-NAME.png for each wall NAME (several frames: PREFIX-NAME_000.png ...)")
        ->capture_default_str()
        ->check(nonEmpty("an output prefix"));
    CLI::Option* head = cmd->add_option("--head", o->head, "X,Y,Z: the head in room coordinates (default: the configuration's)")
                            ->delimiter(',')
                            ->expected(3)
                            ->check(numberIn(rules::kRoom));
    CLI::Option* file = cmd->add_option("--head-file", o->headFile, "FILE: head positions, one frame each (lines \"X Y Z\"; README: Display walls)")
                            ->check(nonEmpty("a head position file"));
    CLI::Option* udp = cmd->add_option("--head-udp", o->headUdp, "PORT: head positions from a tracker, UDP datagrams \"X Y Z\"; each frame takes the newest")
                           ->check(numberIn({0, 65535, true}));
    cmd->add_option("--head-udp-address", o->headUdpAddress,
                    "With --head-udp: the IPv4 address to listen on (default 127.0.0.1, this machine only; 0.0.0.0 every interface)")
        ->capture_default_str()
        ->needs(udp)
        ->check(nonEmpty("an IPv4 address"));
    cmd->add_option("--frames", o->frames, "With --head-udp: frames to draw")->capture_default_str()->check(numberIn({1, 100000, true}));
    CLI::Option* wait = cmd->add_option("--head-wait", o->headWait, "With --head-udp: seconds to wait for the first position")
                            ->capture_default_str()
                            ->check(numberIn({0.0, 3600.0}));
    cmd->add_option("--state", o->state,
                    "FILE.json: draw the state of a viewer driving the walls (its mapping, selection, preferences and camera as the "
                    "world's navigation), as `view --walls CONFIG --wall-frames DIR` writes it each frame (docs/viewer.md)")
        ->check(nonEmpty("a state file"));
    head->excludes(file)->excludes(udp);
    file->excludes(head)->excludes(udp);
    udp->excludes(head)->excludes(file);
    wait->needs(udp);
    cmd->callback([o, udp, cmd] {
        refuseIgnoredSceneFlags(*cmd, o->scene, SceneUse::Picture);
        if (o->frames > 1 && udp->count() == 0) throw InputError("--frames: goes with --head-udp (a head file has a frame per line)");
        WallInputs in = readWallInputs(*o, udp->count() > 0);
        in.frames = fromRoot(in.frames);  // rank 0's (it read the file)
        drawWallFrames(*o, in);
    });
}

}  // namespace vol::cli
