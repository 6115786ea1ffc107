#include "closeup.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "protocol.h"
#include "vol/base/output_path.h"
#include "vol/io/png.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/scene/frame/glyph_resources.h"

namespace vol::bench {

namespace {
constexpr float kCloseupShare = 0.6f;  // of the view's smaller side: 300 px of 500x500
constexpr int kTurnFrames = 20;
constexpr float kViewStep = 20.0f;  // degrees between the views compared
}  // namespace

Scene closeupScene(const GlyphType& type) {
    Scene s;
    s.type = &type;
    GlyphInstance g;
    for (std::size_t f = 0; f < kFeatureCount; ++f) g.values[f] = type.defaultValue(static_cast<Feature>(f));
    g.values[index(Feature::X)] = g.values[index(Feature::Y)] = g.values[index(Feature::Z)] = 0.5f;
    s.glyphs.push_back(g);
    s.prefs.glyphSize = 0.1f;
    return s;
}

PictureDifference litDifference(const RgbaImage& a, const RgbaImage& b) {
    PictureDifference d;
    if (a.width != b.width || a.height != b.height) return {0, 255.0, 100.0};
    std::size_t over = 0;
    double sum = 0;
    for (std::size_t i = 0; i + 3 < a.pixels.size(); i += 4) {
        const auto* p = &a.pixels[i];
        const auto* q = &b.pixels[i];
        if (p[0] + p[1] + p[2] == 0 && q[0] + q[1] + q[2] == 0) continue;
        int delta = 0;
        for (int c = 0; c < 3; ++c) delta = std::max(delta, std::abs(p[c] - q[c]));
        ++d.lit, sum += delta, over += delta > 24;
    }
    if (d.lit) d.mean = sum / static_cast<double>(d.lit), d.overPercent = 100.0 * static_cast<double>(over) / static_cast<double>(d.lit);
    return d;
}

int litExtent(const RgbaImage& image) {
    int x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const auto* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 4];
            if (p[0] + p[1] + p[2] == 0) continue;
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    return x1 < 0 ? 0 : std::max(x1 - x0, y1 - y0) + 1;
}

void measureCloseup(Figures& f, FrameBackend& drawer, const Options& o) {
    using Clock = std::chrono::steady_clock;
    Scene scene = closeupScene(*o.type);
    scene.prefs.lod.nearFormula = o.nearFormula;
    f.glyphSize = scene.prefs.glyphSize;
    std::string why;
    const std::unique_ptr<FrameBackend> cpu = makeBackend(std::string(kReferenceBackend), o.width, o.height, why);
    if (!cpu) throw std::runtime_error(why);
    FrameList frame;
    auto picture = [&](FrameBackend& b, const Scene& s, const Camera& c, GlyphResources& res) {
        buildFrameList(frame, s, c, res, o.width, o.height, {.mode = RenderMode::HighDetail, .grid = false});
        return b.render(frame);
    };
    // The zoom at which the glyph's lit box is about kCloseupShare of the view (two corrections).
    const float wanted = kCloseupShare * static_cast<float>(std::min(o.width, o.height));
    Camera cam;
    cam.projection = o.projection;
    GlyphResources res(scene.prefs.resolution, scene.prefs.templateLevels);
    for (int i = 0; i < 2; ++i) {
        const int extent = litExtent(picture(*cpu, scene, cam, res));
        if (extent == 0) throw std::runtime_error("close-up: the glyph draws no pixel");
        cam.zoom *= wanted / static_cast<float>(extent);
    }
    // The references: the formula sampled by planes 0.25 px apart (the near level's own planes are 1 px
    // apart); the template voxelized at 512^3 and sliced 0.5 px apart.
    Scene fine = scene, voxels = scene;
    fine.prefs.lod.nearFormula = true, fine.prefs.lod.planePixels = 0.25f, fine.prefs.lod.maxPlanes = 4096;
    // At least 1.7 voxels a pixel: 512^3 for 300 px.
    voxels.prefs.resolution = 64;
    while (voxels.prefs.resolution < 512 && static_cast<float>(voxels.prefs.resolution) < 1.7f * wanted) voxels.prefs.resolution *= 2;
    voxels.prefs.lod.planePixels = 0.5f, voxels.prefs.lod.maxPlanes = 4096, voxels.prefs.lod.nearFormula = false;
    GlyphResources fineRes(fine.prefs.resolution, fine.prefs.templateLevels), voxelRes(voxels.prefs.resolution, voxels.prefs.templateLevels);
    double levels = 0, over = 0, voxelLevels = 0, voxelOver = 0;
    for (int v = 0; v < 3; ++v) {
        Camera c = cam;
        c.azimuth += kViewStep * static_cast<float>(v);
        const RgbaImage ours = picture(drawer, scene, c, res);
        const RgbaImage reference = picture(*cpu, fine, c, fineRes), voxelReference = picture(*cpu, voxels, c, voxelRes);
        const PictureDifference d = litDifference(ours, reference), dv = litDifference(ours, voxelReference);
        levels += d.mean / 3.0, over += d.overPercent / 3.0, voxelLevels += dv.mean / 3.0, voxelOver += dv.overPercent / 3.0;
        if (v == 0 && !o.stopPictures.empty()) {
            writePng(framePath(o.stopPictures, 0, 3), ours), writePng(framePath(o.stopPictures, 1, 3), reference);
            writePng(framePath(o.stopPictures, 2, 3), voxelReference);
        }
        if (v == 0) f.closeupPixels = litExtent(ours);
    }
    f.closeupVoxelLevels = voxelLevels, f.closeupVoxelOverPercent = voxelOver;
    f.closeupLevels = levels, f.closeupOverPercent = over;
    std::vector<double> ms;
    for (int i = 0; i < kTurnFrames; ++i) {
        Camera c = cam;
        c.azimuth += 2.0f * static_cast<float>(i + 1);
        const auto t0 = Clock::now();
        buildFrameList(frame, scene, c, res, o.width, o.height, {.mode = RenderMode::HighDetail, .grid = false});
        drawer.draw(frame);
        ms.push_back(1000.0 * std::chrono::duration<double>(Clock::now() - t0).count());
    }
    f.hdMsP50 = percentile(ms, 0.5), f.hdMsP95 = percentile(ms, 0.95), f.hdMsMax = percentile(ms, 1.0);
    f.hdFps = 1000.0 / f.hdMsP50;
    f.volumes = frame.counts.volumes, f.stacks = frame.counts.stacks, f.impostors = frame.counts.impostors;
}

}  // namespace vol::bench
