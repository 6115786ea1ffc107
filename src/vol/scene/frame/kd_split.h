#pragma once
// Sort-last rendering (DESIGN 12): the glyphs split among K parts by a k-d split of their centres,
// each part a box of space (the boxes tile all of it: the outer ones reach to infinity), so that the
// parts' pictures composite in visibility order, front to back, to the picture of the whole.
//
// A glyph whose bounding sphere crosses a split plane belongs to every part its sphere reaches; each
// part draws only what lies inside its box (FrameOptions::clip): the straddling glyph is cut along the
// plane and its halves are composited in order like everything else. Every rank computes the same
// split from the same scene, so nothing about it is sent between ranks.
#include <glm/vec3.hpp>
#include <limits>
#include <span>
#include <vector>

#include "vol/scene/camera/camera.h"

namespace vol {

/// A box of space, half open: lo <= p < hi on every axis; an infinite bound is no bound.
struct ClipBox {
    static constexpr float kInf = std::numeric_limits<float>::infinity();
    glm::vec3 lo{-kInf}, hi{kInf};

    bool contains(const glm::vec3& p) const {
        return p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x < hi.x && p.y < hi.y && p.z < hi.z;
    }
    /// Whether a sphere lies wholly inside (its glyph needs no clipping).
    bool containsSphere(const glm::vec3& c, float r) const {
        return c.x - r >= lo.x && c.y - r >= lo.y && c.z - r >= lo.z && c.x + r < hi.x && c.y + r < hi.y && c.z + r < hi.z;
    }
    bool operator==(const ClipBox&) const = default;
};

struct KdSplit {
    struct Node {
        int axis = 0;
        float split = 0;
        int low = 0, high = 0;  // >= 0: a node; < 0: part -1 - value
    };
    std::vector<ClipBox> boxes;               // per part
    std::vector<std::vector<std::size_t>> members;  // per part: glyph indices (ascending) whose sphere reaches its box
    std::vector<Node> nodes;                  // nodes[0] the root (none for one part)
    std::size_t straddling = 0;               // glyphs in two parts or more

    std::size_t parts() const { return boxes.size(); }
    /// The parts front to back as seen by the camera (perspective: from its eye; orthographic: along its view).
    std::vector<int> frontToBack(const Camera& camera) const;
};

/// The most parts a split makes.
inline constexpr int kMaxParts = 4096;

/// Splits glyphs (centres, bounding-sphere radii) into `parts` boxes holding about equal numbers of
/// centres: each node halves its parts (the low side floor(k/2) of k) along the longest side of its
/// centres' bounds, at the centre of that rank. Non-finite centres belong to no part.
/// @pre 1 <= parts <= kMaxParts, radii.size() == centres.size()
KdSplit splitGlyphs(std::span<const glm::vec3> centres, std::span<const float> radii, int parts);

}  // namespace vol
