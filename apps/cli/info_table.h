#pragma once
// `volumetrics info`: per column its kind, range at full precision, missing count and categories.
#include <string>

#include "vol/data/table.h"
#include "vol/glyphs/glyph_type.h"

namespace vol::cli {

/// "[1.5, 20]", "2 categories", "[2001-01-01, 2002-06-30]" or "(all missing)".
std::string describeRange(const Column& c);
/// A nominal column's most frequent categories with their counts, then how many more; "" otherwise.
std::string describeCategories(const Column& c);
/// What info prints: source, rows, columns, the table of columns and the default mapping.
std::string infoText(const Table& t);
/// `info --suggest`: the dimensions ranked, the features by strength with the dimension each is given and
/// why (mapping/suggest.h), and the --map flags that draw it; as JSON for --json.
std::string suggestionText(const Table& t, const GlyphType& type);
std::string suggestionJson(const Table& t, const GlyphType& type);

}  // namespace vol::cli
