#include "vol/render_gl/gl_renderer.h"

#include <epoxy/gl.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <vector>

#include "vol/render_gl/detail/programs.h"
#include "vol/render_gl/detail/residency.h"
#include "vol/render_gl/detail/rim.h"
#include "vol/render_gl/detail/sprites.h"
#include "vol/render_gl/detail/streams.h"
#include "vol/slicing/shading/shading_tables.h"
#include "vol/slicing/shading/texel_layout.h"

namespace vol::gl {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

using shading::kPaletteTexels;  // per glyph in uPalettes (a PackedPalette)

// A vertex of a frame: every item's triangles are written out in world space each frame, in draw
// order. (llvmpipe pays tens of microseconds per instance of an instanced draw, which at 1000 glyphs
// cost more than writing the vertices.) Two layouts: the full one for volume draws and the texture
// feature, the compact one otherwise.
struct FrameVertex {
    glm::vec3 world;
    glm::vec3 local;      // glyph frame: the texture feature's cells, and volume draws' sample point
    glm::vec3 direction;  // volume draws: the view direction in the glyph frame
    glm::vec2 texel;      // texel coordinates in the slice texture
    std::int32_t layer;   // layer in the texture pool, or (volume draws) the plane index
    std::uint32_t palette;  // the glyph's first texel in the palettes
    float alphaExponent;  // plane spacing / reference spacing
    std::int32_t planes;  // volume draws: planes of the proxy
    std::int32_t layerBase;  // volume draws: first layer of the template volume
    glm::vec4 formula;    // volume draws: the glyph formula (0: the voxels), shape, sand, reach (VolumeDraw::formula)
};

struct CompactVertex {
    glm::vec3 world;
    glm::vec2 texel;
    std::int32_t layer;
    std::uint32_t palette;
    float alphaExponent;
};
static_assert(sizeof(CompactVertex) == 32 && sizeof(FrameVertex) == 80);

// The impostor shader's record (std430).
struct ImpostorRecord {
    glm::vec2 centre;
    float half;
    float texelsPerPixel;
    std::int32_t layer;
    std::uint32_t palette;
    std::int32_t size;
    std::int32_t origin;
};
static_assert(sizeof(ImpostorRecord) == 32);

// What one stack or volume item writes into its stream this frame.
struct MeshDraw {
    std::uint32_t glyph = 0;
    const detail::StackMesh* mesh = nullptr;
    const GLuint* indices = nullptr;  // the mesh's indices to write
    std::size_t indexCount = 0;
    std::size_t vertexBegin = 0, vertexEnd = 0;  // the mesh's vertices to write
    std::size_t firstVertex = 0, firstIndex = 0; // in the stream
    int layerBase = 0;
    float alphaExponent = 1;
    glm::vec3 direction{0};
    int planes = 0;
    glm::vec4 formula{0.0f};
};

// A run of consecutive items drawn by one draw call.
struct Run {
    DrawKind kind;
    std::size_t pool;     // stacks, volumes: the texture pool
    std::size_t first, count;  // indices (stacks, volumes) or records (impostors)
};

void addLine(std::vector<float>& v, const glm::vec3& a, const glm::vec3& b, const glm::vec4& premultiplied) {
    for (const glm::vec3& p : {a, b}) {
        v.insert(v.end(), {p.x, p.y, p.z});
        v.insert(v.end(), {premultiplied.r, premultiplied.g, premultiplied.b, premultiplied.a});
    }
}

// What each item writes, where, and the runs of items one draw call draws.
struct FramePlan {
    std::vector<MeshDraw> stackDraws, volumeDraws;
    std::vector<ImpostorRecord> records;
    std::vector<Run> runs;
    std::size_t stackVertices = 0, stackIndices = 0, volumeVertices = 0, volumeIndices = 0;
    const SliceStack* firstStack = nullptr;
    const Impostor* firstImpostor = nullptr;
    Shading volumeShading = Shading::None;
    int volumeSlab = 1;
};

// The program variants a frame needs (shaders.h).
struct FrameVariants {
    detail::GlyphVariant stack, volume;
    detail::ImpostorVariant impostor;
};

// Sort-last (FrameList::clip): the box's finite faces as clip planes on the sliced items (impostors
// were left to the box holding their centre by the frame list); an infinite face keeps everything.
std::array<glm::vec4, 6> clipPlanesOf(const FrameList& f) {
    std::array<glm::vec4, 6> clip;
    clip.fill(glm::vec4(0, 0, 0, 1));
    if (f.clip)
        for (int a = 0; a < 3; ++a) {
            glm::vec3 n(0.0f);
            n[a] = 1.0f;
            if (std::isfinite(f.clip->lo[a])) clip[static_cast<std::size_t>(2 * a)] = glm::vec4(n, -f.clip->lo[a]);       // x >= lo
            // x < hi, as the box is half open (ClipBox::contains): the plane one float below hi
            if (std::isfinite(f.clip->hi[a]))
                clip[static_cast<std::size_t>(2 * a + 1)] = glm::vec4(-n, std::nextafter(f.clip->hi[a], -ClipBox::kInf));
        }
    return clip;
}

// Only the glyph programs write gl_ClipDistance: the planes are on while their runs draw, off otherwise.
void setClipPlanes(bool on) {
    for (int i = 0; i < 6; ++i) {
        if (on) glEnable(GL_CLIP_DISTANCE0 + i);
        else glDisable(GL_CLIP_DISTANCE0 + i);
    }
}

FrameVariants frameVariants(const FrameList& f, const FramePlan& plan) {
    const GlyphTable& table = *f.table;
    const SliceStack* firstStack = plan.firstStack;
    const Impostor* firstImpostor = plan.firstImpostor;
    const Shading volumeShading = plan.volumeShading;
    const bool hd = f.mode == RenderMode::HighDetail;
    const bool textured = table.texturedMask != 0 && table.anyTexture;
    detail::GlyphVariant stackVariant;
    if (firstStack) {
        stackVariant.shading = shadingCode(firstStack->shading);
        stackVariant.coverage = firstStack->slabSamples > 1;
    }
    stackVariant.specular = hd && shading::shadingSpecular(stackVariant.shading, 1.0f) > 0.0f && table.anySpecular;
    stackVariant.textured = textured;
    detail::GlyphVariant volumeVariant;
    volumeVariant.hardware = true;
    volumeVariant.shading = shadingCode(volumeShading);
    volumeVariant.specular = hd && shading::shadingSpecular(volumeVariant.shading, 1.0f) > 0.0f && table.anySpecular;
    volumeVariant.textured = textured;
    detail::ImpostorVariant impostorVariant;
    if (firstImpostor) impostorVariant.shading = shadingCode(firstImpostor->shading);
    impostorVariant.specular = hd && shading::shadingSpecular(impostorVariant.shading, 1.0f) > 0.0f && table.anySpecular;
    impostorVariant.textured = textured;

    return {stackVariant, volumeVariant, impostorVariant};
}

}  // namespace

