#pragma once
// Lines of text over TCP for the viewer's remote control (docs/viewer.md, "Remote control"): a
// listener that takes one client at a time and a client that connects to it. Both are non-blocking
// and polled (a GUI frame never waits on the network): poll() reads what has arrived and writes what
// is queued, and returns the whole lines received. What comes in is bounded: a line longer than
// maxLineBytes is refused (reported, then skipped up to its end), lines beyond linesPerSecond are
// refused, a peer that does not read what is sent to it is dropped once maxQueuedBytes wait for it.
// What the lines say (JSON, the token) is the protocol's business (apps/viewer/remote_protocol.h).
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vol {

struct LineLimits {
    std::size_t maxLineBytes = 64 * 1024;       // a longer line is refused
    double linesPerSecond = 200;                // sustained; a burst of as many is allowed
    std::size_t maxQueuedBytes = 8 * 1024 * 1024;  // unsent output to one peer before it is dropped
};

/// One thing that came in: a line (without its newline), or why a line was refused.
struct LineEvent {
    enum class Kind { Line, Refused, Connected, Closed };
    Kind kind = Kind::Line;
    std::string text;  // the line, or what was refused and why, or who connected / why the link closed
};

/// One TCP stream of lines: the descriptor, what was read but not yet split, what waits to be sent.
class LineStream {
public:
    LineStream() = default;
    LineStream(int fd, std::string peer, const LineLimits& limits);
    ~LineStream();
    LineStream(LineStream&& o) noexcept;
    LineStream& operator=(LineStream&& o) noexcept;
    LineStream(const LineStream&) = delete;
    LineStream& operator=(const LineStream&) = delete;

    bool open() const { return fd_ >= 0; }
    int descriptor() const { return fd_; }
    const std::string& peer() const { return peer_; }
    /// Queues a line (a newline is added); sent by the next polls.
    void send(std::string_view line);
    /// Reads and writes what the socket allows now; appends the lines (and refusals, and a Closed event
    /// when the peer went away or was dropped) to `events`.
    void poll(std::vector<LineEvent>& events);
    void close();
    /// Bytes queued and not yet written.
    std::size_t queued() const { return out_.size() - sent_; }

private:
    void flush(std::vector<LineEvent>& events);
    bool admit();  // the rate bound: whether one more line may be taken now

    int fd_ = -1;
    std::string peer_;
    LineLimits limits_;
    std::string in_, out_;
    std::size_t sent_ = 0;
    bool skipping_ = false;  // inside a line that was too long: dropped up to its newline
    double allowance_ = 0;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

/// Listens on an IPv4 address and port; one client at a time (a second is told so and closed).
class LineServer {
public:
    /// @throws InputError "ADDRESS:PORT: what" when the address is not IPv4 or the port cannot be bound.
    /// Port 0 takes any free port (port() says which).
    LineServer(const std::string& address, int port, const LineLimits& limits = {});
    ~LineServer();
    LineServer(const LineServer&) = delete;
    LineServer& operator=(const LineServer&) = delete;

    int port() const { return port_; }
    const std::string& address() const { return address_; }
    /// Whether the address is on the loopback network (127.0.0.0/8): reachable from this machine only.
    bool loopback() const { return loopback_; }
    bool connected() const { return client_.open(); }
    const std::string& clientName() const { return client_.peer(); }
    /// Accepts a waiting client, reads and writes; the client's events in order.
    std::vector<LineEvent> poll();
    /// To the client, if one is connected.
    void send(std::string_view line) { client_.send(line); }
    /// Closes the client's connection (after writing what is queued for it, as far as the socket takes it now).
    void drop();

private:
    int fd_ = -1;
    int port_ = 0;
    std::string address_;
    bool loopback_ = false;
    LineLimits limits_;
    LineStream client_;
};

/// Connects to a listener; while not connected, tries again every `retrySeconds`.
class LineClient {
public:
    /// `host`: an IPv4 address or "localhost". @throws InputError for another host or a bad port.
    LineClient(const std::string& host, int port, const LineLimits& limits = {}, double retrySeconds = 1.0);
    bool connected() const { return stream_.open() && established_; }
    std::string name() const;
    std::vector<LineEvent> poll();
    /// Queued until connected (then sent in order).
    void send(std::string_view line);

private:
    void tryConnect();

    std::uint32_t ip_ = 0;  // network order
    int port_ = 0;
    std::string host_;
    LineLimits limits_;
    double retrySeconds_ = 1.0;
    LineStream stream_;
    bool established_ = false;
    std::vector<std::string> pending_;
    std::chrono::steady_clock::time_point lastTry_{};
};

/// Whether `address` is an IPv4 address on the loopback network (127.0.0.0/8).
bool isLoopbackAddress(const std::string& address);

/// "HOST:PORT" split, the port checked (1..65535). @throws InputError naming `what` (the flag).
std::pair<std::string, int> parseHostPort(std::string_view text, std::string_view what);

}  // namespace vol
