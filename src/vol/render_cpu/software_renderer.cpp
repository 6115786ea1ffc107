#include "vol/render_cpu/software_renderer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <numeric>

#include "vol/render_cpu/overlay.h"

namespace vol {

namespace {

constexpr float kReferenceSpacing = 2.0f / 16.0f;  // opacity is calibrated for 16 planes across the cube
constexpr int kBand = 8;                             // rows per parallel band

// A ray whose origin and (unnormalized) direction are affine in the pixel position.
struct AffineRay {
    glm::vec3 o0, ox, oy;  // origin at pixel (0,0) centre, per +1 x, per +1 y
    glm::vec3 r0, rx, ry;
};

AffineRay cameraRays(const Camera& cam, int width, int height) {
    const float inv = 1.0f / (0.5f * static_cast<float>(height));
    const glm::vec3 right = cam.right(), up = cam.up(), fwd = cam.forward();
    const float sx0 = (0.5f - 0.5f * width) * inv, sy0 = (0.5f * height - 0.5f) * inv;
    AffineRay a{};
    if (cam.projection == Projection::Orthographic) {
        const float h = cam.halfHeight();
        a.o0 = cam.target + right * (sx0 * h) + up * (sy0 * h) - fwd * cam.distance;
        a.ox = right * (inv * h);
        a.oy = -up * (inv * h);
        a.r0 = fwd;
    } else {
        const float t = std::tan(0.5f * cam.fovY * 3.14159265f / 180.0f) / cam.zoom;
        a.o0 = cam.eye();
        a.r0 = fwd + right * (sx0 * t) + up * (sy0 * t);
        a.rx = right * (inv * t);
        a.ry = -up * (inv * t);
    }
    return a;
}

AffineRay toGlyph(const AffineRay& w, const Placement& p) {
    return {p.toGlyph(w.o0), p.directionToGlyph(w.ox), p.directionToGlyph(w.oy),
            p.directionToGlyph(w.r0), p.directionToGlyph(w.rx), p.directionToGlyph(w.ry)};
}

float hash01(int x, int y, int z) {
    std::uint32_t h = static_cast<std::uint32_t>(x) * 73856093u ^ static_cast<std::uint32_t>(y) * 19349663u ^
                      static_cast<std::uint32_t>(z) * 83492791u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return static_cast<float>(h & 0xFFFF) / 65535.0f;
}

struct GlyphDraw {
    const SliceStack* stack = nullptr;
    bool reversed = false;
    Placement placement;
    AffineRay ray;
    Palette palette;
    std::array<float, kMaxMaterials + 1> sliceAlpha{};  // opacity per slice at full coverage
    float alphaExponent = 1.0f;
    float specular = 0.0f;
    float texture = 0.0f;
    std::array<bool, kMaxMaterials + 1> textured{};
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // screen bounding box (inclusive)
};

struct Frame {
    int width, height;
    std::vector<glm::vec4> pixels;  // premultiplied RGBA
};

// Draws slice `polyIndex` of the glyph's stack: the pixels of its footprint (slice_plane.h), each
// sampling the polygon's texture.
void drawPolygon(Frame& f, const GlyphDraw& g, const SlicePolygon& poly, const SliceFootprint& shape, std::size_t polyIndex,
                 const Camera& cam, int rowBegin, int rowEnd, const ScenePreferences& prefs,
                 const std::array<float, 256>& specTable) {
    const SliceStack& st = *g.stack;
    if (shape.count < 3) return;  // no occupied texel
    // Project the vertices.
    std::array<glm::vec2, SliceFootprint::kMaxVertices> v;
    float minX = 1e30f, maxX = -1e30f, minY = 1e30f, maxY = -1e30f;
    for (int m = 0; m < shape.count; ++m) {
        const glm::vec3 s = cam.project(g.placement.toWorld(shape.vertices[m]), f.width, f.height);
        v[m] = {s.x, s.y};
        minX = std::min(minX, s.x), maxX = std::max(maxX, s.x), minY = std::min(minY, s.y), maxY = std::max(maxY, s.y);
    }
    const int x0 = std::max(0, static_cast<int>(std::floor(minX))), x1 = std::min(f.width - 1, static_cast<int>(std::ceil(maxX)));
    const int y0 = std::max(rowBegin, static_cast<int>(std::floor(minY))), y1 = std::min(rowEnd - 1, static_cast<int>(std::ceil(maxY)));
    if (x0 > x1 || y0 > y1) return;
    float area = 0;
    for (int m = 0; m < shape.count; ++m) {
        const glm::vec2 a = v[m], b = v[(m + 1) % shape.count];
        area += a.x * b.y - b.x * a.y;
    }
    const float orient = area >= 0 ? 1.0f : -1.0f;
    const glm::vec3 n = st.direction;
    const int s = st.textureSize;
    const float invAx = static_cast<float>(s) / glm::dot(poly.axisX, poly.axisX);
    const float invAy = static_cast<float>(s) / glm::dot(poly.axisY, poly.axisY);
    const bool lambert = st.shading == Shading::Lambert;
    const bool graded = st.shading == Shading::DepthGrading;
    // The plane point seen through pixel (x, y): exact per pixel; affine in (x, y) when orthographic.
    auto planePoint = [&](float x, float y) {
        const glm::vec3 o = g.ray.o0 + g.ray.ox * x + g.ray.oy * y;
        const glm::vec3 r = g.ray.r0 + g.ray.rx * x + g.ray.ry * y;
        const float denom = glm::dot(n, r);
        return o + r * ((poly.offset - glm::dot(n, o)) / denom);
    };
    if (std::abs(glm::dot(n, g.ray.r0)) < 1e-9f && cam.projection == Projection::Orthographic) return;  // edge-on
    const bool affine = cam.projection == Projection::Orthographic;
    glm::vec3 p00(0), pdx(0), pdy(0);
    if (affine) {
        p00 = planePoint(0, 0);
        pdx = planePoint(1, 0) - p00;
        pdy = planePoint(0, 1) - p00;
    }
    for (int y = y0; y <= y1; ++y) {
        const float py = static_cast<float>(y) + 0.5f;
        // The span of pixel centres inside the convex polygon on this row.
        float lo = static_cast<float>(x0), hi = static_cast<float>(x1) + 1.0f;
        for (int m = 0; m < shape.count; ++m) {
            const glm::vec2 a = v[m], b = v[(m + 1) % shape.count];
            // orient * ((b.x - a.x) (py - a.y) - (b.y - a.y) (px - a.x)) >= 0, linear in px
            const float k = -orient * (b.y - a.y), c = orient * ((b.x - a.x) * (py - a.y) + (b.y - a.y) * a.x);
            if (k > 0) lo = std::max(lo, -c / k);
            else if (k < 0) hi = std::min(hi, -c / k);
            else if (c < 0) lo = hi;
        }
        const int xs = std::max(x0, static_cast<int>(std::ceil(lo - 0.5f)));
        const int xe = std::min(x1, static_cast<int>(std::floor(hi - 0.5f)));
        glm::vec4* dstRow = &f.pixels[static_cast<std::size_t>(y) * f.width];
        for (int x = xs; x <= xe; ++x) {
            const glm::vec3 p = affine ? p00 + pdx * static_cast<float>(x) + pdy * static_cast<float>(y)
                                       : planePoint(static_cast<float>(x), static_cast<float>(y));
            const glm::vec3 rel = p - poly.origin;
            const int tx = std::clamp(static_cast<int>(glm::dot(rel, poly.axisX) * invAx), 0, s - 1);
            const int ty = std::clamp(static_cast<int>(glm::dot(rel, poly.axisY) * invAy), 0, s - 1);
            const SliceTexel& t = st.texel(polyIndex, tx, ty);
            if (t.material == 0) continue;
            const Rgba& c = g.palette[t.material];
            float alpha = g.sliceAlpha[t.material];
            if (t.coverage != 255) alpha = 1.0f - std::pow(1.0f - c.a * t.coverage / 255.0f, g.alphaExponent);
            if (alpha <= 0.0f) continue;
            float light = 1.0f;
            if (lambert) light = prefs.ambient + (1.0f - prefs.ambient) * t.intensity / 255.0f + g.specular * specTable[t.intensity];
            else if (graded) light = 0.35f + 0.65f * t.intensity / 255.0f;
            if (g.texture > 0.0f && g.textured[t.material]) {
                const float cells = 4.0f + 28.0f * g.texture;
                light *= 1.0f - 0.6f * g.texture *
                                    hash01(static_cast<int>(std::floor(p.x * cells)), static_cast<int>(std::floor(p.y * cells)),
                                           static_cast<int>(std::floor(p.z * cells)));
            }
            glm::vec4& dst = dstRow[x];
            const glm::vec3 rgb = glm::min(glm::vec3(c.r, c.g, c.b) * light, glm::vec3(1.0f));
            dst = glm::vec4(rgb * alpha, alpha) + dst * (1.0f - alpha);
        }
    }
}

}  // namespace

std::vector<std::size_t> backToFront(const Scene& scene, const Camera& camera, std::span<const std::size_t> subset) {
    std::vector<std::size_t> order;
    if (subset.empty()) {
        order.resize(scene.glyphs.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
    } else {
        order.assign(subset.begin(), subset.end());
    }
    const glm::vec3 eye = camera.eye(), fwd = camera.forward();
    std::vector<float> depth(scene.glyphs.size());
    for (std::size_t g : order) {
        const glm::vec3 c(scene.glyphs[g][Feature::X], scene.glyphs[g][Feature::Y], scene.glyphs[g][Feature::Z]);
        depth[g] = camera.projection == Projection::Orthographic ? glm::dot(c - eye, fwd) : glm::length(c - eye);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
    return order;
}

RgbaImage renderCpu(const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height,
                    const CpuRenderOptions& options) {
    Frame frame{width, height, std::vector<glm::vec4>(static_cast<std::size_t>(width) * height, glm::vec4(0.0f))};
    if (options.grid) drawGridAndAxes(frame.pixels, width, height, camera);

    if (scene.type && !scene.glyphs.empty()) {
        const auto stacks = resources.prepare(scene, camera, options.mode, options.shareSlices, options.progress, height);
        const std::vector<std::size_t> order = backToFront(scene, camera, options.subset);
        const AffineRay worldRay = cameraRays(camera, width, height);
        std::vector<GlyphDraw> draws(order.size());
        tbb::parallel_for(std::size_t{0}, order.size(), [&](std::size_t i) {
            const std::size_t gi = order[i];
            const GlyphInstance& glyph = scene.glyphs[gi];
            GlyphDraw& d = draws[i];
            d.stack = stacks[gi].stack;
            d.reversed = stacks[gi].reversed;
            d.placement = placeGlyph(glyph, scene.prefs);
            d.ray = toGlyph(worldRay, d.placement);
            d.palette = scene.type->palette(glyph.values, scene.prefs.colours);
            d.alphaExponent = d.stack ? d.stack->spacing / kReferenceSpacing : 1.0f;
            for (int m = 0; m <= kMaxMaterials; ++m) {
                d.sliceAlpha[m] = 1.0f - std::pow(1.0f - d.palette[m].a, d.alphaExponent);
                d.textured[m] = scene.type->textured(static_cast<std::uint8_t>(m));
            }
            d.specular = options.mode == RenderMode::HighDetail ? glyph[Feature::Specular] : 0.0f;
            d.texture = glyph[Feature::Texture];
            float minX = 1e30f, maxX = -1e30f, minY = 1e30f, maxY = -1e30f;
            for (int corner = 0; corner < 8; ++corner) {
                const glm::vec3 g((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
                const glm::vec3 s = camera.project(d.placement.toWorld(g), width, height);
                minX = std::min(minX, s.x), maxX = std::max(maxX, s.x), minY = std::min(minY, s.y), maxY = std::max(maxY, s.y);
            }
            d.x0 = static_cast<int>(std::floor(minX)), d.x1 = static_cast<int>(std::ceil(maxX));
            d.y0 = static_cast<int>(std::floor(minY)), d.y1 = static_cast<int>(std::ceil(maxY));
        });
        std::array<float, 256> specTable{};
        for (int i = 0; i < 256; ++i) specTable[i] = std::pow(i / 255.0f, scene.prefs.specularExponent);
        const int bands = (height + kBand - 1) / kBand;
        tbb::parallel_for(0, bands, [&](int band) {
            const int rowBegin = band * kBand, rowEnd = std::min(height, rowBegin + kBand);
            for (const GlyphDraw& d : draws) {
                if (!d.stack || d.y1 < rowBegin || d.y0 >= rowEnd || d.x1 < 0 || d.x0 >= width) continue;
                const std::size_t count = d.stack->polygons.size();
                for (std::size_t k = 0; k < count; ++k) {
                    const std::size_t pi = d.reversed ? count - 1 - k : k;
                    drawPolygon(frame, d, d.stack->polygons[pi], d.stack->footprints[pi], pi, camera, rowBegin, rowEnd, scene.prefs, specTable);
                }
            }
        });
    }

    RgbaImage out(width, height);
    for (std::size_t i = 0; i < frame.pixels.size(); ++i) {
        glm::vec4 p = glm::clamp(frame.pixels[i], glm::vec4(0.0f), glm::vec4(1.0f));
        if (options.opaqueBackground) p.a = 1.0f;  // over black: the premultiplied colour is the colour
        for (int c = 0; c < 4; ++c) out.pixels[i * 4 + c] = static_cast<std::uint8_t>(p[c] * 255.0f + 0.5f);
    }
    return out;
}

}  // namespace vol
