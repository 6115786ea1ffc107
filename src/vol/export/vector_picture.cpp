#include "vol/export/vector_picture.h"

#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <memory>
#include <mutex>
#include <span>
#include <stdexcept>
#include <string>

#include "vol/base/atomic_file.h"
#include "vol/base/error.h"
#include "vol/base/text.h"
#include "vol/scene/overlay/text.h"

namespace vol {

namespace {

// The overlay's font (scene/overlay/text.h: Font::standardPath()) as a Cairo font face, opened once.
struct CairoFont {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    cairo_font_face_t* cairo = nullptr;
    std::string family;
};

const CairoFont& overlayFont() {
    static const CairoFont font = [] {
        CairoFont f;
        const std::string path = Font::standardPath();
        if (FT_Init_FreeType(&f.library) != 0 || FT_New_Face(f.library, path.c_str(), 0, &f.face) != 0)
            throw std::runtime_error(fmt::format("{}: not a font FreeType can open (install fonts-dejavu-core, or set VOL_FONT)", path));
        f.cairo = cairo_ft_font_face_create_for_ft_face(f.face, 0);  // both live as long as the process
        f.family = f.face->family_name ? f.face->family_name : "DejaVu Sans";
        return f;
    }();
    return font;
}

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;

// Premultiplied RGBA8 texels (r | g << 8 | b << 16 | a << 24, sprites.h) as a Cairo image (premultiplied
// ARGB32 in native words).
Surface imageSurface(int width, int height, auto&& texel) {
    Surface s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height), cairo_surface_destroy);
    if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(fmt::format("Cairo: cannot make a {}x{} image: {}", width, height, cairo_status_to_string(cairo_surface_status(s.get()))));
    cairo_surface_flush(s.get());
    unsigned char* data = cairo_image_surface_get_data(s.get());
    const int stride = cairo_image_surface_get_stride(s.get());
    for (int y = 0; y < height; ++y) {
        auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
        for (int x = 0; x < width; ++x) {
            const std::uint32_t t = texel(x, y);
            row[x] = (t & 0xFF000000u) | (t & 0xFFu) << 16 | (t & 0xFF00u) | (t >> 16 & 0xFFu);
        }
    }
    cairo_surface_mark_dirty(s.get());
    return s;
}

void paintImage(cairo_t* cr, cairo_surface_t* image, int x, int y) {
    cairo_set_source_surface(cr, image, x, y);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_rectangle(cr, x, y, cairo_image_surface_get_width(image), cairo_image_surface_get_height(image));
    cairo_fill(cr);
}

void setPremultiplied(cairo_t* cr, const glm::vec4& c) {
    const float a = c.a > 0 ? c.a : 1.0f;
    cairo_set_source_rgba(cr, c.r / a, c.g / a, c.b / a, c.a);
}

void strokeLines(cairo_t* cr, const std::vector<VectorLine>& lines) {
    cairo_set_line_width(cr, 1.0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    for (const VectorLine& l : lines) {  // one by one: where lines cross, each blends over the other, as in the raster
        setPremultiplied(cr, l.premultiplied);
        cairo_move_to(cr, l.a.x, l.a.y);
        cairo_line_to(cr, l.b.x, l.b.y);
        cairo_stroke(cr);
    }
}

glm::vec4 texelColour(std::uint32_t t) {
    return glm::vec4(static_cast<float>(t & 0xFF), static_cast<float>(t >> 8 & 0xFF), static_cast<float>(t >> 16 & 0xFF), static_cast<float>(t >> 24)) /
           255.0f;
}

// UTF-8 as the rasterizer read it (invalid bytes as U+FFFD); for XML, control characters also as U+FFFD.
std::string cleanText(std::string_view utf8, bool xml) {
    std::string out;
    for (char32_t c : decodeUtf8(utf8)) appendUtf8(out, xml && c < 0x20 ? U'\uFFFD' : c);
    return out;
}

// The sprites in order: text with Cairo (textAsText) or left for the SVG's <text> elements.
void drawSprites(cairo_t* cr, const SpriteLayer& layer, bool textAsText) {
    for (const Sprite& s : layer.sprites) {
        if (s.kind == SpriteKind::Text) {
            if (!textAsText) continue;
            const SpriteText& t = layer.texts[s.text];
            cairo_set_font_face(cr, overlayFont().cairo);
            cairo_set_font_size(cr, t.pixels);
            cairo_set_source_rgba(cr, t.colour.r, t.colour.g, t.colour.b, t.colour.a);
            cairo_move_to(cr, s.x + t.originX, s.y + t.baseline);
            cairo_show_text(cr, cleanText(t.utf8, false).c_str());
        } else if (s.kind == SpriteKind::Rect) {
            setPremultiplied(cr, texelColour(layer.texels[s.offset]));
            cairo_rectangle(cr, s.x, s.y, s.width, s.height);
            cairo_fill(cr);
        } else {
            const Surface image = imageSurface(s.width, s.height, [&](int x, int y) { return layer.texels[s.offset + static_cast<std::size_t>(y) * s.width + x]; });
            paintImage(cr, image.get(), s.x, s.y);
        }
    }
}

void drawPicture(cairo_t* cr, const RgbaImage& layer, const VectorOverlay& overlay, bool textAsText) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_paint(cr);
    strokeLines(cr, overlay.under);
    const Surface glyphs = imageSurface(layer.width, layer.height, [&](int x, int y) {
        const std::uint8_t* p = layer.at(x, y);
        return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 | static_cast<std::uint32_t>(p[2]) << 16 |
               static_cast<std::uint32_t>(p[3]) << 24;
    });
    paintImage(cr, glyphs.get(), 0, 0);
    drawSprites(cr, overlay.sprites, textAsText);
    strokeLines(cr, overlay.over);
}

