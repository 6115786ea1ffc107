// vol_bench_core: the core's hot paths.
//  1. readCsv on a generated 1,000,000 x 10 numeric CSV: MB/s, rows/s, and peak RSS (VmHWM) after loading.
//  2. Voxelization at d = 128 for cross, diamond, hourglass: direct voxelize(), and reduce() + decode().
//  3. TemplateCache::prepare() for 100,000 2sphere hourglass instances at d = 64.
//  4. k-means++ and Lloyd's iterations (cluster glyphs) on 1,000,000 points x 3 dims, K = 16.
//  5. Template memory: a template held as its reduced form against its label volume; its shading
//     volume with repeated bricks shared against every brick stored; slicing each (HD, 16 planes,
//     128^2 texels, Lambert) at d = 128.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "vol/data/animation.h"
#include "vol/data/csv_reader.h"
#include "vol/data/kmeans.h"
#include "vol/data/normalize.h"
#include "vol/data/two_sphere.h"
#include "vol/glyphs/glyph_type.h"
#include "vol/glyphs/template_cache.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/mapping/mapping.h"
#include "vol/slicing/slicer.h"

#include <glm/geometric.hpp>
#include "vol/volume/reduced_form.h"

namespace {

constexpr std::size_t kCsvRows = 1'000'000;
constexpr std::size_t kCsvColumns = 10;

// kB of a "VmHWM:" / "VmRSS:" line in /proc/self/status, or -1.
long procStatusKb(const char* key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    const std::size_t n = std::strlen(key);
    while (std::getline(in, line))
        if (line.compare(0, n, key) == 0) return std::stol(line.substr(n));
    return -1;
}

// The CSV file, written once (streamed through a small buffer, so writing it does not raise the peak RSS)
// and removed at exit.
class CsvFixture {
public:
    static CsvFixture& get() {
        static CsvFixture f;
        return f;
    }
    const std::filesystem::path& path() const { return path_; }
    std::size_t bytes() const { return bytes_; }
    ~CsvFixture() {
        std::error_code ignored;
        std::filesystem::remove(path_, ignored);
    }

private:
    CsvFixture() {
        path_ = std::filesystem::temp_directory_path() / ("vol_bench_core-" + std::to_string(::getpid()) + ".csv");
        std::FILE* f = std::fopen(path_.c_str(), "wb");
        if (!f) throw std::runtime_error("cannot write " + path_.string());
        std::mt19937_64 rng(1);
        std::uniform_real_distribution<double> u(-1000.0, 1000.0);
        std::uniform_int_distribution<int> level(0, 9);
        for (std::size_t c = 0; c < kCsvColumns; ++c) std::fprintf(f, c ? ",c%zu" : "c%zu", c);
        std::fputc('\n', f);
        for (std::size_t r = 0; r < kCsvRows; ++r) {
            // 8 real columns in mixed formats, one integer id, one ordinal with 10 levels
            std::fprintf(f, "%zu,%d,%.6f,%.3f,%.9g,%.2f,%.6e,%.4f,%.1f,%.5f\n", r, level(rng), u(rng), u(rng), u(rng),
                         u(rng), u(rng), u(rng), u(rng), u(rng));
        }
        std::fclose(f);
        bytes_ = std::filesystem::file_size(path_);
    }

    std::filesystem::path path_;
    std::size_t bytes_ = 0;
};

void BM_ReadCsv(benchmark::State& state) {
    CsvFixture& csv = CsvFixture::get();
    const long rssBefore = procStatusKb("VmRSS:");
    std::size_t rows = 0;
    for (auto _ : state) {
        vol::Table t = vol::readCsv(csv.path());
        rows = t.rows();
        benchmark::DoNotOptimize(t);
    }
    const long hwm = procStatusKb("VmHWM:");
    if (rows != kCsvRows) state.SkipWithError("wrong row count");
    const double iterations = static_cast<double>(state.iterations());
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * csv.bytes()));
    state.counters["MB/s"] = benchmark::Counter(iterations * static_cast<double>(csv.bytes()) / 1e6, benchmark::Counter::kIsRate);
    state.counters["rows/s"] = benchmark::Counter(iterations * static_cast<double>(kCsvRows), benchmark::Counter::kIsRate);
    state.counters["file_MB"] = static_cast<double>(csv.bytes()) / 1e6;
    state.counters["VmHWM_MiB"] = static_cast<double>(hwm) / 1024.0;
    std::fprintf(stderr,
                 "readCsv: %zu rows x %zu columns, %.1f MB file; peak RSS (VmHWM) after loading: %.1f MiB "
                 "(RSS before loading %.1f MiB; the parsed columns hold %.1f MiB of values and flags)\n",
                 kCsvRows, kCsvColumns, static_cast<double>(csv.bytes()) / 1e6, static_cast<double>(hwm) / 1024.0,
                 static_cast<double>(rssBefore) / 1024.0,
                 static_cast<double>(kCsvRows * kCsvColumns * (sizeof(double) + 1)) / (1024.0 * 1024.0));
}
BENCHMARK(BM_ReadCsv)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

