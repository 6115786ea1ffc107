// Column types through the command line (DESIGN 11, "types"): --kind on info, render, pick and view;
// what info prints (full-precision ranges, counts per category, plurals). Tables written by the tests.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.h"

using ::testing::HasSubstr;
using ::testing::Not;
using vol::test::CliResult;
using vol::test::runCli;

namespace {

class TypesCli : public ::testing::Test {
protected:
    std::string write(const std::string& name, const std::string& text) const { return dir_.file(name, text); }
    // The line of `info` output that describes a column.
    static std::string infoLine(const CliResult& r, const std::string& column) {
        std::istringstream in(r.out);
        std::string line;
        while (std::getline(in, line))
            if (line.rfind("  " + column + " ", 0) == 0) return line;
        return "(no line for " + column + ")";
    }
    static void expectFlagError(const CliResult& r, const std::string& text) {
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_THAT(r.err, HasSubstr(text)) << r.describe();
        EXPECT_THAT(r.err, HasSubstr("volumetrics: error: ")) << r.describe();
    }
    vol::test::TempDir dir_{"types-cli"};
};

}  // namespace

TEST_F(TypesCli, InfoPrintsFullPrecisionRanges) {
    const std::string csv = write("p.csv", "v,big,when\n0.123456789012,123456789.125,1998-06-12\n98765.4321,-0.000012345678,1999-01-02T10:30\n");
    const CliResult r = runCli({"info", csv});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_THAT(infoLine(r, "v"), HasSubstr("[0.123456789012, 98765.4321]"));
    EXPECT_THAT(infoLine(r, "big"), HasSubstr("[-1.2345678e-05, 123456789.125]"));
    EXPECT_THAT(infoLine(r, "when"), HasSubstr("time"));
    EXPECT_THAT(infoLine(r, "when"), HasSubstr("[1998-06-12 00:00, 1999-01-02 10:30]"));
}

TEST_F(TypesCli, InfoCountsEachCategoryWithPlurals) {
    const std::string csv = write("c.csv", "colour,one,code\nred,x,007\nblue,x,1.50\nred,x,abc\nred,x,007\ngreen,x,NA\n");
    const CliResult r = runCli({"info", csv});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_THAT(infoLine(r, "colour"), HasSubstr("3 categories"));
    EXPECT_THAT(infoLine(r, "colour"), HasSubstr("red (3 records), blue (1 record), green (1 record)"));
    EXPECT_THAT(infoLine(r, "one"), HasSubstr("1 category "));
    EXPECT_THAT(infoLine(r, "one"), HasSubstr("x (5 records)"));
    // a text column keeps its strings: 007 and 1.50 as written
    EXPECT_THAT(infoLine(r, "code"), HasSubstr("007 (2 records), 1.50 (1 record), abc (1 record)"));
    // more than five categories: the five with most records, then how many more
    std::string many = "k\n";
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k <= i; ++k) many.append("c").append(std::to_string(i)).append("\n");
    const CliResult m = runCli({"info", write("m.csv", many)});
    EXPECT_THAT(infoLine(m, "k"), HasSubstr("c7 (8 records), c6 (7 records), c5 (6 records), c4 (5 records), c3 (4 records), ... (3 more)"));
}

