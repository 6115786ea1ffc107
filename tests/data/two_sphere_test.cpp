// The 2sphere generator (DESIGN 9): seeded, two clusters of radius 0.2 at (0.3,0.3,0.3) and (0.7,0.7,0.7).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "data/table_expect.h"
#include "vol/data/two_sphere.h"

using ::testing::ElementsAre;
using vol::Table;

TEST(TwoSphere, Columns) {
    const Table t = vol::generateTwoSphere({.records = 300, .seed = 1});
    EXPECT_EQ(t.rows(), 300u);
    EXPECT_THAT(t.columnNames(), ElementsAre("X", "Y", "Z", "W", "Trend", "Radius", "Kind"));
    EXPECT_EQ(t.column(0).kind, vol::ColumnKind::Quantitative);
    EXPECT_EQ(t.column(3).kind, vol::ColumnKind::Quantitative);  // cluster id 0 / 1: a 0/1 code is not ordinal
    EXPECT_EQ(t.column(6).kind, vol::ColumnKind::Nominal);
    EXPECT_THAT(t.column(6).categories, ElementsAre("alpha", "beta", "gamma"));
    for (const vol::Column& c : t.columns()) EXPECT_EQ(c.missingCount(), 0u) << c.name;
}

TEST(TwoSphere, DeterministicForASeed) {
    const Table a = vol::generateTwoSphere({.records = 1000, .seed = 42});
    const Table b = vol::generateTwoSphere({.records = 1000, .seed = 42});
    vol::test::expectSameTable(a, b);
}

TEST(TwoSphere, DifferentForAnotherSeed) {
    const Table a = vol::generateTwoSphere({.records = 1000, .seed = 42});
    const Table b = vol::generateTwoSphere({.records = 1000, .seed = 43});
    std::size_t same = 0;
    for (std::size_t r = 0; r < a.rows(); ++r) same += a.column(0).values[r] == b.column(0).values[r];
    EXPECT_EQ(same, 0u);
}

TEST(TwoSphere, PointsLieInTheirSphereAndWIsTheCluster) {
    const Table t = vol::generateTwoSphere({.records = 5000, .seed = 7});
    std::size_t inCluster[2] = {0, 0};
    for (std::size_t r = 0; r < t.rows(); ++r) {
        const double w = t.column(3).values[r];
        ASSERT_TRUE(w == 0.0 || w == 1.0) << "row " << r << ": W = " << w;
        const double c = w == 0.0 ? 0.3 : 0.7;
        const double dx = t.column(0).values[r] - c, dy = t.column(1).values[r] - c, dz = t.column(2).values[r] - c;
        const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
        ASSERT_LE(dist, 0.2 + 1e-12) << "row " << r;
        EXPECT_NEAR(t.column(5).values[r], dist, 1e-12) << "Radius of row " << r;
        ++inCluster[static_cast<int>(w)];
    }
    // about half in each (binomial, n = 5000: sd ~ 35)
    EXPECT_GT(inCluster[0], 2200u);
    EXPECT_GT(inCluster[1], 2200u);
}

TEST(TwoSphere, FillsTheBallNotJustTheShell) {
    // uniform in a ball: the fraction within half the radius is (1/2)^3 = 1/8
    const Table t = vol::generateTwoSphere({.records = 8000, .seed = 9});
    std::size_t inner = 0;
    for (double r : t.column(5).values) inner += r < 0.1;
    EXPECT_NEAR(static_cast<double>(inner) / 8000.0, 0.125, 0.02);
}

TEST(TwoSphere, TrendRisesWithXPlusY) {
    const Table t = vol::generateTwoSphere({.records = 2000, .seed = 5});
    // Pearson correlation of Trend with X + Y
    const std::size_t n = t.rows();
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (std::size_t r = 0; r < n; ++r) {
        const double x = t.column(0).values[r] + t.column(1).values[r], y = t.column(4).values[r];
        sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
    }
    const double cov = sxy / n - (sx / n) * (sy / n);
    const double corr = cov / std::sqrt((sxx / n - (sx / n) * (sx / n)) * (syy / n - (sy / n) * (sy / n)));
    EXPECT_GT(corr, 0.9);
}
