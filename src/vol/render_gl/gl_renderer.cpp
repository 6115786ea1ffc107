#include "vol/render_gl/gl_renderer.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <map>
#include <stdexcept>
#include <tuple>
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

GLuint compile(GLenum kind, const char* source, const char* name) {
    GLuint s = glCreateShader(kind);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        glDeleteShader(s);
        throw std::runtime_error(fmt::format("gl::Renderer: shader {} failed to compile: {}", name, log));
    }
    return s;
}

GLuint link(const char* vertex, const char* fragment, const char* name) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex, name), fs = compile(GL_FRAGMENT_SHADER, fragment, name);
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        glDeleteProgram(p);
        throw std::runtime_error(fmt::format("gl::Renderer: program {} failed to link: {}", name, log));
    }
    return p;
}

// std430 layout of GlyphData in the shaders.
struct GlyphGpu {
    glm::vec4 centreHalf;
    glm::vec4 rotation[3];
    glm::vec4 palette[kMaxMaterials + 1];
    glm::vec4 params;
};
static_assert(sizeof(GlyphGpu) == 208);

struct StackVertex {
    glm::vec3 glyph;
    glm::vec2 texel;
    std::int32_t layer;
};

// Per-instance data: one per glyph drawn, in draw order.
struct DrawInstance {
    std::uint32_t glyph;
    std::int32_t layerBase;
    float alphaExponent;
    std::int32_t shading;
    glm::vec3 direction;  // hardware slicing only
    std::int32_t planes;  // hardware slicing only
};

struct DrawCommand {  // glMultiDrawArraysIndirect's layout
    GLuint count, instanceCount, first, baseInstance;
};

// Slice textures of one texture size, as layers of one 2D texture array (so that a frame binds one
// texture and issues one multi-draw, rather than a bind and a draw per glyph: llvmpipe pays for each).
struct TexturePool {
    GLuint texture = 0;
    int size = 0;      // s
    int capacity = 0;  // layers allocated
    int used = 0;      // layers taken
};

// Where one uploaded SliceStack lives: its layers in a pool, its triangles in the shared vertex buffer,
// in stack order (first `count` vertices from `first`) and reversed (the next `count`).
struct GpuStack {
    std::size_t pool = 0;
    int layerBase = 0;
    GLint first = 0;
    GLsizei count = 0;
    int shading = 0;
    float alphaExponent = 1;
    std::size_t bytes = 0;
};

// Hardware slicing: a template volume as d layers of a d x d pool (r label, g normal code).
struct GpuVolume {
    std::size_t pool = 0;
    int layerBase = 0;
};

// Hardware slicing: the proxy polygons of one view direction (glyph frame), no textures.
struct GpuProxy {
    GLint first = 0;
    GLsizei count = 0;
    int planes = 0;           // polygons kept
    float alphaExponent = 1;  // spacing / (2 / 16)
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

struct Renderer::Impl {
    GLuint glyphProgram = 0, lineProgram = 0;
    GLint uGlyphViewProj = -1, uTextureSize = -1, uAmbient = -1, uSpecular = -1, uSpecularOn = -1, uTexturedMask = -1,
          uSlices = -1, uLineViewProj = -1;
    GLuint glyphBuffer = 0, instanceBuffer = 0, indirectBuffer = 0, vertexBuffer = 0, glyphVao = 0, lineBuffer = 0, lineVao = 0;
    std::size_t glyphCapacity = 0, instanceCapacity = 0, indirectCapacity = 0, vertexCapacity = 0, vertexUsed = 0, lineCapacity = 0;
    std::uint64_t sceneHash = 0;
    std::size_t sceneGlyphs = SIZE_MAX;
    const GlyphResources* resources = nullptr;
    std::uint64_t generation = 0;
    std::vector<TexturePool> pools;
    std::unordered_map<const SliceStack*, GpuStack> stacks;
    std::unordered_map<const TemplateSlices*, GpuVolume> volumes;
    std::map<std::tuple<float, float, float, int>, GpuProxy> proxies;
    std::size_t textureBytes = 0;
    GLint uHardware = -1, uSlabSamples = -1, uNormals = -1;
    GLint maxLayers = 256;

