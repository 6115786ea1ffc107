// The OpenGL renderer against the CPU reference renderer: the same scene, drawn both ways, must agree
// within a stated per-pixel tolerance; a different scene must not. Skips when no EGL display exists.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>
#include <string>

#include "scene/scene_test_util.h"
#include "support/image_compare.h"
#include "vol/data/normalize.h"
#include "vol/data/source.h"
#include "vol/glyphs/glyph_file.h"
#include "vol/mapping/glyph_instance.h"
#include "vol/mapping/mapping.h"
#include "vol/render_cpu/software_renderer.h"
#include "vol/render_cpu/sort_last.h"
#include "vol/scene/camera/stereo.h"
#include "vol/scene/camera/walls.h"
#include "vol/render_gl/egl_context.h"
#include "vol/render_gl/gl_renderer.h"
#include "vol/render_gl/detail/residency.h"
#include "support/paths.h"

namespace vol {
namespace {

// Tolerances, from measurements on Mesa llvmpipe (LLVM 15, Mesa 22.3.6) at 640x480 with 50 2sphere
// hourglasses. GL and CPU differ where a pixel centre lies on a polygon edge (GL's top-left rule vs the
// CPU's inclusive edges), where the interpolated texel coordinate and the CPU's ray-plane intersection
// fall on different sides of a texel boundary (isolated pixels), and along the grid lines (GL's line
// rasterization vs the CPU's DDA picks the neighbouring pixel on part of a shallow line).
// Measured with the grid: 0.15-0.47% of pixels off by more than 24 levels, mean delta 0.10-0.36
// (hourglass, cross, diamond; HD, navigation, perspective, depth grading).
// Measured without the grid: 0.12% of pixels off by more than 2 levels, mean delta 0.04.
constexpr test::ImageTolerance kTolerance{.pixelDelta = 24, .maxDifferingPercent = 1.0, .maxMeanDelta = 0.6};
// Hardware slicing against the CPU slices (no grid), measured: 0.13-0.26% of pixels off by more than 24, mean 0.13-0.18.
constexpr test::ImageTolerance kHardwareTolerance{.pixelDelta = 24, .maxDifferingPercent = 0.8, .maxMeanDelta = 0.5};
constexpr test::ImageTolerance kGlyphTolerance{.pixelDelta = 2, .maxDifferingPercent = 0.5, .maxMeanDelta = 0.15};

std::filesystem::path outputDir() { return std::filesystem::path(vol::test::binaryDir()) / "test-output" / "gl"; }

struct TestScene {
    Table table;
    std::unique_ptr<NormalizedTable> normalized;
    std::unique_ptr<Mapping> mapping;
    Scene scene;
};

TestScene makeScene(std::size_t records, const std::string& glyph, std::vector<std::string> assignments = {}) {
    TestScene t;
    t.table = openSource(SourceSpec{.records = records});
    const GlyphType* type = findGlyphType(glyph);
    t.mapping = std::make_unique<Mapping>(applyAssignments(defaultMapping(*type, t.table), t.table, assignments));
    t.normalized = std::make_unique<NormalizedTable>(t.table);
    t.scene.type = type;
    t.scene.glyphs = makeInstances(*t.mapping, *t.normalized);
    return t;
}

class GlRenderer : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        context_ = gl::EglContext::create(&why_).release();
        if (context_) renderer_ = new gl::Renderer();
    }
    static void TearDownTestSuite() {
        delete renderer_;
        delete context_;
        renderer_ = nullptr;
        context_ = nullptr;
    }
    void SetUp() override {
        if (!context_) GTEST_SKIP() << "no EGL display / OpenGL 4.3 core context: " << why_;
        context_->makeCurrent();
    }

