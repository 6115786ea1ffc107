#include "vol/scene/depth_sort.h"

#include <array>
#include <cstring>

namespace vol {

void radixSort(std::span<std::uint32_t> keys, std::span<std::uint32_t> values, std::vector<std::uint32_t>& scratch) {
    const std::size_t n = keys.size();
    if (n < 2) return;
    scratch.resize(2 * n);
    std::uint32_t *k = keys.data(), *v = values.data(), *k2 = scratch.data(), *v2 = scratch.data() + n;
    // Histograms of all four digits in one pass.
    std::array<std::array<std::size_t, 256>, 4> count{};
    for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < 4; ++d) ++count[d][(k[i] >> (8 * d)) & 0xFF];
    bool inScratch = false;
    for (int d = 0; d < 4; ++d) {
        auto& c = count[d];
        if (c[(k[0] >> (8 * d)) & 0xFF] == n) continue;  // every key has this digit: nothing to move
        std::size_t sum = 0;
        for (std::size_t& x : c) {
            const std::size_t t = x;
            x = sum;
            sum += t;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t at = c[(k[i] >> (8 * d)) & 0xFF]++;
            k2[at] = k[i];
            v2[at] = v[i];
        }
        std::swap(k, k2);
        std::swap(v, v2);
        inScratch = !inScratch;
    }
    if (inScratch) {
        std::memcpy(keys.data(), k, n * sizeof(std::uint32_t));
        std::memcpy(values.data(), v, n * sizeof(std::uint32_t));
    }
}

}  // namespace vol
