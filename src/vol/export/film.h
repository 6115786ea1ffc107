#pragma once
// MP4 films (DESIGN 14) through libavcodec, libavformat and libswscale: `render --orbit K -o film.mp4`
// and the viewer's recording. H.264 through libx264 where FFmpeg has it (4:4:4 chroma, constant quality
// 10: what is drawn survives, thin lines and text included), else FFmpeg's own MPEG-4 part 2 (4:2:0,
// quantizer 2). Written under a temporary name beside the target and renamed when finished, so a film
// that fails or is abandoned leaves nothing.
#include <filesystem>
#include <memory>
#include <string>

#include "vol/base/image.h"

namespace vol {

class FilmWriter {
public:
    /// A film of width x height pictures at `fps` frames a second. An odd side is padded by one black
    /// row or column (the encoders take even sides), said by padded().
    /// @throws InputError (the path; sides under 2 or over 8192), std::runtime_error (no encoder).
    FilmWriter(const std::filesystem::path& path, int width, int height, int fps = 30);
    ~FilmWriter();
    FilmWriter(const FilmWriter&) = delete;
    FilmWriter& operator=(const FilmWriter&) = delete;

    /// Encodes the next frame (opaque RGBA of the film's size). @throws WriteError, std::invalid_argument (another size).
    void add(const RgbaImage& frame);
    /// Flushes the encoder, writes the index and renames the film into place. @throws WriteError, InputError.
    void finish();

    /// "H.264 (libx264, 4:4:4, crf 10)" or "MPEG-4 part 2 (4:2:0, q 2)".
    const std::string& codec() const;
    int frames() const;
    /// The pictures' size (the film's, less its padding).
    int width() const;
    int height() const;
    /// Whether a black row or column was added to make the sides even.
    bool padded() const;
    const std::filesystem::path& path() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace vol
