#include "vol/volume/codecs.h"

#include "vol/base/assert.h"

namespace vol {

int bitsForLabels(int maxLabel) {
    int bits = 1;
    while ((1 << bits) <= maxLabel) ++bits;
    return bits;
}

PackedLabels packLabels(std::span<const std::uint8_t> labels, int bits) {
    VOL_ASSERT(bits >= 1 && bits <= 8, "packLabels(): bits outside [1, 8]");
    PackedLabels p{.bits = bits, .count = labels.size(), .bytes = {}};
    p.bytes.assign((labels.size() * bits + 7) / 8, 0);
    std::size_t bit = 0;
    for (std::uint8_t v : labels) {
        VOL_ASSERT(v < (1u << bits), "packLabels(): label does not fit in the given bits");
        const std::size_t byte = bit >> 3, shift = bit & 7;
        const unsigned wide = static_cast<unsigned>(v) << shift;
        p.bytes[byte] |= static_cast<std::uint8_t>(wide & 0xFF);
        if (shift + bits > 8) p.bytes[byte + 1] |= static_cast<std::uint8_t>(wide >> 8);
        bit += bits;
    }
    return p;
}

std::vector<std::uint8_t> unpackLabels(const PackedLabels& p) {
    std::vector<std::uint8_t> out(p.count);
    const unsigned mask = (1u << p.bits) - 1u;
    std::size_t bit = 0;
    for (std::size_t n = 0; n < p.count; ++n, bit += p.bits) {
        const std::size_t byte = bit >> 3, shift = bit & 7;
        unsigned wide = p.bytes[byte];
        if (shift + p.bits > 8) wide |= static_cast<unsigned>(p.bytes[byte + 1]) << 8;
        out[n] = static_cast<std::uint8_t>((wide >> shift) & mask);
    }
    return out;
}

std::vector<std::uint8_t> rleEncode(std::span<const std::uint8_t> labels) {
    std::vector<std::uint8_t> out;
    std::size_t i = 0;
    while (i < labels.size()) {
        const std::uint8_t v = labels[i];
        std::size_t run = 1;
        while (i + run < labels.size() && labels[i + run] == v && run < 255) ++run;
        out.push_back(static_cast<std::uint8_t>(run));
        out.push_back(v);
        i += run;
    }
    return out;
}

bool rleDecode(std::span<const std::uint8_t> encoded, std::vector<std::uint8_t>& out) {
    out.clear();
    if (encoded.size() % 2 != 0) return false;
    for (std::size_t i = 0; i < encoded.size(); i += 2) {
        if (encoded[i] == 0) return false;
        out.insert(out.end(), encoded[i], encoded[i + 1]);
    }
    return true;
}

}  // namespace vol
