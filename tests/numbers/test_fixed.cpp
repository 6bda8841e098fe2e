#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "umirope/bend_ring.hpp"
#include "umirope/fixed.hpp"
#include "umirope/metric.hpp"
#include "umirope/rope.hpp"
#include "umirope/world.hpp"
#include "umirope_tools/cave.hpp"
#include "umirope_tools/check.hpp"

using namespace umirope;

namespace {
using S = ScalarTraits<Fixed>;

// The arithmetic is constexpr: these are checked by the compiler.
static_assert(Fixed{3} + Fixed{4} == Fixed{7});
static_assert((Fixed{3} * Fixed::fromRaw(Fixed::kOneRaw / 2)).raw() == 3 * Fixed::kOneRaw / 2);
static_assert(Fixed{1} / Fixed{4} == Fixed::fromRaw(Fixed::kOneRaw / 4));
static_assert(fixedSqrt(Fixed{49}) == Fixed{7});
static_assert(S::floorToInt(Fixed::fromFloat(-0.5)) == -1);
static_assert(sizeof(Fixed) == 4);

struct OverflowCounter : ::testing::Test {
    void SetUp() override { resetFixedOverflowCount(); }
};
} // namespace

TEST(Fixed, FormatIsQ16Dot16) {
    EXPECT_EQ(Fixed{1}.raw(), 65536);
    EXPECT_EQ(Fixed::epsilon().toDouble(), 1.0 / 65536.0);
    EXPECT_EQ(Fixed::highest().toDouble(), 32768.0 - 1.0 / 65536.0);
    EXPECT_EQ(Fixed::lowest().toDouble(), -32768.0);
    EXPECT_EQ(Fixed::fromFloat(18.0 / 64.0).raw(), 18 * 1024); // the game's gravity is exact
}

TEST(Fixed, MultiplyRoundsToNearestAndMatchesExactProduct) {
    // Products of values with few bits are exact; others are within half a unit.
    for (int a = -300; a <= 300; a += 7)
        for (int b = -300; b <= 300; b += 11) {
            const Fixed x = Fixed::fromRaw(a * 4099), y = Fixed::fromRaw(b * 2053);
            const double exact = x.toDouble() * y.toDouble();
            EXPECT_LE(std::fabs((x * y).toDouble() - exact), 0.5 / 65536.0) << a << " " << b;
        }
    EXPECT_EQ(Fixed{-3} * Fixed{5}, Fixed{-15});
}

TEST(Fixed, DivideRoundsTowardMinusInfinity) {
    for (int a = -50; a <= 50; ++a)
        for (int b : {-7, -3, -1, 1, 2, 3, 8, 13}) {
            const Fixed q = Fixed::fromRaw(a * 1237) / Fixed{b};
            const double exact = Fixed::fromRaw(a * 1237).toDouble() / b;
            EXPECT_LE(q.toDouble(), exact);
            EXPECT_GT(q.toDouble() + 1.0 / 65536.0, exact);
        }
    EXPECT_EQ(Fixed{5} / Fixed{}, Fixed{}); // a zero divisor gives 0, like float's traits
}

TEST(Fixed, CellIndexOfNegativeCoordinateIsFloor) {
    // floor(x / tile) must be exact even just below a multiple of the tile size.
    const Fixed justBelow = Fixed::fromRaw(-8 * Fixed::kOneRaw - 1);
    EXPECT_EQ(S::floorToInt(S::divide(justBelow, Fixed{8})), -2);
    EXPECT_EQ(S::floorToInt(S::divide(Fixed{-8}, Fixed{8})), -1);
    EXPECT_EQ(S::floorToInt(S::divide(Fixed::fromRaw(8 * Fixed::kOneRaw - 1), Fixed{8})), 0);
}

