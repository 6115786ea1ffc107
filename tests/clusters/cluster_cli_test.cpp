// --cluster on the command line: render draws the cluster glyphs, pick reports a group, pick --record
// says a record sits inside a closed cluster, bad groupings exit 2 naming the flag.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "support/cli_run.h"
#include "vol/io/png.h"

using ::testing::HasSubstr;
using vol::test::runCli;

namespace {

std::filesystem::path outDir() { return vol::test::testOutputDir("clusters"); }

TEST(ClusterCli, RenderDrawsClusterGlyphsAndPickReportsTheGroup) {
    const std::string png = (outDir() / "two.png").string();
    const auto r = runCli("render -n 500 --cluster k-means:2 -o " + png);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("502 hourglass glyphs"));
    const vol::RgbaImage img = vol::readPng(png);
    EXPECT_EQ(img.width, 640);

    // The middle of the framed view is on a cluster glyph (2sphere's two spheres make two large ones).
    const auto p = runCli("pick --at 320,240 -n 500 --cluster k-means:2 --json");
    ASSERT_EQ(p.status, 0) << p.output;
    const auto j = nlohmann::json::parse(p.output);
    EXPECT_TRUE(j["hit"].get<bool>());
    ASSERT_TRUE(j.contains("cluster")) << p.output;
    const std::size_t count = j["count"].get<std::size_t>();
    EXPECT_GT(count, 150u);
    EXPECT_LT(count, 350u);
    EXPECT_EQ(j["method"], "k-means++ (K = 2, seed 1) on X, Y, Z");
    const double lo = j["columns"]["X"]["min"], mean = j["columns"]["X"]["mean"], hi = j["columns"]["X"]["max"];
    EXPECT_LE(lo, mean);
    EXPECT_LE(mean, hi);
    EXPECT_EQ(j["columns"]["Kind"]["missing"], 0);
    EXPECT_TRUE(j["columns"]["Kind"].contains("mode"));
    const auto text = runCli("pick --at 320,240 -n 500 --cluster k-means:2");
    EXPECT_THAT(text.output, HasSubstr(fmt::format("{}: {} records (", j["cluster"].get<std::string>(), count)));
    EXPECT_THAT(text.output, HasSubstr("  Kind = mostly "));

    // A record inside a closed cluster glyph is not visible, and pick --record says why.
    const auto rec = runCli("pick --record 0 -n 500 --cluster k-means:2");
    ASSERT_EQ(rec.status, 0) << rec.output;
    EXPECT_THAT(rec.output, HasSubstr("inside the glyph of cluster"));
    // The same record without clusters is found.
    EXPECT_THAT(runCli("pick --record 0 -n 500").output, ::testing::Not(HasSubstr("cluster")));
}

// The description says what the picture shows: the cluster glyphs, how open each is, and how many
// records the closed ones hold (it said nothing of them and counted their records as drawn one by one).
TEST(ClusterCli, TheDescriptionListsTheClusterGlyphs) {
    const std::string png = (outDir() / "described.png").string(), json = (outDir() / "described.json").string();
    const auto r = runCli("render -n 500 --cluster k-means:2 -o " + png + " --describe " + json);
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream in(json);
    const auto j = nlohmann::json::parse(in);
    ASSERT_TRUE(j.contains("clusters")) << j.dump(1);
    EXPECT_EQ(j["clusters"]["method"], "k-means++ (K = 2, seed 1) on X, Y, Z");
    ASSERT_EQ(j["clusters"]["groups"].size(), 2u);
    std::size_t members = 0, closed = 0;
    for (const auto& g : j["clusters"]["groups"]) {
        members += g["records"].get<std::size_t>();
        if (g["openness"].get<double>() <= 0.0) closed += g["records"].get<std::size_t>();
        EXPECT_GE(g["openness"].get<double>(), 0.0);
        EXPECT_LE(g["openness"].get<double>(), 1.0);
    }
    EXPECT_EQ(members + j["clusters"]["unclustered"].get<std::size_t>(), 500u);
    EXPECT_EQ(j["records"]["in_closed_clusters"].get<std::size_t>(), closed);
    EXPECT_GT(closed, 0u);  // from the framed camera both clusters are closed
    // without --cluster there is no such section
    const auto plain = runCli("render -n 50 -o " + png + " --describe " + json);
    ASSERT_EQ(plain.status, 0) << plain.output;
    std::ifstream again(json);
    EXPECT_FALSE(nlohmann::json::parse(again).contains("clusters"));
}

TEST(ClusterCli, GroupingByAColumn) {
    const std::string png = (outDir() / "by_kind.png").string();
    const auto r = runCli("render -n 200 --width 320 --height 240 --cluster Kind -o " + png);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("203 hourglass glyphs"));  // 3 categories of Kind
}

TEST(ClusterCli, BadGroupingsExitTwoNamingTheFlag) {
    const std::string png = (outDir() / "bad.png").string();
    for (const char* bad : {"k-means:0", "k-means:x", "k-means:5000", "k-means:2:Nope", "Nope", "k-means:2:Kind", "k-means:51"}) {
        const auto r = runCli(fmt::format("render -n 50 --cluster '{}' -o {}", bad, png));
        EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
        EXPECT_THAT(r.output, HasSubstr("--cluster")) << bad;
    }
    for (const char* seed : {"-1", "1.5", "nan", "99999999999999999999999"}) {
        const auto r = runCli(fmt::format("render -n 50 --cluster k-means:2 --cluster-seed {} -o {}", seed, png));
        EXPECT_EQ(r.status, 2) << seed << ": " << r.output;
        EXPECT_THAT(r.output, HasSubstr("--cluster-seed")) << seed;
    }
    EXPECT_THAT(runCli("render -n 50 --cluster Nope -o " + png).output, HasSubstr("the dimensions: X, Y, Z, W"));
    EXPECT_THAT(runCli("render -n 50 --cluster k-means:2:Kind -o " + png).output, HasSubstr("nominal"));
    EXPECT_THAT(runCli("render -n 50 --cluster k-means:51 -o " + png).output, HasSubstr("more clusters than the 50 records"));
}

}  // namespace
