#pragma once
// Helpers of the export tests: the tools that read what was written (rsvg-convert, pdftotext, ffprobe,
// ffmpeg; scripts/bootstrap.sh installs them) and the text elements of an SVG.
#include <string>
#include <vector>

#include "support/process.h"

namespace vol::test {

/// Runs a program found on PATH with its arguments (through /usr/bin/env).
inline CliResult runTool(const std::vector<std::string>& args, double timeoutSeconds = 60.0) {
    CliOptions o;
    o.timeoutSeconds = timeoutSeconds;
    o.program = "/usr/bin/env";
    return runCli(args, o);
}

/// The contents of an SVG's <text ...>...</text> elements, entities decoded (&amp; &lt; &gt; &quot;).
inline std::vector<std::string> svgTexts(const std::string& svg) {
    std::vector<std::string> out;
    for (std::size_t at = svg.find("<text"); at != std::string::npos; at = svg.find("<text", at + 1)) {
        const std::size_t open = svg.find('>', at), close = svg.find("</text>", at);
        if (open == std::string::npos || close == std::string::npos || close < open) break;
        std::string t = svg.substr(open + 1, close - open - 1), decoded;
        for (std::size_t i = 0; i < t.size(); ++i) {
            bool matched = false;
            for (auto [entity, c] : {std::pair{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}})
                if (t.compare(i, std::char_traits<char>::length(entity), entity) == 0) {
                    decoded += c;
                    i += std::char_traits<char>::length(entity) - 1;
                    matched = true;
                    break;
                }
            if (!matched) decoded += t[i];
        }
        out.push_back(decoded);
    }
    return out;
}

}  // namespace vol::test