    Impl() {
        glyphProgram = link(detail::kGlyphVertex, detail::kGlyphFragment, "glyph");
        lineProgram = link(detail::kLineVertex, detail::kLineFragment, "line");
        uGlyphViewProj = glGetUniformLocation(glyphProgram, "uViewProj");
        uTextureSize = glGetUniformLocation(glyphProgram, "uTextureSize");
        uAmbient = glGetUniformLocation(glyphProgram, "uAmbient");
        uSpecular = glGetUniformLocation(glyphProgram, "uSpecular");
        uSpecularOn = glGetUniformLocation(glyphProgram, "uSpecularOn");
        uTexturedMask = glGetUniformLocation(glyphProgram, "uTexturedMask");
        uSlices = glGetUniformLocation(glyphProgram, "uSlices");
        uLineViewProj = glGetUniformLocation(lineProgram, "uViewProj");
        uHardware = glGetUniformLocation(glyphProgram, "uHardware");
        uSlabSamples = glGetUniformLocation(glyphProgram, "uSlabSamples");
        uNormals = glGetUniformLocation(glyphProgram, "uNormals");
        glUseProgram(glyphProgram);
        glUniform3fv(uNormals, 256, &normalTable()[0].x);
        glUseProgram(0);
        glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);
        glGenBuffers(1, &glyphBuffer);
        glGenBuffers(1, &instanceBuffer);
        glGenBuffers(1, &indirectBuffer);
        glGenBuffers(1, &lineBuffer);
        // The glyph vertex array: binding 0 per vertex (the stacks' triangles), binding 1 per instance.
        glGenVertexArrays(1, &glyphVao);
        glBindVertexArray(glyphVao);
        glEnableVertexAttribArray(0);
        glVertexAttribFormat(0, 3, GL_FLOAT, GL_FALSE, offsetof(StackVertex, glyph));
        glVertexAttribBinding(0, 0);
        glEnableVertexAttribArray(1);
        glVertexAttribFormat(1, 2, GL_FLOAT, GL_FALSE, offsetof(StackVertex, texel));
        glVertexAttribBinding(1, 0);
        glEnableVertexAttribArray(2);
        glVertexAttribIFormat(2, 1, GL_INT, offsetof(StackVertex, layer));
        glVertexAttribBinding(2, 0);
        glEnableVertexAttribArray(3);
        glVertexAttribIFormat(3, 1, GL_UNSIGNED_INT, offsetof(DrawInstance, glyph));
        glVertexAttribBinding(3, 1);
        glEnableVertexAttribArray(4);
        glVertexAttribIFormat(4, 1, GL_INT, offsetof(DrawInstance, layerBase));
        glVertexAttribBinding(4, 1);
        glEnableVertexAttribArray(5);
        glVertexAttribFormat(5, 1, GL_FLOAT, GL_FALSE, offsetof(DrawInstance, alphaExponent));
        glVertexAttribBinding(5, 1);
        glEnableVertexAttribArray(6);
        glVertexAttribIFormat(6, 1, GL_INT, offsetof(DrawInstance, shading));
        glVertexAttribBinding(6, 1);
        glEnableVertexAttribArray(7);
        glVertexAttribFormat(7, 3, GL_FLOAT, GL_FALSE, offsetof(DrawInstance, direction));
        glVertexAttribBinding(7, 1);
        glEnableVertexAttribArray(8);
        glVertexAttribIFormat(8, 1, GL_INT, offsetof(DrawInstance, planes));
        glVertexAttribBinding(8, 1);
        glVertexBindingDivisor(1, 1);
        glBindVertexArray(0);
        glGenVertexArrays(1, &lineVao);
        glBindVertexArray(lineVao);
        glBindBuffer(GL_ARRAY_BUFFER, lineBuffer);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
        glBindVertexArray(0);
    }

