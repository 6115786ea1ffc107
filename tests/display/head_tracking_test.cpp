// Head positions (io/head_tracking.h): the text format, files naming their bad lines, UDP datagrams
// where the newest position wins and what is not a position is counted, not fatal.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <ifaddrs.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "support/temp_dir.h"
#include "vol/base/error.h"
#include "vol/io/head_tracking.h"

using ::testing::HasSubstr;

namespace vol {
namespace {

TEST(HeadTracking, ParsesThreeNumbersSpacedOrCommaSeparated) {
    EXPECT_EQ(parseHeadPosition("0.5 1.6 -0.25"), glm::vec3(0.5f, 1.6f, -0.25f));
    EXPECT_EQ(parseHeadPosition("  1,2,3\r\n"), glm::vec3(1, 2, 3));
    EXPECT_EQ(parseHeadPosition("1, 2 ,3"), glm::vec3(1, 2, 3));
    EXPECT_EQ(parseHeadPosition("-1e2 0 1e-3"), glm::vec3(-100.0f, 0.0f, 0.001f));
    for (const char* bad : {"", "1 2", "1 2 3 4", "1 2 x", "nan 0 0", "inf 0 0", "1e300 0 0", "1001 0 0", "1,,2,3", "1 2 3,", "0x1 0 0"})
        EXPECT_FALSE(parseHeadPosition(bad).has_value()) << '"' << bad << '"';
    // the bound on both signs and every axis: +-1000 in, beyond it out
    EXPECT_EQ(parseHeadPosition("1000 -1000 1000"), glm::vec3(1000, -1000, 1000));
    EXPECT_EQ(parseHeadPosition("-1000 1000 -1000"), glm::vec3(-1000, 1000, -1000));
    for (const char* beyond : {"-1001 0 0", "0 1001 0", "0 -1001 0", "0 0 1001", "0 0 -1001", "-1000.5 0 0", "-inf 0 0", "0 0 -nan"})
        EXPECT_FALSE(parseHeadPosition(beyond).has_value()) << '"' << beyond << '"';
}

TEST(HeadTracking, AFileHasAFramePerLineAndNamesItsBadLine) {
    test::TempDir dir;
    const auto good = dir.write("heads.txt", "# tracked\n0 0 0\n\n0.2,0,0.1\n  0.4 0.1 0\n");
    const std::vector<glm::vec3> frames = readHeadFile(good.string());
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(frames[1], glm::vec3(0.2f, 0.0f, 0.1f));
    const auto bad = dir.write("bad.txt", "0 0 0\n0 0 nan\n");
    try {
        readHeadFile(bad.string());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("bad.txt: line 2: expected a head position"));
    }
    EXPECT_THROW(readHeadFile(dir.write("empty.txt", "# nothing\n").string()), InputError);
    EXPECT_THROW(readHeadFile(dir.path().string()), InputError);  // a directory
}

// The frame limit at its edge: kMaxHeadFrames positions are read, one more is refused naming the limit.
TEST(HeadTracking, AFileHoldsAtMostTheFrameLimit) {
    test::TempDir dir;
    std::string lines;
    for (std::size_t i = 0; i < kMaxHeadFrames; ++i) lines += "0 0 0\n";
    EXPECT_EQ(readHeadFile(dir.write("full.txt", lines).string()).size(), kMaxHeadFrames);
    try {
        readHeadFile(dir.write("over.txt", lines + "0 0 0\n").string());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("over.txt: more than 100000 head positions (frames)"));
    }
}

void send(int port, const std::string& text, in_addr to = in_addr{htonl(INADDR_LOOPBACK)}) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr = to;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    EXPECT_EQ(::sendto(fd, text.data(), text.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a), static_cast<ssize_t>(text.size()));
    ::close(fd);
}

TEST(HeadTracking, UdpTakesTheNewestPositionAndCountsTheRest) {
    UdpHeadReceiver r(0);
    ASSERT_GT(r.port(), 0);
    EXPECT_FALSE(r.newest(0).has_value());
    send(r.port(), "0.1 0.2 0.3");
    send(r.port(), "not a position");
    send(r.port(), std::string(4000, '1'));  // longer than a datagram may be
    send(r.port(), "0.4,0.5,0.6");
    const auto p = r.newest(2000);
    ASSERT_TRUE(p.has_value());
    // the datagrams arrive in order on the loopback: wait until all four have been taken
    for (int i = 0; i < 100 && r.received() < 4; ++i) r.newest(20), ::usleep(10000);
    EXPECT_EQ(r.received(), 4u);
    EXPECT_EQ(r.ignored(), 2u);
    EXPECT_EQ(*r.newest(0), glm::vec3(0.4f, 0.5f, 0.6f));
    send(r.port(), "1 1 1");
    for (int i = 0; i < 100 && r.received() < 5; ++i) r.newest(20), ::usleep(10000);
    EXPECT_EQ(*r.newest(0), glm::vec3(1, 1, 1));
    // the port is taken now
    EXPECT_THROW(UdpHeadReceiver{r.port()}, InputError);
}

// The receiver listens on the loopback address unless told otherwise: a datagram to another address of
// this machine (as one from the network would come) is not taken; on 0.0.0.0 it is.
TEST(HeadTracking, UdpListensOnTheLoopbackAddressUnlessToldOtherwise) {
    UdpHeadReceiver local(0);
    EXPECT_EQ(local.address(), "127.0.0.1");
    send(local.port(), "0.1 0.2 0.3");
    EXPECT_TRUE(local.newest(2000).has_value());
    try {
        UdpHeadReceiver{0, "localhost"};
        FAIL() << "a name, not an address";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("UDP address localhost: expected an IPv4 address such as 127.0.0.1"));
    }
    EXPECT_THROW((UdpHeadReceiver{0, "300.1.1.1"}), InputError);
    // another address of this machine, when it has one
    std::optional<in_addr> other;
    ifaddrs* list = nullptr;
    if (::getifaddrs(&list) == 0) {
        for (ifaddrs* i = list; i && !other; i = i->ifa_next)
            if (i->ifa_addr && i->ifa_addr->sa_family == AF_INET) {
                const in_addr a = reinterpret_cast<const sockaddr_in*>(i->ifa_addr)->sin_addr;
                if ((ntohl(a.s_addr) >> 24) != 127) other = a;
            }
        ::freeifaddrs(list);
    }
    if (!other) GTEST_SKIP() << "no address but the loopback one to send to";
    UdpHeadReceiver loopbackOnly(0);
    send(loopbackOnly.port(), "0.4 0.5 0.6", *other);
    EXPECT_FALSE(loopbackOnly.newest(300).has_value()) << "a datagram to another address reached the loopback-only receiver";
    UdpHeadReceiver every(0, "0.0.0.0");
    EXPECT_EQ(every.address(), "0.0.0.0");
    send(every.port(), "0.4 0.5 0.6", *other);
    EXPECT_TRUE(every.newest(2000).has_value());
}

}  // namespace
}  // namespace vol
