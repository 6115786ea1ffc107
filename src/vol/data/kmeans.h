#pragma once
// k-means clustering (Lloyd's algorithm) seeded by k-means++ (Arthur & Vassilvitskii 2007): the
// first centre is a point drawn uniformly, each next one a point drawn with probability proportional
// to its squared distance from the nearest centre chosen so far. Multi-threaded (oneTBB) over fixed
// blocks of points whose partial sums are added in block order, so a result depends only on the
// points, k and the seed, never on the number of threads.
#include <cstdint>
#include <span>
#include <vector>

namespace vol {

struct KMeansOptions {
    int k = 8;
    std::uint64_t seed = 1;
    int maxIterations = 100;   // Lloyd iterations at most
    double tolerance = 1e-4;   // stops once at most this fraction of the points changed cluster in an iteration, or
                               // the centres moved (squared, summed) by at most this fraction of the points' variance
};

struct KMeansResult {
    int dims = 0;
    std::vector<std::uint32_t> assignment;  // per point, its cluster in [0, k)
    std::vector<double> centroids;          // k x dims, row-major
    std::vector<std::size_t> counts;        // per cluster, its points
    int iterations = 0;                     // Lloyd iterations run
    double inertia = 0;                     // sum of squared distances to the assigned centroids
};

/// Clusters `points` (n x dims, row-major, finite) into k groups, numbered by decreasing size (ties by
/// centroid, lexicographically); a group is empty only when the points hold fewer than k distinct
/// values. Each point is assigned to its nearest centroid; a centroid is its points' mean when the
/// iterations ended with none moving (else off by the few that moved last). @pre dims >= 1, 1 <= k <= n.
KMeansResult kmeans(std::span<const float> points, int dims, const KMeansOptions& options);

}  // namespace vol
