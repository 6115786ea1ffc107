// Slab sampling (seed eq 10.10), C++ and GLSL 4.30 like shading_formulas.inc: the slicer's texels
// (slicing/slicer.cpp), the CPU renderer's volume items (render_cpu/cpu_slices.cpp) and the OpenGL
// renderer's hardware slicing (render_gl/detail/shaders.h) sample a slab with it. `samples` samples
// from glyph point q, `step` apart towards the viewer (glyph units), in a volume of d^3 voxels spanning
// [-1,1]^3. The includer defines uint slabVoxel(ivec3 v) for a voxel v inside the volume: its label in
// the low byte, its normal code in the next (C++: slicing/shading/slab_sampler.h). Returns the front-most
// occupied voxel (x) and how many samples are occupied (y).
VOL_SHADER_SOURCE(

VOL_SHADER_FN uvec2 sampleSlab(vec3 q, vec3 step, int samples, int d) {
    float fd = float(d);
    float scale = 0.5f * fd;
    uint front = 0u;
    uint occupied = 0u;
    for (int m = 0; m < samples; ++m) {
        vec3 v = (q + 1.0f) * scale;
        if (v.x >= 0.0f && v.y >= 0.0f && v.z >= 0.0f && v.x < fd && v.y < fd && v.z < fd) {
            uint voxel = slabVoxel(ivec3(v));
            if ((voxel & 255u) != 0u) {
                front = voxel;
                occupied += 1u;
            }
        }
        q += step;
    }
    return uvec2(front, occupied);
}

)
