#pragma once
// Private to scene/frame: the builder whose phases make a frame list (frame_list.cpp: cull, order,
// budget, finish; frame_items.cpp: writing the items and making what they lack).
#include <array>
#include <chrono>
#include <cstdint>
#include <glm/geometric.hpp>
#include <unordered_map>
#include <vector>

#include "vol/scene/frame/frame_list.h"
#include "vol/scene/frame/glyph_resources.h"
#include "vol/slicing/slice_plane.h"

namespace vol::frame_detail {

inline constexpr float kSqrt3 = 1.7320508f;
inline constexpr float kImpostorStepsOrthographic = 32.0f;  // impostors per 1/32 of direction and up
inline constexpr float kImpostorStepsPerspective = 16.0f;   // coarser: every glyph sees its own direction

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// What one glyph becomes, before sorting.
struct Candidate {
    std::uint32_t glyph = 0;
    std::uint16_t level = 0;  // Impostor: size index; Stack: navigation level; Volume: planes
    DrawKind kind = DrawKind::Stack;
    std::uint8_t axis = 0;    // navigation: the stack's axis (bit 7: reversed)
    float x = 0, y = 0, radius = 0, scale = 0;
    std::uint32_t dense = 0;  // Impostor, orthographic: its (shape, pose, size) cell of the frame's slot table
};

struct ImpostorId {
    std::uint32_t shape;
    std::array<std::int16_t, 3> dir, up;
    std::uint8_t size;
    bool operator==(const ImpostorId&) const = default;
};
struct StackId {
    std::uint32_t shape;
    std::array<std::int16_t, 3> dir;  // HD: quantized direction; navigation: (axis, level, 0)
    bool operator==(const StackId&) const = default;
};
template <class T>
struct BytesHash {
    std::size_t operator()(const T& v) const {
        std::uint64_t h = 1469598103934665603ull;
        const auto* p = reinterpret_cast<const unsigned char*>(&v);
        for (std::size_t i = 0; i < sizeof v; ++i) h = (h ^ p[i]) * 1099511628211ull;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};
static_assert(sizeof(ImpostorId) == 20 && sizeof(StackId) == 12, "no padding bytes in the hashed keys");

inline std::uint8_t sizeIndex(int size) {
    for (std::size_t i = 0; i < kImpostorSizes.size(); ++i)
        if (kImpostorSizes[i] == size) return static_cast<std::uint8_t>(i);
    return static_cast<std::uint8_t>(kImpostorSizes.size() - 1);
}

// One frame list in the making: the phases of buildFrameList (DESIGN 10), in order
//   cull()         which glyphs are in the view, where on screen, at which level of detail (parallel)
//   order()        the visible ones back to front (a parallel stable radix sort)
//   budget()       the stacks the frame will make, against the memory budget, before any is made
//   writeItems()   the items, each with the stack, impostor or volume it draws from (missing ones queued)
//   makeMissing()  the queued stacks and impostors made (parallel), their slots filled
//   finish()       empty stacks dropped, intersecting glyphs interleaved slice by slice, planes counted
// Each phase reads what the ones before it wrote into the builder.
class FrameBuilder {
public:
    FrameBuilder(FrameList& f, const Scene& scene, const Camera& cam, GlyphResources& res, const FrameOptions& o)
        : f(f), scene(scene), cam(cam), res(res), o(o), t(res.table(scene)), prefs(scene.prefs), lod(prefs.lod),
          hd(o.mode == RenderMode::HighDetail), ortho(cam.projection == Projection::Orthographic), eye(cam.eye()), fwd(cam.forward()),
          right(cam.right()), up(cam.up()), W(static_cast<float>(f.width)), H(static_cast<float>(f.height)),
          n(o.subset.empty() ? scene.glyphs.size() : o.subset.size()), stackSettings(hd ? prefs.slicing : prefs.navigation) {
        f.table = &t;
        f.counts.glyphs = n;
        // Per pose: the view direction in the glyph frame and up (orthographic: one per pose).
        poseDir.resize(t.rotations.size()), poseUp.resize(t.rotations.size());
        for (std::size_t r = 0; r < t.rotations.size(); ++r) {
            const glm::mat3 inv = glm::transpose(t.rotations[r]);
            poseDir[r] = glm::normalize(inv * fwd);
            poseUp[r] = glm::normalize(inv * up);
        }
        // Orthographic impostors: one slot per (shape, pose, size), looked up in a table (writeItems()).
        denseSize = t.shapes.size() * t.rotations.size() * kImpostorSizes.size();
        useDense = ortho && denseSize <= (std::size_t{1} << 16);
    }