TEST_F(TypesCli, KindOverridesWhatInfoShows) {
    const std::string csv = write("k.csv", "Release Year,code,n\n1998,007,1\n2001,12,2\n");
    const CliResult before = runCli({"info", csv});
    ASSERT_EQ(before.exitCode, 0) << before.describe();
    EXPECT_THAT(infoLine(before, "Release Year"), HasSubstr("quantitative"));
    const CliResult r = runCli({"info", csv, "--kind", "Release Year=nominal", "--kind", "code=nominal", "--kind", "n=time"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_THAT(infoLine(r, "Release Year"), HasSubstr("nominal"));
    EXPECT_THAT(infoLine(r, "Release Year"), HasSubstr("1998 (1 record), 2001 (1 record)"));
    EXPECT_THAT(infoLine(r, "code"), HasSubstr("007 (1 record), 12 (1 record)"));
    EXPECT_THAT(infoLine(r, "n"), HasSubstr("time"));
    EXPECT_THAT(infoLine(r, "n"), HasSubstr("[0001-01-01, 0002-01-01]"));
}

TEST_F(TypesCli, BadKindFlagsExitTwoNamingTheFlag) {
    const std::string csv = write("b.csv", "a,b\n1,x\n2,y\n");
    expectFlagError(runCli({"info", csv, "--kind", "a=banana"}), "--kind a=banana: unknown kind \"banana\"; kinds: quantitative, ordinal, nominal, time");
    expectFlagError(runCli({"info", csv, "--kind", "zz=nominal"}), "--kind zz=nominal: no column \"zz\"");
    expectFlagError(runCli({"info", csv, "--kind", "b=quantitative"}), "column 2: (\"b\") expected a number for --kind b=quantitative, got \"x\"");
    expectFlagError(runCli({"render", "--data", csv, "--kind", "a", "-o", dir_ / "x.png"}), "--kind a: expected COLUMN=KIND");
    expectFlagError(runCli({"pick", "--data", csv, "--kind", "zz=time", "--at", "1,1"}), "--kind zz=time: no column \"zz\"");
    expectFlagError(runCli({"view", "--headless", "--data", csv, "--kind", "a=banana"}), "--kind a=banana: unknown kind");
    EXPECT_FALSE(std::filesystem::exists(dir_ / "x.png"));
}

TEST_F(TypesCli, RenderDrawsAKindOverriddenColumnAsCategories) {
    // code is numbers: quantitative; made nominal, the x axis ticks are its categories as written
    std::string text = "code,y,z\n";
    const char* codes[] = {"007", "12", "0042", "5"};
    for (int i = 0; i < 8; ++i) text += std::string(codes[i % 4]) + "," + std::to_string(i) + ".5," + std::to_string(8 - i) + ".25\n";
    const std::string csv = write("r.csv", text);
    auto axisOf = [&](std::vector<std::string> extra) {
        const std::string json = dir_ / "d.json", png = dir_ / "r.png";
        std::vector<std::string> args = {"render", "--data", csv, "--map", "x=code", "--width", "480", "--height", "360", "--planes", "8",
                                         "-d", "16", "-o", png, "--describe", json};
        args.insert(args.end(), extra.begin(), extra.end());
        const CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        const nlohmann::json d = nlohmann::json::parse(vol::test::readFile(json));
        for (const auto& a : d.at("axes"))
            if (a.at("axis") == "x") return a;
        ADD_FAILURE() << "no x axis in " << d.dump();
        return nlohmann::json();
    };
    const nlohmann::json plain = axisOf({});
    EXPECT_EQ(plain.at("dimension"), "code");
    EXPECT_NE(plain.at("kind"), "nominal");
    const nlohmann::json nominal = axisOf({"--kind", "code=nominal"});
    EXPECT_EQ(nominal.at("kind"), "nominal");
    std::vector<std::string> labels;
    for (const auto& t : nominal.at("ticks")) labels.push_back(t.at("label"));
    EXPECT_THAT(labels, testing::UnorderedElementsAre("0042", "007", "12", "5"));
}

TEST_F(TypesCli, PickShowsTheValueOfAKindOverriddenColumnAsWritten) {
    // one record at the middle of the plot: looking at the middle from the front, it is under the centre pixel
    const std::string csv = write("one.csv", "X,Y,Z,code\n0.5,0.5,0.5,007\n");
    auto pickCode = [&](std::vector<std::string> extra) {
        std::vector<std::string> args = {"pick", "--data", csv, "--glyph", "diamond", "--map", "shape=0", "--azimuth", "0", "--elevation", "0",
                                         "--target", "0.5,0.5,0.5", "--glyph-size", "0.3", "--at", "320,240", "--json"};
        args.insert(args.end(), extra.begin(), extra.end());
        const CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        const nlohmann::json j = nlohmann::json::parse(r.out);
        EXPECT_TRUE(j.at("hit").get<bool>()) << r.out;
        return j.at("values").at("code");
    };
    EXPECT_EQ(pickCode({}), 7.0);
    EXPECT_EQ(pickCode({"--kind", "code=nominal"}), "007");
}

// info --suggest: the proposal with a line of reasons per feature and the flags that draw it; --json the
// same as JSON; --json or --glyph without --suggest, or an unknown glyph, is refused.
TEST_F(TypesCli, InfoSuggestsAMappingWithReasons) {
    std::string text = "id,when,a,twice_a,b,c,group\n";
    for (int i = 1; i <= 30; ++i)
        text += std::to_string(i) + ",2001-01-" + std::to_string(10 + i % 18) + "," + std::to_string((i * 37 % 31) / 2.0) + "," +
                std::to_string(2 * (i * 37 % 31) + 1) + "," + std::to_string(i * 13 % 17) + "," + std::to_string(i % 7 + i % 5) + "," +
                (i % 2 ? "g" : "h") + "\n";
    const std::string csv = write("s.csv", text);
    const CliResult r = runCli({"info", csv, "--suggest"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_THAT(r.out, HasSubstr("id: left out, an identifier"));
    EXPECT_THAT(r.out, HasSubstr("a near-duplicate of"));
    EXPECT_THAT(r.out, HasSubstr("sand_colour1, head_colour1 <- group: colour"));
    EXPECT_THAT(r.out, HasSubstr("to draw it: volumetrics render --glyph hourglass --map \"x="));
    const CliResult j = runCli({"info", csv, "--suggest", "--json", "--glyph", "cross"});
    ASSERT_EQ(j.exitCode, 0) << j.describe();
    const nlohmann::json doc = nlohmann::json::parse(j.out);
    EXPECT_EQ(doc["glyph"], "cross");
    ASSERT_GE(doc["features"].size(), 5u);
    EXPECT_EQ(doc["features"][0]["feature"], "x");
    for (const auto& f : doc["features"]) {
        EXPECT_NE(f["dimension"], "id");
        if (f["feature"] == "shape") {
            EXPECT_NE(f["dimension"], "when");
        }
        EXPECT_FALSE(f["reason"].get<std::string>().empty());
    }
    expectFlagError(runCli({"info", csv, "--json"}), "info --json: only with --suggest");
    expectFlagError(runCli({"info", csv, "--suggest", "--glyph", "teapot"}), "unknown glyph type");
}
