// The viewer's remote control over loopback (apps/viewer/remote_protocol.h, remote_link.h): a plain
// socket client drives a headless viewer that listens, and a headless viewer drives a listener the
// test plays; commands show within 3 frames, bad lines and wrong tokens are refused with an answer
// and change nothing.
#include <arpa/inet.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "app.h"
#include "remote_link.h"
#include "viewer.h"
#include "vol/base/error.h"
#include "vol/render_gl/egl_context.h"

namespace vol::viewer {
namespace {

using nlohmann::json;

bool haveEgl() {
    static const bool ok = [] {
        std::string why;
        return gl::EglContext::create(&why) != nullptr;
    }();
    return ok;
}

// A plain TCP client: lines out, the lines that have come in.
class Client {
public:
    explicit Client(int port) {
        fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(static_cast<std::uint16_t>(port));
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        connected_ = ::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
    }
    ~Client() { ::close(fd_); }
    bool connected() const { return connected_; }
    void send(const std::string& line) {
        const std::string l = line + "\n";
        for (std::size_t sent = 0; sent < l.size();) {
            const ssize_t n = ::send(fd_, l.data() + sent, l.size() - sent, MSG_NOSIGNAL);
            if (n <= 0) return;
            sent += static_cast<std::size_t>(n);
        }
    }
    // The lines received so far (without waiting); closed() once the peer closed.
    std::vector<std::string> lines() {
        char buffer[65536];
        for (;;) {
            const ssize_t n = ::recv(fd_, buffer, sizeof buffer, MSG_DONTWAIT);
            if (n == 0) closed_ = true;
            if (n <= 0) break;
            in_.append(buffer, static_cast<std::size_t>(n));
        }
        std::vector<std::string> out;
        for (std::size_t nl; (nl = in_.find('\n')) != std::string::npos;) out.push_back(in_.substr(0, nl)), in_.erase(0, nl + 1);
        return out;
    }
    bool closed() const { return closed_; }

private:
    int fd_ = -1;
    bool connected_ = false, closed_ = false;
    std::string in_;
};

ViewerOptions listening(const std::string& token = "") {
    ViewerOptions o;
    o.source.records = 120;
    o.width = 900, o.height = 560;
    o.headless = true;
    o.listenPort = 0;  // any free port
    o.token = token;
    return o;
}

int portOf(App& app) { return app.remote()->listener()->server().port(); }

// Runs frames (a few ms apart, so the socket delivers) until `done` or `frames` frames; how many ran.
template <class F>
int framesUntil(HeadlessViewer& v, int frames, F done) {
    for (int f = 1; f <= frames; ++f) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        v.frame();
        if (done()) return f;
    }
    return frames + 1;
}

std::vector<json> collect(Client& c, HeadlessViewer& v, int frames = 10) {
    std::vector<json> got;
    for (int f = 0; f < frames; ++f) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        v.frame();
        for (const std::string& l : c.lines()) got.push_back(json::parse(l));
    }
    return got;
}

std::string columnOf(App& app, Feature f) {
    const Binding& b = app.appliedMapping().binding(f);
    return b.kind == Binding::Kind::Dimension ? app.table().column(b.column).name : "-";
}

