#pragma once
// Lossless codecs for label data (DESIGN 4), each measured against 32-bit RGBA d^3.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace vol {

/// Bytes of the seed's baseline: a 32-bit RGBA volume of resolution d.
constexpr std::size_t rgbaBaselineBytes(int d) { return 4ull * d * d * d; }

/// Bits per voxel that hold labels 0..maxLabel: ceil(log2(maxLabel + 1)), at least 1.
int bitsForLabels(int maxLabel);

/// Palette packing (seed 11.2.2): each label in `bits` bits, little-endian within bytes.
struct PackedLabels {
    int bits = 1;
    std::size_t count = 0;            // number of labels
    std::vector<std::uint8_t> bytes;  // ceil(count * bits / 8)
};
/// @pre every label < 2^bits.
PackedLabels packLabels(std::span<const std::uint8_t> labels, int bits);
std::vector<std::uint8_t> unpackLabels(const PackedLabels& packed);

/// Run-length encoding (seed 11.2.3): pairs (run length 1..255, label).
std::vector<std::uint8_t> rleEncode(std::span<const std::uint8_t> labels);
/// @returns false on malformed input (odd length or a zero run).
bool rleDecode(std::span<const std::uint8_t> encoded, std::vector<std::uint8_t>& out);

}  // namespace vol
