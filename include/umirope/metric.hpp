#pragma once
/// @file metric.hpp
/// Length metrics: how long a segment is, and how a direction is normalised. The seed compares
/// Magnitude (sqrt) with Manhattan (|x|+|y|) and wishes for something cheaper than sqrt but
/// better than Manhattan; Octagonal is that wish.

#include <optional>
#include <string_view>

#include "umirope/detail/inline.hpp"
#include "umirope/scalar.hpp"
#include "umirope/vec2.hpp"

namespace umirope {

/// How a length is measured. Every metric is exact on axis-aligned vectors.
enum class Metric {
    Magnitude, ///< sqrt(x² + y²): the true length; one square root.
    Manhattan, ///< |x| + |y|: no multiply at all; up to sqrt(2) (41.4 %) too long at 45°.
    Octagonal, ///< max(M, 29/32·M + 61/128·m), M = max(|x|,|y|), m = min: shifts and adds only;
               ///< within 2.40 % of Magnitude at every angle, exact on the axes.
};

/// The largest relative error |length/Magnitude − 1| of each metric over all directions.
inline constexpr float kManhattanMaxError = 0.41421357f; ///< at 45°, sqrt(2) − 1
inline constexpr float kOctagonalMaxError = 0.0240f;     ///< bound checked by a sweep in the tests

/// Lower-case name, as used by the CLI and JSON ("magnitude", "manhattan", "octagonal").
constexpr std::string_view metricName(Metric m) {
    switch (m) {
    case Metric::Magnitude:
        return "magnitude";
    case Metric::Manhattan:
        return "manhattan";
    case Metric::Octagonal:
        return "octagonal";
    }
    return "unknown";
}

/// Parses a name made by metricName; empty when the name is unknown.
constexpr std::optional<Metric> parseMetric(std::string_view s) {
    if (s == "magnitude") return Metric::Magnitude;
    if (s == "manhattan") return Metric::Manhattan;
    if (s == "octagonal") return Metric::Octagonal;
    return std::nullopt;
}

/// The length of v under metric m, px. Never negative.
template <class T>
UMIROPE_INLINE T length(Vec2<T> v, Metric m) {
    switch (m) {
    case Metric::Magnitude:
        return ScalarTraits<T>::hypot(v.x, v.y); // sqrt(x² + y²), never overflowing in Q16.16
    case Metric::Manhattan:
        return absOf(v.x) + absOf(v.y);
    case Metric::Octagonal: {
        const T ax = absOf(v.x);
        const T ay = absOf(v.y);
        const T hi = maxOf(ax, ay);
        const T lo = minOf(ax, ay);
        const T blend = hi * scalar<T>(29.0f / 32.0f) + lo * scalar<T>(61.0f / 128.0f);
        return maxOf(hi, blend);
    }
    }
    return T{};
}

/// v scaled so that length(result, m) == 1, or the zero vector when v is zero (so a rope end
/// sitting on its neighbour gets no direction rather than a NaN).
template <class T>
Vec2<T> normalizedOrZero(Vec2<T> v, Metric m) {
    const T len = length(v, m);
    if (!(T{} < len)) return Vec2<T>{};
    return {ScalarTraits<T>::divide(v.x, len), ScalarTraits<T>::divide(v.y, len)};
}

} // namespace umirope
