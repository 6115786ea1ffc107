#include "vol/glyphs/glyph_file.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <initializer_list>
#include <algorithm>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/text.h"
#include "vol/base/json_document.h"

namespace vol {

namespace {

using nlohmann::json;

// Ranges of the numbers of a solid. Glyph coordinates span [-1,1]; a little beyond is allowed (the
// part outside is cut off), far beyond is a mistake.
struct Range {
    double lo, hi;
    std::string_view what;
};
constexpr Range kCoordinate{-10.0, 10.0, "a number in [-10, 10]"};
constexpr Range kRadius{1e-6, 10.0, "a positive number (1e-6 to 10)"};  // 1 / radius stays finite
constexpr Range kProfileRadius{0.0, 10.0, "a number in [0, 10]"};
constexpr Range kExponent{0.05, 10.0, "an exponent in [0.05, 10] (> 0; 1 is an ellipsoid)"};
constexpr Range kUnit{0.0, 1.0, "a number in [0, 1]"};

bool inRange(double v, const Range& r) { return std::isfinite(v) && v >= r.lo && v <= r.hi; }

std::string describe(const json& j) {
    switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case json::value_t::string: return quotedText(j.get<std::string>(), 60);
    case json::value_t::array: return fmt::format("an array of {}", j.size());
    case json::value_t::object: return "an object";
    default: return shownText(j.dump(), 60);
    }
}

// A JSON value with its position in the text and its field name for messages (materials[1].solid.radii).
struct Node {
    const json& j;
    const JsonPosition& pos;
    std::string field;
};

class Reader {
public:
    Reader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

    [[noreturn]] void fail(std::size_t offset, const std::string& field, const std::string& what) const {
        failAt(text_, file_, offset, field.empty() ? what : field + ": " + what);
    }
    [[noreturn]] void fail(const Node& n, const std::string& what) const { fail(n.pos.offset, n.field, what); }

    // Members of an object: every key must be one of `allowed`.
    void expectObject(const Node& n, std::initializer_list<std::string_view> allowed, std::string_view what) const {
        if (!n.j.is_object()) fail(n, fmt::format("expected {}, got {}", what, describe(n.j)));
        for (std::size_t k = 0; k < n.pos.keys.size(); ++k) {
            bool known = false;
            for (std::string_view a : allowed) known = known || a == n.pos.keys[k];
            if (!known) {
                std::string list;
                for (std::string_view a : allowed) list += (list.empty() ? "\"" : ", \"") + std::string(a) + "\"";
                fail(n.pos.keyOffsets[k], n.field, fmt::format("unknown key {}; expected {}", quotedText(n.pos.keys[k], 60), list));
            }
        }
    }
    std::optional<Node> member(const Node& n, std::string_view key) const {
        const JsonPosition* p = n.pos.member(key);
        if (!p) return std::nullopt;
        return Node{n.j.at(std::string(key)), *p, n.field.empty() ? std::string(key) : n.field + "." + std::string(key)};
    }
    Node required(const Node& n, std::string_view key, std::string_view what) const {
        auto m = member(n, key);
        if (!m) fail(n, fmt::format("missing \"{}\": expected {}", key, what));
        return *m;
    }
    Node element(const Node& n, std::size_t k) const { return Node{n.j[k], n.pos.children[k], fmt::format("{}[{}]", n.field, k)}; }
    void expectArray(const Node& n, std::size_t lo, std::size_t hi, std::string_view what) const {
        if (!n.j.is_array() || n.j.size() < lo || n.j.size() > hi) fail(n, fmt::format("expected {}, got {}", what, describe(n.j)));
    }

    double number(const Node& n, const Range& r) const {
        if (!n.j.is_number()) fail(n, fmt::format("expected {}, got {}", r.what, describe(n.j)));
        const double v = n.j.get<double>();
        if (!inRange(v, r)) fail(n, fmt::format("expected {}, got {}", r.what, shownText(n.j.dump(), 60)));
        return v;
    }
    std::string string(const Node& n, std::string_view what) const {
        if (!n.j.is_string()) fail(n, fmt::format("expected {}, got {}", what, describe(n.j)));
        return n.j.get<std::string>();
    }

    // A constant, or {"from": x, "to": y, "by": "shape" | "sand_height"}: both ends in range, so every
    // value between is too (the range is an interval and the param linear).
    Param param(const Node& n, const Range& r) const {
        if (n.j.is_number()) return Param::constant(number(n, r));
        if (!n.j.is_object())
            fail(n, fmt::format("expected {} or {{\"from\": ..., \"to\": ..., \"by\": \"shape\"}}, got {}", r.what, describe(n.j)));
        expectObject(n, {"from", "to", "by"}, "");
        Param p;
        p.from = number(required(n, "from", r.what), r);
        p.to = number(required(n, "to", r.what), r);
        const Node by = required(n, "by", "\"shape\" or \"sand_height\"");
        const std::string s = string(by, "\"shape\" or \"sand_height\"");
        const std::optional<Feature> f = parseFeature(s);
        if (f == Feature::Shape) p.by = Param::Driver::Shape;
        else if (f == Feature::SandHeight) p.by = Param::Driver::SandHeight;
        else fail(by, fmt::format("expected \"shape\" or \"sand_height\" (the features that change voxels), got {}", quotedText(s, 60)));
        return p;
    }
    std::array<Param, 3> triple(const Node& n, const Range& r) const {
        expectArray(n, 3, 3, fmt::format("an array of 3 numbers (a, b, c), each {}", r.what));
        return {param(element(n, 0), r), param(element(n, 1), r), param(element(n, 2), r)};
    }

