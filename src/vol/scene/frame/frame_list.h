#pragma once
// The frame list (DESIGN 10), the one contract between the scene and every renderer, as Dear ImGui's
// ImDrawData is between ImGui and its backends: for one camera and image size, every visible glyph
// (culled to the view) in compositing order, back to front, each with its level of detail and what
// to draw it from, plus the lines drawn under the glyphs. A backend implements
// draw(const FrameList&, target) and nothing else; the shading formulas it applies are
// slicing/shading/shading.h's (the GLSL is the same text).
//
// Levels of detail (ScenePreferences::lod), chosen per glyph from its size on screen:
// - Impostor: far; one image per (template, pose, quantized view), drawn as one screen-aligned square.
// - Stack: mid; a slice stack made by the CPU slicer (HD: view-aligned, shared per template, pose and
//   view; navigation: the axis stack nearest the view, at the navigation ladder's planes).
// - Volume: near (HD), or every sliced glyph with volume slicing: view-aligned planes sampled from
//   the template volume at draw time (hardware slicing on the GPU), as many as the glyph's size needs.
// Over the glyphs, screen-space sprites (premultiplied RGBA at whole pixels): text, legend and marks.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "vol/scene/camera/camera.h"
#include "vol/scene/frame/glyph_resources.h"
#include "vol/scene/frame/kd_split.h"
#include "vol/scene/overlay/backdrop.h"
#include "vol/scene/overlay/overlay.h"
#include "vol/scene/overlay/plot_layout.h"
#include "vol/scene/overlay/sprites.h"
#include "vol/scene/scene.h"

