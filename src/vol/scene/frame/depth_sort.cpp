#include "vol/scene/frame/depth_sort.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>

namespace vol {

namespace {

// Below this many keys one thread sorts (the chunks' bookkeeping would cost more than it saves).
constexpr std::size_t kParallelKeys = std::size_t{1} << 16;
constexpr std::size_t kMaxChunks = 16;

using Histogram = std::array<std::uint32_t, 256>;

inline unsigned digit(std::uint64_t item, int d) { return static_cast<unsigned>(item >> (32 + 8 * d)) & 0xFFu; }

}  // namespace

void radixSort(std::span<std::uint32_t> keys, std::span<std::uint32_t> values, std::vector<std::uint64_t>& scratch) {
    const std::size_t n = keys.size();
    if (n < 2) return;
    // Each (key, value) pair as one 64-bit item, key above: one stream to scatter, not two.
    scratch.resize(2 * n);
    std::uint64_t *src = scratch.data(), *dst = scratch.data() + n;
    const std::size_t chunks = n < kParallelKeys ? 1 : std::min(kMaxChunks, n / (kParallelKeys / 4));
    const std::size_t chunkSize = (n + chunks - 1) / chunks;
    auto forChunks = [&](auto&& body) {
        if (chunks == 1) return body(std::size_t{0}, std::size_t{0}, n);
        tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) { body(c, c * chunkSize, std::min(n, (c + 1) * chunkSize)); });
    };
    // Pack, and count every digit of every chunk in the same pass.
    std::vector<std::array<Histogram, 4>> counts(chunks);
    forChunks([&](std::size_t c, std::size_t begin, std::size_t end) {
        auto& h = counts[c];
        for (auto& d : h) d.fill(0);
        for (std::size_t i = begin; i < end; ++i) {
            const std::uint64_t item = static_cast<std::uint64_t>(keys[i]) << 32 | values[i];
            src[i] = item;
            for (int d = 0; d < 4; ++d) ++h[static_cast<std::size_t>(d)][digit(item, d)];
        }
    });
    std::vector<Histogram> offsets(chunks);
    for (int d = 0; d < 4; ++d) {
        const auto dd = static_cast<std::size_t>(d);
        if (d > 0 && chunks > 1)  // the chunks hold other items now: count this digit again
            forChunks([&](std::size_t c, std::size_t begin, std::size_t end) {
                Histogram& h = counts[c][dd];
                h.fill(0);
                for (std::size_t i = begin; i < end; ++i) ++h[digit(src[i], d)];
            });
        // Every key with the same digit: nothing moves (the digit's totals do not depend on the order).
        std::size_t total = 0;
        for (std::size_t c = 0; c < chunks; ++c) total += counts[c][dd][digit(src[0], d)];
        if (total == n) continue;
        // Bucket by bucket, chunk by chunk: each chunk's items of a bucket after the earlier chunks'
        // (a stable sort).
        std::uint32_t sum = 0;
        for (std::size_t b = 0; b < 256; ++b)
            for (std::size_t c = 0; c < chunks; ++c) {
                offsets[c][b] = sum;
                sum += counts[c][dd][b];
            }
        forChunks([&](std::size_t c, std::size_t begin, std::size_t end) {
            Histogram& at = offsets[c];
            for (std::size_t i = begin; i < end; ++i) dst[at[digit(src[i], d)]++] = src[i];
        });
        std::swap(src, dst);
    }
    forChunks([&](std::size_t, std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            keys[i] = static_cast<std::uint32_t>(src[i] >> 32);
            values[i] = static_cast<std::uint32_t>(src[i]);
        }
    });
}

}  // namespace vol
