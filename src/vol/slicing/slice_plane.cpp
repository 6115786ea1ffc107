#include "vol/slicing/slice_plane.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace vol {

float supportExtent(const glm::vec3& n) { return std::abs(n.x) + std::abs(n.y) + std::abs(n.z); }

std::vector<float> planeOffsets(const glm::vec3& n, int planes) {
    const float L = supportExtent(n);
    std::vector<float> t(static_cast<std::size_t>(std::max(planes, 0)));
    for (int i = 0; i < planes; ++i) t[i] = L - (2.0f * i + 1.0f) * L / static_cast<float>(planes);
    return t;
}

namespace {
// An orthonormal basis (u, w) of the plane perpendicular to n, chosen deterministically.
void planeBasis(const glm::vec3& n, glm::vec3& u, glm::vec3& w) {
    const glm::vec3 a = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z) ? glm::vec3(1, 0, 0)
                        : std::abs(n.y) <= std::abs(n.z)                                  ? glm::vec3(0, 1, 0)
                                                                                          : glm::vec3(0, 0, 1);
    u = glm::normalize(glm::cross(n, a));
    w = glm::cross(n, u);
}
}  // namespace

SlicePolygon cutCube(const glm::vec3& n, float t) {
    SlicePolygon poly;
    poly.offset = t;
    // The 12 edges of [-1,1]^3: along axis e, the other two coordinates at +-1.
    glm::vec3 pts[12];
    int count = 0;
    for (int e = 0; e < 3; ++e) {
        const int p = (e + 1) % 3, q = (e + 2) % 3;
        for (int sp = -1; sp <= 1; sp += 2)
            for (int sq = -1; sq <= 1; sq += 2) {
                const float ne = n[e];
                const float rest = n[p] * sp + n[q] * sq;
                if (std::abs(ne) < 1e-9f) continue;  // edge parallel to the plane
                const float x = (t - rest) / ne;
                if (x < -1.0f || x > 1.0f) continue;
                glm::vec3 v;
                v[e] = x;
                v[p] = static_cast<float>(sp);
                v[q] = static_cast<float>(sq);
                // A plane through a cube vertex meets three edges there: keep one copy.
                bool dup = false;
                for (int m = 0; m < count && !dup; ++m) dup = glm::dot(pts[m] - v, pts[m] - v) < 1e-10f;
                if (!dup) pts[count++] = v;
            }
    }
    if (count < 3) return poly;
    glm::vec3 centre(0);
    for (int m = 0; m < count; ++m) centre += pts[m];
    centre /= static_cast<float>(count);
    glm::vec3 u, w;
    planeBasis(n, u, w);
    std::sort(pts, pts + count, [&](const glm::vec3& x, const glm::vec3& y) {
        return std::atan2(glm::dot(x - centre, w), glm::dot(x - centre, u)) <
               std::atan2(glm::dot(y - centre, w), glm::dot(y - centre, u));
    });
    poly.count = std::min(count, 6);
    float u0 = 1e30f, u1 = -1e30f, w0 = 1e30f, w1 = -1e30f;
    for (int m = 0; m < poly.count; ++m) {
        poly.vertices[m] = pts[m];
        const float pu = glm::dot(pts[m], u), pw = glm::dot(pts[m], w);
        u0 = std::min(u0, pu), u1 = std::max(u1, pu), w0 = std::min(w0, pw), w1 = std::max(w1, pw);
    }
    poly.origin = n * t + u * u0 + w * w0;
    poly.axisX = u * (u1 - u0);
    poly.axisY = w * (w1 - w0);
    return poly;
}

glm::vec3 texelCentre(const SlicePolygon& p, int x, int y, int s) {
    const glm::vec3 vx = p.axisX / (2.0f * s), vy = p.axisY / (2.0f * s);  // eq 10.7, 10.8
    return (2.0f * (x + 1) - 1.0f) * vx + (2.0f * (y + 1) - 1.0f) * vy + p.origin;  // eq 10.9
}

namespace {
// Area of a planar convex polygon (glyph units^2).
float convexArea(const glm::vec3* v, int count) {
    glm::vec3 sum(0);
    for (int m = 0; m < count; ++m) sum += glm::cross(v[m], v[(m + 1) % count]);
    return 0.5f * glm::length(sum);
}
}  // namespace

float polygonArea(const SlicePolygon& p) { return convexArea(p.vertices.data(), p.count); }

SliceFootprint footprint(const SlicePolygon& p, const TexelBounds& b, int s) {
    SliceFootprint out;
    if (p.count < 3 || b.empty()) return out;
    // Texel (x, y) covers [x, x+1] x [y, y+1] of the texture rectangle [0, s]^2, whose axes are orthogonal.
    constexpr float m = 0.25f;
    const float fs = static_cast<float>(s);
    const float u0 = std::max(0.0f, static_cast<float>(b.minX) - m) / fs, u1 = std::min(fs, static_cast<float>(b.maxX) + 1 + m) / fs;
    const float v0 = std::max(0.0f, static_cast<float>(b.minY) - m) / fs, v1 = std::min(fs, static_cast<float>(b.maxY) + 1 + m) / fs;
    out.count = 4;
    out.vertices = {p.origin + p.axisX * u0 + p.axisY * v0, p.origin + p.axisX * u1 + p.axisY * v0,
                    p.origin + p.axisX * u1 + p.axisY * v1, p.origin + p.axisX * u0 + p.axisY * v1};
    return out;
}

float footprintArea(const SliceFootprint& f) { return convexArea(f.vertices.data(), f.count); }

}  // namespace vol
