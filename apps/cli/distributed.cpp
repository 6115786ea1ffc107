#include "distributed.h"

#include "commands.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>
#include <new>

#include "vol/base/assert.h"
#include "vol/base/error.h"
#include "vol/base/text.h"
#ifdef VOL_HAVE_MPI
#include "vol/dist/icet_compositor.h"
#include "vol/dist/session.h"
#endif
#include "vol/backend/backend.h"

namespace vol::cli {

#ifdef VOL_HAVE_MPI
dist::Session* mpiSession() { return dist::Session::current(); }
int mpiRank() { return mpiSession() ? mpiSession()->rank() : 0; }
int mpiSize() { return mpiSession() ? mpiSession()->size() : 1; }
#else
dist::Session* mpiSession() { return nullptr; }
int mpiRank() { return 0; }
int mpiSize() { return 1; }
#endif

void broadcastFromRoot([[maybe_unused]] void* data, [[maybe_unused]] std::size_t bytes) {
#ifdef VOL_HAVE_MPI
    if (dist::Session* s = mpiSession()) {
        std::vector<char> buffer(static_cast<const char*>(data), static_cast<const char*>(data) + bytes);
        s->broadcast(buffer);
        std::memcpy(data, buffer.data(), bytes);
    }
#endif
}

void broadcastText([[maybe_unused]] std::string& text) {
#ifdef VOL_HAVE_MPI
    if (dist::Session* s = mpiSession()) s->broadcast(text);
#endif
}

void frameLock() {
#ifdef VOL_HAVE_MPI
    if (dist::Session* s = mpiSession()) s->barrier();
#endif
}

int exitCodeOf(const std::exception_ptr& e) {
    try {
        std::rethrow_exception(e);
    } catch (const PeerFailed& p) {
        return p.code;
    } catch (const InputError&) {
        return 2;
    } catch (const std::bad_alloc&) {
        return 3;
    } catch (...) {
        return 4;
    }
}

void together(const std::function<void()>& f) {
    std::exception_ptr error;
    try {
        f();
    } catch (...) {
        error = std::current_exception();
    }
#ifdef VOL_HAVE_MPI
    if (dist::Session* s = mpiSession()) {
        const std::vector<double> failed = s->gather(error ? static_cast<double>(exitCodeOf(error)) : 0.0);
        int first = -1;
        for (std::size_t r = 0; r < failed.size() && first < 0; ++r)
            if (failed[r] != 0.0) first = static_cast<int>(r);
        if (first < 0) return;
        const int code = static_cast<int>(failed[static_cast<std::size_t>(first)]);
        if (first == s->rank()) {
            if (first == 0) std::rethrow_exception(error);  // main prints it
            // main prints only rank 0's input errors (every rank meets the same ones); this one is this rank's own
            try {
                std::rethrow_exception(error);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "volumetrics (rank %d): error: %s\n", first, shownText(e.what(), 2000).c_str());
            } catch (...) {
                std::fprintf(stderr, "volumetrics (rank %d): error: an unexpected failure\n", first);
            }
        }
        throw PeerFailed(code);
    }
#endif
    if (error) std::rethrow_exception(error);
}

void requireOneProcess(const std::string& command) {
    if (mpiSize() > 1)
        throw InputError(fmt::format("{}: runs in one process, not on {} MPI ranks (run it without mpirun; under mpirun, render, bench and "
                                     "wall draw across the ranks, and view --walls CONFIG drives display walls)",
                                     command, mpiSize()));
}

CLI::Option* addCompositeOption(CLI::App& cmd, std::string& value) {
    return cmd.add_option("--composite", value,
                          "Under mpirun: what the ranks' pictures travel as, float (exact) or rgba8 (a quarter of the traffic, each part rounded)")
        ->capture_default_str()
        ->check(oneOf({"float", "rgba8"}));
}

void requireMpiFor(const CLI::Option* option) {
    if (option->count() > 0 && !mpiSession())
        throw InputError(fmt::format("--composite {}: goes with mpirun (sort-last across ranks); this process runs alone", option->as<std::string>()));
}

#ifdef VOL_HAVE_MPI

SortLastRenderer::SortLastRenderer(dist::Session& session, FrameBackend& backend, bool rgba8)
    : session_(session), backend_(backend),
      compositor_(std::make_unique<dist::IceTCompositor>(session, rgba8 ? dist::CompositeFormat::Rgba8 : dist::CompositeFormat::Float)) {}

SortLastRenderer::~SortLastRenderer() = default;

RgbaImage SortLastRenderer::render(const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height,
                                   const PartOptions& options) {
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
    const auto start = Clock::now();
    timing_ = {};
    // The split depends on the glyphs' places only: made again when the glyph table changes.
    const std::uint64_t hash = scene.type && !scene.glyphs.empty() ? resources.table(scene).hash : 0;
    if (!split_ || hash != splitHash_) {
        split_ = splitScene(scene, resources, session_.size());
        splitHash_ = hash;
    }
    const KdSplit& split = *split_;
    timing_.splitS = since(start);
    const auto drawStart = Clock::now();
    buildPartFrame(frame_, scene, camera, resources, width, height, split, session_.rank(), options);
    backend_.renderPremultiplied(frame_, part_);
    VOL_ASSERT(part_.width == width && part_.height == height, "SortLastRenderer: the backend draws pictures of another size");
    timing_.drawS = since(drawStart);
    timing_.glyphs = split.members[static_cast<std::size_t>(session_.rank())].size();
    timing_.straddling = split.straddling;
    const std::vector<int> order = split.frontToBack(camera);  // part k is rank k's
    // The ranks meet first, so that the compositing time is IceT's and not the wait for the slowest part.
    const auto waitStart = Clock::now();
    session_.barrier();
    timing_.waitS = since(waitStart);
    compositor_->composite(part_, order, composite_);
    timing_.compositeS = compositor_->lastSeconds();
    RgbaImage image;
    if (session_.root()) {
        const auto overlayStart = Clock::now();
        if (options.grid) drawOverlay(scene, camera, resources, composite_);
        image = composite_.imageOver(backdropOf(scene.prefs).colour);  // over the picture's background
        timing_.overlayS = since(overlayStart);
    }
    timing_.frameS = since(start);
    return image;
}

#endif

}  // namespace vol::cli
