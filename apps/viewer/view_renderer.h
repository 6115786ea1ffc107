#pragma once
// The viewer's 3D view, drawn off the GUI's thread (DESIGN 7, 10): a request (a snapshot of the scene,
// the camera, the view's size and mode) goes to a worker that builds its frame list (slicing, making
// impostors) and, with the CPU backend, draws it; the GUI thread keeps drawing its panels and the last
// picture, and takes the new one when it is ready (the OpenGL backend draws it then, on the GUI's
// context). A request made while one is being built replaces any that waits: the newest view wins.
// The worker owns the GlyphResources the frames are made from; picking and the preview have their own.
//
// Backends: the CPU renderer's frame is shown as a texture; OpenGL draws into the view's framebuffer.
// Auto picks the CPU renderer when OpenGL is a software rasterizer (Mesa llvmpipe, softpipe, swrast),
// where the CPU renderer is the faster of the two, and OpenGL otherwise.
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "vol/render_cpu/cpu_renderer.h"
#include "vol/render_gl/gl_renderer.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/scene/camera/stereo.h"

namespace vol::viewer {

/// Each eye's picture in the viewer's stereo pair of a width x height view: side by side, the two eyes
/// share the columns left of the legend (glyphAreaRight), each at the view's full height; top and
/// bottom, those columns at half the height each; the legend and notes are drawn once, at the view's
/// size, beside them. Anaglyph: the whole view.
void stereoViewEyes(StereoMode mode, const Scene& scene, int width, int height, int& eyeWidth, int& eyeHeight);

struct ViewRequest {
    std::shared_ptr<const Scene> scene;
    Camera camera;
    int width = 0, height = 0;
    FrameOptions options;                  // mode, volume slicing, grid (no subset, no progress)
    std::vector<LineSegment> selection;    // the selection box: lines of the frame list, over the glyphs
    bool newView = false;                  // HD of a new view: the old view's HD stacks are dropped first
    StereoSettings stereo;                 // a pair (drawn by the CPU renderer whatever the backend; no selection box)
    int navigationScale = 1;               // the CPU renderer draws a navigation view at 1/scale of the size, enlarged
    // The CPU renderer also draws the selection preview after the view (the glyph's templates are the
    // view's: made once, off the GUI thread), in the view's mode, previewSize pixels square.
    std::shared_ptr<const Scene> previewScene;
    Camera previewCamera;
    int previewSize = 0;
    std::uint64_t previewStamp = 0;  // the preview's turn when asked for (a later turn is drawn by the GUI's own job)
    std::uint64_t previewIssue = 0;  // when it was asked for, among all the preview pictures asked for
};

/// What the view shows, once presented.
struct ViewResult {
    RenderMode mode = RenderMode::Navigation;
    Camera camera;
    FrameCounts counts;
    double buildMs = 0, drawMs = 0, sliceMs = 0;  // frame list (of which making slices and impostors), drawing
    bool newView = false;                         // an HD frame of a new view direction (resliced)
    std::size_t templateBytes = 0, unsharedTemplateBytes = 0;  // GlyphResources: held, and without reduced forms and shared bricks
    RgbaImage preview;                                         // the request's preview, where it asked for one
    std::uint64_t previewStamp = 0, previewIssue = 0;          // and its previewStamp and previewIssue
    std::string error;                                         // why the frame could not be made (the memory budget)
};

/// Copies an image (row 0 at the top) into a render target's colour texture of its size (row 0 at the
/// bottom), through `scratch`.
void uploadImage(const RgbaImage& image, unsigned texture, std::vector<std::uint8_t>& scratch);

class ViewRenderer {
public:
    /// async false: submit() does the work on the calling thread (the headless viewer's scripts are
    /// deterministic that way).
    ViewRenderer(bool cpu, bool async, int resolution, int templateLevels);
    ~ViewRenderer();
    ViewRenderer(const ViewRenderer&) = delete;
    ViewRenderer& operator=(const ViewRenderer&) = delete;

    bool cpu() const { return cpu_; }
    void submit(ViewRequest request);
    /// Brings a finished frame into the view (drawing it, with OpenGL); true when the view changed.
    bool present(gl::Renderer& renderer, gl::RenderTarget& view);
    /// Building or drawing, or a request waiting.
    bool busy() const;
    /// While a view is being built, waits until it is ready or `seconds` have passed (a GUI frame drawn
    /// meanwhile would show the previous view again, taking the processor from the build).
    void waitWhileBuilding(double seconds);
    /// Slicing progress of the frame being built: (done, total) units, (0, 0) when none.
    std::pair<std::size_t, std::size_t> progress() const { return {done_.load(), total_.load()}; }
    const ViewResult& shown() const { return shown_; }
    /// Why the last frame brought by present() could not be made ("" when it was): the view keeps its
    /// last picture. Cleared by the next frame made.
    const std::string& error() const { return error_; }
    /// New templates (resolution or levels changed), or every template and slice dropped (another glyph
    /// type) or only the slices (slice settings changed). Never waits: the worker makes the change before
    /// its next build, and a view being built meanwhile (from what changes) is dropped when it is done,
    /// as is one built and not yet presented; the GUI keeps the last picture until the next request's.
    void resetResources(int resolution, int templateLevels);
    void clearResources(bool slicesOnly);

private:
    void run();
    void build(ViewRequest& request);  // on the worker (or the caller when not async); never throws
    void buildFrame(ViewRequest& request);
    void buildStereo(ViewRequest& request);  // a pair: the eyes, then the legend once
    void waitIdle(std::unique_lock<std::mutex>& lock);
    // What changes in the resources before the next build, the strongest asked for since the last one.
    struct ResourceChange {
        enum class Kind { None, Slices, All, New } kind = Kind::None;
        int resolution = 0, templateLevels = 0;  // Kind::New
    };
    void change(ResourceChange c);                 // under the lock: asked by the GUI thread
    void applyChange(const ResourceChange& c);     // on the worker, before a build

    const bool cpu_, async_;
    std::unique_ptr<GlyphResources> resources_;
    // The preview's own (its one-glyph table would replace the view's, which is rebuilt for every glyph
    // when it changes; its stacks stay when a new view drops the view's).
    std::unique_ptr<GlyphResources> previewResources_;
    FrameList frame_;
    FrameList labels_;            // navigating at a smaller size: the overlay at the view's size
    CpuTarget target_;
    RgbaImage image_;             // the CPU frame, rows flipped for the GL texture
    RgbaImage small_;             // a navigation frame drawn smaller, before it is enlarged into image_
    std::vector<std::uint8_t> upload_;
    ViewRequest building_;        // the request frame_ was built for
    ViewResult result_, shown_;
    std::string error_;

    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<ViewRequest> pending_;
    enum class State { Idle, Building, Ready } state_ = State::Idle;
    ResourceChange change_;
    std::uint64_t generation_ = 0;  // resource changes asked for; a build from an older one is dropped
    bool quit_ = false;
    std::atomic<std::size_t> done_{0}, total_{0};
    std::thread worker_;
};

}  // namespace vol::viewer
