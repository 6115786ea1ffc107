#pragma once
// The CLI under mpirun (DESIGN 12): render and bench draw sort-last across the ranks (each rank its
// k-d part of the glyphs, IceT compositing to rank 0, which writes); wall gives each rank its walls.
// Without an MPI launcher (or built without MPI) every command runs as one process.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "vol/base/image.h"
#include "vol/render_cpu/sort_last.h"

namespace vol::dist {
class Session;
class IceTCompositor;
}  // namespace vol::dist
namespace vol {
class FrameBackend;
}  // namespace vol

namespace vol::cli {

/// The MPI session of this process (started in main when launched by mpirun), or nullptr.
dist::Session* mpiSession();
/// This rank and the number of ranks (0 and 1 without MPI).
int mpiRank();
int mpiSize();

/// A rank that stops because another rank failed (that one printed why): main exits with `code`, silently.
struct PeerFailed : std::exception {
    int code = 2;
    explicit PeerFailed(int c) : code(c) {}
    const char* what() const noexcept override { return "another rank failed"; }
};

/// The exit status main gives an exception (2 input, 3 memory, 4 other).
int exitCodeOf(const std::exception_ptr& e);

/// Runs `f` on every rank; when it throws on any, the lowest such rank rethrows its exception (and
/// prints it), the others throw PeerFailed. Without MPI, just runs `f`. A collective under MPI.
void together(const std::function<void()>& f);

/// Rank 0's bytes on every rank (a broadcast; nothing without MPI). A collective under MPI.
void broadcastFromRoot(void* data, std::size_t bytes);
/// Rank 0's value (a head position, a frame count) on every rank.
template <class T>
T fromRoot(T value) {
    broadcastFromRoot(&value, sizeof value);
    return value;
}
/// Rank 0's text on every rank (a broadcast; nothing without MPI). A collective under MPI.
void broadcastText(std::string& text);
/// Waits until every rank has come here (a barrier; nothing without MPI).
void frameLock();

/// Refuses to run a command with more than one rank: `command` runs in one process.
void requireOneProcess(const std::string& command);

/// --composite float|rgba8 (render and bench under mpirun). The returned option is checked by
/// requireMpiFor: given without mpirun it would change nothing, so it is refused.
CLI::Option* addCompositeOption(CLI::App& cmd, std::string& value);
void requireMpiFor(const CLI::Option* option);

#ifdef VOL_HAVE_MPI
/// Sort-last rendering across the ranks: each frame splits the glyphs (scene/frame/kd_split.h), draws this
/// rank's part with a backend of the registry (backend/backend.h: its renderPremultiplied), composites with IceT
/// front to back to rank 0, which draws the overlay (CPU renderer).
class SortLastRenderer {
public:
    /// backend: draws this rank's parts, at the pictures' size; rgba8: the parts travel as 8-bit RGBA
    /// (dist::CompositeFormat::Rgba8), else float.
    SortLastRenderer(dist::Session& session, FrameBackend& backend, bool rgba8 = false);
    ~SortLastRenderer();

    struct Timing {
        // this rank's: the split, its part, waiting for the other parts, IceT, the overlay and 8-bit image (rank 0), all
        double splitS = 0, drawS = 0, waitS = 0, compositeS = 0, overlayS = 0, frameS = 0;
        std::size_t glyphs = 0;      // this rank's part (straddling glyphs in two parts count in both)
        std::size_t straddling = 0;  // glyphs in two parts or more (the whole split's)
    };
    /// The picture on rank 0 (opaque, over black); an empty image on the others. A collective.
    RgbaImage render(const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height, const PartOptions& options);
    const Timing& last() const { return timing_; }

private:
    dist::Session& session_;
    FrameBackend& backend_;
    FrameList frame_;
    std::unique_ptr<dist::IceTCompositor> compositor_;
    CpuTarget part_, composite_;
    std::optional<KdSplit> split_;
    std::uint64_t splitHash_ = 0;  // GlyphTable::hash of the table split_ was made from
    Timing timing_;
};
#endif

}  // namespace vol::cli