    // Renders with both backends, compares, and writes the three PNGs when they disagree.
    test::ImageDifference compare(const std::string& name, const Scene& scene, const Camera& camera, RenderMode mode,
                                  bool expectMatch, bool grid = true, const test::ImageTolerance& tolerance = kTolerance,
                                  bool hardware = false) {
        const int width = 640, height = 480;
        GlyphResources cpuResources(scene.prefs.resolution, scene.prefs.templateLevels);
        GlyphResources glResources(scene.prefs.resolution, scene.prefs.templateLevels);
        const RgbaImage expected =
            renderCpu(scene, camera, cpuResources, width, height, {.frame = {.mode = mode, .volumeSlicing = hardware, .grid = grid}});
        const RgbaImage actual =
            gl::renderGl(*renderer_, scene, camera, glResources, width, height, {.frame = {.mode = mode, .volumeSlicing = hardware, .grid = grid}});
        const test::ImageDifference d = test::compareImages(actual, expected, tolerance);
        std::cout << "[ compare  ] " << name << ": " << d.differingPercent << "% of pixels differ by more than "
                  << tolerance.pixelDelta << ", mean delta " << d.meanDelta << ", max " << d.maxDelta << ", "
                  << d.nonBlackPercent << "% lit\n";
        if (d.within(tolerance) != expectMatch || std::getenv("VOL_GL_TEST_IMAGES"))
            std::cout << "[ images   ] " << test::writeComparison(outputDir(), name, actual, expected).string() << "\n";
        return d;
    }

    static gl::EglContext* context_;
    static gl::Renderer* renderer_;
    static std::string why_;
};

gl::EglContext* GlRenderer::context_ = nullptr;
gl::Renderer* GlRenderer::renderer_ = nullptr;
std::string GlRenderer::why_;

// A frame of more volume draws in distinct directions than the proxies kept: every proxy the frame
// asked for stays valid until the frame is drawn (they were forgotten half-way through such a frame, its
// earlier draws left pointing at freed meshes: the fly bench crashed), and the next frame starts afresh.
TEST_F(GlRenderer, VolumeProxiesLiveUntilTheNextFrame) {
    gl::detail::Residency residency;
    const std::size_t count = gl::detail::Residency::kMaxProxies + 200;
    const gl::detail::GpuProxy* first = nullptr;
    int firstPlanes = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const float a = 0.0003f * static_cast<float>(i);
        const gl::detail::GpuProxy& p = residency.proxy(glm::normalize(glm::vec3(std::sin(a), 0.3f, std::cos(a))), 16);
        if (!first) first = &p, firstPlanes = p.planes;
    }
    EXPECT_EQ(residency.proxyCount(), count) << "proxies were forgotten during a frame";
    EXPECT_GT(firstPlanes, 0);
    EXPECT_EQ(&residency.proxy(glm::normalize(glm::vec3(0.0f, 0.3f, 1.0f)), 16), first) << "the frame's first proxy was made again";
    residency.beginFrame();
    EXPECT_EQ(residency.proxyCount(), 0u) << "the next frame keeps more than kMaxProxies";
}

TEST_F(GlRenderer, ContextIsOpenGl43Core) {
    const gl::ContextInfo& info = context_->info();
    std::cout << "[ context  ] " << info.platform << ": " << info.renderer << ", " << info.version << "\n";
    EXPECT_GE(info.major * 10 + info.minor, 43);
    EXPECT_FALSE(info.renderer.empty());
}

TEST_F(GlRenderer, HourglassHighDetailMatchesCpu) {
    TestScene t = makeScene(50, "hourglass");
    const auto d = compare("hourglass_hd", t.scene, Camera{}, RenderMode::HighDetail, true);
    EXPECT_TRUE(d.within(kTolerance));
    EXPECT_GT(d.nonBlackPercent, 2.0);  // the scene is not empty
}

TEST_F(GlRenderer, HourglassGlyphsAloneMatchCpuClosely) {
    TestScene t = makeScene(50, "hourglass");
    for (RenderMode mode : {RenderMode::HighDetail, RenderMode::Navigation}) {
        const auto d = compare(mode == RenderMode::HighDetail ? "hourglass_hd_nogrid" : "hourglass_nav_nogrid", t.scene,
                               Camera{}, mode, true, false, kGlyphTolerance);
        EXPECT_TRUE(d.within(kGlyphTolerance));
    }
}

