#include "vol/base/input_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <vector>

#include "vol/base/error.h"
#include "vol/base/limits.h"
#include "vol/base/text.h"

namespace vol {

namespace {

FileKind kindOf(mode_t mode) {
    if (S_ISREG(mode)) return FileKind::Regular;
    if (S_ISDIR(mode)) return FileKind::Directory;
    if (S_ISFIFO(mode)) return FileKind::Pipe;
    if (S_ISCHR(mode)) return FileKind::CharDevice;
    if (S_ISBLK(mode)) return FileKind::BlockDevice;
    if (S_ISSOCK(mode)) return FileKind::Socket;
    return FileKind::Other;
}

// "a data file" -> "the data file"
std::string definite(std::string_view what) {
    if (what.starts_with("a ")) return "the " + std::string(what.substr(2));
    if (what.starts_with("an ")) return "the " + std::string(what.substr(3));
    return std::string(what);
}

// An input, held open for the process's life: its inode cannot be freed and given to a new file (which
// would then pass for the input), and a renamed input is still known.
struct Registered {
    dev_t device;
    ino_t inode;
    std::string description;
    int fd = -1;
};
std::mutex registryMutex;
std::vector<Registered>& registry() {
    static std::vector<Registered> r;
    return r;
}

}  // namespace

std::string_view describeFileKind(FileKind kind) {
    switch (kind) {
        case FileKind::Missing: return "missing";
        case FileKind::Regular: return "a regular file";
        case FileKind::Directory: return "a directory";
        case FileKind::Pipe: return "a pipe or FIFO";
        case FileKind::CharDevice: return "a character device";
        case FileKind::BlockDevice: return "a block device";
        case FileKind::Socket: return "a socket";
        case FileKind::Other: return "not a regular file";
    }
    return "?";
}

FileKind fileKindOf(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return FileKind::Missing;
    return kindOf(st.st_mode);
}

InputFile InputFile::open(const std::string& path, std::string_view what) {
    if (path.empty()) throw InputError(fmt::format("an empty path, expected {}", what));
    const std::string shown = shownText(path, 256);
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        const int err = errno;
        struct stat link {};
        if (err == ENOENT && ::lstat(path.c_str(), &link) == 0)
            throw InputError(fmt::format("{}: a symbolic link to a file that does not exist, expected {}", shown, what));
        if (err == ENOENT) throw InputError(fmt::format("{}: no such file", shown));
        if (err == ENOTDIR) throw InputError(fmt::format("{}: no such file (a part of the path is not a directory)", shown));
        throw InputError(fmt::format("{}: cannot open: {}", shown, std::strerror(err)));
    }
    const FileKind kind = kindOf(st.st_mode);
    if (kind == FileKind::CharDevice && path.starts_with("/dev/std") && ::isatty(STDIN_FILENO))
        throw InputError(fmt::format("{}: is a terminal, expected {} (pipe the data in, or name a file)", shown, what));
    if (kind != FileKind::Regular && kind != FileKind::Pipe)
        throw InputError(fmt::format("{}: is {}, expected {}", shown, describeFileKind(kind), what));
    // A FIFO is opened without blocking (with no writer, a blocking open would wait for ever); reads
    // then wait in poll() with the timeout.
    const int flags = O_RDONLY | O_CLOEXEC | (kind == FileKind::Pipe ? O_NONBLOCK : 0);
    const int fd = ::open(path.c_str(), flags);
    if (fd < 0) throw InputError(fmt::format("{}: cannot open: {}", shown, std::strerror(errno)));
    struct stat opened {};
    if (::fstat(fd, &opened) != 0 || kindOf(opened.st_mode) != kind) {
        ::close(fd);
        throw InputError(fmt::format("{}: changed while it was being opened", shown));
    }
    if (kind == FileKind::Regular) registerOpenInput(fd, opened.st_dev, opened.st_ino, path, what);
    return InputFile(fd, path, kind, kind == FileKind::Regular ? static_cast<std::uint64_t>(opened.st_size) : 0);
}

InputFile::InputFile(InputFile&& o) noexcept : fd_(o.fd_), path_(std::move(o.path_)), kind_(o.kind_), size_(o.size_) { o.fd_ = -1; }

InputFile& InputFile::operator=(InputFile&& o) noexcept {
    if (this != &o) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = o.fd_, path_ = std::move(o.path_), kind_ = o.kind_, size_ = o.size_;
        o.fd_ = -1;
    }
    return *this;
}

InputFile::~InputFile() {
    if (fd_ >= 0) ::close(fd_);
}

