#include "script_parse.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "panel_layout.h"
#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/base/text.h"
#include "vol/base/validate.h"

namespace vol::viewer {

namespace {

// One argument of a command: a number under a rule, or a word (optionally one of a fixed set).
struct Argument {
    const char* name;
    std::optional<NumberRule> rule;    // a number
    std::vector<std::string> choices;  // a word from this set (empty: any word)
};

struct Syntax {
    std::vector<Argument> args;
    std::size_t required = 0;  // the first `required` arguments must be there
    bool rest = false;         // further words are allowed (text)
};

Argument number(const char* name, const NumberRule& rule) { return {name, rule, {}}; }
Argument word(const char* name, std::vector<std::string> choices = {}) { return {name, std::nullopt, std::move(choices)}; }

std::vector<std::string> panelNames(bool sidebar) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < kPanelCount; ++i) names.emplace_back(panelKey(static_cast<PanelId>(i)));
    if (sidebar) names.emplace_back("sidebar");
    return names;
}

const std::map<std::string, Syntax, std::less<>>& syntax() {
    using namespace vol::rules;
    static const std::map<std::string, Syntax, std::less<>> s = {
        {"wait", {{number("N", kFrames)}, 1}},
        {"wait-hd", {{}, 0}},
        {"click", {{word("ID")}, 1}},
        {"rightclick", {{word("ID")}, 1}},
        {"click-view", {{number("X", kPixel), number("Y", kPixel)}, 2}},
        {"click-glyph", {{number("I", kIndex)}, 1}},
        {"drag-view", {{number("X0", kPixel), number("Y0", kPixel), number("X1", kPixel), number("Y1", kPixel), word("BUTTON", {"left", "right"})}, 4}},
        {"drag", {{word("ID"), number("DX", kOffset), number("DY", kOffset), word("BUTTON", {"left", "right", "shift"}), number("FROMX", kOffset), number("FROMY", kOffset)}, 3}},
        {"drag-path", {{number("X0", kPixel), number("Y0", kPixel), number("X1", kPixel), number("Y1", kPixel), number("X2", kPixel), number("Y2", kPixel)}, 6, true}},
        {"hover-glyph", {{number("I", kIndex)}, 1}},
        {"wheel", {{number("N", kWheel), word("ID")}, 1}},
        {"key", {{word("NAME", scriptKeyNames()), number("FRAMES", kFrames)}, 1}},
        {"camera", {{number("AZ", kAzimuth), number("EL", kElevation), number("ZOOM", kZoom)}, 3}},
        {"screenshot", {{word("PATH")}, 1}},
        {"screenshot-view", {{word("PATH")}, 1}},
        {"record", {{word("ACTION", {"start", "stop"}), word("PATH")}, 1}},
        {"mark", {{}, 0}},
        {"expect-view-changed", {{}, 0}},
        {"expect-view-same", {{}, 0}},
        {"expect-mapping", {{word("FEATURE"), word("DIMENSION")}, 2}},
        {"expect-applied", {{word("FEATURE"), word("DIMENSION")}, 2}},
        {"expect-pending", {{word("ANSWER", {"yes", "no"})}, 1}},
        {"expect-selected", {{word("RECORD")}, 1}},
        {"expect-detail", {{word("TEXT")}, 1, true}},
        {"expect-mode", {{word("MODE", {"hd", "nav"})}, 1}},
        {"expect-glyphs", {{number("N", kIndex)}, 1}},
        {"expect-not-blank", {{}, 0}},
        {"save-mapping", {{word("PATH")}, 1}},
        {"load-mapping", {{word("PATH")}, 1}},
        {"type", {{word("TEXT")}, 1, true}},
        {"scrub", {{number("STEP", kIndex)}, 1}},
        {"expect-step", {{number("STEP", kIndex)}, 1}},
        {"map", {{word("FEATURE"), word("DIMENSION")}, 2}},
        {"select", {{word("EXPRESSION")}, 0, true}},
        {"expect-camera", {{number("AZ", kAzimuth), number("EL", kElevation), number("ZOOM", kZoom)}, 2}},
        {"wait-remote", {{word("EVENT", {"connected", "closed"})}, 1}},
        {"panel", {{word("NAME", panelNames(true)), word("ACTION", {"float", "dock", "left", "right", "hide", "show"}), number("X", kOffset), number("Y", kOffset)}, 2}},
        {"expect-panel", {{word("NAME", panelNames(false)), word("PLACE", {"left", "right", "float", "hidden"})}, 2}},
        {"stats", {{}, 0}},
        {"quit", {{}, 0}},
    };
    return s;
}

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

}  // namespace

const std::vector<std::string>& scriptKeyNames() {
    static const std::vector<std::string> k = {"R", "N", "P", "V", "H", "W", "A", "B", "L", "S", "D", "Q", "E", "Left", "Right", "Up", "Down",
                                               "Home", "F12", "Space", "Escape", "Y", "Z", "F1"};
    return k;
}

