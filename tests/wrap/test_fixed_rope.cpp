// FixedRope: a Q16.16 rope keeps its set length as the float one does, at every length the
// library accepts. A Q16.16 square saturates past 181 px, and Metric::Magnitude once measured
// every longer segment as sqrt(32768) = 181.02 px: a 200 px rod then pushed its free end out of
// the range (y 32768 px by frame 17). Lengths are checked here in double from the positions,
// independent of the rope's own length code.
//
// Sections: helpers · the hanging rope · the sweep over lengths and starts · mass shares · the
// length limit. Fixed's hypot and mulDiv themselves are tested in numbers/test_fixed.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "support/scenes.hpp"
#include "umirope/fixed.hpp"
#include "umirope/limits.hpp"
#include "umirope/reciprocal.hpp"
#include "umirope/world.hpp"
#include "umirope_tools/cave.hpp"

using namespace umirope;
using umirope::testing::at;

namespace {

// The length of (x, y) under metric m, in double (metric.hpp's formulas, not its code).
double metricLength(double x, double y, Metric m) {
    x = std::fabs(x);
    y = std::fabs(y);
    if (m == Metric::Magnitude) return std::hypot(x, y);
    if (m == Metric::Manhattan) return x + y;
    const double hi = std::max(x, y), lo = std::min(x, y);
    return std::max(hi, hi * 29.0 / 32.0 + lo * 61.0 / 128.0);
}

// How far end B is from end A (no bends here) under the rope's own metric, px.
template <class T>
double measuredLength(const BasicRope<T>& r) {
    using S = ScalarTraits<T>;
    const Vec2<T> a = r.endA().position, b = r.endB().position;
    return metricLength(S::toDouble(b.x) - S::toDouble(a.x), S::toDouble(b.y) - S::toDouble(a.y), r.metric());
}

std::string describe(Metric m, Divide d, RopeMode mode) {
    return std::string(metricName(m)) + ", " + std::string(divideName(d)) + ", " +
           (mode == RopeMode::Rod ? "rod" : "rope");
}

// The most a settled free end may lie beyond the set length, px: Q16.16's rounding and a little
// of the table's error (a rope hanging nearly still).
double settledSlack(float length) { return 1.0 / 64.0 + static_cast<double>(length) / 65536.0; }

// The most an end may lie beyond the set length after a frame, px. The solve corrects by c, at
// most the error before the frame plus the frame's motion v + g measured in the metric; a
// direction of relative error eps leaves eps·c of it (the reciprocal table's 0.0992 %, a
// division's rounding well under 2^-14), and positions round by under 1/64 px.
double frameSlack(double errorBefore, double motion, Divide d) {
    const double eps = (d == Divide::Table ? kReciprocalMaxError : 0.0) + 1.0 / 16384.0;
    return 1.0 / 64.0 + eps * (std::fabs(errorBefore) + motion);
}

} // namespace

// ---------------------------------------------------------------------------------------------
// The hanging rope of test_box_continuity.cpp, without its box

namespace {

// A locked at (256, 64), B free at start, length 200, Umihara Kawase's gravity, in a 200 × 64
// tile map; B's metric distance from A after each of 600 frames, and B itself.
template <class T>
struct Hanging {
    BasicWorld<T> w = BasicWorld<T>::create(WorldDef<T>{}, TileMap::create(200, 64).value()).value();
    RopeId id{};
    Hanging(Vec2<float> start, Metric m, Divide d) {
        RopeDef<T> def;
        def.endA = at<T>(256, 64);
        def.endB = at<T>(start.x, start.y);
        def.length = ScalarTraits<T>::fromInt(200);
        def.kindA = EndKind::Hooked;
        def.metric = m;
        def.divide = d;
        id = w.createRope(def).value();
    }
    Vec2<double> b() const {
        const Vec2<T> p = w.rope(id).endB().position;
        return {ScalarTraits<T>::toDouble(p.x), ScalarTraits<T>::toDouble(p.y)};
    }
};

} // namespace

