// The volumetrics command line, run as a separate process: exit codes and what it prints.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "support/cli_run.h"
#include "support/temp_dir.h"
#include "vol/io/png.h"
#include "support/paths.h"

using ::testing::HasSubstr;
using ::testing::Not;

namespace {

using vol::test::CliRun;
using vol::test::kCli;
const std::string kData = vol::test::testDataDir();

std::string quote(const std::string& s) { return vol::test::shellQuote(s); }
CliRun run(const std::string& args) { return vol::test::runCli(args); }

struct InfoRow {
    std::string kind, range, categories;
    long missing = -1;
};

// Rows of `info` output: "  NAME  KIND  RANGE  MISSING  CATEGORIES"; the range may hold spaces, the
// missing count is the first whole number after it that stands alone.
std::map<std::string, InfoRow> parseInfo(const std::string& out) {
    std::map<std::string, InfoRow> rows;
    static const std::regex line(R"(^  (\S+)\s+(quantitative|ordinal|nominal|time)\s+(\S.*?)\s+(\d+)(?:\s+(.*?))?\s*$)");
    std::istringstream in(out);
    std::string l;
    while (std::getline(in, l)) {
        std::smatch m;
        if (std::regex_match(l, m, line)) rows[m[1]] = {m[2], m[3], m[5], std::stol(m[4])};
    }
    return rows;
}

}  // namespace

TEST(Cli, BinaryExists) {
    ASSERT_TRUE(std::filesystem::exists(kCli)) << kCli;
    const CliRun r = run("--version");
    EXPECT_EQ(r.status, 0);
    EXPECT_THAT(r.output, HasSubstr("volumetrics"));
}

TEST(Cli, InfoReportsKindsMissingCountsAndCategories) {
    const CliRun r = run("info " + quote(kData + "/missing_and_nominal.csv"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("rows: 5"));
    EXPECT_THAT(r.output, HasSubstr("columns: 4"));
    const auto rows = parseInfo(r.output);
    ASSERT_EQ(rows.size(), 4u) << r.output;

    EXPECT_EQ(rows.at("id").kind, "quantitative");  // integers 1..5, one row each: not ordinal
    EXPECT_EQ(rows.at("id").missing, 0);
    EXPECT_EQ(rows.at("id").range, "[1, 5]");

    EXPECT_EQ(rows.at("score").kind, "quantitative");
    EXPECT_EQ(rows.at("score").missing, 2);  // an empty field and NA
    EXPECT_EQ(rows.at("score").range, "[0.5, 2.25]");

    EXPECT_EQ(rows.at("colour").kind, "nominal");
    EXPECT_EQ(rows.at("colour").missing, 1);
    EXPECT_EQ(rows.at("colour").range, "3 categories");
    EXPECT_EQ(rows.at("colour").categories, "red (2 records), blue (1 record), green (1 record)");  // most records first

    EXPECT_EQ(rows.at("grade").kind, "quantitative");  // 3, 1, 2, 1: three levels in four rows
    EXPECT_EQ(rows.at("grade").missing, 1);
    EXPECT_EQ(rows.at("grade").range, "[1, 3]");
}

TEST(Cli, InfoOnTheGenerator) {
    const CliRun r = run("info -n 40");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("rows: 40"));
    const auto rows = parseInfo(r.output);
    ASSERT_EQ(rows.count("Kind"), 1u) << r.output;
    EXPECT_THAT(rows.at("Kind").categories, testing::MatchesRegex(R"((alpha|beta|gamma) \([0-9]+ records?\), (alpha|beta|gamma) \([0-9]+ records?\), (alpha|beta|gamma) \([0-9]+ records?\))"));
    EXPECT_EQ(rows.at("W").kind, "quantitative");  // the cluster id, a 0/1 code
}

TEST(Cli, MalformedCsvNamesLineAndColumn) {
    const std::string file = kData + "/unterminated_quote.csv";
    const CliRun r = run("info " + quote(file));
    EXPECT_NE(r.status, 0);
    EXPECT_THAT(r.output, HasSubstr(file + ":3: column 2: (\"b\") unterminated quoted field"));
    const std::string ragged = kData + "/ragged_row.csv";
    const CliRun r2 = run("info " + quote(ragged));
    EXPECT_NE(r2.status, 0);
    EXPECT_THAT(r2.output, HasSubstr(ragged + ":3: column 3: (\"z\") row has 2 fields, expected 3"));
}

TEST(Cli, MissingFileIsAnError) {
    const CliRun r = run("info /nonexistent/data.csv");
    EXPECT_NE(r.status, 0);
    EXPECT_THAT(r.output, HasSubstr("/nonexistent/data.csv"));
}