TEST(Fixed, SqrtIsFloorOfTrueRoot) {
    for (int i = 1; i < 5000; i += 3) {
        const Fixed v = Fixed::fromRaw(i * 977);
        const double r = std::sqrt(v.toDouble());
        const double got = fixedSqrt(v).toDouble();
        EXPECT_LE(got, r + 1e-12);
        EXPECT_GT(got + 1.0 / 65536.0, r);
    }
    EXPECT_EQ(fixedSqrt(Fixed{-4}), Fixed{});
}

TEST_F(OverflowCounter, SaturatesAndReportsInsteadOfWrapping) {
    const Fixed big{30000};
    EXPECT_EQ(fixedOverflowCount(), 0u);
    EXPECT_EQ(big + big, Fixed::highest());
    EXPECT_EQ(fixedOverflowCount(), 1u);
    EXPECT_EQ(-big - big, Fixed::lowest());
    EXPECT_EQ(big * big, Fixed::highest());
    EXPECT_EQ(big * -big, Fixed::lowest());
    EXPECT_EQ(-Fixed::lowest(), Fixed::highest());
    EXPECT_EQ(big / Fixed::epsilon(), Fixed::highest());
    EXPECT_EQ(Fixed::fromFloat(1.0e9), Fixed::highest());
    EXPECT_EQ(Fixed::fromFloat(std::nan("")), Fixed{});
    EXPECT_EQ(Fixed{40000}, Fixed::highest());
    EXPECT_EQ(fixedOverflowCount(), 9u);
    // Saturated values count as non-finite, so the rope's API refuses them.
    EXPECT_FALSE(S::isFinite(big + big));
    EXPECT_TRUE(S::isFinite(big));
    resetFixedOverflowCount();
    EXPECT_EQ(fixedOverflowCount(), 0u);
}

TEST_F(OverflowCounter, InRangeArithmeticNeverReports) {
    Fixed acc{};
    for (int i = 0; i < 1000; ++i) acc = acc + Fixed::fromRaw(i * 31) * Fixed::fromFloat(0.75) - Fixed{1} / Fixed{3};
    EXPECT_EQ(fixedOverflowCount(), 0u);
}

TEST(Fixed, WideOrientationIsExactFor67BitProducts) {
    // Three nearly collinear points far apart: the 67-bit cross product is exact in FixedWide.
    const Vec2<Fixed> o{Fixed::fromRaw(-1000000000), Fixed::fromRaw(-999999999)};
    const Vec2<Fixed> p{Fixed::fromRaw(1000000001), Fixed::fromRaw(1000000002)};
    const Vec2<Fixed> q{Fixed::fromRaw(999999999), Fixed::fromRaw(1000000002)};
    auto w = [](Fixed v) { return S::toWide(v); };
    const FixedWide cross = (w(p.x) - w(o.x)) * (w(q.y) - w(o.y)) - (w(p.y) - w(o.y)) * (w(q.x) - w(o.x));
    // (2000000001)(2000000001) − (2000000001)(1999999999) = 2·2000000001, from products of
    // 4e18 that a double (53 bits) would round by hundreds.
    EXPECT_EQ(cross, FixedWide::of(4000000002));
    const double d = 2000000001.0 * 2000000001.0 - 2000000001.0 * 1999999999.0;
    EXPECT_NE(d, 4000000002.0);
}

TEST(Fixed, RatioIsInUnitInterval) {
    EXPECT_EQ(S::ratio(FixedWide{1}, FixedWide{4}), Fixed::fromFloat(0.25));
    EXPECT_EQ(S::ratio(FixedWide{-1}, FixedWide{-4}), Fixed::fromFloat(0.25));
    EXPECT_EQ(S::ratio(FixedWide{5}, FixedWide{4}), Fixed{1});
    EXPECT_EQ(S::ratio(FixedWide{-1}, FixedWide{4}), Fixed{});
    EXPECT_EQ(S::ratio(FixedWide{1}, FixedWide{}), Fixed{});
}

