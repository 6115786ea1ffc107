// Lossless codecs (DESIGN 4): palette packing and run-length encoding, each round-trip exact.
#include <gtest/gtest.h>

#include <random>

#include "vol/volume/codecs.h"

using Bytes = std::vector<std::uint8_t>;

TEST(Codecs, RgbaBaselineIsTheSeedsFigure) {
    // seed: 64 MB for a 256^3 volume of 32-bit RGBA
    EXPECT_EQ(vol::rgbaBaselineBytes(256), 64ull * 1024 * 1024);
    EXPECT_EQ(vol::rgbaBaselineBytes(128), 8ull * 1024 * 1024);
    EXPECT_EQ(vol::rgbaBaselineBytes(1), 4u);
}

TEST(Codecs, BitsForLabels) {
    EXPECT_EQ(vol::bitsForLabels(0), 1);
    EXPECT_EQ(vol::bitsForLabels(1), 1);
    EXPECT_EQ(vol::bitsForLabels(2), 2);  // cross: labels 0..2
    EXPECT_EQ(vol::bitsForLabels(3), 2);
    EXPECT_EQ(vol::bitsForLabels(4), 3);  // hourglass: labels 0..4
    EXPECT_EQ(vol::bitsForLabels(7), 3);
    EXPECT_EQ(vol::bitsForLabels(8), 4);
    EXPECT_EQ(vol::bitsForLabels(15), 4);
    EXPECT_EQ(vol::bitsForLabels(16), 5);
    EXPECT_EQ(vol::bitsForLabels(255), 8);
}

TEST(Codecs, PackLayoutIsLittleEndianWithinBytes) {
    // 2 bits: 1 -> bits 0-1, 2 -> bits 2-3, 3 -> bits 4-5: 0b00'11'10'01
    const vol::PackedLabels p2 = vol::packLabels(Bytes{1, 2, 3}, 2);
    EXPECT_EQ(p2.bits, 2);
    EXPECT_EQ(p2.count, 3u);
    EXPECT_EQ(p2.bytes, (Bytes{0x39}));
    // 3 bits: 5 -> bits 0-2 (101), 7 -> bits 3-5 (111), 1 -> bits 6-8 (001): a label across a byte boundary
    const vol::PackedLabels p3 = vol::packLabels(Bytes{5, 7, 1}, 3);
    EXPECT_EQ(p3.bytes, (Bytes{0x7D, 0x00}));
    const vol::PackedLabels p3b = vol::packLabels(Bytes{0, 0, 6}, 3);  // 110 at bits 6-8
    EXPECT_EQ(p3b.bytes, (Bytes{0x80, 0x01}));
    // 1 bit
    EXPECT_EQ(vol::packLabels(Bytes{1, 0, 0, 0, 0, 0, 0, 1, 1}, 1).bytes, (Bytes{0x81, 0x01}));
    // 8 bits is a copy
    EXPECT_EQ(vol::packLabels(Bytes{9, 200, 0}, 8).bytes, (Bytes{9, 200, 0}));
}

TEST(Codecs, PackUnpackRoundTripAllWidthsOddLengths) {
    std::mt19937 rng(2024);
    for (int bits = 1; bits <= 8; ++bits)
        for (std::size_t n : {0u, 1u, 3u, 7u, 9u, 13u, 101u, 1001u, 4097u}) {
            std::uniform_int_distribution<int> label(0, (1 << bits) - 1);
            Bytes data(n);
            for (auto& b : data) b = static_cast<std::uint8_t>(label(rng));
            const vol::PackedLabels p = vol::packLabels(data, bits);
            EXPECT_EQ(p.bytes.size(), (n * bits + 7) / 8) << bits << " bits, " << n;
            EXPECT_EQ(vol::unpackLabels(p), data) << bits << " bits, " << n;
        }
}

TEST(Codecs, PackedSizeForAVolume) {
    // an hourglass volume at d = 128 with 3 bits per voxel: 128^3 * 3 / 8 bytes
    const Bytes labels(128 * 128 * 128, 4);
    EXPECT_EQ(vol::packLabels(labels, vol::bitsForLabels(4)).bytes.size(), 786432u);
}

TEST(Codecs, RleHandExample) {
    EXPECT_EQ(vol::rleEncode(Bytes{5, 5, 5, 2}), (Bytes{3, 5, 1, 2}));
    EXPECT_EQ(vol::rleEncode(Bytes{1, 2, 1}), (Bytes{1, 1, 1, 2, 1, 1}));
}

TEST(Codecs, RleLongRunsSplitAt255) {
    EXPECT_EQ(vol::rleEncode(Bytes(255, 7)), (Bytes{255, 7}));
    EXPECT_EQ(vol::rleEncode(Bytes(256, 7)), (Bytes{255, 7, 1, 7}));
    EXPECT_EQ(vol::rleEncode(Bytes(300, 7)), (Bytes{255, 7, 45, 7}));
    EXPECT_EQ(vol::rleEncode(Bytes(510, 0)), (Bytes{255, 0, 255, 0}));
    EXPECT_EQ(vol::rleEncode(Bytes(511, 0)), (Bytes{255, 0, 255, 0, 1, 0}));
}

TEST(Codecs, RleEmpty) {
    EXPECT_TRUE(vol::rleEncode(Bytes{}).empty());
    Bytes out{1, 2, 3};
    EXPECT_TRUE(vol::rleDecode(Bytes{}, out));
    EXPECT_TRUE(out.empty());
}

TEST(Codecs, RleRoundTrip) {
    std::mt19937 rng(99);
    for (int trial = 0; trial < 50; ++trial) {
        Bytes data;
        std::uniform_int_distribution<int> runLength(1, trial % 2 ? 1000 : 4), label(0, 4);
        while (data.size() < 5000) data.insert(data.end(), static_cast<std::size_t>(runLength(rng)), static_cast<std::uint8_t>(label(rng)));
        const Bytes encoded = vol::rleEncode(data);
        Bytes decoded;
        ASSERT_TRUE(vol::rleDecode(encoded, decoded));
        EXPECT_EQ(decoded, data);
        for (std::size_t i = 0; i < encoded.size(); i += 2) EXPECT_NE(encoded[i], 0);
    }
}

TEST(Codecs, RleDecodeRejectsMalformedInput) {
    Bytes out;
    EXPECT_FALSE(vol::rleDecode(Bytes{3}, out));           // odd length
    EXPECT_FALSE(vol::rleDecode(Bytes{2, 1, 4}, out));     // odd length
    EXPECT_FALSE(vol::rleDecode(Bytes{0, 5}, out));        // zero run
    EXPECT_FALSE(vol::rleDecode(Bytes{2, 1, 0, 1}, out));  // zero run later
    EXPECT_TRUE(vol::rleDecode(Bytes{2, 1, 1, 9}, out));
    EXPECT_EQ(out, (Bytes{1, 1, 9}));
}