std::vector<ScriptCommand> parseScript(std::string_view text, const std::string& name) {
    const std::string where = shownText(name, 256);
    std::vector<ScriptCommand> commands;
    int lineNumber = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        ++lineNumber;
        ScriptCommand c{lineNumber, {}, {}};
        const auto at = [&](std::string_view what) { return fmt::format("{}:{}: {}", where, lineNumber, what); };
        // Words are separated by blanks; a word in double quotes may hold blanks (click "dim:Beak Length (mm)"),
        // \" and \\ standing for a quote and a backslash in it.
        // An unquoted # starts a comment.
        std::size_t codeEnd = line.size();
        for (std::size_t i = 0; i < line.size();) {
            while (i < line.size() && isBlank(line[i])) ++i;
            if (i < line.size() && line[i] == '#') codeEnd = i;
            if (i >= codeEnd) break;
            if (line[i] != '"') {
                const std::size_t start = i;
                while (i < line.size() && !isBlank(line[i]) && line[i] != '#') ++i;
                c.words.emplace_back(line.substr(start, i - start));
                if (i < line.size() && line[i] == '#') codeEnd = i;
                continue;
            }
            const std::size_t open = i++;
            std::string w;
            for (; i < line.size() && line[i] != '"'; ++i) {
                if (line[i] == '\\' && i + 1 < line.size() && (line[i + 1] == '"' || line[i + 1] == '\\')) ++i;
                w += line[i];
            }
            if (i >= line.size()) throw InputError(at(fmt::format("the quote at column {} is not closed", open + 1)));
            ++i;  // the closing quote
            if (i < line.size() && !isBlank(line[i]) && line[i] != '#')
                throw InputError(at(fmt::format("expected a blank after the quoted word ending at column {}", i)));
            c.words.push_back(std::move(w));
        }
        if (c.words.empty()) continue;
        if (const std::string bad = describeInvalidUtf8(line.substr(0, codeEnd), "line"); !bad.empty()) throw InputError(at(bad));
        const auto it = syntax().find(c.words[0]);
        if (it == syntax().end()) throw InputError(at(fmt::format("unknown command {}", quotedText(c.words[0]))));
        const std::string& command = it->first;
        const Syntax& sx = it->second;
        const std::size_t args = c.words.size() - 1;
        if (args < sx.required || (!sx.rest && args > sx.args.size())) {
            const std::string expected = sx.rest                          ? fmt::format("{} or more", sx.required)
                                         : sx.required == sx.args.size() ? fmt::format("{}", sx.required)
                                                                          : fmt::format("{} to {}", sx.required, sx.args.size());
            throw InputError(at(fmt::format("{} takes {} argument(s), got {}", command, expected, args)));
        }
        c.numbers.assign(c.words.size(), std::numeric_limits<double>::quiet_NaN());
        for (std::size_t a = 0; a < args && a < sx.args.size(); ++a) {
            const Argument& arg = sx.args[a];
            const std::string& w = c.words[a + 1];
            if (arg.rule) {
                std::string why;
                const auto v = parseNumber(w, *arg.rule, &why);
                if (!v) throw InputError(at(fmt::format("{}: {}: {}", command, arg.name, why)));
                c.numbers[a + 1] = *v;
            } else if (const std::string_view chosen = command == "key" && w.starts_with("Ctrl+") ? std::string_view(w).substr(5) : w;
                       !arg.choices.empty() && std::find(arg.choices.begin(), arg.choices.end(), chosen) == arg.choices.end()) {
                throw InputError(at(fmt::format("{}: {}: unknown {} {}; expected one of {}", command, arg.name,
                                                command == "key" ? "key" : "value", quotedText(w), fmt::join(arg.choices, ", "))));
            }
        }
        if (command == "drag-path") {  // further points, X Y each, as the first three
            if (args % 2 != 0) throw InputError(at(fmt::format("drag-path takes X Y pairs, got {} numbers", args)));
            if (args > 2 * kMaxPathPoints) throw InputError(at(fmt::format("drag-path takes at most {} points, got {}", kMaxPathPoints, args / 2)));
            for (std::size_t a = sx.args.size(); a < args; ++a) {
                std::string why;
                const auto v = parseNumber(c.words[a + 1], rules::kPixel, &why);
                if (!v) throw InputError(at(fmt::format("drag-path: {}{}: {}", a % 2 == 0 ? "X" : "Y", a / 2, why)));
                c.numbers[a + 1] = *v;
            }
        }
        commands.push_back(std::move(c));
    }
    return commands;
}

void checkScriptOutputs(const std::vector<ScriptCommand>& commands, const std::string& name) {
    for (const ScriptCommand& c : commands)
        if ((c.words[0] == "screenshot" || c.words[0] == "screenshot-view" || c.words[0] == "save-mapping") && c.words.size() > 1) {
            const std::string where = fmt::format("{}:{}: {}", shownText(name, 256), c.line, c.words[0]);
            checkOutputPath(c.words[1], where);
            if (c.words[0] != "save-mapping") checkOutputFormat(c.words[1], where, ".png", "a screenshot is a PNG picture");
        } else if (c.words[0] == "record") {
            const std::string where = fmt::format("{}:{}: record {}", shownText(name, 256), c.line, c.words[1]);
            if (c.words[1] == "stop" && c.words.size() > 2) throw InputError(where + ": takes no file (record start FILE.mp4 names it)");
            if (c.words[1] == "start" && c.words.size() < 3) throw InputError(where + ": expected FILE.mp4, the film to record into");
            if (c.words[1] == "start") {
                constexpr std::array<std::string_view, 1> mp4{".mp4"};
                checkOutputFormat(c.words[2], where, mp4, "a recording is an MP4 film", false);
                checkOutputPath(c.words[2], where);
            }
        }
}

}  // namespace vol::viewer
