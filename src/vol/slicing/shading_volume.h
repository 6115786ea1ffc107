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

class ShadingVolume {
public:
    explicit ShadingVolume(std::shared_ptr<const LabelVolume> labels);

    const LabelVolume& labels() const { return *labels_; }
    int dim() const { return labels_->dim(); }
    std::uint8_t normalCode(std::size_t voxelIndex) const { return normals_[voxelIndex]; }
    glm::vec3 normal(std::size_t voxelIndex) const { return normalTable()[normals_[voxelIndex]]; }
    std::size_t bytes() const { return labels_->bytes() + normals_.size(); }

private:
    std::shared_ptr<const LabelVolume> labels_;
    std::vector<std::uint8_t> normals_;  // one code per voxel, same layout as the labels
};

}  // namespace vol
