#include "vol/slicing/shading_volume.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <unordered_map>

namespace vol {

namespace {

constexpr int kGrid = 32;  // encodeNormal's lookup grid over [-1,1]^3

struct NormalCodec {
    std::array<glm::vec3, 256> table{};
    std::vector<std::uint8_t> grid;  // kGrid^3 nearest codes

    NormalCodec() {
        // Fibonacci sphere: 255 nearly uniform directions.
        const float golden = std::numbers::pi_v<float> * (3.0f - std::sqrt(5.0f));
        for (int n = 0; n < 255; ++n) {
            const float y = 1.0f - 2.0f * (static_cast<float>(n) + 0.5f) / 255.0f;
            const float r = std::sqrt(std::max(0.0f, 1.0f - y * y));
            const float phi = golden * static_cast<float>(n);
            table[n + 1] = glm::vec3(r * std::cos(phi), y, r * std::sin(phi));
        }
        grid.resize(kGrid * kGrid * kGrid);
        for (int z = 0; z < kGrid; ++z)
            for (int y = 0; y < kGrid; ++y)
                for (int x = 0; x < kGrid; ++x) {
                    const glm::vec3 p = (glm::vec3(x, y, z) + 0.5f) * (2.0f / kGrid) - 1.0f;
                    grid[(z * kGrid + y) * kGrid + x] = nearest(p);
                }
    }
    std::uint8_t nearest(const glm::vec3& p) const {
        int best = 1;
        float bestDot = -2.0f;
        const glm::vec3 u = glm::normalize(p);
        for (int n = 1; n < 256; ++n) {
            const float d = glm::dot(u, table[n]);
            if (d > bestDot) bestDot = d, best = n;
        }
        return static_cast<std::uint8_t>(best);
    }
};

const NormalCodec& codec() {
    static const NormalCodec c;
    return c;
}

// The box each part occupies.
struct Box {
    int lo[3] = {1 << 30, 1 << 30, 1 << 30}, hi[3] = {-1, -1, -1};
    bool empty() const { return hi[0] < lo[0]; }
};

// Per label: the box its voxels occupy.
std::array<Box, 256> partBoxes(const LabelVolume& labels, std::uint8_t maxLabel) {
    const int d = labels.dim();
    const std::uint8_t* lab = labels.data().data();
    auto idx = [d](int i, int j, int k) { return static_cast<std::size_t>(i) + static_cast<std::size_t>(d) * (j + static_cast<std::size_t>(d) * k); };
    std::array<Box, 256> boxes;
    {
        std::vector<std::array<Box, 256>> perSlice(static_cast<std::size_t>(d));
        tbb::parallel_for(0, d, [&](int k) {
            auto& b = perSlice[static_cast<std::size_t>(k)];
            for (int j = 0; j < d; ++j)
                for (int i = 0; i < d; ++i) {
                    const std::uint8_t m = lab[idx(i, j, k)];
                    if (m == 0) continue;
                    Box& x = b[m];
                    const int c[3] = {i, j, k};
                    for (int q = 0; q < 3; ++q) x.lo[q] = std::min(x.lo[q], c[q]), x.hi[q] = std::max(x.hi[q], c[q]);
                }
        });
        for (const auto& b : perSlice)
            for (int m = 1; m <= maxLabel; ++m)
                for (int q = 0; q < 3; ++q)
                    boxes[static_cast<std::size_t>(m)].lo[q] = std::min(boxes[static_cast<std::size_t>(m)].lo[q], b[static_cast<std::size_t>(m)].lo[q]),
                    boxes[static_cast<std::size_t>(m)].hi[q] = std::max(boxes[static_cast<std::size_t>(m)].hi[q], b[static_cast<std::size_t>(m)].hi[q]);
    }
    return boxes;
}

// The normal code of every surface voxel of every part (linear layout): the gradient of the part's
// smoothed occupancy, read in the part's box and two voxels around it (the gradient of a part's
// voxels reads the smoothed occupancy one voxel out, which reads the occupancy one voxel further).
// The working volumes of the steps below, made once for the whole construction and alive until its end
// (each step freeing and making its own cost a quarter more time in page faults and zeroing).
struct Scratch {
    explicit Scratch(std::size_t n) : occ(n), a(n), syz(n), sxz(n), sx(n), sxy(n), queued(n, 0) {}
    std::vector<std::uint8_t> occ, a, syz, sxz, sx, sxy;  // occupancy and its smoothings (surfaceNormals)
    std::vector<std::uint8_t> queued;                     // voxels reached (propagateNormals)
};

std::vector<std::uint8_t> surfaceNormals(const LabelVolume& labels, const std::array<Box, 256>& boxes, std::uint8_t maxLabel, Scratch& scratch) {
    const int d = labels.dim();
    const std::size_t n = labels.voxelCount();
    const std::uint8_t* lab = labels.data().data();
    const std::size_t sx = 1, sy = static_cast<std::size_t>(d), sz = static_cast<std::size_t>(d) * d;
    auto idx = [d](int i, int j, int k) { return static_cast<std::size_t>(i) + static_cast<std::size_t>(d) * (j + static_cast<std::size_t>(d) * k); };
    std::vector<std::uint8_t> normals_(n, 0);

    // Smooths src along one axis with [1 2 1] (zero outside the volume) into dst, inside a box: whole
    // row segments at a time, so that the compiler vectorizes the sums. Outside the box dst is left as
    // it was (never read for this part).
    auto smooth = [&](const std::vector<std::uint8_t>& src, std::vector<std::uint8_t>& dst, int axis, const Box& r) {
        const std::size_t stride = axis == 0 ? sx : axis == 1 ? sy : sz;
        tbb::parallel_for(r.lo[2], r.hi[2] + 1, [&](int k) {
            for (int j = r.lo[1]; j <= r.hi[1]; ++j) {
                const std::size_t first = idx(r.lo[0], j, k), count = static_cast<std::size_t>(r.hi[0] - r.lo[0] + 1);
                const std::uint8_t* in = src.data() + first;
                std::uint8_t* out = dst.data() + first;
                const int c = axis == 1 ? j : k;  // the coordinate along the axis (axes 1, 2: one for the whole segment)
                if (axis == 0) {
                    for (std::size_t e = 0; e < count; ++e) {
                        const int i = r.lo[0] + static_cast<int>(e);
                        out[e] = static_cast<std::uint8_t>(2 * in[e] + (i > 0 ? in[e - 1] : 0) + (i < d - 1 ? in[e + 1] : 0));
                    }
                } else if (c > 0 && c < d - 1) {
                    const std::uint8_t *lo = in - stride, *hi = in + stride;
                    for (std::size_t e = 0; e < count; ++e) out[e] = static_cast<std::uint8_t>(lo[e] + 2 * in[e] + hi[e]);
                } else {
                    const std::uint8_t* lo = c > 0 ? in - stride : nullptr;
                    const std::uint8_t* hi = c < d - 1 ? in + stride : nullptr;
                    for (std::size_t e = 0; e < count; ++e)
                        out[e] = static_cast<std::uint8_t>(2 * in[e] + (lo ? lo[e] : 0) + (hi ? hi[e] : 0));
                }
            }
        });
    };
    std::vector<std::uint8_t>&occ = scratch.occ, &a = scratch.a, &syz = scratch.syz, &sxz = scratch.sxz, &sx_ = scratch.sx, &sxy = scratch.sxy;
    for (std::uint8_t m = 1; m <= maxLabel; ++m) {
        const Box& part = boxes[m];
        if (part.empty()) continue;
        Box r;
        for (int q = 0; q < 3; ++q) r.lo[q] = std::max(0, part.lo[q] - 2), r.hi[q] = std::min(d - 1, part.hi[q] + 2);
        tbb::parallel_for(0, d, [&](int k) {
            const std::size_t first = static_cast<std::size_t>(k) * sz;
            for (std::size_t v = first; v < first + sz; ++v) occ[v] = lab[v] == m ? 1 : 0;
        });
        smooth(occ, a, 2, r);     // S_z
        smooth(a, syz, 1, r);     // S_y S_z
        smooth(a, sxz, 0, r);     // S_x S_z
        smooth(occ, sx_, 0, r);   // S_x
        smooth(sx_, sxy, 1, r);   // S_x S_y
        tbb::parallel_for(part.lo[2], part.hi[2] + 1, [&](int k) {
            for (int j = part.lo[1]; j <= part.hi[1]; ++j)
                for (int i = part.lo[0]; i <= part.hi[0]; ++i) {
                    const std::size_t at = idx(i, j, k);
                    if (lab[at] != m) continue;
                    auto diff = [&](const std::vector<std::uint8_t>& s, int c, std::size_t stride) {
                        const int hi = c < d - 1 ? s[at + stride] : 0;
                        const int lo = c > 0 ? s[at - stride] : 0;
                        return static_cast<float>(hi - lo);
                    };
                    const glm::vec3 g(diff(syz, i, sx), diff(sxz, j, sy), diff(sxy, k, sz));
                    normals_[at] = encodeNormal(-g);  // occupancy rises inward: outward is -gradient
                }
        });
    }
    return normals_;
}

// Voxels deep inside a part have no gradient. A slice that cuts the part shows them, so they
// take the normal of the nearest surface of the same part (a few 6-neighbour propagation sweeps);
// otherwise each cut face would show as a bright band between shaded ones.
// Layer by layer from the surface voxels: layer L + 1 is every unset voxel of a part next to a set
// one of the same part, and takes the normal of its first such neighbour in the order -a, +a, -b,
// +b, -c, +c (what a sweep over the whole volume per layer would give, at the cost of the voxels
// reached only).
void propagateNormals(const LabelVolume& labels, std::vector<std::uint8_t>& normals_, Scratch& scratch) {
    const int d = labels.dim();
    const std::size_t n = labels.voxelCount();
    const std::uint8_t* lab = labels.data().data();
    const std::size_t sx = 1, sy = static_cast<std::size_t>(d), sz = static_cast<std::size_t>(d) * d;
    const int layers = std::max(2, d / 8);
    std::vector<std::uint32_t> frontier, next;
    std::vector<std::uint8_t>& queued = scratch.queued;
    for (std::size_t v = 0; v < n; ++v)
        if (normals_[v] != 0) frontier.push_back(static_cast<std::uint32_t>(v));
    auto neighbours = [&](std::size_t at, std::size_t out[6]) {
        const int i = static_cast<int>(at % static_cast<std::size_t>(d)), j = static_cast<int>((at / static_cast<std::size_t>(d)) % static_cast<std::size_t>(d)),
                  k = static_cast<int>(at / (static_cast<std::size_t>(d) * static_cast<std::size_t>(d)));
        out[0] = i > 0 ? at - sx : at, out[1] = i < d - 1 ? at + sx : at, out[2] = j > 0 ? at - sy : at;
        out[3] = j < d - 1 ? at + sy : at, out[4] = k > 0 ? at - sz : at, out[5] = k < d - 1 ? at + sz : at;
    };
    for (int layer = 0; layer < layers && !frontier.empty(); ++layer) {
        next.clear();
        for (std::uint32_t v : frontier) {
            std::size_t nb[6];
            neighbours(v, nb);
            for (std::size_t q : nb)
                if (normals_[q] == 0 && lab[q] != 0 && lab[q] == lab[v] && !queued[q]) queued[q] = 1, next.push_back(static_cast<std::uint32_t>(q));
        }
        // Every voxel of the new layer from the layers before it (none of the new layer is set yet).
        std::vector<std::uint8_t> code(next.size());
        tbb::parallel_for(std::size_t{0}, next.size(), [&](std::size_t e) {
            const std::size_t at = next[e];
            std::size_t nb[6];
            neighbours(at, nb);
            for (std::size_t q : nb)
                if (normals_[q] != 0 && lab[q] == lab[at]) {
                    code[e] = normals_[q];
                    break;
                }
        });
        for (std::size_t e = 0; e < next.size(); ++e) normals_[next[e]] = code[e];
        frontier.swap(next);
    }
}

}  // namespace

const std::array<glm::vec3, 256>& normalTable() { return codec().table; }

std::uint8_t encodeNormal(const glm::vec3& n) {
    const float m = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
    if (m <= 0.0f) return 0;
    const glm::vec3 p = n / m;  // on the cube surface: its grid cell points the same way
    auto cell = [](float v) { return std::clamp(static_cast<int>((v + 1.0f) * 0.5f * kGrid), 0, kGrid - 1); };
    return codec().grid[(cell(p.z) * kGrid + cell(p.y)) * kGrid + cell(p.x)];
}

ShadingVolume::ShadingVolume(const LabelVolume& labels, bool share) : d_(labels.dim()) {
    const int d = labels.dim();
    const std::size_t n = labels.voxelCount();
    const std::uint8_t* lab = labels.data().data();
    std::uint8_t maxLabel = 0;
    for (std::size_t v = 0; v < n; ++v) maxLabel = std::max(maxLabel, lab[v]);
    auto idx = [d](int i, int j, int k) { return static_cast<std::size_t>(i) + static_cast<std::size_t>(d) * (j + static_cast<std::size_t>(d) * k); };
    Scratch scratch(n);
    std::vector<std::uint8_t> normals_ = surfaceNormals(labels, partBoxes(labels, maxLabel), maxLabel, scratch);
    propagateNormals(labels, normals_, scratch);
    bricks_ = static_cast<std::size_t>((d + 3) / 4);
    const std::size_t count = bricks_ * bricks_ * bricks_;
    std::vector<std::uint16_t> dense(count * 64, 0);
    offsets_.resize(count);
    for (std::size_t b = 0; b < count; ++b) offsets_[b] = static_cast<std::uint32_t>(b * 64);  // brickIndex() reads through them
    tbb::parallel_for(0, d, [&](int k) {
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i) {
                const std::size_t at = idx(i, j, k);
                dense[brickIndex(i, j, k)] = static_cast<std::uint16_t>(lab[at] | (normals_[at] << 8));
            }
    });
    // Bricks holding the same 64 voxels are kept once: empty space, the uniform inside of a part, the
    // voxels outside a d that is not a multiple of 4. A table of brick offsets leads to them.
    if (!share) {
        voxels_ = std::move(dense);
        findEmptyReach();
        findNearMaterial(labels);
        return;
    }
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> seen;
    voxels_.reserve(dense.size() / 4);
    for (std::size_t b = 0; b < count; ++b) {
        const std::uint16_t* brick = dense.data() + b * 64;
        std::uint64_t h = 1469598103934665603ull;
        for (int v = 0; v < 64; ++v) h = (h ^ brick[v]) * 1099511628211ull;
        std::vector<std::uint32_t>& same = seen[h];
        std::uint32_t at = UINT32_MAX;
        for (std::uint32_t s : same)
            if (std::equal(brick, brick + 64, voxels_.data() + s)) at = s;
        if (at == UINT32_MAX) {
            at = static_cast<std::uint32_t>(voxels_.size());
            voxels_.insert(voxels_.end(), brick, brick + 64);
            same.push_back(at);
        }
        offsets_[b] = at;
    }
    voxels_.shrink_to_fit();
    findEmptyReach();
    findNearMaterial(labels);
}