struct Renderer::Impl {
    detail::Programs programs;
    detail::Residency residency;
    detail::Streams streams;
    detail::SpriteDrawer sprites;  // labels, legend and marks over the glyphs
    std::unique_ptr<detail::RimPass> rim;  // made by the first frame with a rim
    GLuint paletteBuffer = 0, paletteTexture = 0, glyphVao = 0, lineVao = 0, emptyVao = 0;
    std::array<GLuint, 3> lineRing{};
    int lineIndex = 0;
    std::size_t paletteCapacity = 0;
    std::uint64_t paletteHash = 0;
    std::size_t paletteGlyphs = SIZE_MAX;
    const GlyphResources* resources = nullptr;
    std::uint64_t generation = 0;

    Impl() {
        glGenBuffers(1, &paletteBuffer);
        glGenTextures(1, &paletteTexture);
        glGenBuffers(static_cast<GLsizei>(lineRing.size()), lineRing.data());
        glGenVertexArrays(1, &glyphVao);  // attributes per frame: bindLayout()
        glGenVertexArrays(1, &emptyVao);  // impostors: no attributes
        glGenVertexArrays(1, &lineVao);
        glBindVertexArray(lineVao);
        glEnableVertexAttribArray(0);
        glVertexAttribFormat(0, 3, GL_FLOAT, GL_FALSE, 0);
        glVertexAttribBinding(0, 0);
        glEnableVertexAttribArray(1);
        glVertexAttribFormat(1, 4, GL_FLOAT, GL_FALSE, 3 * sizeof(float));
        glVertexAttribBinding(1, 0);
        glBindVertexArray(0);
    }

