#pragma once
// Where a glyph's tone is heard: its position relative to the camera, as a direction in the
// listener's frame (OpenAL's: x right, y up, -z ahead), and how loud.
#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "vol/audio/tone.h"
#include "vol/scene/camera/camera.h"
#include "vol/scene/cluster/clusters.h"
#include "vol/scene/scene.h"

namespace vol::audio {

/// One tone to play: its pitch, where it comes from and how loud it is.
struct Voice {
    float hz = 440.0f;
    glm::vec3 direction{0, 0, -1};  // unit, listener frame: x right, y up, -z ahead
    float gain = 1.0f;              // times SoundSettings::volume
    float delaySeconds = 0.0f;      // start after this long (sonar plays its glyphs one after another)
};

/// The direction a world point is heard from by a camera drawing a width x height image. In front of the
/// camera it follows the point's place in the image, as if the image were a window 90 degrees high
/// (half its height is 45 degrees; wider than the eye's field, so that stereo separates what is seen
/// apart), whatever the projection: a point on the left of the image is heard on the left, one at the
/// centre straight ahead. A point behind a perspective camera is heard from its true direction, behind.
glm::vec3 listenerDirection(const Camera& camera, const glm::vec3& world, int width, int height);

/// The voice of glyph `glyph`: its sound feature's pitch, heard from its centre at full gain (the glyph
/// the pointer is on, or the picked one).
Voice glyphVoice(const Scene& scene, std::size_t glyph, const Camera& camera, int width, int height,
                 const SoundSettings& settings);

/// A cluster glyph's loudness, from how many records it holds against the largest group's:
/// 0.3 + 0.7 ln(1 + n) / ln(1 + largest) (the largest full, a group of one quietest; 1 when largest <= 1).
float clusterGain(std::size_t members, std::size_t largest);
/// The tone of a cluster glyph (scene/cluster/clusters.h): the pitch of its records' mean sound value
/// (toneFrequency of the mean of the members' values), the loudness of clusterGain against the scene's
/// largest group, heard from the cluster glyph's centre.
Voice clusterVoice(const Scene& scene, const ClusterGroup& group, const Camera& camera, int width, int height, const SoundSettings& settings);

/// The density sonar's cone: records whose centre lies within this many degrees of the view's axis,
/// seen from the eye (Camera::eye(), in either projection), in front of it.
inline constexpr float kDensityConeDegrees = 15.0f;
/// How many records lie in the cone ahead of the camera (every record glyph, hidden ones in closed
/// clusters included; cluster glyphs themselves not).
std::size_t recordsAhead(const Scene& scene, const Camera& camera, float halfAngleDegrees = kDensityConeDegrees);
/// The density sonar's tone for `ahead` of `total` records: the pitch of v = ln(1 + ahead) / ln(1 + total)
/// (0 for none ahead: the lowest note; all of them: the highest), heard straight ahead.
Voice densityVoice(std::size_t ahead, std::size_t total, const SoundSettings& settings);

/// How the density sonar says the records ahead: by a tone's pitch (densityVoice) or by a click rate.
enum class SonarMode : std::uint8_t { Pitch, Rate };
/// Rate mode: clicks per second for `ahead` of `total` records, kMinClickRate + (kMaxClickRate -
/// kMinClickRate) v with densityVoice's v = ln(1 + ahead) / ln(1 + total); none ahead: 0 (silence).
inline constexpr float kMinClickRate = 1.0f, kMaxClickRate = 20.0f;
float densityClickRate(std::size_t ahead, std::size_t total);
/// One click of the rate mode: a tone of kClickSeconds at the range's highest note (toneFrequency(1)),
/// heard straight ahead; `clickSettings` gives the settings to play it with (the tone's length).
inline constexpr float kClickSeconds = 0.03f;
Voice densityClick(const SoundSettings& settings);
SoundSettings clickSettings(const SoundSettings& settings);

/// Sonar (heard while flying): the `count` glyphs nearest to the listening point (the eye of a
/// perspective camera, the target of an orthographic one) within `radius`, nearest first.
std::vector<std::size_t> nearestGlyphs(const Scene& scene, const Camera& camera, std::size_t count, float radius);
/// Their voices, one after another `spacingSeconds` apart, each with gain falling with its distance d
/// from the listening point: min(1, (radius / 4) / d).
std::vector<Voice> sonarVoices(const Scene& scene, const Camera& camera, int width, int height, const SoundSettings& settings,
                               std::size_t count, float radius, float spacingSeconds);

}  // namespace vol::audio
