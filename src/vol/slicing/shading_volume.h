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
/// (the linear layout of LabelVolume makes every step along c a 2 * d^2 byte jump). Bricks with the
/// same voxels (empty space above all) are stored once and reached through a table of offsets: the
/// palette coding of seed 11.2 applied to whole bricks. What a voxel reads is unchanged, bit for bit.
class ShadingVolume {
public:
    /// share false: every brick stored, even repeated ones (the layout to measure sharing against).
    explicit ShadingVolume(const LabelVolume& labels, bool share = true);
    explicit ShadingVolume(const std::shared_ptr<const LabelVolume>& labels);

    int dim() const { return d_; }
    /// Voxel (i,j,k) in the order of every brick stored: brick number * 64 + place in the brick. Linear
    /// in each axis's part, so that the slicer splits it into per-axis tables.
    std::size_t denseIndex(int i, int j, int k) const {
        const std::size_t b = (static_cast<std::size_t>(k >> 2) * bricks_ + static_cast<std::size_t>(j >> 2)) * bricks_ +
                              static_cast<std::size_t>(i >> 2);
        return (b << 6) | static_cast<std::size_t>(((k & 3) << 4) | ((j & 3) << 2) | (i & 3));
    }
    /// Position of voxel (i,j,k) in the stored bricks: its brick's offset, then its place in it.
    std::size_t brickIndex(int i, int j, int k) const { return storedIndex(denseIndex(i, j, k)); }
    std::size_t storedIndex(std::size_t dense) const { return offsets_[dense >> 6] | (dense & 63); }
    /// label | normal code << 8 at a stored position (brickIndex), or at a dense one.
    std::uint16_t voxel(std::size_t brickPosition) const { return voxels_[brickPosition]; }
    std::uint16_t voxelAtDense(std::size_t dense) const { return voxels_[storedIndex(dense)]; }
    std::uint8_t label(int i, int j, int k) const { return static_cast<std::uint8_t>(voxels_[brickIndex(i, j, k)] & 0xFF); }
    std::uint8_t normalCode(int i, int j, int k) const { return static_cast<std::uint8_t>(voxels_[brickIndex(i, j, k)] >> 8); }
    glm::vec3 normal(int i, int j, int k) const { return normalTable()[normalCode(i, j, k)]; }
    std::size_t bytes() const {
        return voxels_.size() * sizeof(std::uint16_t) + offsets_.size() * sizeof(std::uint32_t) + near_.size() * sizeof(std::uint64_t);
    }
    /// What the same voxels would hold without sharing bricks (every brick stored).
    std::size_t denseBytes() const { return offsets_.size() * 64 * sizeof(std::uint16_t); }
    /// Bricks stored (distinct), of all bricks.
    std::size_t storedBricks() const { return voxels_.size() / 64; }
    /// Whether the brick of voxels 4 bi..4 bi + 3 along i (and likewise j, k) holds no material: a ray
    /// may step over it.
    bool emptyBrick(int bi, int bj, int bk) const { return emptyReach(bi, bj, bk) > 0; }
    /// How far empty space reaches round a brick, in bricks: 0 where the brick holds material; r > 0
    /// where every brick within r - 1 of it along each axis (the cube of 2r - 1 bricks on a side
    /// centred on it, cut to the volume) is empty: a ray may step over that whole cube at once. The
    /// Chebyshev distance to the nearest brick with material (the volume's side in bricks, at most 255,
    /// where none has any).
    int emptyReach(int bi, int bj, int bk) const {
        return emptyReach_[(static_cast<std::size_t>(bk) * bricks_ + static_cast<std::size_t>(bj)) * bricks_ + static_cast<std::size_t>(bi)];
    }
    std::size_t bricks() const { return offsets_.size(); }
    /// Whether voxel (i, j, k) or one of its 26 neighbours holds material: where a surface sampled
    /// finer than the voxels (a near glyph drawn from its formula) may pass. Elsewhere it may not.
    bool nearMaterial(int i, int j, int k) const {
        const std::size_t row = static_cast<std::size_t>(k) * static_cast<std::size_t>(d_) + static_cast<std::size_t>(j);
        return (near_[row * words_ + static_cast<std::size_t>(i >> 6)] >> (i & 63)) & 1u;
    }

private:
    int d_ = 0;
    std::size_t bricks_ = 0;               // bricks per axis: ceil(d / 4)
    std::vector<std::uint32_t> offsets_;   // per brick: where its 64 voxels start in voxels_
    std::vector<std::uint16_t> voxels_;    // the distinct bricks, 64 entries each
    std::vector<std::uint8_t> emptyReach_;   // per brick: emptyReach()
    std::size_t words_ = 0;                  // 64-bit words per row of nearMaterial
    std::vector<std::uint64_t> near_;        // nearMaterial, a bit per voxel, rows along i

    void findEmptyReach();
    void findNearMaterial(const LabelVolume& labels);
};

}  // namespace vol
