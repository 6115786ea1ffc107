#pragma once
// Sorting by depth for compositing (DESIGN 10): a stable LSD radix sort of 32-bit keys, linear in the
// count, for the millions of glyphs of a large frame (fewer than 2^32 keys).
#include <cstdint>
#include <span>
#include <vector>

namespace vol {

/// A float as an unsigned integer of the same order (-0 and +0 equal; no NaN expected).
inline std::uint32_t orderedBits(float f) {
    std::uint32_t u;
    static_assert(sizeof u == sizeof f);
    __builtin_memcpy(&u, &f, sizeof u);
    if (u == 0x80000000u) u = 0;
    return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

/// Sorts `values` by `keys` ascending, stably (equal keys keep their order); both spans are permuted
/// together. `scratch` holds temporary storage between calls. Large inputs are sorted on all threads
/// (oneTBB): the result does not depend on how many.
void radixSort(std::span<std::uint32_t> keys, std::span<std::uint32_t> values, std::vector<std::uint64_t>& scratch);

}  // namespace vol
