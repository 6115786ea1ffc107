#include "vol/audio/spatial.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace vol::audio {

namespace {
glm::vec3 centreOf(const GlyphInstance& g) { return {g[Feature::X], g[Feature::Y], g[Feature::Z]}; }

glm::vec3 listeningPoint(const Camera& camera) {
    return camera.projection == Projection::Perspective ? camera.eye() : camera.target;
}
}  // namespace

glm::vec3 listenerDirection(const Camera& camera, const glm::vec3& world, int width, int height) {
    const glm::vec3 rel = world - camera.eye();
    const float depth = glm::dot(rel, camera.forward());
    if (camera.projection == Projection::Perspective && depth <= 1e-4f) {
        const glm::vec3 d(glm::dot(rel, camera.right()), glm::dot(rel, camera.up()), -depth);
        const float len = glm::length(d);
        return len > 0.0f ? d / len : glm::vec3(0, 0, -1);
    }
    // The image position in units of half the image height, from the centre (x right, y up).
    const glm::vec3 p = camera.project(world, width, height);
    const float half = 0.5f * static_cast<float>(std::max(1, height));
    const float sx = (p.x - 0.5f * static_cast<float>(width)) / half, sy = (0.5f * static_cast<float>(height) - p.y) / half;
    return glm::normalize(glm::vec3(sx, sy, -1.0f));  // half the image height: 45 degrees
}

Voice glyphVoice(const Scene& scene, std::size_t glyph, const Camera& camera, int width, int height,
                 const SoundSettings& settings) {
    const GlyphInstance& g = scene.glyphs.at(glyph);
    return {toneFrequency(g[Feature::Sound], settings), listenerDirection(camera, centreOf(g), width, height), 1.0f, 0.0f};
}

float clusterGain(std::size_t members, std::size_t largest) {
    if (largest <= 1) return 1.0f;
    const double n = static_cast<double>(std::min(members, largest));
    return static_cast<float>(0.3 + 0.7 * std::log1p(n) / std::log1p(static_cast<double>(largest)));
}

Voice clusterVoice(const Scene& scene, const ClusterGroup& group, const Camera& camera, int width, int height, const SoundSettings& settings) {
    double sum = 0;
    for (std::uint32_t m : group.members) sum += scene.glyphs.at(m)[Feature::Sound];
    const float mean = group.members.empty() ? scene.glyphs.at(group.shell)[Feature::Sound]
                                             : static_cast<float>(sum / static_cast<double>(group.members.size()));
    std::size_t largest = 0;
    if (scene.clusters)
        for (const ClusterGroup& g : scene.clusters->groups) largest = std::max(largest, g.members.size());
    return {toneFrequency(mean, settings), listenerDirection(camera, centreOf(scene.glyphs.at(group.shell)), width, height),
            clusterGain(group.members.size(), std::max(largest, group.members.size())), 0.0f};
}

std::size_t recordsAhead(const Scene& scene, const Camera& camera, float halfAngleDegrees) {
    const glm::vec3 eye = camera.eye(), forward = camera.forward();
    const float cosLimit = std::cos(halfAngleDegrees * 3.14159265358979f / 180.0f);
    std::size_t n = 0;
    for (const GlyphInstance& g : scene.glyphs) {
        if (g.record == kNoRecord) continue;
        const glm::vec3 rel = centreOf(g) - eye;
        const float along = glm::dot(rel, forward), len = glm::length(rel);
        n += along > 0.0f && along >= cosLimit * len;
    }
    return n;
}

Voice densityVoice(std::size_t ahead, std::size_t total, const SoundSettings& settings) {
    const double v = total == 0 ? 0.0 : std::log1p(static_cast<double>(std::min(ahead, total))) / std::log1p(static_cast<double>(total));
    return {toneFrequency(static_cast<float>(v), settings), glm::vec3(0, 0, -1), 1.0f, 0.0f};
}

float densityClickRate(std::size_t ahead, std::size_t total) {
    if (ahead == 0 || total == 0) return 0.0f;
    const double v = std::log1p(static_cast<double>(std::min(ahead, total))) / std::log1p(static_cast<double>(total));
    return static_cast<float>(kMinClickRate + (kMaxClickRate - kMinClickRate) * v);
}

Voice densityClick(const SoundSettings& settings) { return {toneFrequency(1.0f, settings), glm::vec3(0, 0, -1), 1.0f, 0.0f}; }

SoundSettings clickSettings(const SoundSettings& settings) {
    SoundSettings s = settings;
    s.seconds = kClickSeconds;
    return s;
}

std::vector<std::size_t> nearestGlyphs(const Scene& scene, const Camera& camera, std::size_t count, float radius) {
    const glm::vec3 at = listeningPoint(camera);
    std::vector<std::pair<float, std::size_t>> near;
    for (std::size_t i = 0; i < scene.glyphs.size(); ++i) {
        const float d = glm::distance(centreOf(scene.glyphs[i]), at);
        if (d <= radius) near.emplace_back(d, i);
    }
    const std::size_t keep = std::min(count, near.size());
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(keep), near.end());
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < keep; ++i) out.push_back(near[i].second);
    return out;
}

std::vector<Voice> sonarVoices(const Scene& scene, const Camera& camera, int width, int height, const SoundSettings& settings,
                               std::size_t count, float radius, float spacingSeconds) {
    std::vector<Voice> out;
    const glm::vec3 at = listeningPoint(camera);
    for (std::size_t i : nearestGlyphs(scene, camera, count, radius)) {
        Voice v = glyphVoice(scene, i, camera, width, height, settings);
        const float d = glm::distance(centreOf(scene.glyphs[i]), at);
        v.gain = std::min(1.0f, 0.25f * radius / std::max(d, 1e-6f));
        v.delaySeconds = spacingSeconds * static_cast<float>(out.size());
        out.push_back(v);
    }
    return out;
}

}  // namespace vol::audio
