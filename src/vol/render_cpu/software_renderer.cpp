#include "vol/render_cpu/software_renderer.h"

namespace vol {

RgbaImage renderCpu(const Scene& scene, const Camera& camera, GlyphResources& resources, int width, int height,
                    const CpuRenderOptions& options) {
    const FrameList frame = buildFrameList(scene, camera, resources, width, height, options.frame);
    CpuTarget target(width, height);
    RgbaImage image;
    draw(frame, target, image, options.opaqueBackground, options.draw);
    return image;
}

}  // namespace vol
