#include "vol/scene/frame/kd_split.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

#include "vol/base/assert.h"

namespace vol {

namespace {

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

struct Builder {
    std::span<const glm::vec3> centres;
    KdSplit& out;

    // Returns the node (>= 0) or leaf (-1 - part) for `parts` parts of the glyphs in [first, last) of ids.
    int build(std::vector<std::uint32_t>& ids, std::size_t first, std::size_t last, int parts, ClipBox box) {
        if (parts == 1) {
            out.boxes.push_back(box);
            return -static_cast<int>(out.boxes.size());
        }
        glm::vec3 lo(ClipBox::kInf), hi(-ClipBox::kInf);
        for (std::size_t i = first; i < last; ++i) lo = glm::min(lo, centres[ids[i]]), hi = glm::max(hi, centres[ids[i]]);
        const int lowParts = parts / 2;
        int axis = 0;
        float split = 0.0f;
        std::size_t mid = first;
        if (first < last) {
            const glm::vec3 side = hi - lo;
            axis = side.x >= side.y && side.x >= side.z ? 0 : side.y >= side.z ? 1 : 2;
            const std::size_t rank = first + (last - first) * static_cast<std::size_t>(lowParts) / static_cast<std::size_t>(parts);
            auto less = [&](std::uint32_t a, std::uint32_t b) { return centres[a][axis] < centres[b][axis]; };
            std::nth_element(ids.begin() + static_cast<std::ptrdiff_t>(first), ids.begin() + static_cast<std::ptrdiff_t>(rank),
                             ids.begin() + static_cast<std::ptrdiff_t>(last), less);
            split = rank < last ? centres[ids[rank]][axis] : hi[axis];
            mid = static_cast<std::size_t>(std::partition(ids.begin() + static_cast<std::ptrdiff_t>(first), ids.begin() + static_cast<std::ptrdiff_t>(last),
                                                          [&](std::uint32_t g) { return centres[g][axis] < split; }) -
                                           ids.begin());
        } else {
            // No glyphs here: halve the box where it is finite (any plane inside it will do).
            const float a = box.lo[0], b = box.hi[0];
            split = std::isfinite(a) && std::isfinite(b) ? 0.5f * (a + b) : std::isfinite(a) ? a + 1.0f : std::isfinite(b) ? b - 1.0f : 0.0f;
        }
        const int node = static_cast<int>(out.nodes.size());
        out.nodes.push_back({.axis = axis, .split = split});
        ClipBox lowBox = box, highBox = box;
        lowBox.hi[axis] = split;
        highBox.lo[axis] = split;
        const int low = build(ids, first, mid, lowParts, lowBox);
        const int high = build(ids, mid, last, parts - lowParts, highBox);
        out.nodes[static_cast<std::size_t>(node)].low = low;
        out.nodes[static_cast<std::size_t>(node)].high = high;
        return node;
    }
};

}  // namespace

KdSplit splitGlyphs(std::span<const glm::vec3> centres, std::span<const float> radii, int parts) {
    VOL_ASSERT(parts >= 1 && parts <= kMaxParts, "splitGlyphs: 1 to kMaxParts parts");
    VOL_ASSERT(radii.size() == centres.size(), "splitGlyphs: one radius per centre");
    KdSplit s;
    std::vector<std::uint32_t> ids;
    ids.reserve(centres.size());
    for (std::size_t i = 0; i < centres.size(); ++i)
        if (finite(centres[i]) && std::isfinite(radii[i])) ids.push_back(static_cast<std::uint32_t>(i));
    Builder{centres, s}.build(ids, 0, ids.size(), parts, ClipBox{});
    s.members.resize(s.boxes.size());
    // Each glyph into every part its sphere reaches (a sphere touching a plane from below reaches the high side too).
    std::vector<int> stack;
    for (std::uint32_t g : ids) {
        const glm::vec3 c = centres[g];
        const float r = std::abs(radii[g]);
        stack.assign(1, s.nodes.empty() ? -1 : 0);
        int parts = 0;
        while (!stack.empty()) {
            const int at = stack.back();
            stack.pop_back();
            if (at < 0) {
                s.members[static_cast<std::size_t>(-1 - at)].push_back(g);
                ++parts;
                continue;
            }
            const KdSplit::Node& n = s.nodes[static_cast<std::size_t>(at)];
            if (c[n.axis] + r >= n.split) stack.push_back(n.high);
            if (c[n.axis] - r < n.split) stack.push_back(n.low);
        }
        s.straddling += parts > 1;
    }
    for (auto& m : s.members) std::sort(m.begin(), m.end());
    return s;
}

std::vector<int> KdSplit::frontToBack(const Camera& camera) const {
    std::vector<int> order;
    if (nodes.empty()) {
        if (!boxes.empty()) order.push_back(0);
        return order;
    }
    const bool ortho = camera.projection == Projection::Orthographic;
    const glm::vec3 eye = camera.eye(), fwd = camera.forward();
    std::vector<int> stack{0};
    while (!stack.empty()) {
        const int at = stack.back();
        stack.pop_back();
        if (at < 0) {
            order.push_back(-1 - at);
            continue;
        }
        const Node& n = nodes[static_cast<std::size_t>(at)];
        const bool lowNear = ortho ? fwd[n.axis] > 0.0f : eye[n.axis] < n.split;
        // the far side is pushed first, so the near side is taken first
        stack.push_back(lowNear ? n.high : n.low);
        stack.push_back(lowNear ? n.low : n.high);
    }
    return order;
}

}  // namespace vol
