#include "vol/render_gl/gl_renderer.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <map>
#include <stdexcept>
#include <tuple>
#include <span>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <unordered_map>
#include <vector>

#include "vol/base/assert.h"
#include "vol/render_cpu/software_renderer.h"
#include "vol/render_gl/detail/shaders.h"
#include "vol/scene/overlay.h"
#include "vol/slicing/shading_volume.h"
#include "vol/slicing/slice_plane.h"

namespace vol::gl {

namespace {

constexpr float kReferenceSpacing = 2.0f / 16.0f;  // as render_cpu: opacity calibrated for 16 planes

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Throws with the info log when a shader or program object failed (status false), deleting it first.
void throwUnless(GLint status, GLuint object, void (*getLog)(GLuint, GLsizei, GLsizei*, GLchar*), void (*destroy)(GLuint),
                 const std::string& what) {
    if (status) return;
    char log[4096] = {};
    getLog(object, sizeof log, nullptr, log);
    destroy(object);
    throw std::runtime_error(fmt::format("gl::Renderer: {}: {}", what, log));
}

GLuint compile(GLenum kind, const char* source, const char* name) {
    GLuint s = glCreateShader(kind);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    throwUnless(ok, s, glGetShaderInfoLog, glDeleteShader, fmt::format("shader {} failed to compile", name));
    return s;
}

GLuint link(const std::string& vertex, const std::string& fragment, const char* name) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex.c_str(), name), fs = compile(GL_FRAGMENT_SHADER, fragment.c_str(), name);
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    throwUnless(ok, p, glGetProgramInfoLog, glDeleteProgram, fmt::format("program {} failed to link", name));
    return p;
}

constexpr int kPaletteTexels = 8;  // per glyph in uPalettes (shaders.h)
static_assert(kMaxMaterials + 1 <= kPaletteTexels);

// A vertex of a frame: every glyph's triangles are written out in world space each frame, in draw
// order, and drawn with one glDrawElements per texture pool. (llvmpipe pays tens of microseconds per
// instance of an instanced draw, which at 1000 glyphs cost more than writing the vertices.) Two
// layouts: the full one for hardware slicing and the texture feature, the compact one otherwise.
struct FrameVertex {
    glm::vec3 world;
    glm::vec3 local;      // glyph frame: the texture feature's cells, and hardware slicing's sample point
    glm::vec3 direction;  // hardware slicing: the view direction in the glyph frame
    glm::vec2 texel;      // texel coordinates in the slice texture
    std::int32_t layer;   // layer in the texture pool, or (hardware slicing) the plane index
    std::uint32_t palette;  // the glyph's first texel in the palettes (straight or baked)
    float alphaExponent;  // stack spacing / (2 / 16)
    std::int32_t planes;  // hardware slicing: planes of the proxy stack
    std::int32_t layerBase;  // hardware slicing: first layer of the template volume
};

struct CompactVertex {
    glm::vec3 world;
    glm::vec2 texel;
    std::int32_t layer;
    std::uint32_t palette;
    float alphaExponent;
};
static_assert(sizeof(CompactVertex) == 32 && sizeof(FrameVertex) == 64);

// A vertex of a stack's footprints in the glyph frame, before placement.
struct StackVertex {
    glm::vec3 local;
    glm::vec2 texel;
    std::int32_t polygon;  // index in the stack
};

// The triangles of one stack: a fan per footprint, in stack order and reversed.
struct StackMesh {
    std::vector<StackVertex> vertices;
    std::vector<GLuint> forward, reversed;
    std::vector<std::size_t> polygonStarts;  // where each polygon's indices start in `forward`

    // Adds one convex polygon (a fan) as polygon `index`.
    template <class Texel>
    void addPolygon(std::span<const glm::vec3> points, std::int32_t index, Texel texel) {
        polygonStarts.push_back(forward.size());
        const auto first = static_cast<GLuint>(vertices.size());
        for (const glm::vec3& p : points) vertices.push_back({p, texel(p), index});
        for (GLuint k = 1; k + 1 < points.size(); ++k) forward.insert(forward.end(), {first, first + k, first + k + 1});
    }
    // Fills `reversed`: the polygons of `forward` in the opposite order.
    void finish() {
        reversed.clear();
        std::size_t end = forward.size();
        for (auto start = polygonStarts.rbegin(); start != polygonStarts.rend(); ++start) {
            reversed.insert(reversed.end(), forward.begin() + static_cast<std::ptrdiff_t>(*start), forward.begin() + static_cast<std::ptrdiff_t>(end));
            end = *start;
        }
    }
    std::size_t bytes() const { return vertices.size() * sizeof(StackVertex) + 2 * forward.size() * sizeof(GLuint); }
};
// Slice textures of one texture size, as layers of one 2D texture array (so that a frame binds one
// texture and issues one draw, rather than a bind and a draw per glyph: llvmpipe pays for each).
struct TexturePool {
    GLuint texture = 0;
    int channels = 3;  // 1: material (unshaded, full coverage); 2: + intensity; 3: + coverage (slab samples)
    int size = 0;      // s
    int capacity = 0;  // layers allocated
    int used = 0;      // layers taken
};