std::size_t InputFile::read(char* buffer, std::size_t n) {
    if (n == 0) return 0;
    const double timeout = resourceLimits().timeoutSeconds;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout > 0 ? timeout : 0.0);
    for (;;) {
        if (kind_ == FileKind::Pipe) {
            // Wait for data or the writers' end first: a FIFO that no writer has opened yet reads as
            // empty at once, but poll() waits for a writer (and reports the end once one has closed it).
            int waitMs = -1;
            if (timeout > 0) {
                const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
                waitMs = left > 0 ? static_cast<int>(std::ceil(left * 1000.0)) : 0;
            }
            pollfd p{fd_, POLLIN, 0};
            const int ready = ::poll(&p, 1, waitMs);
            if (ready < 0 && errno == EINTR) continue;
            if (ready < 0) throw InputError(fmt::format("{}: read error: {}", shownText(path_, 256), std::strerror(errno)));
            if (ready == 0)
                throw InputError(fmt::format("{}: no data for {} s (--timeout); is anything writing to this pipe or FIFO?",
                                             shownText(path_, 256), timeout));
        }
        const ssize_t got = ::read(fd_, buffer, n);
        if (got >= 0) return static_cast<std::size_t>(got);  // a pipe's 0: every writer has closed it
        if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
        throw InputError(fmt::format("{}: read error: {}", shownText(path_, 256), std::strerror(errno)));
    }
}

std::size_t InputFile::readFully(char* buffer, std::size_t n) {
    std::size_t total = 0;
    while (total < n) {
        const std::size_t got = read(buffer + total, n - total);
        if (got == 0) break;
        total += got;
    }
    return total;
}

std::string InputFile::readAll(std::size_t maxBytes, std::string_view limitName) {
    const auto tooLarge = [&] {
        return InputError(fmt::format("{}: larger than {}, the most {} may be", shownText(path_, 256),
                                      formatBytes(static_cast<double>(maxBytes)), limitName));
    };
    if (isRegular() && size_ > maxBytes) throw tooLarge();
    std::string data;
    char chunk[65536];
    for (;;) {
        const std::size_t got = read(chunk, sizeof chunk);
        if (got == 0) break;
        if (data.size() + got > maxBytes) throw tooLarge();
        data.append(chunk, got);
    }
    return data;
}

std::string readSmallInputFile(const std::string& path, std::string_view what, std::size_t maxBytes) {
    InputFile in = InputFile::open(path, what);
    return in.readAll(maxBytes, what);
}

namespace {
constexpr std::size_t kMaxHeldInputs = 256;  // beyond, inputs are still known, not held open
}

void registerOpenInput(int fd, dev_t device, ino_t inode, const std::string& path, std::string_view what) {
    std::lock_guard lock(registryMutex);
    for (const Registered& r : registry())
        if (r.device == device && r.inode == inode) return;
    const int held = fd >= 0 && registry().size() < kMaxHeldInputs ? ::fcntl(fd, F_DUPFD_CLOEXEC, 0) : -1;
    registry().push_back({device, inode, fmt::format("{} {}", definite(what), shownText(path, 256)), held});
}

void registerInput(dev_t device, ino_t inode, const std::string& path, std::string_view what) {
    // A file opened by other means (SQLite): held open again by name, if it is still that regular file.
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    struct stat st {};
    if (fd >= 0 && (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_dev != device || st.st_ino != inode)) ::close(fd), fd = -1;
    registerOpenInput(fd, device, inode, path, what);
    if (fd >= 0) ::close(fd);
}

void registerInputPath(const std::string& path, std::string_view what) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) registerInput(st.st_dev, st.st_ino, path, what);
}

std::string findInput(dev_t device, ino_t inode) {
    std::lock_guard lock(registryMutex);
    for (const Registered& r : registry())
        if (r.device == device && r.inode == inode) return r.description;
    return {};
}

namespace {
struct Companion {
    std::string path;  // absolute, its folder's real path and the file's name
    std::string description;
};
std::vector<Companion>& companions() {
    static std::vector<Companion> c;
    return c;
}
}  // namespace

std::string absoluteName(const std::string& path) {
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::absolute(path, ec);
    if (ec) return path;
    const std::filesystem::path dir = std::filesystem::weakly_canonical(p.parent_path(), ec);
    return ec ? p.string() : (dir / p.filename()).string();
}

void registerInputCompanions(const std::string& path, std::initializer_list<std::string_view> suffixes, std::string_view what) {
    // Beside the name given and beside the file a link names (SQLite keeps its files by the database's own).
    std::vector<std::string> bases = {absoluteName(path)};
    std::error_code ec;
    const std::filesystem::path real = std::filesystem::canonical(path, ec);
    if (!ec && real.string() != bases[0]) bases.push_back(real.string());
    std::lock_guard lock(registryMutex);
    for (const std::string& base : bases)
        for (std::string_view suffix : suffixes) {
            const std::string name = base + std::string(suffix);
            bool known = false;
            for (const Companion& c : companions()) known = known || c.path == name;
            if (!known) companions().push_back({name, fmt::format("the {} file of {} {}", suffix.substr(1), definite(what), shownText(path, 256))});
        }
}

std::string findInputCompanion(const std::string& absolutePath) {
    std::lock_guard lock(registryMutex);
    for (const Companion& c : companions())
        if (c.path == absolutePath) return c.description;
    return {};
}

void clearRegisteredInputs() {
    std::lock_guard lock(registryMutex);
    for (const Registered& r : registry())
        if (r.fd >= 0) ::close(r.fd);
    registry().clear();
    companions().clear();
}

}  // namespace vol
