#include "vol/glyphs/implicit_shape.h"

#include <algorithm>
#include <cmath>

#include "vol/volume/label_volume.h"

namespace vol {

std::size_t nodeCount(const ShapeNode& root) {
    std::size_t n = 1;
    for (const ShapeNode& c : root.children) n += nodeCount(c);
    return n;
}

namespace {

// Radius of a profile (b, r points, b non-decreasing) at height b, or -1 outside its b range. Where
// points share a b (a step), the segment after them is used.
double profileRadius(const std::vector<std::array<double, 2>>& pts, double b) {
    if (b < pts.front()[0] || b > pts.back()[0]) return -1.0;
    auto hi = std::upper_bound(pts.begin(), pts.end(), b, [](double v, const std::array<double, 2>& q) { return v < q[0]; });
    if (hi == pts.end()) hi = pts.end() - 1;  // b equals the last point's b
    if (hi == pts.begin()) hi = pts.begin() + 1;
    const auto& p0 = *(hi - 1);
    const auto& p1 = *hi;
    const double span = p1[0] - p0[0];
    return span > 0.0 ? p0[1] + (p1[1] - p0[1]) * (b - p0[0]) / span : std::max(p0[1], p1[1]);
}

}  // namespace

ResolvedShape::ResolvedShape(const ShapeNode& root, const ShapeParams& params, int d) : d_(d) { add(root, params); }

std::uint32_t ResolvedShape::add(const ShapeNode& n, const ShapeParams& params) {
    const auto at = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{.kind = n.kind});
    Node node = nodes_.back();
    const int d = d_;
    auto axisTable = [&](auto value) {  // value(axis, coordinate) for the 3 axes over the d centres
        node.table = static_cast<std::uint32_t>(tables_.size());
        for (int axis = 0; axis < 3; ++axis)
            for (int i = 0; i < d; ++i) tables_.push_back(value(axis, voxelCentre(i, d)));
    };
    switch (n.kind) {
    case ShapeNode::Kind::Box: {
        double c[3], r[3];
        for (int k = 0; k < 3; ++k) c[k] = n.centre[k].at(params), r[k] = n.radii[k].at(params);
        axisTable([&](int axis, double x) { return std::abs(x - c[axis]) <= r[axis] ? 1.0 : 0.0; });
        break;
    }
    case ShapeNode::Kind::Superquadric: {
        // Barr's inside-outside function with b as the polar axis:
        // (|a'|^(2/e_ac) + |c'|^(2/e_ac))^(e_ac/e_b) + |b'|^(2/e_b) <= 1, primes: centred and scaled.
        double c[3], inv[3];
        for (int k = 0; k < 3; ++k) c[k] = n.centre[k].at(params), inv[k] = 1.0 / n.radii[k].at(params);  // radii > 0 (parser)
        const double eb = n.exponents[0].at(params), eac = n.exponents[1].at(params);
        node.ratio = eac / eb;
        axisTable([&](int axis, double x) {
            const double t = std::abs((x - c[axis]) * inv[axis]);
            if (t > 1.0) return HUGE_VAL;  // outside the bounding box: each term alone exceeds 1
            const double p = 2.0 / (axis == 1 ? eb : eac);
            return p == 2.0 ? t * t : std::pow(t, p);
        });
        break;
    }
    case ShapeNode::Kind::Revolution: {
        std::vector<std::array<double, 2>> pts;
        for (const auto& p : n.profile) pts.push_back({p[0].at(params), std::max(0.0, p[1].at(params))});
        axisTable([&](int axis, double x) {
            if (axis != 1) return x * x;
            const double r = profileRadius(pts, x);
            return r < 0.0 ? -1.0 : r * r;
        });
        break;
    }
    default: {
        // Children are added after the parent, so their indices go to kids_ once they are known.
        std::vector<std::uint32_t> kids;
        for (const ShapeNode& c : n.children) kids.push_back(add(c, params));
        node.first = static_cast<std::uint32_t>(kids_.size());
        node.count = static_cast<std::uint32_t>(kids.size());
        kids_.insert(kids_.end(), kids.begin(), kids.end());
        break;
    }
    }
    nodes_[at] = node;
    return at;
}

bool ResolvedShape::contains(std::uint32_t index, int i, int j, int k) const {
    const Node& n = nodes_[index];
    const double* t = tables_.data() + n.table;
    const double ta = t[i], tb = t[d_ + j], tc = t[2 * d_ + k];
    switch (n.kind) {
    case ShapeNode::Kind::Box: return ta != 0.0 && tb != 0.0 && tc != 0.0;
    case ShapeNode::Kind::Superquadric: {
        if (tb > 1.0 || ta > 1.0 || tc > 1.0) return false;
        const double ac = ta + tc;
        return (n.ratio == 1.0 ? ac : std::pow(ac, n.ratio)) + tb <= 1.0;
    }
    case ShapeNode::Kind::Revolution: return tb >= 0.0 && ta + tc <= tb;
    case ShapeNode::Kind::Union:
        for (std::uint32_t m = 0; m < n.count; ++m)
            if (contains(kids_[n.first + m], i, j, k)) return true;
        return false;
    case ShapeNode::Kind::Intersection:
        for (std::uint32_t m = 0; m < n.count; ++m)
            if (!contains(kids_[n.first + m], i, j, k)) return false;
        return n.count > 0;
    case ShapeNode::Kind::Difference:
        if (n.count == 0 || !contains(kids_[n.first], i, j, k)) return false;
        for (std::uint32_t m = 1; m < n.count; ++m)
            if (contains(kids_[n.first + m], i, j, k)) return false;
        return true;
    }
    return false;
}

}  // namespace vol
