// Bad input, through the built volumetrics binary: each case must end in a clear message and a
// non-zero exit (or, where the input is valid but extreme, in success) — never a crash, a hang,
// runaway memory or a partial output file.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <string>

#include "support/process.h"
#include "vol/base/error.h"
#include "vol/data/csv_reader.h"
#include "vol/data/source.h"

namespace vol {
namespace {

using test::CliResult;
using test::runCli;
using test::TempDir;

#if defined(__SANITIZE_ADDRESS__)
constexpr long kRssLimitKb = 3L << 20;  // ASan's shadow memory and quarantine
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr long kRssLimitKb = 3L << 20;
#else
constexpr long kRssLimitKb = 1L << 20;
#endif
#else
constexpr long kRssLimitKb = 1L << 20;  // 1 GiB: far above what any of these inputs needs
#endif

// A failure the user caused: exit status 2, "volumetrics: error: ..." naming the problem, no crash.
void expectInputError(const CliResult& r, const std::string& expected) {
    test::expectInputRefused(r, expected);
    EXPECT_LT(r.maxRssKb, kRssLimitKb) << r.describe();
}

void expectSuccess(const CliResult& r) {
    EXPECT_EQ(r.signal, 0) << "crashed\n" << r.describe();
    EXPECT_FALSE(r.timedOut) << r.describe();
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_LT(r.maxRssKb, kRssLimitKb) << r.describe();
}

CliResult info(const std::string& file) { return runCli({"info", "--data", file}); }

TEST(BadCsv, UnterminatedQuote) {
    TempDir dir("csv");
    const auto f = dir.file("q.csv", "a,b\n1,\"open\n2,3\n4,5\n");
    expectInputError(info(f), "q.csv:2: column 2: (\"b\") unterminated quoted field");
}

TEST(BadCsv, RaggedRows) {
    TempDir dir("csv");
    expectInputError(info(dir.file("short.csv", "a,b,c\n1,2,3\n4,5\n")),
                     "short.csv:3: column 3: (\"c\") row has 2 fields, expected 3 as in the header");
    expectInputError(info(dir.file("long.csv", "a,b\n1,2\n3,4,5\n")), "long.csv:3: column 3: row has more fields than the header's 2");
}

TEST(BadCsv, BinaryGarbage) {
    TempDir dir("csv");
    std::string garbage;
    std::uint32_t s = 12345;
    for (int i = 0; i < 100000; ++i) {
        s = s * 1103515245u + 12345u;
        garbage.push_back(static_cast<char>(s >> 24));
    }
    const CliResult r = info(dir.file("garbage.csv", garbage));
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_EQ(r.signal, 0) << r.describe();
    EXPECT_NE(r.err.find("garbage.csv:"), std::string::npos) << r.describe();
    // a PNG: its first byte is not UTF-8; a NUL byte anywhere is refused too
    expectInputError(info(dir.file("image.csv", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16))),
                     "image.csv:1: column 1: invalid UTF-8 (byte 1 of the field is 0x89)");
    expectInputError(info(dir.file("nul.csv", std::string("a,b\n1,x\0y\n", 10))), "nul.csv:2: column 2: (\"b\") NUL byte");
}

TEST(BadCsv, BadUtf8) {
    TempDir dir("csv");
    expectInputError(info(dir.file("latin1.csv", "name,v\ncaf\xE9,1\n")), "latin1.csv:2: column 1: (\"name\") invalid UTF-8");
    expectInputError(info(dir.file("header.csv", "n\xC3\x28me,v\n1,2\n")), "header.csv:1: column 1: invalid UTF-8");
    expectInputError(info(dir.file("surrogate.csv", "a\n\xED\xA0\x80\n")), "invalid UTF-8");
    expectInputError(info(dir.file("bom.csv", "\xEF\xBBx,y\n1,2\n")), "broken byte order mark");
    expectInputError(info(dir.file("afterquote.csv", "a,b\n\"x\"\x01,2\n")), "unexpected byte 0x01 after a closing quote");
}

TEST(BadCsv, TenMegabyteLineOfOneField) {
    // A valid file with one 10 MB value: it loads, in bounded memory, and info prints a short table.
    TempDir dir("csv");
    const auto f = dir.file("wide.csv", "name,v\n" + std::string(10u << 20, 'x') + ",1\n");
    const CliResult r = info(f);
    expectSuccess(r);
    EXPECT_NE(r.out.find("rows: 1"), std::string::npos) << r.describe();
    EXPECT_LT(r.out.size(), 2000u) << "info printed the 10 MB category";
    EXPECT_NE(r.out.find("(10485760 bytes)"), std::string::npos) << r.describe();
}

TEST(BadCsv, TenMegabyteHeaderOfFieldsIsRefusedQuickly) {
    // 10 M empty header fields: too many columns, refused at once (not a quadratic name check).
    TempDir dir("csv");
    const auto f = dir.file("commas.csv", std::string(10u << 20, ',') + "\n1\n");
    const CliResult r = runCli({"info", "--data", f}, 60.0);
    expectInputError(r, "more than 100000 columns");
    EXPECT_LT(r.seconds, 20.0);
}

TEST(BadCsv, TenMegabyteFieldLongerThanTheLimit) {
    // the limit is an option; the default (64 MB) admits 10 MB, a smaller one refuses it cleanly
    const std::string text = "a\n" + std::string(10u << 20, 'y') + "\n";
    CsvOptions o;
    o.maxFieldBytes = 1u << 20;
    try {
        parseCsv(text, "big.csv", o);
        FAIL() << "expected a ParseError";
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("big.csv:2: column 1: (\"a\") field longer than 1048576 bytes"), std::string::npos)
            << e.what();
    }
}

