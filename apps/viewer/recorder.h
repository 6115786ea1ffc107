#pragma once
// The viewer's recording (the Run panel's Record button, a script's `record start FILE.mp4` and `record
// stop`): the 3D view's picture in real time, 30 frames a second of the GUI's clock (a picture repeated
// where the GUI is slower, frames skipped where it is faster), into an MP4 film written as `render
// --orbit K -o film.mp4` writes one (export/picture_output.h: a temporary name beside it, renamed when
// the recording stops; an abandoned one leaves nothing).
#include <filesystem>
#include <memory>
#include <string>

#include "vol/base/image.h"
#include "vol/export/picture_output.h"

namespace vol::viewer {

class Recorder {
public:
    static constexpr int kFps = 30;

    /// Starts a film. `where` names it in messages ("record start"). @throws InputError: not an .mp4
    /// name, a file that may not be written (base/output_path.h), or no MP4 in this build.
    void start(const std::filesystem::path& path, const std::string& where);
    bool recording() const { return film_ != nullptr; }
    /// The view's picture at GUI time `seconds`: as many film frames as are due by then (the first at
    /// the first call); pictures of another size than the first are scaled to it. Empty pictures are skipped.
    /// @throws what the film's writer throws (the recording is then dropped).
    void add(const RgbaImage& view, double seconds);
    /// Finishes the film; returns "wrote PATH (codec, N frames at 30 per second)". @throws WriteError, InputError.
    std::string stop();
    /// Drops the recording (its temporary removed).
    void abandon();
    int frames() const { return frames_; }

private:
    std::unique_ptr<PictureOutput> film_;
    std::filesystem::path path_;
    int frames_ = 0;    // written
    long slots_ = 0;    // film frames due so far (those of a stall beyond a second are not written)
    double start_ = 0;
    int width_ = 0, height_ = 0;
    RgbaImage scaled_;
};

}  // namespace vol::viewer