// Where one uploaded SliceStack lives: its layers in a pool; and its footprints' triangles.
struct GpuStack {
    std::size_t pool = 0;
    int layerBase = 0;
    float alphaExponent = 1;
    StackMesh mesh;
    std::size_t bytes = 0;
};

// Hardware slicing: a template volume as d layers of a d x d pool (r label, g normal code).
struct GpuVolume {
    std::size_t pool = 0;
    int layerBase = 0;
};

// Hardware slicing: the proxy polygons of one view direction (glyph frame), no textures.
struct GpuProxy {
    StackMesh mesh;
    int planes = 0;           // polygons kept
    float alphaExponent = 1;  // spacing / (2 / 16)
};

// What one glyph draws this frame.
struct GlyphDraw {
    std::size_t glyph = 0;
    const StackMesh* mesh = nullptr;
    bool reversed = false;
    std::size_t pool = 0;
    int layerBase = 0;
    float alphaExponent = 1;
    glm::vec3 direction{0};
    int planes = 0;
    bool hardware = false;
    std::size_t firstVertex = 0, firstIndex = 0;  // in the frame's buffers
    std::uint32_t palette = 0;                    // first palette texel
    int bakedLevel = -1;                          // the baked palettes matching alphaExponent, if any
};

std::uint64_t hashBytes(std::uint64_t h, const void* data, std::size_t n) {
    // FNV-1a over 8-byte words, then the tail.
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        std::uint64_t w;
        std::memcpy(&w, p + i, 8);
        h = (h ^ w) * 1099511628211ull;
    }
    for (; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

}  // namespace

// One compiled variant of the glyph program (detail::GlyphVariant) and its uniforms.
struct GlyphProgram {
    GLuint id = 0;
    GLint viewProj = -1, textureSize = -1, ambient = -1, specular = -1, texturedMask = -1, slabSamples = -1;
};

// Buffers written once per frame, in a ring: writing into a buffer that a frame still being drawn
// reads makes llvmpipe wait for that frame, so each frame takes the next set; mapped without the
// driver's synchronization, after waiting for the fence of the frame that last used it.
struct FrameBuffers {
    GLuint vertices = 0, indices = 0;
    std::size_t vertexCapacity = 0, indexCapacity = 0;
    GLsync fence = nullptr;
};
constexpr int kFrameRing = 3;
constexpr std::size_t kLargeFrameBytes = std::size_t{64} << 20;  // default of Renderer::setLargeFrameBytes

struct Renderer::Impl {
    GLuint lineProgram = 0;
    GLint uLineViewProj = -1;
    std::map<int, GlyphProgram> programs;  // by GlyphVariant::key()
    GLuint paletteBuffer = 0, paletteTexture = 0, glyphVao = 0, lineVao = 0;
    std::array<FrameBuffers, kFrameRing> ring;
    std::array<GLuint, kFrameRing> lineRing{};
    int frameIndex = 0;
    std::size_t largeFrameBytes = kLargeFrameBytes;
    std::size_t paletteCapacity = 0;
    std::uint64_t sceneHash = 0;
    std::size_t sceneGlyphs = SIZE_MAX;
    std::vector<Placement> placements;             // of the uploaded glyphs
    bool anySpecular = false, anyTexture = false;  // of the uploaded glyphs
    std::size_t bakedBase = 0;                     // first texel of the baked palettes (level 0; level l follows)
    std::array<float, NavigationLod::kLevels> bakedExponents{};  // the opacity exponent of each level
    const GlyphResources* resources = nullptr;
    std::uint64_t generation = 0;
    // Texture pools in sets, a ring of them: when a new view drops every stack, the next set is
    // filled, so that uploading does not wait for frames still drawing from the last one.
    std::array<std::vector<TexturePool>, kFrameRing> poolSets;
    int poolSet = 0;
    std::vector<TexturePool>* pools = &poolSets[0];
    std::unordered_map<const SliceStack*, GpuStack> stacks;
    std::unordered_map<const TemplateSlices*, GpuVolume> volumes;
    std::map<std::tuple<float, float, float, int>, GpuProxy> proxies;
    std::size_t textureBytes = 0;
    GLint maxLayers = 256;

