#define AL_ALEXT_PROTOTYPES
#include "vol/audio/openal_output.h"

#include <AL/al.h>
#include <AL/alc.h>
#include <AL/alext.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

namespace vol::audio {

namespace {
constexpr std::size_t kSources = 16;
constexpr std::size_t kMaxBuffers = 128;

struct Pending {
    double start;  // seconds on the device's clock
    Voice voice;
};
}  // namespace

struct AudioDevice::Impl {
    ALCdevice* device = nullptr;
    ALCcontext* context = nullptr;
    bool isLoopback = false;
    int rate = 44100;
    std::array<ALuint, kSources> sources{};
    std::array<std::uint64_t, kSources> startedAt{};  // play order, to take the oldest
    std::uint64_t plays = 0;
    std::map<long, ALuint> buffers;  // tone pitch in mHz -> buffer of the current settings
    SoundSettings bufferSettings;
    std::vector<Pending> pending;
    std::uint64_t renderedFrames = 0;
    std::chrono::steady_clock::time_point opened = std::chrono::steady_clock::now();

    ~Impl() {
        if (context) {
            alcMakeContextCurrent(context);
            alSourceStopv(static_cast<ALsizei>(kSources), sources.data());
            alDeleteSources(static_cast<ALsizei>(kSources), sources.data());
            dropBuffers();
            alcMakeContextCurrent(nullptr);
            alcDestroyContext(context);
        }
        if (device) alcCloseDevice(device);
    }

    void current() const { alcMakeContextCurrent(context); }

    double now() const {
        if (isLoopback) return static_cast<double>(renderedFrames) / rate;
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - opened).count();
    }

    void dropBuffers() {
        for (ALuint s : sources) alSourcei(s, AL_BUFFER, 0);
        for (auto& [k, b] : buffers) alDeleteBuffers(1, &b);
        buffers.clear();
    }

    ALuint bufferFor(float hz, const SoundSettings& settings) {
        if (!(settings == bufferSettings)) {
            alSourceStopv(static_cast<ALsizei>(kSources), sources.data());
            dropBuffers();
            bufferSettings = settings;
        }
        const long key = std::lround(hz * 1000.0f);
        if (const auto it = buffers.find(key); it != buffers.end()) return it->second;
        if (buffers.size() >= kMaxBuffers) {
            alSourceStopv(static_cast<ALsizei>(kSources), sources.data());
            dropBuffers();
        }
        const std::vector<std::int16_t> tone = synthesizeTone(hz, settings, rate);
        ALuint b = 0;
        alGenBuffers(1, &b);
        alBufferData(b, AL_FORMAT_MONO16, tone.data(), static_cast<ALsizei>(tone.size() * sizeof(std::int16_t)), rate);
        buffers.emplace(key, b);
        return b;
    }

    void start(const Voice& v) {
        // A free source, else the one started longest ago.
        std::size_t pick = 0;
        bool found = false;
        for (std::size_t i = 0; i < kSources && !found; ++i) {
            ALint state = AL_STOPPED;
            alGetSourcei(sources[i], AL_SOURCE_STATE, &state);
            if (state != AL_PLAYING) pick = i, found = true;
        }
        if (!found) pick = static_cast<std::size_t>(std::min_element(startedAt.begin(), startedAt.end()) - startedAt.begin());
        const ALuint s = sources[pick];
        alSourceStop(s);
        alSourcei(s, AL_BUFFER, static_cast<ALint>(bufferFor(v.hz, bufferSettings)));
        alSourcei(s, AL_SOURCE_RELATIVE, AL_TRUE);
        alSource3f(s, AL_POSITION, v.direction.x, v.direction.y, v.direction.z);
        alSourcef(s, AL_GAIN, std::clamp(v.gain, 0.0f, 1.0f));
        alSourcePlay(s);
        startedAt[pick] = ++plays;
    }

    void startDue(double t) {
        std::stable_sort(pending.begin(), pending.end(), [](const Pending& a, const Pending& b) { return a.start < b.start; });
        std::size_t n = 0;
        while (n < pending.size() && pending[n].start <= t) start(pending[n++].voice);
        pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(n));
    }

    bool setUp(std::string* why) {
        current();
        alGenSources(static_cast<ALsizei>(kSources), sources.data());
        alDistanceModel(AL_NONE);  // voices carry their own gain; the direction alone pans them
        alListener3f(AL_POSITION, 0, 0, 0);
        const ALfloat orientation[6] = {0, 0, -1, 0, 1, 0};
        alListenerfv(AL_ORIENTATION, orientation);
        if (alGetError() != AL_NO_ERROR) {
            if (why) *why = "OpenAL could not make its sources";
            return false;
        }
        return true;
    }
};

