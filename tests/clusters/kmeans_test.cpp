// k-means++ and Lloyd's iterations (data/kmeans.h): separated clusters are recovered, results do not
// depend on the number of threads, clusters are numbered by size.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <random>
#include <set>

#include "vol/data/kmeans.h"

namespace {

struct Blobs {
    std::vector<float> points;       // n x 3
    std::vector<int> truth;          // per point, its blob
};

// k blobs of `each` points, standard deviation sd, centres at least 0.3 apart in the unit cube.
Blobs makeBlobs(int k, int each, float sd, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> u(0.1f, 0.9f);
    std::normal_distribution<float> noise(0.0f, sd);
    std::vector<std::array<float, 3>> centres;
    while (static_cast<int>(centres.size()) < k) {
        const std::array<float, 3> c{u(rng), u(rng), u(rng)};
        bool apart = true;
        for (const auto& o : centres) {
            const float dx = c[0] - o[0], dy = c[1] - o[1], dz = c[2] - o[2];
            apart = apart && dx * dx + dy * dy + dz * dz >= 0.09f;
        }
        if (apart) centres.push_back(c);
    }
    Blobs b;
    for (int i = 0; i < each; ++i)
        for (int c = 0; c < k; ++c) {
            for (int d = 0; d < 3; ++d) b.points.push_back(centres[c][d] + noise(rng));
            b.truth.push_back(c);
        }
    return b;
}

// Whether the assignment splits the points exactly as the truth does (up to the clusters' numbers).
bool samePartition(const std::vector<std::uint32_t>& found, const std::vector<int>& truth, int k) {
    std::vector<int> toFound(k, -1);
    std::set<std::uint32_t> used;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        int& f = toFound[truth[i]];
        if (f < 0) {
            if (!used.insert(found[i]).second) return false;
            f = static_cast<int>(found[i]);
        }
        if (f != static_cast<int>(found[i])) return false;
    }
    return true;
}

TEST(KMeans, RecoversSeparatedClusters) {
    for (int k : {2, 5, 9}) {
        const Blobs b = makeBlobs(k, 400, 0.02f, 7 + k);
        const vol::KMeansResult r = vol::kmeans(b.points, 3, {.k = k, .seed = 3});
        EXPECT_TRUE(samePartition(r.assignment, b.truth, k)) << "k = " << k;
        ASSERT_EQ(r.counts.size(), static_cast<std::size_t>(k));
        for (std::size_t c : r.counts) EXPECT_EQ(c, 400u);
        EXPECT_GE(r.iterations, 1);
        // The inertia is that of points about their blob's centre: about n * 3 sd^2.
        EXPECT_NEAR(r.inertia, 400.0 * k * 3 * 0.02 * 0.02, 0.2 * 400.0 * k * 3 * 0.02 * 0.02);
    }
}

TEST(KMeans, CentroidsAreTheMeansOfTheirPoints) {
    const Blobs b = makeBlobs(4, 300, 0.05f, 11);
    // Tolerance 0: iterate to the fixed point, where no point moves.
    const vol::KMeansResult r = vol::kmeans(b.points, 3, {.k = 4, .seed = 5, .tolerance = 0});
    // The default tolerance stops earlier, near the same result.
    const vol::KMeansResult early = vol::kmeans(b.points, 3, {.k = 4, .seed = 5});
    EXPECT_LE(early.iterations, r.iterations);
    EXPECT_LE(early.inertia, r.inertia * 1.001);
    EXPECT_GE(early.inertia, r.inertia * 0.999);
    std::vector<double> sum(12, 0.0);
    std::vector<std::size_t> n(4, 0);
    for (std::size_t i = 0; i < r.assignment.size(); ++i) {
        ++n[r.assignment[i]];
        for (int d = 0; d < 3; ++d) sum[r.assignment[i] * 3 + d] += b.points[i * 3 + d];
    }
    for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(n[c], r.counts[c]);
        for (int d = 0; d < 3; ++d) EXPECT_NEAR(r.centroids[c * 3 + d], sum[c * 3 + d] / n[c], 1e-9);
    }
    // Every point is nearest its own centroid (Lloyd's fixed point).
    for (std::size_t i = 0; i < r.assignment.size(); ++i) {
        auto d2 = [&](std::size_t c) {
            double s = 0;
            for (int d = 0; d < 3; ++d) s += (b.points[i * 3 + d] - r.centroids[c * 3 + d]) * (b.points[i * 3 + d] - r.centroids[c * 3 + d]);
            return s;
        };
        for (std::size_t c = 0; c < 4; ++c) EXPECT_LE(d2(r.assignment[i]), d2(c) + 1e-12) << i;
    }
}

