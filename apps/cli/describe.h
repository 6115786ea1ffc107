#pragma once
// `render --describe FILE.json`: a machine-readable account of what a picture shows (DESIGN 11):
// its axes (dimension, scale, ticks with their values, labels and pixels), legend entries, the
// records drawn and not drawn by reason, and the camera. Read from the frame list that was drawn.
#include <nlohmann/json.hpp>
#include <string>

#include "scene_options.h"
#include "vol/scene/frame/frame_list.h"

namespace vol::cli {

nlohmann::ordered_json describeFrame(const FrameList& frame, const BuiltScene& scene, const std::string& image);

}  // namespace vol::cli
