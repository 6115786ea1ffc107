#include "vol/render_gl/detail/residency.h"

#include <algorithm>
#include <stdexcept>
#include <glm/geometric.hpp>

#include "vol/base/assert.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/slicing/shading/shading.h"
#include "vol/slicing/shading/texel_layout.h"
#include "vol/slicing/slice_plane.h"

namespace vol::gl::detail {

namespace {

// An integer texture array; integer textures are incomplete (and read 0) with a filtering minification filter.
GLuint newArray(int s, int layers, GLenum format) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D_ARRAY, t);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, format, s, s, layers);
    return t;
}

GLenum slicesFormat(int channels) { return channels == 1 ? GL_R8UI : channels == 2 ? GL_RG8UI : GL_RGB8UI; }

// Grows pool `p` to hold `capacity` layers, copying what it holds.
void grow(TexturePool& p, int capacity, GLenum format) {
    const GLuint fresh = newArray(p.size, capacity, format);
    if (p.used > 0) glCopyImageSubData(p.texture, GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, fresh, GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, p.size, p.size, p.used);
    if (p.texture) glDeleteTextures(1, &p.texture);
    p.texture = fresh;
    p.capacity = capacity;
}

}  // namespace

void StackMesh::finish() {
    reversed.clear();
    std::size_t end = forward.size();
    for (auto start = polygonStarts.rbegin(); start != polygonStarts.rend(); ++start) {
        reversed.insert(reversed.end(), forward.begin() + static_cast<std::ptrdiff_t>(*start), forward.begin() + static_cast<std::ptrdiff_t>(end));
        end = *start;
    }
    polygonStarts.push_back(forward.size());
    vertexStarts.push_back(vertices.size());
}

Residency::Residency() { glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers_); }

Residency::~Residency() {
    release();
    if (impostorPool_.texture) glDeleteTextures(1, &impostorPool_.texture);
}

void Residency::release(bool keepStorage, std::size_t budget) {
    std::size_t held = 0;  // bytes of every set
    for (const auto& set : poolSets_)
        for (const TexturePool& p : set) held += static_cast<std::size_t>(p.capacity) * p.size * p.size * p.channels;
    if (keepStorage && held > budget) {  // keep only the current set
        for (std::size_t k = 0; k < poolSets_.size(); ++k) {
            if (static_cast<int>(k) == poolSet_) continue;
            for (TexturePool& p : poolSets_[k]) glDeleteTextures(1, &p.texture);
            poolSets_[k].clear();
        }
        for (TexturePool& p : *pools_) p.used = 0;
    } else if (keepStorage) {
        poolSet_ = (poolSet_ + 1) % kSets;
        pools_ = &poolSets_[static_cast<std::size_t>(poolSet_)];
        for (TexturePool& p : *pools_) p.used = 0;
    } else {
        for (auto& set : poolSets_) {
            for (TexturePool& p : set) glDeleteTextures(1, &p.texture);
            set.clear();
        }
    }
    impostorPool_.used = 0;
    tilesLeft_ = {};
    stacks_.clear();
    volumes_.clear();
    impostors_.clear();
    proxies_.clear();
    textureBytes_ = 0;
}

std::pair<std::size_t, int> Residency::allocateLayers(int s, int layers, int channels) {
    for (std::size_t i = 0; i < pools_->size(); ++i) {
        TexturePool& p = (*pools_)[i];
        if (p.size != s || p.channels != channels) continue;
        if (p.used + layers <= p.capacity) {
            p.used += layers;
            return {i, p.used - layers};
        }
        if (p.used + layers <= maxLayers_) {
            grow(p, std::min<int>(maxLayers_, std::max(p.capacity * 2, p.used + layers)), slicesFormat(channels));
            p.used += layers;
            return {i, p.used - layers};
        }
    }
    TexturePool p;
    p.size = s;
    p.channels = channels;
    p.capacity = std::min<int>(maxLayers_, std::max(layers, 256));
    p.texture = newArray(s, p.capacity, slicesFormat(channels));
    p.used = layers;
    pools_->push_back(p);
    return {pools_->size() - 1, 0};
}