TEST(RemoteControl, AMappingChangeAndACameraMoveShowInTheListenerWithinThreeFrames) {
    if (!haveEgl()) GTEST_SKIP() << "no EGL";
    HeadlessViewer v(listening());
    App& app = v.app();
    for (int f = 0; f < 5; ++f) v.frame();
    Client c(portOf(app));
    ASSERT_TRUE(c.connected());
    // on connecting, the listener's state
    const std::vector<json> first = collect(c, v, 5);
    ASSERT_FALSE(first.empty());
    ASSERT_TRUE(first.front().contains("state")) << first.front().dump();
    EXPECT_EQ(first.front()["state"]["camera"]["azimuth"].get<float>(), app.camera().azimuth);
    ASSERT_NE(columnOf(app, Feature::SandColour1), "W");
    const RgbaImage before = app.viewImage();

    c.send(R"({"command": "map", "feature": "sand_colour1", "dimension": "W", "seq": 1})");
    c.send(R"({"command": "camera", "azimuth": 80, "elevation": 10, "zoom": 1.3, "seq": 2})");
    const int frames = framesUntil(v, 3, [&] { return columnOf(app, Feature::SandColour1) == "W" && app.camera().azimuth == 80.0f; });
    EXPECT_LE(frames, 3) << "not shown within 3 frames";
    EXPECT_EQ(app.camera().elevation, 10.0f);
    EXPECT_FLOAT_EQ(app.camera().zoom, 1.3f);
    EXPECT_NE(app.viewImage().pixels, before.pixels) << "the 3D view was not drawn again";
    // answered, and the new state comes back with the last command taken
    bool okMap = false, okCamera = false, stateAfter = false;
    for (const json& j : collect(c, v, 5)) {
        okMap = okMap || (j.contains("ok") && j["ok"] == "map" && j["seq"] == 1);
        okCamera = okCamera || (j.contains("ok") && j["ok"] == "camera" && j["seq"] == 2);
        if (j.contains("state") && j["ack"] == 2)
            stateAfter = j["state"]["camera"]["azimuth"] == 80.0 && j["state"]["mapping"]["features"]["sand_colour1"] == "W";
    }
    EXPECT_TRUE(okMap && okCamera);
    EXPECT_TRUE(stateAfter);

    // a selection, in the find's language
    c.send(R"({"command": "select", "expression": "X > 0.5"})");
    framesUntil(v, 3, [&] { return !app.selectionMask().empty(); });
    EXPECT_EQ(app.selectionText(), "X > 0.5");
    EXPECT_GT(app.foundCount(), 0u);
}

TEST(RemoteControl, BadLinesAreRefusedWithAMessageAndChangeNothing) {
    if (!haveEgl()) GTEST_SKIP() << "no EGL";
    HeadlessViewer v(listening());
    App& app = v.app();
    v.frame();
    Client c(portOf(app));
    collect(c, v, 5);  // the first state
    const SharedState before = currentState(app);
    const std::vector<std::string> bad = {
        "{\"command\": \"map\", \"feature\": ",                                      // not JSON
        "[1, 2, 3]",                                                                   // not an object
        R"({"command": "load-mapping", "path": "/etc/passwd"})",                      // unknown: nothing names a file
        R"({"command": "map", "feature": "sand_colour1", "dimension": "NoSuchColumn"})",
        R"({"command": "camera", "azimuth": 1e300})",
        R"({"command": "camera", "zoom": 2, "file": "x.png"})",                        // an unknown field
        R"({"command": "select", "expression": "X >"})",                               // a bad expression
        "{\"command\": \"camera\", \"azimuth\": 50" + std::string(70 * 1024, ' ') + "}",  // good JSON, but longer than 64 KiB
    };
    for (const std::string& l : bad) c.send(l);
    std::size_t errors = 0, tooLong = 0;
    for (const json& j : collect(c, v, 15)) {
        if (j.contains("error")) ++errors;
        if (j.contains("error") && j["error"].get<std::string>().find("longer than 65536 bytes") != std::string::npos) ++tooLong;
        EXPECT_FALSE(j.contains("ok")) << j.dump();
    }
    EXPECT_EQ(errors, bad.size());
    EXPECT_EQ(tooLong, 1u);
    EXPECT_TRUE(currentState(app) == before) << stateToJson(currentState(app));
    EXPECT_TRUE(app.findError().empty() || app.selectionMask().empty());
    // still connected: a good line after them is taken
    c.send(R"({"command": "camera", "azimuth": 50})");
    EXPECT_LE(framesUntil(v, 3, [&] { return app.camera().azimuth == 50.0f; }), 3);
}

