#include "vol/render_gl/detail/streams.h"

#include <algorithm>

namespace vol::gl::detail {

// Through GL_COPY_WRITE_BUFFER: binding the element array buffer would change the bound vertex array.
void* MappedBuffer::map(std::size_t bytes) {
    if (!id) glGenBuffers(1, &id);
    constexpr GLenum target = GL_COPY_WRITE_BUFFER;
    glBindBuffer(target, id);
    if (bytes > capacity) {
        capacity = std::max(bytes, capacity + capacity / 2);
        glBufferData(target, static_cast<GLsizeiptr>(capacity), nullptr, GL_STREAM_DRAW);
    }
    if (bytes == 0) return nullptr;
    return glMapBufferRange(target, 0, static_cast<GLsizeiptr>(bytes), GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_UNSYNCHRONIZED_BIT);
}

void MappedBuffer::unmap() {
    glBindBuffer(GL_COPY_WRITE_BUFFER, id);
    glUnmapBuffer(GL_COPY_WRITE_BUFFER);
}

void MappedBuffer::free() {
    if (!id) return;
    glDeleteBuffers(1, &id);
    id = 0;
    capacity = 0;
}

void StreamSet::waitUntilUnused() {
    if (!fence) return;
    while (glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, 1'000'000'000) == GL_TIMEOUT_EXPIRED) {
    }
    glDeleteSync(fence);
    fence = nullptr;
}

void StreamSet::free() {
    waitUntilUnused();
    for (MappedBuffer* b : {&stackVertices, &stackIndices, &volumeVertices, &volumeIndices, &impostors}) b->free();
}

Streams::Streams() = default;

Streams::~Streams() {
    for (StreamSet& s : ring_) s.free();
}

StreamSet& Streams::begin(std::size_t frameBytes) {
    const bool large = frameBytes > largeFrameBytes_;
    if (large) {
        for (std::size_t k = 1; k < ring_.size(); ++k) ring_[k].free();
        next_ = 0;
    }
    StreamSet& s = ring_[static_cast<std::size_t>(next_)];
    next_ = large ? 0 : (next_ + 1) % kRing;
    s.waitUntilUnused();
    return s;
}

}  // namespace vol::gl::detail