// Occupancy as bits, rows along i, dilated by one voxel along each axis in turn (the 3x3x3 cube).
void ShadingVolume::findNearMaterial(const LabelVolume& labels) {
    const int d = d_;
    const std::size_t rows = static_cast<std::size_t>(d) * static_cast<std::size_t>(d);
    words_ = static_cast<std::size_t>((d + 63) / 64);
    std::vector<std::uint64_t> bits(rows * words_, 0);
    const std::uint8_t* lab = labels.data().data();
    for (std::size_t r = 0; r < rows; ++r)
        for (int i = 0; i < d; ++i)
            if (lab[r * static_cast<std::size_t>(d) + static_cast<std::size_t>(i)] != 0) bits[r * words_ + static_cast<std::size_t>(i >> 6)] |= std::uint64_t{1} << (i & 63);
    near_.assign(bits.size(), 0);
    for (std::size_t r = 0; r < rows; ++r)  // along i, across word edges
        for (std::size_t w = 0; w < words_; ++w) {
            const std::uint64_t b = bits[r * words_ + w];
            const std::uint64_t before = w > 0 ? bits[r * words_ + w - 1] >> 63 : 0, after = w + 1 < words_ ? bits[r * words_ + w + 1] << 63 : 0;
            near_[r * words_ + w] = b | (b << 1) | before | (b >> 1) | after;
        }
    const std::size_t ud = static_cast<std::size_t>(d);
    for (std::size_t stride : {words_, words_ * ud}) {  // along j, then k
        bits = near_;
        for (std::size_t k = 0; k < ud; ++k)
            for (std::size_t j = 0; j < ud; ++j) {
                const std::size_t at = (k * ud + j) * words_, line = stride == words_ ? j : k;
                for (std::size_t w = 0; w < words_; ++w) {
                    std::uint64_t v = bits[at + w];
                    if (line > 0) v |= bits[at + w - stride];
                    if (line + 1 < ud) v |= bits[at + w + stride];
                    near_[at + w] = v;
                }
            }
    }
}

