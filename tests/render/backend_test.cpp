// Backends by name (backend/backend.h): the built-in ones are listed, a backend of a test's own plugs in
// through the registry alone and draws the frame lists the scene builds, and the CPU backend draws the
// CPU renderer's picture.
#include <gtest/gtest.h>

#include <algorithm>

#include "scene/scene_test_util.h"
#include "vol/backend/backend.h"
#include "vol/render_cpu/software_renderer.h"

namespace vol {
namespace {

// Draws nothing; counts what it was given.
class CountingBackend final : public FrameBackend {
public:
    CountingBackend(int w, int h, std::size_t& frames, FrameCounts& last) : w_(w), h_(h), frames_(frames), last_(last) {}
    std::string_view name() const override { return "count"; }
    std::string title() const override { return "counting backend"; }
    std::string tag() const override { return "count"; }
    void draw(const FrameList& frame) override {
        ++frames_;
        last_ = {};
        for (const FrameItem& it : frame.items) {
            if (it.kind == DrawKind::Impostor) ++last_.impostors;
            else if (it.kind == DrawKind::Stack) ++last_.stacks;
            else ++last_.volumes;
        }
    }
    RgbaImage render(const FrameList& frame) override {
        draw(frame);
        return RgbaImage(w_, h_);
    }
    void renderPremultiplied(const FrameList& frame, CpuTarget& out) override {
        draw(frame);
        out.resize(w_, h_);
    }
    RgbaImage renderLayer(const FrameList& frame) override { return render(frame); }

private:
    int w_, h_;
    std::size_t& frames_;
    FrameCounts& last_;
};

TEST(Backends, TheBuiltInOnesAreListedByName) {
    ASSERT_NE(findBackend("cpu"), nullptr);
    EXPECT_NE(backendNames().find("cpu"), std::string::npos);
    std::string why;
    EXPECT_EQ(makeBackend("no-such-backend", 64, 64, why), nullptr);
    EXPECT_NE(why.find("no-such-backend"), std::string::npos) << why;
    EXPECT_NE(why.find("cpu"), std::string::npos) << "the message lists the backends: " << why;
}

TEST(Backends, ABackendOfItsOwnPlugsInThroughTheRegistryAlone) {
    std::size_t frames = 0;
    FrameCounts last;
    registerBackend({"count", "counts the items of each frame", [&](int w, int h, std::string&) -> std::unique_ptr<FrameBackend> {
                         return std::make_unique<CountingBackend>(w, h, frames, last);
                     }});
    EXPECT_NE(backendNames().find("count"), std::string::npos);
    std::string why;
    const auto backend = makeBackend("count", 320, 240, why);
    ASSERT_NE(backend, nullptr) << why;
    Scene s = test::twoSphereScene("cross", 200);
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const FrameList f = buildFrameList(s, Camera{}, res, 320, 240);
    const RgbaImage img = backend->render(f);
    EXPECT_EQ(frames, 1u);
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 240);
    EXPECT_EQ(last.impostors, f.counts.impostors);
    EXPECT_EQ(last.stacks, f.counts.stacks);
    EXPECT_EQ(last.impostors + last.stacks + last.volumes, f.items.size());
    EXPECT_GT(f.items.size(), 0u);
}

TEST(Backends, TheFlagTakesEveryRegisteredNameAndAuto) {
    registerBackend({"count-choices", "a backend of a test", [](int, int, std::string&) -> std::unique_ptr<FrameBackend> { return nullptr; }, 64.0});
    const std::vector<std::string> choices = backendChoices();
    for (const BackendEntry& e : backends()) EXPECT_NE(std::find(choices.begin(), choices.end(), e.name), choices.end()) << e.name;
    EXPECT_NE(std::find(choices.begin(), choices.end(), std::string(kAutoBackend)), choices.end());
    EXPECT_NE(backendHelp().find("count-choices (a backend of a test)"), std::string::npos) << backendHelp();
    // the memory estimate: a backend's own, the largest for auto, none for a name it does not know
    EXPECT_EQ(pictureBytesPerPixel("count-choices"), 64.0);
    EXPECT_GE(pictureBytesPerPixel(kAutoBackend), 64.0);
    EXPECT_EQ(pictureBytesPerPixel("no-such-backend"), 0.0);
}

TEST(Backends, ThePremultipliedPictureIsTheTargetTheCpuRendererDraws) {
    Scene s = test::twoSphereScene("diamond", 120);
    GlyphResources res(s.prefs.resolution, s.prefs.templateLevels);
    const FrameList f = buildFrameList(s, Camera{}, res, 160, 120);
    std::string why;
    const auto backend = makeBackend(kReferenceBackend, 160, 120, why);
    ASSERT_NE(backend, nullptr) << why;
    CpuTarget part(7, 3), reference(160, 120);  // of another size: resized, drawn over transparent black
    std::fill(part.pixels.begin(), part.pixels.end(), glm::vec4(1.0f));
    backend->renderPremultiplied(f, part);
    draw(f, reference);
    ASSERT_EQ(part.width, 160);
    ASSERT_EQ(part.height, 120);
    EXPECT_EQ(part.pixels, reference.pixels);
    EXPECT_TRUE(std::any_of(part.pixels.begin(), part.pixels.end(), [](const glm::vec4& p) { return p.a > 0.0f && p.a < 1.0f; }))
        << "a part keeps its coverage for compositing";
}

TEST(Backends, TheCpuBackendDrawsTheCpuRenderersPicture) {
    Scene s = test::twoSphereScene("hourglass", 100);
    GlyphResources a(s.prefs.resolution, s.prefs.templateLevels), b(s.prefs.resolution, s.prefs.templateLevels);
    const RgbaImage expected = renderCpu(s, Camera{}, a, 200, 150, {.frame = {.mode = RenderMode::HighDetail}});
    std::string why;
    const auto cpu = makeBackend("cpu", 200, 150, why);
    ASSERT_NE(cpu, nullptr) << why;
    EXPECT_EQ(cpu->name(), "cpu");
    const FrameList f = buildFrameList(s, Camera{}, b, 200, 150, {.mode = RenderMode::HighDetail});
    const RgbaImage actual = cpu->render(f);
    ASSERT_EQ(actual.pixels.size(), expected.pixels.size());
    EXPECT_TRUE(actual.pixels == expected.pixels) << "the CPU backend's picture is not the CPU renderer's";
    EXPECT_TRUE(std::any_of(actual.pixels.begin(), actual.pixels.end(), [](auto p) { return p != decltype(p){}; }));
}

}  // namespace
}  // namespace vol
