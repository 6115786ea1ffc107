// -o chooses the format by its extension (export/picture_format.h) and every output of every format
// keeps the file policy (base/output_path.h): no directory, FIFO, device or input replaced, nothing
// half-written, exit status 2 with a message naming -o.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>

#include "support/process.h"
#include "support/temp_dir.h"
#include "vol/export/picture_format.h"

namespace vol {
namespace {

using test::CliResult;
using test::TempDir;

CliResult render(const std::string& out, std::vector<std::string> more = {}) {
    std::vector<std::string> args{"render", "--width", "48", "--height", "36", "-d", "8", "-o", out};
    if (std::find(more.begin(), more.end(), "--data") == more.end()) args.insert(args.end(), {"-n", "8"});
    args.insert(args.end(), more.begin(), more.end());
    return test::runCli(args, 60.0);
}

bool noTemporaries(const std::filesystem::path& dir) {
    for (const std::string& name : test::filesIn(dir))
        if (name.find(".tmp") != std::string::npos) return false;
    return true;
}

TEST(PictureFormats, EachExtensionWritesItsFormat) {
    TempDir dir("formats");
    struct Case {
        const char* name;
        std::size_t at;
        std::string magic;
    };
    for (const Case& c : {Case{"p.png", 1, "PNG"}, Case{"p.svg", 0, "<?xml"}, Case{"p.pdf", 0, "%PDF-"}, Case{"p.mp4", 4, "ftyp"}}) {
        SCOPED_TRACE(c.name);
        const std::filesystem::path path = dir.file(c.name);
        const PictureFormat format = pictureFormatOf(path, "-o");
        const CliResult r = render(path);
        if (const std::string why = formatUnavailable(format); !why.empty()) {
            test::expectInputRefused(r, why);
            continue;
        }
        ASSERT_EQ(r.exitCode, 0) << r.describe();
        EXPECT_EQ(test::readFile(path).substr(c.at, c.magic.size()), c.magic);
    }
    EXPECT_TRUE(noTemporaries(dir.path()));
}

TEST(PictureFormats, AnOrbitOfVectorPicturesIsNumberedFrames) {
    if (const std::string why = formatUnavailable(PictureFormat::Svg); !why.empty()) GTEST_SKIP() << why;
    TempDir dir("orbit-svg");
    const CliResult r = render(dir / "turn.svg", {"--orbit", "3"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    auto names = test::filesIn(dir.path());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"turn_000.svg", "turn_001.svg", "turn_002.svg"}));
}

TEST(PictureFormats, OutputsThatMayNotBeWrittenAreRefusedInEveryFormat) {
    TempDir dir("refused");
    std::filesystem::create_directory(dir / "sub.svg");
    ASSERT_EQ(mkfifo((dir / "fifo.mp4").c_str(), 0600), 0);
    ASSERT_EQ(mkfifo((dir / "fifo.pdf").c_str(), 0600), 0);
    std::filesystem::create_symlink("/dev/full", dir / "full.svg");
    std::filesystem::create_symlink("/dev/full", dir / "full.mp4");
    const std::string input = dir.file("in.pdf", "a,b,c\n1,2,3\n2,3,4\n3,4,5\n");
    struct Case {
        std::string out, expected;
        std::vector<std::string> more;
    };
    const std::vector<Case> cases = {
        {dir / "sub.svg", "is a directory"},
        {dir.path().string() + "/", "names a directory"},
        {dir / "fifo.mp4", "is a FIFO"},
        {dir / "fifo.pdf", "is a FIFO"},
        {dir / "full.svg", "is a character device"},
        {dir / "full.mp4", "is a character device"},
        {"/dev/full", "is a character device"},
        {input, "an input of this command", {"--data", input}},
        {dir / "film", "the name has no extension"},
        {dir / "missing/film.mp4", "the directory"},
        {dir / "p.svg", "--stereo: a pair of views is written as PNG or MP4", {"--stereo", "anaglyph"}},
        {dir / "p.png", "--fps: the frame rate of a film", {"--fps", "10"}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.out);
        const CliResult r = render(c.out, c.more);
        test::expectInputRefused(r, c.expected);
        if (c.expected.find("--") != 0) {
            EXPECT_NE(r.err.find("-o "), std::string::npos) << r.describe();
        }
    }
    struct stat st {};
    ASSERT_EQ(stat((dir / "fifo.mp4").c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    EXPECT_TRUE(std::filesystem::is_directory(dir / "sub.svg"));
    EXPECT_EQ(test::readFile(input), "a,b,c\n1,2,3\n2,3,4\n3,4,5\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "film"));
    EXPECT_FALSE(std::filesystem::exists(dir / "p.svg"));
    EXPECT_FALSE(std::filesystem::exists(dir / "p.png"));
    EXPECT_TRUE(noTemporaries(dir.path()));
}

// A film that fails while it is written (the disk full: here a file size limit) leaves no film and no
// temporary, and exits with the environment's status (4).
TEST(PictureFormats, AFilmThatCannotBeWrittenLeavesNothing) {
    if (const std::string why = formatUnavailable(PictureFormat::Mp4); !why.empty()) GTEST_SKIP() << why;
    TempDir dir("film-full");
    test::CliOptions o;
    o.fileSizeLimit = 2000;
    const CliResult r = test::runCli({"render", "-n", "60", "--orbit", "6", "--width", "160", "--height", "120", "-d", "8", "-o", dir / "big.mp4"}, o);
    EXPECT_EQ(r.exitCode, 4) << r.describe();
    EXPECT_NE(r.err.find("big.mp4"), std::string::npos) << r.describe();
    EXPECT_TRUE(test::filesIn(dir.path()).empty()) << "nothing half-written";
}

}  // namespace
}  // namespace vol