// A white or grey background with the glyph rim (scene/overlay/backdrop.h): the same rim from the same
// formula, the same background, within the tolerances of a black picture.
TEST_F(GlRenderer, BackgroundsAndRimMatchCpu) {
    TestScene t = makeScene(50, "hourglass");
    // On white the grid is black: its rasterization differences (the same 0.4% of pixels as on black) have
    // 2.8 times the contrast of the grey lines on black, which lifts the mean delta from 0.2-0.36 to 0.62.
    constexpr test::ImageTolerance kBlackGridOnWhite{.pixelDelta = 24, .maxDifferingPercent = 1.0, .maxMeanDelta = 0.9};
    for (Background b : {Background::White, Background::Grey}) {
        t.scene.prefs.background = b;
        const std::string name = "hourglass_" + std::string(backgroundName(b));
        const test::ImageTolerance& withGrid = b == Background::White ? kBlackGridOnWhite : kTolerance;
        EXPECT_TRUE(compare(name, t.scene, Camera{}, RenderMode::HighDetail, true, true, withGrid).within(withGrid));
        EXPECT_TRUE(compare(name + "_nogrid", t.scene, Camera{}, RenderMode::HighDetail, true, false, kGlyphTolerance).within(kGlyphTolerance));
    }
    t.scene.prefs.background = Background::Black;
    t.scene.prefs.rim = Rim::On;
    EXPECT_TRUE(compare("hourglass_black_rim", t.scene, Camera{}, RenderMode::Navigation, true, false, kGlyphTolerance).within(kGlyphTolerance));
}

TEST_F(GlRenderer, HourglassNavigationMatchesCpu) {
    TestScene t = makeScene(50, "hourglass");
    const auto d = compare("hourglass_nav", t.scene, Camera{}, RenderMode::Navigation, true);
    EXPECT_TRUE(d.within(kTolerance));
}

// Far glyphs as impostors (HD and navigating; translucent, specular, textured): the same squares and texels.
TEST_F(GlRenderer, ImpostorsMatchCpu) {
    TestScene t = makeScene(300, "hourglass", {"transparency=X", "specular=Y", "texture=Trend"});
    t.scene.prefs.glyphSize = 0.012f;  // 6 px
    for (RenderMode mode : {RenderMode::HighDetail, RenderMode::Navigation}) {
        GlyphResources res(t.scene.prefs.resolution, t.scene.prefs.templateLevels);
        const FrameList f = buildFrameList(t.scene, Camera{}, res, 640, 480, {.mode = mode});
        EXPECT_EQ(f.counts.impostors, 300u);
        const auto d = compare(mode == RenderMode::HighDetail ? "impostors_hd" : "impostors_nav", t.scene, Camera{}, mode, true, false,
                               kGlyphTolerance);
        EXPECT_TRUE(d.within(kGlyphTolerance));
    }
}

// The seed's top-right rule (--top-right): impostors show texture and specular only in their top-right
// quarter, in GL as on the CPU (the same topRightWeight); the pictures with and without it differ.
TEST_F(GlRenderer, TheTopRightRuleMatchesCpu) {
    TestScene t = makeScene(120, "cross", {"specular=Y", "texture=Trend"});
    t.scene.prefs.glyphSize = 0.03f;  // 15 px: impostors of several texels a quarter
    t.scene.prefs.lod.impostorPixels = 1000;
    t.scene.prefs.topRight = true;
    const auto d = compare("top_right", t.scene, Camera{}, RenderMode::HighDetail, true, false, kGlyphTolerance);
    EXPECT_TRUE(d.within(kGlyphTolerance));
    Scene without = t.scene;
    without.prefs.topRight = false;
    GlyphResources a(t.scene.prefs.resolution, t.scene.prefs.templateLevels), b(t.scene.prefs.resolution, t.scene.prefs.templateLevels);
    const RgbaImage on = gl::renderGl(*renderer_, t.scene, Camera{}, a, 640, 480, {.frame = {.mode = RenderMode::HighDetail, .grid = false}});
    const RgbaImage off = gl::renderGl(*renderer_, without, Camera{}, b, 640, 480, {.frame = {.mode = RenderMode::HighDetail, .grid = false}});
    EXPECT_GT(test::compareImages(on, off, kGlyphTolerance).differingPercent, 0.5);
}

