// The viewer script parser (apps/viewer/script_parse.h) on its own: every numeric argument is
// checked against its rule, words against their sets, and the messages name the script, the line,
// the command and the argument. Also replays the view-script fuzz seeds and kept crashers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "support/errors.h"
#include "fuzz_script_checks.h"
#include "support/process.h"
#include "script_parse.h"
#include "vol/base/error.h"
#include "support/paths.h"

namespace vol::viewer {
namespace {

std::string scriptError(const std::string& text) {
    return test::messageOf([&] { parseScript(text, "t.script"); });
}

TEST(ScriptParse, NumbersAreReadAndChecked) {
    const auto commands = parseScript("# a comment\n\ncamera -30.5 20 1.5   # trailing comment\nwheel -3\nkey Left 10\nclick-glyph 7\n"
                                      "drag-view 0 1 300 16384 right\ntype hello  world\n",
                                      "s.script");
    ASSERT_EQ(commands.size(), 6u);
    EXPECT_EQ(commands[0].line, 3);
    EXPECT_EQ(commands[0].words, (std::vector<std::string>{"camera", "-30.5", "20", "1.5"}));
    EXPECT_EQ(commands[0].numbers[1], -30.5);
    EXPECT_EQ(commands[0].numbers[3], 1.5);
    EXPECT_TRUE(std::isnan(commands[0].numbers[0]));
    EXPECT_EQ(commands[1].numbers[1], -3.0);
    EXPECT_TRUE(std::isnan(commands[2].numbers[1]));  // the key's name is a word
    EXPECT_EQ(commands[2].numbers[2], 10.0);
    EXPECT_EQ(commands[3].numbers[1], 7.0);
    EXPECT_EQ(commands[4].numbers[4], 16384.0);
    EXPECT_EQ(commands[5].words, (std::vector<std::string>{"type", "hello", "world"}));
}

// Names with blanks (a column "Beak Length (mm)") in double quotes; \" and \\ inside them; # inside
// quotes is text, outside a comment.
TEST(ScriptParse, QuotedWordsHoldBlanks) {
    const auto commands = parseScript("click \"dim:Beak Length (mm)\"  # the column\n"
                                      "type \"say \\\"#1\\\" \\\\ done\" x\n"
                                      "expect-mapping colour1 \"Flipper Length\"#comment\n",
                                      "q.script");
    ASSERT_EQ(commands.size(), 3u);
    EXPECT_EQ(commands[0].words, (std::vector<std::string>{"click", "dim:Beak Length (mm)"}));
    EXPECT_EQ(commands[1].words, (std::vector<std::string>{"type", "say \"#1\" \\ done", "x"}));
    EXPECT_EQ(commands[2].words, (std::vector<std::string>{"expect-mapping", "colour1", "Flipper Length"}));
    EXPECT_EQ(scriptError("wait 1\nclick \"dim:Beak\n"), "t.script:2: the quote at column 7 is not closed");
    EXPECT_EQ(scriptError("click \"dim:a\"b\n"), "t.script:1: expected a blank after the quoted word ending at column 13");
    EXPECT_EQ(parseScript("wait 1 # caf\xE9\n", "c.script").size(), 1u) << "a comment is not checked as text";
}

TEST(ScriptParse, EveryBadNumberNamesTheLineCommandAndArgument) {
    struct Case {
        std::string line, expected;
    };
    const std::vector<Case> cases = {
        {"camera nan 20 1", "t.script:2: camera: AZ: expected a finite number in [-360, 360], got \"nan\""},
        {"camera 30 inf 1", "t.script:2: camera: EL: expected a finite number in [-89, 89], got \"inf\""},
        {"camera 30 20 0", "t.script:2: camera: ZOOM: expected a finite number in [0.01, 1000], got \"0\" (out of range)"},
        {"camera 30 20 1e39", "camera: ZOOM:"},
        {"camera 30 20 -1", "camera: ZOOM:"},
        {"wheel 1e400", "wheel: N: expected a finite number in [-100, 100], got \"1e400\" (out of range)"},
        {"click-view -1 5", "click-view: X: expected a finite number in [0, 16384]"},
        {"click-view 5 nan(1)", "click-view: Y:"},
        {"drag-view 1 2 3 -inf", "drag-view: Y1:"},
        {"wait 0", "wait: N: expected a whole number in 1..100000"},
        {"wait 1e9", "wait: N:"},
        {"wait 2.5", "not a whole number"},
        {"key R -1", "key: FRAMES:"},
        {"click-glyph -1", "click-glyph: I: expected a whole number in 0..1000000000"},
        {"expect-glyphs 0x10", "expect-glyphs: N:"},
        {"key Hyper", "key: NAME: unknown key \"Hyper\"; expected one of R, N,"},
        {"expect-mode 3d", "expect-mode: MODE: unknown value \"3d\"; expected one of hd, nav"},
        {"drag-view 1 2 3 4 middle", "drag-view: BUTTON: unknown value \"middle\""},
        {"camera 1 2", "camera takes 3 argument(s), got 2"},
        {"drag-view 1 2 3", "drag-view takes 4 to 5 argument(s), got 3"},
        {"drag-path 1 2 3 4", "drag-path takes 6 or more argument(s), got 4"},
        {"drag-path 1 2 3 4 5 6 7", "drag-path takes X Y pairs, got 7 numbers"},
        {"drag-path 1 2 3 4 5 6 7 nan", "drag-path: Y3: expected a finite number in [0, 16384]"},
        {"drag-path 1 2 3 4 5 -6", "drag-path: Y2:"},
        {"drag preview 1 2 left nan 0", "drag: FROMX:"},
        {"type", "type takes 1 or more argument(s), got 0"},
        {"frobnicate 1", "t.script:2: unknown command \"frobnicate\""},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.line);
        const std::string m = scriptError("wait 1\n" + c.line + "\n");
        EXPECT_NE(m.find(c.expected), std::string::npos) << m;
    }
}

TEST(ScriptParse, PanelCommandsNameAPanelAndAnAction) {
    const auto commands = parseScript("panel data float 700 80\npanel legend hide\npanel sidebar right\nexpect-panel find hidden\n", "p.script");
    ASSERT_EQ(commands.size(), 4u);
    EXPECT_EQ(commands[0].numbers.at(3), 700.0);
    const std::string bad = scriptError("panel nosuch hide\n");
    EXPECT_NE(bad.find("t.script:1"), std::string::npos) << bad;
    EXPECT_NE(bad.find("linked"), std::string::npos) << bad;  // the panels are listed
    EXPECT_NE(scriptError("panel data fly\n").find("hide"), std::string::npos);
    EXPECT_NE(scriptError("expect-panel sidebar left\n").find("t.script:1"), std::string::npos);
    EXPECT_NE(scriptError("panel data float 1e9 0\n").find("t.script:1"), std::string::npos);
}

TEST(ScriptParse, ADragPathTakesItsPoints) {
    const auto c = parseScript("drag-path 1 2 3 4 5 6 7.5 8\n", "s.script");
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].numbers[7], 7.5);
    EXPECT_EQ(c[0].numbers[8], 8.0);
    std::string many = "drag-path";
    for (std::size_t i = 0; i <= kMaxPathPoints; ++i) many += " 1 2";
    EXPECT_NE(scriptError(many + "\n").find("at most 256 points"), std::string::npos);
}