const vol::GlyphType& glyphType(const char* name) { return *vol::findGlyphType(name); }

constexpr vol::ShapeParams kParams{.shape = 0.7f, .sand = 0.4f};

void BM_Voxelize(benchmark::State& state, const char* glyph) {
    const vol::GlyphType& type = glyphType(glyph);
    const int d = static_cast<int>(state.range(0));
    for (auto _ : state) {
        vol::LabelVolume v = type.voxelize(kParams, d);
        benchmark::DoNotOptimize(v.data().data());
    }
    state.counters["Mvoxels/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * d * d * d / 1e6,
                                                      benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Voxelize, cross, "cross")->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Voxelize, diamond, "diamond")->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Voxelize, hourglass, "hourglass")->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReduceDecode(benchmark::State& state, const char* glyph) {
    const vol::GlyphType& type = glyphType(glyph);
    const int d = static_cast<int>(state.range(0));
    (void)vol::RadiusTable::get(d);  // built once per resolution, shared; not part of the per-glyph cost
    std::size_t sliceBytes = 0;
    for (auto _ : state) {
        const vol::ReducedForm form = type.reduce(kParams, d);
        sliceBytes = form.bytes();
        vol::LabelVolume v = vol::decode(form);
        benchmark::DoNotOptimize(v.data().data());
    }
    state.counters["Mvoxels/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * d * d * d / 1e6,
                                                      benchmark::Counter::kIsRate);
    state.counters["slice_bytes"] = static_cast<double>(sliceBytes);
}
BENCHMARK_CAPTURE(BM_ReduceDecode, cross, "cross")->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ReduceDecode, diamond, "diamond")->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ReduceDecode, hourglass, "hourglass")->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReduceOnly(benchmark::State& state, const char* glyph) {
    const vol::GlyphType& type = glyphType(glyph);
    const int d = static_cast<int>(state.range(0));
    (void)vol::RadiusTable::get(d);
    for (auto _ : state) {
        vol::ReducedForm form = type.reduce(kParams, d);
        benchmark::DoNotOptimize(form.slice.data());
    }
}
BENCHMARK_CAPTURE(BM_ReduceOnly, cross, "cross")->Arg(128)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ReduceOnly, diamond, "diamond")->Arg(128)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ReduceOnly, hourglass, "hourglass")->Arg(128)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_TemplatePrepare(benchmark::State& state) {
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    const int d = static_cast<int>(state.range(1));
    const vol::Table table = vol::generateTwoSphere({.records = n, .seed = 1});
    const vol::Mapping mapping = vol::defaultMapping(glyphType("hourglass"), table);
    const vol::NormalizedTable norm(table);
    const std::vector<vol::GlyphInstance> glyphs = vol::makeInstances(mapping, norm);
    // Keys depend only on d and K, so they are computed once; each iteration prepares a fresh cache.
    std::vector<vol::TemplateKey> keys;
    keys.reserve(glyphs.size());
    {
        const vol::TemplateCache keyCache(d, 32);
        for (const vol::GlyphInstance& g : glyphs) keys.push_back(keyCache.keyFor(mapping.type(), mapping.type().shapeOf(g.values)));
    }
    vol::TemplateStats stats;
    for (auto _ : state) {
        vol::TemplateCache cache(d, 32);
        cache.prepare(keys);
        stats = cache.stats();
        benchmark::DoNotOptimize(stats);
    }
    state.counters["glyphs"] = static_cast<double>(n);
    state.counters["templates"] = static_cast<double>(stats.templates);
    state.counters["volume_MiB"] = static_cast<double>(stats.volumeBytes) / (1024.0 * 1024.0);
    state.counters["bytes/glyph"] = static_cast<double>(stats.volumeBytes) / static_cast<double>(n);
}
BENCHMARK(BM_TemplatePrepare)->Args({100'000, 64})->Unit(benchmark::kMillisecond)->UseRealTime();

// 10^6 points about 16 centres (normal, sd 0.05) in the unit cube, as the 2sphere X, Y, Z would be.
void BM_KMeans(benchmark::State& state) {
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    const int k = static_cast<int>(state.range(1));
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<float> u(0.1f, 0.9f);
    std::normal_distribution<float> noise(0.0f, 0.05f);
    std::vector<float> centres(static_cast<std::size_t>(k) * 3), points(n * 3);
    for (float& c : centres) c = u(rng);
    for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < 3; ++d) points[i * 3 + d] = centres[(i % k) * 3 + d] + noise(rng);
    vol::KMeansResult r;
    for (auto _ : state) {
        r = vol::kmeans(points, 3, {.k = k, .seed = 1});
        benchmark::DoNotOptimize(r.inertia);
    }
    state.counters["points"] = static_cast<double>(n);
    state.counters["k"] = k;
    state.counters["iterations"] = r.iterations;
    // seconds per Lloyd iteration (the seeding included in the time)
    state.counters["s/lloyd"] = benchmark::Counter(static_cast<double>(r.iterations),
                                                   benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
void BM_SliceTemplate(benchmark::State& state, const char* glyph, bool share) {
    const int d = static_cast<int>(state.range(0));
    const vol::GlyphType& type = glyphType(glyph);
    vol::TemplateCache cache(d, 32);
    const auto t = cache.get(cache.keyFor(type, kParams));
    const vol::ShadingVolume volume(t->volume(), share);
    const vol::SliceSettings settings{.planes = 16, .textureSize = 128, .shading = vol::Shading::Lambert};
    const glm::vec3 n = glm::normalize(glm::vec3(0.4f, 0.5f, 0.77f));
    for (auto _ : state) {
        vol::SliceStack stack = vol::sliceVolume(volume, n, settings);
        benchmark::DoNotOptimize(stack.texels.data());
    }
    const double full = static_cast<double>(d) * d * d;  // the label volume a template held before
    state.counters["template_bytes"] = static_cast<double>(t->form.bytes());
    state.counters["label_volume_bytes"] = full;
    state.counters["shading_bytes"] = static_cast<double>(volume.bytes());
    state.counters["shading_dense_bytes"] = static_cast<double>(volume.denseBytes());
    state.counters["bricks_stored_%"] = 100.0 * static_cast<double>(volume.storedBricks()) / static_cast<double>(volume.bricks());
}
BENCHMARK_CAPTURE(BM_SliceTemplate, hourglass_shared, "hourglass", true)->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SliceTemplate, hourglass_dense, "hourglass", false)->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SliceTemplate, cross_shared, "cross", true)->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SliceTemplate, cross_dense, "cross", false)->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SliceTemplate, diamond_shared, "diamond", true)->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SliceTemplate, diamond_dense, "diamond", false)->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();

