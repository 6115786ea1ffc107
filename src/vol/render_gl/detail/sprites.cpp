#include "vol/render_gl/detail/sprites.h"

#include <vector>

#include "vol/render_gl/detail/programs.h"

namespace vol::gl::detail {

namespace {

// Record s: (x, y, width, height) in pixels from the top left, then its first texel.
constexpr const char* kSpriteVertex = R"(#version 430 core
struct SpriteRecord { ivec4 rect; uvec4 offset; };
layout(std430, binding = 3) readonly buffer Records { SpriteRecord records[]; };
uniform vec2 uViewport;
flat out int vSprite;
void main() {
    int s = gl_VertexID / 6, k = gl_VertexID % 6;
    ivec4 r = records[s].rect;
    ivec2 corner = ivec2(k == 1 || k == 2 || k == 4 ? 1 : 0, k == 2 || k == 4 || k == 5 ? 1 : 0);
    vec2 p = vec2(r.xy + corner * r.zw);
    gl_Position = vec4(p.x / uViewport.x * 2.0 - 1.0, 1.0 - p.y / uViewport.y * 2.0, 0.0, 1.0);
    vSprite = s;
}
)";

constexpr const char* kSpriteFragment = R"(#version 430 core
struct SpriteRecord { ivec4 rect; uvec4 offset; };
layout(std430, binding = 3) readonly buffer Records { SpriteRecord records[]; };
layout(std430, binding = 4) readonly buffer Texels { uint texels[]; };
uniform vec2 uViewport;
flat in int vSprite;
out vec4 fragColour;
void main() {
    ivec4 r = records[vSprite].rect;
    // the pixel within the sprite, row 0 at the top (the framebuffer's row 0 is the image's bottom)
    ivec2 q = ivec2(int(gl_FragCoord.x), int(uViewport.y) - 1 - int(gl_FragCoord.y)) - r.xy;
    if (q.x < 0 || q.y < 0 || q.x >= r.z || q.y >= r.w) discard;
    fragColour = unpackUnorm4x8(texels[records[vSprite].offset.x + uint(q.y * r.z + q.x)]);
}
)";

struct Record {
    GLint x, y, width, height;
    GLuint offset, unused[3];
};
static_assert(sizeof(Record) == 32);

}  // namespace

SpriteDrawer::SpriteDrawer() {
    program_ = linkProgram(kSpriteVertex, kSpriteFragment, "sprite");
    viewport_ = glGetUniformLocation(program_, "uViewport");
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &records_);
    glGenBuffers(1, &texels_);
}

SpriteDrawer::~SpriteDrawer() {
    glDeleteBuffers(1, &records_);
    glDeleteBuffers(1, &texels_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
}

void SpriteDrawer::draw(const SpriteLayer& layer, int width, int height) {
    if (layer.empty()) return;
    if (layer.hash != hash_ || layer.hash == 0) {
        std::vector<Record> records;
        records.reserve(layer.sprites.size());
        for (const Sprite& s : layer.sprites) records.push_back({s.x, s.y, s.width, s.height, s.offset, {0, 0, 0}});
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, records_);
        glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(records.size() * sizeof(Record)), records.data(), GL_STREAM_DRAW);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, texels_);
        glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(std::max<std::size_t>(layer.texels.size(), 1) * sizeof(std::uint32_t)),
                     layer.texels.empty() ? nullptr : layer.texels.data(), GL_STREAM_DRAW);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
        hash_ = layer.hash;
        count_ = layer.sprites.size();
    }
    glUseProgram(program_);
    glUniform2f(viewport_, static_cast<float>(width), static_cast<float>(height));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, records_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, texels_);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(count_ * 6));
    glBindVertexArray(0);
}

}  // namespace vol::gl::detail