TEST(Cli, GenerateThenInfo) {
    vol::test::TempDir dir;
    const auto out = dir.file("g.csv");
    const CliRun g = run("generate 2sphere -n 123 --seed 5 -o " + quote(out.string()));
    ASSERT_EQ(g.status, 0) << g.output;
    const CliRun i = run("info " + quote(out.string()));
    ASSERT_EQ(i.status, 0) << i.output;
    EXPECT_THAT(i.output, HasSubstr("rows: 123"));
    EXPECT_THAT(i.output, HasSubstr("columns: 7"));
}

TEST(Cli, VolumeStatsIsBitExact) {
    const CliRun r = run("volume --glyph hourglass --shape 0.7 --sand 0.4 -d 64 --stats");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("bit-exact"));
    EXPECT_THAT(r.output, Not(HasSubstr("MISMATCH")));
    EXPECT_THAT(r.output, HasSubstr("resolution 64^3"));
    EXPECT_THAT(r.output, HasSubstr("1048576"));  // the 32-bit RGBA baseline, 4 * 64^3 bytes
}

TEST(Cli, VolumeStatsEveryGlyph) {
    for (const char* g : {"cross", "diamond", "hourglass"}) {
        const CliRun r = run(std::string("volume --glyph ") + g + " --shape 0.5 -d 33 --stats");
        EXPECT_EQ(r.status, 0) << g << ": " << r.output;
        EXPECT_THAT(r.output, HasSubstr("bit-exact")) << g;
    }
}

// A stereo pair from render: a glyph at the focal plane (the target, by default) sits at the same place in
// both eyes' halves; one nearer the eyes is seen crossed (further right by the left eye), one farther
// uncrossed; never higher or lower in one eye.
TEST(Cli, StereoPairsShowDepthAsParallax) {
    vol::test::TempDir dir;
    const auto csv = dir.write("three.csv", "a,c\n0.2,1\n0.5,0.5\n0.8,0\n");
    struct Centre {
        double x = 0, y = 0;
        long n = 0;
    };
    auto centres = [&](const std::string& where) {
        const auto png = dir.file("pair.png");
        const CliRun r = run("render --data " + quote(csv.string()) + " --map x=a --map y=0.5 --map z=c --where " + quote(where) +
                             " --target 0.5,0.5,0.5 --azimuth 0 --elevation 0 --glyph-size 0.08 --no-grid --no-axes --no-legend"
                             " --width 320 --height 240 --stereo side-by-side --eye-separation 0.2 -o " + quote(png.string()));
        EXPECT_EQ(r.status, 0) << r.output;
        const vol::RgbaImage img = vol::readPng(png);
        EXPECT_EQ(img.width, 640);
        EXPECT_EQ(img.height, 240);
        std::array<Centre, 2> c{};
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                const std::uint8_t* p = img.at(x, y);
                if (p[0] + p[1] + p[2] < 60) continue;
                Centre& e = c[x < 320 ? 0 : 1];
                e.x += x < 320 ? x : x - 320, e.y += y, ++e.n;
            }
        for (Centre& e : c) {
            EXPECT_GT(e.n, 20) << where;
            e.x /= static_cast<double>(e.n), e.y /= static_cast<double>(e.n);
        }
        return c;
    };
    const auto focal = centres("a == 0.5"), nearer = centres("a == 0.2"), farther = centres("a == 0.8");
    EXPECT_NEAR(focal[0].x, focal[1].x, 0.5);
    EXPECT_GT(nearer[0].x, nearer[1].x + 2.0);
    EXPECT_LT(farther[0].x, farther[1].x - 2.0);
    for (const auto& c : {focal, nearer, farther}) EXPECT_NEAR(c[0].y, c[1].y, 0.5);
    // --describe speaks of one view only
    const CliRun both = run("render -n 10 --stereo anaglyph --describe " + quote(dir.file("d.json").string()) + " -o " +
                            quote(dir.file("a.png").string()));
    EXPECT_EQ(both.status, 2) << both.output;
    EXPECT_THAT(both.output, HasSubstr("--stereo"));
    // a pair twice an image's size stays within the image limit
    const CliRun big = run("render -n 5 --stereo top-bottom --width 8192 --height 8192 -o " + quote(dir.file("big.png").string()));
    EXPECT_EQ(big.status, 2) << big.output;
    EXPECT_THAT(big.output, HasSubstr("larger than 64 megapixels"));
    EXPECT_FALSE(std::filesystem::exists(dir.file("big.png")));
}