namespace vol {

/// Where interleaving overlaps (FrameOptions::interleaveOverlaps) gives way: a frame whose sliced glyphs
/// would need more screen-neighbour pair tests than this, or has more sliced glyphs than that (their
/// slices would become items one by one), keeps glyph-by-glyph order (FrameCounts::interleaveSkipped).
/// Crowds that dense overlap everywhere; the bound keeps such a frame from taking minutes.
inline constexpr std::size_t kMaxOverlapPairs = 20'000'000;
inline constexpr std::size_t kMaxInterleavedGlyphs = 200'000;

struct FrameOptions {
    RenderMode mode = RenderMode::HighDetail;
    bool shareSlices = true;             // HD stacks per (template, pose, view); false: each glyph sliced alone (benchmarks)
    bool volumeSlicing = false;          // HD: sliced glyphs are sampled from their template volumes at draw time
    bool grid = true;                    // grid, axes, labels and legend (the overlay; false for a sort-last rank)
    bool interleaveOverlaps = true;      // glyphs whose cubes intersect are composited slice by slice (DESIGN 10)
    std::size_t maxOverlapPairs = kMaxOverlapPairs, maxInterleavedGlyphs = kMaxInterleavedGlyphs;
    std::span<const std::size_t> subset; // glyph indices to draw; empty = all
    // Sort-last (scene/frame/kd_split.h): draw only what lies inside this box; sliced glyphs crossing it are cut
    // at its faces, impostors (far glyphs, a few pixels) are drawn by the box that holds their centre.
    std::optional<ClipBox> clip;
    // Glyphs are drawn in the columns left of this (pixels; the legend's column lies beyond it); unset:
    // glyphAreaRight() of the scene at this size (a picture drawn smaller and enlarged passes the scaled edge).
    std::optional<int> glyphRight;
    Progress progress;                   // slicing progress
};

enum class DrawKind : std::uint8_t { Stack, Volume, Impostor };

/// One thing to composite: a glyph's whole stack, volume or impostor, or (where glyphs intersect) one
/// slice of a stack.
struct FrameItem {
    static constexpr std::uint16_t kWhole = 0xFFFF;
    std::uint32_t glyph = 0;               // index into the scene's glyphs (and FrameList::table)
    DrawKind kind = DrawKind::Stack;
    bool reversed = false;                 // Stack: back to front is the stack's last polygon to its first
    std::uint16_t slice = kWhole;          // Stack: kWhole, or the one polygon (stack index) this item draws
    std::uint32_t resource = 0;            // index into FrameList::stacks, volumes or impostors
    float x = 0, y = 0, radius = 0;        // the glyph's bounding circle on screen, pixels
    float scale = 0;                       // pixels per glyph unit at the glyph's centre (half its cube's side)
};

/// A glyph sliced from its template volume at draw time: `planes` view-aligned planes
/// (volumePlaneOffsets()), each texel computed as the slicer computes it; with `formula`, each sample
/// from the template's type's formula instead (GlyphType::materialAt, regionField: the near level of
/// LevelOfDetail::nearFormula), the volume still telling where empty space is.
struct VolumeDraw {
    const ShadingVolume* volume = nullptr;
    glm::vec3 direction{0, 0, 1};  // unit view direction in the glyph frame
    int planes = 16;
    int slabSamples = 1;
    Shading shading = Shading::Lambert;
    const GlyphTemplate* formula = nullptr;
};

/// A formula item's reach of the normals: a sample more than this inside its region (glyph units) is
/// lit fully, as a voxel of normal code 0 is. A voxel of the template (its normals reach as far), or
/// one plane spacing where that is more, so that the first sample inside a material is on its surface.
float formulaSurfaceReach(const VolumeDraw& v);
/// The kept plane offsets of a volume draw, back to front (the planes that cut the cube).
std::vector<float> volumePlaneOffsets(const glm::vec3& direction, int planes);
/// The opacity exponent of a volume draw's planes (spacing / reference spacing).
float volumeAlphaExponent(const glm::vec3& direction, int planes);

struct FrameCounts {
    std::size_t glyphs = 0;       // glyphs considered
    std::size_t culled = 0;       // outside the view
    std::size_t impostors = 0, stacks = 0, volumes = 0;  // glyphs at each level
    std::size_t interleaved = 0;  // glyphs composited slice by slice with others
    std::size_t interleaveSkipped = 0;  // sliced glyphs left in glyph-by-glyph order: too dense a crowd (kMaxOverlapPairs)
    std::size_t planes = 0;       // slices drawn by stack and volume items
};

struct FrameList {
    Camera camera;
    int width = 0, height = 0;
    RenderMode mode = RenderMode::HighDetail;
    const GlyphType* type = nullptr;
    const GlyphTable* table = nullptr;  // placements and palettes; owned by the GlyphResources that built the frame
    const GlyphResources* resources = nullptr;
    std::uint64_t generation = 0;       // resources->generation() when built: stacks and impostors live until it changes
    float ambient = 0.3f, specularExponent = 16.0f;
    std::vector<FrameItem> items;        // back to front
    std::vector<const SliceStack*> stacks;
    std::vector<VolumeDraw> volumes;
    std::vector<const Impostor*> impostors;
    std::optional<ClipBox> clip;         // FrameOptions::clip: what is drawn of the sliced items (every backend cuts them)
    int glyphRight = 0;                  // glyphs are drawn in columns [0, glyphRight) only (every backend cuts them there)
    std::vector<LineSegment> lines;      // drawn first, under the glyphs
    Backdrop backdrop;                   // the background behind the picture and the glyph rim (scene/overlay/backdrop.h)
    SpriteLayer sprites;                 // drawn last, over the glyphs: labels, legend, marks (scene/overlay/plot_overlay.h)
    PlotLayout layout;                   // where the axes, ticks and legend were drawn
    FrameCounts counts;
    double buildSeconds = 0, sliceSeconds = 0;  // building the list; of which making stacks and impostors

    bool empty() const { return items.empty(); }
};

/// Builds the frame list of a scene into `frame` (its storage is reused). The list refers to stacks,
/// impostors and the glyph table held by `resources`: draw it before the next build with them.
void buildFrameList(FrameList& frame, const Scene& scene, const Camera& camera, GlyphResources& resources, int width,
                    int height, const FrameOptions& options = {});
inline FrameList buildFrameList(const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height,
                                const FrameOptions& options = {}) {
    FrameList f;
    buildFrameList(f, scene, camera, resources, width, height, options);
    return f;
}

/// Glyph indices sorted back to front along the camera (farthest first; ties by index).
std::vector<std::size_t> backToFront(const Scene& scene, const Camera& camera, std::span<const std::size_t> subset = {});

}  // namespace vol
