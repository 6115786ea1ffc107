// Templates (DESIGN 4): shape parameters quantized to K levels; glyphs with equal quantized shape share
// one volume, and memory depends on the number of distinct templates, not on the number of glyphs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "vol/glyphs/template_cache.h"

using vol::ShapeParams;
using vol::TemplateCache;
using vol::TemplateKey;

namespace {
const vol::GlyphType& glyph(std::string_view name) { return *vol::findGlyphType(name); }
}  // namespace

TEST(TemplateCache, QuantizesToTheNearestLevel) {
    const TemplateCache cache(16, 32);  // levels 0..31, step 1/31
    const auto& h = glyph("hourglass");
    EXPECT_EQ(cache.keyFor(h, {.shape = 0.0f, .sand = 1.0f}).shape, 0);
    EXPECT_EQ(cache.keyFor(h, {.shape = 0.0f, .sand = 1.0f}).sand, 31);
    EXPECT_EQ(cache.keyFor(h, {.shape = 0.30f, .sand = 0.0f}).shape, 9);    // 9.3
    EXPECT_EQ(cache.keyFor(h, {.shape = 0.31f, .sand = 0.0f}).shape, 10);   // 9.61
    EXPECT_EQ(cache.keyFor(h, {.shape = 2.0f, .sand = -1.0f}).shape, 31);   // clamped
    EXPECT_EQ(cache.keyFor(h, {.shape = 2.0f, .sand = -1.0f}).sand, 0);
    EXPECT_EQ(cache.keyFor(h, {.shape = std::nanf(""), .sand = 0.0f}).shape, 0);
    const TemplateKey k = cache.keyFor(h, {.shape = 0.5f, .sand = 0.5f});
    EXPECT_EQ(k.type, &h);
    EXPECT_EQ(k.d, 16);
}

TEST(TemplateCache, EqualQuantizedParametersShareOneTemplate) {
    TemplateCache cache(16, 32);
    const auto& h = glyph("hourglass");
    const auto a = cache.get(cache.keyFor(h, {.shape = 0.300f, .sand = 0.60f}));
    const auto b = cache.get(cache.keyFor(h, {.shape = 0.305f, .sand = 0.61f}));  // 9.46 -> 9, 18.9 -> 19
    const auto c = cache.get(cache.keyFor(h, {.shape = 0.40f, .sand = 0.60f}));
    EXPECT_EQ(a.get(), b.get());
    EXPECT_NE(a.get(), c.get());
    EXPECT_EQ(cache.stats().templates, 2u);
    EXPECT_EQ(cache.stats().volumeBytes, 2u * 16 * 16 * 16);
    // held reduced: two basic slices and the one radius lookup of d = 16
    EXPECT_EQ(cache.stats().reducedBytes, a->form.bytes() + c->form.bytes() + vol::RadiusTable::get(16)->bytes());
    EXPECT_LT(cache.stats().reducedBytes, cache.stats().volumeBytes / 4);
}

TEST(TemplateCache, TemplatesReadTheirVoxelsThroughTheReducedForm) {
    // Every type, odd and even d: each voxel and sampled point equals the voxelized volume's.
    for (const char* type : {"cross", "diamond", "hourglass"})
        for (int d : {15, 32}) {
            vol::TemplateCache cache(d, 8);
            const auto t = cache.get(cache.keyFor(glyph(type), {.shape = 0.6f, .sand = 0.3f}));
            const vol::LabelVolume full = glyph(type).voxelize(t->params, d);
            ASSERT_TRUE(t->volume() == full) << type << " d=" << d;
            for (int k = 0; k < d; ++k)
                for (int j = 0; j < d; ++j)
                    for (int i = 0; i < d; ++i) ASSERT_EQ(t->at(i, j, k), full.at(i, j, k));
            std::mt19937 rng(static_cast<unsigned>(d));
            std::uniform_real_distribution<float> u(-1.2f, 1.2f);
            for (int n = 0; n < 20000; ++n) {
                const float a = u(rng), b = u(rng), c = u(rng);
                ASSERT_EQ(t->sampleNearest(a, b, c), full.sampleNearest(a, b, c)) << a << " " << b << " " << c;
            }
            EXPECT_EQ(t->sampleNearest(std::nanf(""), 0, 0), 0);
        }
}