TEST(FixedRope, HangsWithinItsLength) {
    for (const Metric m : {Metric::Magnitude, Metric::Manhattan}) {
        for (const Divide d : {Divide::Exact, Divide::Table}) {
            const std::string what = describe(m, d, RopeMode::Rod);
            resetFixedOverflowCount();
            Hanging<Fixed> fixed({256, 264}, m, d);
            for (int f = 1; f <= 600; ++f) {
                fixed.w.step();
                ASSERT_TRUE(fixed.w.contains(fixed.id)) << what << ", frame " << f;
                ASSERT_LE(measuredLength(fixed.w.rope(fixed.id)), 200.0 + settledSlack(200)) << what << ", frame " << f;
                // Straight below its hook, the end has nowhere to swing: it stays where it started.
                ASSERT_NEAR(fixed.b().x, 256.0, 1.0e-3) << what << ", frame " << f;
                ASSERT_NEAR(fixed.b().y, 264.0, 1.0e-3) << what << ", frame " << f;
            }
            EXPECT_EQ(fixedOverflowCount(), 0u) << what;
        }
    }
}

TEST(FixedRope, SwingsAsTheFloatPendulumDoes) {
    // Released level with its hook, 200 px out: the pendulum swings through the bottom. Q16.16
    // and float round differently, so the tracks part slowly; they stay within a pixel here.
    for (const Metric m : {Metric::Magnitude, Metric::Manhattan}) {
        for (const Divide d : {Divide::Exact, Divide::Table}) {
            const std::string what = describe(m, d, RopeMode::Rod);
            resetFixedOverflowCount();
            Hanging<Fixed> fixed({456, 64}, m, d);
            Hanging<float> real({456, 64}, m, d);
            double lowest = 0.0, apart = 0.0;
            for (int f = 1; f <= 600; ++f) {
                fixed.w.step();
                real.w.step();
                ASSERT_LE(measuredLength(fixed.w.rope(fixed.id)), 200.0 + settledSlack(200)) << what << ", frame " << f;
                lowest = std::max(lowest, fixed.b().y);
                apart = std::max(apart, std::hypot(fixed.b().x - real.b().x, fixed.b().y - real.b().y));
            }
            EXPECT_GT(lowest, 64.0 + 150.0) << what << ": the end swung through the bottom";
            EXPECT_LT(apart, 1.0) << what;
            EXPECT_EQ(fixedOverflowCount(), 0u) << what;
            std::printf("[ swing ] %s: lowest y %.3f px, at most %.6f px from float\n", what.c_str(), lowest, apart);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The sweep: lengths from 8 px to the Q16.16 limit, starts from on the hook to three lengths out

namespace {

// A locked at the origin, B free at k·length in direction angle (radians), no map, gravity
// 18/64 px/frame²: after every one of 600 frames B's metric distance from A must be within the
// set length plus frameSlack (what the frame's correction may leave). Every metric, divide and
// mode. The worst excess after 60 frames of settling is printed.
template <class T>
void sweepLengthsAndStarts() {
    Random random(20261224);
    struct Start {
        float k, angle;
    };
    std::vector<Start> starts;
    for (const float k : {0.0f, 0.5f, 1.0f, 1.5f, 3.0f})
        for (const float a : {0.0f, 0.3f, 0.785398f, 1.570796f, 2.5f, -1.0f}) starts.push_back({k, a});
    for (int i = 0; i < 6; ++i)
        starts.push_back(
            {static_cast<float>(random.uniform(0.0, 3.0)), static_cast<float>(random.uniform(-3.14159, 3.14159))});
    resetFixedOverflowCount();
    int ropes = 0;
    double worst = -1.0e9;
    for (const float length : {8.0f, 16.0f, 100.0f, 181.0f, 182.0f, 200.0f, 1000.0f, 4096.0f, kFixedMaxLength}) {
        for (const Start s : starts) {
            if (s.k * length > 16000.0f) continue; // a start within Q16.16's ±16384 px
            for (const Metric m : {Metric::Magnitude, Metric::Manhattan, Metric::Octagonal}) {
                for (const Divide d : {Divide::Exact, Divide::Table}) {
                    for (const RopeMode mode : {RopeMode::Rod, RopeMode::Rope}) {
                        BasicWorld<T> w = BasicWorld<T>::create(WorldDef<T>{}).value();
                        RopeDef<T> def;
                        def.endB = at<T>(s.k * length * std::cos(s.angle), s.k * length * std::sin(s.angle));
                        def.length = ScalarTraits<T>::fromFloat(length);
                        def.kindA = EndKind::Hooked;
                        def.metric = m;
                        def.divide = d;
                        def.mode = mode;
                        const RopeId id = w.createRope(def).value();
                        const std::string what = describe(m, d, mode) + ", " + std::to_string(length) + " px, start " +
                                                 std::to_string(s.k) + " lengths out at " + std::to_string(s.angle) +
                                                 " rad";
                        double before = measuredLength(w.rope(id)) - length;
                        for (int f = 1; f <= 600; ++f) {
                            const Particle<T> b = w.rope(id).endB();
                            const double motion = metricLength(
                                ScalarTraits<T>::toDouble(b.position.x - b.previous.x),
                                ScalarTraits<T>::toDouble(b.position.y - b.previous.y) + kUmiharaGravity, m);
                            w.step();
                            const double excess = measuredLength(w.rope(id)) - length;
                            ASSERT_LE(excess, frameSlack(before, motion, d)) << what << ", frame " << f;
                            if (f > 60) worst = std::max(worst, excess);
                            before = excess;
                        }
                        ++ropes;
                    }
                }
            }
        }
    }
    EXPECT_EQ(fixedOverflowCount(), 0u);
    EXPECT_GT(ropes, 1000);
    std::printf("[ sweep ] %s: %d ropes, worst settled excess %.6f px\n", ScalarTraits<T>::name, ropes, worst);
}

} // namespace

TEST(Rope, FreeEndSettlesWithinItsSetLengthAtEveryLength) { sweepLengthsAndStarts<float>(); }

TEST(FixedRope, FreeEndSettlesWithinItsSetLengthAtEveryLength) { sweepLengthsAndStarts<Fixed>(); }

// ---------------------------------------------------------------------------------------------
// Mass shares

TEST(FixedRope, SharesALongCorrectionByUnequalMassesWithoutOverflow) {
    // Both ends free, inverse masses 100 : 1, stretched 400 px past its length: A takes 100/101
    // of the correction. Q16.16's 400·100 once saturated, and A took 324 px instead of 396.
    RopeDef<Fixed> def;
    def.endB = {Fixed{600}, Fixed{}};
    def.length = Fixed{200};
    def.inverseMassA = Fixed{100};
    auto made = BasicRope<Fixed>::create(def);
    ASSERT_TRUE(made.ok()) << made.error().message;
    BasicRope<Fixed> r = std::move(made).value();
    resetFixedOverflowCount();
    r.solve(StepContext<Fixed>{});
    EXPECT_NEAR(r.endA().position.x.toDouble(), 400.0 * 100.0 / 101.0, 1.0e-3);
    EXPECT_NEAR(r.endB().position.x.toDouble(), 600.0 - 400.0 / 101.0, 1.0e-3);
    EXPECT_EQ(fixedOverflowCount(), 0u);
}

// ---------------------------------------------------------------------------------------------
// The length limit

TEST(FixedRope, CreateRefusesALengthOverItsLimit) {
    RopeDef<Fixed> def;
    def.endB = {Fixed{100}, Fixed{}};
    def.length = Fixed{8192};
    auto made = BasicRope<Fixed>::create(def);
    ASSERT_TRUE(made.ok()) << made.error().message;
    def.length = Fixed{8192} + Fixed::epsilon();
    auto refused = BasicRope<Fixed>::create(def);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("rope length is over 8192 px, the most a fixed rope may have"),
              std::string::npos)
        << refused.error().message;
    BasicRope<Fixed> r = std::move(made).value();
    EXPECT_FALSE(r.setLength(Fixed{8193}).ok());
    EXPECT_FALSE(r.reel(-Fixed::epsilon(), Fixed{1}).ok());
    EXPECT_FALSE(r.reel(Fixed{1}, Fixed{8193}).ok());
    EXPECT_EQ(r.length(), Fixed{8192});
    // Float keeps the library's limit.
    RopeDef<float> f;
    f.endB = {100.0f, 0.0f};
    f.length = 1.0e6f;
    EXPECT_TRUE(BasicRope<float>::create(f).ok());
}
