#include "vol/audio/wav.h"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "vol/base/atomic_file.h"
#include "vol/base/error.h"

namespace vol::audio {

namespace {
void put32(std::vector<char>& b, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void put16(std::vector<char>& b, std::uint16_t v) {
    b.push_back(static_cast<char>(v & 0xFF));
    b.push_back(static_cast<char>(v >> 8));
}
std::uint32_t get32(const unsigned char* p) { return p[0] | p[1] << 8 | p[2] << 16 | static_cast<std::uint32_t>(p[3]) << 24; }
std::uint16_t get16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] | p[1] << 8); }
}  // namespace

void writeWav(const std::filesystem::path& path, const WavData& wav) {
    if (wav.channels < 1 || wav.channels > 8 || wav.sampleRate <= 0)
        throw InputError(fmt::format("{}: cannot write a WAV file with {} channels at {} Hz", path.string(), wav.channels, wav.sampleRate));
    const std::uint32_t dataBytes = static_cast<std::uint32_t>(wav.samples.size() * 2);
    std::vector<char> b;
    b.reserve(44 + dataBytes);
    b.insert(b.end(), {'R', 'I', 'F', 'F'});
    put32(b, 36 + dataBytes);
    b.insert(b.end(), {'W', 'A', 'V', 'E', 'f', 'm', 't', ' '});
    put32(b, 16);
    put16(b, 1);  // PCM
    put16(b, static_cast<std::uint16_t>(wav.channels));
    put32(b, static_cast<std::uint32_t>(wav.sampleRate));
    put32(b, static_cast<std::uint32_t>(wav.sampleRate * wav.channels * 2));  // bytes per second
    put16(b, static_cast<std::uint16_t>(wav.channels * 2));                   // bytes per frame
    put16(b, 16);
    b.insert(b.end(), {'d', 'a', 't', 'a'});
    put32(b, dataBytes);
    for (std::int16_t s : wav.samples) put16(b, static_cast<std::uint16_t>(s));
    writeBytesAtomically(path, b);
}

WavData readWav(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the WAV file", path.string()));
    const std::vector<char> raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto* p = reinterpret_cast<const unsigned char*>(raw.data());
    auto bad = [&](const std::string& what) { return InputError(fmt::format("{}: not a 16-bit PCM WAV file: {}", path.string(), what)); };
    if (raw.size() < 12 || std::memcmp(p, "RIFF", 4) != 0 || std::memcmp(p + 8, "WAVE", 4) != 0) throw bad("no RIFF/WAVE header");
    WavData w;
    bool haveFormat = false;
    std::size_t at = 12;
    while (at + 8 <= raw.size()) {
        const std::uint32_t size = get32(p + at + 4);
        const std::size_t body = at + 8;
        if (body + size > raw.size()) throw bad("a chunk runs past the end of the file");
        if (std::memcmp(p + at, "fmt ", 4) == 0) {
            if (size < 16) throw bad("short fmt chunk");
            if (get16(p + body) != 1) throw bad("not PCM");
            w.channels = get16(p + body + 2);
            w.sampleRate = static_cast<int>(get32(p + body + 4));
            if (get16(p + body + 14) != 16) throw bad("not 16 bits per sample");
            if (w.channels < 1) throw bad("no channels");
            haveFormat = true;
        } else if (std::memcmp(p + at, "data", 4) == 0) {
            if (!haveFormat) throw bad("data before fmt");
            w.samples.resize(size / 2);
            for (std::size_t i = 0; i < w.samples.size(); ++i) w.samples[i] = static_cast<std::int16_t>(get16(p + body + 2 * i));
            return w;
        }
        at = body + size + (size & 1);
    }
    throw bad("no data chunk");
}

}  // namespace vol::audio
