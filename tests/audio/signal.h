#pragma once
// Measurements on rendered sound, for the audio tests: pitch by autocorrelation and by zero crossings,
// and the loudness (RMS) of each channel.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace vol::test {

/// One channel (0 left, 1 right) of interleaved stereo, or their mean (channel -1), frames [from, to).
inline std::vector<double> channel(std::span<const std::int16_t> stereo, int which, std::size_t from, std::size_t to) {
    std::vector<double> x;
    to = std::min(to, stereo.size() / 2);
    for (std::size_t i = from; i < to; ++i)
        x.push_back(which < 0 ? 0.5 * (stereo[2 * i] + stereo[2 * i + 1]) : static_cast<double>(stereo[2 * i + static_cast<std::size_t>(which)]));
    return x;
}

inline double rms(std::span<const double> x) {
    double s = 0;
    for (double v : x) s += v * v;
    return x.empty() ? 0.0 : std::sqrt(s / static_cast<double>(x.size()));
}

/// Fundamental frequency by normalized autocorrelation: the shortest lag (between rate/maxHz and rate/minHz)
/// whose correlation is within 3% of the best one (so a harmonic's lag never wins over the fundamental's),
/// refined by a parabola through its neighbours. 0 when nothing correlates.
inline double autocorrelationPitch(std::span<const double> x, int rate, double minHz = 60.0, double maxHz = 2000.0) {
    const auto lo = static_cast<std::size_t>(rate / maxHz), hi = static_cast<std::size_t>(rate / minHz);
    if (x.size() < 2 * hi + 2) return 0.0;
    const std::size_t n = x.size() - hi - 1;
    auto corr = [&](std::size_t lag) {
        double xy = 0, xx = 0, yy = 0;
        for (std::size_t i = 0; i < n; ++i) xy += x[i] * x[i + lag], xx += x[i] * x[i], yy += x[i + lag] * x[i + lag];
        return xx > 0 && yy > 0 ? xy / std::sqrt(xx * yy) : 0.0;
    };
    std::vector<double> c(hi + 2, 0.0);
    double best = 0;
    for (std::size_t lag = lo; lag <= hi + 1; ++lag) c[lag] = corr(lag), best = std::max(best, lag <= hi ? c[lag] : 0.0);
    if (best < 0.5) return 0.0;
    for (std::size_t lag = std::max<std::size_t>(lo, 1); lag <= hi; ++lag) {
        if (c[lag] < 0.97 * best || c[lag] < c[lag - 1] || c[lag] < c[lag + 1]) continue;  // a peak near the best
        const double a = c[lag - 1], b = c[lag], d = c[lag + 1];
        const double denom = a - 2 * b + d;
        const double shift = denom != 0 ? 0.5 * (a - d) / denom : 0.0;
        return rate / (static_cast<double>(lag) + shift);
    }
    return 0.0;
}

/// Frequency from upward zero crossings (linearly interpolated): crossings - 1 periods between the first and
/// the last. Right for a pure tone; a tone with strong harmonics can cross more often.
inline double zeroCrossingPitch(std::span<const double> x, int rate) {
    double first = -1, last = -1;
    int count = 0;
    for (std::size_t i = 1; i < x.size(); ++i)
        if (x[i - 1] < 0 && x[i] >= 0) {
            const double t = static_cast<double>(i - 1) + x[i - 1] / (x[i - 1] - x[i]);
            if (first < 0) first = t;
            last = t;
            ++count;
        }
    return count >= 2 ? (count - 1) * rate / (last - first) : 0.0;
}

}  // namespace vol::test
