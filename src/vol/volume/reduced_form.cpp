#include "vol/volume/reduced_form.h"

#include <algorithm>
#include <array>
#include <mutex>

#include "vol/base/assert.h"

namespace vol {

RadiusTable::RadiusTable(int d) : d_(d), h_((d + 1) / 2) {
    VOL_ASSERT(d >= kMinResolution && d <= kMaxResolution, "RadiusTable(): resolution outside [1, 1024]");
    // |u| for half-index h: even d -> 2h+1, odd d -> 2h.
    auto absU = [d](int h) { return static_cast<std::uint32_t>(d % 2 == 0 ? 2 * h + 1 : 2 * h); };
    std::vector<std::uint32_t> all;
    all.reserve(static_cast<std::size_t>(h_) * h_);
    for (int a = 0; a < h_; ++a)
        for (int c = 0; c < h_; ++c) all.push_back(absU(a) * absU(a) + absU(c) * absU(c));
    radii_ = all;
    std::sort(radii_.begin(), radii_.end());
    radii_.erase(std::unique(radii_.begin(), radii_.end()), radii_.end());
    VOL_ASSERT(radii_.size() <= 65535, "RadiusTable(): too many distinct radii for 16-bit columns");
    lut_.resize(all.size());
    for (std::size_t n = 0; n < all.size(); ++n)
        lut_[n] = static_cast<std::uint16_t>(std::lower_bound(radii_.begin(), radii_.end(), all[n]) - radii_.begin());
}

std::shared_ptr<const RadiusTable> RadiusTable::get(int d) {
    static std::mutex mutex;
    static std::array<std::shared_ptr<const RadiusTable>, kMaxResolution + 1> tables;
    VOL_ASSERT(d >= kMinResolution && d <= kMaxResolution, "RadiusTable::get(): resolution outside [1, 1024]");
    std::lock_guard lock(mutex);
    if (!tables[d]) tables[d] = std::make_shared<const RadiusTable>(d);
    return tables[d];
}

std::uint8_t decodeVoxel(const ReducedForm& form, const RadiusTable* radii, int i, int j, int k) {
    const int d = form.d;
    if (form.symmetry == Symmetry::Revolution)
        return form.at(radii->column(halfIndex(i, d), halfIndex(k, d)), j);
    if (form.symmetry == Symmetry::None) return form.at(i, j + d * k);
    const int hi = halfIndex(i, d), hj = halfIndex(j, d), hk = halfIndex(k, d);
    const std::uint8_t l1 = form.at(hi, hj), l2 = form.at(hi, hk), l3 = form.at(hj, hk);
    if (l1 == 0 || l2 == 0 || l3 == 0) return 0;
    return std::max({l1, l2, l3});
}

ReducedForm wholeVolumeForm(const LabelVolume& volume) {
    const int d = volume.dim();
    return {.symmetry = Symmetry::None, .d = d, .width = d, .height = d * d,
            .slice = std::vector<std::uint8_t>(volume.data().begin(), volume.data().end())};
}

LabelVolume decode(const ReducedForm& form) {
    const int d = form.d;
    LabelVolume vol(d);
    std::shared_ptr<const RadiusTable> radii;
    if (form.symmetry == Symmetry::Revolution) {
        radii = RadiusTable::get(d);
        VOL_ASSERT(form.width == static_cast<int>(radii->radii().size()) && form.height == d,
                   "decode(): revolution slice does not match its resolution");
    } else if (form.symmetry == Symmetry::None) {
        VOL_ASSERT(form.width == d && form.height == d * d && form.slice.size() == vol.voxelCount(),
                   "decode(): whole-volume slice does not match its resolution");
        std::copy(form.slice.begin(), form.slice.end(), vol.data().begin());  // same layout: i fastest, then j, then k
        return vol;
    } else {
        VOL_ASSERT(form.width == (d + 1) / 2 && form.height == (d + 1) / 2,
                   "decode(): three-plane slice does not match its resolution");
    }
    std::uint8_t* out = vol.data().data();
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < d; ++j)
            for (int i = 0; i < d; ++i) *out++ = decodeVoxel(form, radii.get(), i, j, k);
    return vol;
}

}  // namespace vol
