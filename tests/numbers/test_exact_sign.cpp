#include <cmath>
#include <cstdint>

#include <gmpxx.h>
#include <gtest/gtest.h>

#include "umirope/detail/exact_sign.hpp"
#include "umirope_tools/cave.hpp"

using umirope::detail::exactSignFloat;

namespace {
// The sign of (a − b)(c − d) − (e − f)(g − h) in GMP rationals: no code shared with the product.
int referenceSign(const float (&v)[8]) {
    mpq_class q[8];
    for (int i = 0; i < 8; ++i) q[i] = mpq_class(static_cast<double>(v[i]));
    const mpq_class det = (q[0] - q[1]) * (q[2] - q[3]) - (q[4] - q[5]) * (q[6] - q[7]);
    return sgn(det);
}

// A whole number in [lo, hi].
std::int64_t between(umirope::Random& r, std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(r.below(static_cast<std::uint64_t>(hi - lo + 1)));
}
} // namespace

TEST(ExactSign, CollinearWholePxPointsGiveZeroAndTheirNeighboursTheRightSign) {
    // Points on lines through grid vertices, near and at the 2^24 edge of whole px, and one ulp
    // off them (no longer whole, or above 2^24 and even only): the cases the double filter leaves
    // undecided, which the whole-px shortcut and the expansion must both settle exactly.
    umirope::Random r(20261220);
    int zeros = 0;
    for (int i = 0; i < 20000; ++i) {
        const std::int64_t span = i % 3 == 0 ? 16777216 : (i % 3 == 1 ? 4096 : 64);
        const std::int64_t px = between(r, -span, span), py = between(r, -span, span);
        const std::int64_t dx = between(r, -64, 64), dy = between(r, -64, 64);
        const std::int64_t k = between(r, -8, 8), m = between(r, -8, 8);
        // p, p + k·d and p + m·d are collinear; the sign is that of (q − p) × (s − p).
        float v[8] = {static_cast<float>(px + k * dx), static_cast<float>(px),          static_cast<float>(py + m * dy),
                      static_cast<float>(py),          static_cast<float>(py + k * dy), static_cast<float>(py),
                      static_cast<float>(px + m * dx), static_cast<float>(px)};
        const int nudge = i % 5;
        if (nudge > 0) v[nudge] = std::nextafter(v[nudge], nudge % 2 ? INFINITY : -INFINITY);
        const int want = referenceSign(v);
        zeros += want == 0;
        ASSERT_EQ(exactSignFloat(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]), want)
            << "case " << i << ": " << v[0] << " " << v[1] << " " << v[2] << " " << v[3] << " " << v[4] << " " << v[5]
            << " " << v[6] << " " << v[7];
    }
    EXPECT_GT(zeros, 1000); // the collinear cases were there to be decided
}

TEST(ExactSign, WholeValuesAbove2To24TakeTheExpansion) {
    // Whole floats from 2^24 to 2^30 (even, then multiples of 4 ...) are beyond the shortcut's
    // range, where products of differences pass 2^53: the answer must still be exact.
    umirope::Random r(20261220);
    for (int i = 0; i < 20000; ++i) {
        float v[8];
        for (float& x : v) {
            const std::int64_t shift = between(r, 0, 6);
            x = static_cast<float>(between(r, -(std::int64_t{1} << 24), std::int64_t{1} << 24) << shift);
        }
        // Make it nearly degenerate: the second product copies the first's factors, one off by a step.
        v[4] = v[0];
        v[5] = v[1];
        v[6] = v[2];
        v[7] = i % 2 ? v[3] : std::nextafter(v[3], INFINITY);
        ASSERT_EQ(exactSignFloat(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]), referenceSign(v)) << "case " << i;
    }
}
