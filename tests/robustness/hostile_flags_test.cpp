// Every float that reaches geometry, from a flag of render or pick or from a viewer script command,
// is finite and in its range, or the command exits 2 with a message naming the flag (or the script's
// line, command and argument): table-driven over NaN, infinities, huge, tiny and negative values,
// through the built executable, each case without a signal and in under 5 s. Also: flag errors
// exit 2 (not CLI11's own codes), whole-number flags refuse a sign instead of wrapping around, and
// failures that are not the input's fault exit 4 with a message instead of aborting.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.h"

namespace vol {
namespace {

using test::CliResult;
using test::runCli;
using test::TempDir;

constexpr double kCaseSeconds = 5.0;

struct FloatFlag {
    std::string command;   // render or pick
    std::string flag;
    int components;        // 1, or 3 for --target X,Y,Z, 2 for --at PX,PY
    std::string good;      // a valid component value
    std::string below;     // a value just below the range (negative for flags starting at 0)
    std::string above;     // a value just above the range
};

// How a table row reads in test names and messages.
void PrintTo(const FloatFlag& f, std::ostream* os) { *os << f.command << ' ' << f.flag; }

const std::vector<FloatFlag>& floatFlags() {
    static const std::vector<FloatFlag> f = {
        {"render", "--azimuth", 1, "30", "-360.5", "360.5"},
        {"render", "--elevation", 1, "20", "-89.5", "89.5"},
        {"render", "--zoom", 1, "1", "-1", "1000.5"},
        {"render", "--fov", 1, "40", "-40", "150.5"},
        {"render", "--glyph-size", 1, "0.04", "-0.04", "1.5"},
        {"render", "--glass-opacity", 1, "0.2", "-0.1", "1.1"},
        {"render", "--nav-lod", 1, "3", "-3", "1000.5"},
        {"render", "--impostor-pixels", 1, "12", "-1", "4097"},
        {"render", "--near-spacing", 1, "2.5", "-0.5", "5000"},
        {"render", "--plane-pixels", 1, "1", "0.2", "64.5"},
        {"render", "--target", 3, "0.5", "-100.5", "100.5"},
        {"render", "--timeout", 1, "5", "-1", "1e8"},
        {"render", "--focal-distance", 1, "3", "-1", "1000.5"},
        {"render", "--eye-separation", 1, "0.1", "-0.1", "10.5"},
        {"pick", "--azimuth", 1, "30", "-360.5", "360.5"},
        {"pick", "--elevation", 1, "20", "-89.5", "89.5"},
        {"pick", "--zoom", 1, "1", "-0.5", "1e4"},
        {"pick", "--fov", 1, "40", "0", "180"},
        {"pick", "--glyph-size", 1, "0.04", "-1", "2"},
        {"pick", "--glass-opacity", 1, "0.2", "-1", "2"},
        {"pick", "--nav-lod", 1, "3", "-1", "1e6"},
        {"pick", "--impostor-pixels", 1, "12", "-12", "1e5"},
        {"pick", "--near-spacing", 1, "2.5", "-1", "4096.5"},
        {"pick", "--plane-pixels", 1, "1", "0", "100"},
        {"pick", "--target", 3, "0.5", "-1e3", "1e3"},
        {"pick", "--at", 2, "10", "-1", "16385"},
        {"pick", "--timeout", 1, "5", "-0.5", "2e7"},
    };
    return f;
}

// Values no float flag may take: not numbers, not finite, beyond float and double, or garbage.
const std::vector<std::string>& hostileValues() {
    static const std::vector<std::string> v = {"nan",  "NaN",   "-nan",  "nan(0x7)", "inf",    "-inf", "+inf",  "infinity",
                                               "1e39", "-1e39", "1e308", "1e400",    "-1e400", "1e30", "-1e30", "3.5e38",
                                               "0x10", "1.5x",  "",      " 1",       "--",     "1e",   "."};
    return v;
}

std::vector<std::string> baseArgs(const FloatFlag& f, const std::string& out) {
    std::vector<std::string> a = {f.command, "-n", "5", "--width", "40", "--height", "30", "-d", "8", "--planes", "2", "--texture", "4"};
    if (f.command == "render") a.insert(a.end(), {"-o", out});
    if (f.command == "pick" && f.flag != "--at") a.insert(a.end(), {"--at", "10,10"});
    return a;
}

// value in component `k` of the flag, the good value in the others
std::string compose(const FloatFlag& f, int k, const std::string& value) {
    std::string s;
    for (int i = 0; i < f.components; ++i) s += (i ? "," : "") + (i == k ? value : f.good);
    return s;
}

void expectRefused(const CliResult& r, const std::string& flag, const std::string& what) {
    SCOPED_TRACE(what);
    EXPECT_EQ(r.signal, 0) << "crashed\n" << r.describe();
    EXPECT_FALSE(r.timedOut) << r.describe();
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("volumetrics: error:"), std::string::npos) << r.describe();
    EXPECT_NE(r.err.find(flag), std::string::npos) << "the message should name " << flag << "\n" << r.describe();
    EXPECT_LT(r.seconds, kCaseSeconds) << r.describe();
    EXPECT_LT(r.err.size(), 1024u) << r.describe();
}

// One test per flag (each its own ctest case, so the table runs in parallel and within the time limit).
class HostileFloatFlag : public ::testing::TestWithParam<FloatFlag> {};

TEST_P(HostileFloatFlag, NaNInfinityHugeAndNegativeAreRefusedNamingTheFlag) {
    const FloatFlag& f = GetParam();
    TempDir dir("flags");
    const std::string out = dir / "out.png";
    int cases = 0;
    std::vector<std::string> values = hostileValues();
    values.push_back(f.below);
    values.push_back(f.above);
    for (int k = 0; k < f.components; ++k)
        for (const std::string& v : values) {
            if (v.empty() && f.components > 1) continue;  // "10," is one value short: CLI11's own count error
            std::vector<std::string> args = baseArgs(f, out);
            args.insert(args.end(), {f.flag, compose(f, k, v)});
            expectRefused(runCli(args, 20.0), f.flag, f.command + " " + f.flag + " " + compose(f, k, v));
            ++cases;
        }
    EXPECT_GE(cases, 25 * f.components - (f.components > 1 ? f.components : 0));
    EXPECT_TRUE(test::filesIn(dir.path()).empty()) << "a refused render wrote a file";
}

INSTANTIATE_TEST_SUITE_P(RenderAndPick, HostileFloatFlag, ::testing::ValuesIn(floatFlags()),
                         [](const ::testing::TestParamInfo<FloatFlag>& info) {
                             std::string name = info.param.command + "_";
                             for (char c : info.param.flag)
                                 if (c != '-') name += c;
                             return name;
                         });

TEST(HostileFloatFlags, EveryFloatFlagIsInTheTable) {
    // --help lists each flag with its type: every FLOAT flag of render and pick must be in the table above
    for (const std::string command : {"render", "pick"}) {
        const CliResult help = runCli({command, "--help"}, 20.0);
        ASSERT_EQ(help.exitCode, 0) << help.describe();
        std::set<std::string> listed, tabled;
        const std::regex line(R"(^\s+(?:-\w,)?(--[a-z-]+)(?:,--[a-z-]+)* FLOAT)");
        std::istringstream in(help.out);
        for (std::string l; std::getline(in, l);) {
            std::smatch m;
            if (std::regex_search(l, m, line)) listed.insert(m[1]);
        }
        for (const FloatFlag& f : floatFlags())
            if (f.command == command) tabled.insert(f.flag);
        EXPECT_EQ(listed, tabled) << help.out;
    }
}

TEST(HostileFloatFlags, ValuesAtTheEdgesOfEachRangeAreAccepted) {
    // The checks must not refuse what is valid: each flag at its bounds (and 1e-999, which is 0).
    TempDir dir("edges");
    const std::vector<std::pair<std::string, std::string>> edges = {
        {"--azimuth", "-360"}, {"--azimuth", "360"},      {"--elevation", "-89"},   {"--elevation", "89"}, {"--zoom", "0.01"},
        {"--zoom", "1000"},    {"--fov", "5"},            {"--fov", "150"},         {"--glyph-size", "0.001"},
        {"--glyph-size", "1"}, {"--glass-opacity", "0"},  {"--glass-opacity", "1"}, {"--nav-lod", "0"},
        {"--nav-lod", "1e-999"}, {"--target", "-100,0,100"}, {"--azimuth", "+12.5e1"}};
    for (const auto& [flag, value] : edges) {
        SCOPED_TRACE(flag + " " + value);
        // a navigation flag with --mode nav, the rest in HD (a flag the mode would ignore is refused)
        const bool nav = flag.starts_with("--nav");
        const CliResult r = runCli({"render", "-n", "5", "--width", "40", "--height", "30", "-d", "8", nav ? "--nav-planes" : "--planes", "2",
                                    nav ? "--nav-texture" : "--texture", "4", "--mode", nav ? "nav" : "hd", "-o", dir / "edge.png",
                                    "--perspective", flag, value},
                                   30.0);
        EXPECT_EQ(r.exitCode, 0) << r.describe();
    }
    const CliResult r = runCli({"pick", "-n", "5", "--width", "40", "--height", "30", "-d", "8", "--at", "39,29"}, 30.0);
    EXPECT_EQ(r.exitCode, 0) << r.describe();
}

TEST(HostileFloatFlags, PickOutsideTheImageIsRefused) {
    for (const char* at : {"40,10", "10,30", "16384,16384"}) {
        const CliResult r = runCli({"pick", "-n", "5", "--width", "40", "--height", "30", "--at", at}, 20.0);
        expectRefused(r, "--at", at);
        EXPECT_NE(r.err.find("outside the 40x30 image"), std::string::npos) << r.describe();
    }
}

TEST(HostileFloatFlags, VolumeShapeAndSand) {
    for (const char* flag : {"--shape", "--sand"})
        for (const char* v : {"nan", "inf", "-0.5", "1.5", "1e39"})
            expectRefused(runCli({"volume", "-d", "8", flag, v}, 20.0), flag, std::string(flag) + " " + v);
}

#ifdef VOL_TEST_HAVE_VIEWER
// The viewer's script commands take the same checks: refused while the script is read, before any
// window or OpenGL context, with exit 2 and the script's line, command and argument.
TEST(HostileScriptNumbers, EveryNumericArgumentOfEveryCommand) {
    TempDir dir("script");
    struct Arg {
        std::string command;  // the command with a placeholder @ for the argument under test
        std::string argument;
        std::string below, above;  // just outside its range
    };
    const std::vector<Arg> args = {
        {"camera @ 20 1", "AZ", "-360.5", "361"},  {"camera 30 @ 1", "EL", "-90", "89.5"},
        {"camera 30 20 @", "ZOOM", "-1", "1001"},  {"wheel @", "N", "-101", "100.5"},
        {"click-view @ 10", "X", "-1", "16385"},   {"click-view 10 @", "Y", "-0.5", "1e5"},
        {"drag-view @ 1 2 3", "X0", "-1", "2e4"},  {"drag-view 1 @ 2 3", "Y0", "-1", "2e4"},
        {"drag-view 1 2 @ 3", "X1", "-1", "2e4"},  {"drag-view 1 2 3 @", "Y1", "-1", "2e4"},
        {"wait @", "N", "0", "100001"},            {"key R @", "FRAMES", "-1", "1e6"},
        {"click-glyph @", "I", "-1", "1e10"},      {"expect-glyphs @", "N", "-5", "2e9"}};
    const std::vector<std::string> hostile = {"nan", "-nan", "inf", "-inf", "1e39", "1e400", "-1e30", "1e9999", "x", "0x10"};
    int cases = 0;
    for (const Arg& a : args) {
        std::vector<std::string> values = hostile;
        values.push_back(a.below);
        values.push_back(a.above);
        for (const std::string& v : values) {
            std::string line = a.command;
            line.replace(line.find('@'), 1, v);
            const std::string script = dir.file("s.script", "wait 1\n# a comment\n" + line + "\nquit\n");
            const CliResult r = runCli({"view", "--headless", "-n", "5", "--script", script}, 20.0);
            const std::string command = line.substr(0, line.find(' '));
            expectRefused(r, "s.script:3: " + command + ": " + a.argument + ":", line);
            ++cases;
        }
    }
    EXPECT_EQ(cases, 168);
}

TEST(HostileScriptNumbers, WordsOutsideTheirSetsAndArgumentCounts) {
    TempDir dir("script");
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"drag-view 1 2 3 4 middle", "BUTTON: unknown value \"middle\""},
        {"expect-mode fast", "MODE: unknown value \"fast\""},
        {"key Q 0", "FRAMES: expected a whole number in 1..100000"},
        {"key F13", "NAME: unknown key \"F13\""},
        {"wait 1.5", "not a whole number"},
        {"camera 1 2", "camera takes 3 argument(s), got 2"},
        {"wait-hd now", "wait-hd takes 0 argument(s), got 1"},
        {std::string(5000, 'x'), "unknown command \"xxxx"},
        {"type caf\xE9", "invalid UTF-8"}};
    for (const auto& [line, expected] : bad) {
        const std::string script = dir.file("w.script", line + "\n");
        const CliResult r = runCli({"view", "--headless", "-n", "5", "--script", script}, 20.0);
        expectRefused(r, "w.script:1: ", line.substr(0, 40));
        EXPECT_NE(r.err.find(expected), std::string::npos) << line.substr(0, 40) << "\n" << r.describe();
    }
}
#endif

