#include "vol/io/line_link.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <utility>

#include "vol/base/error.h"
#include "vol/base/text.h"

namespace vol {

namespace {

std::string describe(const sockaddr_in& a) {
    char text[INET_ADDRSTRLEN] = {};
    return fmt::format("{}:{}", ::inet_ntop(AF_INET, &a.sin_addr, text, sizeof text) ? text : "?", ntohs(a.sin_port));
}

void noDelay(int fd) {
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // small lines, sent as they come
}

constexpr std::size_t kReadChunk = 16 * 1024;
constexpr int kMaxReadsPerPoll = 64;  // a flood waits for the next frame

}  // namespace

// ---- one stream ----

LineStream::LineStream(int fd, std::string peer, const LineLimits& limits)
    : fd_(fd), peer_(std::move(peer)), limits_(limits), allowance_(limits.linesPerSecond) {}

LineStream::~LineStream() { close(); }

LineStream::LineStream(LineStream&& o) noexcept { *this = std::move(o); }

LineStream& LineStream::operator=(LineStream&& o) noexcept {
    if (this == &o) return *this;
    close();
    fd_ = std::exchange(o.fd_, -1);
    peer_ = std::move(o.peer_);
    limits_ = o.limits_;
    in_ = std::move(o.in_), out_ = std::move(o.out_);
    sent_ = o.sent_, skipping_ = o.skipping_, allowance_ = o.allowance_, last_ = o.last_;
    return *this;
}

void LineStream::close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    in_.clear(), out_.clear(), sent_ = 0, skipping_ = false;
}

void LineStream::send(std::string_view line) {
    if (fd_ < 0) return;
    out_.append(line);
    out_ += '\n';
}

bool LineStream::admit() {
    const auto now = std::chrono::steady_clock::now();
    allowance_ = std::min(limits_.linesPerSecond, allowance_ + limits_.linesPerSecond * std::chrono::duration<double>(now - last_).count());
    last_ = now;
    if (allowance_ < 1.0) return false;
    allowance_ -= 1.0;
    return true;
}

void LineStream::flush(std::vector<LineEvent>& events) {
    while (fd_ >= 0 && sent_ < out_.size()) {
        const ssize_t n = ::send(fd_, out_.data() + sent_, out_.size() - sent_, MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
        if (n <= 0) {
            events.push_back({LineEvent::Kind::Closed, fmt::format("{}: the connection broke: {}", peer_, std::strerror(errno))});
            close();
            return;
        }
        sent_ += static_cast<std::size_t>(n);
    }
    if (sent_ == out_.size()) out_.clear(), sent_ = 0;
    else if (sent_ > 1024 * 1024) out_.erase(0, sent_), sent_ = 0;
    if (queued() > limits_.maxQueuedBytes) {
        events.push_back({LineEvent::Kind::Closed, fmt::format("{}: dropped: it does not read what is sent to it", peer_)});
        close();
    }
}

void LineStream::poll(std::vector<LineEvent>& events) {
    if (fd_ < 0) return;
    char buffer[kReadChunk];
    for (int reads = 0; reads < kMaxReadsPerPoll && fd_ >= 0; ++reads) {
        const ssize_t n = ::recv(fd_, buffer, sizeof buffer, MSG_DONTWAIT);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
        if (n <= 0) {
            events.push_back({LineEvent::Kind::Closed, n == 0 ? fmt::format("{}: closed the connection", peer_)
                                                              : fmt::format("{}: the connection broke: {}", peer_, std::strerror(errno))});
            close();
            return;
        }
        std::string_view got(buffer, static_cast<std::size_t>(n));
        while (!got.empty()) {
            const std::size_t newline = got.find('\n');
            const std::string_view piece = got.substr(0, newline);
            if (!skipping_) in_.append(piece);
            if (!skipping_ && in_.size() > limits_.maxLineBytes) {
                events.push_back({LineEvent::Kind::Refused, fmt::format("a line longer than {} bytes", limits_.maxLineBytes)});
                in_.clear();
                skipping_ = true;
            }
            if (newline == std::string_view::npos) break;
            got.remove_prefix(newline + 1);
            if (skipping_) {
                skipping_ = false;
                continue;
            }
            std::string line = std::move(in_);
            in_.clear();
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank lines say nothing
            if (!admit())
                events.push_back({LineEvent::Kind::Refused, fmt::format("more than {} lines a second", limits_.linesPerSecond)});
            else
                events.push_back({LineEvent::Kind::Line, std::move(line)});
        }
    }
    flush(events);
}

// ---- the listener ----

LineServer::LineServer(const std::string& address, int port, const LineLimits& limits) : limits_(limits) {
    const std::string where = fmt::format("{}:{}", shownText(address, 64), port);
    if (port < 0 || port > 65535) throw InputError(fmt::format("{}: expected a port 0 to 65535", where));
    in_addr ip{};
    if (::inet_pton(AF_INET, address.c_str(), &ip) != 1)
        throw InputError(fmt::format("{}: expected an IPv4 address such as 127.0.0.1 (this machine only) or 0.0.0.0 (every interface)", where));
    loopback_ = isLoopbackAddress(address);
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw InputError(fmt::format("{}: cannot make a socket: {}", where, std::strerror(errno)));
    const int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr = ip;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 || ::listen(fd_, 4) != 0) {
        const int e = errno;
        ::close(fd_);
        throw InputError(fmt::format("{}: cannot listen: {}", where, std::strerror(e)));
    }
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    char text[INET_ADDRSTRLEN] = {};
    address_ = ::inet_ntop(AF_INET, &a.sin_addr, text, sizeof text) ? text : address;
}

