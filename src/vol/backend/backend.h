#pragma once
// Drawing backends by name (DESIGN 10, STYLE: ImGui's small backends): every backend draws the same
// frame list (scene/frame/frame_list.h) into a target of its own and gives the picture back. The commands
// choose one by name from this registry ("cpu", "gl" where built with OpenGL, and any a program or test
// registers), so that backend names and build options are spoken of here and in the backends alone.
#include <cctype>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vol/base/image.h"
#include "vol/render_cpu/cpu_renderer.h"
#include "vol/scene/frame/frame_list.h"

namespace vol {

/// The CPU renderer's name: the backend every build has, taken where no other starts.
inline constexpr std::string_view kReferenceBackend = "cpu";
/// The name that asks for makeAutoBackend().
inline constexpr std::string_view kAutoBackend = "auto";

class FrameBackend {
public:
    virtual ~FrameBackend() = default;
    /// The registry's name ("cpu", "gl").
    virtual std::string_view name() const = 0;
    /// What draws, for tables: "CPU renderer (AMD EPYC)", "OpenGL: llvmpipe (LLVM 15.0.6, 256 bits)".
    virtual std::string title() const = 0;
    /// The same, short, for one line of output: "cpu", "gl: llvmpipe (LLVM 15.0.6, 256 bits)".
    virtual std::string tag() const = 0;
    /// Whether the backend samples volumes in its shaders (FrameOptions::volumeSlicing asked of it).
    virtual bool slicesVolumes() const { return false; }
    /// Whether it runs on the processor as a software rasterizer (OpenGL on Mesa llvmpipe): slower than
    /// the CPU renderer, which `auto` then prefers.
    virtual bool emulated() const { return false; }
    /// Draws a frame list into the backend's target (of the size it was made with), finished: what a
    /// frame costs, for benchmarks.
    virtual void draw(const FrameList& frame) = 0;
    /// Draws a frame list and reads its picture back (8-bit RGBA, opaque).
    virtual RgbaImage render(const FrameList& frame) = 0;
    /// Draws a frame list over transparent black and reads it back as premultiplied float RGBA (what
    /// sort-last rendering composites); `out` is resized to the backend's size.
    virtual void renderPremultiplied(const FrameList& frame, CpuTarget& out) = 0;
    /// The same as drawn over a transparent target: premultiplied 8-bit RGBA, alpha kept (the glyph
    /// layer of a vector picture, export/vector_picture.h, which puts the lines under it).
    virtual RgbaImage renderLayer(const FrameList& frame) = 0;
};

struct BackendEntry {
    std::string name;
    std::string description;  // for --help and messages
    /// A backend drawing width x height pictures; nullptr with `why` set where it cannot start here (no
    /// OpenGL context). @throws std::runtime_error on other failures
    std::function<std::unique_ptr<FrameBackend>(int width, int height, std::string& why)> make;
    /// Memory per pixel of one picture it draws (its target and the picture read back), for the
    /// estimate made before it starts (measured with /usr/bin/time on a 5000x5000 render: the CPU
    /// renderer's float target and 8-bit picture, about 20 bytes; OpenGL's framebuffers, read-back and
    /// picture, about 40 on Mesa).
    double pictureBytesPerPixel = 20.0;
};

/// The backends this program has, built in ones first (a copy: another thread may register one meanwhile).
std::vector<BackendEntry> backends();
/// The entry of a name, or nullptr (it stays where it is while others register; one registered again under its name changes it).
const BackendEntry* findBackend(std::string_view name);
/// "cpu, gl": the names, for messages.
std::string backendNames();
/// The names a --backend flag takes: every registered backend's, those this build left out (makeBackend
/// says why), and kAutoBackend.
std::vector<std::string> backendChoices();
/// The --backend flag's help: every choice with its description.
std::string backendHelp();
/// pictureBytesPerPixel of a backend, of the largest for kAutoBackend; 0 for an unknown name.
double pictureBytesPerPixel(std::string_view name);
/// Adds a backend (a program's own, or a test's); a name given twice replaces the first.
void registerBackend(BackendEntry entry);
/// The backend of a name drawing width x height pictures; nullptr with `why` set when the name is
/// unknown (or names a backend this build left out: findBackend is then nullptr too) or the backend
/// cannot start here.
std::unique_ptr<FrameBackend> makeBackend(std::string_view name, int width, int height, std::string& why);
/// `auto`: the first backend other than cpu that starts here and is not emulated (or, with
/// `shaderSlicing`, the first that samples volumes in its shaders, emulated or not), else cpu; `why`
/// says why cpu was taken when another was there.
std::unique_ptr<FrameBackend> makeAutoBackend(int width, int height, bool shaderSlicing, std::string& why);
/// The processor's model name (/proc/cpuinfo), for figures: "AMD EPYC"; "unknown CPU" where not found.
std::string processorName();
/// Whether an OpenGL renderer string names a software rasterizer (llvmpipe, softpipe, swrast, ...).
inline bool softwareRasterizer(std::string_view glRenderer) {
    std::string s(glRenderer);
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "software rasterizer", "swiftshader"})
        if (s.find(name) != std::string::npos) return true;
    return false;
}

}  // namespace vol
