#pragma once
// slab_sampler.inc as C++: SlabSampler<Fetch>::sampleSlab, with Fetch the volume's voxel read (the
// slabVoxel of the shared text).
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "vol/slicing/shading/shading.h"

namespace vol::shading {

template <class Fetch>
struct SlabSampler {
    Fetch slabVoxel;  // uint(ivec3): label | normal code << 8

#define VOL_SHADER_FN
#define VOL_SHADER_SOURCE(...) __VA_ARGS__
#include "vol/slicing/shading/slab_sampler.inc"
#undef VOL_SHADER_SOURCE
#undef VOL_SHADER_FN
};

template <class Fetch>
SlabSampler<Fetch> slabSampler(Fetch fetch) {
    return SlabSampler<Fetch>{fetch};
}

}  // namespace vol::shading
