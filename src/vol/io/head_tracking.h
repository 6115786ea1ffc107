#pragma once
// Head positions for display walls (scene/camera/walls.h), in room coordinates, from a file or a UDP stream.
//
// The format, the same for both: one position a line (or a datagram), "X Y Z" or "X,Y,Z", three
// finite numbers within +-1000 room units; in a file, blank lines and lines starting with '#' are
// skipped. A tracker sends one datagram per sample (ASCII, at most 256 bytes, e.g. `0.12 1.6 -0.3`);
// the walls take the newest at each frame, so a tracker faster than the frames costs nothing and a
// datagram that is not a position is counted and ignored.
#include <cstddef>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vol {

/// The most frames a head file may hold.
inline constexpr std::size_t kMaxHeadFrames = 100'000;

/// A position, or nullopt when the text is not one (see above).
std::optional<glm::vec3> parseHeadPosition(std::string_view text);

/// A file of positions, one frame each. @throws InputError naming the file and line.
std::vector<glm::vec3> readHeadFile(const std::string& path);

/// Receives head positions as UDP datagrams on a port of one address: the loopback one unless told
/// otherwise, so that nobody off this machine can move the picture ("0.0.0.0": every interface).
inline constexpr const char* kLoopbackAddress = "127.0.0.1";
class UdpHeadReceiver {
public:
    /// Binds the port (0: any free one, see port()) on an IPv4 address ("127.0.0.1", "0.0.0.0", an
    /// interface's). @throws InputError when the address is not one, or the port cannot be had (taken,
    /// not allowed, not this machine's address).
    explicit UdpHeadReceiver(int port, const std::string& address = kLoopbackAddress);
    ~UdpHeadReceiver();
    UdpHeadReceiver(const UdpHeadReceiver&) = delete;
    UdpHeadReceiver& operator=(const UdpHeadReceiver&) = delete;

    int port() const { return port_; }
    /// The address it listens on, as bound ("127.0.0.1").
    const std::string& address() const { return address_; }
    /// Takes every datagram waiting; when none has brought a position yet, waits up to `waitMs` for one.
    /// @returns the newest position received so far, or nullopt when none has come.
    std::optional<glm::vec3> newest(int waitMs);
    /// Datagrams that were not positions.
    std::size_t ignored() const { return ignored_; }
    std::size_t received() const { return received_; }

private:
    void drain();
    int fd_ = -1, port_ = 0;
    std::string address_;
    std::optional<glm::vec3> newest_;
    std::size_t ignored_ = 0, received_ = 0;
};

}  // namespace vol
