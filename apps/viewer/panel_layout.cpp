#include "panel_layout.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "vol/base/atomic_file.h"
#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/text.h"

namespace vol::viewer {

namespace {

struct PanelName {
    std::string_view key, title;
};
constexpr std::array<PanelName, kPanelCount> kNames = {{{"time", "Time"},
                                                        {"source", "Data source"},
                                                        {"data", "Data and features"},
                                                        {"glyphs", "Glyph types"},
                                                        {"selection", "Selection and preview"},
                                                        {"find", "Find and filter"},
                                                        {"legend", "Legend"},
                                                        {"preferences", "Preferences"},
                                                        {"run", "Run"},
                                                        {"linked", "Linked views"}}};
constexpr std::array<std::string_view, 4> kPlaces = {"left", "right", "float", "hidden"};
constexpr float kMaxCoordinate = 16384.0f, kMinSize = 120.0f;
constexpr std::size_t kMaxFileBytes = 64 * 1024;

std::vector<std::string_view> wordsOf(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
    return words;
}

std::optional<float> numberOf(std::string_view w, float lo, float hi) {
    float v = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(v) || v < lo || v > hi) return std::nullopt;
    return v;
}

std::optional<PanelPlace> parsePlace(std::string_view w) {
    for (std::size_t i = 0; i < kPlaces.size(); ++i)
        if (kPlaces[i] == w) return static_cast<PanelPlace>(i);
    return std::nullopt;
}

// One "panel NAME PLACE [X Y W H] [RESTORE]" line into the layout.
void parsePanelLine(const std::vector<std::string_view>& w, PanelLayout& layout, const std::string& at) {
    const auto id = w.size() >= 3 ? parsePanel(w[1]) : std::nullopt;
    if (!id) throw InputError(at + ": expected \"panel NAME left|right|float X Y W H|hidden left|right\" with NAME one of the panels");
    const auto place = parsePlace(w[2]);
    if (!place) throw InputError(fmt::format("{}: place {}: expected left, right, float or hidden", at, quotedText(w[2], 32)));
    PanelState s = layout[*id];
    s.place = *place;
    // The floating window's place: X Y W H after the place (a hidden panel: after where it comes back).
    auto window = [&](std::size_t first) {
        const auto x = numberOf(w[first], -kMaxCoordinate, kMaxCoordinate), y = numberOf(w[first + 1], -kMaxCoordinate, kMaxCoordinate);
        const auto wd = numberOf(w[first + 2], kMinSize, kMaxCoordinate), ht = numberOf(w[first + 3], kMinSize, kMaxCoordinate);
        if (!x || !y || !wd || !ht)
            throw InputError(fmt::format("{}: X Y W H: expected numbers, X and Y within +-{}, W and H within {}..{}", at, kMaxCoordinate, kMinSize,
                                         kMaxCoordinate));
        s.x = *x, s.y = *y, s.w = *wd, s.h = *ht;
    };
    if (*place == PanelPlace::Floating) {
        if (w.size() != 7) throw InputError(at + ": a floating panel takes X Y W H");
        window(3);
        s.restore = PanelPlace::Floating;
    } else if (*place == PanelPlace::Hidden) {
        const auto r = w.size() >= 4 ? parsePlace(w[3]) : std::nullopt;
        if (!r || *r == PanelPlace::Hidden) throw InputError(at + ": a hidden panel takes where it comes back: left, right or float");
        s.restore = *r;
        if (*r == PanelPlace::Floating && w.size() != 8) throw InputError(at + ": a hidden floating panel takes X Y W H after \"float\"");
        if (*r == PanelPlace::Floating) window(4);
        else if (w.size() != 4) throw InputError(at + ": a hidden docked panel takes nothing after where it comes back");
    } else if (w.size() != 3) {
        throw InputError(at + ": a docked panel takes nothing more");
    } else {
        s.restore = *place;
    }
    layout[*id] = s;
}

}  // namespace

std::string_view panelKey(PanelId id) { return kNames[static_cast<std::size_t>(id)].key; }
std::string_view panelTitle(PanelId id) { return kNames[static_cast<std::size_t>(id)].title; }
std::string_view placeName(PanelPlace p) { return kPlaces[static_cast<std::size_t>(p)]; }

std::optional<PanelId> parsePanel(std::string_view key) {
    for (std::size_t i = 0; i < kPanelCount; ++i)
        if (kNames[i].key == key) return static_cast<PanelId>(i);
    return std::nullopt;
}

void PanelLayout::dock(PanelId id, PanelPlace side) {
    PanelState& s = (*this)[id];
    s.place = s.restore = side == PanelPlace::Right ? PanelPlace::Right : PanelPlace::Left;
}

void PanelLayout::floatAt(PanelId id, float x, float y) {
    PanelState& s = (*this)[id];
    s.place = s.restore = PanelPlace::Floating;
    s.x = std::clamp(x, -kMaxCoordinate, kMaxCoordinate), s.y = std::clamp(y, -kMaxCoordinate, kMaxCoordinate);
}