// The seam where CPU slices become GPU data (STYLE 3.3).
const GpuStack& Residency::stack(const SliceStack& st, std::size_t& uploaded) {
    if (auto it = stacks_.find(&st); it != stacks_.end()) return it->second;
    ++uploaded;
    GpuStack g;
    const int s = st.textureSize;
    const int layers = std::max<int>(1, static_cast<int>(st.polygons.size()));
    VOL_ASSERT(layers <= maxLayers_, "gl::Renderer: more planes than GL_MAX_ARRAY_TEXTURE_LAYERS");
    g.alphaExponent = st.spacing / shading::referenceSpacing();
    // The channels the shader reads: unshaded stacks hold intensity 1, and coverage is partial only with slab samples.
    const int channels = st.slabSamples > 1 ? 3 : st.shading != Shading::None ? 2 : 1;
    std::tie(g.pool, g.layerBase) = allocateLayers(s, layers, channels);
    glBindTexture(GL_TEXTURE_2D_ARRAY, (*pools_)[g.pool].texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    static_assert(sizeof(SliceTexel) == 3);
    // Only the occupied rectangle of each layer and one texel around it (empty: what the footprint's
    // margin samples); the rest of the layer is never sampled.
    std::vector<std::uint8_t> packed;
    const GLenum format = channels == 1 ? GL_RED_INTEGER : channels == 2 ? GL_RG_INTEGER : GL_RGB_INTEGER;
    for (std::size_t i = 0; i < st.polygons.size(); ++i) {
        const TexelBounds& b = st.occupied[i];
        if (b.empty()) continue;
        const int x0 = std::max(0, b.minX - 1), x1 = std::min(s - 1, b.maxX + 1);
        const int y0 = std::max(0, b.minY - 1), y1 = std::min(s - 1, b.maxY + 1);
        packed.resize(static_cast<std::size_t>(x1 - x0 + 1) * (y1 - y0 + 1) * channels);
        std::uint8_t* out = packed.data();
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const SliceTexel& t = st.texel(i, x, y);
                *out++ = t.material;
                if (channels >= 2) *out++ = t.intensity;
                if (channels == 3) *out++ = t.coverage;
            }
        glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, x0, y0, g.layerBase + static_cast<GLint>(i), x1 - x0 + 1, y1 - y0 + 1, 1, format,
                        GL_UNSIGNED_BYTE, packed.data());
    }
    // Each footprint (the polygon's occupied part) as a fan; its texel coordinates from the polygon's rectangle.
    for (std::size_t i = 0; i < st.polygons.size(); ++i) {
        const SlicePolygon& p = st.polygons[i];
        const SliceFootprint& f = st.footprints[i];
        const float invX = static_cast<float>(s) / glm::dot(p.axisX, p.axisX);
        const float invY = static_cast<float>(s) / glm::dot(p.axisY, p.axisY);
        g.mesh.addPolygon(std::span<const glm::vec3>(f.vertices.data(), static_cast<std::size_t>(f.count)), static_cast<std::int32_t>(i),
                          [&](const glm::vec3& q) {
                              const glm::vec3 rel = q - p.origin;
                              return glm::vec2(glm::dot(rel, p.axisX) * invX, glm::dot(rel, p.axisY) * invY);
                          });
    }
    g.mesh.finish();
    textureBytes_ += st.polygons.size() * static_cast<std::size_t>(s) * s * static_cast<std::size_t>(channels);
    return stacks_.emplace(&st, std::move(g)).first->second;
}

