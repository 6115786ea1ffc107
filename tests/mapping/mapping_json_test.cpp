// Mapping files: {"glyph": ..., "features": {...}}, round trip and errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include "vol/base/error.h"
#include "vol/data/two_sphere.h"
#include "vol/mapping/mapping.h"

using ::testing::HasSubstr;
using ::testing::StartsWith;
using vol::Binding;
using vol::Feature;
using vol::Mapping;
using vol::Table;

namespace {

const Table& sphere() {
    static const Table t = vol::generateTwoSphere({.records = 20, .seed = 2});
    return t;
}

const vol::GlyphType& glyph(std::string_view name) { return *vol::findGlyphType(name); }

std::string errorOf(std::string_view json) {
    try {
        (void)vol::parseMappingJson(json, "m.json", sphere());
    } catch (const vol::InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError for " << json;
    return {};
}

}  // namespace

TEST(MappingJson, RoundTrip) {
    for (const vol::GlyphType* type : vol::glyphTypes()) {
        SCOPED_TRACE(std::string(type->name()));
        Mapping m = vol::defaultMapping(*type, sphere());
        m.bind(Feature::Transparency, {.kind = Binding::Kind::Constant, .column = 0, .constant = 0.7f});
        m.bind(Feature::Size, {.kind = Binding::Kind::Dimension, .column = sphere().find("Trend").value(), .constant = 0});
        m.bind(Feature::Specular, {.kind = Binding::Kind::Constant, .column = 0, .constant = 0.0f});
        m.bind(Feature::Texture, {.kind = Binding::Kind::Constant, .column = 0, .constant = 1.0f / 3.0f});
        m.unbind(Feature::Y);
        const std::string json = vol::mappingToJson(m, sphere());
        const Mapping back = vol::parseMappingJson(json, "m.json", sphere());
        EXPECT_TRUE(back == m) << json;
        EXPECT_EQ(vol::mappingToJson(back, sphere()), json);
    }
}

TEST(MappingJson, EmptyMappingRoundTrip) {
    const Mapping m(glyph("diamond"));
    const Mapping back = vol::parseMappingJson(vol::mappingToJson(m, sphere()), "m.json", sphere());
    EXPECT_TRUE(back == m);
}

TEST(MappingJson, ReadsDimensionsConstantsNullAndAliases) {
    const Mapping m = vol::parseMappingJson(
        R"({"glyph": "hourglass", "features": {"x": "X", "shape": 0.75, "pose": null, "sand-color1": "Kind"}})", "m.json",
        sphere());
    EXPECT_EQ(&m.type(), &glyph("hourglass"));
    EXPECT_EQ(m.binding(Feature::X).kind, Binding::Kind::Dimension);
    EXPECT_EQ(m.binding(Feature::X).column, sphere().find("X").value());
    EXPECT_EQ(m.binding(Feature::Shape).kind, Binding::Kind::Constant);
    EXPECT_FLOAT_EQ(m.binding(Feature::Shape).constant, 0.75f);
    EXPECT_EQ(m.binding(Feature::Pose).kind, Binding::Kind::Default);
    EXPECT_EQ(m.binding(Feature::SandColour1).column, sphere().find("Kind").value());
    // absent features are unmapped
    EXPECT_EQ(m.binding(Feature::Y).kind, Binding::Kind::Default);
}

TEST(MappingJson, GlyphOnly) {
    const Mapping m = vol::parseMappingJson(R"({"glyph": "cross"})", "m.json", sphere());
    EXPECT_TRUE(m == Mapping(glyph("cross")));
}

TEST(MappingJson, NotJson) {
    const std::string m = errorOf("{\"glyph\": \"cross\", ");
    // FILE:LINE: column C, where the parser stopped, as every JSON file the tool reads says it
    EXPECT_THAT(m, StartsWith("m.json:1: column 20: not valid JSON: "));
    EXPECT_THAT(errorOf("glyph = cross"), HasSubstr("not valid JSON"));
}

TEST(MappingJson, NotAnObject) {
    EXPECT_THAT(errorOf("[1, 2]"), HasSubstr("expected a JSON object"));
}

TEST(MappingJson, DuplicateKey) {
    EXPECT_THAT(errorOf(R"({"glyph": "cross", "features": {"x": "X", "x": "Y"}})"), HasSubstr("\"x\" appears twice"));
    EXPECT_THAT(errorOf(R"({"glyph": "cross", "glyph": "diamond"})"), HasSubstr("\"glyph\" appears twice"));
}

TEST(MappingJson, SameFeatureThroughAnAlias) {
    EXPECT_THAT(errorOf(R"({"glyph": "cross", "features": {"colour1": "X", "color1": "Y"}})"), HasSubstr("mapped twice"));
}

TEST(MappingJson, UnknownGlyph) {
    const std::string m = errorOf(R"({"glyph": "teapot", "features": {}})");
    EXPECT_THAT(m, HasSubstr("unknown glyph \"teapot\""));
    EXPECT_THAT(m, HasSubstr("cross, diamond, hourglass"));
    EXPECT_THAT(errorOf(R"({"features": {}})"), HasSubstr("\"glyph\""));
    EXPECT_THAT(errorOf(R"({"glyph": 3})"), HasSubstr("\"glyph\""));
}

TEST(MappingJson, UnknownKey) {
    EXPECT_THAT(errorOf(R"({"glyph": "cross", "colour": "X"})"), HasSubstr("unknown key \"colour\""));
}

TEST(MappingJson, UnknownFeatureDimensionOrBadValue) {
    EXPECT_THAT(errorOf(R"({"glyph": "cross", "features": {"sand_height": "Z"}})"), HasSubstr("unknown feature \"sand_height\""));
    EXPECT_THAT(errorOf(R"({"glyph": "cross", "features": {"x": "Nope"}})"), HasSubstr("unknown dimension \"Nope\""));
    EXPECT_THAT(errorOf(R"({"glyph": "cross", "features": {"x": 1.5}})"), HasSubstr("[0,1]"));
    EXPECT_THAT(errorOf(R"({"glyph": "cross", "features": {"x": true}})"), HasSubstr("expected a dimension name"));
    EXPECT_THAT(errorOf(R"({"glyph": "cross", "features": ["x"]})"), HasSubstr("\"features\" must be an object"));
}

TEST(MappingJson, ReadMappingFile) {
    vol::test::TempDir dir;
    const auto path = dir.write("map.json", R"({"glyph": "diamond", "features": {"z": "Radius"}})");
    const Mapping m = vol::readMappingFile(path.string(), sphere());
    EXPECT_EQ(&m.type(), &glyph("diamond"));
    EXPECT_EQ(m.binding(Feature::Z).column, sphere().find("Radius").value());
    EXPECT_THROW((void)vol::readMappingFile(dir.file("absent.json").string(), sphere()), vol::InputError);
}
