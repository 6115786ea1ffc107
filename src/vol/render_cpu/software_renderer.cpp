#include "vol/render_cpu/software_renderer.h"

namespace vol {

RgbaImage renderCpu(const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height,
                    const CpuRenderOptions& options) {
    FrameOptions fo;
    fo.mode = options.mode;
    fo.shareSlices = options.shareSlices;
    fo.volumeSlicing = options.volumeSlicing;
    fo.grid = options.grid;
    fo.subset = options.subset;
    fo.progress = options.progress;
    fo.interleaveOverlaps = options.interleaveOverlaps;
    const FrameList frame = buildFrameList(scene, camera, resources, width, height, fo);
    CpuTarget target(width, height);
    RgbaImage image;
    draw(frame, target, image, options.opaqueBackground);
    return image;
}

}  // namespace vol
