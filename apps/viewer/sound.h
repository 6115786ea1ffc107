#pragma once
// The viewer's tones (seed 13.3.1): the audio device (none headless or without audio hardware), the
// tones played on pick and hover, and the sonar while flying.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vol/audio/openal_output.h"
#include "vol/audio/spatial.h"

namespace vol::viewer {

class Sound {
public:
    Sound();
    ~Sound();
    /// Opens the default output device, unless headless (tests, CI); on a machine without audio the
    /// viewer says so once and stays silent (tones are still chosen, and counted).
    void open(bool headless);

    /// Plays the voices (with no device: counts them) at time `now` (seconds of the viewer's clock).
    void play(std::vector<audio::Voice> voices, const audio::SoundSettings& tone, double now);
    /// Flying: every 0.6 s the three glyphs nearest the listening point, one after another, each heard
    /// from where it is and quieter the farther it is.
    void sonar(const Scene& scene, const Camera& camera, int width, int height, const audio::SoundSettings& tone, double now);
    /// The density sonar: at most every 0.3 s while the camera moves, the tone of the records ahead
    /// (audio::densityVoice); returns how many lie ahead (audio::recordsAhead), or nullopt when not due.
    std::optional<std::size_t> density(const Scene& scene, const Camera& camera, const audio::SoundSettings& tone, double now);
    /// The glyph under the pointer: true when it changed (its tone is then due).
    bool hover(std::optional<std::size_t> glyph);
    /// Whether a tone may still be sounding at `now` (delayed sonar tones start from a frame).
    bool sounding(double now) const { return now < voicesUntil_; }
    /// The status bar's word on the last tone while it sounds ("" otherwise).
    std::string toneText(double now) const;
    void update();

    std::size_t voicesPlayed() const { return voicesPlayed_; }
    const std::vector<audio::Voice>& lastVoices() const { return lastVoices_; }
    std::optional<std::size_t> hovered() const { return hovered_; }
    const std::string& status() const { return status_; }

private:
    std::unique_ptr<audio::AudioDevice> device_;
    std::string status_;
    std::size_t voicesPlayed_ = 0;
    std::vector<audio::Voice> lastVoices_;
    std::optional<std::size_t> hovered_;
    double lastSonar_ = -10, voicesUntil_ = -1, lastDensity_ = -10;
};

}  // namespace vol::viewer
