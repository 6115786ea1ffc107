#pragma once
// A command's pictures in the format of its output's extension (export/picture_format.h): one file per
// frame for PNG, SVG and PDF (NAME_000.EXT ... when there are several, base/output_path.h's framePath),
// or one film of all the frames for MP4. The one place the commands (render, the viewer's recording)
// hand their frames to, so that none of them speaks of Cairo or libavcodec.
#include <filesystem>
#include <memory>
#include <string>

#include "vol/base/image.h"
#include "vol/export/picture_format.h"
#include "vol/export/vector_overlay.h"

namespace vol {

class FilmWriter;

class PictureOutput {
public:
    /// `frames` pictures (of a film: its frames) to `out`; a film runs at `fps` frames a second.
    /// @throws InputError when this build cannot write the format.
    PictureOutput(std::filesystem::path out, PictureFormat format, int frames, int fps = 30);
    ~PictureOutput();
    PictureOutput(const PictureOutput&) = delete;
    PictureOutput& operator=(const PictureOutput&) = delete;

    PictureFormat format() const { return format_; }
    /// Whether frames come as a glyph layer and its overlay (SVG, PDF) instead of a finished picture.
    bool vector() const { return isVector(format_); }
    /// The file frame f goes to (a film's frames all go to the film).
    std::filesystem::path pathOf(int frame) const;

    /// Frame f, drawn (PNG, MP4). A film is started at its first frame (its size) and written on finish().
    void add(int frame, const RgbaImage& picture);
    /// Frame f as its glyph layer (premultiplied, FrameBackend::renderLayer) and overlay (SVG, PDF).
    void addVector(int frame, const RgbaImage& layer, const VectorOverlay& overlay);
    /// Ends a film (written and renamed into place); nothing for pictures. Without it a film is dropped.
    void finish();
    /// For messages: "H.264 (libx264, 4:4:4, crf 10), 12 frames at 30 per second" for a film, "" otherwise;
    /// with ", padded to 642x480" where a side was odd.
    std::string filmDetails() const;

private:
    std::filesystem::path out_;
    PictureFormat format_;
    int frames_, fps_;
    std::unique_ptr<FilmWriter> film_;
};

}  // namespace vol