// Each brick's Chebyshev distance to the nearest brick with material, capped at the side: three passes,
// one per axis, each taking along its lines the least of max(distance along the line, distance so far)
// (separable, as the L-infinity distance is the largest of the per-axis ones), searched outwards only as
// far as the best found.
void ShadingVolume::findEmptyReach() {
    const int n = static_cast<int>(bricks_);
    const int far = std::min(255, n);
    std::vector<int> reach(offsets_.size()), line(static_cast<std::size_t>(n));
    for (std::size_t b = 0; b < offsets_.size(); ++b) {
        const std::uint16_t* brick = voxels_.data() + offsets_[b];
        reach[b] = std::all_of(brick, brick + 64, [](std::uint16_t v) { return (v & 0xFF) == 0; }) ? far : 0;
    }
    const std::size_t stride[3] = {1, bricks_, bricks_ * bricks_};
    for (int axis = 0; axis < 3; ++axis) {
        const std::size_t step = stride[axis], across0 = stride[(axis + 1) % 3], across1 = stride[(axis + 2) % 3];
        for (int u = 0; u < n; ++u)
            for (int v = 0; v < n; ++v) {
                const std::size_t base = static_cast<std::size_t>(u) * across0 + static_cast<std::size_t>(v) * across1;
                auto at = [&](int q) { return reach[base + static_cast<std::size_t>(q) * step]; };
                for (int p = 0; p < n; ++p) {
                    int best = at(p);  // outwards from p: a brick d away gives no less than d
                    for (int d = 1; d < best; ++d) {
                        if (p - d >= 0) best = std::min(best, std::max(d, at(p - d)));
                        if (p + d < n) best = std::min(best, std::max(d, at(p + d)));
                    }
                    line[static_cast<std::size_t>(p)] = best;
                }
                for (int p = 0; p < n; ++p) reach[base + static_cast<std::size_t>(p) * step] = line[static_cast<std::size_t>(p)];
            }
    }
    emptyReach_.resize(reach.size());
    for (std::size_t b = 0; b < reach.size(); ++b) emptyReach_[b] = static_cast<std::uint8_t>(reach[b]);
}

ShadingVolume::ShadingVolume(const std::shared_ptr<const LabelVolume>& labels) : ShadingVolume(*labels) {}

}  // namespace vol
