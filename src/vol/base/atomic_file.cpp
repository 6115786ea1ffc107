#include "vol/base/atomic_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "vol/base/error.h"

namespace vol {

void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& tmpPath)>& write) {
    std::filesystem::path tmp = path;
    tmp += fmt::format(".tmp-{}", static_cast<long>(::getpid()));
    try {
        write(tmp);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        int err = errno;
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw InputError(fmt::format("{}: cannot write: {}", path.string(), std::strerror(err)));
    }
}

void writeBytesAtomically(const std::filesystem::path& path, std::span<const char> bytes) {
    writeFileAtomically(path, [&](const std::filesystem::path& tmp) {
        std::FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) throw InputError(fmt::format("{}: cannot write: {}", path.string(), std::strerror(errno)));
        bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
        ok = (std::fclose(f) == 0) && ok;
        if (!ok) throw InputError(fmt::format("{}: write failed (disk full?)", path.string()));
    });
}

}  // namespace vol
