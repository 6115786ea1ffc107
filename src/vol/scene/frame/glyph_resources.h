#pragma once
// What renderers draw glyphs from: the shared templates, their shading volumes, their navigation
// stacks and their view-aligned slice stacks. Slices are made once per (template, pose level,
// view direction) and shared by every glyph that uses them (DESIGN 5); with sharing off (for
// benchmarks) every glyph is sliced on its own.
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <tuple>
#include <vector>

#include "vol/glyphs/template_cache.h"
#include "vol/scene/camera/camera.h"
#include "vol/scene/frame/impostor.h"
#include "vol/slicing/shading/texel_layout.h"
#include "vol/scene/scene.h"

namespace vol {

struct TemplateSlices {
    std::shared_ptr<const GlyphTemplate> glyph;
    std::shared_ptr<const ShadingVolume> shading;
    // Navigation stacks, built on demand: [LOD level][axis]; level l has navigation.planes >> l planes.
    std::array<std::array<std::shared_ptr<const SliceStack>, 3>, NavigationLod::kLevels> axisStacks;
};

/// Progress callback: (done, total) units of work.
using Progress = std::function<void(std::size_t, std::size_t)>;

/// A palette packed as RGBA8 (straight alpha), index = material; entry 0 (the empty material, never
/// drawn) holds the glyph's shading parameters (slicing/shading/texel_layout.inc).
using PackedPalette = shading::PaletteTexels;
static_assert(kMaxMaterials + 1 == shading::kPaletteTexels);
using shading::channel;
using shading::packRgba;
PackedPalette packPalette(const Palette& palette, const std::array<float, 4>& params);
Palette unpackPalette(const PackedPalette& packed);
/// Bit m set where the texture feature modulates material m of the type.
std::uint32_t texturedMaterials(const GlyphType& type);

/// Where one glyph sits and what it is drawn from, compactly (24 bytes): the per-glyph data of a
/// frame (DESIGN 10: no per-glyph heap objects).
struct GlyphPlace {
    glm::vec3 centre{0.5f};
    float halfSize = 0;
    std::uint32_t rotation = 0;  // index into GlyphTable::rotations
    std::uint32_t shape = 0;     // index into GlyphTable::shapes
};

/// Everything per glyph that does not change with the camera, made once per scene (GlyphResources::table).
struct GlyphTable {
    std::vector<GlyphPlace> places;        // per glyph
    std::vector<PackedPalette> palettes;   // per glyph
    std::vector<glm::mat3> rotations;      // the distinct poses
    std::vector<TemplateKey> shapes;       // the distinct quantized shapes, at the scene's resolution
    std::uint32_t texturedMask = 0;        // bit m: the texture feature modulates material m
    TexturePattern texturePattern = TexturePattern::Noise;
    bool anySpecular = false, anyTexture = false;
    bool topRight = false;                 // the seed's top-right rule for impostors' texture and specular (ScenePreferences)
    std::uint64_t hash = 0;                // of what it was made from

    Placement placement(std::size_t glyph) const {
        const GlyphPlace& g = places[glyph];
        Placement p;
        p.centre = g.centre, p.halfSize = g.halfSize, p.rotation = rotations[g.rotation];
        return p;
    }
    std::size_t bytesPerGlyph() const { return sizeof(GlyphPlace) + sizeof(PackedPalette); }
};

/// An impostor's identity: template, quantized view direction and up in the glyph frame, size, shading.
struct ImpostorKey {
    TemplateKey shape;  // at the resolution the impostor is made from
    std::int16_t dx = 0, dy = 0, dz = 0, ux = 0, uy = 0, uz = 0;
    std::uint8_t size = 0;  // index into kImpostorSizes
    Shading shading = Shading::None;
    auto operator<=>(const ImpostorKey&) const = default;
};

class GlyphResources {
public:
    GlyphResources(int resolution, int templateLevels);

    TemplateCache& templates() { return templates_; }
    int resolution() const { return templates_.dim(); }
    /// The template (with its shading volume) of a glyph.
    const TemplateSlices& templateOf(const GlyphType& type, const GlyphInstance& glyph);
    /// The template of a key (any resolution), with its shading volume, made on first use. Thread-safe.
    const TemplateSlices& templateAt(const TemplateKey& key);
    /// Makes the templates of these keys that are missing, in parallel.
    void prepareTemplates(std::span<const TemplateKey> keys);

    /// The scene's glyph table, remade only when the scene changed (by a hash of its glyphs and the
    /// preferences that place and colour them).
    const GlyphTable& table(const Scene& scene);

    /// The view-aligned HD stack of a template for a (quantized) view direction, shared; made by
    /// makeStacks(). nullptr when missing.
    const SliceStack* findHdStack(const TemplateKey& key, const glm::vec3& direction, const SliceSettings& settings);
    /// The navigation stack of a template along an axis at a level of detail; nullptr when missing.
    const SliceStack* findAxisStack(const TemplateSlices& t, int axis, int level, const SliceSettings& settings);
    struct StackJob {
        const TemplateSlices* glyph = nullptr;
        glm::vec3 direction{0, 0, 1};  // HD: the quantized direction; navigation: unused
        int axis = -1;                 // navigation: 0..2; HD: -1
        int level = 0;                 // navigation level of detail
        const SliceStack* result = nullptr;
    };
    /// Slices the jobs (distinct ones; shared HD stacks and axis stacks are kept), in parallel, and fills
    /// their results. `settings`: the HD or navigation slice settings (navigation: planes of level 0).
    /// shared false (HD only): the stacks are the glyphs' own; the previous frame's are dropped first.
    void makeStacks(std::span<StackJob> jobs, const SliceSettings& settings, const ScenePreferences& prefs,
                    const Progress& progress = {}, bool shared = true);
    /// Checks what these stack jobs would hold (only their axis and level are read) against the memory
    /// budget (base/limits.h), before any template or shading volume is made for them.
    /// @throws InputError naming the estimate and the flags that lower it
    static void checkStackMemory(std::span<const StackJob> jobs, const SliceSettings& settings, const ScenePreferences& prefs);
    /// Whether checkStackMemory would pass.
    static bool stackMemoryFits(std::span<const StackJob> jobs, const SliceSettings& settings, const ScenePreferences& prefs);
    /// The template entry of a key when it exists already (no template is made), else nullptr.
    const TemplateSlices* findTemplate(const TemplateKey& key) const;
    /// Called at the start of every frame: drops the impostors when they have grown beyond their budget
    /// (never during a frame, whose list points at them).
    void beginFrame();

