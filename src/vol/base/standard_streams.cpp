#include "vol/base/standard_streams.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace vol {

void guardStandardDescriptors() {
    for (int fd = 0; fd <= 2; ++fd) {
        if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
        const int taken = ::open("/dev/null", fd == 0 ? O_WRONLY : O_RDONLY);
        if (taken >= 0 && taken != fd) {  // a lower descriptor was closed too: it is taken first
            ::dup2(taken, fd);
            ::close(taken);
        }
    }
}

std::string finishStandardOutput() {
    errno = 0;
    std::cout.flush();  // synchronized with stdio: this flushes stdout, and a failure sets errno
    const bool streamFailed = std::cout.bad();
    int err = errno;
    const bool flushed = std::fflush(stdout) == 0;
    if (!flushed && errno) err = errno;
    const bool failed = streamFailed || !flushed || std::ferror(stdout);
    // Closing reveals what a write-back cache held (NFS); stdout is not used after this.
    errno = 0;
    if (std::fclose(stdout) != 0 && !failed) return std::strerror(errno ? errno : EIO);
    if (!failed) return {};
    if (err == 0) err = EIO;
    return std::strerror(err);
}

void writeToStderr(std::string_view text) noexcept {
    if (!text.empty()) (void)!std::fwrite(text.data(), 1, text.size(), stderr);
}

}  // namespace vol
