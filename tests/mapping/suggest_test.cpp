// Mapping guidance (mapping/suggest.h): the most telling dimensions on the strongest features, an
// identifier and a date kept off shape, a near-duplicate not chosen twice.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <set>
#include <string>

#include "vol/data/csv_reader.h"
#include "vol/data/two_sphere.h"
#include "vol/mapping/mapping.h"
#include "vol/mapping/suggest.h"

namespace vol {
namespace {

std::optional<std::string> dimensionOn(const Mapping& m, const Table& t, Feature f) {
    const Binding& b = m.binding(f);
    if (b.kind != Binding::Kind::Dimension) return std::nullopt;
    return t.column(b.column).name;
}

// id 1..40 (an identifier), a date, a, b, c measurements, twice_a = 2a + 1 (a duplicate), a few groups.
Table awkwardTable() {
    std::string csv = "id,when,a,twice_a,b,c,group\n";
    for (int i = 1; i <= 40; ++i) {
        const double a = (i * 37 % 41) / 4.0, b = (i * 13 % 17) * 1.5, c = (i % 7) * 3.0 + (i % 5);
        csv += fmt::format("{},2001-{:02}-{:02},{},{},{},{},{}\n", i, 1 + i % 12, 1 + i % 28, a, 2 * a + 1, b, c, "gh"[i % 2]);
    }
    return parseCsv(csv, "awkward.csv");
}

TEST(Suggest, BundledDataGetsPositionColourAndShape) {
    const Table t = generateTwoSphere({.records = 500, .seed = 1});
    const MappingSuggestion s = suggestMapping(*findGlyphType("hourglass"), t);
    std::set<std::string> positions;
    for (Feature f : {Feature::X, Feature::Y, Feature::Z}) {
        const auto d = dimensionOn(s.mapping, t, f);
        ASSERT_TRUE(d) << featureName(f);
        positions.insert(*d);
    }
    EXPECT_EQ(positions.size(), 3u);  // three different dimensions
    for (const std::string& p : positions) EXPECT_NE(t.column(*t.find(p)).kind, ColumnKind::Nominal);
    EXPECT_EQ(dimensionOn(s.mapping, t, Feature::SandColour1), "Kind");  // the nominal column's groups on colour
    EXPECT_EQ(dimensionOn(s.mapping, t, Feature::HeadColour1), "Kind");
    // strongest first, one line of reasons each
    ASSERT_GE(s.proposals.size(), 5u);
    EXPECT_EQ(s.proposals.front().features.front(), Feature::X);
    for (const FeatureProposal& p : s.proposals) EXPECT_NE(p.reason.find("spread"), std::string::npos) << p.reason;
    // dimensions ranked by score
    for (std::size_t i = 1; i < s.dimensions.size(); ++i)
        if (s.dimensions[i].leftOut.empty()) {
            EXPECT_GE(s.dimensions[i - 1].score, s.dimensions[i].score);
        }
}

TEST(Suggest, IdentifierAndDateNeverOnShapeAndADuplicateNotChosenTwice) {
    const Table t = awkwardTable();
    for (const char* glyph : {"hourglass", "cross"}) {
        const MappingSuggestion s = suggestMapping(*findGlyphType(glyph), t);
        std::set<std::string> used;
        for (std::size_t i = 0; i < kFeatureCount; ++i)
            if (const auto d = dimensionOn(s.mapping, t, static_cast<Feature>(i))) used.insert(*d);
        EXPECT_FALSE(used.count("id")) << glyph << ": the identifier was proposed";
        for (Feature f : {Feature::Shape, Feature::Size, Feature::Texture}) EXPECT_NE(dimensionOn(s.mapping, t, f), "when") << glyph;
        EXPECT_FALSE(used.count("a") && used.count("twice_a")) << glyph << ": a and its duplicate both chosen";
        EXPECT_TRUE(used.count("a") || used.count("twice_a"));
        ASSERT_EQ(s.passedOver.size(), 1u);
        EXPECT_NE(s.passedOver[0].find("near-duplicate"), std::string::npos);
        EXPECT_EQ(dimensionOn(s.mapping, t, glyph == std::string("cross") ? Feature::Colour1 : Feature::SandColour1), "group");
        bool idLeftOut = false;
        for (const DimensionRank& d : s.dimensions) idLeftOut |= t.column(d.column).name == "id" && !d.leftOut.empty();
        EXPECT_TRUE(idLeftOut);
        // the default mapping keeps the same rules
        const Mapping def = defaultMapping(*findGlyphType(glyph), t);
        EXPECT_NE(dimensionOn(def, t, Feature::Shape), "id");
        EXPECT_NE(dimensionOn(def, t, Feature::Shape), "when");
    }
}

}  // namespace
}  // namespace vol
