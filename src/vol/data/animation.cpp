#include "vol/data/animation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

#include "vol/base/error.h"
#include "vol/base/text.h"
#include "vol/data/filter.h"
#include "vol/data/time.h"

namespace vol {

namespace {

std::size_t columnNamed(const Table& table, const std::string& name, const char* flag) {
    const auto c = table.find(name);
    if (!c)
        throw InputError(fmt::format("{} {}: no column {} in {}; columns: {}", flag, shownText(name), quotedText(name),
                                     shownText(table.source(), 256), shownText(fmt::format("{}", fmt::join(table.columnNames(), ", ")), 300)));
    return *c;
}

// Two records of one identity at one value: the identity would be drawn twice at that step.
void refuseDuplicates(const Table& table, std::size_t column, std::size_t track) {
    const Column& v = table.column(column);
    const Column& id = table.column(track);
    std::vector<std::pair<std::pair<double, double>, std::size_t>> keys;
    keys.reserve(table.rows());
    for (std::size_t r = 0; r < table.rows(); ++r)
        if (!v.isMissing(r) && !id.isMissing(r)) keys.push_back({{id.values[r], v.values[r]}, r});
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 1; i < keys.size(); ++i)
        if (keys[i].first == keys[i - 1].first)
            throw InputError(fmt::format("--track {}: records {} and {} are both identity {} at {} {}; an identity may have one record per "
                                         "value of the animated column",
                                         shownText(id.name), keys[i - 1].second, keys[i].second, shownText(id.rawText(keys[i].second)),
                                         shownText(v.name), shownText(v.rawText(keys[i].second))));
}

}  // namespace

Animation Animation::make(const Table& table, const AnimationSpec& spec) {
    Animation a;
    a.column_ = columnNamed(table, spec.column, "--animate");
    const Column& c = table.column(a.column_);
    a.name_ = c.name;
    if (c.kind != ColumnKind::Time && c.kind != ColumnKind::Ordinal)
        throw InputError(fmt::format("--animate {}: expected a time or ordinal column, {} is {} (give it a kind with --kind {}=ordinal "
                                     "or --kind {}=time)",
                                     shownText(spec.column), quotedText(c.name), kindName(c.kind), shownText(c.name), shownText(c.name)));
    a.time_ = c.kind == ColumnKind::Time;
    const auto range = c.range();
    if (!range) throw InputError(fmt::format("--animate {}: the column has no value (all {} missing)", shownText(spec.column), table.rows()));
    if (spec.bins < 0 || static_cast<std::size_t>(spec.bins) > kMaxAnimationSteps)
        throw InputError(fmt::format("--animate-bins {}: expected 1 to {} steps (or 0: one per value)", spec.bins, kMaxAnimationSteps));
    a.bins_ = spec.bins;
    if (spec.bins > 0) {
        for (int k = 0; k < spec.bins; ++k)
            a.values_.push_back(k + 1 == spec.bins ? range->second
                                                   : range->first + (range->second - range->first) * (k + 1) / static_cast<double>(spec.bins));
    } else {
        for (std::size_t r = 0; r < table.rows(); ++r)
            if (!c.isMissing(r)) a.values_.push_back(c.values[r]);
        std::sort(a.values_.begin(), a.values_.end());
        a.values_.erase(std::unique(a.values_.begin(), a.values_.end()), a.values_.end());
        if (a.values_.size() > kMaxAnimationSteps)
            throw InputError(fmt::format("--animate {}: {} distinct values, more than {} steps; give --animate-bins N", shownText(spec.column),
                                         a.values_.size(), kMaxAnimationSteps));
    }
    if (!spec.track.empty()) {
        a.track_ = columnNamed(table, spec.track, "--track");
        if (a.track_ == a.column_)
            throw InputError(fmt::format("--track {}: the identity column must be another than the animated column", shownText(spec.track)));
        a.tracked_ = true;
        refuseDuplicates(table, a.column_, a.track_);
    }
    return a;
}

std::string Animation::valueText(std::size_t k) const {
    const double v = values_[k];
    if (time_) return formatDateTime(v, timeUnitOf(v));
    return fmt::format("{}", v);
}

std::string Animation::stepExpression(std::size_t k) const {
    const double v = values_[k];
    // A time column reads a bare whole number 1..9999 as a year (data/time.h): such a time is written as a date.
    const bool asDate = time_ && v == std::floor(v) && v >= 1 && v <= 9999;
    return fmt::format("{} <= {}", doubleQuotedName(name_), asDate ? fmt::format("'{}'", formatDateTime(v, TimeUnit::Second)) : fmt::format("{}", v));
}

std::vector<std::uint8_t> Animation::keep(const Table& table, std::size_t k, std::span<const std::uint8_t> base) const {
    std::vector<std::uint8_t> keep = RecordFilter::parse(stepExpression(k), table, "--animate").evaluate(table);
    if (base.size() == keep.size())
        for (std::size_t r = 0; r < keep.size(); ++r) keep[r] = keep[r] && base[r];
    if (!tracked_) return keep;
    const Column& v = table.column(column_);
    const Column& id = table.column(track_);
    std::unordered_map<double, std::size_t> latest;  // identity -> its record of the latest value so far
    for (std::size_t r = 0; r < keep.size(); ++r) {
        if (!keep[r]) continue;
        keep[r] = 0;
        if (id.isMissing(r)) continue;
        auto [it, fresh] = latest.try_emplace(id.values[r], r);
        if (!fresh && v.values[r] > v.values[it->second]) it->second = r;
    }
    for (const auto& [identity, r] : latest) keep[r] = 1;
    return keep;
}

std::size_t Animation::count(const Table& table, std::size_t k, std::span<const std::uint8_t> base) const {
    const std::vector<std::uint8_t> m = keep(table, k, base);
    return static_cast<std::size_t>(std::count(m.begin(), m.end(), std::uint8_t{1}));
}

std::size_t playedStep(std::size_t start, double seconds, double stepsPerSecond, std::size_t steps) {
    if (steps == 0) return 0;
    const double advanced = std::max(0.0, std::floor(seconds * stepsPerSecond));
    return static_cast<std::size_t>((static_cast<double>(start % steps) + std::fmod(advanced, static_cast<double>(steps)))) % steps;
}

}  // namespace vol