    ShapeNode solid(const Node& n, int depth, std::size_t& nodes) const {
        if (depth > kMaxSolidDepth) fail(n, fmt::format("solids nested deeper than {}", kMaxSolidDepth));
        if (++nodes > kMaxSolidNodes) fail(n, fmt::format("more than {} solids in the file (the cost of voxelizing is bounded)", kMaxSolidNodes));
        constexpr std::string_view kTypes = "\"superquadric\", \"box\", \"revolution\", \"union\", \"intersection\" or \"difference\"";
        if (!n.j.is_object()) fail(n, fmt::format("expected a solid: an object with \"type\" {}, got {}", kTypes, describe(n.j)));
        const Node typeNode = required(n, "type", kTypes);
        const std::string type = string(typeNode, kTypes);
        ShapeNode s;
        if (type == "superquadric" || type == "box") {
            const bool sq = type == "superquadric";
            if (sq) expectObject(n, {"type", "radii", "centre", "exponents"}, "a superquadric");
            else expectObject(n, {"type", "radii", "centre"}, "a box");
            s.kind = sq ? ShapeNode::Kind::Superquadric : ShapeNode::Kind::Box;
            s.radii = triple(required(n, "radii", "an array of 3 radii (a, b, c)"), kRadius);
            if (auto c = member(n, "centre")) s.centre = triple(*c, kCoordinate);
            else s.centre = {Param::constant(0), Param::constant(0), Param::constant(0)};
            if (sq) {
                const Node e = required(n, "exponents", "[e_b, e_ac]: Barr's exponents along and around b");
                expectArray(e, 2, 2, "[e_b, e_ac]: 2 exponents, along b and around b");
                s.exponents = {param(element(e, 0), kExponent), param(element(e, 1), kExponent)};
            }
        } else if (type == "revolution") {
            expectObject(n, {"type", "profile"}, "a solid of revolution");
            s.kind = ShapeNode::Kind::Revolution;
            const Node profile = required(n, "profile", "an array of [b, radius] points");
            expectArray(profile, 2, kMaxProfilePoints, fmt::format("an array of 2 to {} [b, radius] points, b increasing", kMaxProfilePoints));
            for (std::size_t k = 0; k < profile.j.size(); ++k) {
                const Node pt = element(profile, k);
                expectArray(pt, 2, 2, "a point [b, radius]");
                s.profile.push_back({param(element(pt, 0), kCoordinate), param(element(pt, 1), kProfileRadius)});
                if (k == 0) continue;
                // b must not decrease for any value of the features: the difference is affine in each,
                // so checking the corners of [0,1]^2 is enough.
                for (float shape : {0.0f, 1.0f})
                    for (float sand : {0.0f, 1.0f}) {
                        const ShapeParams sp{.shape = shape, .sand = sand};
                        if (s.profile[k][0].at(sp) < s.profile[k - 1][0].at(sp))
                            fail(element(pt, 0), fmt::format("expected b at least that of the point before ({} < {} at shape {}, sand_height {})",
                                                              s.profile[k][0].at(sp), s.profile[k - 1][0].at(sp), shape, sand));
                    }
            }
        } else if (type == "union" || type == "intersection" || type == "difference") {
            expectObject(n, {"type", "of"}, "a combination of solids");
            s.kind = type == "union" ? ShapeNode::Kind::Union : type == "intersection" ? ShapeNode::Kind::Intersection : ShapeNode::Kind::Difference;
            const Node of = required(n, "of", "an array of solids");
            expectArray(of, 1, kMaxSolidNodes, type == "difference" ? "an array of solids: the first minus the others" : "an array of solids");
            for (std::size_t k = 0; k < of.j.size(); ++k) s.children.push_back(solid(element(of, k), depth + 1, nodes));
        } else {
            fail(typeNode, fmt::format("unknown solid type {}; expected {}", quotedText(type, 60), kTypes));
        }
        return s;
    }

