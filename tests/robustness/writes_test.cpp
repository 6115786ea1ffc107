// Every write is checked: what a command prints to standard output (info, pick --json, volume --stats)
// or writes to a file fails with a message and exit status 4 when it does not arrive (a full disk, a
// closed descriptor, a file past ulimit -f), leaves no temporary behind, and standard error failing
// never changes the outcome of the work.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/process.h"

namespace vol {
namespace {

using test::CliOptions;
using test::CliResult;
using test::runCli;
using test::TempDir;

const char* kSmallCsv = "x,y,z,w\n1,2,3,4\n2,3,4,5\n3,1,2,1\n";

// A write that failed: exit 4, one error line saying what was lost and why.
void expectWriteFailed(const CliResult& r, const std::string& expected) {
    EXPECT_EQ(r.signal, 0) << r.describe();
    EXPECT_EQ(r.exitCode, 4) << r.describe();
    EXPECT_NE(r.err.find("volumetrics: error: "), std::string::npos) << r.describe();
    EXPECT_NE(r.err.find(expected), std::string::npos) << "expected \"" << expected << "\" in\n" << r.describe();
}

TEST(CheckedWrites, StandardOutputOnAFullDiskIsAnError) {
    TempDir dir("writes");
    const std::string csv = dir.file("small.csv", kSmallCsv);
    std::string header, row;
    for (int c = 0; c < 4000; ++c) header += (c ? ",column_" : "column_") + std::to_string(c), row += c ? ",1.5" : "1.5";
    const std::string wide = dir.file("wide.csv", header + "\n" + row + "\n" + row + "\n");
    CliOptions full;
    full.stdoutFile = "/dev/full";
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"info", "--data", csv}, {"pick", "--json", "--at", "320,240", "--data", csv},
          {"pick", "--record", "0", "--data", csv}, {"volume", "--glyph", "cross", "--shape", "0.5", "-d", "16", "--stats"},
          {"volume", "--templates", "-n", "20", "-d", "16"}, {"render", "--help"}, {"info", "--data", wide}}) {
        SCOPED_TRACE(args[0] + " " + args[1]);
        // the last prints more than the output's buffer: the write fails before the end, said the same way
        expectWriteFailed(runCli(args, full), "standard output: No space left on device");
    }
    // The same commands with somewhere to write succeed: the failure was the disk's.
    EXPECT_EQ(runCli({"info", "--data", csv}).exitCode, 0);
}

TEST(CheckedWrites, AClosedStandardOutputIsAnErrorWhenSomethingIsPrinted) {
    TempDir dir("writes");
    const std::string csv = dir.file("small.csv", kSmallCsv);
    CliOptions closed;
    closed.closeStdout = true;
    expectWriteFailed(runCli({"info", "--data", csv}, closed), "standard output: Bad file descriptor");
    // render prints nothing there: it succeeds, and its picture does not land on descriptor 1
    const CliResult r = runCli({"render", "--data", csv, "-o", dir / "p.png"}, closed);
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_EQ(test::readFile(dir / "p.png").substr(1, 3), "PNG");
}

TEST(CheckedWrites, AClosedStandardErrorChangesNothing) {
    TempDir dir("writes");
    const std::string csv = dir.file("small.csv", kSmallCsv);
    CliOptions closed;
    closed.closeStderr = true;
    // render says "wrote ..." on stderr: the picture is written and the status is 0 all the same
    const CliResult r = runCli({"render", "--data", csv, "-o", dir / "p.png"}, closed);
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    const std::string png = test::readFile(dir / "p.png");
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
    EXPECT_EQ(png.find("wrote"), std::string::npos) << "a message landed in the picture";
    // and a failure keeps its own status, with nowhere to say why
    EXPECT_EQ(runCli({"render", "--data", dir / "missing.csv", "-o", dir / "q.png"}, closed).exitCode, 2);
    CliOptions both = closed;
    both.closeStdout = true;
    EXPECT_EQ(runCli({"render", "--data", csv, "-o", dir / "p2.png"}, both).exitCode, 0);
}

TEST(CheckedWrites, AFilePastTheSizeLimitIsAnErrorAndLeavesNoTemporary) {
    TempDir dir("writes");
    const std::string csv = dir.file("small.csv", kSmallCsv);
    CliOptions limited;
    limited.fileSizeLimit = 4096;  // the PNG of 640x480 is larger
    const CliResult r = runCli({"render", "--data", csv, "-o", dir / "p.png"}, limited);
    expectWriteFailed(r, "p.png: ");
    EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.describe();
    // no signal ended it (SIGXFSZ would have, leaving the temporary), and nothing is left
    EXPECT_EQ(test::filesIn(dir.path()), std::vector<std::string>{"small.csv"});
    // a CSV through the generator: the same
    const CliResult g = runCli({"generate", "2sphere", "-n", "2000", "-o", dir / "g.csv"}, limited);
    expectWriteFailed(g, "g.csv: write failed: File too large");
    EXPECT_EQ(test::filesIn(dir.path()), std::vector<std::string>{"small.csv"});
}

}  // namespace
}  // namespace vol
