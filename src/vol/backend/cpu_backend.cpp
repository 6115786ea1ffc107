// The CPU renderer as a backend (render_cpu/cpu_renderer.h): the deterministic reference.
#include <fstream>

#include "vol/backend/backend.h"
#include "vol/render_cpu/cpu_renderer.h"

namespace vol {

std::string processorName() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

namespace {

class CpuBackend final : public FrameBackend {
public:
    CpuBackend(int w, int h) : target_(w, h), image_(w, h) {}
    std::string_view name() const override { return kReferenceBackend; }
    std::string title() const override { return "CPU renderer (" + processorName() + ")"; }
    std::string tag() const override { return "cpu"; }
    void draw(const FrameList& frame) override {
        target_.clear();
        vol::draw(frame, target_, image_);
    }
    RgbaImage render(const FrameList& frame) override {
        draw(frame);
        return image_;
    }
    void renderPremultiplied(const FrameList& frame, CpuTarget& out) override {
        out.resize(target_.width, target_.height);
        vol::draw(frame, out);
    }
    RgbaImage renderLayer(const FrameList& frame) override {
        target_.clear();
        vol::draw(frame, target_, image_, false);
        return image_;
    }

private:
    CpuTarget target_;  // made first: a frame list built after it counts it as held (its memory estimates)
    RgbaImage image_;
};

}  // namespace

namespace detail {
BackendEntry cpuBackendEntry() {
    return {std::string(kReferenceBackend), "the CPU renderer, the deterministic reference",
            [](int w, int h, std::string&) -> std::unique_ptr<FrameBackend> { return std::make_unique<CpuBackend>(w, h); },
            20.0};  // the float target and the 8-bit picture
}
}  // namespace detail

}  // namespace vol
