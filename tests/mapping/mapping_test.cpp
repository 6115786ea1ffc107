// Mappings (DESIGN 1-2): the seed's table H.1 as the default, and --map assignments.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "vol/base/error.h"
#include "vol/data/csv_reader.h"
#include "vol/data/two_sphere.h"
#include "vol/mapping/mapping.h"

using ::testing::HasSubstr;
using ::testing::Not;
using vol::Binding;
using vol::Feature;
using vol::Mapping;
using vol::Table;

namespace {

const vol::GlyphType& glyph(std::string_view name) {
    const vol::GlyphType* t = vol::findGlyphType(name);
    if (!t) throw std::runtime_error("no glyph type " + std::string(name));
    return *t;
}

const Table& sphere() {
    static const Table t = vol::generateTwoSphere({.records = 50, .seed = 1});
    return t;
}

void expectDimension(const Mapping& m, Feature f, const Table& t, std::string_view column) {
    const Binding& b = m.binding(f);
    EXPECT_EQ(b.kind, Binding::Kind::Dimension) << vol::featureName(f);
    if (b.kind == Binding::Kind::Dimension) {
        EXPECT_EQ(t.column(b.column).name, column) << vol::featureName(f);
    }
}

void expectDefault(const Mapping& m, Feature f) {
    EXPECT_EQ(m.binding(f).kind, Binding::Kind::Default) << vol::featureName(f);
}

Mapping apply(const Mapping& base, std::vector<std::string> assignments, const Table& t = sphere()) {
    return vol::applyAssignments(base, t, assignments);
}

std::string errorOf(const Mapping& base, std::vector<std::string> assignments, const Table& t = sphere()) {
    try {
        (void)vol::applyAssignments(base, t, assignments);
    } catch (const vol::InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return {};
}

}  // namespace

TEST(DefaultMapping, HourglassOnTwoSphereIsSeedTableH1) {
    const Table& t = sphere();
    const Mapping m = vol::defaultMapping(glyph("hourglass"), t);
    EXPECT_EQ(&m.type(), &glyph("hourglass"));
    expectDimension(m, Feature::X, t, "X");
    expectDimension(m, Feature::Y, t, "Y");
    expectDimension(m, Feature::Z, t, "Z");
    expectDimension(m, Feature::Shape, t, "W");
    expectDimension(m, Feature::SandHeight, t, "Z");
    expectDimension(m, Feature::SandColour1, t, "X");
    expectDimension(m, Feature::SandColour2, t, "Y");
    expectDimension(m, Feature::HeadColour1, t, "X");
    expectDimension(m, Feature::FootColour1, t, "Y");
    for (Feature f : {Feature::Size, Feature::Pose, Feature::HeadColour2, Feature::FootColour2, Feature::Transparency,
                      Feature::Texture, Feature::TextureOrientation, Feature::Specular, Feature::Sound})
        expectDefault(m, f);
}

TEST(DefaultMapping, CrossAndDiamondColourWithXAndY) {
    const Table& t = sphere();
    for (const char* name : {"cross", "diamond"}) {
        SCOPED_TRACE(name);
        const Mapping m = vol::defaultMapping(glyph(name), t);
        expectDimension(m, Feature::X, t, "X");
        expectDimension(m, Feature::Y, t, "Y");
        expectDimension(m, Feature::Z, t, "Z");
        expectDimension(m, Feature::Shape, t, "W");
        expectDimension(m, Feature::Colour1, t, "X");
        expectDimension(m, Feature::Colour2, t, "Y");
        expectDefault(m, Feature::SandHeight);  // not a feature of these glyphs
    }
}

TEST(DefaultMapping, OtherTablesUseTheFirstFourNumericColumns) {
    const Table t = vol::parseCsv("name,a,b,c,d,e\nx,1,2,3,4,5\ny,2,3,4,5,6\n", "t.csv");
    const Mapping m = vol::defaultMapping(glyph("diamond"), t);
    expectDimension(m, Feature::X, t, "a");
    expectDimension(m, Feature::Y, t, "b");
    expectDimension(m, Feature::Z, t, "c");
    expectDimension(m, Feature::Shape, t, "d");
    expectDefault(m, Feature::Colour1);
}

// Defaults that read on a table never seen: an identifier (a run of whole numbers, names all distinct)
// drives nothing, a date is no shape, and a nominal column of a few categories colours the glyphs.
TEST(DefaultMapping, LeavesIdentifiersOutKeepsDatesOffShapeAndColoursByGroup) {
    std::string csv = "id,name,Species,Sold,Length,Width,Mass,Depth\n";
    const char* species[] = {"Adelie", "Chinstrap", "Gentoo"};
    for (int r = 0; r < 30; ++r)
        csv += std::to_string(30 - r) + ",bird" + std::to_string(r) + "," + species[r % 3] + ",20" + std::to_string(10 + r % 10) + "-06-01," +
               std::to_string(40 + r) + ".5," + std::to_string(15 + r % 7) + ".25," + std::to_string(3000 + 37 * r) + "," + std::to_string(r % 5) + ".5\n";
    const Table t = vol::parseCsv(csv, "birds.csv");
    EXPECT_TRUE(vol::looksLikeIdentifier(t.column(*t.find("id"))));
    EXPECT_TRUE(vol::looksLikeIdentifier(t.column(*t.find("name"))));
    EXPECT_FALSE(vol::looksLikeIdentifier(t.column(*t.find("Species"))));
    EXPECT_FALSE(vol::looksLikeIdentifier(t.column(*t.find("Mass")))) << "distinct, but not a run of whole numbers";
    const Mapping d = vol::defaultMapping(glyph("diamond"), t);
    expectDimension(d, Feature::X, t, "Sold");  // positions may be dates
    expectDimension(d, Feature::Y, t, "Length");
    expectDimension(d, Feature::Z, t, "Width");
    expectDimension(d, Feature::Shape, t, "Mass");
    expectDimension(d, Feature::Colour1, t, "Species");
    const Mapping h = vol::defaultMapping(glyph("hourglass"), t);
    expectDimension(h, Feature::SandColour1, t, "Species");
    expectDimension(h, Feature::HeadColour1, t, "Species");
    // a date is never the shape: with the dates fourth, shape takes the next column
    const Table dated = vol::parseCsv("a,b,c,When,e\n1,2,3,2001-01-01,5\n2,3,4,2002-01-01,6\n", "d.csv");
    expectDimension(vol::defaultMapping(glyph("diamond"), dated), Feature::Shape, dated, "e");
    // more categories than a palette tells apart: no colour by group
    std::string many = "x,y,z,Kind\n";
    for (int r = 0; r < 40; ++r) many += std::to_string(r % 7) + ".5,1.5,2.5,k" + std::to_string(r % 13) + "\n";
    expectDefault(vol::defaultMapping(glyph("diamond"), vol::parseCsv(many, "m.csv")), Feature::Colour1);
}

namespace {
// A CSV table of 20 rows whose columns miss the given numbers of values (the first rows of each).
Table withMissing(const std::vector<std::pair<std::string, int>>& columns) {
    std::string csv = "name";
    for (const auto& [n, missing] : columns) csv += "," + n;
    csv += "\n";
    for (int r = 0; r < 20; ++r) {
        csv += "r" + std::to_string(r);
        for (const auto& [n, missing] : columns) csv += "," + (r < missing ? std::string("NA") : std::to_string(r) + ".5");
        csv += "\n";
    }
    return vol::parseCsv(csv, "missing.csv");
}
}  // namespace

TEST(DefaultMapping, PrefersColumnsWithFewMissingValues) {
    // a misses 17 of 20 (85%); b one (5%, few): b keeps its place among the complete columns
    const Table t = withMissing({{"a", 17}, {"b", 1}, {"c", 0}, {"d", 0}, {"e", 0}});
    const Mapping m = vol::defaultMapping(glyph("diamond"), t);
    expectDimension(m, Feature::X, t, "b");
    expectDimension(m, Feature::Y, t, "c");
    expectDimension(m, Feature::Z, t, "d");
    expectDimension(m, Feature::Shape, t, "e");
}

TEST(DefaultMapping, ColumnsMissingManyComeLastByHowManyTheyMiss) {
    const Table t = withMissing({{"a", 10}, {"b", 4}, {"c", 0}, {"d", 16}, {"e", 20}});
    const Mapping m = vol::defaultMapping(glyph("diamond"), t);
    expectDimension(m, Feature::X, t, "c");
    expectDimension(m, Feature::Y, t, "b");  // 4 missing
    expectDimension(m, Feature::Z, t, "a");  // 10
    expectDimension(m, Feature::Shape, t, "d");  // 16; e has no value at all and is never chosen
    const Mapping only = vol::defaultMapping(glyph("diamond"), withMissing({{"a", 0}, {"e", 20}}));
    expectDefault(only, Feature::Y);
}

TEST(ApplyAssignments, DimensionConstantAndNone) {
    const Table& t = sphere();
    const Mapping base = vol::defaultMapping(glyph("hourglass"), t);
    const Mapping m = apply(base, {"size=Trend", "transparency=0.25", "x=none", "pose=0", "specular=1"});
    expectDimension(m, Feature::Size, t, "Trend");
    EXPECT_EQ(m.binding(Feature::Transparency).kind, Binding::Kind::Constant);
    EXPECT_FLOAT_EQ(m.binding(Feature::Transparency).constant, 0.25f);
    expectDefault(m, Feature::X);
    EXPECT_FLOAT_EQ(m.binding(Feature::Pose).constant, 0.0f);
    EXPECT_FLOAT_EQ(m.binding(Feature::Specular).constant, 1.0f);
    // untouched features keep the base
    expectDimension(m, Feature::Y, t, "Y");
    expectDimension(m, Feature::SandHeight, t, "Z");
}

TEST(ApplyAssignments, ADimensionMayDriveSeveralFeatures) {
    const Table& t = sphere();
    const Mapping m = apply(Mapping(glyph("hourglass")), {"x=Trend", "y=Trend", "head_colour2=Trend"});
    expectDimension(m, Feature::X, t, "Trend");
    expectDimension(m, Feature::Y, t, "Trend");
    expectDimension(m, Feature::HeadColour2, t, "Trend");
}

TEST(ApplyAssignments, Aliases) {
    const Table& t = sphere();
    const Mapping h = apply(Mapping(glyph("hourglass")),
                            {"sand-color1=X", "Sand_Colour2=Y", "HEAD-COLOR1=Z", "sand=Trend"});
    expectDimension(h, Feature::SandColour1, t, "X");
    expectDimension(h, Feature::SandColour2, t, "Y");
    expectDimension(h, Feature::SandHeight, t, "Trend");
    const Mapping c = apply(Mapping(glyph("cross")), {"color1=Radius", "Colour2=W"});
    expectDimension(c, Feature::Colour1, t, "Radius");
    expectDimension(c, Feature::Colour2, t, "W");
}

TEST(ApplyAssignments, FeatureParsing) {
    EXPECT_EQ(vol::parseFeature("sand_height"), Feature::SandHeight);
    EXPECT_EQ(vol::parseFeature("sand-height"), Feature::SandHeight);
    EXPECT_EQ(vol::parseFeature("foot-color2"), Feature::FootColour2);
    EXPECT_EQ(vol::parseFeature("Transparency"), Feature::Transparency);
    EXPECT_EQ(vol::parseFeature("colour"), std::nullopt);
    EXPECT_EQ(vol::parseFeature(""), std::nullopt);
    for (std::size_t i = 0; i < vol::kFeatureCount; ++i) {
        const Feature f = static_cast<Feature>(i);
        EXPECT_EQ(vol::parseFeature(vol::featureName(f)), f) << vol::featureName(f);
    }
}

TEST(ApplyAssignments, UnknownFeatureListsValidFeatures) {
    const std::string m = errorOf(Mapping(glyph("hourglass")), {"bogus=X"});
    EXPECT_THAT(m, HasSubstr("unknown feature \"bogus\""));
    // DESIGN 2: the hourglass has every feature except colour1/colour2
    for (const char* f : {"x", "y", "z", "size", "pose", "heading", "spin", "shape", "sand_height", "sand_colour1", "sand_colour2",
                          "head_colour1", "head_colour2", "foot_colour1", "foot_colour2", "transparency", "texture", "texture_orientation",
                          "specular", "sound"})
        EXPECT_THAT(m, HasSubstr(f));
    EXPECT_THAT(m, Not(HasSubstr(" colour1")));
}

TEST(ApplyAssignments, FeatureTheGlyphLacks) {
    const std::string m = errorOf(Mapping(glyph("cross")), {"sand_height=Z"});
    EXPECT_THAT(m, HasSubstr("\"sand_height\""));
    EXPECT_THAT(m, HasSubstr("cross"));
    const std::string list = m.substr(m.find("valid features"));
    EXPECT_THAT(list, HasSubstr("colour1"));
    EXPECT_THAT(list, Not(HasSubstr("sand")));
    EXPECT_FALSE(errorOf(Mapping(glyph("diamond")), {"head_colour1=X"}).empty());
}

TEST(ApplyAssignments, UnknownDimensionListsDimensions) {
    const std::string m = errorOf(Mapping(glyph("hourglass")), {"x=Nope"});
    EXPECT_THAT(m, HasSubstr("unknown dimension \"Nope\""));
    EXPECT_THAT(m, HasSubstr("X, Y, Z, W, Trend, Radius, Kind"));
}

TEST(ApplyAssignments, DimensionNamesAreExact) {
    EXPECT_FALSE(errorOf(Mapping(glyph("hourglass")), {"x=x"}).empty());
}

TEST(ApplyAssignments, MappedTwice) {
    EXPECT_THAT(errorOf(Mapping(glyph("hourglass")), {"x=X", "x=Y"}), HasSubstr("mapped twice"));
    // the same feature through an alias is still twice
    EXPECT_THAT(errorOf(Mapping(glyph("hourglass")), {"sand_colour1=X", "sand-color1=Y"}), HasSubstr("mapped twice"));
    EXPECT_THAT(errorOf(Mapping(glyph("hourglass")), {"shape=0.5", "shape=none"}), HasSubstr("mapped twice"));
}

TEST(ApplyAssignments, ConstantOutsideUnitInterval) {
    for (const char* a : {"shape=1.5", "shape=-0.1", "shape=2", "shape=nan", "shape=inf"})
        EXPECT_THAT(errorOf(Mapping(glyph("hourglass")), {a}), HasSubstr("[0,1]")) << a;
    const Mapping m = apply(Mapping(glyph("hourglass")), {"shape=1", "sand_height=0"});
    EXPECT_FLOAT_EQ(m.binding(Feature::Shape).constant, 1.0f);
    EXPECT_FLOAT_EQ(m.binding(Feature::SandHeight).constant, 0.0f);
}

TEST(ApplyAssignments, MalformedAssignment) {
    for (const char* a : {"x", "=X", "x=", ""})
        EXPECT_THAT(errorOf(Mapping(glyph("hourglass")), {a}), HasSubstr("expected FEATURE=")) << a;
}

TEST(ApplyAssignments, ErrorNamesTheAssignment) {
    EXPECT_THAT(errorOf(Mapping(glyph("hourglass")), {"x=X", "y=Bad"}), HasSubstr("--map y=Bad"));
}

TEST(Mapping, WithTypeKeepsWhatTheNewTypeAccepts) {
    const Table& t = sphere();
    const Mapping h = vol::defaultMapping(glyph("hourglass"), t);
    const Mapping c = h.withType(glyph("cross"));
    EXPECT_EQ(&c.type(), &glyph("cross"));
    expectDimension(c, Feature::X, t, "X");
    expectDimension(c, Feature::Shape, t, "W");
    expectDefault(c, Feature::SandHeight);
    expectDefault(c, Feature::SandColour1);
}

TEST(Mapping, DescribeGroupsByDimension) {
    const Table& t = sphere();
    const Mapping m = apply(Mapping(glyph("hourglass")), {"x=X", "sand_colour1=X", "y=Y", "pose=0.5"});
    const std::vector<std::string> lines = vol::describeMapping(m, t);
    EXPECT_THAT(lines, ::testing::Contains("X -> x, sand_colour1"));
    EXPECT_THAT(lines, ::testing::Contains("Y -> y"));
    EXPECT_THAT(lines, ::testing::Contains("pose = 0.5"));
}
