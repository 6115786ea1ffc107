// Budgets, through the built executable: work whose memory estimate passes --memory-budget is
// refused before it allocates, quickly, with the estimate in the message, and accepted work stays
// within the budget; sources are cut at --max-rows; a query that runs past --timeout, or is
// interrupted, stops; long phases show progress on a terminal and stay silent otherwise.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>

#include "support/process.h"
#include "robustness/sqlite_fixture.h"

namespace vol {
namespace {

using test::CliResult;
using test::runCli;
using test::TempDir;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif
// ASan's shadow memory and slower start: generous factors for time and memory there
constexpr double kSlow = kSanitized ? 4.0 : 1.0;

void expectInputError(const CliResult& r, const std::string& expected) { test::expectInputRefused(r, expected); }

// The seed's 50 hourglasses (seed table H.1) with HD slices of `planes` planes of `texture`^2 texels
// (no level of detail: at 64x48 pixels every glyph would be an impostor, with no stack to slice).
std::vector<std::string> heavyRender(const std::string& out, const std::string& planes, const std::string& texture,
                                     const std::string& budget) {
    return {"render", "-n", "50", "--planes", planes, "--texture", texture, "--width", "64", "--height", "48", "-o", out,
            "--memory-budget", budget, "--no-lod"};
}

TEST(MemoryBudget, SliceStacksPastTheBudgetAreRefusedQuicklyWithTheEstimate) {
    TempDir dir("budget");
    // 512 planes of 1024^2 texels: 1.5 GiB per stack, some 40 GB for the 50 records; it used to
    // allocate until the out-of-memory killer came, half a minute later
    const CliResult r = runCli(heavyRender(dir / "big.png", "512", "1024", "2G"), 60.0);
    expectInputError(r, "more than the memory budget of 2.0 GiB (--memory-budget)");
    EXPECT_LT(r.seconds, 1.0 * kSlow) << r.describe();
    EXPECT_LT(r.maxRssKb, (kSanitized ? 1200L : 400L) << 10) << r.describe();
    // the estimate: N stacks of 512 planes of 1024x1024 3-byte texels
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.err, m, std::regex(R"((\d+) HD slice stacks of up to 512 planes of 1024x1024 texels would need about ([0-9.]+) GiB)")))
        << r.describe();
    const double stacks = std::stod(m[1]), gib = std::stod(m[2]);
    EXPECT_GE(stacks, 2.0);
    EXPECT_NEAR(gib, stacks * 512 * 1024.0 * 1024.0 * 3 / (1u << 30), 0.06 * gib) << r.describe();
    EXPECT_TRUE(test::filesIn(dir.path()).empty());
    // navigation stacks are estimated too
    const CliResult nav = runCli({"render", "-n", "50", "--mode", "nav", "--nav-planes", "512", "--nav-texture", "1024", "--nav-lod", "0",
                                  "--no-lod", "--width", "64", "--height", "48", "-o", dir / "nav.png", "--memory-budget", "1G"},
                                 60.0);
    expectInputError(nav, "navigation slice stacks of up to 512 planes of 1024x1024 texels would need about");
    EXPECT_NE(nav.err.find("lower --nav-planes or --nav-texture"), std::string::npos) << nav.describe();
}

TEST(MemoryBudget, AcceptedWorkStaysWithinTheBudget) {
    // The same scene under the same budget with fewer texels: accepted, and its peak memory is
    // below the budget (the estimate is an upper bound of what the stacks hold).
    TempDir dir("budget");
    const CliResult r = runCli(heavyRender(dir / "ok.png", "128", "256", "1G"), 120.0 * kSlow);
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_TRUE(std::filesystem::exists(dir / "ok.png"));
    if (!kSanitized) {
        EXPECT_LT(r.maxRssKb, 1L << 20) << r.describe();
    }
    // and the same render under a budget below its estimate is refused
    expectInputError(runCli(heavyRender(dir / "no.png", "128", "256", "64M"), 60.0), "more than the memory budget of 64.0 MiB");
}

