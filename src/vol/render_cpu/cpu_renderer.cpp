#include "vol/render_cpu/cpu_renderer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "vol/render_cpu/detail/cpu_draw.h"
#include "vol/slicing/shading/shading.h"

namespace vol {

namespace {

// Pixels begin..end of the target into the image's bytes (the same indices); opaque over `background`
// where one is given (null: black).
void toBytes(const CpuTarget& target, RgbaImage& out, std::size_t begin, std::size_t end, bool opaque,
             const glm::vec3* background = nullptr) {
    // Restricted pointers: stores through a byte pointer would otherwise reload the source's.
    const float* __restrict in = reinterpret_cast<const float*>(target.pixels.data()) + 4 * begin;
    std::uint8_t* __restrict bytes = out.pixels.data() + 4 * begin;
    const std::size_t count = 4 * (end - begin);
    auto toByte = [](float v) {
        v = v > 0.0f ? v : 0.0f;  // NaN: 0
        v = v < 1.0f ? v : 1.0f;
        return static_cast<std::uint8_t>(static_cast<int>(v * 255.0f + 0.5f));
    };
    if (opaque && background) {
        for (std::size_t j = 0; j != count; j += 4) {
            const glm::vec3 c = shading::overBackground(glm::vec3(in[j], in[j + 1], in[j + 2]), in[j + 3], *background);
            bytes[j] = toByte(c.r), bytes[j + 1] = toByte(c.g), bytes[j + 2] = toByte(c.b), bytes[j + 3] = 255;
        }
        return;
    }
    for (std::size_t j = 0; j != count; ++j) bytes[j] = toByte(in[j]);
    if (opaque)  // alpha 255: over black the premultiplied colour is the colour
        for (std::size_t j = 3; j < count; j += 4) bytes[j] = 255;
}

}  // namespace

void CpuTarget::image(RgbaImage& out, bool opaque) const {
    if (out.width != width || out.height != height) out = RgbaImage(width, height);
    if (pixels.empty()) return;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pixels.size(), 16384),
                      [&](const tbb::blocked_range<std::size_t>& r) { toBytes(*this, out, r.begin(), r.end(), opaque); });
}

RgbaImage CpuTarget::imageOver(const glm::vec3& background) const {
    RgbaImage out(width, height);
    if (pixels.empty()) return out;
    const glm::vec3* over = background == glm::vec3(0.0f) ? nullptr : &background;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pixels.size(), 16384),
                      [&](const tbb::blocked_range<std::size_t>& r) { toBytes(*this, out, r.begin(), r.end(), true, over); });
    return out;
}

RgbaImage CpuTarget::image(bool opaque) const {
    RgbaImage out(width, height);
    image(out, opaque);
    return out;
}

