#include "sound.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

namespace vol::viewer {

Sound::Sound() = default;

void Sound::open(bool headless) {
    if (headless) {
        status_ = "sound: headless, silent";
        return;
    }
    std::string why;
    device_ = audio::AudioDevice::openDefault(&why);
    status_ = device_ ? "sound: " + device_->name() : "sound: no audio device (" + why + "); the viewer stays silent";
    if (!device_) std::fprintf(stderr, "volumetrics view: %s\n", status_.c_str());
}

Sound::~Sound() = default;

void Sound::play(std::vector<audio::Voice> voices, const audio::SoundSettings& tone, double now) {
    if (voices.empty()) return;
    voicesPlayed_ += voices.size();
    float end = 0;
    for (const audio::Voice& v : voices) end = std::max(end, v.delaySeconds + tone.seconds);
    voicesUntil_ = std::max(voicesUntil_, now + end);
    if (device_) device_->play(voices, tone);
    lastVoices_ = std::move(voices);
}

void Sound::sonar(const Scene& scene, const Camera& camera, int width, int height, const audio::SoundSettings& tone, double now) {
    if (now - lastSonar_ < 0.6) return;
    lastSonar_ = now;
    play(audio::sonarVoices(scene, camera, width, height, tone, 3, 0.3f, 0.15f), tone, now);
}

std::optional<std::size_t> Sound::density(const Scene& scene, const Camera& camera, const audio::SoundSettings& tone,
                                          audio::SonarMode mode, double now) {
    lastMove_ = now;
    if (now - lastDensity_ < 0.3) return std::nullopt;
    lastDensity_ = now;
    std::size_t records = 0;
    for (const GlyphInstance& g : scene.glyphs) records += g.record != kNoRecord;
    const std::size_t ahead = audio::recordsAhead(scene, camera);
    if (mode == audio::SonarMode::Pitch) play({audio::densityVoice(ahead, records, tone)}, tone, now);
    else clickRate_ = audio::densityClickRate(ahead, records);
    return ahead;
}

void Sound::clicks(const audio::SoundSettings& tone, double now) {
    if (clickRate_ <= 0.0f || now - lastMove_ > kClicksAfterMove) return;
    const double period = 1.0 / clickRate_;
    if (nextClick_ < now - period) nextClick_ = now;  // starting again: the first click at once
    if (now < nextClick_) return;
    nextClick_ += period;  // kept in phase: frames slower than the rate still average it
    ++clicksPlayed_;
    play({audio::densityClick(tone)}, audio::clickSettings(tone), now);
}

bool Sound::hover(std::optional<std::size_t> glyph) {
    if (glyph == hovered_) return false;
    hovered_ = glyph;
    return true;
}

std::string Sound::toneText(double now) const {
    if (!sounding(now) || lastVoices_.empty()) return {};
    return fmt::format(" | tone {:.0f} Hz{}", lastVoices_.back().hz, device_ ? "" : " (silent)");
}

void Sound::update() {
    if (device_) device_->update();
}

}  // namespace vol::viewer