TEST(KMeans, SameResultOnOneThreadAndOnMany) {
    // More points than one block (8192), so the blocks' partial sums are combined.
    const Blobs b = makeBlobs(6, 5000, 0.08f, 21);
    const vol::KMeansResult many = vol::kmeans(b.points, 3, {.k = 6, .seed = 9});
    vol::KMeansResult one;
    {
        tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
        one = vol::kmeans(b.points, 3, {.k = 6, .seed = 9});
    }
    EXPECT_EQ(one.assignment, many.assignment);
    EXPECT_EQ(one.centroids, many.centroids);
    EXPECT_EQ(one.iterations, many.iterations);
    // Another seed is another start (and here another numbering or result, not the same bytes).
    const vol::KMeansResult other = vol::kmeans(b.points, 3, {.k = 6, .seed = 10});
    EXPECT_EQ(other.assignment.size(), many.assignment.size());
}

TEST(KMeans, NumbersClustersByDecreasingSize) {
    Blobs b = makeBlobs(3, 100, 0.01f, 4);
    // Blob 0 gets 200 more points, blob 2 50 more.
    for (int i = 0; i < 250; ++i) {
        const int src = i < 200 ? 0 : 2;
        for (int d = 0; d < 3; ++d) b.points.push_back(b.points[src * 3 + d]);
        b.truth.push_back(src);
    }
    const vol::KMeansResult r = vol::kmeans(b.points, 3, {.k = 3, .seed = 1});
    ASSERT_TRUE(samePartition(r.assignment, b.truth, 3));
    EXPECT_EQ(r.counts, (std::vector<std::size_t>{300, 150, 100}));
    EXPECT_EQ(r.assignment[0], 0u);  // blob 0, the largest
    EXPECT_EQ(r.assignment[2], 1u);  // blob 2
    EXPECT_EQ(r.assignment[1], 2u);  // blob 1, the smallest
}

TEST(KMeans, AsManyClustersAsPointsPutsEachAlone) {
    const std::vector<float> pts = {0, 0, 1, 1, 5, 5, 9, 0};
    const vol::KMeansResult r = vol::kmeans(pts, 2, {.k = 4, .seed = 2});
    EXPECT_EQ(std::set<std::uint32_t>(r.assignment.begin(), r.assignment.end()).size(), 4u);
    EXPECT_DOUBLE_EQ(r.inertia, 0.0);
    // One cluster: the mean of everything.
    const vol::KMeansResult one = vol::kmeans(pts, 2, {.k = 1, .seed = 2});
    EXPECT_DOUBLE_EQ(one.centroids[0], 15.0 / 4);
    EXPECT_DOUBLE_EQ(one.centroids[1], 6.0 / 4);
}

TEST(KMeans, IdenticalPointsEndWithoutLoopingForever) {
    const std::vector<float> pts(3 * 50, 0.25f);
    const vol::KMeansResult r = vol::kmeans(pts, 3, {.k = 3, .seed = 1, .maxIterations = 20});
    EXPECT_LE(r.iterations, 20);
    EXPECT_EQ(r.counts[0], 50u);  // all in one; the others are empty (fewer distinct points than k)
    EXPECT_DOUBLE_EQ(r.inertia, 0.0);
}

}  // namespace
