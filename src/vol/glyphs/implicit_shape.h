#pragma once
// Implicit solids in unit glyph coordinates (a, b, c) in [-1,1]^3, b up (DESIGN 3): the shapes a glyph
// file describes (glyph_file.h). A solid is a tree of primitives (superquadric, solid of revolution
// about b, box) joined by union, intersection and difference. Every number in it is a Param: a
// constant, or a linear function of one shape feature, so the shape and sand_height features morph it.
#include <array>
#include <cstdint>
#include <cstddef>
#include <vector>

#include "vol/glyphs/glyph_type.h"

namespace vol {

/// A number of the shape: `from` when its driver is 0 (or always, for a constant), `to` when it is 1,
/// linear in between.
struct Param {
    enum class Driver : std::uint8_t { Constant, Shape, SandHeight };
    double from = 0.0;
    double to = 0.0;
    Driver by = Driver::Constant;

    double at(const ShapeParams& p) const {
        const double t = by == Driver::Shape ? p.shape : by == Driver::SandHeight ? p.sand : 0.0;
        return by == Driver::Constant ? from : from + (to - from) * t;
    }
    static Param constant(double v) { return {.from = v, .to = v, .by = Driver::Constant}; }
};

struct ShapeNode {
    enum class Kind : std::uint8_t { Superquadric, Revolution, Box, Union, Intersection, Difference };
    Kind kind = Kind::Box;
    std::array<Param, 3> centre{};             // superquadric, box: centre (a, b, c)
    std::array<Param, 3> radii{};              // superquadric: semi-axes; box: half extents (> 0)
    std::array<Param, 2> exponents{};          // superquadric (Barr): [along b, around b] (> 0); 1 = ellipsoid
    std::vector<std::array<Param, 2>> profile; // revolution about b: (b, radius) points, b increasing
    std::vector<ShapeNode> children;           // union, intersection: all; difference: first minus the rest
};

/// A solid with every Param evaluated at one resolution, ready to test voxels against (one per
/// voxelization). Each primitive's inside test is separable per axis, so it keeps per-axis tables over
/// the d voxel centres and a voxel test costs a few lookups: voxelizing costs O(nodes * d^3) cheap steps
/// plus O(nodes * d) calls of pow().
class ResolvedShape {
public:
    ResolvedShape(const ShapeNode& root, const ShapeParams& params, int d);
    /// Whether the centre of voxel (i, j, k) lies inside (LabelVolume's voxel centres).
    bool contains(int i, int j, int k) const { return contains(0, i, j, k); }

private:
    struct Node {
        ShapeNode::Kind kind;
        double ratio = 1.0;                  // superquadric: e_ac / e_b
        std::uint32_t table = 0;             // primitives: first of their 3 d entries in tables_ (a, b, c)
        std::uint32_t first = 0, count = 0;  // combinators: children in kids_
    };
    std::uint32_t add(const ShapeNode& n, const ShapeParams& params);
    bool contains(std::uint32_t node, int i, int j, int k) const;

    int d_;
    std::vector<Node> nodes_;
    std::vector<std::uint32_t> kids_;
    // Per primitive and axis, over the voxel centres. Box: 1 inside the slab, else 0. Superquadric:
    // |t|^(2/e) of the centred, scaled coordinate t (HUGE_VAL outside the bounding slab). Revolution:
    // a: a^2, b: r(b)^2 (-1 outside [b_first, b_last]), c: c^2.
    std::vector<double> tables_;
};

/// Number of nodes in the tree (for the cost bound of glyph files).
std::size_t nodeCount(const ShapeNode& root);

}  // namespace vol
