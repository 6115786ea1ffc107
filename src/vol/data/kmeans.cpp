#include "vol/data/kmeans.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include "vol/base/assert.h"

namespace vol {

namespace {

// Points per block: partial results are per block and combined in block order (deterministic).
constexpr std::size_t kBlock = 8192;

double squaredDistance(const float* p, const double* c, int dims) {
    double s = 0;
    for (int d = 0; d < dims; ++d) {
        const double e = static_cast<double>(p[d]) - c[d];
        s += e * e;
    }
    return s;
}

struct Nearest {
    std::uint32_t cluster;
    double distance;
};

// The nearest centre, distances in float (the points are floats; the centres are rounded to float
// for the search, then the distance to the one found is taken in double). D > 0: dims known at
// compile time (the common 1 to 4), so that the loop over dimensions unrolls.
template <int D>
Nearest nearestOf(const float* p, const float* centres, const double* exact, int k, int dims) {
    const int nd = D > 0 ? D : dims;
    std::uint32_t best = 0;
    float bestDistance = std::numeric_limits<float>::infinity();
    for (int c = 0; c < k; ++c) {
        const float* q = centres + static_cast<std::size_t>(c) * nd;
        float s = 0;
        for (int d = 0; d < nd; ++d) s += (p[d] - q[d]) * (p[d] - q[d]);
        if (s < bestDistance) bestDistance = s, best = static_cast<std::uint32_t>(c);
    }
    return {best, squaredDistance(p, exact + static_cast<std::size_t>(best) * nd, nd)};
}

Nearest nearest(const float* p, const std::vector<float>& centres, const std::vector<double>& exact, int k, int dims) {
    switch (dims) {
        case 1: return nearestOf<1>(p, centres.data(), exact.data(), k, dims);
        case 2: return nearestOf<2>(p, centres.data(), exact.data(), k, dims);
        case 3: return nearestOf<3>(p, centres.data(), exact.data(), k, dims);
        case 4: return nearestOf<4>(p, centres.data(), exact.data(), k, dims);
        default: return nearestOf<0>(p, centres.data(), exact.data(), k, dims);
    }
}

// Index of the point where the running sum of `weight` passes `target`, using per-block sums.
std::size_t sampleByWeight(const std::vector<double>& weight, const std::vector<double>& blockSums, double target) {
    std::size_t b = 0;
    for (; b + 1 < blockSums.size() && target >= blockSums[b]; ++b) target -= blockSums[b];
    const std::size_t end = std::min(weight.size(), (b + 1) * kBlock);
    std::size_t i = b * kBlock;
    for (; i + 1 < end && target >= weight[i]; ++i) target -= weight[i];
    return i;
}

}  // namespace

KMeansResult kmeans(std::span<const float> points, int dims, const KMeansOptions& o) {
    VOL_ASSERT(dims >= 1, "kmeans(): dims < 1");
    const std::size_t n = points.size() / static_cast<std::size_t>(dims);
    const int k = o.k;
    VOL_ASSERT(k >= 1 && static_cast<std::size_t>(k) <= n, "kmeans(): k outside [1, n]");
    const std::size_t blocks = (n + kBlock - 1) / kBlock;
    auto point = [&](std::size_t i) { return points.data() + i * static_cast<std::size_t>(dims); };
    auto forBlocks = [&](auto&& body) {
        tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) { body(b, b * kBlock, std::min(n, (b + 1) * kBlock)); });
    };

    // k-means++ seeding.
    std::mt19937_64 rng(o.seed);
    std::vector<double> centroids(static_cast<std::size_t>(k) * dims);
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<double> blockSums(blocks);
    auto setCentre = [&](int c, std::size_t i) {
        for (int d = 0; d < dims; ++d) centroids[static_cast<std::size_t>(c) * dims + d] = point(i)[d];
    };
    setCentre(0, std::uniform_int_distribution<std::size_t>(0, n - 1)(rng));
    for (int c = 1; c <= k; ++c) {
        const double* centre = centroids.data() + static_cast<std::size_t>(c - 1) * dims;
        forBlocks([&](std::size_t b, std::size_t lo, std::size_t hi) {
            double s = 0;
            for (std::size_t i = lo; i < hi; ++i) {
                dist[i] = std::min(dist[i], squaredDistance(point(i), centre, dims));
                s += dist[i];
            }
            blockSums[b] = s;
        });
        if (c == k) break;
        const double total = std::accumulate(blockSums.begin(), blockSums.end(), 0.0);
        std::size_t pick;
        if (total > 0) pick = sampleByWeight(dist, blockSums, std::uniform_real_distribution<double>(0.0, total)(rng));
        else pick = std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);  // every point sits on a centre
        setCentre(c, pick);
    }

    // Lloyd iterations.
    KMeansResult r;
    r.dims = dims;
    r.assignment.assign(n, UINT32_MAX);
    const std::size_t cells = static_cast<std::size_t>(k) * dims;
    std::vector<double> sums(blocks * cells);
    std::vector<std::size_t> counts(blocks * static_cast<std::size_t>(k)), changed(blocks);
    std::vector<float> centres(cells);
    const auto settled = static_cast<std::size_t>(o.tolerance * static_cast<double>(n));
    // The points' variance (summed over dimensions): the centres have settled when they move by less
    // than a tolerance of it (as scikit-learn's tol).
    double variance = 0;
    {
        std::vector<double> mean(static_cast<std::size_t>(dims), 0.0);
        for (std::size_t i = 0; i < n; ++i)
            for (int d = 0; d < dims; ++d) mean[d] += point(i)[d];
        for (double& m : mean) m /= static_cast<double>(n);
        for (std::size_t i = 0; i < n; ++i) variance += squaredDistance(point(i), mean.data(), dims);
        variance /= static_cast<double>(n);
    }
    std::vector<double> previous;
    for (int it = 0; it < std::max(1, o.maxIterations); ++it) {
        std::copy(centroids.begin(), centroids.end(), centres.begin());
        forBlocks([&](std::size_t b, std::size_t lo, std::size_t hi) {
            double* s = sums.data() + b * cells;
            std::size_t* cnt = counts.data() + b * static_cast<std::size_t>(k);
            std::fill(s, s + cells, 0.0);
            std::fill(cnt, cnt + k, std::size_t{0});
            std::size_t moved = 0;
            for (std::size_t i = lo; i < hi; ++i) {
                const Nearest m = nearest(point(i), centres, centroids, k, dims);
                moved += r.assignment[i] != m.cluster;
                r.assignment[i] = m.cluster;
                dist[i] = m.distance;
                ++cnt[m.cluster];
                for (int d = 0; d < dims; ++d) s[static_cast<std::size_t>(m.cluster) * dims + d] += point(i)[d];
            }
            changed[b] = moved;
        });
        r.iterations = it + 1;
        const std::size_t moved = std::accumulate(changed.begin(), changed.end(), std::size_t{0});
        std::vector<double> total(cells, 0.0);
        std::vector<std::size_t> members(static_cast<std::size_t>(k), 0);
        for (std::size_t b = 0; b < blocks; ++b) {
            for (std::size_t j = 0; j < cells; ++j) total[j] += sums[b * cells + j];
            for (int c = 0; c < k; ++c) members[c] += counts[b * k + c];
        }
        bool emptied = false;
        previous = centroids;
        for (int c = 0; c < k; ++c) {
            if (members[c] > 0) {
                for (int d = 0; d < dims; ++d) centroids[static_cast<std::size_t>(c) * dims + d] = total[static_cast<std::size_t>(c) * dims + d] / members[c];
                continue;
            }
            // An empty cluster takes the point farthest from its centre (it then holds at least that one).
            const std::size_t far = static_cast<std::size_t>(std::max_element(dist.begin(), dist.end()) - dist.begin());
            setCentre(c, far);
            dist[far] = 0;
            emptied = true;
        }
        r.counts = std::move(members);
        double shift = 0;
        for (std::size_t j = 0; j < cells; ++j) shift += (centroids[j] - previous[j]) * (centroids[j] - previous[j]);
        if (!emptied && (moved <= settled || shift <= o.tolerance * variance)) break;
    }
    // A last assignment pass when the loop ran out with a centre just moved or re-seeded.
    std::vector<double> inertia(blocks);
    std::fill(r.counts.begin(), r.counts.end(), std::size_t{0});
    std::copy(centroids.begin(), centroids.end(), centres.begin());
    forBlocks([&](std::size_t b, std::size_t lo, std::size_t hi) {
        double s = 0;
        for (std::size_t i = lo; i < hi; ++i) {
            const Nearest m = nearest(point(i), centres, centroids, k, dims);
            r.assignment[i] = m.cluster;
            s += m.distance;
        }
        inertia[b] = s;
    });
    r.inertia = std::accumulate(inertia.begin(), inertia.end(), 0.0);
    for (std::uint32_t a : r.assignment) ++r.counts[a];

    // Number the clusters by decreasing size, then by centroid; a cluster the last pass emptied
    // (only possible with coincident centres) keeps its number at the end with count 0.
    std::vector<int> order(static_cast<std::size_t>(k));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        if (r.counts[a] != r.counts[b]) return r.counts[a] > r.counts[b];
        return std::lexicographical_compare(centroids.begin() + static_cast<std::ptrdiff_t>(a) * dims,
                                            centroids.begin() + static_cast<std::ptrdiff_t>(a + 1) * dims,
                                            centroids.begin() + static_cast<std::ptrdiff_t>(b) * dims,
                                            centroids.begin() + static_cast<std::ptrdiff_t>(b + 1) * dims);
    });
    std::vector<std::uint32_t> renumber(static_cast<std::size_t>(k));
    std::vector<double> sorted(cells);
    std::vector<std::size_t> sortedCounts(static_cast<std::size_t>(k));
    for (int c = 0; c < k; ++c) {
        renumber[order[c]] = static_cast<std::uint32_t>(c);
        std::copy_n(centroids.begin() + static_cast<std::ptrdiff_t>(order[c]) * dims, dims, sorted.begin() + static_cast<std::ptrdiff_t>(c) * dims);
        sortedCounts[c] = r.counts[order[c]];
    }
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) { r.assignment[i] = renumber[r.assignment[i]]; });
    r.centroids = std::move(sorted);
    r.counts = std::move(sortedCounts);
    return r;
}

}  // namespace vol