    ~Impl() {
        releaseStacks();
        glDeleteProgram(glyphProgram);
        glDeleteProgram(lineProgram);
        for (GLuint b : {glyphBuffer, instanceBuffer, indirectBuffer, vertexBuffer, lineBuffer}) glDeleteBuffers(1, &b);
        glDeleteVertexArrays(1, &glyphVao);
        glDeleteVertexArrays(1, &lineVao);
    }

    // Forgets every upload. keepStorage: the texture arrays stay allocated for the next uploads (a new
    // view reslices everything: reusing the storage saves reallocating and growing it every frame).
    void releaseStacks(bool keepStorage = false) {
        if (keepStorage) {
            for (TexturePool& p : pools) p.used = 0;
        } else {
            for (TexturePool& p : pools) glDeleteTextures(1, &p.texture);
            pools.clear();
        }
        stacks.clear();
        volumes.clear();
        proxies.clear();
        textureBytes = 0;
        vertexUsed = 0;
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
    static GLuint newArray(int s, int layers) {
        GLuint t = 0;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D_ARRAY, t);
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RGB8UI, s, s, layers);
        return t;
    }

    std::pair<std::size_t, int> allocateLayers(int s, int layers) {
        for (std::size_t i = 0; i < pools.size(); ++i) {
            TexturePool& p = pools[i];
            if (p.size != s) continue;
            if (p.used + layers <= p.capacity) {
                p.used += layers;
                return {i, p.used - layers};
            }
            if (p.used + layers <= maxLayers) {  // grow this pool, copying what it holds
                const int capacity = std::min<int>(maxLayers, std::max(p.capacity * 2, p.used + layers));
                const GLuint fresh = newArray(s, capacity);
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
        p.capacity = std::min<int>(maxLayers, std::max(layers, 256));
        p.texture = newArray(s, p.capacity);
        p.used = layers;
        pools.push_back(p);
        return {pools.size() - 1, 0};
    }

    // The seam where CPU slices become GPU data (STYLE 3.3).
    GpuStack upload(const SliceStack& st) {
        GpuStack g;
        const int s = st.textureSize;
        const int layers = std::max<int>(1, static_cast<int>(st.polygons.size()));
        VOL_ASSERT(layers <= maxLayers, "gl::Renderer::upload(): more planes than GL_MAX_ARRAY_TEXTURE_LAYERS");
        g.shading = st.shading == Shading::Lambert ? 2 : st.shading == Shading::DepthGrading ? 1 : 0;
        g.alphaExponent = st.spacing / kReferenceSpacing;
        std::tie(g.pool, g.layerBase) = allocateLayers(s, layers);
        glBindTexture(GL_TEXTURE_2D_ARRAY, pools[g.pool].texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        static_assert(sizeof(SliceTexel) == 3);
        if (!st.polygons.empty())
            glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, g.layerBase, s, s, static_cast<GLsizei>(st.polygons.size()), GL_RGB_INTEGER,
                            GL_UNSIGNED_BYTE, st.texels.data());
        // Triangles: a fan per polygon, in stack order, then the same polygons reversed.
        std::vector<StackVertex> v;
        v.reserve(st.polygons.size() * 12 * 2);
        auto addPolygon = [&](std::size_t i) {
            const SlicePolygon& p = st.polygons[i];
            const float invX = static_cast<float>(s) / glm::dot(p.axisX, p.axisX);
            const float invY = static_cast<float>(s) / glm::dot(p.axisY, p.axisY);
            auto vertex = [&](int k) {
                const glm::vec3 rel = p.vertices[k] - p.origin;
                v.push_back({p.vertices[k], {glm::dot(rel, p.axisX) * invX, glm::dot(rel, p.axisY) * invY},
                             static_cast<std::int32_t>(i)});
            };
            for (int k = 1; k + 1 < p.count; ++k) vertex(0), vertex(k), vertex(k + 1);
        };
        for (std::size_t i = 0; i < st.polygons.size(); ++i) addPolygon(i);
        g.count = static_cast<GLsizei>(v.size());
        for (std::size_t i = st.polygons.size(); i-- > 0;) addPolygon(i);
        const auto [first, bytes] = appendVertices(v);
        g.first = first;
        g.bytes = st.polygons.size() * static_cast<std::size_t>(s) * s * 3 + bytes;
        textureBytes += g.bytes;
        return g;
    }

    std::pair<GLint, std::size_t> appendVertices(const std::vector<StackVertex>& v) {
        const std::size_t bytes = v.size() * sizeof(StackVertex);
        reserve(vertexBuffer, vertexCapacity, vertexUsed + bytes, vertexUsed, GL_DYNAMIC_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer);
        glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(vertexUsed), static_cast<GLsizeiptr>(bytes), v.data());
        const auto first = static_cast<GLint>(vertexUsed / sizeof(StackVertex));
        vertexUsed += bytes;
        return {first, bytes};
    }

    // Hardware slicing: the template's labels and normal codes as d layers (STYLE 3.3's other seam).
    GpuVolume upload(const ShadingVolume& volume) {
        const int d = volume.dim();
        VOL_ASSERT(d <= maxLayers, "gl::Renderer: volume resolution above GL_MAX_ARRAY_TEXTURE_LAYERS");
        GpuVolume g;
        std::tie(g.pool, g.layerBase) = allocateLayers(d, d);
        std::vector<std::uint8_t> texels(static_cast<std::size_t>(d) * d * d * 3);
        const auto labels = volume.labels().data();
        std::size_t at = 0;
        for (int k = 0; k < d; ++k)
            for (int j = 0; j < d; ++j)
                for (int i = 0; i < d; ++i, ++at) {
                    texels[at * 3] = labels[at];
                    texels[at * 3 + 1] = volume.normalCode(i, j, k);
                    texels[at * 3 + 2] = 0;
                }
        glBindTexture(GL_TEXTURE_2D_ARRAY, pools[g.pool].texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, g.layerBase, d, d, d, GL_RGB_INTEGER, GL_UNSIGNED_BYTE, texels.data());
        textureBytes += texels.size();
        return g;
    }

    // Hardware slicing: view-aligned proxy polygons, cut by the core (GL never recomputes geometry).
    GpuProxy proxy(const glm::vec3& n, int planes) {
        const auto key = std::make_tuple(n.x, n.y, n.z, planes);
        if (auto it = proxies.find(key); it != proxies.end()) return it->second;
        std::vector<StackVertex> v;
        int kept = 0;
        for (float t : planeOffsets(n, planes)) {
            const SlicePolygon p = cutCube(n, t);
            if (p.count < 3) continue;
            for (int k = 1; k + 1 < p.count; ++k)
                for (int c : {0, k, k + 1}) v.push_back({p.vertices[c], glm::vec2(0.0f), kept});
            ++kept;
        }
        GpuProxy g;
        g.planes = kept;
        g.alphaExponent = 2.0f * supportExtent(n) / static_cast<float>(planes) / kReferenceSpacing;
        g.count = static_cast<GLsizei>(v.size());
        if (!v.empty()) {
            const auto [first, bytes] = appendVertices(v);
            g.first = first;
            textureBytes += bytes;
        }
        proxies.emplace(key, g);
        return g;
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
        if (h == sceneHash && sceneGlyphs == scene.glyphs.size()) return;
        sceneHash = h;
        sceneGlyphs = scene.glyphs.size();
        std::vector<GlyphGpu> data(scene.glyphs.size());
        for (std::size_t i = 0; i < data.size(); ++i) {
            const GlyphInstance& g = scene.glyphs[i];
            const Placement pl = placeGlyph(g, p);
            GlyphGpu& d = data[i];
            d.centreHalf = glm::vec4(pl.centre, pl.halfSize);
            for (int c = 0; c < 3; ++c) d.rotation[c] = glm::vec4(pl.rotation[c], 0.0f);
            const Palette pal = scene.type->palette(g.values, p.colours);
            for (int m = 0; m <= kMaxMaterials; ++m) d.palette[m] = glm::vec4(pal[m].r, pal[m].g, pal[m].b, pal[m].a);
            d.params = glm::vec4(g[Feature::Specular], g[Feature::Texture], 0.0f, 0.0f);
        }
        const std::size_t bytes = std::max<std::size_t>(data.size(), 1) * sizeof(GlyphGpu);
        reserve(glyphBuffer, glyphCapacity, bytes, 0, GL_DYNAMIC_DRAW);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, glyphBuffer);
        glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(data.size() * sizeof(GlyphGpu)), data.data());
    }

    void drawLines(const std::vector<float>& vertices, const glm::mat4& vp) {
        if (vertices.empty()) return;
        glBindBuffer(GL_ARRAY_BUFFER, lineBuffer);
        const std::size_t bytes = vertices.size() * sizeof(float);
        if (bytes > lineCapacity) {
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_STREAM_DRAW);
            lineCapacity = bytes;
        }
        glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), vertices.data());
        glUseProgram(lineProgram);
        glUniformMatrix4fv(uLineViewProj, 1, GL_FALSE, &vp[0][0]);
        glBindVertexArray(lineVao);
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
        const auto stacks = resources.prepare(scene, camera, hardware ? RenderMode::Navigation : options.mode, options.shareSlices,
                                              options.progress);
        stats_.prepareSeconds = since(t0);
        if (&resources != im.resources || resources.generation() != im.generation || im.textureBytes > budget_) {
            // Addresses may have been reused, or over budget: start afresh (keeping the storage unless over budget).
            im.releaseStacks(im.textureBytes <= budget_);
            im.resources = &resources;
            im.generation = resources.generation();
        }
        t0 = Clock::now();
        im.uploadGlyphs(scene);
        const std::vector<std::size_t> order = backToFront(scene, camera, options.subset);
        // Instances in draw order, and one command per run of consecutive glyphs drawing the same thing.
        std::vector<DrawInstance> instances;
        std::vector<DrawCommand> commands;
        std::vector<std::pair<std::size_t, std::size_t>> segments;  // (pool, commands) runs sharing a pool
        instances.reserve(order.size());
        const void* last = nullptr;
        GLuint lastFirst = 0;
        auto add = [&](const void* what, const DrawInstance& instance, GLuint first, GLuint count, std::size_t pool) {
            instances.push_back(instance);
            if (what == last && first == lastFirst) {
                ++commands.back().instanceCount;
                return;
            }
            last = what;
            lastFirst = first;
            commands.push_back({count, 1, first, static_cast<GLuint>(instances.size() - 1)});
            if (segments.empty() || segments.back().first != pool) segments.push_back({pool, 0});
            ++segments.back().second;
        };
        const int shading = scene.prefs.slicing.shading == Shading::Lambert ? 2 : scene.prefs.slicing.shading == Shading::DepthGrading ? 1 : 0;
        for (std::size_t gi : order) {
            const auto& ds = stacks[gi];
            if (hardware) {
                if (!ds.glyph) continue;
                auto it = im.volumes.find(ds.glyph);
                if (it == im.volumes.end()) {
                    it = im.volumes.emplace(ds.glyph, im.upload(*ds.glyph->shading)).first;
                    ++stats_.uploads;
                }
                const glm::vec3 n = GlyphResources::viewInGlyph(camera, placeGlyph(scene.glyphs[gi], scene.prefs));
                const GpuProxy p = im.proxy(n, scene.prefs.slicing.planes);
                if (p.count == 0) continue;
                add(ds.glyph, {static_cast<std::uint32_t>(gi), it->second.layerBase, p.alphaExponent, shading, n, p.planes},
                    static_cast<GLuint>(p.first), static_cast<GLuint>(p.count), it->second.pool);
                continue;
            }
            if (!ds.stack || ds.stack->polygons.empty()) continue;
            auto it = im.stacks.find(ds.stack);
            if (it == im.stacks.end()) {
                it = im.stacks.emplace(ds.stack, im.upload(*ds.stack)).first;
                ++stats_.uploads;
            }
            const GpuStack& g = it->second;
            add(ds.stack, {static_cast<std::uint32_t>(gi), g.layerBase, g.alphaExponent, g.shading, ds.stack->direction, 0},
                static_cast<GLuint>(g.first + (ds.reversed ? g.count : 0)), static_cast<GLuint>(g.count), g.pool);
        }
        Impl::reserve(im.instanceBuffer, im.instanceCapacity, std::max<std::size_t>(1, instances.size()) * sizeof(DrawInstance), 0, GL_STREAM_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, im.instanceBuffer);
        glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(instances.size() * sizeof(DrawInstance)), instances.data());
        Impl::reserve(im.indirectBuffer, im.indirectCapacity, std::max<std::size_t>(1, commands.size()) * sizeof(DrawCommand), 0, GL_STREAM_DRAW);
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, im.indirectBuffer);
        glBufferSubData(GL_DRAW_INDIRECT_BUFFER, 0, static_cast<GLsizeiptr>(commands.size() * sizeof(DrawCommand)), commands.data());
        stats_.uploadSeconds = since(t0);

        t0 = Clock::now();
        glUseProgram(im.glyphProgram);
        glUniformMatrix4fv(im.uGlyphViewProj, 1, GL_FALSE, &vp[0][0]);
        glUniform1f(im.uAmbient, scene.prefs.ambient);
        float specular[256];
        for (int i = 0; i < 256; ++i) specular[i] = std::pow(static_cast<float>(i) / 255.0f, scene.prefs.specularExponent);
        glUniform1fv(im.uSpecular, 256, specular);
        glUniform1f(im.uSpecularOn, options.mode == RenderMode::HighDetail ? 1.0f : 0.0f);
        GLuint mask = 0;
        for (int m = 0; m <= kMaxMaterials; ++m)
            if (scene.type->textured(static_cast<std::uint8_t>(m))) mask |= 1u << m;
        glUniform1ui(im.uTexturedMask, mask);
        glUniform1i(im.uSlices, 0);
        glUniform1i(im.uHardware, hardware ? 1 : 0);
        glUniform1i(im.uSlabSamples, scene.prefs.slicing.slabSamples);
        glActiveTexture(GL_TEXTURE0);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, im.glyphBuffer);
        glBindVertexArray(im.glyphVao);
        glBindVertexBuffer(0, im.vertexBuffer, 0, sizeof(StackVertex));
        glBindVertexBuffer(1, im.instanceBuffer, 0, sizeof(DrawInstance));
        std::size_t firstCommand = 0;
        for (const auto& [pool, count] : segments) {
            glBindTexture(GL_TEXTURE_2D_ARRAY, im.pools[pool].texture);
            glUniform1i(im.uTextureSize, im.pools[pool].size);
            glMultiDrawArraysIndirect(GL_TRIANGLES, reinterpret_cast<void*>(firstCommand * sizeof(DrawCommand)),
                                      static_cast<GLsizei>(count), 0);
            firstCommand += count;
            ++stats_.drawCalls;
        }
        glBindVertexArray(0);
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
        stats_.drawSeconds = since(t0);
        stats_.glyphs = instances.size();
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