TEST(ScriptParse, MessagesStayShort) {
    // a 1 MB word: the message quotes its start and its size
    const std::string m = scriptError("camera " + std::string(1u << 20, '7') + " 1 1\n");
    EXPECT_NE(m.find("t.script:1: camera: AZ: expected a finite number"), std::string::npos) << m.substr(0, 300);
    EXPECT_NE(m.find("(1048576 bytes)"), std::string::npos) << m.substr(0, 300);
    EXPECT_LT(m.size(), 300u);
    EXPECT_EQ(scriptError("\x01\x02\n"), "t.script:1: unknown command \"\\x01\\x02\"");
    EXPECT_NE(scriptError("type caf\xE9\n").find("t.script:1: invalid UTF-8 (byte 9 of the line is 0xE9)"), std::string::npos);
}

std::vector<std::filesystem::path> inputs() {
    std::vector<std::filesystem::path> files;
    for (const char* set : {"regressions", "corpus"}) {
        const std::filesystem::path dir = std::filesystem::path(vol::test::fuzzDir()) / set / "view_script";
        if (!std::filesystem::is_directory(dir)) continue;
        for (const auto& e : std::filesystem::directory_iterator(dir))
            if (e.is_regular_file()) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(FuzzRegressions, ViewScriptInputsParseOrFailCleanly) {
    const auto files = inputs();
    ASSERT_GE(files.size(), 5u) << "no inputs under " << vol::test::fuzzDir();
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        EXPECT_NO_THROW(fuzz::viewScriptOne(test::readFile(f)));
    }
    // the checked-in scripts of the docs and the GUI test parse
    EXPECT_NO_THROW(parseScript(test::readFile(std::filesystem::path(vol::test::fuzzDir()) / "corpus/view_script/smoke.script"), "smoke"));
}

}  // namespace
}  // namespace vol::viewer