    /// The impostor of a key, or nullptr; makeImpostors() makes missing ones.
    const Impostor* findImpostor(const ImpostorKey& key);
    struct ImpostorJob {
        ImpostorKey key;
        glm::vec3 direction{0, 0, 1}, up{0, 1, 0};
        const Impostor* result = nullptr;
    };
    void makeImpostors(std::span<ImpostorJob> jobs);
    std::size_t impostorCount() const { return impostors_.size(); }
    std::size_t impostorBytes() const;

    /// The view direction a glyph sees, in its own frame, quantized so that glyphs share slices.
    static glm::vec3 viewInGlyph(const Camera& camera, const Placement& placement);
    /// HD stacks are shared per 1/kHdDirectionSteps of view direction: the direction a glyph-frame view
    /// direction is sliced for.
    static constexpr float kHdDirectionSteps = 64.0f;
    static glm::vec3 hdDirection(const glm::vec3& view, float steps = kHdDirectionSteps) { return keyDirection(directionKey(view, steps)); }
    /// The direction steps an HD stack is sliced at for a glyph whose depth extent is `extentPixels` on
    /// screen with `planes` planes: a stack sliced for a direction up to 0.87 / steps radians off the view
    /// shows its planes' edges shifted by spacing x tan(error) pixels, kept under half a pixel. A power of
    /// two from kMinStackSteps to kHdDirectionSteps: glyphs of a template whose views fall in one cell
    /// share a stack, neighbours in perspective and consecutive frames of a moving camera alike. The light
    /// at the viewer baked into the texels is then up to 6 degrees off; measured against 128-plane
    /// stacks of the exact views (1000 glyphs, perspective), 8 steps are as close as 64 (21.2 against
    /// 21.1 levels on average: the 16 planes, not the direction, make the difference).
    static float stackDirectionSteps(float extentPixels, int planes);
    static constexpr float kMinStackSteps = 8.0f;
    /// A direction snapped to a lattice of `steps` per unit (the key of shared slices and impostors).
    static std::array<std::int16_t, 3> directionKey(const glm::vec3& d, float steps);
    static glm::vec3 keyDirection(const std::array<std::int16_t, 3>& key);

    /// The navigation level of detail of a glyph (0 = navigation.planes planes, l = planes >> l) for an
    /// image `viewHeight` pixels high.
    static int navigationLevel(const Camera& camera, const Placement& placement, const ScenePreferences& prefs, int viewHeight);
    /// The same for a glyph whose cube is `side` pixels wide on screen.
    static int navigationLevel(float side, const ScenePreferences& prefs);
    /// Planes of a navigation level.
    static int navigationPlanes(const ScenePreferences& prefs, int level) { return std::max(1, prefs.navigation.planes >> level); }

    std::size_t sliceStackCount() const { return hdStacks_.size() + unsharedStacks_.size(); }
    /// Bytes of the shared HD stacks held. Beyond kHdStackBudget, beginFrame() drops those the frame
    /// before did not draw: what is held follows what is drawn, not every view the camera has seen.
    std::size_t hdStackBytes() const { return hdStackBytes_; }
    static constexpr std::size_t kHdStackBudget = std::size_t{384} << 20;
    void setHdStackBudget(std::size_t bytes) { hdStackBudget_ = bytes; }
    /// Bytes of the templates (their reduced forms) and their shading volumes held.
    std::size_t templateBytes() const;
    /// What the same templates would hold as d^3 label volumes with every shading brick stored.
    std::size_t unsharedTemplateBytes() const;
    std::size_t sliceBytes() const;
    /// Drops the view-aligned stacks (after the view changed a lot, or the mapping changed).
    void clearSlices();
    void clear();
    /// Changes whenever stacks are dropped, and is unique across all GlyphResources of the process, so a
    /// renderer caching by stack address (GPU textures) knows when an address may have been reused.
    std::uint64_t generation() const { return generation_; }

private:
    using HdKey = std::tuple<TemplateKey, std::int16_t, std::int16_t, std::int16_t>;  // template, quantized direction
    TemplateCache templates_;
    mutable std::mutex mutex_;
    std::map<TemplateKey, TemplateSlices> slices_;
    struct HeldStack {
        std::shared_ptr<const SliceStack> stack;
        std::uint64_t usedInFrame = 0;
    };
    std::map<HdKey, HeldStack> hdStacks_;
    std::size_t hdStackBytes_ = 0, hdStackBudget_ = kHdStackBudget;
    std::uint64_t frame_ = 0;  // beginFrame() calls
    std::vector<std::shared_ptr<const SliceStack>> unsharedStacks_;
    std::map<ImpostorKey, std::shared_ptr<const Impostor>> impostors_;
    std::size_t impostorBytes_ = 0;
    GlyphTable table_;
    SliceSettings hdSettings_{}, navSettings_{};  // what the cached stacks were made with
    std::uint64_t generation_;
    void newGeneration();
};

}  // namespace vol
