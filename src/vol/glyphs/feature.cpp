#include "vol/glyphs/feature.h"

namespace vol {

namespace {
constexpr std::array<std::string_view, kFeatureCount> kNames = {
    "x", "y", "z", "size", "pose", "heading", "spin", "shape", "sand_height", "colour1", "colour2",
    "sand_colour1", "sand_colour2", "head_colour1", "head_colour2", "foot_colour1", "foot_colour2",
    "transparency", "texture", "texture_orientation", "specular", "sound", "vibration"};
}

std::string_view featureName(Feature f) { return kNames[index(f)]; }

std::optional<Feature> parseFeature(std::string_view name) {
    std::string n;
    for (char c : name) {
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
        if (c == '-' || c == ' ') c = '_';
        n += c;
    }
    for (std::size_t p = n.find("color"); p != std::string::npos; p = n.find("color", p + 6)) n.replace(p, 5, "colour");
    if (n == "sandheight" || n == "sand") n = "sand_height";
    for (std::size_t i = 0; i < kFeatureCount; ++i)
        if (kNames[i] == n) return static_cast<Feature>(i);
    return std::nullopt;
}

}  // namespace vol
