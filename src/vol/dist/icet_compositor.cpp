#include "vol/dist/icet_compositor.h"

#include <IceT.h>
#include <IceTMPI.h>
#include <fmt/format.h>
#include <mpi.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace vol::dist {

namespace {

void check(const char* what) {
    const IceTEnum e = icetGetError();
    if (e != ICET_NO_ERROR) throw std::runtime_error(fmt::format("IceT: {} failed (error 0x{:x})", what, static_cast<unsigned>(e)));
}

}  // namespace

IceTCompositor::IceTCompositor(const Session& session, CompositeFormat format) : session_(session), format_(format) {
    IceTCommunicator comm = icetCreateMPICommunicator(MPI_COMM_WORLD);
    communicator_ = comm;
    IceTContext context = icetCreateContext(comm);
    context_ = context;
    icetDiagnostics(ICET_DIAG_ERRORS | ICET_DIAG_ROOT_NODE);
    icetCompositeMode(ICET_COMPOSITE_MODE_BLEND);
    icetSetColorFormat(format == CompositeFormat::Float ? ICET_IMAGE_COLOR_RGBA_FLOAT : ICET_IMAGE_COLOR_RGBA_UBYTE);
    icetSetDepthFormat(ICET_IMAGE_DEPTH_NONE);
    icetStrategy(ICET_STRATEGY_REDUCE);
    icetSingleImageStrategy(ICET_SINGLE_IMAGE_STRATEGY_AUTOMATIC);
    icetEnable(ICET_ORDERED_COMPOSITE);
    icetDisable(ICET_CORRECT_COLORED_BACKGROUND);
    check("setting up the context");
}

IceTCompositor::~IceTCompositor() {
    icetDestroyContext(static_cast<IceTContext>(context_));
    icetDestroyMPICommunicator(static_cast<IceTCommunicator>(communicator_));
}

const char* IceTCompositor::version() { return ICET_VERSION; }

void IceTCompositor::composite(const CpuTarget& mine, std::span<const int> order, CpuTarget& out) {
    if (order.size() != static_cast<std::size_t>(session_.size()))
        throw std::logic_error("IceTCompositor::composite: the order must list every rank once");
    const auto start = std::chrono::steady_clock::now();
    icetSetContext(static_cast<IceTContext>(context_));
    if (mine.width != width_ || mine.height != height_) {
        icetResetTiles();
        icetAddTile(0, 0, mine.width, mine.height, 0);  // one tile, displayed by rank 0
        width_ = mine.width, height_ = mine.height;
        check("defining the tile");
    }
    const std::vector<IceTInt> ranks(order.begin(), order.end());
    icetCompositeOrder(ranks.data());
    const IceTFloat background[4] = {0, 0, 0, 0};
    const void* colour = mine.pixels.data();
    if (format_ == CompositeFormat::Rgba8) {
        bytes_.resize(mine.pixels.size() * 4);
        const float* src = &mine.pixels[0].x;
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, bytes_.size(), 1 << 16), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                const float v = src[i] > 0.0f ? (src[i] < 1.0f ? src[i] : 1.0f) : 0.0f;  // NaN: 0
                bytes_[i] = static_cast<std::uint8_t>(v * 255.0f + 0.5f);
            }
        });
        colour = bytes_.data();
    }
    const IceTImage image = icetCompositeImage(colour, nullptr, nullptr, nullptr, nullptr, background);
    check("compositing");
    if (session_.root()) {
        if (icetImageGetWidth(image) != width_ || icetImageGetHeight(image) != height_)
            throw std::runtime_error("IceT: the composite is not the size of the tile");
        out.resize(width_, height_);
        if (format_ == CompositeFormat::Float) {
            std::memcpy(out.pixels.data(), icetImageGetColorcf(image), out.pixels.size() * sizeof(glm::vec4));
        } else {
            const IceTUByte* c = icetImageGetColorcub(image);
            float* dst = &out.pixels[0].x;
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.pixels.size() * 4, 1 << 16), [&](const tbb::blocked_range<std::size_t>& r) {
                for (std::size_t i = r.begin(); i != r.end(); ++i) dst[i] = static_cast<float>(c[i]) * (1.0f / 255.0f);
            });
        }
    }
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace vol::dist
