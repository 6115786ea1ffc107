#include "vol/slicing/shading_volume.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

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

}  // namespace

const std::array<glm::vec3, 256>& normalTable() { return codec().table; }

std::uint8_t encodeNormal(const glm::vec3& n) {
    const float m = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
    if (m <= 0.0f) return 0;
    const glm::vec3 p = n / m;  // on the cube surface: its grid cell points the same way
    auto cell = [](float v) { return std::clamp(static_cast<int>((v + 1.0f) * 0.5f * kGrid), 0, kGrid - 1); };
    return codec().grid[(cell(p.z) * kGrid + cell(p.y)) * kGrid + cell(p.x)];
}

ShadingVolume::ShadingVolume(std::shared_ptr<const LabelVolume> labels) : labels_(std::move(labels)) {
    const int d = labels_->dim();
    const std::size_t n = labels_->voxelCount();
    std::vector<std::uint8_t> normals_(n, 0);  // linear layout while building
    const std::uint8_t* lab = labels_->data().data();
    std::uint8_t maxLabel = 0;
    for (std::size_t v = 0; v < n; ++v) maxLabel = std::max(maxLabel, lab[v]);
    const std::size_t sx = 1, sy = static_cast<std::size_t>(d), sz = static_cast<std::size_t>(d) * d;
    auto idx = [d](int i, int j, int k) { return static_cast<std::size_t>(i) + static_cast<std::size_t>(d) * (j + static_cast<std::size_t>(d) * k); };
    // Smooths src along one axis with [1 2 1] (zero outside the volume) into dst.
    auto smooth = [&](const std::vector<std::uint8_t>& src, std::vector<std::uint8_t>& dst, int axis) {
        const std::size_t stride = axis == 0 ? sx : axis == 1 ? sy : sz;
        tbb::parallel_for(0, d, [&](int k) {
            for (int j = 0; j < d; ++j)
                for (int i = 0; i < d; ++i) {
                    const int c = axis == 0 ? i : axis == 1 ? j : k;
                    const std::size_t at = idx(i, j, k);
                    int s = 2 * src[at];
                    if (c > 0) s += src[at - stride];
                    if (c < d - 1) s += src[at + stride];
                    dst[at] = static_cast<std::uint8_t>(s);
                }
        });
    };
    std::vector<std::uint8_t> occ(n), a(n), syz(n), sxz(n), sx_(n), sxy(n);
    for (std::uint8_t m = 1; m <= maxLabel; ++m) {
        bool any = false;
        for (std::size_t v = 0; v < n; ++v) any |= (occ[v] = lab[v] == m ? 1 : 0) != 0;
        if (!any) continue;
        smooth(occ, a, 2);     // S_z
        smooth(a, syz, 1);     // S_y S_z
        smooth(a, sxz, 0);     // S_x S_z
        smooth(occ, sx_, 0);   // S_x
        smooth(sx_, sxy, 1);   // S_x S_y
        tbb::parallel_for(0, d, [&](int k) {
            for (int j = 0; j < d; ++j)
                for (int i = 0; i < d; ++i) {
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
    // Voxels deep inside a part have no gradient. A slice that cuts the part shows them, so they
    // take the normal of the nearest surface of the same part (a few 6-neighbour propagation sweeps);
    // otherwise each cut face would show as a bright band between shaded ones.
    const int sweeps = std::max(2, d / 8);
    std::vector<std::uint8_t> next(normals_);
    for (int sweep = 0; sweep < sweeps; ++sweep) {
        std::atomic<bool> changed{false};
        tbb::parallel_for(0, d, [&](int k) {
            for (int j = 0; j < d; ++j)
                for (int i = 0; i < d; ++i) {
                    const std::size_t at = idx(i, j, k);
                    if (normals_[at] != 0 || lab[at] == 0) continue;
                    const std::size_t nb[6] = {i > 0 ? at - sx : at, i < d - 1 ? at + sx : at, j > 0 ? at - sy : at,
                                               j < d - 1 ? at + sy : at, k > 0 ? at - sz : at, k < d - 1 ? at + sz : at};
                    for (std::size_t q : nb)
                        if (normals_[q] != 0 && lab[q] == lab[at]) {
                            next[at] = normals_[q];
                            changed = true;
                            break;
                        }
                }
        });
        normals_ = next;
        if (!changed) break;
    }
    bricks_ = static_cast<std::size_t>((d + 3) / 4);
    voxels_.assign(bricks_ * bricks_ * bricks_ * 64, 0);
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i) {
                const std::size_t at = idx(i, j, k);
                voxels_[brickIndex(i, j, k)] = static_cast<std::uint16_t>(lab[at] | (normals_[at] << 8));
            }
}

}  // namespace vol