    FileMaterial material(const Node& n, std::size_t& nodes) const {
        expectObject(n, {"name", "colour", "solid", "opacity", "textured"}, "a material: {\"name\": ..., \"colour\": ..., \"solid\": ...}");
        FileMaterial m;
        const Node name = required(n, "name", "the material's name");
        m.name = string(name, "the material's name");
        if (m.name.empty() || m.name.size() > kMaxGlyphNameBytes) fail(name, fmt::format("expected a name of 1 to {} bytes", kMaxGlyphNameBytes));
        // Shown in the legend, pick and the viewer: no control characters (a newline would forge a line).
        if (std::any_of(m.name.begin(), m.name.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7F; }))
            fail(name, fmt::format("expected a name without control characters, got {}", quotedText(m.name, 60)));
        constexpr std::string_view kColour = "two colour features such as [\"colour1\", \"colour2\"], or an [r, g, b] colour in [0,1]";
        const Node colour = required(n, "colour", kColour);
        expectArray(colour, 2, 3, kColour);
        if (colour.j.size() == 3) {
            m.fixedColour = {static_cast<float>(number(element(colour, 0), kUnit)), static_cast<float>(number(element(colour, 1), kUnit)),
                             static_cast<float>(number(element(colour, 2), kUnit))};
        } else {
            std::array<Feature, 2> fs{};
            for (std::size_t k = 0; k < 2; ++k) {
                const Node e = element(colour, k);
                const std::string s = string(e, "a colour feature");
                const std::optional<Feature> f = parseFeature(s);
                if (!f || index(*f) < index(Feature::Colour1) || index(*f) > index(Feature::FootColour2))
                    fail(e, fmt::format("expected a colour feature (colour1, colour2, sand_colour1, sand_colour2, head_colour1, "
                                        "head_colour2, foot_colour1, foot_colour2), got {}", quotedText(s, 60)));
                fs[k] = *f;
            }
            if (fs[0] == fs[1]) fail(element(colour, 1), "expected two different colour features");
            m.colourFeatures = fs;
        }
        if (auto o = member(n, "opacity")) m.opacity = static_cast<float>(number(*o, kUnit));
        if (auto t = member(n, "textured")) {
            if (!t->j.is_boolean()) fail(*t, fmt::format("expected true or false, got {}", describe(t->j)));
            m.textured = t->j.get<bool>();
        }
        m.solid = solid(required(n, "solid", "the material's solid"), 1, nodes);
        return m;
    }

    FileGlyphSpec glyph(const Node& root) const {
        expectObject(root, {"name", "description", "materials"}, "a glyph: {\"name\": ..., \"materials\": [...]}");
        FileGlyphSpec g;
        const Node name = required(root, "name", "the glyph type's name");
        g.name = string(name, "the glyph type's name");
        bool plain = !g.name.empty() && g.name.size() <= kMaxGlyphNameBytes;
        for (char ch : g.name) plain = plain && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-');
        if (!plain) fail(name, fmt::format("expected a name of 1 to {} letters, digits, '_' or '-', got {}", kMaxGlyphNameBytes, quotedText(g.name, 60)));
        if (auto d = member(root, "description")) {
            g.description = string(*d, "a description");
            if (g.description.size() > 200) fail(*d, "expected a description of at most 200 bytes");
        }
        const Node materials = required(root, "materials", "an array of materials");
        expectArray(materials, 1, kMaxMaterials, fmt::format("an array of 1 to {} materials (the palette's size)", kMaxMaterials));
        std::size_t nodes = 0;
        for (std::size_t k = 0; k < materials.j.size(); ++k) {
            g.materials.push_back(material(element(materials, k), nodes));
            for (std::size_t e = 0; e < k; ++e)
                if (g.materials[e].name == g.materials[k].name)
                    fail(*member(element(materials, k), "name"), fmt::format("material {} is named twice", quotedText(g.materials[k].name, 60)));
        }
        return g;
    }

private:
    std::string_view text_;
    const std::string& file_;
};

}  // namespace

FileGlyphSpec parseGlyphFile(std::string_view text, const std::string& fileName) {
    const Reader reader(text, fileName);
    if (text.size() > kMaxGlyphFileBytes) reader.fail(kMaxGlyphFileBytes, "", fmt::format("a glyph file may hold at most {} bytes", kMaxGlyphFileBytes));
    const JsonDocument doc = parseJsonDocument(text, fileName, kMaxGlyphJsonDepth);
    return reader.glyph(Node{doc.value, doc.positions, ""});
}

const GlyphType& loadGlyphFile(const std::string& path) {
    const std::string text = readSmallInputFile(path, "a glyph file", kMaxGlyphFileBytes);
    FileGlyphSpec spec = parseGlyphFile(text, path);
    if (spec.description.empty()) spec.description = "from the glyph file " + shownText(path, 200);
    // Which file defined each loaded type, for the message when a second file takes the same name.
    static std::mutex mutex;
    static std::map<std::string, std::string, std::less<>> loadedFrom;
    std::lock_guard lock(mutex);
    if (findGlyphType(spec.name)) {
        const auto file = loadedFrom.find(spec.name);
        std::size_t duplicate = 0;
        const JsonPosition positions = scanJsonPositions(text, duplicate);
        Reader(text, path).fail(positions.member("name") ? positions.member("name")->offset : 0, "name",
                                fmt::format("glyph type {} is defined already, {}; glyph types: {}", quotedText(spec.name, 60),
                                            file == loadedFrom.end() ? "a built-in type" : "by " + shownText(file->second, 200),
                                            glyphTypeNames()));
    }
    const std::string name = spec.name;
    const GlyphType& type = registerGlyphType(std::make_unique<FileGlyph>(std::move(spec)));
    loadedFrom.emplace(name, path);
    return type;
}

}  // namespace vol
