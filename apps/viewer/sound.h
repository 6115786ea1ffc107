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
    /// The density sonar, called as the camera moves: at most every 0.3 s it counts the records ahead
    /// (audio::recordsAhead) and returns the count (nullopt when not due). Pitch mode plays their tone
    /// (audio::densityVoice); rate mode sets the click rate (audio::densityClickRate) that clicks() keeps.
    std::optional<std::size_t> density(const Scene& scene, const Camera& camera, const audio::SoundSettings& tone,
                                       audio::SonarMode mode, double now);
    /// Rate mode, each frame: a click (audio::densityClick) whenever one is due at the current rate, for as
    /// long as the camera moved within the last kClicksAfterMove seconds.
    void clicks(const audio::SoundSettings& tone, double now);
    static constexpr double kClicksAfterMove = 0.6;
    float clickRate() const { return clickRate_; }
    std::size_t clicksPlayed() const { return clicksPlayed_; }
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
    float clickRate_ = 0.0f;
    double lastMove_ = -10, nextClick_ = -10;
    std::size_t clicksPlayed_ = 0;
};

}  // namespace vol::viewer
