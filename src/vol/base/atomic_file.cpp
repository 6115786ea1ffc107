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

AtomicFile::AtomicFile(const std::filesystem::path& requested) {
    checkOutputPath(requested);
    // Through a symbolic link to its target, beside which the temporary is made (same file system).
    path_ = resolvedOutputPath(requested);
    // A fresh name no one else holds (mkstemp: O_CREAT | O_EXCL, so never a link someone planted).
    std::string name = path_.string() + ".tmp-XXXXXX";
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw InputError(fmt::format("{}: cannot write: {}", path_.string(), std::strerror(errno)));
    // Writable while it is written; a file replaced keeps its permissions (a private file stays private,
    // a read-only one read-only), given to the temporary just before the rename; a new file gets 0666
    // less the umask.
    ::fchmod(fd, newFileMode() | S_IWUSR);
    ::close(fd);
    tmp_ = name;
    slot_ = rememberTemporaryFile(name);  // removed if a signal ends the process meanwhile
}

AtomicFile::~AtomicFile() {
    if (done_) return;
    ::unlink(tmp_.c_str());
    forgetTemporaryFile(slot_);
}

void AtomicFile::commit() {
    if (done_) return;
    struct stat old {};
    const mode_t mode = ::stat(path_.c_str(), &old) == 0 ? static_cast<mode_t>(old.st_mode & 0777) : newFileMode();
    checkOutputPath(path_);  // again: the target may have changed while the output was made
    if (::chmod(tmp_.c_str(), mode) != 0) throw WriteError(fmt::format("{}: cannot write: {}", path_.string(), std::strerror(errno)));
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
        throw InputError(fmt::format("{}: cannot write: {}", path_.string(), std::strerror(errno)));
    forgetTemporaryFile(slot_);
    done_ = true;
}

void writeFileAtomically(const std::filesystem::path& requested,
                         const std::function<void(const std::filesystem::path& tmpPath)>& write) {
    AtomicFile file(requested);
    write(file.temporary());
    file.commit();
}

void writeStream(const std::filesystem::path& tmp, const std::filesystem::path& path, const std::function<bool(std::FILE*)>& write) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw InputError(fmt::format("{}: cannot write: {}", path.string(), std::strerror(errno)));
    errno = 0;
    bool written = false;
    try {
        written = write(f);
    } catch (...) {
        std::fclose(f);
        throw;
    }
    const bool flushed = written && std::fflush(f) == 0 && !std::ferror(f);
    int err = errno;
    const bool closed = std::fclose(f) == 0;
    if (written && flushed && closed) return;
    if (flushed && !closed) err = errno;
    // A full disk or a file past ulimit -f: the environment's failure (exit 4).
    throw WriteError(fmt::format("{}: write failed: {}", path.string(), err ? std::strerror(err) : "an I/O error"));
}

void writeBytesAtomically(const std::filesystem::path& path, std::span<const char> bytes) {
    writeFileAtomically(path, [&](const std::filesystem::path& tmp) {
        writeStream(tmp, path, [&](std::FILE* f) { return std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size(); });
    });
}

}  // namespace vol
