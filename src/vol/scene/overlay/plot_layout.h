#pragma once
// Where a frame's axes, ticks and legend were drawn, in pixels (row 0 at the top): the frame list
// keeps it beside the sprites it drew them with, so a machine-readable account of the picture
// (`render --describe`) says what the image shows, not what was meant.
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "vol/scene/overlay/guides.h"

namespace vol {

struct PlacedTick {
    double value = 0;        // the column's numeric encoding
    std::string label;
    glm::vec2 px{0};         // where the tick meets its axis (legend: its point on the ramp, swatch or sample)
    glm::vec2 labelPx{0};    // the centre of its label
    int labelWidth = 0;      // the label's width as drawn, pixels (legend samples; 0: not recorded)
};

struct PlacedAxis {
    Feature feature = Feature::X;
    std::string dimension;
    std::string scale;       // linear, log, sqrt, rank (time and nominal columns: linear)
    std::string kind;        // the column's kind
    bool inverted = false;
    glm::vec2 from{0}, to{0};  // the axis line's ends on screen (t = 0 and t = 1)
    glm::vec2 titlePx{0};
    std::vector<PlacedTick> ticks;  // the ticks drawn (after thinning)
};

struct PlacedLegend {
    Feature feature = Feature::Colour1;
    std::string dimension;
    std::string title;       // as drawn (legendTitle: the feature, the dimension, a scale other than linear)
    std::string scale;       // linear, log, sqrt, rank
    std::string kind;        // ramp, swatches, samples, tones
    int x = 0, y = 0, width = 0, height = 0;  // the entry's box
    std::vector<PlacedTick> ticks;
    std::size_t hiddenCategories = 0;  // swatches that did not fit ("… N more")
    std::string mixedWith;             // a ramp of a second colour drawn mixed with its first (rows: the first low, middle, high)
};

/// A glyph's text label (--label), where it was drawn.
struct PlacedLabel {
    std::size_t glyph = 0;
    std::string text;
    glm::vec2 px{0.0f};  // the text's centre
};

struct PlotLayout {
    bool axes = false, legend = false;  // whether each was drawn
    std::vector<PlacedAxis> axesPlaced;
    std::vector<PlacedLegend> entries;
    std::vector<PlacedLabel> labels;    // drawn, nearest glyph first; a label that would cover another is left out
    std::size_t labelsLeftOut = 0;      // glyphs with a label that was not drawn (no room, off the picture)
    std::vector<std::string> notes;     // lines of text under the plot (records not drawn, marks)
    int legendX = 0, legendWidth = 0;   // the legend's column (0 width: none)
    void clear() { *this = {}; }
};

}  // namespace vol
