#include "vol/backend/backend.h"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <mutex>

namespace vol {

namespace detail {
BackendEntry cpuBackendEntry();
#ifdef VOL_HAVE_GL
BackendEntry glBackendEntry();
#endif
}  // namespace detail

namespace {
// Backends this source has that this build left out, and why.
struct Absent {
    const char* name;
    const char* why;
};
constexpr Absent kAbsent[] = {
#ifndef VOL_HAVE_GL
    {"gl", "this volumetrics was built without OpenGL (VOL_BUILD_GL=OFF)"},
#endif
    {nullptr, nullptr}};

std::mutex& registryMutex() {
    static std::mutex m;
    return m;
}
// A deque: registering one more leaves the entries findBackend gave out where they are.
std::deque<BackendEntry>& entries() {
    static std::deque<BackendEntry> list = [] {
        std::deque<BackendEntry> l{detail::cpuBackendEntry()};
#ifdef VOL_HAVE_GL
        l.push_back(detail::glBackendEntry());
#endif
        return l;
    }();
    return list;
}
}  // namespace

std::vector<BackendEntry> backends() {
    std::lock_guard lock(registryMutex());
    return {entries().begin(), entries().end()};
}

const BackendEntry* findBackend(std::string_view name) {
    std::lock_guard lock(registryMutex());
    for (const BackendEntry& e : entries())
        if (e.name == name) return &e;
    return nullptr;
}

std::vector<std::string> backendChoices() {
    std::vector<std::string> names;
    for (const BackendEntry& e : backends()) names.push_back(e.name);
    for (const Absent& a : kAbsent)
        if (a.name && !findBackend(a.name)) names.emplace_back(a.name);
    names.emplace_back(kAutoBackend);
    return names;
}

std::string backendHelp() {
    std::string s;
    for (const BackendEntry& e : backends()) s += fmt::format("{}{} ({})", s.empty() ? "" : ", ", e.name, e.description);
    for (const Absent& a : kAbsent)
        if (a.name && !findBackend(a.name)) s += fmt::format(", {} (not in this build)", a.name);
    return s + fmt::format(" or {} (another backend where it runs on a GPU, else {})", kAutoBackend, kReferenceBackend);
}

double pictureBytesPerPixel(std::string_view name) {
    double bytes = 0.0;
    for (const BackendEntry& e : backends())
        if (e.name == name || name == kAutoBackend) bytes = std::max(bytes, e.pictureBytesPerPixel);
    return bytes;
}

std::string backendNames() {
    std::lock_guard lock(registryMutex());
    std::string s;
    for (const BackendEntry& e : entries()) s += (s.empty() ? "" : ", ") + e.name;
    return s;
}

void registerBackend(BackendEntry entry) {
    std::lock_guard lock(registryMutex());
    for (BackendEntry& e : entries())
        if (e.name == entry.name) {
            e = std::move(entry);
            return;
        }
    entries().push_back(std::move(entry));
}

std::unique_ptr<FrameBackend> makeBackend(std::string_view name, int width, int height, std::string& why) {
    std::function<std::unique_ptr<FrameBackend>(int, int, std::string&)> make;
    {
        std::lock_guard lock(registryMutex());
        for (const BackendEntry& e : entries())
            if (e.name == name) make = e.make;
    }
    if (!make) {
        for (const Absent& a : kAbsent)
            if (a.name && a.name == name) {
                why = a.why;
                return nullptr;
            }
        why = "no backend named " + std::string(name) + " in this volumetrics (backends: " + backendNames() + ")";
        return nullptr;
    }
    return make(width, height, why);
}

std::unique_ptr<FrameBackend> makeAutoBackend(int width, int height, bool shaderSlicing, std::string& why) {
    std::vector<std::string> others;
    for (const BackendEntry& e : backends())
        if (e.name != kReferenceBackend) others.push_back(e.name);
    for (const std::string& name : others) {
        std::string failed;
        auto b = makeBackend(name, width, height, failed);
        if (!b) {
            why += (why.empty() ? "" : "; ") + name + ": " + failed;
            continue;
        }
        if (shaderSlicing ? b->slicesVolumes() : !b->emulated()) return b;
        why += (why.empty() ? "" : "; ") + b->tag() + (b->emulated() ? " is a software rasterizer, slower than the CPU renderer" : " does not slice volumes in shaders");
    }
    return makeBackend(kReferenceBackend, width, height, why);
}


}  // namespace vol
