#pragma once
// The viewer's remote control (docs/viewer.md, "Remote control"): JSON lines over TCP between a viewer
// that listens (`view --listen PORT`) and one that drives it (`view --remote HOST:PORT`, the laptop's
// GUI beside an immersive view). No OpenGL or ImGui here: the words of the protocol, the listener's
// rules (token, bounds, refusals) and the driver's side; apps/viewer/remote_link.h applies them to a
// viewer.
//
// Lines to the listener, one JSON object each (the first carries the token where one is required):
//   {"token": "SECRET"}
//   {"command": "map", "feature": "colour1", "dimension": "X"}    or "value": 0.7 (a constant in [0,1])
//   {"command": "unmap", "feature": "colour1"}
//   {"command": "mapping", "mapping": {"glyph": "hourglass", "features": {...}}}   a whole mapping file's JSON
//   {"command": "camera", "azimuth": 30, "elevation": 20, "zoom": 1.5, "target": [0.5, 0.5, 0.5],
//    "projection": "orthographic"}                                any of these fields
//   {"command": "select", "expression": "X > 0.5"}                the find's language; "" clears
//   {"command": "state"}                                          the state, now
// Any command may carry "seq": N (a whole number); the listener's answers and states say which was the
// last it took ("ack"). Answers: {"ok": "map", "seq": N} or {"error": "what", "seq": N}; the state,
// whenever it changes and on connecting: {"state": {"mapping": {...}, "camera": {...}, "selection": "..."}, "ack": N}.
// No command names a file: nothing a peer sends reads or writes one.
#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vol/data/table.h"
#include "vol/glyphs/feature.h"
#include "vol/io/line_link.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/camera/camera.h"

namespace vol::viewer {

/// What a viewer shows that another may drive, serialized the same way for the remote protocol and for
/// the ranks of a display wall: the mapping (its mapping-file JSON), the camera, the selection.
struct SharedState {
    std::string mapping;  // mappingToJson (a mapping file's text)
    float azimuth = 0, elevation = 0, zoom = 1;
    glm::vec3 target{0.5f};
    Projection projection = Projection::Orthographic;
    std::string selection;  // an expression of the filter language (data/filter.h); "" = none
    bool operator==(const SharedState&) const = default;
};

/// {"mapping": {...}, "camera": {...}, "selection": "..."} as one line (no newline).
std::string stateToJson(const SharedState& state);
/// The state stateToJson wrote (the remote protocol's states, a display wall's broadcast). The mapping is
/// kept as text, unchecked. @throws InputError naming `where` for text that is not such an object.
SharedState parseState(std::string_view json, const std::string& where);

/// A command a peer sent, checked: names resolved on the table, numbers in their ranges.
struct ViewCommand {
    enum class Kind { Token, Map, Unmap, Mapping, Camera, Select, State };
    Kind kind = Kind::State;
    std::string name;  // the command's word (answers name it)
    std::optional<std::uint64_t> seq;
    std::string token;                    // Token
    Feature feature = Feature::X;         // Map, Unmap
    std::optional<std::size_t> column;    // Map: a dimension
    std::optional<float> value;           // Map: a constant
    std::optional<Mapping> mapping;       // Mapping
    std::optional<float> azimuth, elevation, zoom;  // Camera
    std::optional<glm::vec3> target;
    std::optional<Projection> projection;
    std::string expression;  // Select ("" clears)
};

/// Lines accepted from a peer nest at most this deep (a mapping inside a command).
inline constexpr int kMaxCommandDepth = 6;

/// Parses one line. @throws InputError "what is wrong" (not JSON, not an object, an unknown command or
/// field, a feature, dimension or number the viewer does not take).
ViewCommand parseCommandLine(std::string_view line, const Table& table);

/// The listener's side: a LineServer, the token, and the protocol's refusals. Every refusal is answered
/// to the peer ({"error": ...}) and logged; a line refused changes nothing.
class RemoteListener {
public:
    using Log = std::function<void(const std::string&)>;
    /// `token` empty: none asked for, which only the loopback address allows. @throws InputError for an
    /// address off the loopback network without a token, or one that cannot be bound.
    RemoteListener(const std::string& address, int port, std::string token, const LineLimits& limits = {}, Log log = {});
    /// The commands received since the last poll, checked against `table`, in order (the token line
    /// is taken here, not returned).
    std::vector<ViewCommand> poll(const Table& table);
    /// Whether a peer connected since the last state was sent (it is owed one).
    bool owesState() const { return owesState_; }
    void sendState(const SharedState& state);
    void answer(const ViewCommand& c, const std::string& error);
    bool connected() const { return server_.connected(); }
    /// A peer is connected and has given the token (or none was asked for): it may see the state.
    bool authenticated() const { return server_.connected() && authenticated_; }
    const LineServer& server() const { return server_; }
    std::string status() const;

private:
    void refuse(const std::string& why, std::optional<std::uint64_t> seq = std::nullopt);

    LineServer server_;
    std::string token_;
    Log log_;
    bool authenticated_ = false;
    bool owesState_ = false;
    std::uint64_t ack_ = 0;
    std::size_t refused_ = 0;
};

/// The driver's side (the laptop's GUI): a LineClient that sends the token first, commands with
/// sequence numbers, and takes the listener's states.
class RemoteDriver {
public:
    using Log = std::function<void(const std::string&)>;
    RemoteDriver(const std::string& host, int port, const std::string& token, const LineLimits& limits = {}, Log log = {});
    /// The newest state the listener sent since the last poll that has taken every command sent so far
    /// (an older one would undo a change on its way); errors it answered are logged and kept (lastError).
    std::optional<SharedState> poll();
    /// Sends a command (one JSON object, without "seq": it is added).
    void send(const std::string& commandJson);
    bool connected() const { return client_.connected(); }
    const std::string& lastError() const { return lastError_; }
    std::string status() const;

private:
    LineClient client_;
    std::string token_;
    Log log_;
    std::uint64_t seq_ = 0;
    std::string lastError_;
};

/// The lines a driver sends to bring the listener from `before` to `now` (only the parts that differ).
std::vector<std::string> commandsFor(const SharedState& before, const SharedState& now);

/// The token for a listener or driver: the first line of `tokenFile` (when given) or the environment
/// variable VOLUMETRICS_TOKEN; "" when neither. @throws InputError for an unreadable or empty file, or a
/// token shorter than 8 characters.
std::string readToken(const std::string& tokenFile);

}  // namespace vol::viewer