    Impl() {
        lineProgram = link(detail::kLineVertex, detail::kLineFragment, "line");
        uLineViewProj = glGetUniformLocation(lineProgram, "uViewProj");
        glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);
        glGenBuffers(1, &paletteBuffer);
        glGenTextures(1, &paletteTexture);
        for (FrameBuffers& f : ring) glGenBuffers(1, &f.vertices), glGenBuffers(1, &f.indices);
        glGenBuffers(kFrameRing, lineRing.data());
        glGenVertexArrays(1, &glyphVao);  // attributes per frame: bindLayout()
        glGenVertexArrays(1, &lineVao);
        glBindVertexArray(lineVao);
        glEnableVertexAttribArray(0);
        glVertexAttribFormat(0, 3, GL_FLOAT, GL_FALSE, 0);
        glVertexAttribBinding(0, 0);
        glEnableVertexAttribArray(1);
        glVertexAttribFormat(1, 4, GL_FLOAT, GL_FALSE, 3 * sizeof(float));
        glVertexAttribBinding(1, 0);
        glBindVertexArray(0);
        program({});  // the plain variant: a shader error shows at construction
    }

    ~Impl() {
        releaseStacks();
        for (auto& [key, p] : programs) glDeleteProgram(p.id);
        glDeleteProgram(lineProgram);
        glDeleteTextures(1, &paletteTexture);
        glDeleteBuffers(1, &paletteBuffer);
        for (FrameBuffers& f : ring) {
            glDeleteBuffers(1, &f.vertices), glDeleteBuffers(1, &f.indices);
            if (f.fence) glDeleteSync(f.fence);
        }
        glDeleteBuffers(kFrameRing, lineRing.data());
        glDeleteVertexArrays(1, &glyphVao);
        glDeleteVertexArrays(1, &lineVao);
    }

    // The glyph program of a variant, compiled on first use.
    const GlyphProgram& program(const detail::GlyphVariant& v) {
        if (auto it = programs.find(v.key()); it != programs.end()) return it->second;
        const std::string defines = detail::glyphDefines(v);
        GlyphProgram p;
        p.id = link(defines + detail::kGlyphVertex, defines + detail::kGlyphFragment, "glyph");
        p.viewProj = glGetUniformLocation(p.id, "uViewProj");
        p.textureSize = glGetUniformLocation(p.id, "uTextureSize");
        p.ambient = glGetUniformLocation(p.id, "uAmbient");
        p.specular = glGetUniformLocation(p.id, "uSpecular");
        p.texturedMask = glGetUniformLocation(p.id, "uTexturedMask");
        p.slabSamples = glGetUniformLocation(p.id, "uSlabSamples");
        glUseProgram(p.id);
        glUniform1i(glGetUniformLocation(p.id, "uSlices"), 0);
        glUniform1i(glGetUniformLocation(p.id, "uPalettes"), 1);
        if (const GLint normals = glGetUniformLocation(p.id, "uNormals"); normals >= 0)
            glUniform3fv(normals, 256, &normalTable()[0].x);
        glUseProgram(0);
        return programs.emplace(v.key(), p).first->second;
    }

    // Forgets every upload. keepStorage: the texture arrays stay allocated for the next uploads (a new
    // view reslices everything: reusing the storage saves reallocating and growing it every frame).
    void releaseStacks(bool keepStorage = false, std::size_t budget = SIZE_MAX) {
        std::size_t held = 0;  // bytes of every set
        for (const auto& set : poolSets)
            for (const TexturePool& p : set) held += static_cast<std::size_t>(p.capacity) * p.size * p.size * p.channels;
        if (keepStorage && held > budget) {  // keep only the current set
            for (std::size_t k = 0; k < poolSets.size(); ++k) {
                if (static_cast<int>(k) == poolSet) continue;
                for (TexturePool& p : poolSets[k]) glDeleteTextures(1, &p.texture);
                poolSets[k].clear();
            }
            for (TexturePool& p : *pools) p.used = 0;
        } else if (keepStorage) {
            poolSet = (poolSet + 1) % kFrameRing;
            pools = &poolSets[static_cast<std::size_t>(poolSet)];
            for (TexturePool& p : *pools) p.used = 0;
        } else {
            for (auto& set : poolSets) {
                for (TexturePool& p : set) glDeleteTextures(1, &p.texture);
                set.clear();
            }
        }
        stacks.clear();
        volumes.clear();
        proxies.clear();
        textureBytes = 0;
    }

    // Grows a buffer to at least `bytes`, keeping its first `keep` bytes.
    static void reserve(GLuint& buffer, std::size_t& capacity, std::size_t bytes, std::size_t keep, GLenum usage) {
        if (bytes <= capacity && buffer) return;
        const std::size_t grown = std::max(bytes, capacity * 2);
        GLuint fresh = 0;
        glGenBuffers(1, &fresh);
        glBindBuffer(GL_COPY_WRITE_BUFFER, fresh);
        glBufferData(GL_COPY_WRITE_BUFFER, static_cast<GLsizeiptr>(grown), nullptr, usage);
        if (keep > 0 && buffer) {
            glBindBuffer(GL_COPY_READ_BUFFER, buffer);
            glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0, static_cast<GLsizeiptr>(keep));
        }
        if (buffer) glDeleteBuffers(1, &buffer);
        buffer = fresh;
        capacity = grown;
    }

    // A run of `layers` free layers of size s: the pool index and first layer.
    // An integer texture is incomplete (and reads 0) with a filtering minification filter.
    static GLuint newArray(int s, int layers, int channels) {
        GLuint t = 0;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D_ARRAY, t);
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, channels == 1 ? GL_R8UI : channels == 2 ? GL_RG8UI : GL_RGB8UI, s, s, layers);
        return t;
    }

    std::pair<std::size_t, int> allocateLayers(int s, int layers, int channels) {
        for (std::size_t i = 0; i < pools->size(); ++i) {
            TexturePool& p = (*pools)[i];
            if (p.size != s || p.channels != channels) continue;
            if (p.used + layers <= p.capacity) {
                p.used += layers;
                return {i, p.used - layers};
            }
            if (p.used + layers <= maxLayers) {  // grow this pool, copying what it holds
                const int capacity = std::min<int>(maxLayers, std::max(p.capacity * 2, p.used + layers));
                const GLuint fresh = newArray(s, capacity, channels);
                if (p.used > 0) glCopyImageSubData(p.texture, GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, fresh, GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, s, s, p.used);
                glDeleteTextures(1, &p.texture);
                p.texture = fresh;
                p.capacity = capacity;
                p.used += layers;
                return {i, p.used - layers};
            }
        }
        TexturePool p;
        p.size = s;
        p.channels = channels;
        p.capacity = std::min<int>(maxLayers, std::max(layers, 256));
        p.texture = newArray(s, p.capacity, channels);
        p.used = layers;
        pools->push_back(p);
        return {pools->size() - 1, 0};
    }

    // The seam where CPU slices become GPU data (STYLE 3.3).
    GpuStack upload(const SliceStack& st) {
        GpuStack g;
        const int s = st.textureSize;
        const int layers = std::max<int>(1, static_cast<int>(st.polygons.size()));
        VOL_ASSERT(layers <= maxLayers, "gl::Renderer::upload(): more planes than GL_MAX_ARRAY_TEXTURE_LAYERS");
        g.alphaExponent = st.spacing / kReferenceSpacing;
        // The channels the shader reads: unshaded stacks hold intensity 1, and coverage is partial only with slab samples.
        const int channels = st.slabSamples > 1 ? 3 : st.shading != Shading::None ? 2 : 1;
        std::tie(g.pool, g.layerBase) = allocateLayers(s, layers, channels);
        glBindTexture(GL_TEXTURE_2D_ARRAY, (*pools)[g.pool].texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        static_assert(sizeof(SliceTexel) == 3);
        // Only the occupied rectangle of each layer, and one texel around it (empty: what the footprint's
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
        g.bytes = st.polygons.size() * static_cast<std::size_t>(s) * s * static_cast<std::size_t>(channels);
        textureBytes += g.bytes;
        return g;
    }

    // Hardware slicing: the template's labels and normal codes as d layers (STYLE 3.3's other seam).
    GpuVolume upload(const ShadingVolume& volume) {
        const int d = volume.dim();
        VOL_ASSERT(d <= maxLayers, "gl::Renderer: volume resolution above GL_MAX_ARRAY_TEXTURE_LAYERS");
        GpuVolume g;
        std::tie(g.pool, g.layerBase) = allocateLayers(d, d, 2);
        std::vector<std::uint8_t> texels(static_cast<std::size_t>(d) * d * d * 2);
        const auto labels = volume.labels().data();
        std::size_t at = 0;
        for (int k = 0; k < d; ++k)
            for (int j = 0; j < d; ++j)
                for (int i = 0; i < d; ++i, ++at) {
                    texels[at * 2] = labels[at];
                    texels[at * 2 + 1] = volume.normalCode(i, j, k);
                }
        glBindTexture(GL_TEXTURE_2D_ARRAY, (*pools)[g.pool].texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, g.layerBase, d, d, d, GL_RG_INTEGER, GL_UNSIGNED_BYTE, texels.data());
        textureBytes += texels.size();
        return g;
    }

    // Hardware slicing: view-aligned proxy polygons, cut by the core (GL never recomputes geometry).
    const GpuProxy& proxy(const glm::vec3& n, int planes) {
        const auto key = std::make_tuple(n.x, n.y, n.z, planes);
        if (auto it = proxies.find(key); it != proxies.end()) return it->second;
        GpuProxy g;
        int kept = 0;
        for (float t : planeOffsets(n, planes)) {
            const SlicePolygon p = cutCube(n, t);
            if (p.count < 3) continue;
            g.mesh.addPolygon(std::span<const glm::vec3>(p.vertices.data(), static_cast<std::size_t>(p.count)), kept,
                              [](const glm::vec3&) { return glm::vec2(0.0f); });
            ++kept;
        }
        g.mesh.finish();
        g.planes = kept;
        g.alphaExponent = 2.0f * supportExtent(n) / static_cast<float>(planes) / kReferenceSpacing;
        return proxies.emplace(key, std::move(g)).first->second;
    }

    void uploadGlyphs(const Scene& scene) {
        std::uint64_t h = 1469598103934665603ull;
        h = hashBytes(h, &scene.type, sizeof scene.type);
        h = hashBytes(h, scene.glyphs.data(), scene.glyphs.size() * sizeof(GlyphInstance));
        const ScenePreferences& p = scene.prefs;
        h = hashBytes(h, &p.glyphSize, sizeof p.glyphSize);
        h = hashBytes(h, &p.poseLevels, sizeof p.poseLevels);
        h = hashBytes(h, &p.colours.mode, sizeof p.colours.mode);
        h = hashBytes(h, &p.colours.quantizeSteps, sizeof p.colours.quantizeSteps);
        h = hashBytes(h, &p.colours.glassOpacity, sizeof p.colours.glassOpacity);
        h = hashBytes(h, p.colours.hues.data(), sizeof p.colours.hues);
        h = hashBytes(h, &p.navigation.planes, sizeof p.navigation.planes);
        if (h == sceneHash && sceneGlyphs == scene.glyphs.size()) return;
        sceneHash = h;
        sceneGlyphs = scene.glyphs.size();
        placements.resize(scene.glyphs.size());
        // Straight palettes for every glyph, then the baked ones (shaders.h) for each navigation level of
        // detail, whose axis stacks' spacing 2 / planes gives the opacity exponent (2 / planes) / (2 / 16).
        bakedBase = scene.glyphs.size() * kPaletteTexels;
        for (int l = 0; l < NavigationLod::kLevels; ++l)
            bakedExponents[static_cast<std::size_t>(l)] =
                2.0f / static_cast<float>(GlyphResources::navigationPlanes(p, l)) / kReferenceSpacing;
        std::vector<glm::vec4> palettes((1 + NavigationLod::kLevels) * bakedBase, glm::vec4(0.0f));
        anySpecular = anyTexture = false;
        for (std::size_t i = 0; i < placements.size(); ++i) {
            const GlyphInstance& g = scene.glyphs[i];
            placements[i] = placeGlyph(g, p);
            const Palette pal = scene.type->palette(g.values, p.colours);
            glm::vec4* out = &palettes[i * kPaletteTexels];
            // Opacity as log2(1 - a), so that the shader's 1 - (1 - a)^exponent is one exp2. An opaque
            // material (log2 0 = -inf) gets -1e30: exp2 of any positive multiple is 0, as pow(0, e) is.
            for (int m = 1; m <= kMaxMaterials; ++m)
                out[m] = glm::vec4(pal[m].r, pal[m].g, pal[m].b, std::max(std::log2(std::max(1.0f - pal[m].a, 0.0f)), -1e30f));
            out[0] = glm::vec4(g[Feature::Specular], g[Feature::Texture], 0.0f, 0.0f);
            for (std::size_t l = 0; l < bakedExponents.size(); ++l) {
                glm::vec4* baked = out + bakedBase * (l + 1);
                for (int m = 1; m <= kMaxMaterials; ++m) {
                    const float alpha = 1.0f - std::pow(std::max(1.0f - pal[m].a, 0.0f), bakedExponents[l]);
                    baked[m] = glm::vec4(pal[m].r * alpha, pal[m].g * alpha, pal[m].b * alpha, alpha);
                }
                baked[0] = out[0];
            }
            anySpecular = anySpecular || g[Feature::Specular] > 0.0f;
            anyTexture = anyTexture || g[Feature::Texture] > 0.0f;
        }
        const std::size_t paletteBytes = std::max<std::size_t>(palettes.size(), kPaletteTexels) * sizeof(glm::vec4);
        if (paletteBytes > paletteCapacity) {  // a buffer texture keeps its buffer: respecify both
            paletteCapacity = std::max(paletteBytes, paletteCapacity * 2);
            glBindBuffer(GL_TEXTURE_BUFFER, paletteBuffer);
            glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(paletteCapacity), nullptr, GL_DYNAMIC_DRAW);
            glBindTexture(GL_TEXTURE_BUFFER, paletteTexture);
            glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, paletteBuffer);
            glBindTexture(GL_TEXTURE_BUFFER, 0);
        }
        glBindBuffer(GL_TEXTURE_BUFFER, paletteBuffer);
        glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(palettes.size() * sizeof(glm::vec4)), palettes.data());
        glBindBuffer(GL_TEXTURE_BUFFER, 0);
    }

    // Writes every glyph's triangles for this frame into the next ring buffers (parallel over glyphs),
    // in the compact layout unless `full`.
    FrameBuffers& writeFrame(const std::vector<GlyphDraw>& draws, std::size_t vertexCount, std::size_t indexCount, bool full) {
        const std::size_t stride = full ? sizeof(FrameVertex) : sizeof(CompactVertex);
        // A large frame (a hundred thousand glyphs) takes one set of buffers, frees the others and waits for
        // the frame before it: memory stays one frame's worth where the ring would hold three.
        const bool large = vertexCount * stride > largeFrameBytes;
        if (large) {
            for (std::size_t k = 1; k < ring.size(); ++k) releaseFrameBuffers(ring[k]);
            frameIndex = 0;
        }
        FrameBuffers& f = ring[static_cast<std::size_t>(frameIndex)];
        frameIndex = large ? 0 : (frameIndex + 1) % kFrameRing;
        waitUntilUnused(f);
        // Through GL_COPY_WRITE_BUFFER: binding the element array buffer would change the bound vertex array.
        auto map = [](GLuint buffer, std::size_t& capacity, std::size_t bytes) -> void* {
            constexpr GLenum target = GL_COPY_WRITE_BUFFER;
            glBindBuffer(target, buffer);
            if (bytes > capacity) {
                capacity = std::max(bytes, capacity + capacity / 2);
                glBufferData(target, static_cast<GLsizeiptr>(capacity), nullptr, GL_STREAM_DRAW);
            }
            if (bytes == 0) return nullptr;
            return glMapBufferRange(target, 0, static_cast<GLsizeiptr>(bytes),
                                    GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_UNSYNCHRONIZED_BIT);
        };
        auto* vertices = static_cast<unsigned char*>(map(f.vertices, f.vertexCapacity, vertexCount * stride));
        auto* indices = static_cast<GLuint*>(map(f.indices, f.indexCapacity, indexCount * sizeof(GLuint)));
        if (vertices && indices) {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, draws.size(), 64), [&](const tbb::blocked_range<std::size_t>& r) {
                for (std::size_t i = r.begin(); i != r.end(); ++i) {
                    const GlyphDraw& d = draws[i];
                    const Placement& pl = placements[d.glyph];
                    if (full) {
                        auto* out = reinterpret_cast<FrameVertex*>(vertices) + d.firstVertex;
                        for (const StackVertex& v : d.mesh->vertices)
                            *out++ = {pl.toWorld(v.local), v.local, d.direction, v.texel, d.hardware ? v.polygon : d.layerBase + v.polygon,
                                      d.palette, d.alphaExponent, d.planes, d.layerBase};
                    } else {
                        auto* out = reinterpret_cast<CompactVertex*>(vertices) + d.firstVertex;
                        for (const StackVertex& v : d.mesh->vertices)
                            *out++ = {pl.toWorld(v.local), v.texel, d.layerBase + v.polygon, d.palette, d.alphaExponent};
                    }
                    const std::vector<GLuint>& src = d.reversed ? d.mesh->reversed : d.mesh->forward;
                    const auto base = static_cast<GLuint>(d.firstVertex);
                    GLuint* idx = indices + d.firstIndex;
                    for (GLuint k : src) *idx++ = k + base;
                }
            });
        }
        for (auto [buffer, mapped] : {std::pair{f.vertices, vertices != nullptr}, std::pair{f.indices, indices != nullptr}}) {
            if (!mapped) continue;
            glBindBuffer(GL_COPY_WRITE_BUFFER, buffer);
            glUnmapBuffer(GL_COPY_WRITE_BUFFER);
        }
        return f;
    }

    // Waits until the frame that last used a set of buffers is done with them.
    static void waitUntilUnused(FrameBuffers& f) {
        if (!f.fence) return;
        while (glClientWaitSync(f.fence, GL_SYNC_FLUSH_COMMANDS_BIT, 1'000'000'000) == GL_TIMEOUT_EXPIRED) {
        }
        glDeleteSync(f.fence);
        f.fence = nullptr;
    }

    // Waits for the frame that last used a set of buffers, then frees their storage.
    static void releaseFrameBuffers(FrameBuffers& f) {
        waitUntilUnused(f);
        for (GLuint b : {f.vertices, f.indices}) {
            glBindBuffer(GL_COPY_WRITE_BUFFER, b);
            glBufferData(GL_COPY_WRITE_BUFFER, 0, nullptr, GL_STREAM_DRAW);
        }
        f.vertexCapacity = f.indexCapacity = 0;
    }

    // The glyph vertex array's attributes for one layout (shaders.h reads the ones it declares).
    void bindLayout(GLuint buffer, bool full) {
        glBindVertexArray(glyphVao);
        auto attribute = [](GLuint index, GLint size, GLenum type, bool integer, std::size_t offset) {
            glEnableVertexAttribArray(index);
            if (integer) glVertexAttribIFormat(index, size, type, static_cast<GLuint>(offset));
            else glVertexAttribFormat(index, size, type, GL_FALSE, static_cast<GLuint>(offset));
            glVertexAttribBinding(index, 0);
        };
        if (full) {
            attribute(0, 3, GL_FLOAT, false, offsetof(FrameVertex, world));
            attribute(1, 3, GL_FLOAT, false, offsetof(FrameVertex, local));
            attribute(2, 3, GL_FLOAT, false, offsetof(FrameVertex, direction));
            attribute(3, 2, GL_FLOAT, false, offsetof(FrameVertex, texel));
            attribute(4, 1, GL_INT, true, offsetof(FrameVertex, layer));
            attribute(5, 1, GL_UNSIGNED_INT, true, offsetof(FrameVertex, palette));
            attribute(6, 1, GL_FLOAT, false, offsetof(FrameVertex, alphaExponent));
            attribute(7, 1, GL_INT, true, offsetof(FrameVertex, planes));
            attribute(8, 1, GL_INT, true, offsetof(FrameVertex, layerBase));
        } else {
            attribute(0, 3, GL_FLOAT, false, offsetof(CompactVertex, world));
            attribute(3, 2, GL_FLOAT, false, offsetof(CompactVertex, texel));
            attribute(4, 1, GL_INT, true, offsetof(CompactVertex, layer));
            attribute(5, 1, GL_UNSIGNED_INT, true, offsetof(CompactVertex, palette));
            attribute(6, 1, GL_FLOAT, false, offsetof(CompactVertex, alphaExponent));
            for (GLuint unused : {1u, 2u, 7u, 8u}) glDisableVertexAttribArray(unused);
        }
        glBindVertexBuffer(0, buffer, 0, static_cast<GLsizei>(full ? sizeof(FrameVertex) : sizeof(CompactVertex)));
    }

    void drawLines(const std::vector<float>& vertices, const glm::mat4& vp) {
        if (vertices.empty()) return;
        // A fresh buffer each time (small): rewriting one an earlier frame reads would wait for it.
        const GLuint buffer = lineRing[static_cast<std::size_t>(frameIndex)];
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(), GL_STREAM_DRAW);
        glUseProgram(lineProgram);
        glUniformMatrix4fv(uLineViewProj, 1, GL_FALSE, &vp[0][0]);
        glBindVertexArray(lineVao);
        glBindVertexBuffer(0, buffer, 0, 7 * sizeof(float));
        glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices.size() / 7));
        glBindVertexArray(0);
    }
};

