#pragma once
// What the fuzz targets for the small parsers do with one input: display wall configurations, head
// positions (files and UDP datagrams), dates and times, and the --range / --scale / --kind specs.
// Shared with the unit test that replays the kept inputs (tests/robustness/fuzz_regressions_test.cpp).
// Bad input must end in vol::InputError (or nullopt, where the parser says "not one"); a broken
// invariant throws FuzzInvariantError.
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "fuzz_checks.h"
#include "vol/data/column_builder.h"
#include "vol/data/scale.h"
#include "vol/data/time.h"
#include "vol/io/head_tracking.h"
#include "vol/scene/camera/walls.h"

namespace vol::fuzz {

inline bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// parseDisplayConfig over arbitrary bytes: only InputError escapes, naming the file and under 1 KiB;
/// a configuration that parses has named walls of at least one pixel with finite corners, and every
/// wall's camera for the configured head (and both eyes) projects its own centre into its picture.
inline void wallsOne(std::string_view text) {
    DisplayConfig c;
    try {
        c = parseDisplayConfig(text, "walls.json");
    } catch (const InputError& e) {
        const std::string_view m = e.what();
        require(m.substr(0, 10) == "walls.json", "a wall configuration error that does not name the file");
        require(m.size() < 1024, "a wall configuration error longer than 1 KiB");
        return;
    }
    require(!c.walls.empty(), "a configuration without walls");
    require(finite(c.head) && std::isfinite(c.roomScale) && c.roomScale > 0 && finite(c.roomOffset), "a head or room transform not finite");
    for (const Wall& w : c.walls) {
        require(!w.name.empty() && w.width >= 1 && w.height >= 1, "a wall without a name or pixels");
        require(finite(w.lowerLeft) && finite(w.lowerRight) && finite(w.upperLeft), "a wall corner not finite");
        for (int eye : {-1, 0, 1}) {
            const Camera cam = wallCamera(c, w, eye == 0 ? c.head : wallEye(c, c.head, eye));
            const glm::vec3 centre = c.toWorld(0.5f * (w.lowerRight + w.upperLeft));
            const glm::vec3 p = cam.project(centre, w.width, w.height);
            require(std::isfinite(p.x) && std::isfinite(p.y), "a wall's centre does not project to a finite pixel");
            require(std::abs(p.x - 0.5f * static_cast<float>(w.width)) <= 0.01f * static_cast<float>(w.width) + 1.0f &&
                        std::abs(p.y - 0.5f * static_cast<float>(w.height)) <= 0.01f * static_cast<float>(w.height) + 1.0f,
                    "a wall's centre is not at the centre of its picture");
        }
    }
}

/// parseHeadPosition over arbitrary bytes (a datagram or a line): never throws; a position is three
/// finite numbers within +-1000, and written back as "X Y Z" it parses to itself.
inline void headOne(std::string_view text) {
    const auto p = parseHeadPosition(text);
    if (!p) return;
    require(finite(*p) && std::abs(p->x) <= 1000.0f && std::abs(p->y) <= 1000.0f && std::abs(p->z) <= 1000.0f,
            "a head position not finite or beyond +-1000");
    const std::string back = fmt::format("{} {} {}", p->x, p->y, p->z);
    const auto again = parseHeadPosition(back);
    require(again && *again == *p, "a head position written back does not parse to itself: " + back);
}

/// parseDateTime over arbitrary bytes: never throws; a time lies within the calendar's years, has
/// calendar fields in range, is written back (to the second) as text that parses to the same second,
/// and no bare number is a date.
inline void dateOne(std::string_view text) {
    const auto t = parseDateTime(text);
    if (!t) return;
    require(std::isfinite(*t) && isCalendarTime(*t), "a date outside the calendar's years");
    const CivilTime c = civilTime(*t);
    require(c.month >= 1 && c.month <= 12 && c.day >= 1 && c.day <= 31 && c.hour >= 0 && c.hour < 24 && c.minute >= 0 && c.minute < 60 &&
                c.second >= 0 && c.second < 60,
            "calendar fields out of range");
    const double whole = std::floor(*t);
    const std::string back = formatDateTime(whole, TimeUnit::Second);
    const auto again = parseDateTime(back);
    require(again && *again == whole, "a date written back does not parse to itself: " + back);
    require(fromCivil(civilTime(whole)) == whole, "civilTime -> fromCivil changed a time");
    double number = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), number);
    require(ec != std::errc() || end != text.data() + text.size(), "a bare number read as a date");
}

/// The table the spec target resolves against: a number, a time and a nominal column, one with '=' and
/// one with spaces and a comma in its name.
inline const Table& specTable() {
    static const Table table = parseCsv(
        "v,day,\"a=b, c\",kind\n"
        "1.5,2020-01-01,3,x\n"
        "-2,2021-06-30,4,y\n"
        "1e300,2019-12-31,5,x\n",
        "spec.csv");
    return table;
}

/// The --range, --scale, --invert and --kind specs over arbitrary bytes: the text's lines are the
/// flags' values (a line's first byte picks the flag). Only InputError escapes, with a message under
/// 1 KiB; resolved ranges are finite with LO < HI, and every transform maps its column into [0,1] or NaN.
inline void specOne(std::string_view text) {
    std::vector<std::string> ranges, scales, inverted, kinds;
    for (std::size_t start = 0; start < text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        if (line.empty()) continue;
        const std::string value(line.substr(1));
        switch (static_cast<unsigned char>(line.front()) % 4) {
            case 0: ranges.push_back(value); break;
            case 1: scales.push_back(value); break;
            case 2: inverted.push_back(value); break;
            default: kinds.push_back(value); break;
        }
    }
    auto shortError = [](const InputError& e) { require(std::string_view(e.what()).size() < 1024, "a spec error longer than 1 KiB"); };
    try {
        const std::vector<KindOverride> k = parseKindOverrides(kinds);
        for (const KindOverride& o : k) require(!o.column.empty() && !o.flag.empty(), "a kind override without a column or flag");
    } catch (const InputError& e) {
        shortError(e);
    }
    const Table& table = specTable();
    std::vector<ColumnScale> resolved;
    try {
        resolved = resolveScales(table, scales, inverted, ranges);
    } catch (const InputError& e) {
        shortError(e);
        return;
    }
    require(resolved.size() == table.columnCount(), "a scale per column");
    for (std::size_t c = 0; c < resolved.size(); ++c) {
        const ColumnScale& s = resolved[c];
        require(s.lo.has_value() == s.hi.has_value(), "a range with one end");
        if (s.lo) require(std::isfinite(*s.lo) && std::isfinite(*s.hi) && *s.lo < *s.hi, "a range not finite or not LO < HI");
        try {
            const ColumnTransform t(table.column(c), s);
            for (float v : normalizeColumn(table.column(c), t)) require(std::isnan(v) || (v >= 0.0f && v <= 1.0f), "a position outside [0,1]");
        } catch (const InputError& e) {
            shortError(e);
        }
    }
}

}  // namespace vol::fuzz
