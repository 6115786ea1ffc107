#pragma once
// Internals of the CPU backend: what each kind of frame item needs to be drawn into a band of rows.
#include <array>
#include <cstdint>
#include <span>
#include <vector>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "vol/render_cpu/cpu_renderer.h"
#include "vol/slicing/shading/shading_tables.h"

namespace vol::cpu {

// A ray whose origin and (unnormalized) direction are affine in the pixel position.
struct AffineRay {
    glm::vec3 o0, ox, oy;  // origin at pixel (0,0) centre, per +1 x, per +1 y
    glm::vec3 r0, rx, ry;
    glm::vec3 origin(float x, float y) const { return o0 + ox * x + oy * y; }
    glm::vec3 direction(float x, float y) const { return r0 + rx * x + ry * y; }
};

AffineRay cameraRays(const Camera& camera, int width, int height);

inline constexpr float kOpaque = 0.999f;  // beyond it, what lies behind changes a pixel by under 0.26 of 255
inline constexpr int kTile = 8;           // columns of a band's tile

// A band of rows being drawn, front to back: items are composited under what the band holds ("under"
// is "over" with the operands swapped, so front to back gives the same sum as back to front), and a
// pixel already (nearly) opaque is skipped. The band counts its opaque pixels per tile of kTile
// columns, so that an item over opaque tiles only (a hidden glyph of a dense frame) is skipped whole.
struct Band {
    glm::vec4* pixels = nullptr;  // rows rowBegin..rowEnd-1 of the image, `width` pixels each
    int rowBegin = 0, rowEnd = 0, width = 0;
    std::uint16_t* opaque = nullptr;  // per tile: pixels at or beyond kOpaque