TEST(FlagErrors, ExitTwoNotCliElevensCodes) {
    // A range error, a conversion error, an unknown flag, a missing required flag: all exit 2.
    const std::vector<std::vector<std::string>> cases = {
        {"volume", "-d", "100000"},           {"volume", "-d", "abc"},       {"render", "--width", "0"},
        {"render", "--planes", "9999"},       {"render", "--nav-min-planes", "0"}, {"render", "--frobnicate"},
        {"pick", "-n", "5"},                  {"render", "--mode", "fast"},  {"render", "--width", "99999999999999999999"},
        {"bench", "--frames", "0"},           {"info", "--memory-budget", "lots"}, {"info", "--timeout", "nan"},
        {"info", "--max-rows", "0"}};
    for (const auto& args : cases) {
        const CliResult r = runCli(args, 20.0);
        SCOPED_TRACE(args[0] + " " + args[1] + " " + args.back());
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_EQ(r.signal, 0) << r.describe();
        EXPECT_NE(r.err.find("volumetrics: error:"), std::string::npos) << r.describe();
    }
    for (const std::vector<std::string>& ok : {std::vector<std::string>{"--help"}, {"render", "--help"}, {"--version"}, {"view", "--help"}}) {
        const CliResult r = runCli(ok, 20.0);
        EXPECT_EQ(r.exitCode, 0) << ok.front() << "\n" << r.describe();
    }
}