TEST(BadCsv, EmptyFile) {
    TempDir dir("csv");
    expectInputError(info(dir.file("empty.csv", "")), "empty.csv: empty file");
    expectInputError(info(dir.file("blank.csv", "\n\n\r\n")), "empty file");
}

TEST(BadCsv, HeaderOnly) {
    TempDir dir("csv");
    expectInputError(info(dir.file("header.csv", "X,Y,Z\n")), "header.csv: no records: 3 columns but no rows");
    expectInputError(runCli({"volume", "--templates", "--data", dir.file("h2.csv", "X,Y,Z")}), "no records");
}

TEST(BadCsv, ColumnAllMissingWorksAndTakesDefaults) {
    TempDir dir("csv");
    const auto f = dir.file("missing.csv", "X,Y,Z,gone\n0.1,0.2,0.3,\n0.4,0.5,0.6,NA\n0.7,0.8,0.9,null\n");
    CliResult r = info(f);
    expectSuccess(r);
    EXPECT_NE(r.out.find("(all missing)"), std::string::npos) << r.describe();
    r = runCli({"volume", "--templates", "-d", "16", "--data", f, "--map", "shape=gone", "--map", "sand_height=gone"});
    expectSuccess(r);
    EXPECT_NE(r.out.find("templates for 3 hourglass glyphs"), std::string::npos) << r.describe();
    EXPECT_NE(r.out.find(": 1 templates"), std::string::npos) << "all glyphs take the default shape\n" << r.describe();
}

TEST(BadCsv, TenThousandCategoriesMappedToColour) {
    TempDir dir("csv");
    std::string csv = "X,Y,Z,cat\n";
    for (int i = 0; i < 10000; ++i)
        csv += std::to_string(i % 97 / 97.0) + "," + std::to_string(i % 89 / 89.0) + "," + std::to_string(i % 83 / 83.0) +
               ",category " + std::to_string(i) + "\n";
    const auto f = dir.file("cats.csv", csv);
    CliResult r = info(f);
    expectSuccess(r);
    EXPECT_NE(r.out.find("10000 categories"), std::string::npos) << r.describe();
    for (const char* glyph : {"hourglass", "cross", "diamond"}) {
        const bool hourglass = std::string(glyph) == "hourglass";
        r = runCli({"volume", "--templates", "-d", "16", "--glyph", glyph, "--data", f, "--map",
                    hourglass ? "sand_colour1=cat" : "colour1=cat", "--map", hourglass ? "head_colour2=cat" : "colour2=cat",
                    "--map", "shape=cat"});
        expectSuccess(r);
        EXPECT_NE(r.out.find("templates for 10000"), std::string::npos) << r.describe();
    }
    // and drawn: 10,000 glyphs, each coloured by its category
    const std::string png = dir / "cats.png";
    r = runCli({"render", "--data", f, "--map", "sand_colour1=cat", "--map", "head_colour1=cat", "-d", "16", "--planes", "4",
                "--texture", "8", "--width", "80", "--height", "60", "-o", png});
    expectSuccess(r);
    EXPECT_TRUE(std::filesystem::exists(png)) << r.describe();
}