// Volume draws: the template's labels and normal codes as d layers (STYLE 3.3's other seam).
const GpuVolume& Residency::volume(const ShadingVolume& volume, std::size_t& uploaded) {
    if (auto it = volumes_.find(&volume); it != volumes_.end()) return it->second;
    ++uploaded;
    const int d = volume.dim();
    VOL_ASSERT(d <= maxLayers_, "gl::Renderer: volume resolution above GL_MAX_ARRAY_TEXTURE_LAYERS");
    GpuVolume g;
    std::tie(g.pool, g.layerBase) = allocateLayers(d, d, 2);
    std::vector<std::uint8_t> texels(static_cast<std::size_t>(d) * d * d * 2);
    std::size_t at = 0;
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i, ++at) {
                const std::uint16_t v = volume.voxel(volume.brickIndex(i, j, k));
                texels[at * 2] = static_cast<std::uint8_t>(v & 0xFF);
                texels[at * 2 + 1] = static_cast<std::uint8_t>(v >> 8);
            }
    glBindTexture(GL_TEXTURE_2D_ARRAY, (*pools_)[g.pool].texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, g.layerBase, d, d, d, GL_RG_INTEGER, GL_UNSIGNED_BYTE, texels.data());
    textureBytes_ += texels.size();
    return volumes_.emplace(&volume, g).first->second;
}

void Residency::beginFrame() {
    if (proxies_.size() > kMaxProxies) proxies_.clear();
}

// Volume draws: view-aligned proxy polygons, cut by the core (GL never recomputes geometry).
const GpuProxy& Residency::proxy(const glm::vec3& n, int planes) {
    const auto key = std::make_tuple(n.x, n.y, n.z, planes);
    if (auto it = proxies_.find(key); it != proxies_.end()) return it->second;
    GpuProxy g;
    int kept = 0;
    for (float t : volumePlaneOffsets(n, planes)) {
        const SlicePolygon p = cutCube(n, t);
        g.mesh.addPolygon(std::span<const glm::vec3>(p.vertices.data(), static_cast<std::size_t>(p.count)), kept,
                          [](const glm::vec3&) { return glm::vec2(0.0f); });
        ++kept;
    }
    g.mesh.finish();
    g.planes = kept;
    g.alphaExponent = volumeAlphaExponent(n, planes);
    return proxies_.emplace(key, std::move(g)).first->second;
}

Residency::ImpostorSlot Residency::impostor(const Impostor& im, std::size_t& uploaded) {
    if (auto it = impostors_.find(&im); it != impostors_.end()) return it->second;
    ++uploaded;
    TexturePool& p = impostorPool_;
    const int side = kImpostorSizes.back();
    if (p.size == 0) p.size = side, p.channels = 16;
    std::size_t cls = 0;
    while (cls + 1 < kImpostorSizes.size() && kImpostorSizes[cls] < im.size) ++cls;
    const int tile = kImpostorSizes[cls], perRow = side / tile;
    if (tilesLeft_[cls] == 0) {  // a fresh layer for this size
        if (p.used + 1 > p.capacity) {
            if (p.used + 1 > maxLayers_) throw std::runtime_error("gl::Renderer: more impostors in one frame than the impostor array holds");
            grow(p, std::min<int>(maxLayers_, std::max(16, p.capacity * 2)), GL_RGBA32UI);
        }
        nextTile_[cls] = {p.used++, 0, 0};
        tilesLeft_[cls] = perRow * perRow;
    }
    const int index = perRow * perRow - tilesLeft_[cls]--;
    const ImpostorSlot slot{nextTile_[cls].layer, (index % perRow) * tile, (index / perRow) * tile};
    // Four words per texel: the impostor texel layout (slicing/shading/texel_layout.inc).
    std::vector<std::uint32_t> texels(static_cast<std::size_t>(im.size) * im.size * 4);
    for (std::size_t i = 0; i < im.texels.size(); ++i) {
        const std::array<std::uint32_t, 4> words = shading::encodeImpostorTexel(im.texels[i]);
        std::copy(words.begin(), words.end(), texels.begin() + static_cast<std::ptrdiff_t>(i * 4));
    }
    glBindTexture(GL_TEXTURE_2D_ARRAY, p.texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, slot.x, slot.y, slot.layer, im.size, im.size, 1, GL_RGBA_INTEGER, GL_UNSIGNED_INT,
                    texels.data());
    textureBytes_ += texels.size() * sizeof(std::uint32_t);
    return impostors_.emplace(&im, slot).first->second;
}

}  // namespace vol::gl::detail
