#pragma once
// RIFF/WAVE files of 16-bit PCM samples.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace vol::audio {

struct WavData {
    int channels = 2;
    int sampleRate = 44100;
    std::vector<std::int16_t> samples;  // interleaved by channel
    std::size_t frames() const { return channels > 0 ? samples.size() / static_cast<std::size_t>(channels) : 0; }
};

/// Writes a 16-bit PCM WAV file atomically (a failed write leaves no file). @throws InputError naming the file.
void writeWav(const std::filesystem::path& path, const WavData& wav);
/// Reads a 16-bit PCM WAV file. @throws InputError naming the file and what is wrong with it.
WavData readWav(const std::filesystem::path& path);

}  // namespace vol::audio