namespace {
void addLine(std::vector<float>& v, const glm::vec3& a, const glm::vec3& b, const glm::vec4& premultiplied) {
    for (const glm::vec3& p : {a, b}) {
        v.insert(v.end(), {p.x, p.y, p.z});
        v.insert(v.end(), {premultiplied.r, premultiplied.g, premultiplied.b, premultiplied.a});
    }
}
}  // namespace

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

void Renderer::releaseTextures() { impl_->releaseStacks(); }

void Renderer::setLargeFrameBytes(std::size_t bytes) { impl_->largeFrameBytes = bytes; }

void Renderer::draw(const Scene& scene, const Camera& camera, GlyphResources& resources, const Viewport& target,
                    const GlRenderOptions& options) {
    Impl& im = *impl_;
    stats_ = {};
    const glm::mat4 vp = viewProjection(camera, target.width, target.height);

    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glViewport(0, 0, target.width, target.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied "over"
    if (options.clear) {
        glClearColor(0, 0, 0, options.opaque ? 1.0f : 0.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    }

    // Grid, axes and labels first: the CPU renderer draws them under the glyphs.
    if (options.grid) {
        std::vector<LineSegment> lines = gridAndAxes();
        const std::vector<LineSegment> labels = axisLabels(camera, target.width, target.height);
        lines.insert(lines.end(), labels.begin(), labels.end());
        std::vector<float> v;
        v.reserve(lines.size() * 14);
        for (const LineSegment& l : lines)
            addLine(v, l.a, l.b, glm::vec4(glm::vec3(l.intensity * l.alpha), l.alpha));
        im.drawLines(v, vp);
    }

    if (scene.type && !scene.glyphs.empty()) {
        auto t0 = Clock::now();
        // Hardware slicing needs only the templates (the navigation call builds them, with their
        // shading volumes, in parallel); otherwise the CPU slices each glyph draws.
        const bool hardware = options.hardwareSlicing && options.mode == RenderMode::HighDetail;
        // (Hardware slicing: no image size, so that only the full-detail axis stacks are made, as before.)
        const auto stacks = resources.prepare(scene, camera, hardware ? RenderMode::Navigation : options.mode, options.shareSlices,
                                              options.progress, hardware ? 0 : target.height);
        stats_.prepareSeconds = since(t0);
        if (&resources != im.resources || resources.generation() != im.generation || im.textureBytes > budget_) {
            // Addresses may have been reused, or over budget: start afresh (keeping the storage unless over budget).
            im.releaseStacks(im.textureBytes <= budget_, budget_);
            im.resources = &resources;
            im.generation = resources.generation();
        }
        t0 = Clock::now();
        im.uploadGlyphs(scene);
        const std::vector<std::size_t> order = backToFront(scene, camera, options.subset);
        // What each glyph draws, in draw order; where its triangles go in the frame's buffers; and the
        // runs of glyphs sharing a texture pool (one draw each).
        std::vector<GlyphDraw> draws;
        draws.reserve(order.size());
        struct Segment {
            std::size_t pool, firstIndex, count;
        };
        std::vector<Segment> segments;
        std::size_t vertexCount = 0, indexCount = 0;
        bool allBaked = true;  // every stack drawn has the opacity exponent of some baked palettes
        for (std::size_t gi : order) {
            const auto& ds = stacks[gi];
            GlyphDraw d;
            d.glyph = gi;
            if (hardware) {
                if (!ds.glyph) continue;
                auto it = im.volumes.find(ds.glyph);
                if (it == im.volumes.end()) {
                    it = im.volumes.emplace(ds.glyph, im.upload(*ds.glyph->shading)).first;
                    ++stats_.uploads;
                }
                const glm::vec3 n = GlyphResources::viewInGlyph(camera, im.placements[gi]);
                const GpuProxy& p = im.proxy(n, scene.prefs.slicing.planes);
                d.mesh = &p.mesh;
                d.pool = it->second.pool;
                d.layerBase = it->second.layerBase;
                d.alphaExponent = p.alphaExponent;
                d.direction = n;
                d.planes = p.planes;
                d.hardware = true;
            } else {
                if (!ds.stack || ds.stack->polygons.empty()) continue;
                auto it = im.stacks.find(ds.stack);
                if (it == im.stacks.end()) {
                    it = im.stacks.emplace(ds.stack, im.upload(*ds.stack)).first;
                    ++stats_.uploads;
                }
                const GpuStack& g = it->second;
                d.mesh = &g.mesh;
                d.reversed = ds.reversed;
                d.pool = g.pool;
                d.layerBase = g.layerBase;
                d.alphaExponent = g.alphaExponent;
                d.direction = ds.stack->direction;
            }
            if (d.mesh->forward.empty()) continue;  // no occupied texel
            for (std::size_t l = 0; l < im.bakedExponents.size() && d.bakedLevel < 0; ++l)
                if (std::abs(d.alphaExponent - im.bakedExponents[l]) <= 1e-5f * im.bakedExponents[l]) d.bakedLevel = static_cast<int>(l);
            allBaked = allBaked && d.bakedLevel >= 0;
            d.firstVertex = vertexCount;
            d.firstIndex = indexCount;
            vertexCount += d.mesh->vertices.size();
            indexCount += d.mesh->forward.size();
            if (segments.empty() || segments.back().pool != d.pool) segments.push_back({d.pool, d.firstIndex, 0});
            segments.back().count += d.mesh->forward.size();
            draws.push_back(d);
        }
        // The program variant this frame needs (shaders.h); the full vertex layout only where it reads it.
        const bool hd = options.mode == RenderMode::HighDetail;
        const Shading shading = hd ? scene.prefs.slicing.shading : Shading::None;  // as the stacks GlyphResources made
        GLuint mask = 0;
        for (int m = 0; m <= kMaxMaterials; ++m)
            if (scene.type->textured(static_cast<std::uint8_t>(m))) mask |= 1u << m;
        detail::GlyphVariant variant;
        variant.hardware = hardware;
        variant.shading = shading == Shading::Lambert ? 2 : shading == Shading::DepthGrading ? 1 : 0;
        variant.specular = hd && shading == Shading::Lambert && im.anySpecular;
        variant.textured = mask != 0 && im.anyTexture;
        variant.coverage = hd && scene.prefs.slicing.slabSamples > 1;
        // Unshaded stacks with one of the baked exponents read the baked palettes (BAKED).
        variant.baked = !hardware && variant.shading == 0 && !variant.coverage && allBaked;
        for (GlyphDraw& d : draws)
            d.palette = static_cast<std::uint32_t>((variant.baked ? im.bakedBase * static_cast<std::size_t>(d.bakedLevel + 1) : 0) +
                                                   d.glyph * kPaletteTexels);
        const bool fullLayout = variant.hardware || variant.textured;
        FrameBuffers& frame = im.writeFrame(draws, vertexCount, indexCount, fullLayout);
        stats_.uploadSeconds = since(t0);

        t0 = Clock::now();
        const GlyphProgram& prog = im.program(variant);
        glUseProgram(prog.id);
        glUniformMatrix4fv(prog.viewProj, 1, GL_FALSE, &vp[0][0]);
        glUniform1f(prog.ambient, scene.prefs.ambient);
        if (variant.specular) {
            float specular[256];
            for (int i = 0; i < 256; ++i) specular[i] = std::pow(static_cast<float>(i) / 255.0f, scene.prefs.specularExponent);
            glUniform1fv(prog.specular, 256, specular);
        }
        glUniform1ui(prog.texturedMask, mask);
        glUniform1i(prog.slabSamples, scene.prefs.slicing.slabSamples);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_BUFFER, im.paletteTexture);
        glActiveTexture(GL_TEXTURE0);
        im.bindLayout(frame.vertices, fullLayout);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, frame.indices);
        for (const Segment& seg : segments) {
            glBindTexture(GL_TEXTURE_2D_ARRAY, (*im.pools)[seg.pool].texture);
            glUniform1i(prog.textureSize, (*im.pools)[seg.pool].size);
            glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(seg.count), GL_UNSIGNED_INT,
                           reinterpret_cast<void*>(seg.firstIndex * sizeof(GLuint)));
            ++stats_.drawCalls;
        }
        glBindVertexArray(0);
        frame.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        stats_.drawSeconds = since(t0);
        stats_.glyphs = draws.size();
    }

    if (!options.overlay.empty()) {
        std::vector<float> v;
        for (const OverlayLine& l : options.overlay) addLine(v, l.a, l.b, glm::vec4(glm::vec3(l.colour) * l.colour.a, l.colour.a));
        im.drawLines(v, vp);
    }
    stats_.residentStacks = im.stacks.size();
    stats_.textureBytes = im.textureBytes;
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

