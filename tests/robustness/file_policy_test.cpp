// What the tool writes and what it reads, through the built executable:
//  - an output is never one of the inputs (same inode, whatever name or link points at it: the data
//    file, the SQLite file, the mapping file, the viewer script), never a FIFO, a device or a
//    directory, and orbit frames get safe names that sort in frame order;
//  - inputs that are not plain files are read once (a pipe on stdin, a FIFO) or refused with a
//    message that says exactly what they are; a FIFO with no writer does not hang the tool.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "support/process.h"
#include "robustness/sqlite_fixture.h"

namespace vol {
namespace {

using test::CliResult;
using test::runCli;
using test::TempDir;

void expectInputError(const CliResult& r, const std::string& expected) { test::expectInputRefused(r, expected); }

std::vector<std::string> smallRender(const std::string& data, const std::string& out) {
    return {"render", "--data", data, "-o", out, "--width", "40", "--height", "30", "-d", "8", "--planes", "2", "--texture", "4"};
}

std::string makeCsv(const TempDir& dir, const std::string& name = "d.csv") {
    std::string csv = "X,Y,Z,W\n";
    for (int i = 0; i < 20; ++i) csv += std::to_string(i / 20.0) + "," + std::to_string((i * 7 % 20) / 20.0) + ",0.5," + std::to_string(i % 2) + "\n";
    return dir.file(name, csv);
}

std::string makeSqlite(const TempDir& dir) { return test::makeSqliteDb(dir); }

TEST(OutputPolicy, AnOutputThatIsAnInputIsRefusedAndTheInputIsUntouched) {
    TempDir dir("same");
    const std::string csv = makeCsv(dir);
    const std::string before = test::readFile(csv);
    // the data file itself, by its name, by another name for it, by a symbolic and a hard link
    std::filesystem::create_symlink(csv, dir / "sym.png");
    std::filesystem::create_hard_link(csv, dir / "hard.png");
    for (const std::string& out : {csv, dir / "./d.csv", dir / "sym.png", dir / "hard.png"}) {
        SCOPED_TRACE(out);
        const CliResult r = runCli(smallRender(csv, out));
        expectInputError(r, "an input of this command; refusing to overwrite it");
        EXPECT_NE(r.err.find("the data file"), std::string::npos) << r.describe();
    }
    EXPECT_EQ(test::readFile(csv), before) << "the data file was changed";
    EXPECT_TRUE(std::filesystem::is_symlink(dir / "sym.png"));
    // orbit frames: a frame name that is the data file
    const std::string frame = makeCsv(dir, "orbit_001.png");
    expectInputError(runCli({"render", "--data", frame, "-o", dir / "orbit.png", "--orbit", "3", "--width", "40", "--height", "30",
                             "-d", "8", "--planes", "2", "--texture", "4"}),
                     "orbit_001.png: is the data file");
    EXPECT_FALSE(std::filesystem::exists(dir / "orbit_000.png")) << "frames were written before the refusal";
    // no temporary left behind by any of these
    for (const std::string& name : test::filesIn(dir.path())) EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
}

TEST(OutputPolicy, SqliteMappingAndScriptInputsAreProtectedToo) {
    TempDir dir("inputs");
    const std::string db = makeSqlite(dir);
    const std::string dbBefore = test::readFile(db);
    expectInputError(runCli({"render", "--data", db, "--table", "t", "-o", db, "--width", "40", "--height", "30", "-d", "8"}),
                     "is the data file");
    EXPECT_EQ(test::readFile(db), dbBefore);
    const std::string mapping = dir.file("m.json", R"({"glyph": "cross", "features": {"x": "X"}})");
    const std::string mapBefore = test::readFile(mapping);
    expectInputError(runCli({"render", "-n", "5", "--mapping", mapping, "-o", mapping, "--width", "40", "--height", "30", "-d", "8"}),
                     "is the mapping file");
    EXPECT_EQ(test::readFile(mapping), mapBefore);
    // generate has no inputs; volume --templates reads a source, and its PNG may not replace it
    const std::string csv = makeCsv(dir);
    const std::string csvBefore = test::readFile(csv);
    expectInputError(runCli({"volume", "--templates", "-d", "8", "--data", csv, "--out", csv}), "is the data file");
    EXPECT_EQ(test::readFile(csv), csvBefore);
#ifdef VOL_TEST_HAVE_VIEWER
    // the viewer's script cannot save the mapping or a screenshot over itself or the data
    for (const std::string command : {"save-mapping", "screenshot"}) {
        const std::string script = dir / (command + ".script");
        std::ofstream(script) << "wait 1\n" << command << " " << script << "\n";
        const std::string scriptBefore = test::readFile(script);
        test::CliOptions o;
        o.timeoutSeconds = 120;
        const CliResult r = runCli({"view", "--headless", "--data", csv, "--script", script, "--width", "320", "--height", "240"}, o);
        EXPECT_NE(r.exitCode, 0) << r.describe();
        EXPECT_EQ(r.signal, 0) << r.describe();
        EXPECT_NE(r.err.find("is the viewer script"), std::string::npos) << r.describe();
        EXPECT_EQ(test::readFile(script), scriptBefore) << command;
    }
#endif
}

// The files SQLite reads with a database (its -wal, -shm, -journal) are inputs too: a picture named so
// is refused, and the database still holds its rows. (A PNG written over the -wal file emptied it.)
TEST(OutputPolicy, AnSqliteDatabasesWalFileIsNotAnOutput) {
    TempDir dir("wal");
    const std::string db = dir / "w.db";
    sqlite3* h = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(h, "PRAGMA journal_mode = WAL; PRAGMA wal_autocheckpoint = 0; CREATE TABLE t (x REAL, y REAL, z REAL);"
                              "INSERT INTO t VALUES (1, 2, 3), (2, 3, 4);", nullptr, nullptr, nullptr), SQLITE_OK);
    // the rows are still in the WAL when the tool reads the database (the connection stays open)
    ASSERT_TRUE(std::filesystem::exists(db + "-wal"));
    for (const char* companion : {"-wal", "-shm", "-journal"}) {
        SCOPED_TRACE(companion);
        const CliResult r = runCli({"render", "--data", db, "--table", "t", "--width", "80", "--height", "60", "-o", db + companion});
        expectInputError(r, std::string(companion).substr(1) + " file of the SQLite database");
    }
    const CliResult info = runCli({"info", "--data", db, "--table", "t"});
    EXPECT_EQ(info.exitCode, 0) << info.describe();
    EXPECT_NE(info.out.find("rows: 2"), std::string::npos) << info.describe();
    sqlite3_close(h);
}

// Reading a WAL database that no connection holds leaves its folder as it was: SQLite made -shm and
// -wal files beside it (and left them) even for a read-only connection.
TEST(InputPolicy, ReadingAClosedWalDatabaseAddsNoFilesBesideIt) {
    TempDir dir("walread");
    const std::string db = dir / "w b?#%.db";  // URI characters in the name
    sqlite3* h = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(h, "PRAGMA journal_mode = WAL; CREATE TABLE t (x REAL, y REAL, z REAL); INSERT INTO t VALUES (1, 2, 3), (2, 3, 4);",
                           nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(h);
    ASSERT_EQ(test::filesIn(dir.path()), std::vector<std::string>{"w b?#%.db"});
    const std::string before = test::readFile(db);
    const CliResult info = runCli({"info", "--data", db, "--table", "t"});
    EXPECT_EQ(info.exitCode, 0) << info.describe();
    EXPECT_NE(info.out.find("rows: 2"), std::string::npos) << info.describe();
    EXPECT_EQ(test::filesIn(dir.path()), std::vector<std::string>{"w b?#%.db"});
    EXPECT_EQ(test::readFile(db), before);
}

// The extension chooses the format (PNG, SVG, PDF, MP4): -o picture.svg wrote PNG bytes under it. A
// name without an extension, or with one render cannot write, is refused, and nothing is written.
TEST(OutputPolicy, APictureNamedForAnotherFormatIsRefused) {
    TempDir dir("format");
    for (const char* name : {"p.jpg", "picture.tiff", "plain", "p.png.txt"}) {
        SCOPED_TRACE(name);
        const CliResult r = runCli({"render", "-n", "5", "-o", dir / name, "--width", "40", "--height", "30", "-d", "8"});
        expectInputError(r, "render writes PNG, SVG and PDF pictures and MP4 films; expected a name ending in .png, .svg, .pdf or .mp4");
        EXPECT_NE(r.err.find("-o " + (dir / name)), std::string::npos) << r.describe();
        EXPECT_TRUE(test::filesIn(dir.path()).empty()) << name;
    }
    const CliResult jpg = runCli({"render", "-n", "5", "-o", dir / "p.jpg", "--width", "40", "--height", "30", "-d", "8"});
    EXPECT_NE(jpg.err.find(": the name says JPG, and render writes"), std::string::npos) << jpg.describe();
    const CliResult bare = runCli({"render", "-n", "5", "-o", dir / "plain", "--width", "40", "--height", "30", "-d", "8"});
    EXPECT_NE(bare.err.find(": the name has no extension, and render writes"), std::string::npos) << bare.describe();
    struct Case {
        const char* name;
        std::string magic;  // the file's first bytes
    };
    for (const Case& c : {Case{"upper.PNG", "\x89PNG"}, Case{"upper.SVG", "<?xml"}, Case{"upper.Pdf", "%PDF"}}) {
        const CliResult ok = runCli({"render", "-n", "5", "-o", dir / c.name, "--width", "40", "--height", "30", "-d", "8"});
        EXPECT_EQ(ok.exitCode, 0) << c.name << "\n" << ok.describe();
        EXPECT_EQ(test::readFile(dir / c.name).substr(0, c.magic.size()), c.magic) << c.name;
    }
}

TEST(OutputPolicy, NonRegularTargetsAreRefusedNotReplaced) {
    TempDir dir("kinds");
    ASSERT_EQ(mkfifo((dir / "fifo.png").c_str(), 0600), 0);
    std::filesystem::create_directory(dir / "sub.png");
    // a symbolic link to a FIFO (as /dev/stdout is to a pipe, which is not to be tried here)
    std::filesystem::create_symlink(dir / "fifo.png", dir / "link.png");
    // a character device like /dev/null, made here so that nothing of the system's is at stake
    const bool haveDevice = mknod((dir / "null.png").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0;
    struct Case {
        std::string out, expected;
    };
    std::vector<Case> cases = {{dir / "fifo.png", "is a FIFO; an output must be a regular file"},
                               {dir / "sub.png", "is a directory"},
                               {dir.path().string() + "/", "names a directory"},
                               {dir / "missing/dir/x.png", "the directory"},
                               {dir / "link.png", "is a FIFO"}};
    if (haveDevice) cases.push_back({dir / "null.png", "is a character device"});
    for (const Case& c : cases) {
        SCOPED_TRACE(c.out);
        test::CliOptions o;
        o.timeoutSeconds = 30;
        expectInputError(runCli({"render", "-n", "5", "-o", c.out, "--width", "40", "--height", "30", "-d", "8"}, o), c.expected);
        expectInputError(runCli({"generate", "2sphere", "-n", "5", "-o", c.out}, o), c.expected);
    }
    struct stat st {};
    ASSERT_EQ(stat((dir / "fifo.png").c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced";
    EXPECT_TRUE(std::filesystem::is_directory(dir / "sub.png"));
    if (haveDevice) {
        ASSERT_EQ(stat((dir / "null.png").c_str(), &st), 0);
        EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device node was replaced by a regular file";
    }
    for (const std::string& name : test::filesIn(dir.path())) EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
    // a dangling symbolic link: writing would replace the link and leave its target absent
    std::filesystem::create_symlink(dir / "nowhere.png", dir / "dangling.png");
    expectInputError(runCli({"render", "-n", "5", "-o", dir / "dangling.png", "--width", "40", "--height", "30", "-d", "8"}),
                     "symbolic link to a file that does not exist");
}

TEST(OutputPolicy, OrbitFramesAreSafeAndSortInFrameOrder) {
    TempDir dir("orbit");
    // 1001 frames need four digits; names must sort as the frames run (0999 before 1000)
    std::filesystem::create_directory(dir / "out.d");
    const CliResult r = runCli({"render", "-n", "3", "-o", dir / "out.d/frame.png", "--orbit", "1001", "--width", "8", "--height", "8",
                                "-d", "8", "--planes", "1", "--texture", "4", "--no-grid"},
                               240.0);
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    std::vector<std::string> names = test::filesIn(dir / "out.d");
    ASSERT_EQ(names.size(), 1001u);
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names.front(), "frame_0000.png");
    EXPECT_EQ(names[999], "frame_0999.png");
    EXPECT_EQ(names.back(), "frame_1000.png");
    // a dot in a directory name is not an extension: the frames stay in that directory
    EXPECT_TRUE(test::filesIn(dir.path()).size() == 1) << "frames written outside out.d";
    // three frames: three digits, and the .png of the name replaced, not repeated
    ASSERT_EQ(runCli({"render", "-n", "3", "-o", dir / "spin.png", "--orbit", "3", "--width", "8", "--height", "8", "-d", "8"}).exitCode, 0);
    for (const char* f : {"spin_000.png", "spin_001.png", "spin_002.png"}) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
}

TEST(InputPolicy, StdinFromAPipeIsReadOnceAndWhole) {
    // More than the 4 KiB the type probe used to read and lose before reopening the file.
    std::string csv = "X,Y,Z,label\n";
    int rows = 0;
    while (csv.size() < 200000) {
        csv += std::to_string(rows % 10 / 10.0) + "," + std::to_string(rows % 7 / 7.0) + ",0.25,row" + std::to_string(rows) + "\n";
        ++rows;
    }
    test::CliOptions o;
    o.feedStdin = true;
    o.stdinData = csv;
    const CliResult r = runCli({"info", "--data", "/dev/stdin"}, o);
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_NE(r.out.find("rows: " + std::to_string(rows) + "\n"), std::string::npos) << r.describe();
    EXPECT_NE(r.out.find(std::to_string(rows) + " categories"), std::string::npos) << r.describe();
    // and rendered from the pipe, with the same records
    TempDir dir("stdin");
    const CliResult render = runCli(smallRender("/dev/stdin", dir / "p.png"), o);
    EXPECT_EQ(render.exitCode, 0) << render.describe();
    EXPECT_NE(render.err.find(std::to_string(rows) + " hourglass glyphs"), std::string::npos) << render.describe();
    // an SQLite database cannot be read from a pipe: said so, not parsed as CSV
    o.stdinData = test::readFile(makeSqlite(dir));
    expectInputError(runCli({"info", "--data", "/dev/stdin", "--table", "t"}, o), "an SQLite database must be a regular file");
    // an empty pipe is an empty file
    o.stdinData.clear();
    expectInputError(runCli({"info", "--data", "/dev/stdin"}, o), "empty file");
}

TEST(InputPolicy, AFifoWithNoWriterDoesNotHang) {
    TempDir dir("fifo");
    const std::string fifo = dir / "data.csv";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    CliResult r = runCli({"info", "--data", fifo, "--timeout", "1"}, 20.0);
    expectInputError(r, "no data for 1 s (--timeout)");
    EXPECT_LT(r.seconds, 5.0) << r.describe();
    // a mapping file and a viewer script that are FIFOs with no writer: the same
    r = runCli({"render", "-n", "5", "--mapping", fifo, "--timeout", "1", "-o", dir / "x.png"}, 20.0);
    expectInputError(r, "no data for 1 s");
    // with a writer, a FIFO is read once, like a pipe
    std::thread writer = test::writeFifoWhenRead(fifo, "X,Y,Z\n0.1,0.2,0.3\n0.4,0.5,0.6\n");
    r = runCli({"info", "--data", fifo, "--timeout", "20"}, 30.0);
    writer.join();
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_NE(r.out.find("rows: 2"), std::string::npos) << r.describe();
}

TEST(InputPolicy, PathsThatAreNotReadableFilesGetExactMessages) {
    TempDir dir("paths");
    expectInputError(runCli({"info", "--data", ""}), "--data: an empty string; expected a CSV or SQLite file");
    expectInputError(runCli({"info", ""}), "an empty string");
    expectInputError(runCli({"render", "-n", "5", "--mapping", "", "-o", dir / "x.png"}), "an empty string");
    expectInputError(runCli({"info", "--data", dir.path().string()}), "is a directory, expected a data file");
    expectInputError(runCli({"info", "--data", dir / "absent.csv"}), "absent.csv: no such file");
    expectInputError(runCli({"info", "--data", dir / "absent/x.csv"}), "no such file");
    const std::string file = dir.file("f.csv", "a\n1\n");
    expectInputError(runCli({"info", "--data", file + "/x.csv"}), "a part of the path is not a directory");
    std::filesystem::create_symlink(dir / "gone.csv", dir / "link.csv");
    expectInputError(runCli({"info", "--data", dir / "link.csv"}), "a symbolic link to a file that does not exist");
    expectInputError(runCli({"info", "--data", "/dev/zero"}), "/dev/zero: is a character device, expected a data file");
    expectInputError(runCli({"render", "-n", "5", "--mapping", "/dev/zero", "-o", dir / "x.png"}),
                     "/dev/zero: is a character device, expected a mapping file");
    expectInputError(runCli({"render", "-n", "5", "--mapping", dir.path().string(), "-o", dir / "x.png"}),
                     "is a directory, expected a mapping file");
    expectInputError(runCli({"info", "--data", dir / "absent.sqlite", "--table", "t"}), "no such file");
    expectInputError(runCli({"info", "--data", dir.path().string(), "--table", "t"}), "is a directory");
    // an unreadable file, for a user who may not read it
    std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_all | std::filesystem::perms::others_exec |
                                                 std::filesystem::perms::group_exec);
    const std::string secret = dir.file("secret.csv", "a\n1\n");
    std::filesystem::permissions(secret, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    test::CliOptions nobody;
    nobody.asNobody = getuid() == 0;
    if (!nobody.asNobody && access(secret.c_str(), R_OK) == 0) GTEST_SKIP() << "cannot make a file unreadable here";
    if (nobody.asNobody && runCli({"--version"}, nobody).exitCode == 127)  // the build lies in a directory only its owner may enter
        GTEST_SKIP() << "the user nobody cannot run the executable from this build directory";
    expectInputError(runCli({"info", "--data", secret}, nobody), "secret.csv: cannot open: Permission denied");
    const std::string mapping = dir.file("secret.json", "{}");
    std::filesystem::permissions(mapping, std::filesystem::perms::owner_read);
    expectInputError(runCli({"render", "-n", "5", "--mapping", mapping, "-o", dir / "never-written.png"}, nobody),
                     "secret.json: cannot open: Permission denied");
}

TEST(InputPolicy, MappingAndScriptFilesHaveASizeLimit) {
    TempDir dir("big");
    // 300 MB would be read whole; a mapping is at most 1 MiB, refused from its size before reading
    const std::string big = dir / "big.json";
    {
        std::ofstream f(big);
        f << "{\"glyph\": \"hourglass\", \"features\": {}, \"pad\": \"";
    }
    std::filesystem::resize_file(big, 300u << 20);
    CliResult r = runCli({"render", "-n", "5", "--mapping", big, "-o", dir / "x.png"});
    expectInputError(r, "larger than 1.0 MiB, the most a mapping file may be");
    EXPECT_LT(r.seconds, 5.0);
    EXPECT_LT(r.maxRssKb, 200L << 10) << r.describe();
    // the same through a pipe, which has no size to look at: stopped at the limit
    test::CliOptions o;
    o.feedStdin = true;
    o.stdinData = std::string(3u << 20, ' ');
    r = runCli({"render", "-n", "5", "--mapping", "/dev/stdin", "-o", dir / "x.png"}, o);
    expectInputError(r, "larger than 1.0 MiB");
#ifdef VOL_TEST_HAVE_VIEWER
    const std::string script = dir / "big.script";
    {
        std::ofstream f(script);
        for (int i = 0; i < 300000; ++i) f << "wait 1\n";
    }
    r = runCli({"view", "--headless", "-n", "5", "--script", script});
    expectInputError(r, "larger than 1.0 MiB, the most a viewer script may be");
    expectInputError(runCli({"view", "--headless", "-n", "5", "--script", "/dev/zero"}), "is a character device");
#endif
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

}  // namespace
}  // namespace vol
