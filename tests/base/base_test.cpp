// vol/base: the validation layer, text shown in messages, resource limits, the input and output
// file policies.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/errors.h"
#include "support/temp_dir.h"
#include "vol/base/atomic_file.h"
#include "vol/base/error.h"
#include "vol/base/image.h"
#include "vol/base/input_file.h"
#include "vol/base/limits.h"
#include "vol/base/output_path.h"
#include "vol/base/text.h"
#include "vol/base/validate.h"

namespace vol {
namespace {

using test::messageOf;

using test::TempDir;

using test::readFile;

TEST(Validate, FiniteNumbersInRange) {
    const NumberRule zoom = rules::kZoom;
    EXPECT_EQ(parseNumber("1", zoom), 1.0);
    EXPECT_EQ(parseNumber("+2.5e2", zoom), 250.0);
    EXPECT_EQ(parseNumber("0.01", zoom), 0.01);
    EXPECT_EQ(parseNumber("1000", zoom), 1000.0);
    EXPECT_EQ(parseNumber("-0", rules::kAzimuth), 0.0);
    EXPECT_EQ(parseNumber("1e-999", rules::kNavigationLod), 0.0);  // underflow is zero
    for (const char* bad : {"nan", "NAN", "-nan", "nan(123)", "inf", "-inf", "infinity", "+inf", "1e39", "1e400", "-1e400", "0x10",
                            "", " 1", "1 ", "1,5", "--1", "+-1", "1e", ".", "e5", "0.001", "1000.5", "٣"}) {
        std::string why;
        EXPECT_FALSE(parseNumber(bad, zoom, &why)) << bad;
        EXPECT_NE(why.find("expected a finite number in [0.01, 1000], got \""), std::string::npos) << why;
    }
    std::string why;
    EXPECT_FALSE(parseNumber("2.5", rules::kFrames, &why));
    EXPECT_EQ(why, "expected a whole number in 1..100000, got \"2.5\" (not a whole number)");
    EXPECT_EQ(messageOf([] { requireNumber("--zoom", "nan", rules::kZoom); }),
              "--zoom: expected a finite number in [0.01, 1000], got \"nan\" (not a number)");
    EXPECT_EQ(messageOf([] { requireInRange("zoom", std::nan(""), rules::kZoom); }), "zoom: expected a finite number in [0.01, 1000], got nan");
}

TEST(Validate, CountsRefuseSignsInsteadOfWrapping) {
    EXPECT_EQ(parseCount("0", 10), 0ull);
    EXPECT_EQ(parseCount("18446744073709551615", ~0ull), ~0ull);
    std::string why;
    EXPECT_FALSE(parseCount("-1", ~0ull, &why));
    EXPECT_EQ(why, "expected a whole number 0 or more, got \"-1\" (negative)");
    EXPECT_FALSE(parseCount("18446744073709551616", ~0ull, &why));
    EXPECT_NE(why.find("too large"), std::string::npos);
    for (const char* bad : {"", "+1", "1.0", "1e3", " 1", "0x1", "11"}) EXPECT_FALSE(parseCount(bad, 10)) << bad;
}

TEST(Text, ShownTextIsShortEscapedAndCutAtCharacters) {
    EXPECT_EQ(shownText("abc"), "abc");
    EXPECT_EQ(quotedText("abc"), "\"abc\"");
    EXPECT_EQ(shownText(std::string(100, 'x'), 10), "xxxxxxxxxx... (100 bytes)");
    EXPECT_EQ(quotedText(std::string(100, 'x'), 10), "\"xxxxxxxxxx...\" (100 bytes)");
    EXPECT_EQ(shownText("a\x1b[2Jb\n"), "a\\x1B[2Jb\\x0A");
    EXPECT_EQ(shownText("caf\xE9"), "caf\\xE9");
    // never cut inside a character: "é" is two bytes
    EXPECT_EQ(shownText("\xC3\xA9\xC3\xA9\xC3\xA9", 5), "\xC3\xA9\xC3\xA9... (6 bytes)");
    EXPECT_EQ(findInvalidUtf8("ok \xC3\xA9"), std::string_view::npos);
    EXPECT_EQ(findInvalidUtf8("ab\xC0\x80"), 2u);       // overlong
    EXPECT_EQ(findInvalidUtf8("\xED\xA0\x80"), 0u);     // surrogate
    EXPECT_EQ(findInvalidUtf8("x\xF4\x90\x80\x80"), 1u);  // past U+10FFFF
    EXPECT_EQ(describeInvalidUtf8("caf\xE9"), "invalid UTF-8 (byte 4 of the value is 0xE9)");
    // characters that reorder a terminal's line: escaped too (a name holding U+202E showed its tail reversed)
    EXPECT_EQ(shownText("abc\u202Egpj.exe"), "abc\\u202Egpj.exe");
    EXPECT_EQ(shownText("\u2066x\u2069\u200F\u061C\u0085"), "\\u2066x\\u2069\\u200F\\u061C\\u0085");
    EXPECT_EQ(shownText("\u2029\u00A0\u2010"), "\u2029\u00A0\u2010");  // the neighbours of the ranges are text
    EXPECT_EQ(shownText("\u202Ax", 6), "\\u202A... (4 bytes)");
}

TEST(Image, ResizeNearestRepeatsEachPixel) {
    vol::RgbaImage src(3, 2);
    for (std::size_t i = 0; i < src.pixels.size(); ++i) src.pixels[i] = static_cast<std::uint8_t>(i + 1);
    vol::RgbaImage out;
    vol::resizeNearest(src, 6, 4, out);
    ASSERT_EQ(out.width, 6);
    ASSERT_EQ(out.height, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 6; ++x) EXPECT_EQ(std::memcmp(out.at(x, y), src.at(x / 2, y / 2), 4), 0) << x << "," << y;
    vol::resizeNearest(src, 7, 5, out);  // not a whole multiple: every pixel still one of the source's, corners kept
    EXPECT_EQ(std::memcmp(out.at(0, 0), src.at(0, 0), 4), 0);
    EXPECT_EQ(std::memcmp(out.at(6, 4), src.at(2, 1), 4), 0);
    EXPECT_EQ(std::memcmp(out.at(3, 2), src.at(1, 1), 4), 0);
    vol::resizeNearest(vol::RgbaImage{}, 2, 2, out);
    EXPECT_EQ(out.pixels, std::vector<std::uint8_t>(16, 0));
}

TEST(Text, PluralTakesTheNounForTheCount) {
    EXPECT_EQ(vol::plural(0, "record", "records"), "0 records");
    EXPECT_EQ(vol::plural(1, "record", "records"), "1 record");
    EXPECT_EQ(vol::plural(2, "category", "categories"), "2 categories");
}

TEST(Text, DoubleQuotedNamesDoubleTheirQuotes) {
    EXPECT_EQ(doubleQuotedName("Price"), "\"Price\"");
    EXPECT_EQ(doubleQuotedName("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(doubleQuotedName(""), "\"\"");
    EXPECT_EQ(doubleQuotedName(std::string(200, 'x')).size(), 202u);  // never cut
}

TEST(Limits, ByteSizesAndTheBudget) {
    EXPECT_EQ(parseByteSize("512"), 512u);
    EXPECT_EQ(parseByteSize("8K"), 8192u);
    EXPECT_EQ(parseByteSize("2M"), 2u << 20);
    EXPECT_EQ(parseByteSize("2MiB"), 2u << 20);
    EXPECT_EQ(parseByteSize("1.5G"), std::size_t{3} << 29);
    EXPECT_EQ(parseByteSize("1T"), std::size_t{1} << 40);
    EXPECT_EQ(parseByteSize("8gb"), std::size_t{8} << 30);
    EXPECT_NEAR(static_cast<double>(*parseByteSize("50%")), 0.5 * static_cast<double>(availableMemoryBytes()), 2.0);
    for (const char* bad : {"", "0", "-1", "G", "1X", "1GG", "nan", "inf", "101%", "0%", "1e30", " 1"}) EXPECT_FALSE(parseByteSize(bad)) << bad;
    EXPECT_EQ(formatBytes(512), "512 B");
    EXPECT_EQ(formatBytes(1.5 * (1u << 30)), "1.5 GiB");
    EXPECT_GT(defaultMemoryBudget(), 0u);
    EXPECT_LE(defaultMemoryBudget(), availableMemoryBytes());

    const ResourceLimits saved = resourceLimits();
    setResourceLimits({.memoryBudget = std::size_t{1} << 30, .timeoutSeconds = 5, .maxRows = 10});
    EXPECT_NO_THROW(requireWithinMemoryBudget(1u << 20, "x", ""));
    EXPECT_EQ(messageOf([] { requireWithinMemoryBudget(3.0 * (1u << 30), "the stacks", "use fewer"); }),
              "the stacks would need about 3.0 GiB, more than the memory budget of 1.0 GiB (--memory-budget); use fewer");
    // what the process holds counts: an estimate that fits alone, but not with the memory in use
    const double held = static_cast<double>(residentBytes());
    ASSERT_GT(held, 1e6);
    const double justFits = static_cast<double>(std::size_t{1} << 30) - held / 2;
    const std::string m = messageOf([&] { requireWithinMemoryBudget(justFits, "the stacks", ""); });
    EXPECT_NE(m.find("in use, more than the memory budget of 1.0 GiB"), std::string::npos) << m;
    setResourceLimits({.memoryBudget = 1u << 20, .timeoutSeconds = 5, .maxRows = 10});
    EXPECT_EQ(resourceLimits().maxRows, 10u);
    setResourceLimits({});
    EXPECT_EQ(resourceLimits().memoryBudget, defaultMemoryBudget());  // 0 means the default
    setResourceLimits(saved);
}

TEST(OutputPath, FrameNamesSortAndStayInTheirDirectory) {
    EXPECT_EQ(framePath("a.png", 0, 1), "a.png");
    EXPECT_EQ(framePath("a.png", 2, 3), "a_002.png");
    EXPECT_EQ(framePath("dir.d/frame", 7, 10), "dir.d/frame_007.png");
    EXPECT_EQ(framePath("./out", 1, 2), "./out_001.png");
    EXPECT_EQ(framePath("x", 999, 1000), "x_999.png");
    EXPECT_EQ(framePath("x", 0, 1001), "x_0000.png");
    EXPECT_EQ(framePath("x.png", 12345, 20000), "x_12345.png");
}

TEST(OutputPath, InputsFifosAndDirectoriesAreNotOutputs) {
    TempDir dir;
    clearRegisteredInputs();
    const std::string in = dir.file("in.csv", "a\n1\n");
    EXPECT_NO_THROW(checkOutputPath(in, "-o"));  // not an input yet
    { InputFile f = InputFile::open(in, "a data file"); }
    EXPECT_EQ(messageOf([&] { checkOutputPath(in, "-o"); }),
              "-o " + in + ": is the data file " + in + ", an input of this command; refusing to overwrite it");
    std::filesystem::create_hard_link(in, dir / "hard.csv");
    EXPECT_NE(messageOf([&] { checkOutputPath(dir / "hard.csv"); }).find("an input of this command"), std::string::npos);
    // and the atomic writer refuses it as well, leaving the file and no temporary
    EXPECT_THROW(writeBytesAtomically(in, std::string_view("png")), InputError);
    EXPECT_EQ(std::filesystem::file_size(in), 4u);
    ASSERT_EQ(mkfifo((dir / "f").c_str(), 0600), 0);
    EXPECT_NE(messageOf([&] { checkOutputPath(dir / "f"); }).find("is a FIFO"), std::string::npos);
    EXPECT_NE(messageOf([&] { checkOutputPath(dir / "nodir/x.png"); }).find("does not exist"), std::string::npos);
    EXPECT_NE(messageOf([&] { checkOutputPath(dir / ""); }).find("names a directory"), std::string::npos);
    EXPECT_NE(messageOf([&] { checkOutputPath(""); }).find("an empty output path"), std::string::npos);
    int entries = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir / "")) {
        ++entries;
        EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
    }
    EXPECT_EQ(entries, 3);
    // a fresh file is written with the usual permissions, not the temporary's 0600
    writeBytesAtomically(dir / "new.txt", std::string_view("x"));
    struct stat st {};
    ASSERT_EQ(stat((dir / "new.txt").c_str(), &st), 0);
    const mode_t mask = umask(0);
    umask(mask);
    EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
    clearRegisteredInputs();
}

// A file replaced keeps its permissions (a private file stays private), and a symbolic link to a file
// is written through: the link stays a link and its target gets the new contents. (The replacement
// was 0644 and the link became a file, its old target left stale.)
TEST(OutputPath, AReplacedFileKeepsItsModeAndALinkIsWrittenThrough) {
    TempDir dir;
    const std::string priv = dir.file("private.png", "old");
    ASSERT_EQ(chmod(priv.c_str(), 0600), 0);
    writeBytesAtomically(priv, std::string_view("new"));
    struct stat st {};
    ASSERT_EQ(stat(priv.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    std::filesystem::create_directories(dir / "sub");
    const std::string target = dir.file("sub/target.png", "old");
    std::filesystem::create_symlink("sub/target.png", dir / "link.png");
    writeBytesAtomically(dir / "link.png", std::string_view("through"));
    EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.png"));
    EXPECT_EQ(readFile(target), "through");
    for (const auto& e : std::filesystem::directory_iterator(dir / "sub")) EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos);
    EXPECT_EQ(resolvedOutputPath(dir / "link.png"), std::filesystem::canonical(target));
    EXPECT_EQ(resolvedOutputPath(priv), priv);
    // a read-only file stays read-only, and is replaced (the temporary is writable until the rename)
    const std::string readOnly = dir.file("ro.png", "old");
    ASSERT_EQ(chmod(readOnly.c_str(), 0444), 0);
    writeBytesAtomically(readOnly, std::string_view("new"));
    EXPECT_EQ(readFile(readOnly), "new");
    ASSERT_EQ(stat(readOnly.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0444u);
}

// The files SQLite reads with a database are the database's: an output named so is refused, whether it
// exists or not, through any name of its folder. (A PNG over the -wal file emptied the database.)
TEST(OutputPath, AnSqliteDatabasesCompanionFilesAreInputsToo) {
    TempDir dir;
    clearRegisteredInputs();
    const std::string db = dir.file("d.db", "x");
    registerInputCompanions(db, {"-wal", "-shm", "-journal"}, "an SQLite database");
    dir.file("d.db-wal", "wal");
    EXPECT_NE(messageOf([&] { checkOutputPath(db + "-wal", "-o"); }).find("is the wal file of the SQLite database"), std::string::npos);
    EXPECT_NE(messageOf([&] { checkOutputPath(db + "-shm"); }).find("is the shm file of the SQLite database"), std::string::npos);
    EXPECT_NE(messageOf([&] { checkOutputPath(dir / "./d.db-journal"); }).find("journal file"), std::string::npos);
    std::filesystem::create_directory_symlink(dir.path(), dir / "alias");
    EXPECT_NE(messageOf([&] { checkOutputPath(dir / "alias/d.db-wal"); }).find("wal file"), std::string::npos);
    EXPECT_THROW(writeBytesAtomically(db + "-wal", std::string_view("png")), InputError);
    EXPECT_EQ(readFile(db + "-wal"), "wal");
    EXPECT_NO_THROW(checkOutputPath(db + "-other"));
    // through a link to the database: SQLite keeps its files beside the file itself
    clearRegisteredInputs();
    std::filesystem::create_symlink(db, dir / "link.db");
    registerInputCompanions(dir / "link.db", {"-wal", "-shm", "-journal"}, "an SQLite database");
    registerInputCompanions(dir / "link.db", {"-wal", "-shm", "-journal"}, "an SQLite database");  // twice: once known
    EXPECT_NE(messageOf([&] { checkOutputPath(db + "-wal"); }).find("wal file"), std::string::npos);
    EXPECT_NE(messageOf([&] { checkOutputPath(dir / "link.db-shm"); }).find("shm file"), std::string::npos);
    clearRegisteredInputs();
    EXPECT_NO_THROW(checkOutputPath(db + "-wal"));
}

TEST(InputFile, KindsAndPipes) {
    TempDir dir;
    EXPECT_EQ(messageOf([&] { InputFile::open(dir / "", "a data file"); }), dir / "" + ": is a directory, expected a data file");
    EXPECT_EQ(messageOf([] { InputFile::open("/dev/null", "a mapping file"); }), "/dev/null: is a character device, expected a mapping file");
    EXPECT_EQ(messageOf([] { InputFile::open("", "a mapping file"); }), "an empty path, expected a mapping file");
    // a FIFO without a writer: open does not block, reading waits at most the timeout
    const std::string fifo = dir / "fifo";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    const ResourceLimits saved = resourceLimits();
    ResourceLimits quick = saved;
    quick.timeoutSeconds = 0.3;
    setResourceLimits(quick);
    const auto t0 = std::chrono::steady_clock::now();
    InputFile f = InputFile::open(fifo, "a data file");
    EXPECT_FALSE(f.isRegular());
    char buf[16];
    EXPECT_NE(messageOf([&] { f.read(buf, sizeof buf); }).find("no data for 0.3 s (--timeout)"), std::string::npos);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
    setResourceLimits(saved);
    // a small file read whole, and one over its limit refused by its size
    const std::string small = dir.file("m.json", "{}");
    EXPECT_EQ(readSmallInputFile(small, "a mapping file", 10), "{}");
    EXPECT_EQ(messageOf([&] { readSmallInputFile(small, "a mapping file", 1); }), small + ": larger than 1 B, the most a mapping file may be");
}

}  // namespace
}  // namespace vol
