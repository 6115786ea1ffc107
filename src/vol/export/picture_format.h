#pragma once
// The formats a picture is written in (DESIGN 14), chosen by the output's extension: PNG, SVG and PDF
// (a vector overlay over the glyph layer as an image, through Cairo) and MP4 films (libavcodec). The
// one table of their extensions and of which this build writes; the writers are export/vector_picture.h
// and export/film.h.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace vol {

enum class PictureFormat { Png, Svg, Pdf, Mp4 };

/// The extensions, in PictureFormat's order.
inline constexpr std::array<std::string_view, 4> kPictureExtensions{".png", ".svg", ".pdf", ".mp4"};

/// "PNG", "SVG", "PDF", "MP4".
std::string_view formatName(PictureFormat format);
/// The extension with its dot (".svg").
inline std::string_view formatExtension(PictureFormat format) { return kPictureExtensions[static_cast<std::size_t>(format)]; }
inline bool isFilm(PictureFormat format) { return format == PictureFormat::Mp4; }
inline bool isVector(PictureFormat format) { return format == PictureFormat::Svg || format == PictureFormat::Pdf; }

/// The format an output's extension chooses (base/output_path.h's checkOutputFormat, whatever its case).
/// @throws InputError "FLAG PATH: the name says JPG, and render writes PNG, SVG and PDF pictures and MP4
/// films; expected a name ending in .png, .svg, .pdf or .mp4", or for a name without an extension;
/// also when this build cannot write the format (formatUnavailable).
PictureFormat pictureFormatOf(const std::filesystem::path& path, std::string_view flag, std::string_view command = "render");

/// The format an output's extension names, whatever its case; none for another extension or none.
std::optional<PictureFormat> formatNamed(const std::filesystem::path& path);

/// Why this build cannot write a format ("SVG is written through Cairo, and this volumetrics was built
/// without it (VOL_WITH_CAIRO: install libcairo2-dev)"), "" when it can.
std::string formatUnavailable(PictureFormat format);

}  // namespace vol