RgbaImage renderGl(Renderer& renderer, const Scene& scene, const Camera& camera, GlyphResources& resources, int width,
                   int height, const GlRenderOptions& options, bool opaque) {
    RenderTarget target(width, height, TargetFormat::Float32);
    renderer.draw(scene, camera, resources, target, options);
    return target.read(opaque);
}

glm::mat4 viewProjection(const Camera& camera, int width, int height) {
    const glm::vec3 eye = camera.eye(), right = camera.right(), up = camera.up(), fwd = camera.forward();
    const float aspect = static_cast<float>(height) / static_cast<float>(width);  // Camera::project scales x by height
    glm::vec4 rx, ry, rz(0.0f), rw;
    if (camera.projection == Projection::Orthographic) {
        const float h = camera.halfHeight();
        rx = glm::vec4(right * (aspect / h), -glm::dot(eye, right) * aspect / h);
        ry = glm::vec4(up / h, -glm::dot(eye, up) / h);
        rw = glm::vec4(0, 0, 0, 1);
    } else {
        const float t = std::tan(0.5f * camera.fovY * 3.14159265f / 180.0f) / camera.zoom;
        rx = glm::vec4(right * (aspect / t), -glm::dot(eye, right) * aspect / t);
        ry = glm::vec4(up / t, -glm::dot(eye, up) / t);
        rw = glm::vec4(fwd, -glm::dot(eye, fwd));
    }
    glm::mat4 m;  // glm is column-major: m[column][row]
    for (int c = 0; c < 4; ++c) m[c] = glm::vec4(rx[c], ry[c], rz[c], rw[c]);
    return m;
}

std::string currentRenderer() {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return s ? s : "";
}

}  // namespace vol::gl

