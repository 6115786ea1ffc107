#include "vol/io/head_tracking.h"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>

#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/text.h"

namespace vol {

namespace {
constexpr double kMaxRoom = 1000.0;
constexpr std::size_t kMaxHeadFileBytes = std::size_t{16} << 20;
constexpr std::size_t kMaxDatagram = 256;
}  // namespace

std::optional<glm::vec3> parseHeadPosition(std::string_view text) {
    glm::vec3 p(0.0f);
    std::size_t at = 0;
    auto skip = [&](bool comma) {
        bool seen = false;
        while (at < text.size() && (text[at] == ' ' || text[at] == '\t' || text[at] == '\r' || text[at] == '\n' || (comma && !seen && text[at] == ','))) {
            if (text[at] == ',') seen = true;
            ++at;
        }
    };
    for (int i = 0; i < 3; ++i) {
        skip(i > 0);
        double v = 0;
        const char* first = text.data() + at;
        const auto [ptr, ec] = std::from_chars(first, text.data() + text.size(), v);
        if (ec != std::errc() || ptr == first || !std::isfinite(v) || std::abs(v) > kMaxRoom) return std::nullopt;
        p[i] = static_cast<float>(v);
        at = static_cast<std::size_t>(ptr - text.data());
    }
    skip(false);
    if (at != text.size()) return std::nullopt;
    return p;
}

std::vector<glm::vec3> readHeadFile(const std::string& path) {
    const std::string text = readSmallInputFile(path, "head position file", kMaxHeadFileBytes);
    std::vector<glm::vec3> frames;
    std::size_t line = 0;
    for (std::size_t begin = 0; begin < text.size();) {
        std::size_t end = text.find('\n', begin);
        if (end == std::string::npos) end = text.size();
        ++line;
        const std::string_view l(text.data() + begin, end - begin);
        begin = end + 1;
        const std::size_t first = l.find_first_not_of(" \t\r");
        if (first == std::string_view::npos || l[first] == '#') continue;
        const auto p = parseHeadPosition(l);
        if (!p)
            throw InputError(fmt::format("{}: line {}: expected a head position \"X Y Z\" (three finite numbers within +-1000), got {}", path, line,
                                         quotedText(l, 80)));
        if (frames.size() == kMaxHeadFrames) throw InputError(fmt::format("{}: more than {} head positions (frames)", path, kMaxHeadFrames));
        frames.push_back(*p);
    }
    if (frames.empty()) throw InputError(fmt::format("{}: no head positions (expected lines \"X Y Z\")", path));
    return frames;
}

UdpHeadReceiver::UdpHeadReceiver(int port, const std::string& address) {
    if (port < 0 || port > 65535) throw InputError(fmt::format("UDP port {}: expected 0 to 65535", port));
    in_addr ip{};
    if (::inet_pton(AF_INET, address.c_str(), &ip) != 1)
        throw InputError(fmt::format("UDP address {}: expected an IPv4 address such as 127.0.0.1 (this machine only) or 0.0.0.0 (every interface)",
                                     shownText(address, 64)));
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw InputError(fmt::format("UDP port {}: cannot make a socket: {}", port, std::strerror(errno)));
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr = ip;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
        const int e = errno;
        ::close(fd_);
        throw InputError(fmt::format("UDP port {} on {}: cannot listen: {}", port, address, std::strerror(e)));
    }
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    char text[INET_ADDRSTRLEN] = {};
    address_ = ::inet_ntop(AF_INET, &a.sin_addr, text, sizeof text) ? text : address;
}

UdpHeadReceiver::~UdpHeadReceiver() {
    if (fd_ >= 0) ::close(fd_);
}

void UdpHeadReceiver::drain() {
    char buffer[kMaxDatagram + 1];
    for (int taken = 0; taken < 100'000; ++taken) {  // a flood waits for the next frame
        const ssize_t n = ::recv(fd_, buffer, sizeof buffer, MSG_DONTWAIT);
        if (n < 0) {
            if (errno == EINTR) continue;
            return;  // EAGAIN: none waiting
        }
        ++received_;
        const auto p = static_cast<std::size_t>(n) <= kMaxDatagram ? parseHeadPosition(std::string_view(buffer, static_cast<std::size_t>(n)))
                                                                    : std::nullopt;
        if (p) newest_ = p;
        else ++ignored_;
    }
}

std::optional<glm::vec3> UdpHeadReceiver::newest(int waitMs) {
    drain();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(std::max(0, waitMs));
    while (!newest_) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
        if (left <= 0) break;
        pollfd p{fd_, POLLIN, 0};
        ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
        drain();
    }
    return newest_;
}

}  // namespace vol