// Near glyphs from the formula (LevelOfDetail::nearFormula): a close-up of each type draws the same
// in GL (glyphs/glyph_formulas.inc compiled as GLSL, in float) as on the CPU (in double), and differs
// from its voxels.
TEST_F(GlRenderer, NearGlyphsFromTheFormulaMatchCpu) {
    for (const char* name : {"cross", "diamond", "hourglass"}) {
        Scene s = test::singleGlyphScene(name, 0.1f);
        s.prefs.lod.nearFormula = true;
        Camera cam;
        cam.zoom = 8.0f;
        const auto d = compare(std::string("formula_") + name, s, cam, RenderMode::HighDetail, true, false, kHardwareTolerance);
        EXPECT_TRUE(d.within(kHardwareTolerance)) << name;
        EXPECT_GT(d.nonBlackPercent, 10.0) << name;
        Scene voxels = s;
        voxels.prefs.lod.nearFormula = false;
        GlyphResources a(s.prefs.resolution, s.prefs.templateLevels), b(s.prefs.resolution, s.prefs.templateLevels);
        const RgbaImage on = gl::renderGl(*renderer_, s, cam, a, 640, 480, {.frame = {.mode = RenderMode::HighDetail, .grid = false}});
        const RgbaImage off = gl::renderGl(*renderer_, voxels, cam, b, 640, 480, {.frame = {.mode = RenderMode::HighDetail, .grid = false}});
        EXPECT_GT(test::compareImages(on, off, kTolerance).differingPercent, 1.0) << name;
    }
}

// Near glyphs sliced from their volumes with many planes, beside stacks and impostors: a perspective
// eye inside the data.
TEST_F(GlRenderer, EveryLevelOfDetailInOneFrameMatchesCpu) {
    TestScene t = makeScene(300, "diamond", {"transparency=Y"});
    t.scene.prefs.glyphSize = 0.015f;
    Camera cam;
    cam.projection = Projection::Perspective;
    cam.distance = 1.3f;
    GlyphResources res(t.scene.prefs.resolution, t.scene.prefs.templateLevels);
    const FrameList f = buildFrameList(t.scene, cam, res, 640, 480);
    EXPECT_GT(f.counts.impostors, 0u);
    EXPECT_GT(f.counts.stacks, 0u);
    EXPECT_GT(f.counts.volumes, 0u);
    const auto d = compare("all_levels", t.scene, cam, RenderMode::HighDetail, true, false, kHardwareTolerance);
    EXPECT_TRUE(d.within(kHardwareTolerance));
}

// Glyph sizes spread over three navigation levels of detail (16, 8 and 4 planes), each drawn with its
// own baked palettes; and the same with the level of detail off.
TEST_F(GlRenderer, NavigationLevelsOfDetailMatchCpu) {
    TestScene t = makeScene(80, "hourglass", {"size=Z", "transparency=X"});
    t.scene.prefs.navigationLod = {.enabled = true, .pixelsPerPlane = 3.0f, .minPlanes = 4};
    const Camera cam;
    t.scene.prefs.lod.impostorPixels = 0;  // the small ones too from their stacks
    GlyphResources res(t.scene.prefs.resolution, t.scene.prefs.templateLevels);
    std::set<std::size_t> planes;
    const FrameList f = buildFrameList(t.scene, cam, res, 640, 480, {.mode = RenderMode::Navigation});
    for (const FrameItem& it : f.items) planes.insert(f.stacks[it.resource]->polygons.size());
    EXPECT_EQ(planes, (std::set<std::size_t>{4, 8, 16}));
    EXPECT_TRUE(compare("hourglass_nav_lod", t.scene, cam, RenderMode::Navigation, true, false, kGlyphTolerance).within(kGlyphTolerance));
    t.scene.prefs.navigationLod.enabled = false;
    EXPECT_TRUE(compare("hourglass_nav_nolod", t.scene, cam, RenderMode::Navigation, true, false, kGlyphTolerance).within(kGlyphTolerance));
}

// Every frame "large": one set of vertex buffers, each frame waiting for the one before; frames in a row
// of both modes still match the CPU renderer.
TEST_F(GlRenderer, OneBufferForLargeFramesMatchesCpu) {
    TestScene t = makeScene(50, "hourglass");
    renderer_->setLargeFrameBytes(0);
    bool ok = true;
    for (int frame = 0; frame < 2; ++frame)
        for (RenderMode mode : {RenderMode::HighDetail, RenderMode::Navigation})
            ok = compare(mode == RenderMode::HighDetail ? "hourglass_hd_one_buffer" : "hourglass_nav_one_buffer", t.scene, Camera{}, mode,
                         true, false, kGlyphTolerance)
                     .within(kGlyphTolerance) && ok;
    renderer_->setLargeFrameBytes(std::size_t{64} << 20);
    EXPECT_TRUE(ok);
}

