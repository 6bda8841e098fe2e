#pragma once
// Exact signs of the wrap's geometric predicates, on the coordinates the rope stores.
//
// Every decision of the wrap and of the end's collision is the sign of one expression,
//     (a − b)·(c − d) − (e − f)·(g − h),
// over stored coordinates (cross and dot products of differences of points). signOf() returns
// that sign exactly, with no epsilon:
//  - Q16.16 (Fixed) computes it in its 128-bit wide type, where it cannot round;
//  - float first evaluates it in double with a proven error bound and, when the bound does not
//    decide the sign (the points are collinear or within rounding of it), sums the eight exact
//    products of floats (48-bit significands fit a double's 53) as a floating-point expansion
//    (Shewchuk's two-sum), whose largest component carries the sign.

#include <cmath>
#include <cstdint>

#include "umirope/counted.hpp"
#include "umirope/fixed.hpp"
#include "umirope/scalar.hpp"
#include "umirope/vec2.hpp"

namespace umirope::detail {

/// The sign (−1, 0, +1) of the sum of n doubles, exactly: they are added into a nonoverlapping
/// expansion (each two-sum keeps the rounding error as a further component).
inline int exactSignOfSum(const double* terms, int n) {
    double e[8];
    int m = 0;
    for (int i = 0; i < n; ++i) {
        double q = terms[i];
        int k = 0;
        for (int j = 0; j < m; ++j) {
            const double x = q + e[j];
            const double bv = x - q;
            const double av = x - bv;
            const double err = (q - av) + (e[j] - bv);
            if (err != 0.0) e[k++] = err;
            q = x;
        }
        if (q != 0.0) e[k++] = q;
        m = k;
    }
    return m == 0 ? 0 : (e[m - 1] > 0.0 ? 1 : -1);
}

/// The sign of (a − b)(c − d) − (e − f)(g − h) for floats, exactly.
inline int exactSignFloat(float a, float b, float c, float d, float e, float f, float g, float h) {
    const double l = (double{a} - b) * (double{c} - d);
    const double r = (double{e} - f) * (double{g} - h);
    const double det = l - r;
    // Each difference and product rounds once (relative error u = 2^-53), the subtraction once:
    // |error| <= (3u + 16u²)(|l| + |r|) (Shewchuk's orient2d bound A). 4e-16 exceeds 3.33e-16.
    const double bound = 4.0e-16 * (std::fabs(l) + std::fabs(r));
    if (det > bound) return 1;
    if (det < -bound) return -1;
    // A product of two floats is exact in double; the expanded sum has eight such terms.
    const double t[8] = {double{a} * c, -(double{a} * d), -(double{b} * c), double{b} * d,
                         -(double{e} * g), double{e} * h, double{f} * g, -(double{f} * h)};
    return exactSignOfSum(t, 8);
}

/// Exact sign of (a − b)(c − d) − (e − f)(g − h) for the rope's scalar T.
template <class T>
struct ExactSign {
    // Fixed and Counted<Fixed>: the wide type is exact.
    static int of(T a, T b, T c, T d, T e, T f, T g, T h) {
        using S = ScalarTraits<T>;
        using W = typename S::Wide;
        const W v = (S::toWide(a) - S::toWide(b)) * (S::toWide(c) - S::toWide(d)) -
                    (S::toWide(e) - S::toWide(f)) * (S::toWide(g) - S::toWide(h));
        return (W{} < v) ? 1 : ((v < W{}) ? -1 : 0);
    }
};

template <>
struct ExactSign<float> {
    static int of(float a, float b, float c, float d, float e, float f, float g, float h) {
        return exactSignFloat(a, b, c, d, e, f, g, h);
    }
};

template <>
struct ExactSign<Counted<float>> {
    // Counted as the filter's work: four differences, two products, one subtraction.
    static int of(Counted<float> a, Counted<float> b, Counted<float> c, Counted<float> d, Counted<float> e,
                  Counted<float> f, Counted<float> g, Counted<float> h) {
        opCounts().wideAdd += 5;
        opCounts().wideMul += 2;
        return exactSignFloat(a.v, b.v, c.v, d.v, e.v, f.v, g.v, h.v);
    }
};

/// A direction: the vector to − from between two stored points (or exact constants).
template <class T>
struct Dir {
    Vec2<T> to{};
    Vec2<T> from{};
};

template <class T>
Dir<T> dirOf(Vec2<T> to, Vec2<T> from) {
    return Dir<T>{to, from};
}

/// The axis direction (sx, sy), each −1, 0 or 1.
template <class T>
Dir<T> axisDir(int sx, int sy) {
    using S = ScalarTraits<T>;
    return Dir<T>{{S::fromInt(sx), S::fromInt(sy)}, {S::fromInt(0), S::fromInt(0)}};
}

/// sign(cross(u, v)): +1 when v turns from u toward +y (x right, y down: clockwise on screen).
template <class T>
int crossSign(Dir<T> u, Dir<T> v) {
    return ExactSign<T>::of(u.to.x, u.from.x, v.to.y, v.from.y, u.to.y, u.from.y, v.to.x, v.from.x);
}

/// sign(dot(u, v)).
template <class T>
int dotSign(Dir<T> u, Dir<T> v) {
    // u·v = ux·vx − uy·(−vy): the second product with v's y difference reversed.
    return ExactSign<T>::of(u.to.x, u.from.x, v.to.x, v.from.x, u.to.y, u.from.y, v.from.y, v.to.y);
}

/// sign(cross(b − a, c − a)): +1 when a, b, c turn toward +y.
template <class T>
int orientSign(Vec2<T> a, Vec2<T> b, Vec2<T> c) {
    return crossSign(dirOf(b, a), dirOf(c, a));
}

/// True when u and v point the same way (parallel, not opposite, both nonzero).
template <class T>
bool sameDirection(Dir<T> u, Dir<T> v) {
    return crossSign(u, v) == 0 && dotSign(u, v) > 0;
}

/// True when w lies strictly inside the open cone swept from u to v (turning the short way,
/// under 180°). False when u and v are parallel.
template <class T>
bool strictlyBetween(Dir<T> u, Dir<T> v, Dir<T> w) {
    const int s = crossSign(u, v);
    return s != 0 && crossSign(u, w) == s && crossSign(w, v) == s;
}

/// Do two open cones (each under 180°, from u1 to v1 and from u2 to v2) share a direction?
/// Two open arcs of under half a turn meet exactly when the first-met boundary of one lies
/// strictly inside the other, or both start on the same ray (turning the same way).
template <class T>
bool openConesMeet(Dir<T> u1, Dir<T> v1, Dir<T> u2, Dir<T> v2) {
    const int s1 = crossSign(u1, v1), s2 = crossSign(u2, v2);
    if (s1 == 0 || s2 == 0) return false;
    // Start each cone where a counter-turning (+) sweep enters it.
    const Dir<T> a1 = s1 > 0 ? u1 : v1, b1 = s1 > 0 ? v1 : u1;
    const Dir<T> a2 = s2 > 0 ? u2 : v2, b2 = s2 > 0 ? v2 : u2;
    if (sameDirection(a1, a2)) return true;
    return strictlyBetween(a1, b1, a2) || strictlyBetween(a2, b2, a1);
}

} // namespace umirope::detail