std::string xmlEscaped(std::string_view s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

// The text sprites as SVG <text> elements at the pen positions the rasterizer used.
std::string svgText(const SpriteLayer& layer) {
    std::string out = fmt::format("<g font-family=\"{}\" xml:space=\"preserve\">\n", xmlEscaped(overlayFont().family));
    auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    for (const Sprite& s : layer.sprites) {
        if (s.kind != SpriteKind::Text) continue;
        const SpriteText& t = layer.texts[s.text];
        out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}px\" fill=\"rgb({},{},{})\"{}>{}</text>\n", s.x + t.originX, s.y + t.baseline,
                           t.pixels, byte(t.colour.r), byte(t.colour.g), byte(t.colour.b),
                           t.colour.a < 1.0f ? fmt::format(" fill-opacity=\"{:.3f}\"", t.colour.a) : std::string(), xmlEscaped(cleanText(t.utf8, true)));
    }
    return out + "</g>\n";
}

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void writeVectorPicture(const std::filesystem::path& path, PictureFormat format, const RgbaImage& layer, const VectorOverlay& overlay) {
    if (!isVector(format)) throw std::logic_error("writeVectorPicture: not a vector format");
    constexpr int kCairoMax = 32767;  // Cairo's largest image side
    if (layer.width > kCairoMax || layer.height > kCairoMax)
        throw InputError(fmt::format("-o {}: a {}x{} picture; {} pictures are at most {} pixels a side", shownText(path.string(), 256), layer.width,
                                     layer.height, formatName(format), kCairoMax));
    std::string bytes;
    {
        const bool svg = format == PictureFormat::Svg;
        Surface surface(svg ? cairo_svg_surface_create_for_stream(appendBytes, &bytes, layer.width, layer.height)
                            : cairo_pdf_surface_create_for_stream(appendBytes, &bytes, layer.width, layer.height),
                        cairo_surface_destroy);
        if (svg) cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
        else cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "volumetrics");
        cairo_t* cr = cairo_create(surface.get());
        drawPicture(cr, layer, overlay, !svg);
        const cairo_status_t drawn = cairo_status(cr);
        cairo_destroy(cr);
        cairo_surface_finish(surface.get());
        const cairo_status_t written = cairo_surface_status(surface.get());
        if (drawn != CAIRO_STATUS_SUCCESS || written != CAIRO_STATUS_SUCCESS)
            throw std::runtime_error(fmt::format("{}: Cairo failed: {}", shownText(path.string(), 256),
                                                 cairo_status_to_string(drawn != CAIRO_STATUS_SUCCESS ? drawn : written)));
        if (svg) {
            const std::size_t end = bytes.rfind("</svg>");
            if (end == std::string::npos) throw std::runtime_error(fmt::format("{}: Cairo wrote no SVG document", shownText(path.string(), 256)));
            bytes.insert(end, svgText(overlay.sprites));
        }
    }
    writeBytesAtomically(path, std::span<const char>(bytes.data(), bytes.size()));
}

}  // namespace vol