TEST(Fixed, MetricsMatchFloatWithinResolution) {
    for (Metric m : {Metric::Magnitude, Metric::Manhattan, Metric::Octagonal}) {
        const Vec2<float> vf{37.25f, -12.5f};
        const Vec2<Fixed> vx{Fixed::fromFloat(37.25), Fixed::fromFloat(-12.5)};
        EXPECT_NEAR(length(vx, m).toFloat(), length(vf, m), 4.0f / 65536.0f) << metricName(m);
    }
}

TEST(Fixed, RopeHangsLikeTheFloatRope) {
    // The same pendulum in both scalars: a locked top and a free end released sideways.
    auto run = [](auto zero) {
        using T = decltype(zero);
        using TS = ScalarTraits<T>;
        RopeDef<T> def{.endA = {TS::fromInt(100), TS::fromInt(20)},
                       .endB = {TS::fromInt(160), TS::fromInt(20)},
                       .length = TS::fromInt(60),
                       .kindA = EndKind::Hooked};
        auto world = BasicWorld<T>::create(WorldDef<T>{}).value();
        const RopeId id = world.createRope(def).value();
        std::vector<float> xs;
        for (int f = 0; f < 240; ++f) {
            world.step();
            xs.push_back(TS::toFloat(world.rope(id).endB().position.x));
        }
        return std::pair{xs, TS::toFloat(world.rope(id).currentLength())};
    };
    resetFixedOverflowCount();
    const auto [xf, lenF] = run(0.0f);
    const auto [xx, lenX] = run(Fixed{});
    EXPECT_EQ(fixedOverflowCount(), 0u);
    EXPECT_NEAR(lenX, 60.0f, 0.01f);
    EXPECT_NEAR(lenF, 60.0f, 0.01f);
    // The swing follows the float swing closely for the first second (rounding grows after).
    for (int f = 0; f < 60; ++f) EXPECT_NEAR(xx[f], xf[f], 0.05f) << "frame " << f;
}

