// Lines over loopback TCP (vol/io/line_link.h): the bounds on what comes in (line length, rate, one
// client at a time) and the client's queue before it is connected.
#include "vol/io/line_link.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "vol/base/error.h"

namespace vol {
namespace {

// Polls both ends until `done` (at most about two seconds); the server's events in order.
template <class F>
std::vector<LineEvent> pump(LineServer& server, LineClient& client, F done, std::vector<LineEvent>* clientEvents = nullptr) {
    std::vector<LineEvent> got;
    for (int i = 0; i < 400 && !done(got); ++i) {
        for (LineEvent& e : client.poll())
            if (clientEvents) clientEvents->push_back(std::move(e));
        for (LineEvent& e : server.poll()) got.push_back(std::move(e));
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return got;
}

std::size_t count(const std::vector<LineEvent>& events, LineEvent::Kind kind) {
    std::size_t n = 0;
    for (const LineEvent& e : events) n += e.kind == kind;
    return n;
}

TEST(LineLink, LinesQueuedBeforeConnectingArriveInOrderAndAnswersComeBack) {
    LineServer server("127.0.0.1", 0);
    EXPECT_TRUE(server.loopback());
    LineClient client("127.0.0.1", server.port());
    client.send("first");
    client.send("second");
    const auto got = pump(server, client, [](const auto& g) { return count(g, LineEvent::Kind::Line) >= 2; });
    ASSERT_EQ(count(got, LineEvent::Kind::Connected), 1u);
    ASSERT_EQ(count(got, LineEvent::Kind::Line), 2u);
    EXPECT_EQ(got[1].text, "first");
    EXPECT_EQ(got[2].text, "second");
    server.send("answer");
    std::vector<LineEvent> back;
    pump(server, client, [&](const auto&) { return count(back, LineEvent::Kind::Line) >= 1; }, &back);
    ASSERT_EQ(count(back, LineEvent::Kind::Line), 1u);
}

TEST(LineLink, ALineTooLongIsRefusedAndTheNextOneTaken) {
    LineServer server("127.0.0.1", 0, {.maxLineBytes = 1000});
    LineClient client("127.0.0.1", server.port());
    client.send(std::string(5000, 'x'));
    client.send("short");
    const auto got = pump(server, client, [](const auto& g) { return count(g, LineEvent::Kind::Line) >= 1; });
    EXPECT_EQ(count(got, LineEvent::Kind::Refused), 1u);
    ASSERT_EQ(count(got, LineEvent::Kind::Line), 1u);
    EXPECT_EQ(got.back().text, "short");
}

TEST(LineLink, LinesBeyondTheRateAreRefused) {
    LineServer server("127.0.0.1", 0, {.linesPerSecond = 5});
    LineClient client("127.0.0.1", server.port());
    for (int i = 0; i < 20; ++i) client.send("line");
    const auto got = pump(server, client, [](const auto& g) { return count(g, LineEvent::Kind::Line) + count(g, LineEvent::Kind::Refused) >= 20; });
    EXPECT_LE(count(got, LineEvent::Kind::Line), 7u);  // the burst of 5, and what the rate gave back meanwhile
    EXPECT_GE(count(got, LineEvent::Kind::Refused), 13u);
}

TEST(LineLink, OneClientAtATime) {
    LineServer server("127.0.0.1", 0);
    LineClient first("127.0.0.1", server.port());
    pump(server, first, [&](const auto&) { return server.connected(); });
    ASSERT_TRUE(server.connected());
    LineClient second("127.0.0.1", server.port());
    std::vector<LineEvent> told;
    const auto got = pump(server, second, [&](const auto& g) { return count(g, LineEvent::Kind::Refused) >= 1 && count(told, LineEvent::Kind::Line) >= 1; }, &told);
    EXPECT_EQ(count(got, LineEvent::Kind::Refused), 1u);
    bool busy = false;
    for (const LineEvent& e : told) busy = busy || e.text.find("another client") != std::string::npos;
    EXPECT_TRUE(busy);
    EXPECT_EQ(server.clientName().empty(), false);
}

TEST(LineLink, BadAddressesAndPortsAreRefused) {
    EXPECT_THROW(LineServer("localhost", 0), InputError);  // an IPv4 address, not a name
    EXPECT_THROW(LineServer("127.0.0.1", 70000), InputError);
    EXPECT_THROW(LineClient("example.org", 80), InputError);
    EXPECT_THROW(parseHostPort("127.0.0.1", "--remote"), InputError);
    EXPECT_THROW(parseHostPort("127.0.0.1:0", "--remote"), InputError);
    EXPECT_EQ(parseHostPort("127.0.0.1:5555", "--remote"), std::make_pair(std::string("127.0.0.1"), 5555));
    EXPECT_FALSE(isLoopbackAddress("0.0.0.0"));
    EXPECT_TRUE(isLoopbackAddress("127.0.0.2"));
}

}  // namespace
}  // namespace vol