// A limit that has no "off" says so, with its default, when asked to be 0.
TEST(FlagErrors, MaxRowsZeroNamesTheDefault) {
    const CliResult r = runCli({"info", "--max-rows", "0"}, 20.0);
    test::expectInputRefused(r, "--max-rows: expected at least 1 (there is no unlimited setting; the default is 10000000)");
}

TEST(FlagErrors, WholeNumbersRefuseASignInsteadOfWrappingAround) {
    TempDir dir("wrap");
    const std::vector<std::vector<std::string>> cases = {
        {"info", "-n", "-1"},         {"info", "--records", "-5"},   {"info", "--seed", "-1"},
        {"render", "--limit", "-1"},  {"generate", "2sphere", "-n", "-1", "-o", dir / "g.csv"},
        {"bench", "-n", "-1"},        {"info", "--max-rows", "-10"}, {"info", "-n", "1.5"},
        {"info", "-n", "1e3"},        {"info", "-n", "18446744073709551616"}};
    for (const auto& args : cases) {
        const CliResult r = runCli(args, 20.0);
        SCOPED_TRACE(args[1] + " " + args[2]);
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_EQ(r.signal, 0) << r.describe();
        // no 18446744073709551615 (what -1 wraps to) in the message: the value as given
        EXPECT_EQ(r.err.find("18446744073709551615"), std::string::npos) << r.describe();
        EXPECT_NE(r.err.find("expected a whole number"), std::string::npos) << r.describe();
    }
    EXPECT_TRUE(test::filesIn(dir.path()).empty());
}

