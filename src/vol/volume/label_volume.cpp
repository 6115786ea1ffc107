#include "vol/volume/label_volume.h"

#include <algorithm>
#include <cmath>

#include "vol/base/assert.h"

namespace vol {

LabelVolume::LabelVolume(int d) : d_(d) {
    VOL_ASSERT(d >= kMinResolution && d <= kMaxResolution, "LabelVolume(): resolution outside [1, 1024]");
    data_.assign(static_cast<std::size_t>(d) * d * d, 0);
}

std::uint8_t LabelVolume::sampleNearest(float a, float b, float c) const {
    const float s = 0.5f * static_cast<float>(d_);
    const int i = static_cast<int>(std::floor((a + 1.0f) * s));
    const int j = static_cast<int>(std::floor((b + 1.0f) * s));
    const int k = static_cast<int>(std::floor((c + 1.0f) * s));
    if (i < 0 || j < 0 || k < 0 || i >= d_ || j >= d_ || k >= d_) return 0;
    return at(i, j, k);
}

std::size_t LabelVolume::count(std::uint8_t label) const {
    return static_cast<std::size_t>(std::count(data_.begin(), data_.end(), label));
}

}  // namespace vol
