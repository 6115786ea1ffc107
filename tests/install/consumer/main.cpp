// consumer OUT.png: 50 records of the 2sphere data as hourglasses (the default mapping, seed table
// H.1), drawn by the CPU renderer through the installed libraries, written as PNG; prints the count
// of glyphs and of pixels that are not background.
#include <cstdio>
#include <exception>

#include "vol/backend/backend.h"
#include "vol/data/source.h"
#include "vol/glyphs/glyph_type.h"
#include "vol/io/png.h"
#include "vol/mapping/mapping.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/scene/frame/glyph_resources.h"
#include "vol/scene/overlay/plot_overlay.h"
#include "vol/scene/plot_scene.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: consumer OUT.png\n");
        return 2;
    }
    try {
        const vol::Table table = vol::openSource({.data = "2sphere", .records = 50, .seed = 1});
        const vol::GlyphType* type = vol::findGlyphType("hourglass");
        if (!type) return 3;
        const vol::Mapping mapping = vol::defaultMapping(*type, table);
        vol::Scene scene;
        const vol::PlotData plot = vol::makePlotScene(scene, mapping, table);
        const int width = 320, height = 240;
        const vol::Camera camera = vol::frameCamera(vol::Camera{}, scene, width, height);
        vol::GlyphResources resources(scene.prefs.resolution, scene.prefs.templateLevels);
        vol::FrameList frame;
        vol::buildFrameList(frame, scene, camera, resources, width, height, {.grid = true});
        std::string why;
        auto backend = vol::makeBackend("cpu", width, height, why);
        if (!backend) {
            std::fprintf(stderr, "consumer: %s\n", why.c_str());
            return 4;
        }
        const vol::RgbaImage image = backend->render(frame);
        vol::writePng(argv[1], image);
        std::size_t lit = 0;
        for (std::size_t i = 0; i < image.pixels.size(); i += 4) lit += image.pixels[i] + image.pixels[i + 1] + image.pixels[i + 2] > 0;
        std::printf("glyphs %zu of %zu records, %dx%d, lit pixels %zu\n", scene.glyphs.size(), plot.report.total, image.width, image.height, lit);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "consumer: %s\n", e.what());
        return 1;
    }
}
