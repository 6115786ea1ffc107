#include "vol/base/standard_streams.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace vol {

void guardStandardDescriptors() {
    // In order: open() takes the lowest free descriptor, which is this one.
    for (int fd = 0; fd <= 2; ++fd)
        if (::fcntl(fd, F_GETFD) == -1 && errno == EBADF) (void)::open("/dev/null", fd == 0 ? O_WRONLY : O_RDONLY);
    // Standard output carries results, not progress: a larger buffer, so that what a command prints
    // usually reaches it at the end, where a failure is reported with its reason (a full disk).
    static char buffer[1 << 16];
    std::setvbuf(stdout, buffer, _IOFBF, sizeof buffer);
}

std::string finishStandardOutput() {
    errno = 0;
    std::cout.flush();  // synchronized with stdio: this flushes stdout, and a failure sets errno
    const bool streamFailed = std::cout.bad();
    int err = errno;
    const bool flushed = std::fflush(stdout) == 0;
    if (!flushed && errno) err = errno;
    const bool failed = streamFailed || !flushed || std::ferror(stdout);
    // Closing the descriptor reveals what a write-back cache held (NFS). The FILE stays open (empty):
    // the C++ streams flush it once more at exit.
    errno = 0;
    if (::close(STDOUT_FILENO) != 0 && !failed && errno != EBADF) return std::strerror(errno);
    if (!failed) return {};
    return std::strerror(err ? err : EIO);
}

void writeToStderr(std::string_view text) noexcept {
    if (!text.empty()) (void)!std::fwrite(text.data(), 1, text.size(), stderr);
}

}  // namespace vol
