#include "vol/render_gl/render_target.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "vol/base/assert.h"

namespace vol::gl {

RenderTarget::RenderTarget(int width, int height, TargetFormat format) : width_(width), height_(height), format_(format) {
    VOL_ASSERT(width > 0 && height > 0, "gl::RenderTarget(): expected a positive size");
    glGenFramebuffers(1, &framebuffer_);
    glGenTextures(1, &colour_);
    glBindTexture(GL_TEXTURE_2D, colour_);
    glTexStorage2D(GL_TEXTURE_2D, 1, format == TargetFormat::Float32 ? GL_RGBA32F : GL_RGBA8, width, height);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        glDeleteFramebuffers(1, &framebuffer_);
        glDeleteTextures(1, &colour_);
        throw std::runtime_error("gl::RenderTarget(): framebuffer incomplete");
    }
}

RenderTarget::~RenderTarget() {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &colour_);
}

RgbaImage RenderTarget::read(bool opaque) const { return readFramebuffer(framebuffer_, width_, height_, opaque); }

void RenderTarget::readFloat(std::vector<glm::vec4>& out) const {
    std::vector<glm::vec4> rows(static_cast<std::size_t>(width_) * height_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rows.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    out.resize(rows.size());
    for (int y = 0; y < height_; ++y)  // GL rows are bottom to top
        std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>(height_ - 1 - y) * width_, width_, out.begin() + static_cast<std::ptrdiff_t>(y) * width_);
}

RgbaImage readFramebuffer(unsigned framebuffer, int width, int height, bool opaque) {
    std::vector<float> rgba(static_cast<std::size_t>(width) * height * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    RgbaImage out(width, height);
    for (int y = 0; y < height; ++y) {
        const float* src = &rgba[static_cast<std::size_t>(height - 1 - y) * width * 4];  // GL rows are bottom to top
        std::uint8_t* dst = out.at(0, y);
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c) {
                const float v = c == 3 && opaque ? 1.0f : std::clamp(src[x * 4 + c], 0.0f, 1.0f);
                dst[x * 4 + c] = static_cast<std::uint8_t>(v * 255.0f + 0.5f);
            }
    }
    return out;
}

}  // namespace vol::gl