TEST(Failures, AnOpenGlFailureExitsFourWithAMessageInsteadOfAborting) {
    // A driver that offers a 4.3 context but compiles only old GLSL: the GL renderer's
    // std::runtime_error used to escape main and abort the process (SIGABRT).
    TempDir dir("gl");
    test::CliOptions o;
    o.timeoutSeconds = 120.0;
    o.env = {"MESA_GL_VERSION_OVERRIDE=4.3", "MESA_GLSL_VERSION_OVERRIDE=140"};
    const CliResult r = runCli({"render", "--backend", "gl", "-n", "5", "--width", "40", "--height", "30", "-o", dir / "g.png"}, o);
    EXPECT_EQ(r.signal, 0) << r.describe();
    if (r.err.find("built without OpenGL") != std::string::npos) GTEST_SKIP() << "built without OpenGL";
    // A machine without EGL has no driver to fail: the same exit status, for the reason it has.
    EXPECT_EQ(r.exitCode, 4) << r.describe();
    if (r.err.find("no EGL display") != std::string::npos || r.err.find("no EGL library") != std::string::npos)
        GTEST_SKIP() << "no EGL here: " << r.err;
    EXPECT_NE(r.err.find("volumetrics: error:"), std::string::npos) << r.describe();
    EXPECT_NE(r.err.find("gl::Renderer"), std::string::npos) << r.describe();
    EXPECT_TRUE(test::filesIn(dir.path()).empty());
    // A context that cannot be made at all is the environment's failure too, not bad input.
    o.env = {"MESA_GL_VERSION_OVERRIDE=3.3"};
    const CliResult none = runCli({"render", "--backend", "gl", "-n", "5", "--width", "40", "--height", "30", "-o", dir / "g.png"}, o);
    EXPECT_EQ(none.exitCode, 4) << none.describe();
    EXPECT_NE(none.err.find("no OpenGL 4.3 context"), std::string::npos) << none.describe();
}

