// The CPU backend's sliced items: stacks (polygon by polygon, each pixel sampling the slice texture)
// and volume draws (each pixel sampling the template volume on every plane, front to back: the same
// sum as back to front).
#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "vol/render_cpu/detail/cpu_draw.h"
#include "vol/slicing/shading/ray_cube.h"
#include "vol/slicing/shading/shading.h"
#include "vol/slicing/shading/slab_sampler.h"
#include "vol/slicing/shading/texel_layout.h"
#include "vol/slicing/slice_plane.h"

namespace vol::cpu {

namespace sh = vol::shading;

AffineRay cameraRays(const Camera& cam, int width, int height) {
    const float inv = 1.0f / (0.5f * static_cast<float>(height));
    const glm::vec3 right = cam.right(), up = cam.up(), fwd = cam.forward();
    const float sx0 = (0.5f - 0.5f * width) * inv - cam.screenShift, sy0 = (0.5f * height - 0.5f) * inv - cam.screenShiftY;
    AffineRay a{};
    if (cam.projection == Projection::Orthographic) {
        const float h = cam.halfHeight();
        a.o0 = cam.eye() + right * (sx0 * h) + up * (sy0 * h);
        a.ox = right * (inv * h);
        a.oy = -up * (inv * h);
        a.r0 = fwd;
    } else {
        const float t = cam.perspectiveScale();
        a.o0 = cam.eye();
        a.r0 = fwd + right * (sx0 * t) + up * (sy0 * t);
        a.rx = right * (inv * t);
        a.ry = -up * (inv * t);
    }
    return a;
}

namespace {

AffineRay toGlyph(const AffineRay& w, const Placement& p) {
    return {p.toGlyph(w.o0), p.directionToGlyph(w.ox), p.directionToGlyph(w.oy),
            p.directionToGlyph(w.r0), p.directionToGlyph(w.rx), p.directionToGlyph(w.ry)};
}

// The pixels of polygon `pi` and the texel each samples, once a frame (bands read it): the screen
// footprint (slice_plane.h) as its bounding edges, and the texture coordinates as affine functions of
// the pixel, divided by a third one with perspective (U / W, V / W; W = 1 orthographic).
template <bool kPerspective, bool kPoint>
void drawPolygonRows(const FrameContext& c, const SlicedGlyph& g, const SliceStack& st, std::size_t pi, const PolygonSetup& ps, const Band& band);

// The point of the polygon's plane seen through pixel (x, y), glyph frame.
glm::vec3 planePoint(const SlicedGlyph& g, const glm::vec3& n, float offset, float x, float y) {
    const glm::vec3 o = g.ray.origin(x, y), r = g.ray.direction(x, y);
    return o + r * ((offset - glm::dot(n, o)) / glm::dot(n, r));
}

}  // namespace

static_assert(SliceFootprint::kMaxVertices <= 4, "a footprint has at most four bounding edges a side");

PolygonSetup setupPolygon(const FrameContext& c, const SlicedGlyph& g, const SliceStack& st, std::size_t pi) {
    PolygonSetup ps;
    const SlicePolygon& poly = st.polygons[pi];
    const SliceFootprint& shape = st.footprints[pi];
    if (shape.count < 3) return ps;  // no occupied texel
    const Camera& cam = c.frame->camera;
    const CpuTarget& f = *c.target;
    const glm::vec3 n = st.direction;
    const bool affine = cam.projection == Projection::Orthographic;
    if (affine && std::abs(glm::dot(n, g.ray.r0)) < 1e-9f) return ps;  // edge-on
    std::array<glm::vec2, SliceFootprint::kMaxVertices> v;
    float minX = 1e30f, maxX = -1e30f, minY = 1e30f, maxY = -1e30f;
    for (int m = 0; m < shape.count; ++m) {
        const glm::vec3 s = c.projector.project(g.placement.toWorld(shape.vertices[m]));
        v[m] = {s.x, s.y};
        minX = std::min(minX, s.x), maxX = std::max(maxX, s.x), minY = std::min(minY, s.y), maxY = std::max(maxY, s.y);
    }
    if (!(minX > -1e9f && maxX < 1e9f && minY > -1e9f && maxY < 1e9f)) return ps;  // behind the eye, or not finite
    const int x0 = std::max(0, static_cast<int>(std::floor(minX))), x1 = std::min(f.width - 1, static_cast<int>(std::ceil(maxX)));
    const int y0 = std::max(0, static_cast<int>(std::floor(minY))), y1 = std::min(f.height - 1, static_cast<int>(std::ceil(maxY)));
    if (x0 > x1 || y0 > y1) return ps;
    float area = 0;
    for (int m = 0; m < shape.count; ++m) {
        const glm::vec2 a = v[m], b = v[(m + 1) % shape.count];
        area += a.x * b.y - b.x * a.y;
    }
    const float orient = area >= 0 ? 1.0f : -1.0f;
    // A pixel centre p is inside when orient * cross(b - a, p - a) >= 0 for every edge a -> b: on a
    // row, x >= (or <=) the edge's x there, or, for a horizontal edge, the row on its inner side.
    for (int m = 0; m < shape.count; ++m) {
        const glm::vec2 a = v[m], b = v[(m + 1) % shape.count];
        const float dy = b.y - a.y, side = orient * dy;
        if (side != 0.0f) {
            const float slope = (b.x - a.x) / dy;
            const glm::vec2 edge(a.x - slope * a.y, slope);
            if (side < 0) ps.left[ps.lefts++] = edge;
            else ps.right[ps.rights++] = edge;
        } else if (orient * (b.x - a.x) > 0) {
            ps.pyMin = std::max(ps.pyMin, a.y);
        } else if (orient * (b.x - a.x) < 0) {
            ps.pyMax = std::min(ps.pyMax, a.y);
        }
    }
    // (U, V, W) at the reference pixel (x0, y0) and per pixel step.
    const int s = st.textureSize;
    const glm::vec3 ax = poly.axisX * (static_cast<float>(s) / glm::dot(poly.axisX, poly.axisX));
    const glm::vec3 ay = poly.axisY * (static_cast<float>(s) / glm::dot(poly.axisY, poly.axisY));
    const float xc = static_cast<float>(x0), yc = static_cast<float>(y0);
    ps.xc = xc, ps.yc = yc;
    if (affine) {
        // The ray's direction is fixed and its origin moves: the plane point is affine in the pixel.
        const glm::vec3 r = g.ray.r0;
        const float nr = glm::dot(n, r);
        const glm::vec3 p = planePoint(g, n, poly.offset, xc, yc) - poly.origin;
        const glm::vec3 px = g.ray.ox - r * (glm::dot(n, g.ray.ox) / nr), py = g.ray.oy - r * (glm::dot(n, g.ray.oy) / nr);
        ps.uvw = {glm::dot(p, ax), glm::dot(p, ay), 1.0f};
        ps.uvwX = {glm::dot(px, ax), glm::dot(px, ay), 0.0f};
        ps.uvwY = {glm::dot(py, ax), glm::dot(py, ay), 0.0f};
    } else {
        // One origin, the direction affine: the point is o + r M / N with N = n . r affine and M fixed,
        // so (point - origin) N is affine too.
        const glm::vec3 o = g.ray.o0, rel = o - poly.origin;
        const float M = poly.offset - glm::dot(n, o);
        const float Au = glm::dot(rel, ax), Av = glm::dot(rel, ay);
        auto uvw = [&](const glm::vec3& r, float N) { return glm::vec3(Au * N + glm::dot(r, ax) * M, Av * N + glm::dot(r, ay) * M, N); };
        const glm::vec3 rc = g.ray.direction(xc, yc);
        ps.uvw = uvw(rc, glm::dot(n, rc));
        ps.uvwX = uvw(g.ray.rx, glm::dot(n, g.ray.rx));
        ps.uvwY = uvw(g.ray.ry, glm::dot(n, g.ray.ry));
    }
    ps.x0 = x0, ps.x1 = x1, ps.y0 = y0, ps.y1 = y1;
    return ps;
}

namespace {

template <bool kPerspective, bool kPoint>
void drawPolygonRows(const FrameContext& c, const SlicedGlyph& g, const SliceStack& st, std::size_t pi, const PolygonSetup& ps, const Band& band) {
    const int y0 = std::max(band.rowBegin, ps.y0), y1 = std::min(band.rowEnd - 1, ps.y1);
    const SlicePolygon& poly = st.polygons[pi];
    const glm::vec3 n = st.direction;
    const int s = st.textureSize;
    const float sf = static_cast<float>(s);
    const SliceTexel* texels = &st.texel(pi, 0, 0);
    // The light of an intensity byte (texelLight) as the frame's table plus the specular term.
    const int shading = shadingCode(st.shading);
    const std::array<float, 256>& lightTable = c.light[static_cast<std::size_t>(shading)];
    const float specular = sh::shadingSpecular(shading, g.specular);
    const bool textured = g.texture > 0.0f && g.texturedMask != 0;
    auto texelIndex = [&](float u) { return u > 0.0f ? (u < sf ? static_cast<int>(u) : s - 1) : 0; };  // NaN: 0
    for (int y = y0; y <= y1; ++y) {
        const float py = static_cast<float>(y) + 0.5f;
        if (py < ps.pyMin || py > ps.pyMax) continue;
        // The span of pixel centres inside the convex footprint on this row.
        float lo = static_cast<float>(ps.x0), hi = static_cast<float>(ps.x1) + 1.0f;
        for (int m = 0; m < ps.lefts; ++m) lo = std::max(lo, ps.left[m].x + ps.left[m].y * py);
        for (int m = 0; m < ps.rights; ++m) hi = std::min(hi, ps.right[m].x + ps.right[m].y * py);
        const int xs = std::max(ps.x0, static_cast<int>(std::ceil(lo - 0.5f)));
        const int xe = std::min(ps.x1, static_cast<int>(std::floor(hi - 0.5f)));
        if (xs > xe) continue;
        glm::vec4* row = band.row(y);
        glm::vec3 uvw = ps.uvw + ps.uvwY * (static_cast<float>(y) - ps.yc) + ps.uvwX * (static_cast<float>(xs) - ps.xc);
        for (int x = xs; x <= xe; ++x, uvw += ps.uvwX) {
            glm::vec4& dst = row[x];
            if (dst.a >= kOpaque) continue;
            float u = uvw.x, v = uvw.y;
            if constexpr (kPerspective) {
                const float inv = 1.0f / uvw.z;
                u *= inv, v *= inv;
            }
            const SliceTexel& t = texels[static_cast<std::size_t>(texelIndex(v)) * s + texelIndex(u)];
            const int m = t.material;
            glm::vec3 p(0.0f);
            if constexpr (kPoint) {
                if (m == 0) continue;
                p = planePoint(g, n, poly.offset, static_cast<float>(x), static_cast<float>(y));
                if (!g.keeps(p)) continue;
            }
            // An empty texel (material 0) has alpha 0 and changes nothing: no branch on it, which would
            // be mispredicted along every edge of the glyph's shape.
            float alpha = g.sliceAlpha[m];
            if (t.coverage != 255 && m != 0) alpha = sh::coveredSlabAlpha(g.opacity[m], t.coverage / 255.0f, g.alphaExponent);
            float light = lightTable[t.intensity] + specular * c.specular[t.intensity];
            if (kPoint && textured && ((g.texturedMask >> m) & 1u)) light *= sh::textureFactor(g.texture, g.textureOrientation, g.texturePattern, p);
            band.under(x, dst, sh::litColour(g.colour[m], sh::glyphLight(g.params, light)) * alpha, alpha);
        }
    }
}

// Draws polygon `pi` of the glyph's stack under what the band holds.
void drawPolygon(const FrameContext& c, const SlicedGlyph& g, const SliceStack& st, std::size_t pi, const PolygonSetup& ps, const Band& band) {
    if (ps.x0 > ps.x1 || ps.y1 < band.rowBegin || ps.y0 >= band.rowEnd) return;
    const bool perspective = c.frame->camera.projection != Projection::Orthographic;
    const bool point = g.clipped || (g.texture > 0.0f && g.texturedMask != 0);
    if (perspective) {
        if (point) drawPolygonRows<true, true>(c, g, st, pi, ps, band);
        else drawPolygonRows<true, false>(c, g, st, pi, ps, band);
    } else {
        if (point) drawPolygonRows<false, true>(c, g, st, pi, ps, band);
        else drawPolygonRows<false, false>(c, g, st, pi, ps, band);
    }
}

}  // namespace

SlicedGlyph prepareSliced(const FrameContext& c, const FrameItem& item) {
    const FrameList& f = *c.frame;
    SlicedGlyph g;
    g.placement = f.table->placement(item.glyph);
    g.ray = toGlyph(c.worldRay, g.placement);
    const PackedPalette& packed = f.table->palettes[item.glyph];
    if (item.kind == DrawKind::Stack) {
        g.alphaExponent = f.stacks[item.resource]->spacing / sh::referenceSpacing();
    } else {
        const VolumeDraw& v = f.volumes[item.resource];
        g.alphaExponent = volumeAlphaExponent(v.direction, v.planes);
        g.planes = volumePlaneOffsets(v.direction, v.planes);
        g.lambert = sh::lambertBytes(normalTable(), v.direction);
    }
    for (int m = 1; m <= kMaxMaterials; ++m) {
        g.colour[m] = {channel(packed[m], 0), channel(packed[m], 1), channel(packed[m], 2)};
        g.opacity[m] = channel(packed[m], 3);
        g.log2Transmit[m] = sh::log2Transmittance(g.opacity[m]);
        g.sliceAlpha[m] = g.opacity[m] > 0.0f ? sh::slabAlpha(g.log2Transmit[m], g.alphaExponent) : 0.0f;
    }
    g.params = sh::decodePaletteParams(packed[0]);
    g.specular = f.mode == RenderMode::HighDetail ? sh::paletteSpecular(g.params) : 0.0f;
    g.texture = sh::paletteTexture(g.params);
    g.textureOrientation = sh::paletteTextureOrientation(g.params);
    g.texturePattern = static_cast<int>(f.table->texturePattern);
    g.texturedMask = f.table->texturedMask;
    float minX = 1e30f, maxX = -1e30f, minY = 1e30f, maxY = -1e30f;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 q((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
        const glm::vec3 s = c.projector.project(g.placement.toWorld(q));
        minX = std::min(minX, s.x), maxX = std::max(maxX, s.x), minY = std::min(minY, s.y), maxY = std::max(maxY, s.y);
    }
    if (f.clip && !f.clip->containsSphere(g.placement.centre, g.placement.halfSize * 1.7320508f)) {
        g.clipped = true;
        g.clip = *f.clip;
    }
    g.x0 = static_cast<int>(std::floor(minX)), g.x1 = static_cast<int>(std::ceil(maxX));
    g.y0 = static_cast<int>(std::floor(minY)), g.y1 = static_cast<int>(std::ceil(maxY));
    return g;
}

std::size_t polygonCount(const FrameContext& c, const FrameItem& item) {
    if (item.kind != DrawKind::Stack) return 0;
    return item.slice != FrameItem::kWhole ? 1 : c.frame->stacks[item.resource]->polygons.size();
}

void setupPolygons(const FrameContext& c, const FrameItem& item, const SlicedGlyph& g, PolygonSetup* out) {
    const SliceStack& st = *c.frame->stacks[item.resource];
    if (item.slice != FrameItem::kWhole) {
        if (item.slice < st.polygons.size()) out[0] = setupPolygon(c, g, st, item.slice);
        return;
    }
    for (std::size_t k = 0; k < st.polygons.size(); ++k) out[k] = setupPolygon(c, g, st, k);
}

void drawStack(const FrameContext& c, const FrameItem& item, const SlicedGlyph& g, const PolygonSetup* setups, const Band& band) {
    if (g.y1 < band.rowBegin || g.y0 >= band.rowEnd || g.x1 < 0 || g.x0 >= band.width) return;
    const SliceStack& st = *c.frame->stacks[item.resource];
    const std::size_t count = st.polygons.size();
    auto polygon = [&](std::size_t pi, std::size_t k) {
        if (setups) drawPolygon(c, g, st, pi, setups[k], band);
        else drawPolygon(c, g, st, pi, setupPolygon(c, g, st, pi), band);
    };
    if (item.slice != FrameItem::kWhole) {
        if (item.slice < count) polygon(item.slice, 0);
        return;
    }
    // Front to back: the compositing order (polygon k, or count - 1 - k reversed) from its end.
    for (std::size_t k = count; k-- > 0;) {
        const std::size_t pi = item.reversed ? count - 1 - k : k;
        polygon(pi, pi);
    }
}

}  // namespace vol::cpu
