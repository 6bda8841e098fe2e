#pragma once
/// @file exact_sign.hpp
/// The exact sign of (a − b)(c − d) − (e − f)(g − h) for floats, with no epsilon: the expression
/// is first evaluated in double with a proven error bound and, when the bound does not decide the
/// sign (the points are collinear or within rounding of it), the eight exact products of floats
/// (48-bit significands fit a double's 53) are summed as a floating-point expansion (Shewchuk's
/// two-sum), whose largest component carries the sign. ScalarTraits<float>::exactSign calls it;
/// the rope's predicates (detail/predicates.hpp) use a scalar's exactSign when it has one.

#include <cmath>

#include "umirope/detail/inline.hpp"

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

/// The sign of l − r, where l and r are products of two differences of floats each taken in
/// double, when rounding cannot have changed it; 0 when it might have (undecided). Each
/// difference and product rounds once (relative error u = 2^-53), the subtraction once:
/// |error| <= (3u + 16u²)(|l| + |r|) (Shewchuk's orient2d bound A). 4e-16 exceeds 3.33e-16.
inline int filteredSign(double l, double r) {
    const double det = l - r, bound = 4.0e-16 * (std::fabs(l) + std::fabs(r));
    return det > bound ? 1 : (det < -bound ? -1 : 0);
}

/// The sign of (a − b)(c − d) − (e − f)(g − h) for floats, exactly, summed as an expansion: the
/// rare case the filter leaves undecided, kept out of line so that the filter inlines.
UMIROPE_NOINLINE inline int exactSignFloatExpanded(float a, float b, float c, float d, float e, float f, float g,
                                                   float h) {
    // Whole px under 2^24 (grid corners, bends, compass rays): the differences are whole numbers
    // under 2^25, their products under 2^50 and the determinant under 2^51, all exact in double.
    auto whole = [](float v) { return std::fabs(v) <= 16777216.0f && v == static_cast<float>(static_cast<int>(v)); };
    if (whole(a) && whole(b) && whole(c) && whole(d) && whole(e) && whole(f) && whole(g) && whole(h)) {
        const double det = (double{a} - b) * (double{c} - d) - (double{e} - f) * (double{g} - h);
        return det > 0 ? 1 : (det < 0 ? -1 : 0);
    }
    // A product of two floats is exact in double; the expanded sum has eight such terms.
    const double t[8] = {double{a} * c,    -(double{a} * d), -(double{b} * c), double{b} * d,
                         -(double{e} * g), double{e} * h,    double{f} * g,    -(double{f} * h)};
    return exactSignOfSum(t, 8);
}

/// The sign of (a − b)(c − d) − (e − f)(g − h) for floats, exactly.
inline int exactSignFloat(float a, float b, float c, float d, float e, float f, float g, float h) {
    const int filtered = filteredSign((double{a} - b) * (double{c} - d), (double{e} - f) * (double{g} - h));
    return filtered != 0 ? filtered : exactSignFloatExpanded(a, b, c, d, e, f, g, h);
}

} // namespace umirope::detail
