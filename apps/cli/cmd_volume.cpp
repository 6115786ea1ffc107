// `volumetrics volume`: voxelizes one glyph, prints the size of each representation, writes the
// middle slice as a PNG, and reports template memory for a whole data set.
#include <fmt/format.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <memory>

#include "commands.h"
#include "distributed.h"
#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/base/progress.h"
#include "vol/base/text.h"
#include "vol/data/normalize.h"
#include "vol/glyphs/template_cache.h"
#include "vol/io/png.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/slicing/shading_volume.h"
#include "vol/volume/codecs.h"
#include "vol/base/standard_streams.h"

namespace vol::cli {

namespace {

struct VolumeOptions {
    MappingOptions mapping;
    SourceSpec source;
    float shape = 0.5f;
    float sand = 0.5f;
    int d = 128;
    int levels = 32;
    bool stats = false;
    bool templates = false;
    std::string out;
    int scale = 1;
};

// A fixed colour per material label, for looking at shapes.
constexpr std::uint8_t kMaterialColours[8][3] = {{0, 0, 0},     {120, 170, 255}, {250, 200, 60}, {60, 220, 200},
                                                 {230, 80, 200}, {200, 200, 200}, {100, 255, 100}, {255, 100, 100}};

RgbaImage middleSlice(const LabelVolume& v, int scale) {
    const int d = v.dim(), k = d / 2;
    RgbaImage img(d * scale, d * scale);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const int i = x / scale, j = d - 1 - y / scale;  // b up
            const std::uint8_t label = v.at(i, j, k);
            std::uint8_t* p = img.at(x, y);
            for (int c = 0; c < 3; ++c) p[c] = kMaterialColours[label & 7][c];
            p[3] = 255;
        }
    return img;
}

void printRow(std::string_view what, std::size_t bytes, std::size_t baseline) {
    fmt::print("  {:<44} {:>12}  {:>10.1f}\n", what, bytes, static_cast<double>(baseline) / static_cast<double>(bytes));
}

void printStats(const GlyphType& type, const ShapeParams& p, int d) {
    const LabelVolume vol = type.voxelize(p, d);
    const ReducedForm reduced = type.reduce(p, d);
    const std::size_t base = rgbaBaselineBytes(d);
    const int bits = bitsForLabels(type.maxLabel());
    fmt::print("{} glyph, shape {}, sand {}, resolution {}^3\n", type.name(), p.shape, p.sand, d);
    fmt::print("voxels per material:");
    for (std::size_t m = 0; m < type.materials().size(); ++m)
        fmt::print(" {} {}", type.materials()[m], vol.count(static_cast<std::uint8_t>(m + 1)));
    fmt::print("\n  {:<44} {:>12}  {:>10}\n", "representation", "bytes", "ratio");
    printRow("32-bit RGBA volume (seed baseline)", base, base);
    printRow("label volume, 8 bits per voxel", vol.bytes(), base);
    printRow(fmt::format("palette-packed volume, {} bits per voxel", bits), packLabels(vol.data(), bits).bytes.size(), base);
    if (reduced.symmetry == Symmetry::None)  // a glyph file's type: no symmetry, the slice is the whole volume
        printRow(fmt::format("reduced form: none (no symmetry), {}x{}", reduced.width, reduced.height), reduced.bytes(), base);
    else
        printRow(fmt::format("reduced form: basic slice {}x{}", reduced.width, reduced.height), reduced.bytes(), base);
    printRow(fmt::format("reduced form, palette-packed ({} bits)", bits), packLabels(reduced.slice, bits).bytes.size(), base);
    printRow("reduced form, run-length encoded", rleEncode(reduced.slice).size(), base);
    if (reduced.symmetry == Symmetry::Revolution)
        fmt::print("  (the radius lookup shared by all revolution glyphs at d = {}: {} bytes)\n", d, RadiusTable::get(d)->bytes());
    const bool exact = decode(reduced) == vol;
    fmt::print("reduced form decodes to the direct voxelization: {}\n", exact ? "bit-exact" : "MISMATCH");
    if (!exact) throw InputError("reduced form does not decode to the voxelized volume (a bug; please report it)");
}

void printTemplateStats(const VolumeOptions& o) {
    const Table table = loadSource(o.source);
    if (!o.out.empty()) checkOutputPath(o.out, "--out");  // not over the source it read
    const Mapping mapping = resolveMapping(o.mapping, table);
    const NormalizedTable norm(table);
    const std::vector<GlyphInstance> glyphs = makeInstances(mapping, norm);
    TemplateCache cache(o.d, o.levels);
    std::vector<TemplateKey> keys;
    keys.reserve(glyphs.size());
    for (const GlyphInstance& g : glyphs) keys.push_back(cache.keyFor(mapping.type(), mapping.type().shapeOf(g.values)));
    {
        PhaseProgress progress(fmt::format("building the templates of {} glyphs", glyphs.size()));
        cache.prepare(keys);
    }
    const TemplateStats s = cache.stats();
    const double mib = 1.0 / (1024.0 * 1024.0);
    fmt::print("templates for {} {} glyphs from {} at d = {}, {} levels: {} templates, {:.2f} MiB as label volumes "
               "({:.1f} bytes per glyph; without templates {:.1f} MiB)\n",
               glyphs.size(), mapping.type().name(), table.source(), o.d, o.levels, s.templates, static_cast<double>(s.volumeBytes) * mib,
               glyphs.empty() ? 0.0 : static_cast<double>(s.volumeBytes) / static_cast<double>(glyphs.size()),
               static_cast<double>(glyphs.size()) * o.d * o.d * o.d * mib);
    // What is held: the reduced forms; and what the renderers slice, the shading volumes (label and
    // normal per voxel, in bricks), with repeated bricks stored once.
    std::size_t shared = 0, dense = 0;
    {
        PhaseProgress progress(fmt::format("building the shading volumes of {} templates", s.templates));
        std::vector<TemplateKey> unique = keys;
        std::sort(unique.begin(), unique.end());
        unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
        std::vector<std::size_t> sharedBytes(unique.size()), denseBytes(unique.size());
        tbb::parallel_for(std::size_t{0}, unique.size(), [&](std::size_t i) {
            const ShadingVolume v(cache.get(unique[i])->volume());
            sharedBytes[i] = v.bytes(), denseBytes[i] = v.denseBytes();
        });
        for (std::size_t i = 0; i < unique.size(); ++i) shared += sharedBytes[i], dense += denseBytes[i];
    }
    fmt::print("  held as reduced forms: {:.3f} MiB ({:.1f}% of the label volumes)\n", static_cast<double>(s.reducedBytes) * mib,
               s.volumeBytes ? 100.0 * static_cast<double>(s.reducedBytes) / static_cast<double>(s.volumeBytes) : 0.0);
    fmt::print("  shading volumes: {:.2f} MiB with repeated bricks stored once, {:.2f} MiB with every brick ({:.1f}%)\n",
               static_cast<double>(shared) * mib, static_cast<double>(dense) * mib,
               dense ? 100.0 * static_cast<double>(shared) / static_cast<double>(dense) : 0.0);
    fmt::print("  templates in all: {:.2f} MiB, against {:.2f} MiB as label volumes with every shading brick\n",
               static_cast<double>(s.reducedBytes + shared) * mib, static_cast<double>(s.volumeBytes + dense) * mib);
}

}  // namespace

