// The glyph formulas sampled at points (GlyphType::materialAt, regionField), which near glyphs are
// drawn from: the same materials as the voxels at every voxel centre, fields whose sign says the
// material and whose gradients are the shapes' own normals.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "vol/glyphs/cross.h"
#include "vol/glyphs/glyph_formulas.h"
#include "vol/glyphs/glyph_type.h"
#include "vol/glyphs/hourglass.h"
#include "vol/volume/label_volume.h"

namespace vol {
namespace {

const ShapeParams kShapes[] = {{0.0f, 0.0f}, {0.3f, 0.7f}, {0.5f, 0.5f}, {1.0f, 1.0f}};

double centre(int i, int d) { return (2.0 * i + 1.0 - d) / d; }

// Every built-in type offers its formula, and it labels every voxel centre as the voxelizer does.
TEST(GlyphFormula, ItsMaterialsAreTheVoxelsAtEveryVoxelCentre) {
    for (const char* name : {"cross", "diamond", "hourglass"}) {
        const GlyphType* type = findGlyphType(name);
        ASSERT_TRUE(type && type->sampledFromFormula()) << name;
        for (const ShapeParams& p : kShapes)
            for (int d : {17, 32}) {
                const LabelVolume v = type->voxelize(p, d);
                std::size_t differ = 0, occupied = 0;
                for (int k = 0; k < d; ++k)
                    for (int j = 0; j < d; ++j)
                        for (int i = 0; i < d; ++i) {
                            differ += type->materialAt(p, centre(i, d), centre(j, d), centre(k, d)) != v.at(i, j, k);
                            occupied += v.at(i, j, k) != 0;
                        }
                EXPECT_EQ(differ, 0u) << name << " shape " << p.shape << " d " << d;
                EXPECT_GT(occupied, 0u);
            }
    }
}

// Between voxel centres too the field's sign is the material: inside a region where it is <= 0 (and
// the material there is that region's), outside where it is > 0.
TEST(GlyphFormula, EachRegionsFieldIsNegativeExactlyWhereItsMaterialIs) {
    for (const char* name : {"cross", "diamond", "hourglass"}) {
        const GlyphType* type = findGlyphType(name);
        for (const ShapeParams& p : kShapes) {
            std::size_t checked = 0;
            for (int k = 0; k < 41; ++k)
                for (int j = 0; j < 41; ++j)
                    for (int i = 0; i < 41; ++i) {
                        const double a = -1.0 + (i + 0.37) / 20.5, b = -1.0 + (j + 0.61) / 20.5, c = -1.0 + (k + 0.13) / 20.5;
                        const std::uint8_t m = type->materialAt(p, a, b, c);
                        for (int r = 1; r <= type->maxLabel(); ++r) {
                            const bool inside = type->regionField(static_cast<std::uint8_t>(r), p, a, b, c) <= 0.0;
                            ASSERT_EQ(inside, m == r) << name << " material " << r << " at " << a << " " << b << " " << c;
                            ++checked;
                        }
                    }
            EXPECT_GT(checked, 0u);
        }
    }
}

// The shaders' dispatcher (formulaMaterial, formulaRegionField by GlyphType::formula()) reads the same
// formula as each type's own materialAt and regionField.
TEST(GlyphFormula, TheShadersNumbersNameEachTypesOwnFormula) {
    for (const char* name : {"cross", "diamond", "hourglass"}) {
        const GlyphType* type = findGlyphType(name);
        ASSERT_GT(type->formula(), 0) << name;
        for (const ShapeParams& p : kShapes)
            for (int i = 0; i < 9261; ++i) {
                const double a = -1.0 + 2.0 * ((i % 21) + 0.3) / 21.0, b = -1.0 + 2.0 * ((i / 21 % 21) + 0.6) / 21.0, c = -1.0 + 2.0 * ((i / 441) + 0.2) / 21.0;
                const int m = formula::formulaMaterial(type->formula(), a, b, c, p.shape, p.sand);
                ASSERT_EQ(m, type->materialAt(p, a, b, c)) << name;
                if (m > 0)
                    ASSERT_EQ(formula::formulaRegionField(type->formula(), m, a, b, c, p.shape, p.sand),
                              type->regionField(static_cast<std::uint8_t>(m), p, a, b, c)) << name;
            }
    }
    EXPECT_EQ(formula::formulaMaterial(0, 0.0, 0.0, 0.0, 0.5, 0.5), 0);  // no formula: nothing
}

glm::dvec3 gradient(const GlyphType& t, std::uint8_t m, const ShapeParams& p, glm::dvec3 q) {
    const double h = 1e-5;
    auto f = [&](glm::dvec3 x) { return t.regionField(m, p, x.x, x.y, x.z); };
    return glm::normalize(glm::dvec3(f(q + glm::dvec3(h, 0, 0)) - f(q - glm::dvec3(h, 0, 0)), f(q + glm::dvec3(0, h, 0)) - f(q - glm::dvec3(0, h, 0)),
                                     f(q + glm::dvec3(0, 0, h)) - f(q - glm::dvec3(0, 0, h))));
}

// The fields' gradients are the surfaces' outward normals: the cross's cube faces along the axes,
// the diamond's cylinder radial, its cone tilted by its slope, the hourglass's head up.
TEST(GlyphFormula, TheFieldsGradientsAreTheShapesNormals) {
    const GlyphType& cross = *findGlyphType("cross");
    const GlyphType& diamond = *findGlyphType("diamond");
    const GlyphType& hourglass = *findGlyphType("hourglass");
    const ShapeParams cube{0.0f, 0.0f};
    EXPECT_NEAR(glm::dot(gradient(cross, 1, cube, {0.33, 0.1, -0.05}), glm::dvec3(1, 0, 0)), 1.0, 1e-6);
    EXPECT_NEAR(glm::dot(gradient(cross, 1, cube, {0.1, -0.05, -0.33}), glm::dvec3(0, 0, -1)), 1.0, 1e-6);
    // A bulge of the full cross, on the face along +a at (a, b, 0): |a| <= f(|b|), so the normal is
    // (1, 12 b, 0) normalized (d/db of f(b) = 1/3 + (2/3 - 6 b^2) is -12 b).
    const ShapeParams full{1.0f, 0.0f};
    const double b = 0.2, a = 1.0 / 3.0 + (2.0 / 3.0 - 6.0 * b * b) - 1e-7;
    ASSERT_EQ(cross.materialAt(full, a, b, 0.0), 2);
    EXPECT_NEAR(glm::dot(gradient(cross, 2, full, {a, b, 0.0}), glm::normalize(glm::dvec3(1, 12 * b, 0))), 1.0, 1e-5);
    // The diamond at v = 0.5: the cylinder rho = 1 for |b| <= 1/2, the cone v rho = 1 - |b| beyond.
    const ShapeParams half{0.5f, 0.0f};
    EXPECT_NEAR(glm::dot(gradient(diamond, 1, half, {0.6, 0.1, 0.8 - 1e-7}), glm::dvec3(0.6, 0, 0.8)), 1.0, 1e-6);
    const double rho = 0.8, bc = 1.0 - 0.5 * rho - 1e-7;  // on the upper cone
    EXPECT_NEAR(glm::dot(gradient(diamond, 1, half, {rho, bc, 0.0}), glm::normalize(glm::dvec3(0.5, 1, 0))), 1.0, 1e-5);
    // The hourglass's head: its top face at b = 1 faces up.
    const ShapeParams mid{0.5f, 0.5f};
    ASSERT_EQ(hourglass.materialAt(mid, 0.2, 1.0 - 1e-7, 0.1), HourglassGlyph::Head);
    EXPECT_NEAR(glm::dot(gradient(hourglass, HourglassGlyph::Head, mid, {0.2, 1.0 - 1e-7, 0.1}), glm::dvec3(0, 1, 0)), 1.0, 1e-6);
}

}  // namespace
}  // namespace vol