namespace {

constexpr int kBand = 8;  // rows per band: the unit of parallel work
constexpr std::size_t kMaxPolygonSetups = std::size_t{1} << 19;  // about 70 MB of set-up polygons a frame

using namespace cpu;

// Glyphs drawn from slices get their palettes and rays once (impostors need neither); the items of
// one interleaved glyph (one per slice) share them.
struct Binned {
    std::uint32_t item;
    std::int16_t x0, x1;
};
struct Span {  // an item's bands (first > last: none) and columns
    std::uint16_t firstBand, lastBand;
    std::int16_t x0, x1;
};
// The per-item working arrays of a frame: they stay allocated from frame to frame (drawFrame keeps one
// per thread).
struct Work {
    std::vector<std::uint32_t> slicedOf, firstItem, start, fill, polygonFirst;
    std::vector<PolygonSetup> setups;
    std::vector<Span> spans;
    std::vector<Binned> binned;
    std::vector<SliceBox> sliceBoxes;  // per item: an interleaved volume item's plane on screen
    bool setUp = false;                // setups hold every stack polygon's
    bool interleavedVolumes = false;   // some volume item is one plane of an interleaved glyph
};

FrameContext frameContext(const FrameList& frame, CpuTarget& target) {
    FrameContext c;
    c.frame = &frame;
    c.target = &target;
    c.worldRay = cameraRays(frame.camera, frame.width, frame.height);
    c.projector = frame.camera.projector(frame.width, frame.height);
    c.specular = shading::specularTable(frame.specularExponent);
    c.light = shading::lightTables(frame.ambient);
    return c;
}

// The sliced glyphs of the frame (work.slicedOf per item) and, within a bound, their stack polygons set
// up (work.setups from polygonFirst per item).
std::vector<SlicedGlyph> prepareGlyphs(const FrameContext& c, Work& work) {
    const FrameList& frame = *c.frame;
    const std::size_t n = frame.items.size();
    std::vector<std::uint32_t>&slicedOf = work.slicedOf, &firstItem = work.firstItem, &polygonFirst = work.polygonFirst;
    std::vector<PolygonSetup>& setups = work.setups;
    slicedOf.assign(n, UINT32_MAX);
    polygonFirst.resize(n);
    firstItem.clear();
    work.interleavedVolumes = false;
    std::unordered_map<std::uint64_t, std::uint32_t> interleaved;
    std::size_t polygons = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const FrameItem& it = frame.items[i];
        if (it.kind == DrawKind::Impostor) continue;
        polygonFirst[i] = static_cast<std::uint32_t>(std::min<std::size_t>(polygons, UINT32_MAX));
        polygons += polygonCount(c, it);
        if (it.slice != FrameItem::kWhole) {
            work.interleavedVolumes |= it.kind == DrawKind::Volume;
            const std::uint64_t key = static_cast<std::uint64_t>(it.glyph) << 32 | it.resource << 1 | (it.kind == DrawKind::Volume ? 1u : 0u);
            auto [at, added] = interleaved.try_emplace(key, static_cast<std::uint32_t>(firstItem.size()));
            if (added) firstItem.push_back(static_cast<std::uint32_t>(i));
            slicedOf[i] = at->second;
            continue;
        }
        slicedOf[i] = static_cast<std::uint32_t>(firstItem.size());
        firstItem.push_back(static_cast<std::uint32_t>(i));
    }
    std::vector<SlicedGlyph> glyphs(firstItem.size());
    tbb::parallel_for(std::size_t{0}, firstItem.size(), [&](std::size_t k) { glyphs[k] = prepareSliced(c, frame.items[firstItem[k]]); });
    // Each stack polygon's pixels and texel mapping once, not once per band it crosses; beyond a bound
    // (a crowd of stacks drawn with no impostors) the bands set up their polygons themselves.
    const bool setUp = work.setUp = polygons <= kMaxPolygonSetups;
    setups.resize(setUp ? polygons : 0);
    if (setUp)
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i)
                if (frame.items[i].kind == DrawKind::Stack) setupPolygons(c, frame.items[i], glyphs[slicedOf[i]], &setups[polygonFirst[i]]);
        });
    return glyphs;
}

