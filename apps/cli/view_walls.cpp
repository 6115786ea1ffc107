#include "view_walls.h"

#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <memory>
#include <optional>

#include "app.h"
#include "distributed.h"
#include "remote_link.h"
#include "vol/base/atomic_file.h"
#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/base/standard_streams.h"
#include "vol/base/text.h"
#include "vol/io/png.h"
#include "wall_draw.h"
#include "wall_state.h"

namespace vol::cli {

namespace {

constexpr const char* kEnd = "end ";  // rank 0's last broadcast: "end STATUS"

int wallRank(std::size_t wall, int ranks) { return 1 + static_cast<int>(wall % static_cast<std::size_t>(ranks - 1)); }

std::filesystem::path framePicture(const std::string& dir, const std::string& name, std::uint64_t frame) {
    return std::filesystem::path(dir) / fmt::format("{}-{:05d}.png", name, frame);
}

// Rank 0's side of each frame: the state broadcast, the frame lock, the state written.
class Master {
public:
    Master(const DisplayConfig& config, const std::string& framesDir) : config_(config), framesDir_(framesDir) {}

    bool frame(const viewer::App& app) {
        if (ended_) return false;
        try {
            WallState s;
            s.frame = frames_;
            s.view = viewer::currentState(app);
            s.home = app.home();
            s.head = config_.head;
            s.prefs = wallPreferencesOf(app.appliedSettings().prefs);
            std::string text = wallStateToJson(s);
            broadcastText(text);
            together([] {});  // the frame lock: every wall of this frame drawn
            together([&] {
                if (!framesDir_.empty()) {
                    const auto path = std::filesystem::path(framesDir_) / fmt::format("state-{:05d}.json", s.frame);
                    checkOutputPath(path, "--wall-frames");
                    writeBytesAtomically(path, std::span<const char>(text.data(), text.size()));
                }
            });
            ++frames_;
            return true;
        } catch (...) {
            error_ = std::current_exception();  // the others met it too (together): nothing more is sent
            ended_ = true;
            return false;
        }
    }

    /// The viewer ended with `status`: the walls' ranks are told, unless a frame's failure ended them already.
    void end(int status) {
        if (ended_) return;
        ended_ = true;
        std::string text = fmt::format("{}{}", kEnd, status);
        broadcastText(text);
    }
    void rethrowFailure() const {
        if (error_) std::rethrow_exception(error_);
    }
    std::uint64_t frames() const { return frames_; }

private:
    const DisplayConfig& config_;
    std::string framesDir_;
    std::uint64_t frames_ = 0;
    bool ended_ = false;
    std::exception_ptr error_;
};

}  // namespace

void ViewWalls::prepare() {
    const int ranks = mpiSize();
    config_ = readDisplayConfig(configPath_);
    checkWallSizes(config_, configPath_);
    checkHeadFacesWalls(config_, config_.head, fmt::format("--walls {}", shownText(configPath_, 256)));
    if (!framesDir_.empty()) checkOutputDirectory(framesDir_, "--wall-frames");
    if (ranks < 2)
        throw InputError(fmt::format("--walls {}: runs under mpirun with 2 ranks or more (rank 0 the viewer, the others the walls), "
                                     "not {}; e.g. mpirun -np {} volumetrics view --walls {}",
                                     shownText(configPath_, 256), ranks == 1 && mpiSession() ? "1 rank" : "one process",
                                     config_.walls.size() + 1, shownText(configPath_, 256)));
    // This rank's walls are all held at once (the frame lock), and one float target at a time.
    double held = 0, target = 0;
    for (std::size_t i = 0; i < config_.walls.size(); ++i) {
        if (wallRank(i, ranks) != mpiRank()) continue;
        const double pixels = static_cast<double>(config_.walls[i].width) * config_.walls[i].height;
        held += heldPictureBytes(pixels, config_.stereo.mode);
        target = std::max(target, pixels * 16.0);
    }
    if (held > 0) requirePictureMemory(held + target, "the walls of this rank");
}

int ViewWalls::lead(viewer::ViewerOptions v) {
    const int ranks = mpiSize();
    const std::size_t walls = config_.walls.size();
    note("view: {} wall{} of {} on rank{} 1 to {}{}\n", walls, walls == 1 ? "" : "s", shownText(configPath_, 256), ranks > 2 ? "s" : "", ranks - 1,
         static_cast<std::size_t>(ranks - 1) > walls ? fmt::format(" (ranks {} to {} have none)", walls + 1, ranks - 1) : std::string());
    Master master(config_, framesDir_);
    v.onFrame = [&master](const viewer::App& app) { return master.frame(app); };
    int status = 0;
    try {
        status = viewer::runViewer(v);
    } catch (...) {
        master.end(exitCodeOf(std::current_exception()));
        throw;
    }
    master.rethrowFailure();
    master.end(status);
    note("view: {} frame{} drawn on the walls{}\n", master.frames(), master.frames() == 1 ? "" : "s",
         framesDir_.empty() ? std::string() : fmt::format(", written to {}", shownText(framesDir_, 256)));
    return status;
}

int ViewWalls::follow(const SceneOptions& options, BuiltScene& b) {
    const int rank = mpiRank(), ranks = mpiSize();
    std::vector<std::size_t> mine;
    for (std::size_t i = 0; i < config_.walls.size(); ++i)
        if (wallRank(i, ranks) == rank) mine.push_back(i);
    std::vector<RgbaImage> drawn(mine.size());
    std::optional<WallState> last;
    std::unique_ptr<GlyphResources> resources;
    for (;;) {
        std::string text;
        broadcastText(text);
        if (text.rfind(kEnd, 0) == 0) {
            const int status = std::atoi(text.c_str() + std::char_traits<char>::length(kEnd));
            if (status != 0) throw PeerFailed(status);  // rank 0 said why
            return 0;
        }
        WallState s;
        together([&] {
            s = parseWallState(text, "view --walls: rank 0's state");
            if (!last || !last->sameScene(s)) {
                applyWallState(b, options, s, "view --walls");
                resources = std::make_unique<GlyphResources>(b.scene.prefs.resolution, b.scene.prefs.templateLevels);
                last.reset();
            }
            if (!last || !last->samePicture(s)) {
                const Navigation n = navigationOf(s);
                for (std::size_t k = 0; k < mine.size(); ++k) {
                    const Wall& w = config_.walls[mine[k]];
                    drawn[k] = drawWallPicture(b, *resources, config_, w, s.head, n, fmt::format("wall {}: frame {}", shownText(w.name, 64), s.frame));
                }
            }
            last = s;
        });  // the frame lock: every wall of this frame drawn before any is written
        together([&] {
            if (framesDir_.empty()) return;
            for (std::size_t k = 0; k < mine.size(); ++k) {
                const auto path = framePicture(framesDir_, config_.walls[mine[k]].name, s.frame);
                checkOutputPath(path, "--wall-frames");
                writePng(path, drawn[k]);
            }
        });
    }
}

}  // namespace vol::cli
