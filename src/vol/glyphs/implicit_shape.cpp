#include "vol/glyphs/implicit_shape.h"

#include <algorithm>
#include <cmath>

namespace vol {

std::size_t nodeCount(const ShapeNode& root) {
    std::size_t n = 1;
    for (const ShapeNode& c : root.children) n += nodeCount(c);
    return n;
}

ResolvedShape::ResolvedShape(const ShapeNode& root, const ShapeParams& params) { add(root, params); }

std::uint32_t ResolvedShape::add(const ShapeNode& n, const ShapeParams& params) {
    const auto at = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{.kind = n.kind, .lo = {}, .hi = {}, .centre = {}, .inv = {}, .p2b = 0, .p2ac = 0, .ratio = 0});
    Node node = nodes_.back();
    switch (n.kind) {
    case ShapeNode::Kind::Superquadric:
    case ShapeNode::Kind::Box:
        for (int k = 0; k < 3; ++k) {
            const double c = n.centre[k].at(params), r = n.radii[k].at(params);
            node.centre[k] = c;
            node.inv[k] = 1.0 / r;  // r > 0: the parser checks both ends of every driven radius
            node.lo[k] = c - r;
            node.hi[k] = c + r;
        }
        if (n.kind == ShapeNode::Kind::Superquadric) {
            const double eb = n.exponents[0].at(params), eac = n.exponents[1].at(params);
            node.p2b = 2.0 / eb;
            node.p2ac = 2.0 / eac;
            node.ratio = eac / eb;
        }
        break;
    case ShapeNode::Kind::Revolution: {
        node.first = static_cast<std::uint32_t>(points_.size());
        node.count = static_cast<std::uint32_t>(n.profile.size());
        double rmax = 0.0;
        for (const auto& p : n.profile) {
            points_.push_back({p[0].at(params), std::max(0.0, p[1].at(params))});
            rmax = std::max(rmax, points_.back()[1]);
        }
        node.lo[0] = node.lo[2] = -rmax;
        node.hi[0] = node.hi[2] = rmax;
        node.lo[1] = points_[node.first][0];
        node.hi[1] = points_.back()[0];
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

bool ResolvedShape::contains(std::uint32_t index, double a, double b, double c) const {
    const Node& n = nodes_[index];
    const double p[3] = {a, b, c};
    auto inBox = [&] {
        for (int k = 0; k < 3; ++k)
            if (p[k] < n.lo[k] || p[k] > n.hi[k]) return false;
        return true;
    };
    switch (n.kind) {
    case ShapeNode::Kind::Box: return inBox();
    case ShapeNode::Kind::Superquadric: {
        if (!inBox()) return false;
        // Barr's inside-outside function with b as the polar axis:
        // (|a'|^(2/e_ac) + |c'|^(2/e_ac))^(e_ac/e_b) + |b'|^(2/e_b) <= 1, primes: centred and scaled.
        const double u = std::abs((a - n.centre[0]) * n.inv[0]), v = std::abs((b - n.centre[1]) * n.inv[1]),
                     w = std::abs((c - n.centre[2]) * n.inv[2]);
        const double ac = std::pow(std::pow(u, n.p2ac) + std::pow(w, n.p2ac), n.ratio);
        return ac + std::pow(v, n.p2b) <= 1.0;
    }
    case ShapeNode::Kind::Revolution: {
        if (!inBox()) return false;
        const auto begin = points_.begin() + n.first, end = begin + n.count;
        // The segment [p0, p1] with p0.b <= b <= p1.b (the first such one where points share a b).
        auto hi = std::upper_bound(begin, end, b, [](double v, const std::array<double, 2>& q) { return v < q[0]; });
        if (hi == end) hi = end - 1;  // b equals the last point's b
        if (hi == begin) hi = begin + 1;
        const auto& p0 = *(hi - 1);
        const auto& p1 = *hi;
        const double span = p1[0] - p0[0];
        const double r = span > 0.0 ? p0[1] + (p1[1] - p0[1]) * (b - p0[0]) / span : std::max(p0[1], p1[1]);
        return a * a + c * c <= r * r;
    }
    case ShapeNode::Kind::Union:
        for (std::uint32_t k = 0; k < n.count; ++k)
            if (contains(kids_[n.first + k], a, b, c)) return true;
        return false;
    case ShapeNode::Kind::Intersection:
        for (std::uint32_t k = 0; k < n.count; ++k)
            if (!contains(kids_[n.first + k], a, b, c)) return false;
        return n.count > 0;
    case ShapeNode::Kind::Difference:
        if (n.count == 0 || !contains(kids_[n.first], a, b, c)) return false;
        for (std::uint32_t k = 1; k < n.count; ++k)
            if (contains(kids_[n.first + k], a, b, c)) return false;
        return true;
    }
    return false;
}

}  // namespace vol