TEST_F(GlRenderer, PerspectiveZoomedMatchesCpu) {
    TestScene t = makeScene(50, "hourglass");
    Camera cam;
    cam.projection = Projection::Perspective;
    cam.azimuth = -50;
    cam.elevation = 15;
    cam.zoom = 2.5f;
    const auto d = compare("hourglass_perspective", t.scene, cam, RenderMode::HighDetail, true);
    EXPECT_TRUE(d.within(kTolerance));
}

// Each eye of a stereo pair (an off-axis frustum: the eye moved along right, the image shifted) is drawn
// alike by both renderers, glyphs, impostors and grid; and the two eyes differ.
TEST_F(GlRenderer, StereoEyesMatchCpu) {
    TestScene t = makeScene(200, "hourglass");
    Camera cam;
    cam.projection = Projection::Perspective;
    cam.zoom = 1.4f;
    const StereoSettings s{.mode = StereoMode::SideBySide, .separation = 0.3f};
    for (int eye : {-1, 1}) {
        const std::string name = eye < 0 ? "stereo_left" : "stereo_right";
        EXPECT_TRUE(compare(name, t.scene, stereoEye(cam, eye, s), RenderMode::HighDetail, true).within(kTolerance)) << name;
    }
    EXPECT_TRUE(compare("stereo_left_nav", t.scene, stereoEye(cam, -1, s), RenderMode::Navigation, true).within(kTolerance));
    GlyphResources a(t.scene.prefs.resolution, t.scene.prefs.templateLevels), b(t.scene.prefs.resolution, t.scene.prefs.templateLevels);
    const RgbaImage left = renderCpu(t.scene, stereoEye(cam, -1, s), a, 640, 480, {}), right = renderCpu(t.scene, stereoEye(cam, 1, s), b, 640, 480, {});
    EXPECT_FALSE(test::compareImages(left, right, kTolerance).within(kTolerance));
}

// A wall's off-axis frustum (both image shifts, scene/camera/walls.h) draws the same in both renderers.
TEST_F(GlRenderer, WallFrustaMatchCpu) {
    TestScene t = makeScene(200, "hourglass");
    const DisplayConfig c = parseDisplayConfig(R"({"walls": [
        {"name": "front", "lower_left": [-1, -1, -1], "lower_right": [1.66667, -1, -1], "upper_left": [-1, 1, -1], "pixels": [640, 480]}],
        "head": [0.5, 0.35, 0.8], "room_to_world": {"scale": 0.5, "offset": [0.5, 0.5, 0.6]}})", "gl_wall.json");
    const Camera cam = wallCamera(c, c.walls[0]);
    ASSERT_NE(cam.screenShift, 0.0f);
    ASSERT_NE(cam.screenShiftY, 0.0f);
    EXPECT_TRUE(compare("wall_front", t.scene, cam, RenderMode::HighDetail, true).within(kTolerance));
    EXPECT_TRUE(compare("wall_front_nav", t.scene, cam, RenderMode::Navigation, true).within(kTolerance));
}

// Pose, texture, specular, transparency and depth grading all driven, on the cross and the diamond.
TEST_F(GlRenderer, AppearanceFeaturesMatchCpu) {
    for (const char* glyph : {"cross", "diamond"}) {
        TestScene t = makeScene(60, glyph, {"pose=Trend", "texture=Radius", "specular=X", "transparency=Y", "size=Z"});
        Camera cam;
        cam.zoom = 1.6f;
        EXPECT_TRUE(compare(std::string(glyph) + "_features", t.scene, cam, RenderMode::HighDetail, true).within(kTolerance));
        t.scene.prefs.slicing.shading = Shading::DepthGrading;
        t.scene.prefs.slicing.planes = 24;
        EXPECT_TRUE(compare(std::string(glyph) + "_depth", t.scene, cam, RenderMode::HighDetail, true).within(kTolerance));
    }
}