    ~Impl() {
        glDeleteTextures(1, &paletteTexture);
        glDeleteBuffers(1, &paletteBuffer);
        glDeleteBuffers(static_cast<GLsizei>(lineRing.size()), lineRing.data());
        glDeleteVertexArrays(1, &glyphVao);
        glDeleteVertexArrays(1, &emptyVao);
        glDeleteVertexArrays(1, &lineVao);
    }

    // The glyphs' packed palettes as they are (RGBA8, kPaletteTexels per glyph), when they changed.
    void uploadPalettes(const GlyphTable& table) {
        if (table.hash == paletteHash && paletteGlyphs == table.palettes.size()) return;
        paletteHash = table.hash;
        paletteGlyphs = table.palettes.size();
        const std::size_t bytes = std::max<std::size_t>(table.palettes.size(), 1) * sizeof(PackedPalette);
        if (bytes > paletteCapacity) {  // a buffer texture keeps its buffer: respecify both
            paletteCapacity = std::max(bytes, paletteCapacity * 2);
            glBindBuffer(GL_TEXTURE_BUFFER, paletteBuffer);
            glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(paletteCapacity), nullptr, GL_DYNAMIC_DRAW);
            glBindTexture(GL_TEXTURE_BUFFER, paletteTexture);
            glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA8, paletteBuffer);
            glBindTexture(GL_TEXTURE_BUFFER, 0);
        }
        glBindBuffer(GL_TEXTURE_BUFFER, paletteBuffer);
        glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(table.palettes.size() * sizeof(PackedPalette)), table.palettes.data());
        glBindBuffer(GL_TEXTURE_BUFFER, 0);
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
            attribute(9, 4, GL_FLOAT, false, offsetof(FrameVertex, formula));
        } else {
            attribute(0, 3, GL_FLOAT, false, offsetof(CompactVertex, world));
            attribute(3, 2, GL_FLOAT, false, offsetof(CompactVertex, texel));
            attribute(4, 1, GL_INT, true, offsetof(CompactVertex, layer));
            attribute(5, 1, GL_UNSIGNED_INT, true, offsetof(CompactVertex, palette));
            attribute(6, 1, GL_FLOAT, false, offsetof(CompactVertex, alphaExponent));
            for (GLuint unused : {1u, 2u, 7u, 8u, 9u}) glDisableVertexAttribArray(unused);
        }
        glBindVertexBuffer(0, buffer, 0, static_cast<GLsizei>(full ? sizeof(FrameVertex) : sizeof(CompactVertex)));
    }

    FramePlan planFrame(const FrameList& f, std::size_t& uploads) {
        Impl& im = *this;
        FramePlan plan;
        auto& [stackDraws, volumeDraws, records, runs, stackVertices, stackIndices, volumeVertices, volumeIndices, firstStack, firstImpostor,
               volumeShading, volumeSlab] = plan;
        auto extend = [&](DrawKind kind, std::size_t pool, std::size_t first, std::size_t count) {
            if (runs.empty() || runs.back().kind != kind || (kind != DrawKind::Impostor && runs.back().pool != pool))
                runs.push_back({kind, pool, first, 0});
            runs.back().count += count;
        };
        for (const FrameItem& it : f.items) {
            const auto palette = static_cast<std::uint32_t>(it.glyph * kPaletteTexels);
            if (it.kind == DrawKind::Impostor) {
                const Impostor& imp = *f.impostors[it.resource];
                if (!firstImpostor) firstImpostor = &imp;
                const auto slot = im.residency.impostor(imp, uploads);
                const float half = imp.extent * it.scale;
                records.push_back({{it.x, it.y}, half, static_cast<float>(imp.size) / (2.0f * half), slot.layer, palette, imp.size,
                                   slot.x | slot.y << 16});
                extend(DrawKind::Impostor, 0, records.size() - 1, 1);
                continue;
            }
            MeshDraw d;
            d.glyph = it.glyph;
            std::size_t pool = 0;
            if (it.kind == DrawKind::Stack) {
                const SliceStack& st = *f.stacks[it.resource];
                if (!firstStack) firstStack = &st;
                const detail::GpuStack& g = im.residency.stack(st, uploads);
                d.mesh = &g.mesh;
                pool = g.pool;
                d.layerBase = g.layerBase;
                d.alphaExponent = g.alphaExponent;
                if (it.slice == FrameItem::kWhole) {
                    d.indices = it.reversed ? g.mesh.reversed.data() : g.mesh.forward.data();
                    d.indexCount = g.mesh.forward.size();
                    d.vertexBegin = 0, d.vertexEnd = g.mesh.vertices.size();
                } else if (it.slice < g.mesh.polygonCount()) {
                    d.indices = g.mesh.forward.data() + g.mesh.polygonStarts[it.slice];
                    d.indexCount = g.mesh.polygonStarts[it.slice + 1u] - g.mesh.polygonStarts[it.slice];
                    d.vertexBegin = g.mesh.vertexStarts[it.slice], d.vertexEnd = g.mesh.vertexStarts[it.slice + 1u];
                }
                if (d.indexCount == 0) continue;  // no occupied texel
                d.firstVertex = stackVertices;
                d.firstIndex = stackIndices;
                stackVertices += d.vertexEnd - d.vertexBegin;
                stackIndices += d.indexCount;
                extend(DrawKind::Stack, pool, d.firstIndex, d.indexCount);
                stackDraws.push_back(d);
            } else {
                const VolumeDraw& vd = f.volumes[it.resource];
                volumeShading = vd.shading;
                volumeSlab = vd.slabSamples;
                const detail::GpuVolume& gv = im.residency.volume(*vd.volume, uploads);
                const detail::GpuProxy& p = im.residency.proxy(vd.direction, vd.planes);
                if (p.mesh.forward.empty()) continue;
                d.mesh = &p.mesh;
                pool = gv.pool;
                d.layerBase = gv.layerBase;
                d.alphaExponent = p.alphaExponent;
                d.direction = vd.direction;
                d.planes = p.planes;
                if (vd.formula && vd.formula->key.type->formula() > 0)
                    d.formula = {static_cast<float>(vd.formula->key.type->formula()), vd.formula->params.shape, vd.formula->params.sand, formulaSurfaceReach(vd)};
                if (it.slice == FrameItem::kWhole) {
                    d.indices = p.mesh.forward.data();
                    d.indexCount = p.mesh.forward.size();
                    d.vertexBegin = 0, d.vertexEnd = p.mesh.vertices.size();
                } else if (it.slice < p.mesh.polygonCount()) {
                    d.indices = p.mesh.forward.data() + p.mesh.polygonStarts[it.slice];
                    d.indexCount = p.mesh.polygonStarts[it.slice + 1u] - p.mesh.polygonStarts[it.slice];
                    d.vertexBegin = p.mesh.vertexStarts[it.slice], d.vertexEnd = p.mesh.vertexStarts[it.slice + 1u];
                }
                if (d.indexCount == 0) continue;
                d.firstVertex = volumeVertices;
                d.firstIndex = volumeIndices;
                volumeVertices += d.vertexEnd - d.vertexBegin;
                volumeIndices += d.indexCount;
                extend(DrawKind::Volume, pool, d.firstIndex, d.indexCount);
                volumeDraws.push_back(d);
            }
        }

        return plan;
    }

    // The frame's buffers, written in parallel.
    detail::StreamSet& writeBuffers(const FrameList& f, const FramePlan& plan, bool fullStackLayout) {
        const GlyphTable& table = *f.table;
        const auto& [stackDraws, volumeDraws, records, runs, stackVertices, stackIndices, volumeVertices, volumeIndices, firstStack,
                     firstImpostor, volumeShading, volumeSlab] = plan;
        const std::size_t stackStride = fullStackLayout ? sizeof(FrameVertex) : sizeof(CompactVertex);
        const std::size_t frameBytes = stackVertices * stackStride + volumeVertices * sizeof(FrameVertex) +
                                       (stackIndices + volumeIndices) * sizeof(GLuint) + records.size() * sizeof(ImpostorRecord);
        detail::StreamSet& set = streams.begin(frameBytes);
        auto writeMeshes = [&](const std::vector<MeshDraw>& draws, detail::MappedBuffer& vb, detail::MappedBuffer& ib, std::size_t vertexCount,
                               std::size_t indexCount, bool full, bool hardware) {
            auto* vertices = static_cast<unsigned char*>(vb.map(vertexCount * (full ? sizeof(FrameVertex) : sizeof(CompactVertex))));
            auto* indices = static_cast<GLuint*>(ib.map(indexCount * sizeof(GLuint)));
            if (vertices && indices) {
                tbb::parallel_for(tbb::blocked_range<std::size_t>(0, draws.size(), 64), [&](const tbb::blocked_range<std::size_t>& r) {
                    for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        const MeshDraw& d = draws[i];
                        const Placement pl = table.placement(d.glyph);
                        const auto palette = static_cast<std::uint32_t>(d.glyph * kPaletteTexels);
                        const detail::StackVertex* v = d.mesh->vertices.data();
                        if (full) {
                            auto* out = reinterpret_cast<FrameVertex*>(vertices) + d.firstVertex;
                            for (std::size_t k = d.vertexBegin; k < d.vertexEnd; ++k)
                                *out++ = {pl.toWorld(v[k].local), v[k].local, d.direction, v[k].texel,
                                          hardware ? v[k].polygon : d.layerBase + v[k].polygon, palette, d.alphaExponent, d.planes, d.layerBase, d.formula};
                        } else {
                            auto* out = reinterpret_cast<CompactVertex*>(vertices) + d.firstVertex;
                            for (std::size_t k = d.vertexBegin; k < d.vertexEnd; ++k)
                                *out++ = {pl.toWorld(v[k].local), v[k].texel, d.layerBase + v[k].polygon, palette, d.alphaExponent};
                        }
                        // Indices refer to the mesh's vertices from vertexBegin on.
                        const auto base = static_cast<GLuint>(d.firstVertex) - static_cast<GLuint>(d.vertexBegin);
                        GLuint* idx = indices + d.firstIndex;
                        for (std::size_t k = 0; k < d.indexCount; ++k) *idx++ = d.indices[k] + base;
                    }
                });
            }
            if (vertices) vb.unmap();
            if (indices) ib.unmap();
        };
        writeMeshes(stackDraws, set.stackVertices, set.stackIndices, stackVertices, stackIndices, fullStackLayout, false);
        writeMeshes(volumeDraws, set.volumeVertices, set.volumeIndices, volumeVertices, volumeIndices, true, true);
        if (!records.empty()) {
            void* out = set.impostors.map(records.size() * sizeof(ImpostorRecord));
            std::memcpy(out, records.data(), records.size() * sizeof(ImpostorRecord));
            set.impostors.unmap();
        }
        return set;
    }

    // The runs, in order.
    void drawRuns(const FrameList& f, const FramePlan& plan, const FrameVariants& variants, detail::StreamSet& set, const Viewport& target,
                  const glm::mat4& vp, const std::array<glm::vec4, 6>& clip, bool fullStackLayout, FrameStats& stats) {
        Impl& im = *this;
        const GlyphTable& table = *f.table;
        const std::vector<Run>& runs = plan.runs;
        const int volumeSlab = plan.volumeSlab;
        const detail::GlyphVariant &stackVariant = variants.stack, &volumeVariant = variants.volume;
        const detail::ImpostorVariant& impostorVariant = variants.impostor;
        const shading::ByteTable specular = shading::specularTable(f.specularExponent);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_BUFFER, im.paletteTexture);
        glActiveTexture(GL_TEXTURE2);
        glBindTexture(GL_TEXTURE_2D_ARRAY, im.residency.impostorTexture());
        glActiveTexture(GL_TEXTURE0);
        DrawKind bound = DrawKind::Impostor;
        bool any = false;
        for (const Run& run : runs) {
            if (!any || run.kind != bound) {
                any = true;
                bound = run.kind;
                setClipPlanes(run.kind != DrawKind::Impostor && f.clip.has_value());
                if (run.kind == DrawKind::Impostor) {
                    const detail::ImpostorProgram& p = im.programs.impostor(impostorVariant);
                    glUseProgram(p.id);
                    glUniform2f(p.viewport, static_cast<float>(target.width), static_cast<float>(target.height));
                    glUniform1f(p.ambient, f.ambient);
                    if (impostorVariant.specular) glUniform1fv(p.specular, 256, specular.data());
                    glUniform1ui(p.texturedMask, table.texturedMask);
                    glUniform1i(p.texturePattern, static_cast<GLint>(table.texturePattern));
                    glUniform1i(p.topRight, table.topRight ? 1 : 0);
                    glBindVertexArray(im.emptyVao);
                    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, set.impostors.id);
                } else {
                    const bool volume = run.kind == DrawKind::Volume;
                    const detail::GlyphProgram& p = im.programs.glyph(volume ? volumeVariant : stackVariant);
                    glUseProgram(p.id);
                    glUniformMatrix4fv(p.viewProj, 1, GL_FALSE, &vp[0][0]);
                    glUniform1f(p.ambient, f.ambient);
                    if ((volume ? volumeVariant : stackVariant).specular) glUniform1fv(p.specular, 256, specular.data());
                    glUniform1ui(p.texturedMask, table.texturedMask);
                    glUniform1i(p.texturePattern, static_cast<GLint>(table.texturePattern));
                    glUniform1i(p.slabSamples, volumeSlab);
                    glUniform4fv(p.clip, 6, &clip[0].x);
                    im.bindLayout(volume ? set.volumeVertices.id : set.stackVertices.id, volume || fullStackLayout);
                    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, volume ? set.volumeIndices.id : set.stackIndices.id);
                }
            }
            if (run.kind == DrawKind::Impostor) {
                glDrawArrays(GL_TRIANGLES, static_cast<GLint>(run.first * 6), static_cast<GLsizei>(run.count * 6));
            } else {
                const detail::TexturePool& pool = im.residency.pool(run.pool);
                glBindTexture(GL_TEXTURE_2D_ARRAY, pool.texture);
                const detail::GlyphProgram& p = im.programs.glyph(run.kind == DrawKind::Volume ? volumeVariant : stackVariant);
                glUniform1i(p.textureSize, pool.size);
                glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(run.count), GL_UNSIGNED_INT,
                               reinterpret_cast<void*>(run.first * sizeof(GLuint)));
            }
            ++stats.drawCalls;
        }
    }

    // The glyphs of a frame: plan, variants, buffers, runs.
    void drawItems(const FrameList& f, const Viewport& target, const glm::mat4& vp, const std::array<glm::vec4, 6>& clip, std::size_t budget,
                   FrameStats& stats) {
        Impl& im = *this;
        auto t0 = Clock::now();
        if (f.resources != im.resources || f.generation != im.generation || im.residency.textureBytes() > budget) {
            // Addresses may have been reused, or over budget: start afresh (keeping the storage unless over budget).
            im.residency.release(im.residency.textureBytes() <= budget, budget);
            im.resources = f.resources;
            im.generation = f.generation;
        }
        im.residency.beginFrame();
        im.uploadPalettes(*f.table);
        FramePlan frame = planFrame(f, stats.uploads);
        const FrameVariants variants = frameVariants(f, frame);
        const bool fullStackLayout = variants.stack.textured;  // the full vertex layout only where it is read
        detail::StreamSet& set = writeBuffers(f, frame, fullStackLayout);
        stats.uploadSeconds = since(t0);
        t0 = Clock::now();
        drawRuns(f, frame, variants, set, target, vp, clip, fullStackLayout, stats);
        glBindVertexArray(0);
        detail::Streams::end(set);
        stats.drawSeconds = since(t0);
        stats.glyphs = f.counts.glyphs - f.counts.culled;
    }

    void drawLines(const std::vector<float>& vertices, const glm::mat4& vp) {
        if (vertices.empty()) return;
        // A fresh buffer each time (small): rewriting one an earlier frame reads would wait for it.
        const GLuint buffer = lineRing[static_cast<std::size_t>(lineIndex)];
        lineIndex = (lineIndex + 1) % static_cast<int>(lineRing.size());
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(), GL_STREAM_DRAW);
        glUseProgram(programs.line().id);
        glUniformMatrix4fv(programs.line().viewProj, 1, GL_FALSE, &vp[0][0]);
        glBindVertexArray(lineVao);
        glBindVertexBuffer(0, buffer, 0, 7 * sizeof(float));
        glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices.size() / 7));
        glBindVertexArray(0);
    }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

