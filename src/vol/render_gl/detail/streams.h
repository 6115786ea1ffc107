#pragma once
// The OpenGL backend's per-frame buffers: each frame's vertices, indices and impostor records are
// written straight into mapped buffers, in a ring of three sets, so that writing one frame does not
// wait for the frames still drawing from the others (llvmpipe would); a set is mapped without the
// driver's synchronization after waiting for the fence of the frame that last used it. A frame
// larger than `largeFrameBytes` takes a single set and frees the others (memory stays one frame's worth).
#include <epoxy/gl.h>

#include <array>
#include <cstddef>

namespace vol::gl::detail {

struct MappedBuffer {
    GLuint id = 0;
    std::size_t capacity = 0;
    /// Maps the first `bytes` for writing (growing the buffer first when needed); nullptr for 0 bytes.
    void* map(std::size_t bytes);
    void unmap();
    void free();
};

struct StreamSet {
    MappedBuffer stackVertices, stackIndices, volumeVertices, volumeIndices, impostors;
    GLsync fence = nullptr;
    void waitUntilUnused();
    void free();
};

class Streams {
public:
    Streams();
    ~Streams();
    Streams(const Streams&) = delete;
    Streams& operator=(const Streams&) = delete;

    /// The set this frame writes into, once its last frame is done with it.
    StreamSet& begin(std::size_t frameBytes);
    /// Marks the set as used by the commands issued so far.
    static void end(StreamSet& set) { set.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0); }
    void setLargeFrameBytes(std::size_t bytes) { largeFrameBytes_ = bytes; }

private:
    static constexpr int kRing = 3;
    std::array<StreamSet, kRing> ring_;
    int next_ = 0;
    std::size_t largeFrameBytes_ = std::size_t{64} << 20;
};

}  // namespace vol::gl::detail