// Glyph types from files (glyphs/*.json, no symmetry: their templates are whole volumes) draw the same in
// both renderers, with the built-in types' tolerance: the superquadric with shape driven (cube to star)
// and the arrow posed, so that its head points in every direction.
TEST_F(GlRenderer, GlyphFileTypesMatchCpu) {
    for (const char* glyph : {"superquadric", "arrow"}) {
        if (!findGlyphType(glyph)) loadGlyphFile(vol::test::sourceDir() + "/glyphs/" + glyph + ".json");
        TestScene t = makeScene(60, glyph, {"shape=Trend", "pose=Radius", "heading=X", "colour1=Y", "specular=Z"});
        Camera cam;
        cam.zoom = 1.6f;
        EXPECT_TRUE(compare(std::string(glyph) + "_file_hd", t.scene, cam, RenderMode::HighDetail, true).within(kTolerance));
        EXPECT_TRUE(compare(std::string(glyph) + "_file_nav", t.scene, cam, RenderMode::Navigation, true).within(kTolerance));
        EXPECT_TRUE(compare(std::string(glyph) + "_file_nogrid", t.scene, cam, RenderMode::HighDetail, true, false, kGlyphTolerance)
                        .within(kGlyphTolerance));
    }
    // and the comparison tells them apart: GL's arrows against the CPU's superquadrics at the same places
    TestScene arrows = makeScene(60, "arrow"), quadrics = makeScene(60, "superquadric");
    GlyphResources cpuResources(quadrics.scene.prefs.resolution, quadrics.scene.prefs.templateLevels);
    GlyphResources glResources(arrows.scene.prefs.resolution, arrows.scene.prefs.templateLevels);
    const RgbaImage cpu = renderCpu(quadrics.scene, Camera{}, cpuResources, 640, 480, {.frame = {.mode = RenderMode::HighDetail, .grid = false}});
    const RgbaImage gl = gl::renderGl(*renderer_, arrows.scene, Camera{}, glResources, 640, 480, {.frame = {.mode = RenderMode::HighDetail, .grid = false}});
    EXPECT_FALSE(test::compareImages(gl, cpu, kGlyphTolerance).within(kGlyphTolerance));
}

// The full pose (tilt, heading, spin) places glyphs the same way in both renderers, in HD and in navigation.
TEST_F(GlRenderer, FullPoseMatchesCpu) {
    for (const char* glyph : {"cross", "hourglass"}) {
        TestScene t = makeScene(60, glyph, {"pose=Trend", "heading=Radius", "spin=X", "texture=Z"});
        Camera cam;
        cam.zoom = 1.6f;
        EXPECT_TRUE(compare(std::string(glyph) + "_pose", t.scene, cam, RenderMode::HighDetail, true).within(kTolerance));
        EXPECT_TRUE(compare(std::string(glyph) + "_pose_nav", t.scene, cam, RenderMode::Navigation, true).within(kTolerance));
    }
}

// The texture's orientation and each pattern (shading_formulas.inc, shared with the GLSL) look the same
// in both renderers, near, in between and as impostors.
TEST_F(GlRenderer, TexturePatternsMatchCpu) {
    for (TexturePattern pattern : {TexturePattern::Noise, TexturePattern::Stripes, TexturePattern::Dots}) {
        TestScene t = makeScene(60, "cross", {"texture=Z", "texture_orientation=Radius", "shape=0.2"});
        t.scene.prefs.texturePattern = pattern;
        Camera cam;
        cam.zoom = 1.6f;
        const std::string name = "cross_" + std::string(texturePatternName(pattern));
        EXPECT_TRUE(compare(name, t.scene, cam, RenderMode::HighDetail, true).within(kTolerance)) << name;
        t.scene.prefs.lod.impostorPixels = 200.0f;  // every glyph an impostor: the pattern's mean
        EXPECT_TRUE(compare(name + "_impostors", t.scene, cam, RenderMode::HighDetail, true).within(kTolerance)) << name;
    }
}

