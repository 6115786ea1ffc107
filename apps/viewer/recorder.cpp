#include "recorder.h"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "vol/base/output_path.h"
#include "vol/base/text.h"

namespace vol::viewer {

void Recorder::start(const std::filesystem::path& path, const std::string& where) {
    abandon();
    constexpr std::array<std::string_view, 1> mp4{".mp4"};
    checkOutputFormat(path, where, mp4, "a recording is an MP4 film", false);
    checkOutputPath(path, where);
    film_ = std::make_unique<PictureOutput>(path, PictureFormat::Mp4, 0, kFps);
    path_ = path;
    frames_ = 0;
    slots_ = 0;
}

void Recorder::add(const RgbaImage& view, double seconds) {
    if (!film_ || view.pixels.empty()) return;
    if (frames_ == 0) start_ = seconds, width_ = view.width, height_ = view.height;
    // the frames due by now: one at the start, then one every 1/30 s of the GUI's clock; after a stall,
    // at most a second of the same picture
    const long due = std::lround(std::floor((seconds - start_) * kFps + 1e-6)) + 1;
    const long missing = std::min<long>(due - slots_, kFps);
    if (missing <= 0) return;
    slots_ = due;
    const RgbaImage* picture = &view;
    if (view.width != width_ || view.height != height_) {  // the window was resized: the film keeps its size
        resizeNearest(view, width_, height_, scaled_);
        picture = &scaled_;
    }
    try {
        for (long i = 0; i < missing; ++i) film_->add(frames_++, *picture);
    } catch (...) {
        abandon();
        throw;
    }
}

std::string Recorder::stop() {
    if (!film_) return "not recording";
    std::unique_ptr<PictureOutput> film = std::move(film_);
    if (frames_ == 0) return fmt::format("{}: no frame recorded; nothing written", shownText(path_.string(), 200));
    film->finish();
    return fmt::format("wrote {} ({})", shownText(path_.string(), 200), film->filmDetails());
}

void Recorder::abandon() {
    film_.reset();
    frames_ = 0;
}

}  // namespace vol::viewer
