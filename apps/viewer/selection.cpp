#include "selection.h"

#include <fmt/format.h>

#include "vol/scene/cluster/clusters.h"

namespace vol::viewer {

void Selection::describe(const Scene& scene, const Table& table, const Mapping& mapping) {
    detail_.clear();
    if (!glyph_) return;
    const GlyphInstance& g = scene.glyphs[*glyph_];
    if (const ClusterGroup* group = scene.clusters ? scene.clusters->groupOfShell(*glyph_) : nullptr) {
        detail_ = fmt::format("cluster glyph ({}; {})\n", scene.type->name(), scene.clusters->method);
        for (const std::string& line : describeGroup(summarizeGroup(*group, scene, table))) detail_ += line + "\n";
        return;
    }
    detail_ = fmt::format("record {} ({} glyph)\n", g.record, scene.type->name());
    for (const Column& c : table.columns())
        detail_ += fmt::format("  {} = {}\n", c.name, c.isMissing(g.record) ? std::string("(missing)") : c.rawText(g.record));
    detail_ += "mapping:\n";
    for (const std::string& line : describeMapping(mapping, table)) detail_ += "  " + line + "\n";
}

std::vector<LineSegment> Selection::box(const Scene& scene) const {
    std::vector<LineSegment> out;
    if (!glyph_) return out;
    const Placement p = placeGlyph(scene.glyphs[*glyph_], scene.prefs);
    const glm::vec3 colour(1.0f, 1.0f, 0.2f);
    for (int a = 0; a < 3; ++a)
        for (int i = 0; i < 4; ++i) {
            glm::vec3 u(0), v(0);
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            u[a] = -1.1f, v[a] = 1.1f;
            u[b] = v[b] = (i & 1) ? 1.1f : -1.1f;
            u[c] = v[c] = (i & 2) ? 1.1f : -1.1f;
            out.push_back({.a = p.toWorld(u), .b = p.toWorld(v), .intensity = 1.0f, .alpha = 1.0f, .colour = colour, .over = true});
        }
    return out;
}

}  // namespace vol::viewer
