#pragma once
// The scene of the seed's performance test (appendix H.2, DESIGN 8), shared by the benchmarks:
// N 2sphere records (seed 1) with the glyph's default mapping (seed table H.1), 128^3 volumes,
// 16 planes per glyph, 128x128 slice textures, Lambert shading.
#include "vol/data/normalize.h"
#include "vol/data/two_sphere.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/scene/scene.h"

namespace vol {

inline Scene makeSeedBenchmarkScene(const GlyphType& type, std::size_t records) {
    const Table table = generateTwoSphere({.records = records, .seed = 1});
    const NormalizedTable norm(table);
    Scene scene;
    scene.type = &type;
    scene.glyphs = makeInstances(defaultMapping(type, table), norm);
    scene.prefs.resolution = 128;
    scene.prefs.slicing = {.planes = 16, .textureSize = 128, .shading = Shading::Lambert, .slabSamples = 1};
    return scene;
}

}  // namespace vol
