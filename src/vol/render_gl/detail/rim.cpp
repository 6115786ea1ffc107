#include "vol/render_gl/detail/rim.h"

#include <stdexcept>
#include <string>

#include "vol/render_gl/detail/programs.h"
#include "vol/slicing/shading/shading_source.h"

namespace vol::gl::detail {

namespace {

constexpr const char* kRimVertex = R"(#version 430 core
void main() {
    vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    gl_Position = vec4(p, 0.0, 1.0);
}
)";

// After the shared formulas: the glyphs' pixel over its rim, premultiplied, for "over" the target.
constexpr const char* kRimFragment = R"(
uniform sampler2D uGlyphs;
uniform vec3 uRimColour;
out vec4 fragColour;
void main() {
    ivec2 size = textureSize(uGlyphs, 0), p = ivec2(gl_FragCoord.xy);
    vec4 g = texelFetch(uGlyphs, p, 0);
    float around = 0.0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 q = p + ivec2(dx, dy);
            if ((dx != 0 || dy != 0) && q.x >= 0 && q.y >= 0 && q.x < size.x && q.y < size.y)
                around = max(around, texelFetch(uGlyphs, q, 0).a);
        }
    float r = rimCoverage(g.a, around);
    fragColour = g + vec4(uRimColour * r, r) * (1.0 - g.a);
}
)";

}  // namespace

RimPass::RimPass() {
    const std::string fragment = std::string("#version 430 core\n") + shading::kGlslPrelude + shading::kGlslFormulas + "\n" + kRimFragment;
    program_ = linkProgram(kRimVertex, fragment, "rim");
    rimColour_ = glGetUniformLocation(program_, "uRimColour");
    glGenVertexArrays(1, &vao_);
}

RimPass::~RimPass() {
    glDeleteVertexArrays(1, &vao_);
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &texture_);
    glDeleteProgram(program_);
}

Viewport RimPass::layer(int width, int height) {
    if (width != width_ || height != height_ || !framebuffer_) {
        glDeleteFramebuffers(1, &framebuffer_);
        glDeleteTextures(1, &texture_);
        glGenFramebuffers(1, &framebuffer_);
        glGenTextures(1, &texture_);
        glBindTexture(GL_TEXTURE_2D, texture_);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, width, height);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw std::runtime_error("gl rim: framebuffer incomplete");
        width_ = width, height_ = height;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    return {framebuffer_, width, height};
}

void RimPass::compose(const Viewport& target, const glm::vec3& rimColour) {
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glViewport(0, 0, target.width, target.height);
    glUseProgram(program_);
    glUniform3f(rimColour_, rimColour.r, rimColour.g, rimColour.b);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glUniform1i(glGetUniformLocation(program_, "uGlyphs"), 0);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace vol::gl::detail