void addVolumeCommand(CLI::App& app) {
    auto o = std::make_shared<VolumeOptions>();
    CLI::App* cmd = app.add_subcommand("volume", "Voxelize one glyph: sizes of its representations, middle slice as PNG; "
                                                 "with --templates, template memory for a data set");
    addMappingOptions(*cmd, o->mapping);
    addSourceOptions(*cmd, o->source);
    cmd->add_option("--shape", o->shape, "Shape morph value in [0,1]")->capture_default_str()->check(numberIn(rules::kUnit));
    cmd->add_option("--sand", o->sand, "Sand height in [0,1] (hourglass)")->capture_default_str()->check(numberIn(rules::kUnit));
    cmd->add_option("-d,--resolution", o->d, "Volume resolution d (d^3 voxels), 8..256")->capture_default_str()->check(numberIn({8, 256, true}));
    cmd->add_option("--levels", o->levels, "Template levels K per shape parameter")->capture_default_str()->check(numberIn({2, 1024, true}));
    cmd->add_flag("--stats", o->stats, "Print the bytes of each representation and its ratio against 32-bit RGBA d^3");
    cmd->add_flag("--templates", o->templates, "Build the templates of every record of the source (-n for 2sphere) and print their memory");
    cmd->add_option("--out", o->out, "Write the middle slice (c = 0, coloured by material, b up) to this PNG")
        ->check(nonEmpty("an output file name"));
    cmd->add_option("--scale", o->scale, "Pixels per voxel in the PNG")->capture_default_str()->check(numberIn({1, 16, true}));
    cmd->callback([o, cmd] {
        requireOneProcess("volume");
        const GlyphType* type = findGlyphType(o->mapping.glyph);
        if (!type) throw InputError(fmt::format("--glyph {}: unknown glyph type; glyph types: {}", shownText(o->mapping.glyph), glyphTypeNames()));
        // Flags the chosen work would not use are refused, not ignored.
        auto given = [&](const char* flag) { return flagGiven(*cmd, flag); };
        if (!o->templates)
            for (const char* flag : {"--data", "--table", "--query", "--records", "--seed", "--kind", "--map", "--mapping", "--levels", "--max-rows", "--timeout"})
                if (given(flag)) throw InputError(fmt::format("{}: reads a data source for --templates, and --templates is not given; leave it out", flag));
        if (given("--sand") && !type->accepts(Feature::SandHeight))
            throw InputError(fmt::format("--sand: the {} glyph has no sand; leave it out", type->name()));
        if (o->templates && !o->stats && o->out.empty())
            for (const char* flag : {"--shape", "--sand"})
                if (given(flag)) throw InputError(fmt::format("{}: shapes the one glyph of --stats and --out, and only --templates is asked for; leave it out", flag));
        if (!o->stats && !o->templates && o->out.empty()) o->stats = true;
        if (!o->out.empty() && !o->templates) checkOutputPath(o->out, "--out");  // with --templates: once the source is open
        const ShapeParams p{.shape = o->shape, .sand = type->accepts(Feature::SandHeight) ? o->sand : 0.0f};
        if (o->stats) printStats(*type, p, o->d);
        // The data source first: a bad source must fail the command before any file is written.
        if (o->templates) printTemplateStats(*o);
        if (!o->out.empty()) {
            writePng(o->out, middleSlice(type->voxelize(p, o->d), o->scale));
            note("wrote the middle slice to {}\n", shownText(o->out, 256));
        }
    });
}

}  // namespace vol::cli
