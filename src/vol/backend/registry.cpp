#include "vol/backend/backend.h"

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
std::vector<BackendEntry>& entries() {
    static std::vector<BackendEntry> list = [] {
        std::vector<BackendEntry> l{detail::cpuBackendEntry()};
#ifdef VOL_HAVE_GL
        l.push_back(detail::glBackendEntry());
#endif
        return l;
    }();
    return list;
}
}  // namespace

const std::vector<BackendEntry>& backends() {
    std::lock_guard lock(registryMutex());
    return entries();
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
    const BackendEntry* e = findBackend(name);
    if (!e) {
        why = "no backend named " + std::string(name) + " in this volumetrics (backends: " + backendNames() + ")";
        return nullptr;
    }
    return e->make(width, height, why);
}

}  // namespace vol
