#pragma once
// Mapping guidance (seed 9.1: "map the most significant dimensions with the strongest perceivable
// parameters"; 2.2.1): the dimensions ranked by how much they tell (spread of their values, distinct
// values, missing share), near-duplicates of a dimension already chosen passed over, and the glyph's
// features in order of strength, position > colour > size > shape > texture (seed 2.2.1; Cleveland and
// McGill, Mackinlay), each given the most telling dimension left that suits it, with one line of
// reasons. The rules that keep a column off a feature are the default mapping's (mapping.h:
// usableDimension, fitsShape, colourGroups), so a suggestion never breaks them.
#include <string>
#include <vector>

#include "vol/data/table.h"
#include "vol/mapping/mapping.h"

namespace vol {

/// A dimension whose values follow another's this closely (|Pearson r|) is a near-duplicate of it.
inline constexpr double kNearDuplicate = 0.95;
/// Histogram bins of the spread measure.
inline constexpr int kSpreadBins = 20;

struct DimensionRank {
    std::size_t column = 0;
    double spread = 0;        // entropy of the values in kSpreadBins bins over their range (categories: their counts) over log kSpreadBins, 0..1
    std::size_t distinct = 0; // distinct present values
    double missingShare = 0;  // missing / rows
    double score = 0;         // spread * (1 - missingShare): how much the dimension tells
    std::string leftOut;      // why it is never proposed ("" when it is a candidate)
};

struct FeatureProposal {
    std::vector<Feature> features;  // one, or the parts' main colours of an hourglass
    std::size_t column = 0;
    std::string reason;             // one line
};

struct MappingSuggestion {
    Mapping mapping;
    std::vector<DimensionRank> dimensions;  // candidates, most telling first, then the ones left out
    std::vector<FeatureProposal> proposals; // strongest feature first
    std::vector<std::string> passedOver;    // near-duplicates not chosen: "B: a near-duplicate of A (r = 0.99)"
};

MappingSuggestion suggestMapping(const GlyphType& type, const Table& table);

}  // namespace vol
