#pragma once
// The one check every number given by the user passes before it reaches geometry: command-line
// flags (apps/cli), viewer script commands (apps/viewer/script_parse.h). A number is finite, lies in
// its rule's closed range, and is a whole number where the rule says so; anything else is refused
// with a message that names the flag or argument, the value (shortened) and what was expected.
#include <optional>
#include <string>
#include <string_view>

namespace vol {

struct NumberRule {
    double lo = 0, hi = 0;
    bool integer = false;
};

/// The ranges of the numbers that place the camera and shape the picture; the CLI flags and the
/// viewer's script commands share them.
namespace rules {
inline constexpr NumberRule kAzimuth{-360.0, 360.0};        // degrees
inline constexpr NumberRule kElevation{-89.0, 89.0};        // degrees
inline constexpr NumberRule kZoom{0.01, 1000.0};
inline constexpr NumberRule kFieldOfView{5.0, 150.0};       // degrees
inline constexpr NumberRule kFocalDistance{0.0, 1000.0};    // world units; 0: the default
inline constexpr NumberRule kEyeSeparation{0.0, 10.0};      // world units; 0: the default
inline constexpr NumberRule kTarget{-100.0, 100.0};         // world units (the data fill the unit cube)
inline constexpr NumberRule kRoom{-1000.0, 1000.0};         // room units: a head position (as head files and trackers give it)
inline constexpr NumberRule kGlyphSize{0.001, 1.0};
inline constexpr NumberRule kOpacity{0.0, 1.0};
inline constexpr NumberRule kUnit{0.0, 1.0};                // a normalized value (shape, sand)
inline constexpr NumberRule kNavigationLod{0.0, 1000.0};    // pixels between planes
inline constexpr NumberRule kPixel{0.0, 16384.0};           // an image coordinate
inline constexpr NumberRule kOffset{-16384.0, 16384.0};     // a pointer movement in pixels
inline constexpr NumberRule kLodPixels{0.0, 4096.0};        // a level-of-detail threshold on screen (0 = off)
inline constexpr NumberRule kPlanePixels{0.25, 64.0};       // pixels between a near glyph's planes
inline constexpr NumberRule kWheel{-100.0, 100.0};          // mouse wheel notches
inline constexpr NumberRule kFrames{1.0, 100000.0, true};   // frames to wait or hold a key
inline constexpr NumberRule kIndex{0.0, 1e9, true};         // a glyph or record index
inline constexpr NumberRule kGlyphsPerPixel{0.001, 1000.0};  // automatic clustering's density on screen
}  // namespace rules

/// "a finite number in [0.01, 1000]" or "a whole number in 1..100000".
std::string describeRule(const NumberRule& rule);

/// The number `text` spells (an optional sign, digits with an optional point and exponent; not
/// "inf", "nan" or hexadecimal), or nullopt with `why` set to what is wrong, e.g.
/// "expected a finite number in [0.01, 1000], got \"nan\" (not a number)".
std::optional<double> parseNumber(std::string_view text, const NumberRule& rule, std::string* why = nullptr);

/// parseNumber, @throws InputError "WHAT: why" (WHAT names the flag or argument).
double requireNumber(std::string_view what, std::string_view text, const NumberRule& rule);

/// The same check for a number already held: @throws InputError "WHAT: expected ..., got VALUE".
double requireInRange(std::string_view what, double value, const NumberRule& rule);

/// A count or size given as text: digits only (no sign, no fraction), at most `max`.
/// nullopt with `why` set for "-1", "1.5", "1e3", "" or a value past max.
std::optional<unsigned long long> parseCount(std::string_view text, unsigned long long max, std::string* why = nullptr);

}  // namespace vol