#ifdef VOL_TEST_HAVE_VIEWER
TEST(Failures, ViewTellsInputErrorsFromRuntimeOnes) {
    TempDir dir("view");
    test::CliOptions o;
    o.timeoutSeconds = 120.0;
    // bad input: 2
    const std::string bad = dir.file("bad.script", "frobnicate\n");
    CliResult r = runCli({"view", "--headless", "-n", "5", "--script", bad}, o);
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("bad.script:1: unknown command \"frobnicate\""), std::string::npos) << r.describe();
    r = runCli({"view", "--headless", "-n", "5", "--script", dir / "absent.script"}, o);
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("absent.script: no such file"), std::string::npos) << r.describe();
    // no window system (no DISPLAY) or no usable OpenGL: the environment, 4
    o.env = {"DISPLAY=", "WAYLAND_DISPLAY="};
    r = runCli({"view", "-n", "5"}, o);
    EXPECT_EQ(r.signal, 0) << r.describe();
    EXPECT_EQ(r.exitCode, 4) << r.describe();
    EXPECT_NE(r.err.find("no window system"), std::string::npos) << r.describe();
    o.env = {"MESA_GL_VERSION_OVERRIDE=4.3", "MESA_GLSL_VERSION_OVERRIDE=140"};
    r = runCli({"view", "--headless", "-n", "5", "--script", dir.file("ok.script", "wait 1\n")}, o);
    EXPECT_EQ(r.signal, 0) << r.describe();
    EXPECT_EQ(r.exitCode, 4) << r.describe();
}
#endif

}  // namespace
}  // namespace vol