void PanelLayout::hide(PanelId id) {
    PanelState& s = (*this)[id];
    if (s.place != PanelPlace::Hidden) s.restore = s.place;
    s.place = PanelPlace::Hidden;
}

void PanelLayout::show(PanelId id) {
    PanelState& s = (*this)[id];
    if (s.place == PanelPlace::Hidden) s.place = s.restore == PanelPlace::Hidden ? sidebarPlace() : s.restore;
}

void PanelLayout::release(PanelId id, float width) {
    PanelState& s = (*this)[id];
    if (s.place != PanelPlace::Floating) return;
    if (s.x <= kSnap) dock(id, PanelPlace::Left);
    else if (s.x + s.w >= width - kSnap) dock(id, PanelPlace::Right);
}

PanelFrame PanelLayout::arrange(float width, float height, float statusHeight, const std::array<bool, kPanelCount>& present) const {
    bool used[2] = {false, false};
    for (std::size_t i = 0; i < kPanelCount; ++i)
        if (present[i] && (panels[i].place == PanelPlace::Left || panels[i].place == PanelPlace::Right))
            used[panels[i].place == PanelPlace::Right ? 1 : 0] = true;
    const float bottom = std::max(16.0f, height - statusHeight);
    PanelFrame f;
    float x0 = 0, x1 = width;
    if (used[0]) f.left = Rect{0, 0, kColumnWidth, bottom}, x0 = kColumnWidth;
    if (used[1]) f.right = Rect{std::max(x0, width - kColumnWidth), 0, std::max(x0 + kColumnWidth, width), bottom}, x1 = f.right->x0;
    const std::optional<Rect>& own = sidebarRight ? f.right : f.left;
    f.strip = !own.has_value();
    f.sidebar = own ? *own : Rect{x0, 0, std::max(x0 + 16, x1), kStripHeight};
    f.view = Rect{x0, f.strip ? kStripHeight : 0.0f, std::max(x0 + 16, x1), std::max(f.strip ? kStripHeight + 16 : 16.0f, bottom)};
    return f;
}

std::string writeLayout(const PanelLayout& layout) {
    std::string text = "volumetrics-panels 1\n";
    text += fmt::format("sidebar {}\n", layout.sidebarRight ? "right" : "left");
    for (std::size_t i = 0; i < kPanelCount; ++i) {
        const PanelState& s = layout.panels[i];
        text += fmt::format("panel {} {}", kNames[i].key, placeName(s.place));
        const PanelPlace back = s.restore == PanelPlace::Hidden ? PanelPlace::Left : s.restore;
        if (s.place == PanelPlace::Hidden) text += fmt::format(" {}", placeName(back));
        if (s.place == PanelPlace::Floating || (s.place == PanelPlace::Hidden && back == PanelPlace::Floating))
            text += fmt::format(" {} {} {} {}", s.x, s.y, s.w, s.h);
        text += "\n";
    }
    return text;
}

PanelLayout parseLayout(std::string_view text, const std::string& where) {
    if (const std::string bad = describeInvalidUtf8(text, where); !bad.empty()) throw InputError(bad);
    PanelLayout layout;
    std::size_t lineNo = 0, start = 0;
    bool header = false;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        const std::vector<std::string_view> w = wordsOf(line);
        if (w.empty() || w[0].starts_with('#')) continue;
        const std::string at = fmt::format("{}: line {}", where, lineNo);
        if (!header) {
            if (w.size() != 2 || w[0] != "volumetrics-panels" || w[1] != "1")
                throw InputError(at + ": expected \"volumetrics-panels 1\", the first line of a panel layout");
            header = true;
        } else if (w[0] == "sidebar") {
            if (w.size() != 2 || (w[1] != "left" && w[1] != "right")) throw InputError(at + ": expected \"sidebar left\" or \"sidebar right\"");
            layout.sidebarRight = w[1] == "right";
        } else if (w[0] == "panel") {
            parsePanelLine(w, layout, at);
        } else {
            throw InputError(fmt::format("{}: {}: expected \"sidebar\" or \"panel\"", at, quotedText(w[0], 32)));
        }
    }
    if (!header) throw InputError(where + ": empty; expected \"volumetrics-panels 1\", the first line of a panel layout");
    return layout;
}

PanelLayout loadLayout(const std::filesystem::path& path) {
    return parseLayout(readSmallInputFile(path.string(), "panel layout", kMaxFileBytes), path.string());
}

void saveLayout(const std::filesystem::path& path, const PanelLayout& layout) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    const std::string text = writeLayout(layout);
    writeBytesAtomically(path, std::span<const char>(text.data(), text.size()));
}

std::filesystem::path defaultLayoutPath() {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    if (xdg && *xdg == '/') return std::filesystem::path(xdg) / "volumetrics" / "panels.layout";
    const char* home = std::getenv("HOME");
    if (home && *home == '/') return std::filesystem::path(home) / ".config" / "volumetrics" / "panels.layout";
    return {};
}

}  // namespace vol::viewer
