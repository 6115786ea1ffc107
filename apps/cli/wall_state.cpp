#include "wall_state.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/text.h"
#include "vol/base/validate.h"
#include "vol/data/filter.h"

namespace vol::cli {

namespace {

using nlohmann::json;

constexpr NumberRule kAngle{-1e6, 1e6};  // degrees: an orbiting camera's azimuth runs on

const char* shadingName(Shading s) { return s == Shading::None ? "none" : s == Shading::DepthGrading ? "depth" : "lambert"; }

json vec(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

struct Reader {
    const json& doc;
    std::string where;

    const json& field(const char* name) const {
        if (!doc.contains(name)) throw InputError(fmt::format("{}: expected a field \"{}\"", where, name));
        return doc[name];
    }
    float number(const char* name, const NumberRule& rule) const {
        const json& v = field(name);
        if (!v.is_number()) throw InputError(fmt::format("{}: {}: expected a number, got {}", where, name, shownText(v.dump(), 60)));
        return static_cast<float>(requireInRange(fmt::format("{}: {}", where, name), v.get<double>(), rule));
    }
    bool flag(const char* name) const {
        const json& v = field(name);
        if (!v.is_boolean()) throw InputError(fmt::format("{}: {}: expected true or false", where, name));
        return v.get<bool>();
    }
    std::string text(const char* name) const {
        const json& v = field(name);
        if (!v.is_string()) throw InputError(fmt::format("{}: {}: expected a text", where, name));
        return v.get<std::string>();
    }
    glm::vec3 point(const char* name, const NumberRule& rule) const {
        const json& v = field(name);
        if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
            throw InputError(fmt::format("{}: {}: expected [X, Y, Z]", where, name));
        glm::vec3 p;
        for (int i = 0; i < 3; ++i) p[i] = static_cast<float>(requireInRange(fmt::format("{}: {}", where, name), v[i].get<double>(), rule));
        return p;
    }
    Reader object(const char* name) const {
        const json& v = field(name);
        if (!v.is_object()) throw InputError(fmt::format("{}: {}: expected a JSON object", where, name));
        return {v, fmt::format("{}: {}", where, name)};
    }
};

template <class T, class Parse>
T named(const Reader& r, const char* name, Parse parse, const char* expected) {
    const std::string t = r.text(name);
    const auto v = parse(t);
    if (!v) throw InputError(fmt::format("{}: {}: expected {}, got {}", r.where, name, expected, quotedText(t, 60)));
    return *v;
}

std::optional<Shading> parseShadingName(std::string_view s) {
    if (s == "none") return Shading::None;
    if (s == "depth") return Shading::DepthGrading;
    if (s == "lambert") return Shading::Lambert;
    return std::nullopt;
}

}  // namespace

WallPreferences wallPreferencesOf(const ScenePreferences& p) {
    return {.glyphSize = p.glyphSize, .grid = p.grid, .axes = p.axes, .background = p.background, .rim = p.rim, .ambient = p.ambient,
            .specularExponent = p.specularExponent, .texture = p.texturePattern, .shading = p.slicing.shading,
            .topRight = p.topRight, .nearFormula = p.lod.nearFormula};
}

void applyWallPreferences(ScenePreferences& p, const WallPreferences& w) {
    p.glyphSize = w.glyphSize, p.grid = w.grid, p.axes = w.axes, p.background = w.background, p.rim = w.rim, p.ambient = w.ambient;
    p.specularExponent = w.specularExponent, p.texturePattern = w.texture, p.slicing.shading = w.shading, p.topRight = w.topRight;
    p.lod.nearFormula = w.nearFormula;
}

bool WallState::sameScene(const WallState& o) const {
    return view.mapping == o.view.mapping && view.selection == o.view.selection && prefs == o.prefs;
}

bool WallState::samePicture(const WallState& o) const {
    return view == o.view && home.azimuth == o.home.azimuth && home.elevation == o.home.elevation && home.roll == o.home.roll &&
           home.zoom == o.home.zoom && home.target == o.home.target && head == o.head && prefs == o.prefs;
}

std::string wallStateToJson(const WallState& s) {
    const WallPreferences& p = s.prefs;
    json doc{{"frame", s.frame},
             {"state", json::parse(viewer::stateToJson(s.view))},  // the remote protocol's serialization
             {"home", {{"azimuth", s.home.azimuth}, {"elevation", s.home.elevation}, {"roll", s.home.roll}, {"zoom", s.home.zoom},
                       {"target", vec(s.home.target)}}},
             {"head", vec(s.head)},
             {"preferences", {{"glyph_size", p.glyphSize}, {"grid", p.grid}, {"axes", p.axes}, {"background", backgroundName(p.background)},
                              {"rim", rimName(p.rim)}, {"ambient", p.ambient}, {"specular_exponent", p.specularExponent},
                              {"texture", texturePatternName(p.texture)}, {"shading", shadingName(p.shading)}, {"top_right", p.topRight},
                              {"near_formula", p.nearFormula}}}};
    return doc.dump();
}

WallState parseWallState(std::string_view text, const std::string& where) {
    const json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object())
        throw InputError(fmt::format("{}: expected a JSON object {{\"frame\": N, \"state\": ..., \"home\": ..., \"head\": ..., \"preferences\": ...}}", where));
    const Reader r{doc, where};
    WallState s;
    const json& frame = r.field("frame");
    if (!frame.is_number_unsigned()) throw InputError(fmt::format("{}: frame: expected a whole number", where));
    s.frame = frame.get<std::uint64_t>();
    const Reader view = r.object("state");
    s.view = viewer::parseState(doc["state"].dump(), view.where);
    if (!std::isfinite(s.view.azimuth) || !std::isfinite(s.view.elevation) || !(s.view.zoom > 0.0f) || !std::isfinite(s.view.zoom))
        throw InputError(fmt::format("{}: camera: expected finite angles and a zoom above 0", view.where));
    const Reader home = r.object("home");
    s.home.azimuth = home.number("azimuth", kAngle), s.home.elevation = home.number("elevation", rules::kElevation);
    s.home.roll = home.number("roll", kAngle), s.home.zoom = home.number("zoom", rules::kZoom), s.home.target = home.point("target", rules::kTarget);
    s.head = r.point("head", rules::kRoom);
    const Reader p = r.object("preferences");
    s.prefs.glyphSize = p.number("glyph_size", rules::kGlyphSize);
    s.prefs.grid = p.flag("grid"), s.prefs.axes = p.flag("axes");
    s.prefs.background = named<Background>(p, "background", parseBackground, "black, white or grey");
    s.prefs.rim = named<Rim>(p, "rim", parseRim, "auto, on or off");
    s.prefs.ambient = p.number("ambient", rules::kUnit);
    s.prefs.specularExponent = p.number("specular_exponent", {1.0, 1000.0});
    s.prefs.texture = named<TexturePattern>(p, "texture", parseTexturePattern, "noise, stripes or dots");
    s.prefs.shading = named<Shading>(p, "shading", parseShadingName, "lambert, depth or none");
    s.prefs.topRight = p.flag("top_right");
    s.prefs.nearFormula = p.flag("near_formula");
    return s;
}

WallState readWallState(const std::string& path) {
    return parseWallState(readSmallInputFile(path, "a wall state", 4u << 20), shownText(path, 256));
}

Navigation navigationOf(const WallState& s) {
    Camera now = s.home;
    now.azimuth = s.view.azimuth, now.elevation = s.view.elevation, now.zoom = s.view.zoom, now.target = s.view.target;
    return navigationBetween(s.home, now);
}

void applyWallState(BuiltScene& b, const SceneOptions& o, const WallState& s, const std::string& where) {
    b.mapping = parseMappingJson(s.view.mapping, where + ": the state's mapping", b.table);
    b.highlight = s.view.selection;
    b.highlighted.clear();
    if (!s.view.selection.empty()) b.highlighted = RecordFilter::parse(s.view.selection, b.table, where + ": the state's selection").evaluate(b.table);
    applyWallPreferences(b.scene.prefs, s.prefs);
    b.scene.prefs.legend = false;  // a legend on every wall would repeat; the axes and grid stay in the room
    replotScene(b, o);
}

}  // namespace vol::cli
