#pragma once
// A cubic label volume: one byte per voxel, 0 = empty, 1.. = material (a glyph part).
// Colours are never stored here; a per-glyph palette maps material -> RGBA when drawing.
//
// Layout: index = i + d * (j + d * k), i (the glyph's a axis) fastest, then j (b, "up"), then k (c);
// the order glTexImage3D expects. Voxel (i,j,k) has its centre at glyph coordinates
// (a,b,c) = ((2i+1-d)/d, (2j+1-d)/d, (2k+1-d)/d) inside [-1,1]^3.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace vol {

inline constexpr int kMinResolution = 1;
inline constexpr int kMaxResolution = 1024;

/// Twice-scaled signed voxel-centre coordinate: u = 2i + 1 - d, so the centre is u / d. Exact in integers.
constexpr int centreTimesD(int i, int d) { return 2 * i + 1 - d; }
/// Glyph coordinate of voxel centre i in a volume of resolution d.
constexpr double voxelCentre(int i, int d) { return static_cast<double>(centreTimesD(i, d)) / d; }

class LabelVolume {
public:
    LabelVolume() = default;
    /// An empty (all 0) volume of d^3 voxels. d must lie in [kMinResolution, kMaxResolution].
    explicit LabelVolume(int d);

    int dim() const { return d_; }
    std::size_t voxelCount() const { return data_.size(); }
    std::size_t index(int i, int j, int k) const {
        return static_cast<std::size_t>(i) + static_cast<std::size_t>(d_) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(d_) * static_cast<std::size_t>(k));
    }
    std::uint8_t at(int i, int j, int k) const { return data_[index(i, j, k)]; }
    void set(int i, int j, int k, std::uint8_t label) { data_[index(i, j, k)] = label; }
    std::span<const std::uint8_t> data() const { return data_; }
    std::span<std::uint8_t> data() { return data_; }
    std::size_t bytes() const { return data_.size(); }

    /// Label of the voxel containing glyph point (a,b,c); 0 outside [-1,1]^3.
    std::uint8_t sampleNearest(float a, float b, float c) const;
    /// Number of voxels with this label.
    std::size_t count(std::uint8_t label) const;

    bool operator==(const LabelVolume&) const = default;

private:
    int d_ = 0;
    std::vector<std::uint8_t> data_;
};

}  // namespace vol
