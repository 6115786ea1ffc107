#include "vol/backend/backend.h"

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
        why = "no backend named " + std::string(name) + " in this volumetrics (backends: " + backendNames() + ")";
        return nullptr;
    }
    return make(width, height, why);
}

std::unique_ptr<FrameBackend> makeAutoBackend(int width, int height, bool shaderSlicing, std::string& why) {
    std::vector<std::string> others;
    for (const BackendEntry& e : backends())
        if (e.name != "cpu") others.push_back(e.name);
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
    return makeBackend("cpu", width, height, why);
}


}  // namespace vol
