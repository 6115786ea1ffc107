#pragma once
// The reduced form of a symmetric glyph volume (seed 11.2.1): a basic slice from which every voxel
// is read through a lookup, reproducing the direct voxelization bit for bit.
//
//  - Revolution (diamond, hourglass): the label depends only on b and on the squared distance from
//    the b axis. Voxel centres take a small set of distinct squared radii m = u_a^2 + u_c^2 (in units
//    of (1/d)^2, u = 2i+1-d). The basic slice has d rows (one per j) and one column per distinct m,
//    sorted; a lookup table shared by every volume of resolution d maps a voxel's (|u_a|, |u_c|) to
//    its column. This is exact, where a uniformly sampled radial profile would not be.
//  - ThreePlaneAnd (cross): a 2D mask over one quadrant of the (p,q) plane, symmetric under sign
//    flips and under p <-> q. A voxel's label is 0 if the mask is 0 on any of its (a,b), (a,c),
//    (b,c) projections, else the largest of the three mask values.
//  - None (glyphs described in a file, glyph_file.h): no symmetry to exploit; the "basic slice" is
//    the whole volume, d wide and d*d high (row j + d k holds voxels (0..d-1, j, k)), so decoding it
//    is a copy and still exact.
#include <cstdint>
#include <memory>
#include <vector>

#include "vol/volume/label_volume.h"

namespace vol {

enum class Symmetry : std::uint8_t { Revolution, ThreePlaneAnd, None };

/// The distinct squared radii of voxel centres at resolution d and the voxel -> column lookup.
class RadiusTable {
public:
    explicit RadiusTable(int d);
    /// Shared instance per resolution (thread-safe, built once).
    static std::shared_ptr<const RadiusTable> get(int d);

    int dim() const { return d_; }
    int half() const { return h_; }  // (d+1)/2 distinct |u| values per axis
    /// Distinct squared radii m = u_a^2 + u_c^2, ascending; the squared radius is m / d^2.
    const std::vector<std::uint32_t>& radii() const { return radii_; }
    /// Column of the basic slice for half-indices (ha, hc), each in [0, half()).
    std::uint16_t column(int ha, int hc) const { return lut_[static_cast<std::size_t>(ha) * h_ + hc]; }
    std::size_t bytes() const { return lut_.size() * sizeof(std::uint16_t) + radii_.size() * sizeof(std::uint32_t); }

private:
    int d_, h_;
    std::vector<std::uint32_t> radii_;
    std::vector<std::uint16_t> lut_;
};

/// Half-index of voxel i: |2i+1-d| / 2, in [0, (d+1)/2).
constexpr int halfIndex(int i, int d) {
    const int u = 2 * i + 1 - d;
    return (u < 0 ? -u : u) / 2;
}

struct ReducedForm {
    Symmetry symmetry = Symmetry::Revolution;
    int d = 0;                       // resolution of the volume it stands for
    int width = 0, height = 0;       // basic slice size: Revolution: radii x d; ThreePlaneAnd: half x half; None: d x d^2
    std::vector<std::uint8_t> slice; // row-major, width fastest

    std::uint8_t at(int x, int y) const { return slice[static_cast<std::size_t>(y) * width + x]; }
    std::size_t bytes() const { return slice.size(); }
    bool operator==(const ReducedForm&) const = default;
};

/// The reduced form of a volume with no symmetry: the whole volume as a d x d^2 slice.
ReducedForm wholeVolumeForm(const LabelVolume& volume);

/// Rebuilds the full label volume from a reduced form.
LabelVolume decode(const ReducedForm& form);
/// Label of voxel (i,j,k) read through the reduced form, without building the volume.
std::uint8_t decodeVoxel(const ReducedForm& form, const RadiusTable* radii, int i, int j, int k);

}  // namespace vol
