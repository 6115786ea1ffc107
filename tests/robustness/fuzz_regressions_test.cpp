// Replays every input under tests/fuzz/regressions/ (crashers the fuzzers found, kept after the fix)
// and the seed corpora under tests/fuzz/corpus/ through the same calls and invariant checks the
// fuzz targets make (fuzz/fuzz_checks.h). Each must parse or fail with vol::InputError:
// never crash, and never throw anything else. The sanitizer build (scripts/test.sh asan) runs
// them under ASan and UBSan as well.
#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzz_checks.h"  // fuzz/: the same calls and invariants as the fuzz targets
#include "fuzz_glyph_file_checks.h"
#include "fuzz_spec_checks.h"
#include "support/process.h"
#include "vol/base/error.h"
#include "vol/data/csv_reader.h"
#include "vol/data/normalize.h"
#include "vol/data/two_sphere.h"
#include "vol/mapping/mapping.h"
#include "support/paths.h"

namespace vol {
namespace {

std::vector<std::filesystem::path> inputs(const std::string& kind) {
    std::vector<std::filesystem::path> files;
    for (const char* set : {"regressions", "corpus"}) {
        const std::filesystem::path dir = std::filesystem::path(vol::test::fuzzDir()) / set / kind;
        if (!std::filesystem::is_directory(dir)) continue;
        for (const auto& e : std::filesystem::directory_iterator(dir))
            if (e.is_regular_file()) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(FuzzRegressions, CsvInputsParseOrFailCleanly) {
    const auto files = inputs("csv");
    ASSERT_FALSE(files.empty()) << "no inputs under " << vol::test::fuzzDir();
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        EXPECT_NO_THROW(fuzz::csvOne(test::readFile(f)));
    }
}

TEST(FuzzRegressions, MappingInputsParseOrFailCleanly) {
    const auto files = inputs("mapping");
    ASSERT_FALSE(files.empty()) << "no inputs under " << vol::test::fuzzDir();
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        EXPECT_NO_THROW(fuzz::mappingOne(test::readFile(f)));
    }
}

TEST(FuzzRegressions, GlyphFileInputsParseOrFailCleanly) {
    const auto files = inputs("glyph_file");
    ASSERT_FALSE(files.empty()) << "no inputs under " << vol::test::fuzzDir();
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        EXPECT_NO_THROW(fuzz::glyphFileOne(test::readFile(f)));
    }
}

TEST(FuzzRegressions, FilterInputsParseOrFailCleanly) {
    const auto files = inputs("filter");
    ASSERT_FALSE(files.empty()) << "no inputs under " << vol::test::fuzzDir();
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        EXPECT_NO_THROW(fuzz::filterOne(test::readFile(f)));
    }
}

// The parsers with no seeds before this round: wall configurations, head positions, dates, and the
// --range / --scale / --invert / --kind specs (fuzz/fuzz_spec_checks.h).
TEST(FuzzRegressions, WallHeadDateAndSpecInputsParseOrFailCleanly) {
    for (const auto& [kind, check] : std::vector<std::pair<std::string, void (*)(std::string_view)>>{
             {"walls", fuzz::wallsOne}, {"head", fuzz::headOne}, {"dates", fuzz::dateOne}, {"specs", fuzz::specOne}}) {
        const auto files = inputs(kind);
        EXPECT_GE(files.size(), 2u) << "no inputs for " << kind << " under " << vol::test::fuzzDir();
        for (const auto& f : files) {
            SCOPED_TRACE(f.string());
            EXPECT_NO_THROW(check(test::readFile(f)));
        }
    }
    // forms the seeds leave out: a leap day's time, a year range, a bare brace
    EXPECT_NO_THROW(fuzz::dateOne("2024-02-29T12:00:00Z"));
    EXPECT_NO_THROW(fuzz::specOne(std::string("\x00day=2020,2021\n")));
    EXPECT_NO_THROW(fuzz::wallsOne("{"));
}

TEST(FuzzRegressions, MappingNumberOutOfDoubleRangeIsAnInputError) {
    // The first crasher: nlohmann::json throws out_of_range (not parse_error) for 1e400.
    const Table table = generateTwoSphere({.records = 4, .seed = 1});
    for (const char* text : {"1e400", R"({"glyph": "hourglass", "features": {"shape": 1e400}})", "[-1e99999]"}) {
        SCOPED_TRACE(text);
        try {
            parseMappingJson(text, "m.json", table);
            ADD_FAILURE() << "expected an InputError";
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("m.json:1: column ", 0), 0u) << e.what();
            EXPECT_NE(std::string(e.what()).find(": not valid JSON: number overflow"), std::string::npos) << e.what();
        }
    }
}

TEST(FuzzRegressions, FormatCsvRoundTripsALoneMissingValue) {
    // A one-column table with a missing value used to be written as a blank line, which the reader skips.
    const Table t = parseCsv("v\n1\nNA\n3\n", "one.csv");
    const Table back = parseCsv(formatCsv(t), "back.csv");
    ASSERT_EQ(back.rows(), 3u);
    EXPECT_TRUE(back.column(0).isMissing(1));
    EXPECT_NO_THROW(fuzz::csvOne("v\n1\nNA\n3\n"));
}

TEST(FuzzRegressions, CsvHeaderWithManyColumnsIsLinear) {
    // 100,000 distinct empty header names used to be checked against each other pairwise.
    std::string header(99999, ',');
    header += "\n";
    std::string row(99999, ',');
    row += "1\n";
    const Table t = parseCsv(header + row, "wide.csv");
    EXPECT_EQ(t.columnCount(), 100000u);
    EXPECT_THROW(parseCsv(std::string(100000, ',') + "\n", "wider.csv"), ParseError);
}

}  // namespace
}  // namespace vol
