#pragma once
// Glyph types described in a JSON file, registered at run time (README, "Glyphs of your own"):
//
//   {"name": "arrow", "description": "...",
//    "materials": [{"name": "shaft", "colour": ["colour1", "colour2"], "solid": SOLID}, ...]}
//
// SOLID is {"type": "superquadric", "radii": [ra, rb, rc], "centre": [a, b, c], "exponents": [eb, eac]},
// {"type": "box", "radii": [...], "centre": [...]}, {"type": "revolution", "profile": [[b, r], ...]} or
// {"type": "union" | "intersection" | "difference", "of": [SOLID, ...]}; every number may be
// {"from": x, "to": y, "by": "shape" | "sand_height"}. Materials are labels 1..n; the later wins
// where solids overlap.
//
// Bounds, so that no file can exhaust memory, stack or time: at most kMaxGlyphFileBytes of text,
// JSON nested at most kMaxGlyphJsonDepth deep, solids nested at most kMaxSolidDepth deep, at most
// kMaxSolidNodes nodes over all materials (voxelizing costs at most kMaxSolidNodes point tests per
// voxel, 64 d^3), at most kMaxProfilePoints points per profile, kMaxMaterials materials.
#include <cstddef>
#include <string>
#include <string_view>

#include "vol/glyphs/file_glyph.h"

namespace vol {

inline constexpr std::size_t kMaxGlyphFileBytes = 256u << 10;
inline constexpr int kMaxGlyphJsonDepth = 100;
inline constexpr int kMaxSolidDepth = 32;
inline constexpr std::size_t kMaxSolidNodes = 64;
inline constexpr std::size_t kMaxProfilePoints = 64;
inline constexpr std::size_t kMaxGlyphNameBytes = 40;

/// Parses and checks a glyph file's text. @throws ParseError "FILE:LINE: column C: FIELD: what was
/// expected" for bad JSON and for every semantic error (unknown type, missing radius, exponent <= 0, ...).
FileGlyphSpec parseGlyphFile(std::string_view text, const std::string& fileName);

/// Reads a glyph file (through InputFile: no directories, devices or files over kMaxGlyphFileBytes),
/// parses it and registers its type (registerGlyphType()). Call at start-up, before rendering.
/// @throws InputError for an unreadable or bad file, or a name that a registered type has already.
const GlyphType& loadGlyphFile(const std::string& path);

}  // namespace vol