TEST(Fixed, RetroRopeKeepsWrapInvariantsOnRandomCavesAndRetracesExactly) {
    // The wrap property test of float (test_wrap_property.cpp) run on the retro configuration:
    // Q16.16 and a 16-bend ring, random caves, random unobstructed moves of 0.5 to 40 px, the
    // independent checker after every move, then the path retraced back to a straight rope.
    auto fx = [](Vec2<float> v) { return Vec2<Fixed>{Fixed::fromFloat(v.x), Fixed::fromFloat(v.y)}; };
    auto dbl = [](Vec2<Fixed> v) { return Vec2<double>{v.x.toDouble(), v.y.toDouble()}; };
    std::int64_t checked = 0;
    int heldWalks = 0;
    resetFixedOverflowCount();
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
        CaveDef cd;
        cd.width = 40;
        cd.height = 30;
        cd.density = 0.40;
        cd.smoothing = 2;
        const TileMap map = randomCave(seed, cd).value();
        Random rng(seed * 7919 + 1);
        auto freePoint = [&]() {
            for (int tries = 0; tries < 100000; ++tries) {
                const Vec2<Fixed> p =
                    fx({static_cast<float>(rng.uniform(0, 320)), static_cast<float>(rng.uniform(0, 240))});
                if (!pointInSolid(map, dbl(p), -0.5)) return p;
            }
            return Vec2<Fixed>{};
        };
        Vec2<Fixed> a{}, b{};
        for (int tries = 0;; ++tries) {
            ASSERT_LT(tries, 10000);
            a = freePoint();
            b = freePoint();
            if (!segmentCrossesSolid(map, dbl(a), dbl(b), 0.0) && Fixed{1} < length(b - a, Metric::Manhattan)) break;
        }
        RopeDef<Fixed> def;
        def.endA = a;
        def.endB = b;
        def.kindA = def.kindB = EndKind::Hooked;
        def.length = Fixed{1000};
        def.metric = Metric::Manhattan;
        def.divide = Divide::Table;
        RetroRope rope = RetroRope::create(def, &map).value();
        std::vector<Vec2<Fixed>> path{b};
        std::vector<std::vector<Vec2<Fixed>>> bends{{}};
        auto bendPoints = [&]() {
            std::vector<Vec2<Fixed>> out;
            for (std::size_t i = 0; i < rope.bends().size(); ++i) out.push_back(rope.bends()[i].point);
            return out;
        };
        const double speedMax = rng.uniform(0.5, 40.0);
        double heading = rng.uniform(0, 6.283185307179586);
        for (int f = 0; f < 120; ++f) {
            const Vec2<Fixed> here = rope.endB().position;
            Vec2<Fixed> target{};
            bool found = false;
            for (int tries = 0; tries < 64 && !found; ++tries) {
                const double speed = rng.uniform(0.5, speedMax);
                heading += rng.uniform(-0.6, 0.6) + (tries > 8 ? rng.uniform(0, 6.283185307179586) : 0.0);
                target = fx({static_cast<float>(here.x.toDouble() + speed * std::cos(heading)),
                             static_cast<float>(here.y.toDouble() + speed * std::sin(heading))});
                found = !segmentCrossesSolid(map, dbl(here), dbl(target), 0.0) &&
                        !pointInSolid(map, dbl(target), 0.0) && Fixed{} < target.x && Fixed{} < target.y;
            }
            if (!found) break;
            const std::uint64_t overflowsBefore = rope.stats().bendOverflows;
            const auto moved = rope.driveEnd(RopeEnd::B, target, &map);
            ASSERT_TRUE(moved.ok());
            if (rope.stats().bendOverflows > overflowsBefore) {
                // The walk wound more than 16 bends: the end is held back, the rope still valid.
                // The path can no longer be retraced exactly, so this seed's walk ends here.
                ASSERT_EQ(rope.bends().size(), kRetroBends);
                ASSERT_FALSE(moved.value() == target);
                ASSERT_TRUE(checkRope(map, rope).empty()) << "held back, seed " << seed << " frame " << f;
                ++heldWalks;
                break;
            }
            ASSERT_EQ(moved.value(), target)
                << "an unobstructed move was blocked, seed " << seed << " frame " << f << ": from ("
                << here.x.toDouble() << ", " << here.y.toDouble() << ") to (" << target.x.toDouble() << ", "
                << target.y.toDouble() << "), stopped at (" << moved.value().x.toDouble() << ", "
                << moved.value().y.toDouble() << "); bends " << rope.bends().size() << ", overflows "
                << rope.stats().bendOverflows << ", blocks " << rope.stats().endBlocks;
            ASSERT_TRUE(checkRope(map, rope).empty()) << "seed " << seed << " frame " << f;
            path.push_back(target);
            bends.push_back(bendPoints());
            ++checked;
        }
        if (rope.stats().bendOverflows > 0) continue;
        for (std::size_t k = path.size() - 1; k > 0; --k) {
            ASSERT_TRUE(rope.driveEnd(RopeEnd::B, path[k - 1], &map).ok());
            ASSERT_TRUE(checkRope(map, rope).empty()) << "retrace, seed " << seed << " step " << k;
            ASSERT_EQ(bendPoints(), bends[k - 1]) << "retrace differs, seed " << seed << " at frame " << k - 1;
            ++checked;
        }
        EXPECT_TRUE(rope.bends().empty()) << "seed " << seed;
    }
    EXPECT_GT(checked, 10000);
    EXPECT_LT(heldWalks, 10); // most walks fit in 16 bends and are retraced
    EXPECT_EQ(fixedOverflowCount(), 0u);
}

// ---------------------------------------------------------------------------------------------
// hypot and mulDiv: lengths and mass shares past 181 px (wrap/test_fixed_rope.cpp's ropes)

namespace {
// A raw Q16.16 value uniform in [−px, px] px.
Fixed::Raw rawWithin(Random& random, std::int64_t px) {
    const std::int64_t span = px << Fixed::kFractionBits;
    return static_cast<Fixed::Raw>(static_cast<std::int64_t>(random.below(static_cast<std::uint64_t>(2 * span + 1))) -
                                   span);
}
} // namespace

