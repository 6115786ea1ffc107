// No work grows faster than its input: the texts a picture draws (a column name, a category, an axis of
// many categories, the legend) cost about their length, so a megabyte of text or 10^5 categories draw
// in about the time of a small table. Each case runs the built executable under a tight limit; nothing
// here times the work, the limit only turns a quadratic loop (minutes) into a failure.
#include <gtest/gtest.h>

#include <string>

#include "support/process.h"

namespace vol {
namespace {

using test::CliResult;
using test::runCli;
using test::TempDir;

// A picture that was drawn: exit 0, within the limit, and a PNG.
void expectDrawn(const CliResult& r, const std::string& png) {
    EXPECT_FALSE(r.timedOut) << "still drawing after the limit: work that grows faster than its input\n" << r.describe();
    EXPECT_EQ(r.signal, 0) << r.describe();
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_EQ(test::readFile(png).substr(1, 3), "PNG");
}

constexpr double kLimit = 30.0;  // seconds; each case takes well under one in a release build

TEST(LinearWork, AMegabyteColumnNameIsAnAxisTitleAndALegendEntry) {
    TempDir dir("linear");
    const std::string name(1u << 20, 'N');
    // The first column drives x (the default mapping) and the colour: its name is the title and the legend's.
    const std::string csv = dir.file("long.csv", name + ",y,z\n1,2,3\n2,3,4\n3,1,2\n");
    expectDrawn(runCli({"render", "--data", csv, "-o", dir / "a.png"}, kLimit), dir / "a.png");
    // and in the describe JSON, shortened as drawn
    const CliResult r = runCli({"render", "--data", csv, "-o", dir / "b.png", "--describe", dir / "b.json"}, kLimit);
    expectDrawn(r, dir / "b.png");
    // the name in full (a machine-readable account), once per place it names it: linear in the name
    EXPECT_LT(test::readFile(dir / "b.json").size(), 4u << 20) << "the description repeats the megabyte";
}

TEST(LinearWork, AMegabyteCategoryOnAnAxisAndInTheLegend) {
    TempDir dir("linear");
    const std::string csv = dir.file("cat.csv", "x,y,z,c\n1,2,3," + std::string(1u << 20, 'c') + "\n2,3,4,b\n3,1,2,a\n");
    expectDrawn(runCli({"render", "--data", csv, "--map", "x=c", "--map", "sand_colour1=c", "-o", dir / "a.png"}, kLimit), dir / "a.png");
}

TEST(LinearWork, AnAxisOfAHundredThousandCategoriesIsThinnedInLinearTime) {
    TempDir dir("linear");
    std::string csv = "x,y,z,c\n";
    csv.reserve(4u << 20);
    for (int i = 0; i < 100000; ++i) csv += std::to_string(i % 7) + ",1,2,category" + std::to_string(i) + "\n";
    const std::string path = dir.file("many.csv", csv);
    // One record drawn; both axes carry every category (thinned to what fits).
    expectDrawn(runCli({"render", "--data", path, "--map", "x=c", "--map", "y=c", "--where", "c == 'category0'", "-o", dir / "a.png"}, kLimit),
                dir / "a.png");
}

}  // namespace
}  // namespace vol
