#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "umirope/reciprocal.hpp"
#include "umirope/rope.hpp"

using namespace umirope;

TEST(ReciprocalTable, HasTheDocumentedSizeAndEntries) {
    EXPECT_EQ(kReciprocalTable.size(), 513u);
    EXPECT_EQ(reciprocalEntry(512), 65536u);                                      // 1/1
    EXPECT_EQ(reciprocalEntry(1024), 32768u);                                     // 1/2
    EXPECT_EQ(reciprocalEntry(768), 43691u);                                      // 2/3 rounded
    for (int i = 513; i <= 1024; ++i) EXPECT_LT(reciprocalEntry(i), 65536u) << i; // 16-bit words
}

TEST(ReciprocalTable, WorstErrorIsTheDocumentedBound) {
    // Each entry serves mantissas m in [(i − 1/2)/512, (i + 1/2)/512); the error |entry·m − 1| is
    // largest at an end of that interval. Checked exactly, in double, over all 513 entries.
    double worst = 0.0;
    for (int i = 512; i <= 1024; ++i) {
        const double r = reciprocalEntry(i) / 65536.0;
        const double lo = std::max(1.0, (i - 0.5) / 512.0), hi = std::min(2.0, (i + 0.5) / 512.0);
        worst = std::max({worst, std::fabs(r * lo - 1.0), std::fabs(r * hi - 1.0)});
    }
    EXPECT_LE(worst, kReciprocalMaxError);
    EXPECT_GT(worst, 0.95 * kReciprocalMaxError); // the bound is tight, not a loose guess
}

TEST(ReciprocalTable, FloatAndFixedReciprocalsAgreeWithDivision) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> logLen(-6.0f, 13.0f); // 1/64 px to 8192 px
    for (int k = 0; k < 20000; ++k) {
        const float len = std::exp2(logLen(rng));
        const float rf = tableReciprocal(len);
        EXPECT_LE(std::fabs(rf * len - 1.0f), kReciprocalMaxError + 1e-6f) << len;
        const Fixed lx = Fixed::fromFloat(len);
        if (lx.raw() < 64) continue; // below 1/1024 px the input itself is too coarse
        const Fixed rx = tableReciprocal(lx);
        // Fixed adds its resolution: the result is rounded to 1/65536.
        const double exact = 1.0 / lx.toDouble();
        EXPECT_LE(std::fabs(rx.toDouble() - exact), kReciprocalMaxError * exact + 1.0 / 65536.0) << len;
    }
}

TEST(ReciprocalTable, NormalizingByTableGivesUnitLengthWithoutDivision) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> coord(-300.0f, 300.0f);
    for (Metric m : {Metric::Magnitude, Metric::Manhattan, Metric::Octagonal})
        for (int k = 0; k < 5000; ++k) {
            const Vec2<float> v{coord(rng), coord(rng)};
            const Vec2<float> exact = normalizedOrZero(v, m, Divide::Exact);
            const Vec2<float> table = normalizedOrZero(v, m, Divide::Table);
            EXPECT_NEAR(length(table, m), 1.0f, kReciprocalMaxError + 1e-6f) << metricName(m);
            // Same direction: the table only scales.
            EXPECT_NEAR(cross(exact, table), 0.0f, 1e-5f);
            // Q16.16 squares overflow above 181 px (x² + y² > 32768), so Fixed is checked on a
            // vector scaled into that range; it must not overflow.
            const Vec2<Fixed> vx{Fixed::fromFloat(v.x * 0.4f), Fixed::fromFloat(v.y * 0.4f)};
            resetFixedOverflowCount();
            const Vec2<Fixed> tx = normalizedOrZero(vx, m, Divide::Table);
            EXPECT_NEAR(length(tx, m).toFloat(), 1.0f, kReciprocalMaxError + 8.0f / 65536.0f) << metricName(m);
            EXPECT_EQ(fixedOverflowCount(), 0u);
        }
    EXPECT_EQ(normalizedOrZero(Vec2<float>{}, Metric::Manhattan, Divide::Table), (Vec2<float>{}));
    EXPECT_EQ(normalizedOrZero(Vec2<Fixed>{}, Metric::Manhattan, Divide::Table), (Vec2<Fixed>{}));
}

TEST(ReciprocalTable, RopeWithTableHoldsItsLengthLikeExactDivision) {
    for (Divide d : {Divide::Exact, Divide::Table}) {
        RopeDef<Fixed> def{.endA = {Fixed{0}, Fixed{0}},
                           .endB = {Fixed{70}, Fixed{-10}},
                           .length = Fixed{50},
                           .metric = Metric::Manhattan,
                           .divide = d};
        auto rope = BasicRope<Fixed>::create(def).value();
        EXPECT_EQ(rope.divide(), d);
        const StepContext<Fixed> ctx{{Fixed{}, Fixed::fromFloat(18.0 / 64.0)}, nullptr};
        for (int f = 0; f < 300; ++f) rope.step(ctx);
        EXPECT_NEAR(rope.currentLength().toFloat(), 50.0f, 0.05f) << divideName(d);
    }
}

TEST(ReciprocalTable, DivideNamesRoundTrip) {
    for (Divide d : {Divide::Exact, Divide::Table}) EXPECT_EQ(parseDivide(divideName(d)), d);
    EXPECT_FALSE(parseDivide("fast").has_value());
}

TEST(ReciprocalTable, BadLengthsGiveZeroOrAClampedEntryNeverAStrayRead) {
    // The solver never passes these; a corrupted state must still not read outside the table.
    EXPECT_EQ(reciprocalEntry(-2147483647), reciprocalEntry(512));
    EXPECT_EQ(reciprocalEntry(2147483647), reciprocalEntry(1024));
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (float len : {inf, -inf, nan, 0.0f, -1.0f}) {
        const Vec2<float> n = normalizedByLength(Vec2<float>{3.0f, 4.0f}, len, Divide::Table);
        EXPECT_EQ(n.x, 0.0f) << len;
        EXPECT_EQ(n.y, 0.0f) << len;
    }
    EXPECT_EQ(TableOps<float>::lookup(inf), TableOps<float>::lookup(2.0f));
    EXPECT_EQ(TableOps<float>::lookup(nan), TableOps<float>::lookup(1.0f));
}
