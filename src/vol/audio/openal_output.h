#pragma once
// Tones through OpenAL Soft: the system's default output (the viewer), or OpenAL Soft's loopback
// device (ALC_SOFT_loopback), which mixes stereo 16-bit samples on request, with no sound hardware
// (`volumetrics pick --sound`, tests). Every voice is a mono tone on a source placed relative to the
// listener, so OpenAL pans it (HRTF is off on the loopback device, so its output is plain stereo).
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vol/audio/spatial.h"
#include "vol/audio/tone.h"

namespace vol::audio {

class AudioDevice {
public:
    /// The default output device; nullptr, with the reason in *why, when there is none (no sound card,
    /// no sound server).
    static std::unique_ptr<AudioDevice> openDefault(std::string* why = nullptr);
    /// A loopback device: stereo, 16-bit, sampleRate Hz; time advances only as render() mixes.
    static std::unique_ptr<AudioDevice> openLoopback(int sampleRate = 44100, std::string* why = nullptr);
    ~AudioDevice();
    AudioDevice(const AudioDevice&) = delete;
    AudioDevice& operator=(const AudioDevice&) = delete;

    /// Starts the voices' tones (each after its delay), synthesized with `settings`. At most 16 play at
    /// once; a new one takes the source of the oldest.
    void play(std::span<const Voice> voices, const SoundSettings& settings);
    /// Stops every tone and forgets the delayed ones.
    void stop();
    /// Starts the delayed voices whose time has come (the default device: call once a frame).
    void update();
    /// Whether a tone is playing or waiting for its delay.
    bool busy();
    /// Loopback only: mixes the next `frames` sample frames (interleaved left, right), starting the
    /// delayed voices at their sample.
    std::vector<std::int16_t> render(std::size_t frames);

    bool loopback() const;
    int sampleRate() const;
    /// The device's name as OpenAL reports it.
    std::string name() const;

    struct Impl;

private:
    explicit AudioDevice(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// The voices mixed through a loopback device: interleaved stereo 16-bit at sampleRate, until the last
/// tone has ended. @throws std::runtime_error when OpenAL Soft has no loopback device.
std::vector<std::int16_t> renderVoices(std::span<const Voice> voices, const SoundSettings& settings, int sampleRate = 44100);

}  // namespace vol::audio