AudioDevice::AudioDevice(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
AudioDevice::~AudioDevice() = default;

std::unique_ptr<AudioDevice> AudioDevice::openDefault(std::string* why) {
    auto impl = std::make_unique<Impl>();
    impl->device = alcOpenDevice(nullptr);
    if (!impl->device) {
        if (why) *why = "OpenAL found no audio output device";
        return nullptr;
    }
    impl->context = alcCreateContext(impl->device, nullptr);
    if (!impl->context) {
        if (why) *why = "OpenAL could not create a context on its default device";
        return nullptr;
    }
    ALCint rate = 44100;
    alcGetIntegerv(impl->device, ALC_FREQUENCY, 1, &rate);
    impl->rate = rate > 0 ? rate : 44100;
    if (!impl->setUp(why)) return nullptr;
    return std::unique_ptr<AudioDevice>(new AudioDevice(std::move(impl)));
}

std::unique_ptr<AudioDevice> AudioDevice::openLoopback(int sampleRate, std::string* why) {
    if (!alcIsExtensionPresent(nullptr, "ALC_SOFT_loopback")) {
        if (why) *why = "this OpenAL has no loopback device (ALC_SOFT_loopback)";
        return nullptr;
    }
    auto impl = std::make_unique<Impl>();
    impl->isLoopback = true;
    impl->rate = sampleRate;
    impl->device = alcLoopbackOpenDeviceSOFT(nullptr);
    if (!impl->device) {
        if (why) *why = "OpenAL could not open its loopback device";
        return nullptr;
    }
    if (!alcIsRenderFormatSupportedSOFT(impl->device, sampleRate, ALC_STEREO_SOFT, ALC_SHORT_SOFT)) {
        if (why) *why = "the OpenAL loopback device cannot mix 16-bit stereo at this rate";
        return nullptr;
    }
    const ALCint attributes[] = {ALC_FORMAT_CHANNELS_SOFT, ALC_STEREO_SOFT, ALC_FORMAT_TYPE_SOFT, ALC_SHORT_SOFT,
                                 ALC_FREQUENCY, sampleRate, ALC_HRTF_SOFT, ALC_FALSE, 0};
    impl->context = alcCreateContext(impl->device, attributes);
    if (!impl->context) {
        if (why) *why = "OpenAL could not create a loopback context";
        return nullptr;
    }
    if (!impl->setUp(why)) return nullptr;
    return std::unique_ptr<AudioDevice>(new AudioDevice(std::move(impl)));
}

void AudioDevice::play(std::span<const Voice> voices, const SoundSettings& settings) {
    impl_->current();
    if (!(settings == impl_->bufferSettings)) {
        alSourceStopv(static_cast<ALsizei>(kSources), impl_->sources.data());
        impl_->dropBuffers();
        impl_->bufferSettings = settings;
    }
    const double t = impl_->now();
    for (const Voice& v : voices) {
        if (v.delaySeconds <= 0.0f) impl_->start(v);
        else impl_->pending.push_back({t + v.delaySeconds, v});
    }
}

void AudioDevice::stop() {
    impl_->current();
    alSourceStopv(static_cast<ALsizei>(kSources), impl_->sources.data());
    impl_->pending.clear();
}

void AudioDevice::update() {
    impl_->current();
    impl_->startDue(impl_->now());
}

bool AudioDevice::busy() {
    impl_->current();
    if (!impl_->pending.empty()) return true;
    for (ALuint s : impl_->sources) {
        ALint state = AL_STOPPED;
        alGetSourcei(s, AL_SOURCE_STATE, &state);
        if (state == AL_PLAYING) return true;
    }
    return false;
}

std::vector<std::int16_t> AudioDevice::render(std::size_t frames) {
    if (!impl_->isLoopback) throw std::logic_error("AudioDevice::render needs the loopback device");
    impl_->current();
    std::vector<std::int16_t> out(frames * 2);
    std::size_t done = 0;
    while (done < frames) {
        impl_->startDue(impl_->now());
        // Mix up to the next delayed voice's first sample (or the end).
        std::size_t block = frames - done;
        for (const Pending& p : impl_->pending) {
            const double until = p.start * impl_->rate - static_cast<double>(impl_->renderedFrames);
            block = std::min(block, static_cast<std::size_t>(std::max(1.0, std::ceil(until))));
        }
        alcRenderSamplesSOFT(impl_->device, out.data() + 2 * done, static_cast<ALCsizei>(block));
        done += block;
        impl_->renderedFrames += block;
    }
    return out;
}

bool AudioDevice::loopback() const { return impl_->isLoopback; }
int AudioDevice::sampleRate() const { return impl_->rate; }

std::string AudioDevice::name() const {
    const ALCchar* n = alcGetString(impl_->device, ALC_DEVICE_SPECIFIER);
    return n ? n : "";
}

std::vector<std::int16_t> renderVoices(std::span<const Voice> voices, const SoundSettings& settings, int sampleRate) {
    std::string why;
    auto device = AudioDevice::openLoopback(sampleRate, &why);
    if (!device) throw std::runtime_error(why);
    device->play(voices, settings);
    float end = 0.0f;
    for (const Voice& v : voices) end = std::max(end, v.delaySeconds + settings.seconds);
    // A few milliseconds more, for the mixer's own latency.
    const auto frames = static_cast<std::size_t>(std::ceil((end + 0.02f) * static_cast<float>(sampleRate)));
    return device->render(frames);
}

}  // namespace vol::audio