// Hardware slicing samples the volume at each fragment instead of at the CPU slices' texel centres, so
// it differs from the CPU reference where a texel centre and the fragment fall in different voxels.
TEST_F(GlRenderer, HardwareSlicingMatchesCpu) {
    TestScene t = makeScene(50, "hourglass");
    {  // and it can fail: a slightly turned view does not pass
        GlyphResources a(t.scene.prefs.resolution, t.scene.prefs.templateLevels), b(t.scene.prefs.resolution, t.scene.prefs.templateLevels);
        const RgbaImage reference = renderCpu(t.scene, Camera{}, a, 640, 480, {.frame = {.grid = false}});
        Camera turned;
        turned.azimuth += 4.0f;
        const RgbaImage moved = gl::renderGl(*renderer_, t.scene, turned, b, 640, 480, {.frame = {.volumeSlicing = true, .grid = false}});
        EXPECT_FALSE(test::compareImages(moved, reference, kHardwareTolerance).within(kHardwareTolerance));
    }
    EXPECT_TRUE(compare("hourglass_hardware", t.scene, Camera{}, RenderMode::HighDetail, true, false, kHardwareTolerance, true)
                    .within(kHardwareTolerance));
    for (Shading shading : {Shading::DepthGrading, Shading::None}) {
        t.scene.prefs.slicing.shading = shading;
        t.scene.prefs.slicing.slabSamples = 3;
        EXPECT_TRUE(compare(shading == Shading::None ? "hourglass_hardware_none" : "hourglass_hardware_depth", t.scene, Camera{},
                            RenderMode::HighDetail, true, false, kHardwareTolerance, true)
                        .within(kHardwareTolerance));
    }
}

// The comparison can fail: a slightly different view, another colour mapping, wrong shading or the
// wrong mode must each be caught by both tolerances.
TEST_F(GlRenderer, DifferentSceneDoesNotMatch) {
    TestScene t = makeScene(50, "hourglass");
    for (bool grid : {true, false}) {
        const test::ImageTolerance& tolerance = grid ? kTolerance : kGlyphTolerance;
        GlyphResources a(t.scene.prefs.resolution, t.scene.prefs.templateLevels);
        const RgbaImage reference = renderCpu(t.scene, Camera{}, a, 640, 480, {.frame = {.grid = grid}});
        auto rejects = [&](const char* what, const Scene& scene, const Camera& camera, RenderMode mode) {
            GlyphResources r(scene.prefs.resolution, scene.prefs.templateLevels);
            const RgbaImage image = gl::renderGl(*renderer_, scene, camera, r, 640, 480, {.frame = {.mode = mode, .grid = grid}});
            const test::ImageDifference d = test::compareImages(image, reference, tolerance);
            std::cout << "[ negative ] " << what << (grid ? "" : " (no grid)") << ": " << d.differingPercent
                      << "% differ by more than " << tolerance.pixelDelta << ", mean " << d.meanDelta << "\n";
            EXPECT_FALSE(d.within(tolerance)) << what << " passed as the reference";
        };
        Camera turned;
        turned.azimuth += 4.0f;
        rejects("a 4 degree turn", t.scene, turned, RenderMode::HighDetail);
        TestScene recoloured = makeScene(50, "hourglass", {"head_colour1=Trend", "head_colour2=Radius"});
        rejects("other head colours", recoloured.scene, Camera{}, RenderMode::HighDetail);
        Scene flat = t.scene;
        flat.prefs.slicing.shading = Shading::None;
        rejects("unshaded", flat, Camera{}, RenderMode::HighDetail);
        rejects("navigation for HD", t.scene, Camera{}, RenderMode::Navigation);
    }
}

// Sort-last compositing (DESIGN 6): two disjoint halves, each premultiplied, composited in order.
TEST_F(GlRenderer, SubsetsCompositeToTheWhole) {
    TestScene t = makeScene(40, "hourglass");
    const Camera cam;
    GlyphResources r(t.scene.prefs.resolution, t.scene.prefs.templateLevels);
    const std::vector<std::size_t> order = backToFront(t.scene, cam);
    const std::vector<std::size_t> back(order.begin(), order.begin() + 20), front(order.begin() + 20, order.end());
    const RgbaImage whole = gl::renderGl(*renderer_, t.scene, cam, r, 320, 240, {.frame = {.grid = false}}, false);
    const RgbaImage b = gl::renderGl(*renderer_, t.scene, cam, r, 320, 240, {.frame = {.grid = false, .subset = back}}, false);
    const RgbaImage f = gl::renderGl(*renderer_, t.scene, cam, r, 320, 240, {.frame = {.grid = false, .subset = front}}, false);
    RgbaImage composite(320, 240);
    for (std::size_t i = 0; i < composite.pixels.size(); i += 4)
        for (int c = 0; c < 4; ++c)
            composite.pixels[i + c] = static_cast<std::uint8_t>(
                std::min(255.0f, f.pixels[i + c] + b.pixels[i + c] * (1.0f - f.pixels[i + 3] / 255.0f) + 0.5f));
    const auto d = test::compareImages(composite, whole, {.pixelDelta = 3, .maxDifferingPercent = 0.1, .maxMeanDelta = 0.1});
    EXPECT_TRUE(d.within({.pixelDelta = 3, .maxDifferingPercent = 0.1, .maxMeanDelta = 0.1}))
        << d.differingPercent << "% differ, mean " << d.meanDelta;
}