TEST(BadCsv, NaNIsMissingInfinityIsAnError) {
    TempDir dir("csv");
    const CliResult r = info(dir.file("nan.csv", "v,w\n1,NaN\n2,nan\n3,4\n"));
    expectSuccess(r);
    EXPECT_NE(r.out.find("rows: 3"), std::string::npos) << r.describe();
    const Table t = readCsv(dir.path() / "nan.csv");
    EXPECT_EQ(t.column(1).missingCount(), 2u);
    expectInputError(info(dir.file("inf.csv", "v\n1\ninf\n")), "inf.csv:3: column 1: (\"v\") expected a finite number or a missing value, got \"inf\"");
    expectInputError(info(dir.file("neginf.csv", "v\n-Infinity\n")), "expected a finite number");
    // out of double range: an error, not a silent 0 (from_chars leaves its output unset on overflow)
    expectInputError(info(dir.file("huge.csv", "v\n1e999\n")), "expected a finite number");
    expectInputError(info(dir.file("neghuge.csv", "v\n-2e400\n")), "expected a finite number");
    const Table tiny = parseCsv("v\n1e-999\n-3e-400\n2\n", "tiny.csv");
    EXPECT_EQ(tiny.column(0).values[0], 0.0);
    EXPECT_EQ(tiny.column(0).values[1], 0.0);
    // NaN and inf as constants of a mapping are refused
    expectInputError(runCli({"volume", "--templates", "-n", "10", "--map", "shape=nan"}), "must lie in [0,1]");
    expectInputError(runCli({"volume", "--templates", "-n", "10", "--map", "shape=inf"}), "must lie in [0,1]");
}

TEST(BadMapping, FileThatIsNotJson) {
    TempDir dir("map");
    expectInputError(runCli({"volume", "--templates", "-n", "10", "--mapping", dir.file("m.json", "glyph: hourglass\n")}),
                     "m.json:1: column 1: not valid JSON");
    expectInputError(runCli({"volume", "--templates", "-n", "10", "--mapping", dir.file("bin.json", std::string("\0\1\2", 3))}),
                     "not valid JSON");
    expectInputError(runCli({"volume", "--templates", "-n", "10", "--mapping", dir.file("e.json", "")}), "not valid JSON");
    // found by fuzzing: a number out of double range used to escape as an uncaught nlohmann exception
    expectInputError(runCli({"volume", "--templates", "-n", "10", "--mapping",
                             dir.file("o.json", R"({"glyph": "hourglass", "features": {"shape": 1e400}})")}),
                     "number overflow");
    expectInputError(runCli({"volume", "--templates", "-n", "10", "--mapping", dir / "absent.json"}), "absent.json: no such file");
}

TEST(BadArguments, HugeVolumeResolution) {
    for (const char* d : {"100000", "0", "-5", "1e9", "99999999999999999999"}) {
        const CliResult r = runCli({"volume", "-d", d});
        EXPECT_NE(r.exitCode, 0) << d << "\n" << r.describe();
        EXPECT_EQ(r.signal, 0) << r.describe();
        EXPECT_NE(r.err.find("--resolution"), std::string::npos) << d << "\n" << r.describe();
        EXPECT_LT(r.maxRssKb, kRssLimitKb) << r.describe();
    }
    const CliResult r = runCli({"volume", "-d", "100000"});
    EXPECT_NE(r.err.find("expected a whole number in 8..256"), std::string::npos) << r.describe();
}

TEST(BadArguments, TemplatesBeyondTheMemoryBudget) {
    // 1022 templates of 256^3 (16 GiB), or up to 87,739 with a continuous shape: refused up front.
    for (const char* shape : {"shape=W", "shape=X"}) {
        const CliResult r = runCli({"volume", "--templates", "-n", "100000", "-d", "256", "--levels", "1024", "--map", shape});
        expectInputError(r, "lower the volume resolution (-d) or the template levels (--levels)");
        EXPECT_LT(r.seconds, 30.0);
    }
    // At this size the glyphs are drawn from their full templates (a far glyph's impostor needs only a coarse one);
    // the glyph size given, as 100,000 glyphs would otherwise be drawn smaller (defaultGlyphSize).
    TempDir dir("templates");
    const CliResult r = runCli({"render", "-n", "100000", "-d", "256", "--levels", "1024", "--map", "shape=X", "--glyph-size", "0.04", "--width",
                                "1600", "--height", "1200", "-o", dir / "never.png"});
    expectInputError(r, "GiB, more than the 4 GiB allowed");
    EXPECT_TRUE(test::filesIn(dir.path()).empty());
}

TEST(BadArguments, ZeroRecords) {
    TempDir dir("n0");
    expectInputError(runCli({"info", "-n", "0"}), "2sphere: the number of records (-n) must lie in 1..");
    expectInputError(runCli({"volume", "--templates", "-n", "0"}), "must lie in 1..");
    expectInputError(runCli({"generate", "2sphere", "-n", "0", "-o", dir / "zero.csv"}), "must lie in 1..");
    expectInputError(runCli({"info", "-n", "100000000000"}), "must lie in 1..10000000");
    EXPECT_TRUE(test::filesIn(dir.path()).empty()) << "generate left a file behind";
    const CliResult r = runCli({"info", "-n", "-1"});
    EXPECT_NE(r.exitCode, 0) << r.describe();
    EXPECT_EQ(r.signal, 0) << r.describe();
}

