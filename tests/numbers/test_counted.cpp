#include <cmath>

#include <gtest/gtest.h>

#include "umirope/fixed.hpp"
#include "umirope/rope.hpp"
#include "umirope_tools/cave.hpp"
#include "umirope_tools/counted.hpp"
#include "umirope_tools/hash.hpp"

using namespace umirope;

namespace {
template <class S>
OpCounts solveCost(Metric m, Divide d, bool lockedA, int inverseMassB = 1) {
    using T = Counted<S>;
    using TS = ScalarTraits<T>;
    RopeDef<T> def{.endA = {TS::fromInt(100), TS::fromInt(40)},
                   .endB = {TS::fromInt(148), TS::fromInt(76)},
                   .length = TS::fromInt(50),
                   .metric = m,
                   .kindA = lockedA ? EndKind::Hooked : EndKind::Free,
                   .inverseMassB = TS::fromInt(inverseMassB),
                   .divide = d};
    auto rope = BasicRope<T>::create(def).value();
    const OpCounts before = opCounts();
    rope.solve(StepContext<T>{});
    return opCounts() - before;
}
} // namespace

TEST(Counted, CountsEachKindOfOperation) {
    using C = Counted<float>;
    using TS = ScalarTraits<C>;
    const OpCounts before = opCounts();
    const C a{3}, b{4};
    const C r = TS::sqrt(a * a + b * b) - TS::divide(a, a) - TS::divide(a, C{2});
    (void)tableReciprocal(r);
    const OpCounts d = opCounts() - before;
    EXPECT_EQ(d.mul, 2u);
    EXPECT_EQ(d.add, 3u);
    EXPECT_EQ(d.sqrt, 1u);
    EXPECT_EQ(d.div, 1u);
    EXPECT_EQ(d.divPow2, 1u); // 3 / 2: a division by a power of two
    EXPECT_EQ(d.lookup, 1u);
    EXPECT_FLOAT_EQ(r.v, 2.5f);
}

// A factor under 1 in magnitude is a Q16.16 value of 16 magnitude bits: its product is 16 × 32
// bits on a 65816, which `umirope budget` costs as such. 1 itself has 17.
TEST(Counted, AProductWithAFactorUnderOneIsCountedShort) {
    using C = Counted<Fixed>;
    using TS = ScalarTraits<C>;
    auto shortOf = [](C a, C b) {
        const OpCounts before = opCounts();
        (void)(a * b);
        const OpCounts d = opCounts() - before;
        EXPECT_EQ(d.mul, 1u);
        return d.shortMul;
    };
    EXPECT_EQ(shortOf(TS::fromFloat(0.5f), TS::fromInt(300)), 1u);
    EXPECT_EQ(shortOf(TS::fromInt(-300), TS::fromFloat(-0.99998f)), 1u);
    EXPECT_EQ(shortOf(TS::fromInt(2), TS::fromInt(300)), 0u);
    EXPECT_EQ(shortOf(TS::fromInt(1), TS::fromInt(7)), 0u);
    EXPECT_EQ(shortOf(TS::fromInt(-1), TS::fromInt(7)), 0u);
    // The solve's products: each end's direction (its offset times a table mantissa's
    // reciprocal, under 1 unless the length is a power of two) and the direction times the share
    // (a Manhattan direction's components are under 1 off the axes).
    const OpCounts c = solveCost<Fixed>(Metric::Manhattan, Divide::Table, false);
    EXPECT_EQ(c.shortMul, c.mul);
}

TEST(Counted, ManhattanWithTableCostsFourMultipliesAndNoDivisionPerFreeEnd) {
    // The seed's claim: "5 multiplications plus a bunch of adds/subtracts/shifts, per side". With
    // equal masses each end's share is 1/2, a shift: 4 per side.
    for (bool fixed : {false, true}) {
        const OpCounts c = fixed ? solveCost<Fixed>(Metric::Manhattan, Divide::Table, false)
                                 : solveCost<float>(Metric::Manhattan, Divide::Table, false);
        EXPECT_EQ(c.mul, 8u);
        EXPECT_EQ(c.div, 0u);
        EXPECT_EQ(c.divPow2, 0u);
        EXPECT_EQ(c.sqrt, 0u);
        EXPECT_EQ(c.lookup, 2u);
    }
    // Masses 1 : 2 give shares 2/3 and 1/3, no power of two: the seed's 5 per side.
    const OpCounts unequal = solveCost<Fixed>(Metric::Manhattan, Divide::Table, false, 2);
    EXPECT_EQ(unequal.mul, 10u);
    EXPECT_EQ(unequal.div, 0u);
    // One end locked: no mass share to apply, so 4 multiplications for the free end.
    const OpCounts locked = solveCost<Fixed>(Metric::Manhattan, Divide::Table, true);
    EXPECT_EQ(locked.mul, 4u);
    EXPECT_EQ(locked.div, 0u);
    EXPECT_EQ(locked.lookup, 1u);
}

