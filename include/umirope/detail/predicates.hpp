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

#include "umirope/detail/dir.hpp"
#include "umirope/fixed.hpp"
#include "umirope/scalar.hpp"
#include "umirope/vec2.hpp"

namespace umirope::detail {

/// Exact sign of (a − b)(c − d) − (e − f)(g − h) for the rope's scalar T: the scalar's own
/// ScalarTraits<T>::exactSign when it has one (float: a filter, then an expansion), else the
/// expression computed in its wide type (Fixed: 128 bits, where it cannot round).
template <class T>
struct ExactSign {
    static int of(T a, T b, T c, T d, T e, T f, T g, T h) {
        using S = ScalarTraits<T>;
        if constexpr (requires { S::exactSign(a, b, c, d, e, f, g, h); }) {
            return S::exactSign(a, b, c, d, e, f, g, h);
        } else {
            using W = typename S::Wide;
            const W v = (S::toWide(a) - S::toWide(b)) * (S::toWide(c) - S::toWide(d)) -
                        (S::toWide(e) - S::toWide(f)) * (S::toWide(g) - S::toWide(h));
            return (W{} < v) ? 1 : ((v < W{}) ? -1 : 0);
        }
    }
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
