#include "remote_link.h"

#include <fmt/format.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "app.h"
#include "vol/base/error.h"
#include "vol/base/text.h"

namespace vol::viewer {

namespace {

// The mapping's JSON in one spelling (compact), so that two states compare equal when their mappings do.
std::string compactMapping(const Mapping& m, const Table& table) { return nlohmann::json::parse(mappingToJson(m, table)).dump(); }

void log(const std::string& s) { std::fprintf(stderr, "volumetrics view: %s\n", s.c_str()); }

}  // namespace

SharedState currentState(const App& app) {
    const Camera& c = app.camera();
    return {.mapping = compactMapping(app.appliedMapping(), app.table()), .azimuth = c.azimuth, .elevation = c.elevation, .zoom = c.zoom,
            .target = c.target, .projection = c.projection, .selection = app.selectionText()};
}

std::string applyViewCommand(App& app, const ViewCommand& c) {
    using Kind = ViewCommand::Kind;
    switch (c.kind) {
        case Kind::Map:
        case Kind::Unmap: {
            if (!app.mapping().type().accepts(c.feature))
                return fmt::format("the {} glyph has no feature {}", app.mapping().type().name(), featureName(c.feature));
            if (c.kind == Kind::Unmap) {
                app.unmapFeature(c.feature);
            } else if (c.column) {  // as the panel does it: the dimension, then the feature
                app.chooseDimension(*c.column);
                app.mapFeature(c.feature);
            } else {
                Mapping m = app.mapping();
                m.bind(c.feature, {.kind = Binding::Kind::Constant, .column = 0, .constant = *c.value});
                app.setMapping(std::move(m));
            }
            return {};
        }
        case Kind::Mapping:
            app.setMapping(*c.mapping);
            return {};
        case Kind::Camera: {
            Camera& cam = app.camera();
            if (c.azimuth) cam.azimuth = *c.azimuth;
            if (c.elevation) cam.elevation = *c.elevation;
            if (c.zoom) cam.zoom = *c.zoom;
            if (c.target) cam.target = *c.target;
            if (c.projection) cam.projection = *c.projection;
            return {};
        }
        case Kind::Select:
            if (c.expression.empty()) {
                app.clearFind();
                return {};
            }
            app.find(c.expression);
            return app.findError();
        case Kind::State:
        case Kind::Token:
            return {};
    }
    return {};
}

std::string applyState(App& app, const SharedState& s) {
    const SharedState now = currentState(app);
    std::string error;
    if (s.mapping != now.mapping) {
        try {
            app.setMapping(parseMappingJson(s.mapping, "the remote viewer's mapping", app.table()));
            if (!app.liveRemap()) app.run();  // what the other viewer draws, drawn here too
        } catch (const InputError& e) {
            error = e.what();
        }
    }
    if (s.selection != now.selection) {
        const Camera keep = app.camera();  // a find flies the camera; the state says where it is
        if (s.selection.empty()) app.clearFind();
        else app.find(s.selection);
        if (!app.findError().empty() && error.empty()) error = app.findError();
        app.camera() = keep;
    }
    Camera& cam = app.camera();
    cam.azimuth = s.azimuth, cam.elevation = s.elevation, cam.zoom = s.zoom, cam.target = s.target, cam.projection = s.projection;
    return error;
}

RemoteLink::RemoteLink(const ViewerOptions& o) {
    if (o.listenPort >= 0) {
        listener_ = std::make_unique<RemoteListener>(o.listenAddress, o.listenPort, o.token);
        log(listener_->status());
    }
    if (!o.remote.empty()) {
        const auto [host, port] = parseHostPort(o.remote, "--remote");
        driver_ = std::make_unique<RemoteDriver>(host, port, o.token);
    }
}

RemoteLink::~RemoteLink() = default;

std::string RemoteLink::status() const {
    std::string s;
    if (listener_) s = listener_->status();
    if (driver_) s += (s.empty() ? "" : "; ") + driver_->status();
    return s;
}

void RemoteLink::frame(App& app) {
    if (listener_) {
        for (const ViewCommand& c : listener_->poll(app.table())) listener_->answer(c, applyViewCommand(app, c));
        const SharedState now = currentState(app);
        if (listener_->authenticated() && (listener_->owesState() || !sent_ || !(now == *sent_))) {
            listener_->sendState(now);
            sent_ = now;
        }
        if (listener_->authenticated()) hadPeer_ = true;
        else sent_.reset();
    }
    if (driver_) {
        // This viewer's changes since the last frame go first: a state the listener sent before it took
        // them (its ack older than their seq) is then passed over instead of undoing them.
        if (synced_ && driver_->connected()) {
            const SharedState now = currentState(app);
            if (!(now == *synced_)) {
                for (const std::string& line : commandsFor(*synced_, now)) driver_->send(line);
                synced_ = now;
            }
        }
        if (const auto state = driver_->poll()) {
            const std::string error = applyState(app, *state);
            if (!error.empty() && error != stateError_) log("remote: the listener's state was not all taken: " + error);
            stateError_ = error;
            synced_ = currentState(app);
        }
        if (!driver_->connected()) synced_.reset();  // after a reconnection, the listener's state first
    }
}

}  // namespace vol::viewer