LineServer::~LineServer() {
    client_.close();
    if (fd_ >= 0) ::close(fd_);
}

void LineServer::drop() {
    std::vector<LineEvent> ignored;
    client_.poll(ignored);  // what is queued for it (a refusal), as far as the socket takes it now
    client_.close();
}

std::vector<LineEvent> LineServer::poll() {
    std::vector<LineEvent> events;
    for (int accepted = 0; accepted < 8; ++accepted) {
        sockaddr_in a{};
        socklen_t len = sizeof a;
        const int fd = ::accept4(fd_, reinterpret_cast<sockaddr*>(&a), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0) break;
        if (client_.open()) {  // one client at a time
            static constexpr std::string_view busy = "{\"error\":\"another client is connected; one at a time\"}\n";
            [[maybe_unused]] const ssize_t n = ::send(fd, busy.data(), busy.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
            ::close(fd);
            events.push_back({LineEvent::Kind::Refused, fmt::format("{}: another client is connected", describe(a))});
            continue;
        }
        noDelay(fd);
        client_ = LineStream(fd, describe(a), limits_);
        events.push_back({LineEvent::Kind::Connected, client_.peer()});
    }
    client_.poll(events);
    return events;
}

// ---- the client ----

LineClient::LineClient(const std::string& host, int port, const LineLimits& limits, double retrySeconds)
    : port_(port), host_(host), limits_(limits), retrySeconds_(retrySeconds) {
    const std::string where = fmt::format("{}:{}", shownText(host, 64), port);
    if (port < 1 || port > 65535) throw InputError(fmt::format("{}: expected a port 1 to 65535", where));
    in_addr ip{};
    if (::inet_pton(AF_INET, host == "localhost" ? "127.0.0.1" : host.c_str(), &ip) != 1)
        throw InputError(fmt::format("{}: expected an IPv4 address (such as 127.0.0.1) or localhost", where));
    ip_ = ip.s_addr;
}

std::string LineClient::name() const { return fmt::format("{}:{}", host_, port_); }

void LineClient::send(std::string_view line) {
    if (connected()) stream_.send(line);
    else pending_.emplace_back(line);
}

void LineClient::tryConnect() {
    const auto now = std::chrono::steady_clock::now();
    if (lastTry_ != std::chrono::steady_clock::time_point{} && std::chrono::duration<double>(now - lastTry_).count() < retrySeconds_) return;
    lastTry_ = now;
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) return;
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = ip_;
    a.sin_port = htons(static_cast<std::uint16_t>(port_));
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 && errno != EINPROGRESS) {
        ::close(fd);
        return;
    }
    noDelay(fd);
    stream_ = LineStream(fd, name(), limits_);
    established_ = false;
}

std::vector<LineEvent> LineClient::poll() {
    std::vector<LineEvent> events;
    if (!stream_.open()) tryConnect();
    if (stream_.open() && !established_) {
        // The non-blocking connect: done when the socket is writable; SO_ERROR says how it ended.
        pollfd p{stream_.descriptor(), POLLOUT, 0};
        if (::poll(&p, 1, 0) <= 0) return events;  // still connecting
        int error = 0;
        socklen_t len = sizeof error;
        ::getsockopt(p.fd, SOL_SOCKET, SO_ERROR, &error, &len);
        if (error != 0) {
            stream_.close();
            return events;  // tried again after retrySeconds
        }
        established_ = true;
        events.push_back({LineEvent::Kind::Connected, name()});
        for (const std::string& line : pending_) stream_.send(line);
        pending_.clear();
    }
    const bool was = stream_.open();
    stream_.poll(events);
    if (was && !stream_.open()) established_ = false;
    return events;
}

bool isLoopbackAddress(const std::string& address) {
    in_addr ip{};
    return ::inet_pton(AF_INET, address.c_str(), &ip) == 1 && (ntohl(ip.s_addr) >> 24) == 127;
}

std::pair<std::string, int> parseHostPort(std::string_view text, std::string_view what) {
    const std::size_t colon = text.rfind(':');
    int port = 0;
    const char* end = text.data() + text.size();
    if (colon == std::string_view::npos || colon == 0 ||
        std::from_chars(text.data() + colon + 1, end, port).ptr != end || colon + 1 == text.size() || port < 1 || port > 65535)
        throw InputError(fmt::format("{}: expected HOST:PORT (such as 127.0.0.1:5555; the port 1 to 65535), got {}", what, quotedText(text, 80)));
    return {std::string(text.substr(0, colon)), port};
}

}  // namespace vol