TEST(Cli, VolumeWritesThePng) {
    vol::test::TempDir dir;
    const auto png = dir.file("slice.png");
    const CliRun r = run("volume --glyph diamond -d 16 --out " + quote(png.string()));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(png));
    const CliRun bad = run("volume --glyph diamond -d 16 --out " + quote((dir.path() / "no" / "x.png").string()));
    EXPECT_NE(bad.status, 0);
}

TEST(Cli, TemplatesStayUnder64MiB) {
    const CliRun r = run("volume --templates -n 100000 -d 64");
    ASSERT_EQ(r.status, 0) << r.output;
    std::smatch m;
    static const std::regex figures(R"(for (\d+) hourglass glyphs .*: (\d+) templates, ([0-9.]+) MiB as label volumes)");
    ASSERT_TRUE(std::regex_search(r.output, m, figures)) << r.output;
    EXPECT_EQ(std::stol(m[1]), 100000);
    const long templates = std::stol(m[2]);
    const double mib = std::stod(m[3]);
    // default mapping on 2sphere: shape = W (two values), sand = Z (32 levels): at most 64 templates of
    // 64^3 bytes = 1/4 MiB each, so at most 16 MiB whatever the record count
    EXPECT_LE(templates, 64);
    EXPECT_GE(templates, 2);
    EXPECT_NEAR(mib, templates * 0.25, 0.01);
    EXPECT_LT(mib, 64.0);
    // held reduced, and the shading volumes with shared bricks: far less than the volumes would take
    static const std::regex reduced(R"(held as reduced forms: ([0-9.]+) MiB)");
    static const std::regex all(R"(templates in all: ([0-9.]+) MiB, against ([0-9.]+) MiB)");
    ASSERT_TRUE(std::regex_search(r.output, m, reduced)) << r.output;
    EXPECT_LT(std::stod(m[1]), mib / 4);
    EXPECT_GT(std::stod(m[1]), 0.0);
    ASSERT_TRUE(std::regex_search(r.output, m, all)) << r.output;
    EXPECT_LT(std::stod(m[1]), std::stod(m[2]) / 3);
    EXPECT_NEAR(std::stod(m[2]), 3 * mib, 0.02);  // a label volume and two bytes per voxel of shading
}

TEST(Cli, BadFlagsAreErrors) {
    EXPECT_NE(run("volume --glyph teapot").status, 0);
    EXPECT_THAT(run("volume --glyph teapot").output, HasSubstr("cross, diamond, hourglass"));
    EXPECT_NE(run("volume -d 4").status, 0);  // below the resolution range
    EXPECT_NE(run("volume --templates -n 10 --map bogus=X").status, 0);
    EXPECT_NE(run("").status, 0);  // a subcommand is required
}

namespace vol {
namespace {

// `render --backend auto` takes OpenGL where it runs on a GPU and the CPU renderer where OpenGL is a
// software rasterizer (slower here), saying so; with --gpu-slicing, OpenGL wherever a context starts.
// What this machine's OpenGL is, `--backend gl` says.
TEST(Cli, RenderAutoTakesTheCpuRendererOverASoftwareRasterizer) {
    test::TempDir dir;
    const auto out = dir.file("a.png").string();
    const test::CliRun gl = test::runCli("render -n 20 --backend gl -o " + test::shellQuote(out));
    if (gl.status != 0) GTEST_SKIP() << "no OpenGL here: " << gl.output;
    const std::size_t at = gl.output.find(", gl: ");
    ASSERT_NE(at, std::string::npos) << gl.output;
    std::string renderer = gl.output.substr(at + 6);
    for (char& c : renderer) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool software = renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos ||
                          renderer.find("swrast") != std::string::npos;
    const test::CliRun a = test::runCli("render -n 20 --backend auto -o " + test::shellQuote(out));
    ASSERT_EQ(a.status, 0) << a.output;
    if (software) {
        EXPECT_NE(a.output.find("HD, cpu)"), std::string::npos) << a.output;
        EXPECT_NE(a.output.find("is a software rasterizer, slower than the CPU renderer; using the CPU renderer"), std::string::npos) << a.output;
    } else {
        EXPECT_NE(a.output.find(", gl: "), std::string::npos) << a.output;
    }
    const test::CliRun sliced = test::runCli("render -n 20 --backend auto --gpu-slicing -o " + test::shellQuote(out));
    ASSERT_EQ(sliced.status, 0) << sliced.output;
    EXPECT_NE(sliced.output.find(", gl: "), std::string::npos) << "--gpu-slicing asks for OpenGL's shaders: " << sliced.output;
}

}  // namespace
}  // namespace vol