// The items of each band of rows, in compositing order (work.binned from work.start per band).
void binItems(const FrameContext& context, const std::vector<SlicedGlyph>& glyphs, Work& work, int bands) {
    const FrameList& frame = *context.frame;
    const std::size_t n = frame.items.size();
    std::vector<std::uint32_t>&slicedOf = work.slicedOf, &start = work.start, &fill = work.fill;
    std::vector<Span>& spans = work.spans;
    std::vector<Binned>& binned = work.binned;
    std::vector<SliceBox>& sliceBoxes = work.sliceBoxes;
    // Items into bands of rows, in compositing order, chunk by chunk of items in parallel: each chunk
    // finds its items' rows and columns and counts them per band, then writes them from where, in each
    // band, the chunks before it end (every band's list stays in compositing order). With each binned
    // item, the columns its bounding circle spans: the band's test of what is hidden reads one compact
    // list, and only the items it draws are read (they lie in depth order, scattered across the
    // frame's memory as seen from one band).
    spans.resize(n);
    sliceBoxes.resize(n);
    const std::size_t chunks = std::max<std::size_t>(1, std::min<std::size_t>(64, n / 16384));
    const std::size_t chunkItems = (n + chunks - 1) / chunks;
    const auto bandCount = static_cast<std::size_t>(bands);
    fill.assign(chunks * bandCount, 0);  // per chunk and band: its count, then where it writes next
    auto column = [](float v) { return static_cast<std::int16_t>(v > -32768.0f ? (v < 32767.0f ? v : 32767.0f) : -32768.0f); };  // NaN: far left
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
        std::uint32_t* count = &fill[c * bandCount];
        for (std::size_t i = c * chunkItems; i < std::min(n, (c + 1) * chunkItems); ++i) {
            const FrameItem& it = frame.items[i];
            float top = it.y - it.radius, bottom = it.y + it.radius;
            Span& sp = spans[i];
            sp.x0 = column(std::floor(it.x - it.radius)), sp.x1 = column(std::ceil(it.x + it.radius));
            if (slicedOf[i] != UINT32_MAX) {
                const SlicedGlyph& g = glyphs[slicedOf[i]];
                top = static_cast<float>(g.y0), bottom = static_cast<float>(g.y1);
                if (it.kind == DrawKind::Volume && it.slice != FrameItem::kWhole) {
                    // One plane of an interleaved volume: only the bands and columns its polygon covers.
                    const SliceBox& b = sliceBoxes[i] = volumeSliceBox(context, it, g);
                    top = static_cast<float>(b.y0), bottom = static_cast<float>(b.y1);
                    if (b.x1 < b.x0) top = 1.0f, bottom = -1.0f;
                    sp.x0 = column(static_cast<float>(b.x0)), sp.x1 = column(static_cast<float>(b.x1));
                }
            }
            if (!(bottom >= 0.0f) || !(top < static_cast<float>(frame.height))) {
                sp.firstBand = 1, sp.lastBand = 0;  // none
                continue;
            }
            sp.firstBand = static_cast<std::uint16_t>(std::clamp(static_cast<int>(std::floor(top)) / kBand, 0, bands - 1));
            sp.lastBand = static_cast<std::uint16_t>(std::clamp(static_cast<int>(std::floor(bottom)) / kBand, 0, bands - 1));
            for (int b = sp.firstBand; b <= sp.lastBand; ++b) ++count[b];
        }
    });
    start.assign(bandCount + 1, 0);
    std::uint32_t sum = 0;
    for (std::size_t b = 0; b < bandCount; ++b) {
        start[b] = sum;
        for (std::size_t c = 0; c < chunks; ++c) {
            const std::uint32_t here = fill[c * bandCount + b];
            fill[c * bandCount + b] = sum;
            sum += here;
        }
    }
    start[bandCount] = sum;
    binned.resize(sum);
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
        std::uint32_t* at = &fill[c * bandCount];
        for (std::size_t i = c * chunkItems; i < std::min(n, (c + 1) * chunkItems); ++i) {
            const Span& sp = spans[i];
            const Binned entry{static_cast<std::uint32_t>(i), sp.x0, sp.x1};
            for (int b = sp.firstBand; b <= sp.lastBand; ++b) binned[at[b]++] = entry;
        }
    });

}