    void cull();
    void order();
    void budget();
    void writeItems();
    void makeMissing();
    void finish();

private:
    FrameList& f;
    const Scene& scene;
    const Camera& cam;
    GlyphResources& res;
    const FrameOptions& o;
    const GlyphTable& t;
    const ScenePreferences& prefs;
    const LevelOfDetail& lod;
    const bool hd, ortho;
    const glm::vec3 eye, fwd, right, up;
    const float W, H;
    const std::size_t n;
    const SliceSettings& stackSettings;
    std::vector<glm::vec3> poseDir, poseUp;
    std::size_t denseSize = 0;
    bool useDense = false;

    // The per-glyph working arrays stay allocated from frame to frame (no page faults per frame): this
    // thread's, through references, so that the parallel bodies, run on any thread, use them.
    struct Work {
        std::vector<Candidate> cand, sorted;
        std::vector<std::uint32_t> keys, order, sortKeys;
        std::vector<std::uint64_t> scratch;
        std::vector<std::uint8_t> visible;
    };
    static Work& work() {
        thread_local Work w;
        return w;
    }
    Work& w = work();
    std::size_t sliced = 0;     // visible glyphs drawn from slices (stacks or volumes)
    bool onlyDense = false;     // orthographic impostors only: items written straight from the candidates
    bool makeOtherAxes = false; // navigation: the other axes of the templates whose stacks are made
    Clock::time_point sliceStart;  // budget() to makeMissing(): FrameList::sliceSeconds

    // writeItems() -> makeMissing()
    static constexpr std::uint32_t kNoSlot = UINT32_MAX;
    std::unordered_map<ImpostorId, std::uint32_t, BytesHash<ImpostorId>> impostorIndex;
    std::unordered_map<StackId, std::uint32_t, BytesHash<StackId>> stackIndex;
    std::vector<GlyphResources::ImpostorJob> impostorJobs;
    std::vector<std::uint32_t> impostorJobSlot;  // f.impostors index of each job
    std::vector<GlyphResources::StackJob> stackJobs;
    std::vector<std::uint32_t> stackJobSlot;  // f.stacks index of each job; kNoSlot: made for later frames
    std::unordered_map<StackId, std::size_t, BytesHash<StackId>> queuedAxes;  // navigation axes queued with no slot: their job
    std::vector<std::array<std::int16_t, 3>> poseDirKey, poseUpKey;
    std::vector<std::uint32_t> dense;

    glm::vec3 glyphDirection(const GlyphPlace& g) const {
        return ortho ? poseDir[g.rotation] : glm::normalize(glm::transpose(t.rotations[g.rotation]) * (g.centre - eye));
    }
    // The direction an HD stack is sliced for: the glyph's view, snapped as finely as its size on screen
    // needs (GlyphResources::stackDirectionSteps), so that neighbours and consecutive frames share it.
    glm::vec3 stackDirection(const Candidate& c, const GlyphPlace& g) const {
        const glm::vec3 view = glyphDirection(g);
        return GlyphResources::hdDirection(view, GlyphResources::stackDirectionSteps(2.0f * c.scale * supportExtent(view), prefs.slicing.planes));
    }
    void chooseLevel(Candidate& c, const GlyphPlace& g, float side) const;
    std::uint32_t impostorSlot(std::uint32_t shape, std::uint32_t rotation, const glm::vec3& centre, int level);
    void queueOtherAxes(const TemplateSlices& ts, std::uint32_t shape, int made, int level);
    void writeDenseImpostors();
    FrameItem slicedItem(const Candidate& c);
};

}  // namespace vol::frame_detail
