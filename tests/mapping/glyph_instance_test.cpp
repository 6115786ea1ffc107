// Records + mapping -> glyph instances: mapped values, constants, defaults for missing values.
#include <gtest/gtest.h>

#include <cmath>

#include "vol/data/csv_reader.h"
#include "vol/data/normalize.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/mapping/instances.h"
#include "vol/mapping/mapping.h"

using vol::Binding;
using vol::Feature;
using vol::Mapping;

namespace {

const vol::GlyphType& glyph(std::string_view name) { return *vol::findGlyphType(name); }

// a: 0, missing, 10, 5 -> 0, NaN, 1, 0.5; b: 1, 2, 3, 5 -> 0, 0.25, 0.5, 1
const vol::Table& table() {
    static const vol::Table t = vol::parseCsv("a,b\n0,1\nNA,2\n10,3\n5,5\n", "t.csv");
    return t;
}

Binding dim(std::size_t c) { return {.kind = Binding::Kind::Dimension, .column = c, .constant = 0}; }
Binding constant(float v) { return {.kind = Binding::Kind::Constant, .column = 0, .constant = v}; }

}  // namespace

TEST(GlyphInstances, MappedValuesAreNormalized) {
    const vol::NormalizedTable norm(table());
    Mapping m(glyph("hourglass"));
    m.bind(Feature::X, dim(0));
    m.bind(Feature::SandHeight, dim(1));
    const auto glyphs = vol::makeInstances(m, norm);
    ASSERT_EQ(glyphs.size(), 4u);
    EXPECT_FLOAT_EQ(glyphs[0][Feature::X], 0.0f);
    EXPECT_FLOAT_EQ(glyphs[2][Feature::X], 1.0f);
    EXPECT_FLOAT_EQ(glyphs[3][Feature::X], 0.5f);
    EXPECT_FLOAT_EQ(glyphs[1][Feature::SandHeight], 0.25f);
    EXPECT_FLOAT_EQ(glyphs[3][Feature::SandHeight], 1.0f);
    for (std::size_t r = 0; r < 4; ++r) EXPECT_EQ(glyphs[r].record, r);
}

TEST(GlyphInstances, MissingValueTakesTheFeatureDefault) {
    const vol::NormalizedTable norm(table());
    for (const vol::GlyphType* type : vol::glyphTypes()) {
        SCOPED_TRACE(std::string(type->name()));
        Mapping m(*type);
        m.bind(Feature::X, dim(0));
        m.bind(Feature::Shape, dim(0));
        const vol::GlyphInstance g = vol::makeInstance(m, norm, 1);  // a is missing in record 1
        EXPECT_FLOAT_EQ(g[Feature::X], type->defaultValue(Feature::X));
        EXPECT_FLOAT_EQ(g[Feature::Shape], type->defaultValue(Feature::Shape));
        EXPECT_FALSE(std::isnan(g[Feature::X]));
    }
}

TEST(GlyphInstances, ConstantsApplyToEveryRecord) {
    const vol::NormalizedTable norm(table());
    Mapping m(glyph("cross"));
    m.bind(Feature::Transparency, constant(0.25f));
    m.bind(Feature::Shape, constant(1.0f));
    for (const vol::GlyphInstance& g : vol::makeInstances(m, norm)) {
        EXPECT_FLOAT_EQ(g[Feature::Transparency], 0.25f);
        EXPECT_FLOAT_EQ(g[Feature::Shape], 1.0f);
    }
}

TEST(GlyphInstances, UnmappedFeaturesTakeTheirDefaults) {
    const vol::NormalizedTable norm(table());
    for (const vol::GlyphType* type : vol::glyphTypes()) {
        SCOPED_TRACE(std::string(type->name()));
        const vol::GlyphInstance g = vol::makeInstance(Mapping(*type), norm, 0);
        for (const vol::FeatureSpec& s : type->features()) {
            EXPECT_FLOAT_EQ(g[s.feature], s.defaultValue) << vol::featureName(s.feature);
            EXPECT_GE(s.defaultValue, 0.0f);
            EXPECT_LE(s.defaultValue, 1.0f);
        }
    }
}

TEST(GlyphInstances, Limit) {
    const vol::NormalizedTable norm(table());
    const Mapping m(glyph("diamond"));
    EXPECT_EQ(vol::makeInstances(m, norm, 2).size(), 2u);
    EXPECT_EQ(vol::makeInstances(m, norm, 100).size(), 4u);
    EXPECT_EQ(vol::makeInstances(m, norm, 0).size(), 4u);
}

TEST(GlyphInstances, ShapeOfIgnoresParametersTheTypeLacks) {
    vol::FeatureValues v{};
    v[vol::index(Feature::Shape)] = 0.3f;
    v[vol::index(Feature::SandHeight)] = 0.9f;
    EXPECT_EQ(glyph("hourglass").shapeOf(v), (vol::ShapeParams{.shape = 0.3f, .sand = 0.9f}));
    EXPECT_EQ(glyph("cross").shapeOf(v), (vol::ShapeParams{.shape = 0.3f, .sand = 0.0f}));
    EXPECT_EQ(glyph("diamond").shapeOf(v), (vol::ShapeParams{.shape = 0.3f, .sand = 0.0f}));
}

// Made again into the same Instances (the viewer reuses their memory): as made afresh, report and all,
// nothing left of the earlier, larger table.
TEST(GlyphInstances, MadeAgainInPlaceAsAfresh) {
    const vol::Table big = vol::parseCsv("a,b\n0,1\nNA,2\n10,3\n5,5\n7,NA\n1,1\n", "big.csv");
    const vol::NormalizedTable bigNorm(big), norm(table());
    Mapping m(glyph("hourglass"));
    m.bind(Feature::X, dim(0));
    m.bind(Feature::SandHeight, dim(1));
    m.bind(Feature::Size, constant(0.25f));
    vol::Instances reused = vol::makeInstances(m, big, bigNorm, {.missing = vol::MissingMode::Default});
    ASSERT_EQ(reused.glyphs.size(), 6u);
    ASSERT_EQ(reused.report.marked.size(), 2u);
    for (const vol::MissingMode mode : {vol::MissingMode::Skip, vol::MissingMode::Default, vol::MissingMode::Shelf}) {
        SCOPED_TRACE(std::string(vol::missingModeName(mode)));
        const std::vector<std::uint8_t> keep = {1, 1, 0, 1};
        const vol::Instances fresh = vol::makeInstances(m, table(), norm, {.missing = mode, .keep = keep});
        vol::makeInstances(reused, m, table(), norm, {.missing = mode, .keep = keep});
        ASSERT_EQ(reused.glyphs.size(), fresh.glyphs.size());
        for (std::size_t g = 0; g < fresh.glyphs.size(); ++g) {
            EXPECT_EQ(reused.glyphs[g].record, fresh.glyphs[g].record);
            for (std::size_t f = 0; f < vol::kFeatureCount; ++f) EXPECT_EQ(reused.glyphs[g].values[f], fresh.glyphs[g].values[f]) << g << " " << f;
        }
        EXPECT_EQ(reused.report.total, fresh.report.total);
        EXPECT_EQ(reused.report.filtered, fresh.report.filtered);
        EXPECT_EQ(reused.report.skipped, fresh.report.skipped);
        EXPECT_EQ(reused.report.shelved, fresh.report.shelved);
        EXPECT_EQ(reused.report.missing, fresh.report.missing);
        EXPECT_EQ(reused.report.marked, fresh.report.marked);
        EXPECT_EQ(fresh.report.filtered, 1u);
    }
}