TEST(RemoteControl, AWrongOrMissingTokenIsRefusedAndChangesNothing) {
    if (!haveEgl()) GTEST_SKIP() << "no EGL";
    HeadlessViewer v(listening("correct-horse-battery"));
    App& app = v.app();
    v.frame();
    const SharedState before = currentState(app);
    const auto refusedAndClosed = [&](Client& c) {
        bool error = false, state = false;
        for (int f = 0; f < 15 && !c.closed(); ++f)
            for (const json& j : collect(c, v, 1)) error = error || j.contains("error"), state = state || j.contains("state");
        return error && c.closed() && !state;
    };
    {
        Client missing(portOf(app));  // no token: the first line is a command
        missing.send(R"({"command": "camera", "azimuth": 70})");
        EXPECT_TRUE(refusedAndClosed(missing));
    }
    {
        Client wrong(portOf(app));
        wrong.send(R"({"token": "correct-horse-battery-staple"})");
        wrong.send(R"({"command": "camera", "azimuth": 70})");
        EXPECT_TRUE(refusedAndClosed(wrong));
    }
    EXPECT_TRUE(currentState(app) == before);
    Client right(portOf(app));
    right.send(R"({"token": "correct-horse-battery"})");
    right.send(R"({"command": "camera", "azimuth": 70})");
    EXPECT_LE(framesUntil(v, 5, [&] { return app.camera().azimuth == 70.0f; }), 5);
}

TEST(RemoteControl, AListenerOffTheLoopbackAddressNeedsAToken) {
    ViewerOptions o = listening();
    o.listenAddress = "0.0.0.0";
    EXPECT_THROW(RemoteLink{o}, InputError);
    o.token = "a-long-enough-token";
    EXPECT_NO_THROW(RemoteLink{o});
}

TEST(RemoteControl, TheDrivingViewerSendsItsChangesAndShowsTheListenersState) {
    if (!haveEgl()) GTEST_SKIP() << "no EGL";
    // The test plays the listening viewer with the protocol's own listener.
    RemoteListener listener("127.0.0.1", 0, "token-for-the-test", {}, [](const std::string&) {});
    ViewerOptions o;
    o.source.records = 120;
    o.width = 900, o.height = 560;
    o.headless = true;
    o.remote = fmt::format("127.0.0.1:{}", listener.server().port());
    o.token = "token-for-the-test";
    HeadlessViewer v(o);
    App& app = v.app();
    std::vector<ViewCommand> got;
    const auto step = [&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        v.frame();
        for (ViewCommand& c : listener.poll(app.table())) got.push_back(std::move(c));
    };
    for (int f = 0; f < 40 && !listener.authenticated(); ++f) step();
    ASSERT_TRUE(listener.authenticated());
    // the listener's state: the driver shows it
    SharedState s = currentState(app);
    s.azimuth = 120, s.elevation = -20, s.zoom = 2;
    listener.sendState(s);
    int frames = 0;
    for (frames = 1; frames <= 3 && app.camera().azimuth != 120.0f; ++frames) step();
    EXPECT_EQ(app.camera().azimuth, 120.0f) << "within 3 frames";
    EXPECT_EQ(app.camera().elevation, -20.0f);
    // the driver's own change (as the panel makes it) goes to the listener, and nothing else
    got.clear();
    app.chooseDimension(*app.table().find("W"));
    app.mapFeature(Feature::SandColour1);
    for (int f = 0; f < 5; ++f) step();
    ASSERT_EQ(got.size(), 1u);
    ASSERT_EQ(got[0].kind, ViewCommand::Kind::Mapping);
    EXPECT_EQ(got[0].mapping->binding(Feature::SandColour1).column, *app.table().find("W"));
    app.camera().azimuth = 30;
    for (int f = 0; f < 5; ++f) step();
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[1].kind, ViewCommand::Kind::Camera);
    EXPECT_EQ(*got[1].azimuth, 30.0f);
}

}  // namespace
}  // namespace vol::viewer