    glm::vec4* row(int y) const { return pixels + static_cast<std::size_t>(y - rowBegin) * width; }
    int tilePixels(int tile) const { return (rowEnd - rowBegin) * (std::min(width, (tile + 1) * kTile) - tile * kTile); }
    /// Composites a premultiplied colour under pixel x of a row (dst is row(y)[x]).
    void under(int x, glm::vec4& dst, const glm::vec3& premultiplied, float alpha) const {
        const float k = 1.0f - dst.a;
        dst += glm::vec4(premultiplied * k, alpha * k);
        if (dst.a >= kOpaque && k > 1.0f - kOpaque) ++opaque[x / kTile];
    }
    /// Whether every pixel of columns x0..x1 is opaque already.
    bool hidden(int x0, int x1) const {
        for (int t = std::max(0, x0) / kTile; t <= std::min(width - 1, x1) / kTile; ++t)
            if (opaque[t] < tilePixels(t)) return false;
        return true;
    }
};

// Per frame: what every item shares.
struct FrameContext {
    const FrameList* frame = nullptr;
    CpuTarget* target = nullptr;
    AffineRay worldRay;
    Projector projector;                 // the frame's camera at the target's size
    shading::ByteTable specular{};       // (i / 255)^m
    std::array<shading::ByteTable, 3> light{};  // the light of an intensity byte without the specular term, per shading code
};

// Per glyph drawn from slices (stack or volume items): its palette and its rays, in its own frame.
struct SlicedGlyph {
    Placement placement;
    AffineRay ray;                                     // in the glyph frame
    std::array<glm::vec3, kMaxMaterials + 1> colour{};
    std::array<float, kMaxMaterials + 1> opacity{};    // straight
    std::array<float, kMaxMaterials + 1> log2Transmit{};
    std::array<float, kMaxMaterials + 1> sliceAlpha{}; // at the stack's spacing (stack items)
    float alphaExponent = 1;
    glm::vec4 params{0.0f};                            // palette texel 0 (slicing/shading/texel_layout.inc)
    float specular = 0, texture = 0, textureOrientation = 0;
    int texturePattern = 0;                            // TexturePattern
    std::uint32_t texturedMask = 0;
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;              // screen bounding box of the cube (inclusive)
    bool clipped = false;                              // crosses FrameList::clip: only points inside it are drawn
    ClipBox clip;
    /// Whether a point (glyph frame) is drawn.
    bool keeps(const glm::vec3& p) const { return !clipped || clip.contains(placement.toWorld(p)); }
    // Volume items: the kept plane offsets (back to front) and the Lambert intensity per normal code.
    std::vector<float> planes;
    std::array<std::uint8_t, 256> lambert{};
};

SlicedGlyph prepareSliced(const FrameContext& c, const FrameItem& item);

// Per stack polygon, once a frame: the pixels its footprint covers and the texel each samples.
struct PolygonSetup {
    int x0 = 0, x1 = -1, y0 = 0, y1 = -1;         // pixel bounds on the target (inclusive; x1 < x0: none)
    float pyMin = -1e30f, pyMax = 1e30f;          // row centres inside (the horizontal edges)
    int lefts = 0, rights = 0;
    std::array<glm::vec2, 4> left{}, right{};     // bounding edges: x = e.x + e.y * row centre
    float xc = 0, yc = 0;                         // the reference pixel
    glm::vec3 uvw{0}, uvwX{0}, uvwY{0};           // texel coordinates (U, V) and W there, per +1 x, per +1 y
};

PolygonSetup setupPolygon(const FrameContext& c, const SlicedGlyph& g, const SliceStack& st, std::size_t pi);
/// The polygons a stack item draws (0 for other kinds), and their setups (polygon order; one for a slice item).
std::size_t polygonCount(const FrameContext& c, const FrameItem& item);
void setupPolygons(const FrameContext& c, const FrameItem& item, const SlicedGlyph& g, PolygonSetup* out);

// Draws one item under what a band holds. setups: the item's polygon setups, or null (set up per band).
void drawStack(const FrameContext& c, const FrameItem& item, const SlicedGlyph& g, const PolygonSetup* setups, const Band& band);
/// Pixel bounds (inclusive) of what an interleaved volume item (one plane) can cover: its plane's polygon
/// projected, within the glyph's box. x1 < x0: nothing.
struct SliceBox {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
};
SliceBox volumeSliceBox(const FrameContext& c, const FrameItem& item, const SlicedGlyph& g);
/// A volume item; an interleaved one (one plane) only within `box` (volumeSliceBox).
void drawVolume(const FrameContext& c, const FrameItem& item, const SlicedGlyph& g, const Band& band, const SliceBox* box = nullptr);
/// One item of a run of interleaved volume items that follow one another in a band's order (front to
/// back): the frame item, its sliced glyph (prepareSliced's index) and its position in the band's list.
struct RunEntry {
    std::uint32_t item = 0, sliced = 0;
    std::int64_t position = 0;
};
/// Draws a run of interleaved volume items (one plane each) ray by ray: at each pixel, the planes of
/// the run's glyphs in the run's order, each glyph marched over its empty bricks, until the pixel is
/// opaque; the same sum as drawing the items one by one. `boxes`: per frame item, its plane's pixels
/// (volumeSliceBox). False (nothing drawn) where a glyph's planes are not in plane order front to back.
bool drawVolumeRun(const FrameContext& c, const std::vector<SlicedGlyph>& glyphs, std::span<const RunEntry> run,
                   const std::vector<SliceBox>& boxes, const Band& band);
void drawImpostor(const FrameContext& c, const FrameItem& item, const Band& band);
/// The frame's lines under the glyphs (over false) or over everything (over true), in rows rowBegin..rowEnd-1 (cpu_overlay.cpp).
void drawLines(const FrameContext& c, bool over, int rowBegin, int rowEnd);
void drawSprites(const FrameContext& c, int rowBegin, int rowEnd);  // rows rowBegin..rowEnd-1 (cpu_overlay.cpp)
/// The glyphs' layer (premultiplied, the frame's size) over its rim over the target, rows rowBegin..rowEnd-1
/// (the frame's backdrop has a rim; cpu_backdrop.cpp).
void composeRim(const FrameContext& c, const std::vector<glm::vec4>& glyphs, int rowBegin, int rowEnd);

}  // namespace vol::cpu