// Columns x >= right of a band made opaque before any item is drawn, so that nothing is drawn there
// (items wholly beyond are skipped as hidden); afterwards they are cleared (clearColumns).
void maskColumns(Band& band, int right) {
    for (int y = band.rowBegin; y < band.rowEnd; ++y)
        std::fill(band.row(y) + right, band.row(y) + band.width, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const int rows = band.rowEnd - band.rowBegin;
    for (int t = right / kTile; t * kTile < band.width; ++t)
        band.opaque[t] = static_cast<std::uint16_t>(rows * (std::min(band.width, (t + 1) * kTile) - std::max(right, t * kTile)));
}

void clearColumns(Band& band, int right) {
    for (int y = band.rowBegin; y < band.rowEnd; ++y) std::fill(band.row(y) + right, band.row(y) + band.width, glm::vec4(0.0f));
}

// What drawBands does with each band once its items are drawn.
struct BandOutput {
    RgbaImage* image = nullptr;                // converted to 8 bits here, band by band
    bool opaque = true;
    const glm::vec3* background = nullptr;     // opaque images over it (null: black)
    std::vector<glm::vec4>* glyphs = nullptr;  // a rim: the bands' glyphs kept here, the rest done by finishRim
};

// Each band front to back into a buffer of its own, then over what the target holds.
void drawBands(const FrameContext& c, const std::vector<SlicedGlyph>& glyphs, const Work& work, int bands, const BandOutput& out,
               bool volumeRuns) {
    const FrameList& frame = *c.frame;
    CpuTarget& target = *c.target;
    const std::vector<std::uint32_t>&slicedOf = work.slicedOf, &start = work.start, &polygonFirst = work.polygonFirst;
    const std::vector<Binned>& binned = work.binned;
    const std::vector<SliceBox>& sliceBoxes = work.sliceBoxes;
    const std::vector<PolygonSetup>& setups = work.setups;
    const bool setUp = work.setUp;
    tbb::parallel_for(0, bands, [&](int b) {
        thread_local std::vector<glm::vec4> buffer;
        thread_local std::vector<std::uint16_t> opaque;
        Band band;
        band.rowBegin = b * kBand, band.rowEnd = std::min(frame.height, band.rowBegin + kBand), band.width = frame.width;
        buffer.assign(static_cast<std::size_t>(band.rowEnd - band.rowBegin) * band.width, glm::vec4(0.0f));
        opaque.assign(static_cast<std::size_t>((band.width + kTile - 1) / kTile), 0);
        band.pixels = buffer.data();
        band.opaque = opaque.data();
        const int right = std::clamp(frame.glyphRight, 0, band.width);  // beyond: the legend's column, no glyph drawn
        if (right < band.width) maskColumns(band, right);
        const std::uint32_t first = start[static_cast<std::size_t>(b)];
        thread_local std::vector<RunEntry> run;
        auto interleavedVolume = [&](std::uint32_t k) {
            const FrameItem& it = frame.items[binned[k].item];
            return it.kind == DrawKind::Volume && it.slice != FrameItem::kWhole;
        };
        const bool runs = volumeRuns && work.interleavedVolumes;
        std::uint32_t oneByOne = UINT32_MAX;  // a run drawn one by one reaches down to this position
        for (std::uint32_t k = start[static_cast<std::size_t>(b) + 1]; k-- > first;) {
            // The items lie scattered in memory as seen from a band: asked for a few ahead.
            if (k >= first + 8) __builtin_prefetch(&frame.items[binned[k - 8].item]);
            const Binned& e = binned[k];
            if (runs && (oneByOne == UINT32_MAX || k < oneByOne) && interleavedVolume(k) && k > first && interleavedVolume(k - 1)) {
                // Interleaved volume items one after another (intersecting near glyphs): drawn together,
                // ray by ray, where their planes come in plane order; otherwise one by one below.
                run.clear();
                std::uint32_t end = k + 1;
                while (end > first && interleavedVolume(end - 1)) {
                    --end;
                    run.push_back({binned[end].item, slicedOf[binned[end].item], static_cast<std::int64_t>(end)});
                }
                if (drawVolumeRun(c, glyphs, run, sliceBoxes, band)) {
                    k = end;
                    continue;
                }
                oneByOne = end;
            }
            if (band.hidden(e.x0, e.x1)) continue;
            const std::uint32_t i = e.item;
            const FrameItem& it = frame.items[i];
            switch (it.kind) {
                case DrawKind::Impostor: drawImpostor(c, it, band); break;
                case DrawKind::Stack: drawStack(c, it, glyphs[slicedOf[i]], setUp ? &setups[polygonFirst[i]] : nullptr, band); break;
                case DrawKind::Volume:
                    drawVolume(c, it, glyphs[slicedOf[i]], band, it.slice != FrameItem::kWhole ? &sliceBoxes[i] : nullptr);
                    break;
            }
        }
        if (right < band.width) clearColumns(band, right);
        const std::size_t firstPixel = static_cast<std::size_t>(band.rowBegin) * frame.width;
        if (out.glyphs) {  // the rim needs the neighbouring bands' glyphs: finishRim composites them
            std::copy(buffer.begin(), buffer.end(), out.glyphs->begin() + static_cast<std::ptrdiff_t>(firstPixel));
            return;
        }
        glm::vec4* dst = &target.pixels[firstPixel];
        for (std::size_t p = 0; p < buffer.size(); ++p) dst[p] = buffer[p] + dst[p] * (1.0f - buffer[p].a);
        drawSprites(c, band.rowBegin, band.rowEnd);  // labels, legend and marks, over the glyphs
        drawLines(c, true, band.rowBegin, band.rowEnd);  // a selection box, over them all
        if (out.image) toBytes(target, *out.image, firstPixel, firstPixel + buffer.size(), out.opaque, out.background);
    });
}

// A frame with a rim, once every band's glyphs are in out.glyphs: band by band, the glyphs over their rim
// over the target, then the sprites and the lines over them, then the 8 bits.
void finishRim(const FrameContext& c, int bands, const BandOutput& out) {
    const FrameList& frame = *c.frame;
    tbb::parallel_for(0, bands, [&](int b) {
        const int r0 = b * kBand, r1 = std::min(frame.height, r0 + kBand);
        composeRim(c, *out.glyphs, r0, r1);
        drawSprites(c, r0, r1);
        drawLines(c, true, r0, r1);
        const std::size_t firstPixel = static_cast<std::size_t>(r0) * frame.width;
        if (out.image) toBytes(*c.target, *out.image, firstPixel, static_cast<std::size_t>(r1) * frame.width, out.opaque, out.background);
    });
}

void drawFrame(const FrameList& frame, CpuTarget& target, RgbaImage* image, bool opaqueImage, bool volumeRuns = true) {
    if (target.width != frame.width || target.height != frame.height) target.resize(frame.width, frame.height);
    const FrameContext c = frameContext(frame, target);
    BandOutput out{.image = image, .opaque = opaqueImage, .background = frame.backdrop.black() ? nullptr : &frame.backdrop.colour};
    drawLines(c, false, 0, frame.height);
    if (frame.items.empty()) {
        drawSprites(c, 0, frame.height);
        drawLines(c, true, 0, frame.height);
        if (image) toBytes(target, *image, 0, target.pixels.size(), opaqueImage, out.background);
        return;
    }
    // This thread's working arrays, through a reference, so that the parallel bodies, run on any
    // thread, use them.
    thread_local Work work;
    thread_local std::vector<glm::vec4> rimGlyphs;
    const std::vector<SlicedGlyph> glyphs = prepareGlyphs(c, work);
    const int bands = (frame.height + kBand - 1) / kBand;
    binItems(c, glyphs, work, bands);
    if (frame.backdrop.rim) {
        rimGlyphs.resize(target.pixels.size());
        out.glyphs = &rimGlyphs;
    }
    drawBands(c, glyphs, work, bands, out, volumeRuns);
    if (out.glyphs) finishRim(c, bands, out);
}

}  // namespace

void draw(const FrameList& frame, CpuTarget& target) { drawFrame(frame, target, nullptr, true); }

void draw(const FrameList& frame, CpuTarget& target, RgbaImage& image, bool opaque, const CpuDrawOptions& options) {
    if (image.width != frame.width || image.height != frame.height) image = RgbaImage(frame.width, frame.height);
    drawFrame(frame, target, &image, opaque, options.volumeRuns);
}

}  // namespace vol