TEST(Counted, AShareThatIsAPowerOfTwoShiftsToTheMultiplicationsBits) {
    // timesShare must give v * share to the bit, or the table's ropes would change.
    EXPECT_EQ(shareExponent(Fixed::fromRaw(1 << 15)), -1);
    EXPECT_EQ(shareExponent(Fixed{1}), 0);
    EXPECT_EQ(shareExponent(0.25f), -2);
    EXPECT_EQ(shareExponent(Fixed::fromRaw((1 << 15) + 1)), kNotAPowerOfTwo);
    EXPECT_EQ(shareExponent(1.0f / 3.0f), kNotAPowerOfTwo);
    EXPECT_EQ(shareExponent(0.0f), kNotAPowerOfTwo);
    EXPECT_EQ(shareExponent(2.0f), kNotAPowerOfTwo);
    Random rng(12345);
    for (int i = 0; i < 20000; ++i) {
        const auto h = static_cast<std::uint32_t>(rng.next());
        const Fixed v = Fixed::fromRaw(static_cast<std::int32_t>(h));
        const float f = std::ldexp(static_cast<float>(static_cast<std::int32_t>(h)), -20 + i % 40);
        for (int k = 0; k <= 8; ++k) {
            const Fixed fs = Fixed::fromRaw(Fixed::kOneRaw >> k);
            ASSERT_EQ(timesShare(v, fs, shareExponent(fs)).raw(), (v * fs).raw()) << v.raw() << " k " << k;
            const float s = std::ldexp(1.0f, -k);
            ASSERT_EQ(timesShare(f, s, shareExponent(s)), f * s) << f << " k " << k;
        }
    }
}

TEST(Counted, ExactDivisionCostsThreeDivisionsPerFreeEnd) {
    // Two for the normalisation (x / len, y / len) and one for the mass share, which with equal
    // masses divides by 2 (counted apart: a shift on the 65816).
    const OpCounts c = solveCost<float>(Metric::Manhattan, Divide::Exact, false);
    EXPECT_EQ(c.div, 4u);
    EXPECT_EQ(c.divPow2, 2u);
    EXPECT_EQ(c.mul, 6u);
    EXPECT_EQ(c.lookup, 0u);
    const OpCounts m = solveCost<float>(Metric::Magnitude, Divide::Exact, false);
    EXPECT_EQ(m.sqrt, 1u); // the one segment's length, shared by both ends
}

TEST(Counted, CountingDoesNotChangeTheResult) {
    // The same rope in Fixed and in Counted<Fixed> ends in the same bits.
    RopeDef<Fixed> def{.endA = {Fixed{100}, Fixed{40}},
                       .endB = {Fixed{40}, Fixed{40}},
                       .length = Fixed{60},
                       .metric = Metric::Octagonal,
                       .kindA = EndKind::Hooked,
                       .divide = Divide::Table};
    RopeDef<Counted<Fixed>> cdef;
    auto c = [](Vec2<Fixed> v) { return Vec2<Counted<Fixed>>{Counted<Fixed>::of(v.x), Counted<Fixed>::of(v.y)}; };
    cdef.endA = c(def.endA);
    cdef.endB = c(def.endB);
    cdef.length = Counted<Fixed>::of(def.length);
    cdef.kindA = EndKind::Hooked;
    cdef.metric = def.metric;
    cdef.divide = def.divide;
    auto plain = BasicRope<Fixed>::create(def).value();
    auto counted = BasicRope<Counted<Fixed>>::create(cdef).value();
    const Vec2<Fixed> g{Fixed{}, Fixed::fromFloat(18.0 / 64.0)};
    for (int f = 0; f < 500; ++f) {
        plain.step(StepContext<Fixed>{g, nullptr});
        counted.step(StepContext<Counted<Fixed>>{c(g), nullptr});
    }
    EXPECT_EQ(counted.endB().position.x.v, plain.endB().position.x);
    EXPECT_EQ(counted.endB().position.y.v, plain.endB().position.y);
}
