#pragma once
// A viewer's state as the remote protocol (remote_protocol.h) and the walls' ranks see it, and the
// operations a peer may ask for, done through the App's own actions (the ones the panels and scripts
// use: chooseDimension + mapFeature, unmapFeature, setMapping, the camera, find and clearFind).
// RemoteLink runs both sides each GUI frame, without waiting on the network.
#include <memory>
#include <optional>
#include <string>

#include "remote_protocol.h"
#include "viewer.h"

namespace vol::viewer {

class App;

/// What the 3D view draws: the applied mapping, the camera, the selection (as an expression).
SharedState currentState(const App& app);
/// Does what a command asks; "" when done, else why not (nothing changed then).
std::string applyViewCommand(App& app, const ViewCommand& c);
/// Takes a state (a listener's, for the GUI that drives it): the mapping, the camera and the selection,
/// without flying the camera to the selection. "" when taken, else why not (a mapping the table cannot take).
std::string applyState(App& app, const SharedState& state);

class RemoteLink {
public:
    /// Listens (options.listenPort >= 0) and/or drives (options.remote). @throws InputError for a bad
    /// address, a port that cannot be bound, or an address off the loopback network without a token.
    explicit RemoteLink(const ViewerOptions& options);
    ~RemoteLink();
    /// Once per GUI frame: takes the commands received and answers them, sends the state when it changed
    /// (listening); takes the listener's newest state, sends this viewer's changes (driving).
    void frame(App& app);
    /// For the status bar: "listening on 127.0.0.1:5555 (127.0.0.1:40312)", "driving 127.0.0.1:5555".
    std::string status() const;
    /// Driving: the listener's state taken; listening: a peer connected and sent its state.
    bool inStep() const { return driver_ ? synced_.has_value() : listener_ && listener_->authenticated() && sent_.has_value(); }
    /// Listening: a peer was connected and has gone.
    bool peerLeft() const { return listener_ && hadPeer_ && !listener_->authenticated(); }
    const RemoteListener* listener() const { return listener_.get(); }
    const RemoteDriver* driver() const { return driver_.get(); }

private:
    std::unique_ptr<RemoteListener> listener_;
    std::unique_ptr<RemoteDriver> driver_;
    std::optional<SharedState> sent_;    // listening: the state last sent
    std::optional<SharedState> synced_;  // driving: the state both viewers agree on (none before the first state came)
    bool hadPeer_ = false;
    std::string stateError_;             // driving: why the last state could not be taken (logged once)
};

}  // namespace vol::viewer
