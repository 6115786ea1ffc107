#include "vol/base/atomic_file.h"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "vol/base/error.h"
#include "vol/base/interrupt.h"
#include "vol/base/output_path.h"

namespace vol {

namespace {
// The permissions a newly created file gets (0666 less the umask), read once.
mode_t newFileMode() {
    static const mode_t mode = [] {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        return static_cast<mode_t>(0666 & ~mask);
    }();
    return mode;
}
}  // namespace

void writeFileAtomically(const std::filesystem::path& requested,
                         const std::function<void(const std::filesystem::path& tmpPath)>& write) {
    checkOutputPath(requested);
    // Through a symbolic link to its target, beside which the temporary is made (same file system).
    const std::filesystem::path path = resolvedOutputPath(requested);
    // A fresh name no one else holds (mkstemp: O_CREAT | O_EXCL, so never a link someone planted).
    std::string name = path.string() + ".tmp-XXXXXX";
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw InputError(fmt::format("{}: cannot write: {}", path.string(), std::strerror(errno)));
    // A file replaced keeps its permissions (a private file stays private); a new one gets 0666 less the umask.
    struct stat old {};
    ::fchmod(fd, ::stat(path.c_str(), &old) == 0 ? static_cast<mode_t>(old.st_mode & 0777) : newFileMode());
    ::close(fd);
    const std::filesystem::path tmp = name;
    const int slot = rememberTemporaryFile(name);  // removed if a signal ends the process meanwhile
    const auto discard = [&] {
        ::unlink(name.c_str());
        forgetTemporaryFile(slot);
    };
    try {
        write(tmp);
        checkOutputPath(path);  // again: the target may have changed while the output was made
    } catch (...) {
        discard();
        throw;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        discard();
        throw InputError(fmt::format("{}: cannot write: {}", path.string(), std::strerror(err)));
    }
    forgetTemporaryFile(slot);
}

void writeBytesAtomically(const std::filesystem::path& path, std::span<const char> bytes) {
    writeFileAtomically(path, [&](const std::filesystem::path& tmp) {
        std::FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) throw InputError(fmt::format("{}: cannot write: {}", path.string(), std::strerror(errno)));
        errno = 0;
        bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() && std::fflush(f) == 0;
        int err = errno;
        if (std::fclose(f) != 0 && ok) ok = false, err = errno;
        if (!ok) throw WriteError(fmt::format("{}: write failed: {}", path.string(), err ? std::strerror(err) : "an I/O error"));
    });
}

}  // namespace vol
