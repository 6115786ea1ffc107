#pragma once
// A label volume with a precomputed outward normal per voxel, for Lambert shading of slices.
// The normal at a voxel of material m is the negated gradient of the indicator (label == m),
// smoothed over the 26-neighbourhood by a separable 3x3x3 Sobel filter (seed 10.3.2 counts free
// voxels in that neighbourhood), so the sand inside the glass is shaded by its own surface.
// Normals are stored as one byte: 0 = none (uniform surroundings), else an index into a table of
// 255 directions spread evenly over the sphere (error under 8 degrees).
#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "vol/volume/label_volume.h"

namespace vol {

/// The 256 normal directions; [0] is the zero vector ("no normal").
const std::array<glm::vec3, 256>& normalTable();
/// The table index nearest to a direction (0 for a zero vector).
std::uint8_t encodeNormal(const glm::vec3& n);

/// Label and normal code of every voxel, interleaved (label | code << 8) and stored in 4x4x4 bricks
/// of 128 bytes, so that a slice plane crossing the volume in any direction reads few cache lines
/// (the linear layout of LabelVolume makes every step along c a 2 * d^2 byte jump).
class ShadingVolume {
public:
    explicit ShadingVolume(std::shared_ptr<const LabelVolume> labels);

    const LabelVolume& labels() const { return *labels_; }
    int dim() const { return labels_->dim(); }
    /// Position of voxel (i,j,k) in the bricked array.
    std::size_t brickIndex(int i, int j, int k) const {
        const std::size_t b = (static_cast<std::size_t>(k >> 2) * bricks_ + static_cast<std::size_t>(j >> 2)) * bricks_ +
                              static_cast<std::size_t>(i >> 2);
        return (b << 6) | static_cast<std::size_t>(((k & 3) << 4) | ((j & 3) << 2) | (i & 3));
    }
    /// label | normal code << 8 at a bricked position.
    std::uint16_t voxel(std::size_t brickPosition) const { return voxels_[brickPosition]; }
    std::uint8_t normalCode(int i, int j, int k) const { return static_cast<std::uint8_t>(voxels_[brickIndex(i, j, k)] >> 8); }
    glm::vec3 normal(int i, int j, int k) const { return normalTable()[normalCode(i, j, k)]; }
    std::size_t bytes() const { return labels_->bytes() + voxels_.size() * sizeof(std::uint16_t); }

private:
    std::shared_ptr<const LabelVolume> labels_;
    std::size_t bricks_ = 0;               // bricks per axis: ceil(d / 4)
    std::vector<std::uint16_t> voxels_;    // bricks_^3 * 64 entries
};

}  // namespace vol
