#pragma once
// The sound feature (DESIGN 2): a glyph's value sets the pitch of a short tone within a musical range;
// a preference picks the timbre. Tones are synthesized here (mono, 16-bit) and spatialized by OpenAL
// (openal_output.h) at the glyph's position relative to the camera (spatial.h).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vol::audio {

/// Harmonic timbres, so that every tone has one clear pitch.
enum class Timbre : std::uint8_t {
    Sine,      // the fundamental alone
    Organ,     // harmonics 1..4 at 1, 1/2, 1/3, 1/4
    Clarinet,  // odd harmonics 1, 3, 5, 7 at 1/n
    Pluck,     // harmonics 1..6, the higher ones dying faster, under a decaying envelope
};
inline constexpr Timbre kTimbres[] = {Timbre::Sine, Timbre::Organ, Timbre::Clarinet, Timbre::Pluck};

std::string_view timbreName(Timbre t);
std::optional<Timbre> parseTimbre(std::string_view name);
/// "sine, organ, clarinet, pluck" (for messages).
std::string timbreNames();

struct SoundSettings {
    Timbre timbre = Timbre::Organ;
    float lowHz = 220.0f;   // pitch of value 0 (A3)
    float octaves = 2.0f;   // value 1 sounds this many octaves higher (A5)
    bool semitones = true;  // snap the pitch to the equal-tempered semitones of the range
    float seconds = 0.35f;  // length of one tone
    float volume = 0.6f;    // peak amplitude of a tone heard straight ahead, 0..1
    bool operator==(const SoundSettings&) const = default;
};

/// Pitch in Hz of a sound feature value v in [0,1] (clamped): lowHz * 2^(octaves v), on the nearest
/// semitone when settings.semitones. Rises strictly with v between semitone steps.
float toneFrequency(float value, const SoundSettings& settings);

/// One tone at hz: the timbre's partials (those below the Nyquist frequency) under a 10 ms attack and
/// an 80 ms release, peak settings.volume; mono, 16-bit, settings.seconds long at sampleRate.
std::vector<std::int16_t> synthesizeTone(float hz, const SoundSettings& settings, int sampleRate);

}  // namespace vol::audio
