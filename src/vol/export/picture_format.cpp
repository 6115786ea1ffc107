#include "vol/export/picture_format.h"

#include <fmt/format.h>

#include <cctype>

#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/base/text.h"

namespace vol {

std::string_view formatName(PictureFormat format) {
    constexpr std::array<std::string_view, 4> names{"PNG", "SVG", "PDF", "MP4"};
    return names[static_cast<std::size_t>(format)];
}

std::string formatUnavailable(PictureFormat format) {
#ifndef VOL_HAVE_CAIRO
    if (isVector(format))
        return fmt::format("{} is written through Cairo, and this volumetrics was built without it (VOL_WITH_CAIRO; install libcairo2-dev)",
                           formatName(format));
#endif
#ifndef VOL_HAVE_LIBAV
    if (isFilm(format))
        return "MP4 films are written through libavcodec, and this volumetrics was built without it (VOL_WITH_LIBAV; install libavcodec-dev, "
               "libavformat-dev and libswscale-dev)";
#endif
    (void)format;
    return {};
}

std::optional<PictureFormat> formatNamed(const std::filesystem::path& path) {
    std::string have = path.extension().string();
    for (char& c : have) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (std::size_t i = 0; i < kPictureExtensions.size(); ++i)
        if (have == kPictureExtensions[i]) return static_cast<PictureFormat>(i);
    return std::nullopt;
}

PictureFormat pictureFormatOf(const std::filesystem::path& path, std::string_view flag, std::string_view command) {
    const std::string what = fmt::format("{} writes PNG, SVG and PDF pictures and MP4 films", command);
    const auto format = static_cast<PictureFormat>(checkOutputFormat(path, flag, kPictureExtensions, what, false));
    if (const std::string why = formatUnavailable(format); !why.empty())
        throw InputError(fmt::format("{} {}: {}", flag, shownText(path.string(), 256), why));
    return format;
}

}  // namespace vol