TEST(TemplateCache, TemplateIsTheVoxelizedDequantizedShape) {
    TemplateCache cache(24, 11);  // levels are tenths
    const auto& h = glyph("hourglass");
    const auto t = cache.get(cache.keyFor(h, {.shape = 0.68f, .sand = 0.21f}));
    EXPECT_EQ(t->key.shape, 7);
    EXPECT_EQ(t->key.sand, 2);
    EXPECT_FLOAT_EQ(t->params.shape, 0.7f);
    EXPECT_FLOAT_EQ(t->params.sand, 0.2f);
    EXPECT_EQ(t->dim(), 24);
    EXPECT_TRUE(t->volume() == h.voxelize(t->params, 24));
}

TEST(TemplateCache, TypesDoNotShare) {
    TemplateCache cache(8, 4);
    const ShapeParams p{.shape = 0.5f, .sand = 0.0f};
    const auto a = cache.get(cache.keyFor(glyph("cross"), p));
    const auto b = cache.get(cache.keyFor(glyph("diamond"), p));
    EXPECT_NE(a.get(), b.get());
    EXPECT_EQ(cache.stats().templates, 2u);
}

TEST(TemplateCache, CrossIgnoresSandSoTemplatesAreShared) {
    TemplateCache cache(8, 32);
    const auto& c = glyph("cross");
    vol::FeatureValues v1{}, v2{};
    v1[vol::index(vol::Feature::Shape)] = v2[vol::index(vol::Feature::Shape)] = 0.5f;
    v1[vol::index(vol::Feature::SandHeight)] = 0.1f;
    v2[vol::index(vol::Feature::SandHeight)] = 0.9f;
    EXPECT_EQ(cache.get(cache.keyFor(c, c.shapeOf(v1))).get(), cache.get(cache.keyFor(c, c.shapeOf(v2))).get());
}

TEST(TemplateCache, PrepareBuildsEachDistinctKeyOnce) {
    TemplateCache cache(16, 8);
    const auto& h = glyph("hourglass");
    std::vector<TemplateKey> keys;
    for (int n = 0; n < 1000; ++n) keys.push_back(cache.keyFor(h, {.shape = (n % 3) / 2.0f, .sand = (n % 5) / 4.0f}));
    cache.prepare(keys);
    EXPECT_EQ(cache.stats().templates, 15u);  // 3 shapes x 5 sand levels
    const auto before = cache.get(keys[7]);
    cache.prepare(keys);  // nothing new
    EXPECT_EQ(cache.stats().templates, 15u);
    EXPECT_EQ(cache.get(keys[7]).get(), before.get());
    cache.clear();
    EXPECT_EQ(cache.stats().templates, 0u);
    EXPECT_EQ(cache.stats().volumeBytes, 0u);
}

TEST(TemplateCache, MemoryIndependentOfInstanceCount) {
    const auto& h = glyph("hourglass");
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    auto statsFor = [&](std::size_t instances) {
        TemplateCache cache(16, 4);  // at most 4 x 4 = 16 templates
        std::vector<TemplateKey> keys;
        for (std::size_t n = 0; n < instances; ++n) keys.push_back(cache.keyFor(h, {.shape = u(rng), .sand = u(rng)}));
        cache.prepare(keys);
        return cache.stats();
    };
    const vol::TemplateStats small = statsFor(2000);
    const vol::TemplateStats large = statsFor(200000);
    EXPECT_EQ(small.templates, 16u);
    EXPECT_EQ(large.templates, 16u);
    EXPECT_EQ(small.volumeBytes, large.volumeBytes);
    EXPECT_EQ(large.volumeBytes, 16u * 16 * 16 * 16);
}

TEST(TemplateCache, ConcurrentGetReturnsOneTemplate) {
    TemplateCache cache(32, 16);
    const TemplateKey key = cache.keyFor(glyph("diamond"), {.shape = 0.25f, .sand = 0.0f});
    std::vector<const vol::GlyphTemplate*> seen(8);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < seen.size(); ++t) threads.emplace_back([&, t] { seen[t] = cache.get(key).get(); });
    for (auto& th : threads) th.join();
    for (const auto* p : seen) EXPECT_EQ(p, seen[0]);
    EXPECT_EQ(cache.stats().templates, 1u);
}
