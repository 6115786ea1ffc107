#pragma once
// Sort-last compositing with IceT (DESIGN 12), the compositing engine ParaView uses: every rank's
// premultiplied RGBA picture of its part, blended in visibility order (ordered "over", no depth) to
// rank 0. Float colour (the default): the composite equals the one-process picture before it is
// rounded to bytes; RGBA8: a quarter of the traffic, each part rounded to bytes first.
#include <cstdint>
#include <span>
#include <vector>

#include "vol/dist/session.h"
#include "vol/render_cpu/cpu_renderer.h"

namespace vol::dist {

/// What travels between ranks: float RGBA (16 bytes a pixel; the composite is the one-process picture
/// before rounding) or 8-bit premultiplied RGBA (4 bytes: a quarter of the traffic, each part rounded).
enum class CompositeFormat { Float, Rgba8 };

class IceTCompositor {
public:
    explicit IceTCompositor(const Session& session, CompositeFormat format = CompositeFormat::Float);
    ~IceTCompositor();
    IceTCompositor(const IceTCompositor&) = delete;
    IceTCompositor& operator=(const IceTCompositor&) = delete;

    /// Composites every rank's `mine` (all the same size) front to back in `order` (ranks, the front one
    /// first) into `out` on rank 0; other ranks' `out` is left alone. A collective: every rank calls it.
    void composite(const CpuTarget& mine, std::span<const int> order, CpuTarget& out);
    /// Seconds the last composite took on this rank.
    double lastSeconds() const { return seconds_; }
    /// The IceT version (IceT.h).
    static const char* version();

private:
    const Session& session_;
    CompositeFormat format_;
    std::vector<std::uint8_t> bytes_;  // Rgba8: this rank's part, packed
    void* context_ = nullptr;       // IceTContext
    void* communicator_ = nullptr;  // IceTCommunicator
    int width_ = 0, height_ = 0;
    double seconds_ = 0;
};

}  // namespace vol::dist
