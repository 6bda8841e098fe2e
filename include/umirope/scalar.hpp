#pragma once
/// @file scalar.hpp
/// What the rope code needs of its scalar type, gathered in one traits struct so that float and
/// a fixed-point type run the same code. A new scalar specialises ScalarTraits.

#include <cmath>
#include <cstdint>
#include <limits>

#include "umirope/detail/exact_sign.hpp"
#include "umirope/limits.hpp"

namespace umirope {

/// Operations on scalar T that plain operators do not cover.
template <class T>
struct ScalarTraits;

template <>
struct ScalarTraits<float> {
    /// The type used for exact-as-possible geometric predicates (cross products of positions).
    using Wide = double;
    static constexpr const char* name = "float";
    /// The largest magnitude whose whole px a float holds exactly, px (limits.hpp's
    /// kCoordinateLimit): grid coordinates up to it are exact.
    static constexpr float largest = kCoordinateLimit;
    /// The longest set length a rope may have, px: the library's limit itself.
    static constexpr float maxLength = kCoordinateLimit;
    /// Above every value but itself: min(v, highest()) is v for every coordinate.
    static constexpr float highest() { return std::numeric_limits<float>::infinity(); }
    static constexpr float fromFloat(float v) { return v; }
    static constexpr float fromInt(int v) { return static_cast<float>(v); }
    static constexpr float toFloat(float v) { return v; }
    /// v as a double, exactly (host arithmetic that bounds a search, never a result).
    static constexpr double toDouble(float v) { return v; }
    static constexpr double toWide(float v) { return v; }
    static float sqrt(float v) { return std::sqrt(v); }
    /// sqrt(x² + y²) as written (not std::hypot, whose rounding differs): Metric::Magnitude.
    static float hypot(float x, float y) { return std::sqrt(x * x + y * y); }
    /// a·b / c, 0 for a zero divisor: divide(a * b, c).
    static float mulDiv(float a, float b, float c) { return divide(a * b, c); }
    static float floor(float v) { return std::floor(v); }
    /// floor(v) as an integer, clamped to ±2^40 so that huge values never overflow.
    static std::int64_t floorToInt(float v) {
        if (!(v > -1.0e12f)) return -(std::int64_t{1} << 40);
        if (!(v < 1.0e12f)) return std::int64_t{1} << 40;
        // Truncate, then step down for negative fractions: no libm call on the hot path.
        const auto i = static_cast<std::int64_t>(v);
        return static_cast<float>(i) > v ? i - 1 : i;
    }
    /// num / den for wide values with |num| <= |den|, den != 0: a parameter in [0, 1].
    static float ratio(double num, double den) { return static_cast<float>(num / den); }
    static bool isFinite(float v) { return std::isfinite(v); }
    /// Divides; returns 0 for a zero divisor instead of infinity so no non-finite value enters.
    static float divide(float num, float den) { return den == 0.0f ? 0.0f : num / den; }
    /// The next float after v toward +∞ (dir > 0) or −∞ (dir < 0): one ulp.
    static float stepUlp(float v, int dir) {
        return std::nextafter(v, dir > 0 ? std::numeric_limits<float>::infinity()
                                         : -std::numeric_limits<float>::infinity());
    }
    /// The exact sign (−1, 0, +1) of (a − b)(c − d) − (e − f)(g − h) (exact_sign.hpp): double
    /// alone could round it, so the rope's predicates take this instead of the Wide expression.
    static int exactSign(float a, float b, float c, float d, float e, float f, float g, float h) {
        return detail::exactSignFloat(a, b, c, d, e, f, g, h);
    }
};

/// |v| for any scalar.
template <class T>
constexpr T absOf(T v) {
    return v < T{} ? -v : v;
}
template <class T>
constexpr T minOf(T a, T b) {
    return b < a ? b : a;
}
template <class T>
constexpr T maxOf(T a, T b) {
    return a < b ? b : a;
}
template <class T>
constexpr T scalar(float v) {
    return ScalarTraits<T>::fromFloat(v);
}

} // namespace umirope
