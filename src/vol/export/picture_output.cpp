#include "vol/export/picture_output.h"

#include <fmt/format.h>

#include <stdexcept>

#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/base/text.h"
#include "vol/io/png.h"
#ifdef VOL_HAVE_LIBAV
#include "vol/export/film.h"
#endif
#ifdef VOL_HAVE_CAIRO
#include "vol/export/vector_picture.h"
#endif

namespace vol {

#ifndef VOL_HAVE_LIBAV
class FilmWriter {};  // never made: formatUnavailable refuses MP4 first
#endif

PictureOutput::PictureOutput(std::filesystem::path out, PictureFormat format, int frames, int fps)
    : out_(std::move(out)), format_(format), frames_(frames), fps_(fps) {
    if (const std::string why = formatUnavailable(format); !why.empty()) throw InputError(fmt::format("{}: {}", shownText(out_.string(), 256), why));
}

PictureOutput::~PictureOutput() = default;

std::filesystem::path PictureOutput::pathOf(int frame) const {
    return isFilm(format_) ? out_ : framePath(out_, frame, frames_, formatExtension(format_));
}

void PictureOutput::add(int frame, const RgbaImage& picture) {
    if (format_ == PictureFormat::Png) return writePng(pathOf(frame), picture);
    if (!isFilm(format_)) throw std::logic_error("PictureOutput::add: a vector picture takes its layer and overlay (addVector)");
#ifdef VOL_HAVE_LIBAV
    if (!film_) film_ = std::make_unique<FilmWriter>(out_, picture.width, picture.height, fps_);
    film_->add(picture);
#endif
}

void PictureOutput::addVector(int frame, const RgbaImage& layer, const VectorOverlay& overlay) {
    if (!vector()) throw std::logic_error("PictureOutput::addVector: not a vector format");
#ifdef VOL_HAVE_CAIRO
    writeVectorPicture(pathOf(frame), format_, layer, overlay);
#else
    (void)frame, (void)layer, (void)overlay;
#endif
}

void PictureOutput::finish() {
#ifdef VOL_HAVE_LIBAV
    if (film_) film_->finish();
#endif
}

std::string PictureOutput::filmDetails() const {
#ifdef VOL_HAVE_LIBAV
    if (film_) {
        const bool padded = film_->padded();
        return fmt::format("{}, {} frame{} at {} per second{}", film_->codec(), film_->frames(), film_->frames() == 1 ? "" : "s", fps_,
                           padded ? fmt::format(", padded to an even {}x{}", film_->width() + (film_->width() & 1), film_->height() + (film_->height() & 1)) : "");
    }
#endif
    return {};
}

}  // namespace vol