TEST(MemoryBudget, GlyphsAndTemplatesAreEstimatedToo) {
    TempDir dir("budget");
    // 2 million glyphs' tables and instances, against a 64 MiB budget: refused before they are made
    CliResult r = runCli({"render", "-n", "2000000", "--memory-budget", "64M", "-o", dir / "x.png"}, 120.0);
    expectInputError(r, "more than the memory budget of 64.0 MiB");
    // templates: 1024 levels of continuous shape at d = 64, 256 KiB each, some 1.2 GiB (under the
    // templates' own 4 GiB limit, over the budget)
    r = runCli({"volume", "--templates", "-n", "5000", "-d", "64", "--levels", "1024", "--map", "shape=X", "--memory-budget", "256M"}, 120.0);
    expectInputError(r, "glyph templates of up to 64^3 voxels would need about");
    // the flag's own checks
    for (const char* bad : {"0", "-1G", "12Q", "lots", "150%", "0%", "nan"}) {
        const CliResult b = runCli({"info", "-n", "5", "--memory-budget", bad});
        EXPECT_EQ(b.exitCode, 2) << bad << "\n" << b.describe();
        EXPECT_NE(b.err.find("--memory-budget"), std::string::npos) << b.describe();
    }
    for (const char* good : {"512M", "2GiB", "1073741824", "25%", "1.5G", "8gb"})
        EXPECT_EQ(runCli({"info", "-n", "5", "--memory-budget", good}).exitCode, 0) << good;
}

// Pictures count: a large image, a stereo pair's two eyes and their composed picture, every wall's
// picture, each refused before it is allocated, naming what is over. (A 5000x5000 render under a
// 150 MiB budget peaked at 502 MiB and exited 0.)
TEST(MemoryBudget, PicturesEyesAndWallsAreCounted) {
    TempDir dir("budget");
    CliResult r = runCli({"render", "-n", "10", "--width", "5000", "--height", "5000", "--memory-budget", "150M", "-o", dir / "big.png"}, 60.0);
    expectInputError(r, "a picture of 5000x5000 pixels would need about");
    EXPECT_NE(r.err.find("lower --width and --height"), std::string::npos) << r.describe();
    EXPECT_LT(r.maxRssKb, (kSanitized ? 400L : 150L) << 10) << "allocated before refusing\n" << r.describe();
    EXPECT_FALSE(std::filesystem::exists(dir / "big.png"));
    // the same picture under a budget that holds it is drawn
    if (!kSanitized) {
        r = runCli({"render", "-n", "10", "--width", "2000", "--height", "2000", "--memory-budget", "400M", "-o", dir / "ok.png"}, 120.0);
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        EXPECT_LT(r.maxRssKb, 400L << 10) << r.describe();
    }
    // a stereo pair: two eyes and the pair, more than one picture of the same size
    r = runCli({"render", "-n", "10", "--width", "3000", "--height", "3000", "--stereo", "side-by-side", "--memory-budget", "256M",
                "-o", dir / "pair.png"}, 60.0);
    expectInputError(r, "a stereo pair of pictures of 3000x3000 pixels would need about");
    // walls: each one's picture, all held until the frame is written
    const std::string config = dir.file("walls.json", R"({"walls": [
        {"name": "a", "lower_left": [-1, 0, -1], "lower_right": [1, 0, -1], "upper_left": [-1, 2, -1], "pixels": [3000, 3000]},
        {"name": "b", "lower_left": [1, 0, -1], "lower_right": [1, 0, 1], "upper_left": [1, 2, -1], "pixels": [3000, 3000]}],
        "head": [0, 1, 0]})");
    r = runCli({"wall", "--config", config, "-n", "10", "-o", dir / "w", "--memory-budget", "150M"}, 60.0);
    expectInputError(r, "the pictures of 2 walls would need about");
    for (const std::string& f : test::filesIn(dir.path())) EXPECT_EQ(f.rfind("w-", 0), std::string::npos) << f << " written";
}

TEST(MemoryBudget, AWideTableIsCheckedAsItGrows) {
    // 2000 columns: the columns' memory is checked every million values, not every 65536 rows
    TempDir dir("wide");
    std::string header, row;
    for (int c = 0; c < 2000; ++c) header += (c ? ",c" : "c") + std::to_string(c), row += c ? ",1.5" : "1.5";
    std::string csv = header + "\n";
    for (int r = 0; r < 8000; ++r) csv += row + "\n";
    const CliResult r = runCli({"info", "--data", dir.file("wide.csv", csv), "--memory-budget", kSanitized ? "200M" : "96M"}, 120.0);
    // refused by the row check ("N rows of 2000 columns would need about ...") or, where the
    // process's own memory is larger (sanitizers), by the check after each chunk read
    expectInputError(r, "more than the memory budget of");
    EXPECT_TRUE(r.err.find("rows of 2000 columns would need about") != std::string::npos ||
                r.err.find("reading " + dir / "wide.csv" + ": ") != std::string::npos)
        << r.describe();
    EXPECT_LT(r.maxRssKb, (kSanitized ? 900L : 200L) << 10) << r.describe();
}

std::string makeDb(const TempDir& dir) { return test::makeSqliteDb(dir); }