TEST(BadArguments, RenderImageSize) {
    // Refused before any data is read or any pixel is drawn, and no PNG is left behind.
    TempDir dir("render");
    const std::string out = dir / "img.png";
    for (const std::vector<std::string>& size : {std::vector<std::string>{"--width", "0"},
                                                 std::vector<std::string>{"--height", "0"},
                                                 std::vector<std::string>{"--width", "100000", "--height", "100000"},
                                                 std::vector<std::string>{"--width", "-3"}}) {
        std::vector<std::string> args = {"render", "-n", "10", "-o", out};
        args.insert(args.end(), size.begin(), size.end());
        const CliResult r = runCli(args);
        EXPECT_NE(r.exitCode, 0) << r.describe();
        EXPECT_EQ(r.signal, 0) << r.describe();
        EXPECT_TRUE(r.err.find("--width") != std::string::npos || r.err.find("--height") != std::string::npos) << r.describe();
        EXPECT_LT(r.maxRssKb, kRssLimitKb) << r.describe();
    }
    // within each bound, but too many pixels together
    expectInputError(runCli({"render", "-n", "10", "-o", out, "--width", "16384", "--height", "16384"}), "64 megapixels");
    expectInputError(runCli({"render", "-n", "0", "-o", out}), "must lie in 1..");
    expectInputError(runCli({"render", "--data", dir.file("bad.csv", "a,b\n1,2,3\n"), "-o", out}), "row has more fields");
    std::vector<std::string> names = test::filesIn(dir.path());
    EXPECT_EQ(names, std::vector<std::string>{"bad.csv"}) << "a failed render left a file behind";
}

TEST(BadSqlite, MissingTableListsTablesPresent) {
    TempDir dir("sqlite");
    const std::string db = dir / "d.sqlite";
    sqlite3* h = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(h, "CREATE TABLE alpha (x REAL); INSERT INTO alpha VALUES (1); CREATE TABLE beta (y REAL);",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(h);
    expectInputError(runCli({"info", "--data", db, "--table", "gamma"}), "no table named \"gamma\"; tables present: alpha, beta");
    expectInputError(runCli({"info", "--data", db, "--query", "SELEC 1"}), "SQL error");
    expectInputError(runCli({"info", "--data", db, "--query", "DELETE FROM alpha"}), "read-only");
    expectInputError(runCli({"info", "--data", db, "--table", "beta"}), "no records");
    expectInputError(runCli({"info", "--data", db}), "give either a table name");
}

TEST(BadDatabase, UnreachablePostgres) {
    // No server needed: nothing listens on port 1, and connect_timeout bounds a silent host.
    const CliResult r = runCli({"info", "--data", "postgresql://nobody:hunter22@127.0.0.1:1/nodb", "--table", "t"}, 30.0);
    expectInputError(r, "cannot connect");
    EXPECT_NE(r.err.find("127.0.0.1"), std::string::npos) << r.describe();
    EXPECT_EQ(r.err.find("hunter22"), std::string::npos) << r.describe();
    expectInputError(runCli({"info", "--data", "postgresql://nobody@127.0.0.1:notaport/db", "--table", "t"}, 30.0), "port");
}

TEST(BadInput, MissingOrOddDataPaths) {
    TempDir dir("paths");
    expectInputError(info(dir / "nope.csv"), "no such file");
    expectInputError(info(dir.path().string()), "is a directory");
}

TEST(NoPartialOutput, FailedCommandsWriteNothing) {
    TempDir dir("out");
    const auto bad = dir.file("bad.csv", "a,b\n1\n");
    // the source is read before the PNG is written, so a bad source leaves no PNG
    CliResult r = runCli({"volume", "--templates", "-d", "16", "--data", bad, "--out", dir / "slice.png"});
    expectInputError(r, "row has 1 field");
    EXPECT_FALSE(std::filesystem::exists(dir / "slice.png"));
    // an unwritable output: an error, and no temporary left behind
    r = runCli({"volume", "-d", "16", "--out", dir / "no_dir/slice.png"});
    EXPECT_NE(r.exitCode, 0) << r.describe();
    EXPECT_EQ(r.signal, 0) << r.describe();
    r = runCli({"generate", "2sphere", "-n", "10", "-o", dir / "no_dir/out.csv"});
    expectInputError(r, "cannot write");
    std::vector<std::string> names = test::filesIn(dir.path());
    EXPECT_EQ(names, std::vector<std::string>{"bad.csv"});
}

}  // namespace
}  // namespace vol