// One step of --animate (data/animation.h): the records up to the step's day among N records (20 days,
// N / 20 identities, each once a day), and with --track the latest record of each identity. What the
// viewer's Time panel adds to placing the step's glyphs, on the GUI thread.
void BM_AnimationStep(benchmark::State& state) {
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    const bool track = state.range(1) != 0;
    std::vector<double> day(n), id(n);
    for (std::size_t i = 0; i < n; ++i) day[i] = 1704067200.0 + 86400.0 * static_cast<double>(i / (n / 20)), id[i] = static_cast<double>(i % (n / 20));
    std::vector<vol::Column> columns(2);
    columns[0] = {.name = "Day", .kind = vol::ColumnKind::Time, .values = day, .missing = std::vector<std::uint8_t>(n, 0)};
    columns[1] = {.name = "Id", .kind = vol::ColumnKind::Quantitative, .values = id, .missing = std::vector<std::uint8_t>(n, 0)};
    const vol::Table table("bench", std::move(columns));
    const vol::Animation a = vol::Animation::make(table, {.column = "Day", .track = track ? "Id" : ""});
    std::size_t k = 0, kept = 0;
    for (auto _ : state) {
        const std::vector<std::uint8_t> keep = a.keep(table, 10 + (k++ % 10));
        kept = static_cast<std::size_t>(std::count(keep.begin(), keep.end(), std::uint8_t{1}));
        benchmark::DoNotOptimize(kept);
    }
    state.counters["records"] = static_cast<double>(n);
    state.counters["kept"] = static_cast<double>(kept);
}
BENCHMARK(BM_AnimationStep)->Args({1'000'000, 0})->Args({1'000'000, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK(BM_KMeans)->Args({1'000'000, 16})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