constexpr const char* kEndless = "WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c) SELECT x, x * 0.5 AS y FROM c";
constexpr const char* kSlowCount =
    "WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c WHERE x < 1000000000000) SELECT count(*) AS n FROM c";

TEST(MaxRows, AnEndlessQueryIsCutAtTheLimit) {
    TempDir dir("rows");
    const std::string db = makeDb(dir);
    CliResult r = runCli({"info", "--data", db, "--query", kEndless, "--max-rows", "100000"}, 30.0);
    expectInputError(r, "more than 100000 rows (--max-rows 100000)");
    EXPECT_LT(r.seconds, 5.0 * kSlow);
    // with the stated default, 10,000,000 rows: bounded time and memory, not growing for ever (the
    // sanitizer build, some ten times slower, would first meet the 60 s timeout: it counts to 1,000,000;
    // the timeout is raised so that a loaded machine meets the row limit, not the clock)
    if (!kSanitized) {
        r = runCli({"info", "--data", db, "--query", kEndless, "--timeout", "400"}, 420.0);
        expectInputError(r, "more than 10000000 rows (--max-rows 10000000)");
    } else {
        r = runCli({"info", "--data", db, "--query", kEndless, "--max-rows", "1000000"}, 300.0);
        expectInputError(r, "more than 1000000 rows (--max-rows 1000000)");
    }
    if (!kSanitized) {
        EXPECT_LT(r.maxRssKb, 600L << 10) << r.describe();
    }
    // a CSV file and a table, too
    std::string csv = "a,b\n";
    for (int i = 0; i < 1000; ++i) csv += std::to_string(i) + ",1\n";
    expectInputError(runCli({"info", "--data", dir.file("rows.csv", csv), "--max-rows", "999"}), "rows.csv: more than 999 rows");
    EXPECT_EQ(runCli({"info", "--data", dir / "rows.csv", "--max-rows", "1000"}).exitCode, 0);
    expectInputError(runCli({"info", "--data", db, "--table", "t", "--max-rows", "1"}), "more than 1 rows");
}

TEST(Timeout, ASlowSqliteQueryStopsAtTheTimeout) {
    TempDir dir("timeout");
    const std::string db = makeDb(dir);
    const CliResult r = runCli({"info", "--data", db, "--query", kSlowCount, "--timeout", "1"}, 60.0);
    expectInputError(r, "the query ran longer than 1 s (--timeout) and was stopped");
    EXPECT_LT(r.seconds, 3.0 * kSlow) << r.describe();
}

TEST(Timeout, SigintAndSigtermStopASqliteQuery) {
    TempDir dir("signal");
    const std::string db = makeDb(dir);
    for (int sig : {SIGINT, SIGTERM}) {
        test::CliOptions o;
        o.timeoutSeconds = 60.0;
        o.signal = sig;
        o.signalAfterSeconds = 0.5 * kSlow;
        const CliResult r = runCli({"info", "--data", db, "--query", kSlowCount, "--timeout", "0"}, o);
        EXPECT_EQ(r.exitCode, 128 + sig) << r.describe();
        EXPECT_NE(r.err.find("interrupted by"), std::string::npos) << r.describe();
        EXPECT_LT(r.seconds, 0.5 * kSlow + 2.0) << r.describe();
    }
}

TEST(Progress, LongPhasesShowProgressOnATerminalOnly) {
    TempDir dir("progress");
    const std::string fifo = dir / "slow.csv";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    // A source that takes about two seconds to arrive: the reading phase passes the one-second mark.
    for (bool terminal : {true, false}) {
        SCOPED_TRACE(terminal ? "terminal" : "pipe");
        std::thread writer = test::writeFifoWhenRead(fifo, "X,Y,Z\n0.1,0.2,0.3\n0.4,0.5,0.6\n", 2.0);
        test::CliOptions o;
        o.timeoutSeconds = 60.0;
        o.stderrOnTerminal = terminal;
        o.env = {"VOL_PROGRESS="};  // not forced either way
        const CliResult r = runCli({"render", "--data", fifo, "-o", dir / "p.png", "--width", "40", "--height", "30", "-d", "8"}, o);
        writer.join();
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        const bool shown = r.err.find("reading " + fifo + ": 1.") != std::string::npos;
        EXPECT_EQ(shown, terminal) << r.describe();
        EXPECT_EQ(r.err.find("done in") != std::string::npos, terminal) << r.describe();
        EXPECT_NE(r.err.find("wrote "), std::string::npos) << r.describe();
    }
}

}  // namespace
}  // namespace vol
