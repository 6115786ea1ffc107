#pragma once
// What the OpenGL backend keeps on the GPU between frames: slice stacks as layers of texture arrays
// (pools, one per texture size and channel count) with their footprints' triangles, template volumes
// for volume draws, the proxy planes of volume draws, and impostors as layers of one array. Keyed by
// the core objects' addresses: the owner releases everything when the frame's GlyphResources
// generation changes (an address may then be reused).
#include <epoxy/gl.h>

#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <map>
#include <span>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "vol/scene/frame/impostor.h"
#include "vol/slicing/shading_volume.h"
#include "vol/slicing/slicer.h"

namespace vol::gl::detail {

// A vertex of a stack's footprints (or a proxy's planes) in the glyph frame, before placement.
struct StackVertex {
    glm::vec3 local;
    glm::vec2 texel;
    std::int32_t polygon;  // index in the stack (or the proxy's kept plane)
};

// The triangles of one stack: a fan per polygon, in stack order and reversed.
struct StackMesh {
    std::vector<StackVertex> vertices;
    std::vector<GLuint> forward, reversed;
    std::vector<std::size_t> polygonStarts;  // where each polygon's indices start in `forward` (one more: the end)
    std::vector<std::size_t> vertexStarts;   // where each polygon's vertices start (one more: the end)

    template <class Texel>
    void addPolygon(std::span<const glm::vec3> points, std::int32_t index, Texel texel) {
        polygonStarts.push_back(forward.size());
        vertexStarts.push_back(vertices.size());
        const auto first = static_cast<GLuint>(vertices.size());
        for (const glm::vec3& p : points) vertices.push_back({p, texel(p), index});
        for (GLuint k = 1; k + 1 < points.size(); ++k) forward.insert(forward.end(), {first, first + k, first + k + 1});
    }
    void finish();  // fills `reversed` and closes polygonStarts
    std::size_t polygonCount() const { return polygonStarts.empty() ? 0 : polygonStarts.size() - 1; }
    std::size_t bytes() const { return vertices.size() * sizeof(StackVertex) + 2 * forward.size() * sizeof(GLuint); }
};

struct TexturePool {
    GLuint texture = 0;
    int channels = 3;  // 1: material; 2: + intensity; 3: + coverage
    int size = 0;      // texels per side
    int capacity = 0;  // layers allocated
    int used = 0;      // layers taken
};

struct GpuStack {
    std::size_t pool = 0;
    int layerBase = 0;
    float alphaExponent = 1;
    StackMesh mesh;
};

struct GpuVolume {
    std::size_t pool = 0;
    int layerBase = 0;
};

struct GpuProxy {
    StackMesh mesh;
    int planes = 0;           // planes kept
    float alphaExponent = 1;
};

class Residency {
public:
    Residency();
    ~Residency();
    Residency(const Residency&) = delete;
    Residency& operator=(const Residency&) = delete;

    /// The uploaded form of a stack, uploading it on first use (`uploaded` counts uploads).
    const GpuStack& stack(const SliceStack& st, std::size_t& uploaded);
    const GpuVolume& volume(const ShadingVolume& v, std::size_t& uploaded);
    /// The proxy polygons of a volume draw, made on first use; valid until the next beginFrame().
    const GpuProxy& proxy(const glm::vec3& direction, int planes);
    std::size_t proxyCount() const { return proxies_.size(); }
    /// Called before a frame's draws are gathered: forgets the proxies when more than kMaxProxies are
    /// held (a fly-through sees ever new directions). Never during a frame: its draws point at them.
    void beginFrame();
    static constexpr std::size_t kMaxProxies = 4096;
    /// Where an impostor lies in the impostor array: a layer and the texel origin of its tile (layers
    /// of kImpostorSizes.back() texels hold one impostor of that size or several smaller ones).
    struct ImpostorSlot {
        int layer = 0, x = 0, y = 0;
    };
    ImpostorSlot impostor(const Impostor& im, std::size_t& uploaded);

    const TexturePool& pool(std::size_t i) const { return (*pools_)[i]; }
    GLuint impostorTexture() const { return impostorPool_.texture; }
    std::size_t residentStacks() const { return stacks_.size(); }
    std::size_t textureBytes() const { return textureBytes_; }
    /// Forgets every upload. keepStorage: the arrays stay allocated for the next uploads (in the next
    /// set of a ring of three, so that uploading does not wait for frames still drawing from the
    /// last), unless they hold more than `budget` bytes.
    void release(bool keepStorage = false, std::size_t budget = SIZE_MAX);

private:
    std::pair<std::size_t, int> allocateLayers(int size, int layers, int channels);

    static constexpr int kSets = 3;
    std::array<std::vector<TexturePool>, kSets> poolSets_;
    int poolSet_ = 0;
    std::vector<TexturePool>* pools_ = &poolSets_[0];
    TexturePool impostorPool_;  // RGBA32UI layers of kImpostorSizes.back() texels
    std::unordered_map<const SliceStack*, GpuStack> stacks_;
    std::unordered_map<const ShadingVolume*, GpuVolume> volumes_;
    std::unordered_map<const Impostor*, ImpostorSlot> impostors_;
    std::array<ImpostorSlot, kImpostorSizes.size()> nextTile_{};  // per size: the next free tile (layer -1: none)
    std::array<int, kImpostorSizes.size()> tilesLeft_{};
    std::map<std::tuple<float, float, float, int>, GpuProxy> proxies_;
    std::size_t textureBytes_ = 0;
    GLint maxLayers_ = 256;
};

}  // namespace vol::gl::detail