static_assert(fixedHypot(Fixed{3}, Fixed{4}) == Fixed{5});
static_assert(fixedHypot(Fixed{300}, Fixed{-400}) == Fixed{500}); // squares far past 32768 px²
static_assert(fixedHypot(Fixed{}, Fixed{}) == Fixed{});

TEST(Fixed, HypotIsSqrtOfTheSquaresToTheBitWhileTheyFit) {
    // The goldens of every Q16.16 rope under 181 px depend on this: the same bits as before.
    Random random(7);
    resetFixedOverflowCount();
    int compared = 0;
    for (int i = 0; i < 200000; ++i) {
        const Fixed x = Fixed::fromRaw(rawWithin(random, 181)),
                    y = Fixed::fromRaw(rawWithin(random, 181) / (1 + i % 4));
        const double sum = x.toDouble() * x.toDouble() + y.toDouble() * y.toDouble();
        if (!(sum < 32767.0)) continue;
        ASSERT_EQ(fixedHypot(x, y), fixedSqrt(x * x + y * y)) << x.toDouble() << ", " << y.toDouble();
        ++compared;
    }
    EXPECT_GT(compared, 100000);
    EXPECT_EQ(fixedOverflowCount(), 0u);
}

TEST(Fixed, HypotIsExactToOneUnitUpToItsRange) {
    // Rounded down (as sqrt is), and each square rounded to 2^-16 px²: 1 raw unit and a hair.
    Random random(11);
    resetFixedOverflowCount();
    for (int i = 0; i < 200000; ++i) {
        const Fixed x = Fixed::fromRaw(rawWithin(random, 16384)), y = Fixed::fromRaw(rawWithin(random, 16384));
        const long double xr = x.raw(), yr = y.raw();
        const long double want = std::sqrt(xr * xr + yr * yr); // raw units of the true length
        ASSERT_NEAR(static_cast<long double>(fixedHypot(x, y).raw()), want, 1.001L)
            << x.toDouble() << ", " << y.toDouble();
    }
    EXPECT_EQ(fixedOverflowCount(), 0u);
    // Only a length that Q16.16 cannot hold saturates, and it is reported.
    EXPECT_EQ(fixedHypot(Fixed{32767}, Fixed{32767}), Fixed::highest());
    EXPECT_EQ(fixedOverflowCount(), 1u);
    resetFixedOverflowCount();
}

TEST(Fixed, MulDivKeepsTheProductThatWouldSaturate) {
    Random random(13);
    resetFixedOverflowCount();
    for (int i = 0; i < 100000; ++i) { // where a·b fits, divide(a·b, c) to the bit
        const Fixed a = Fixed::fromRaw(rawWithin(random, 100)), b = Fixed::fromRaw(rawWithin(random, 100) / 4);
        const Fixed c = Fixed::fromRaw(static_cast<Fixed::Raw>(random.below(300u << 16)) + 1);
        if (!(std::fabs(a.toDouble() * b.toDouble()) < 32767.0) ||
            std::fabs(a.toDouble() * b.toDouble() / c.toDouble()) > 32767.0)
            continue;
        ASSERT_EQ(S::mulDiv(a, b, c), S::divide(a * b, c))
            << a.toDouble() << " " << b.toDouble() << " " << c.toDouble();
    }
    EXPECT_EQ(fixedOverflowCount(), 0u);
    // A 400 px correction shared 100 : 1 (inverse masses): 400·100 does not fit Q16.16.
    EXPECT_NEAR(S::mulDiv(Fixed{400}, Fixed{100}, Fixed{101}).toDouble(), 40000.0 / 101.0, 1.0 / 65536.0);
    EXPECT_NEAR(S::mulDiv(Fixed{-400}, Fixed{100}, Fixed{101}).toDouble(), -40000.0 / 101.0, 1.0 / 65536.0);
    EXPECT_EQ(fixedOverflowCount(), 0u);
    EXPECT_EQ(S::mulDiv(Fixed{1}, Fixed{1}, Fixed{}), Fixed{});
}