void Renderer::releaseTextures() { impl_->residency.release(); }

void Renderer::setLargeFrameBytes(std::size_t bytes) { impl_->streams.setLargeFrameBytes(bytes); }

void Renderer::draw(const Scene& scene, const Camera& camera, GlyphResources& resources, const Viewport& target,
                    const GlRenderOptions& options) {
    buildFrameList(frame_, scene, camera, resources, target.width, target.height, options.frame);
    draw(frame_, target, {.clear = options.clear, .opaque = options.opaque});
    stats_.prepareSeconds = frame_.buildSeconds;
}

void Renderer::draw(const FrameList& f, const Viewport& target, const GlDrawOptions& options) {
    Impl& im = *impl_;
    stats_ = {};
    stats_.prepareSeconds = f.buildSeconds;
    const glm::mat4 vp = viewProjection(f.camera, target.width, target.height);
    const std::array<glm::vec4, 6> clip = clipPlanesOf(f);
    setClipPlanes(false);

    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glViewport(0, 0, target.width, target.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied "over"
    if (options.clear) {  // opaque: the picture over its background (scene/overlay/backdrop.h)
        const glm::vec3 bg = options.opaque ? f.backdrop.colour : glm::vec3(0.0f);
        glClearColor(bg.r, bg.g, bg.b, options.opaque ? 1.0f : 0.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    // The frame's lines, under the glyphs or over everything, as the CPU backend draws them.
    auto drawLines = [&](bool over) {
        std::vector<float> v;
        v.reserve(f.lines.size() * 14);
        for (const LineSegment& l : f.lines)
            if (l.over == over) addLine(v, l.a, l.b, l.premultiplied());
        if (!v.empty()) im.drawLines(v, vp);
    };
    drawLines(false);

    const bool rim = f.backdrop.rim && !f.items.empty() && f.table;  // the glyphs into a layer of their own first
    if (rim && !im.rim) im.rim = std::make_unique<detail::RimPass>();
    if (!f.items.empty() && f.table) {
        const Viewport into = rim ? im.rim->layer(target.width, target.height) : target;  // (cleared whole, before the cut)
        if (f.glyphRight < target.width) {  // the legend's column: no glyph drawn there
            glEnable(GL_SCISSOR_TEST);
            glScissor(0, 0, std::max(0, f.glyphRight), target.height);
        }
        im.drawItems(f, into, vp, clip, budget_, stats_);
        glDisable(GL_SCISSOR_TEST);
    }
    setClipPlanes(false);
    if (rim) im.rim->compose(target, f.backdrop.rimColour);  // the sprites, the lines over them and whatever the caller draws next are not cut

    im.sprites.draw(f.sprites, target.width, target.height);
    drawLines(true);
    stats_.residentStacks = im.residency.residentStacks();
    stats_.textureBytes = im.residency.textureBytes();
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

RgbaImage renderGl(Renderer& renderer, const Scene& scene, const Camera& camera, GlyphResources& resources, int width,
                   int height, const GlRenderOptions& options, bool opaque) {
    RenderTarget target(width, height, TargetFormat::Float32);
    GlRenderOptions o = options;
    o.opaque = o.opaque || opaque;  // cleared to the background (black: the same colours as transparent)
    renderer.draw(scene, camera, resources, target, o);
    return target.read(opaque);
}

RgbaImage renderGl(Renderer& renderer, const FrameList& frame, bool opaque) {
    RenderTarget target(frame.width, frame.height, TargetFormat::Float32);
    renderer.draw(frame, target.viewport(), {.opaque = opaque});
    return target.read(opaque);
}

std::string currentRenderer() {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return s ? s : "";
}

}  // namespace vol::gl