// Sort-last with OpenGL ranks: each part's frame list cut to its box by clip planes, read back in float
// and composited front to back, equals the whole; without the clip planes the straddling glyphs double.
TEST_F(GlRenderer, ClippedPartsComposeToTheWhole) {
    TestScene t = makeScene(300, "hourglass");
    t.scene.prefs.glyphSize = 0.08f;
    t.scene.prefs.lod.impostorPixels = 0;  // sliced: cut by the planes (impostors are drawn whole, by one part)
    Camera cam;
    cam.azimuth = 35.0f;
    cam.elevation = 20.0f;
    GlyphResources r(t.scene.prefs.resolution, t.scene.prefs.templateLevels);
    const RgbaImage whole = gl::renderGl(*renderer_, t.scene, cam, r, 320, 240, {.frame = {.grid = false}}, true);
    for (bool clipped : {true, false}) {
        const KdSplit split = splitScene(t.scene, r, 3);
        std::size_t members = 0;
        for (const auto& m : split.members) members += m.size();
        ASSERT_GT(members, t.scene.glyphs.size() + 20) << "the test needs glyphs across the planes";
        CpuTarget acc(320, 240), part(320, 240);
        gl::RenderTarget target(320, 240);
        FrameList frame;
        for (int p : split.frontToBack(cam)) {
            buildPartFrame(frame, t.scene, cam, r, 320, 240, split, p, {.grid = false});
            if (!clipped) frame.clip.reset();
            renderer_->draw(frame, target.viewport());
            target.readFloat(part.pixels);
            compositeUnder(acc, part);
        }
        const RgbaImage composite = acc.image();
        // Float compositing of exact cuts: far tighter than the GL-vs-CPU tolerances (a pixel or two where a cut edge falls).
        constexpr test::ImageTolerance kStrict{.pixelDelta = 2, .maxDifferingPercent = 0.02, .maxMeanDelta = 0.01};
        const auto d = test::compareImages(composite, whole, kStrict);
        std::printf("%s: %.4f%% differ by more than 2, mean %.4f, max %d\n", clipped ? "clipped" : "not clipped", d.differingPercent, d.meanDelta, d.maxDelta);
        if (clipped) {
            EXPECT_GT(d.nonBlackPercent, 5.0);
            EXPECT_TRUE(d.within(kStrict)) << d.differingPercent << "% differ, mean " << d.meanDelta << ", max " << d.maxDelta << "; see "
                                                   << test::writeComparison(outputDir(), "gl_sort_last", composite, whole);
        } else {
            EXPECT_FALSE(d.within(kStrict)) << "without the clip planes the parts should double what straddles: " << d.differingPercent
                                                    << "% differ, mean " << d.meanDelta;
        }
    }
}

// Stacks are uploaded once and reused; dropping the CPU slices drops the textures.
TEST_F(GlRenderer, UploadsEachStackOnce) {
    TestScene t = makeScene(50, "hourglass");
    t.scene.prefs.lod.impostorPixels = 0;  // slice stacks at this small size, not impostors
    GlyphResources r(t.scene.prefs.resolution, t.scene.prefs.templateLevels);
    gl::RenderTarget target(160, 120);
    renderer_->draw(t.scene, Camera{}, r, target);
    const gl::FrameStats first = renderer_->lastFrame();
    EXPECT_EQ(first.glyphs, 50u);
    EXPECT_GT(first.uploads, 0u);
    EXPECT_EQ(first.uploads, r.sliceStackCount());
    renderer_->draw(t.scene, Camera{}, r, target);
    EXPECT_EQ(renderer_->lastFrame().uploads, 0u);
    r.clearSlices();
    renderer_->draw(t.scene, Camera{}, r, target);
    EXPECT_EQ(renderer_->lastFrame().uploads, first.uploads);
}

}  // namespace
}  // namespace vol
