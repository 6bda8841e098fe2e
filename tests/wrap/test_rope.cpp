// Rope: the seed's length constraint, checked against analysis.
//
// Sections: helpers · the rigid solve · how corrections are shared · Rod and Rope modes ·
// the pendulum (period, energy, the solver's damping) · metrics at rest · bouncy vs rigid ·
// the cached inner length · validation.
//
// No map is used here: bends are the seed's fixed pulleys, and a step is integrate + solve.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include "umirope/detail/rope_impl.hpp" // for BasicRope over the counting bend store below
#include "umirope/rope.hpp"

using namespace umirope;

namespace {

constexpr double kPi = 3.14159265358979323846;

Rope makeRope(const RopeDef<float>& def) {
    auto made = Rope::create(def);
    EXPECT_TRUE(made.ok()) << (made.ok() ? std::string() : made.error().message);
    return std::move(made).value();
}

StepContext<float> gravityOf(float gy) { return StepContext<float>{Vec2<float>{0.0f, gy}, nullptr}; }

// The Euclidean length of the polyline, computed in double from the points (independent of the
// rope's own length code).
double euclideanLength(const Rope& r) {
    std::vector<Vec2<float>> pts;
    r.points(pts);
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const double dx = static_cast<double>(pts[i + 1].x) - pts[i].x;
        const double dy = static_cast<double>(pts[i + 1].y) - pts[i].y;
        sum += std::sqrt(dx * dx + dy * dy);
    }
    return sum;
}

double distance(Vec2<float> a, Vec2<float> b) {
    const double dx = static_cast<double>(b.x) - a.x;
    const double dy = static_cast<double>(b.y) - a.y;
    return std::sqrt(dx * dx + dy * dy);
}

// The Euclidean length of the polyline a, bends..., b, px, in double.
double polylineLength(Vec2<float> a, const std::vector<Vec2<float>>& bends, Vec2<float> b) {
    double sum = 0.0;
    Vec2<float> prev = a;
    for (Vec2<float> p : bends) {
        sum += distance(prev, p);
        prev = p;
    }
    return sum + distance(prev, b);
}

// Displacement b − a in double.
struct D2 {
    double x, y;
};
D2 moved(Vec2<float> from, Vec2<float> to) {
    return {static_cast<double>(to.x) - from.x, static_cast<double>(to.y) - from.y};
}
double norm(D2 d) { return std::sqrt(d.x * d.x + d.y * d.y); }
// Cosine of the angle between displacement d and the direction from p to q.
double cosTo(D2 d, Vec2<float> p, Vec2<float> q) {
    const D2 u = moved(p, q);
    return (d.x * u.x + d.y * u.y) / (norm(d) * norm(u));
}

// Kinetic energy per unit mass of both free ends, px²/frame², from the Verlet velocity.
double kinetic(const Rope& r) {
    double ke = 0.0;
    for (const Particle<float>* p : {&r.endA(), &r.endB()}) {
        const Vec2<float> v = p->velocity();
        ke += 0.5 * (static_cast<double>(v.x) * v.x + static_cast<double>(v.y) * v.y);
    }
    return ke;
}

// The first frame from which the kinetic energy stays below threshold up to frame `frames`
// (px²/frame²); frames + 1 when it never settles. "Stays" matters: a pendulum passes through
// zero kinetic energy at every turning point.
int restFrame(Rope r, const StepContext<float>& ctx, double threshold, int frames) {
    int lastMoving = 0;
    for (int f = 1; f <= frames; ++f) {
        r.step(ctx);
        if (kinetic(r) >= threshold) lastMoving = f;
    }
    return lastMoving + 1;
}

// A rigid Magnitude rod pendulum: A locked at the pivot, B free, released at rest theta0 rad
// from the vertical (y down), friction 1.
RopeDef<float> pendulum(float length, float theta0) {
    RopeDef<float> d{.endA = {0.0f, 0.0f},
                     .endB = {length * std::sin(theta0), length * std::cos(theta0)},
                     .length = length,
                     .stiffness = 1.0f,
                     .metric = Metric::Magnitude,
                     .mode = RopeMode::Rod,
                     .kindA = EndKind::Hooked,
                     .friction = 1.0f};
    return d;
}

// Energy per unit mass of the pendulum bob, px²/frame²: potential −g·y (y down, pivot at the
// origin) plus kinetic from the Verlet velocity, in double.
double pendulumEnergy(const Rope& r, float g) {
    const Particle<float>& b = r.endB();
    const Vec2<float> v = b.velocity();
    return -static_cast<double>(g) * b.position.y +
           0.5 * (static_cast<double>(v.x) * v.x + static_cast<double>(v.y) * v.y);
}

} // namespace

// ---------------------------------------------------------------------------------------------
// The rigid solve

TEST(Rope, RigidSolveWithLockedEndRestoresSetLength) {
    // Stretched and compressed, in several directions: one solve brings the Euclidean length to
    // the set length.
    const float setLength = 100.0f;
    for (int deg = 0; deg < 360; deg += 15) {
        for (float actual : {60.0f, 99.0f, 101.0f, 180.0f}) {
            const double a = deg * kPi / 180.0;
            RopeDef<float> d{.endA = {200.0f, 150.0f},
                             .endB = {200.0f + actual * static_cast<float>(std::cos(a)),
                                      150.0f + actual * static_cast<float>(std::sin(a))},
                             .length = setLength,
                             .kindA = EndKind::Hooked};
            Rope r = makeRope(d);
            r.solve(gravityOf(0.0f));
            EXPECT_NEAR(euclideanLength(r), setLength, 1e-4) << deg << " deg, from " << actual << " px";
            EXPECT_EQ(r.endA().position, d.endA);
        }
    }
}

TEST(Rope, RigidSolveWithLockedEndRestoresSetLengthThroughPulleys) {
    // A over two and over three pulleys; B stretched or compressed by less than its last segment
    // (more would push it past the pulley, which the seed's solver does not guard against).
    const std::vector<std::vector<Vec2<float>>> bendSets = {
        {{100.0f, 40.0f}, {180.0f, 60.0f}},
        {{40.0f, 10.0f}, {120.0f, 30.0f}, {140.0f, 120.0f}},
    };
    for (const auto& bends : bendSets) {
        for (float off : {-20.0f, -3.0f, 0.5f, 25.0f}) {
            RopeDef<float> d{.endA = {10.0f, 10.0f},
                             .endB = bends.back() + Vec2<float>{0.0f, 50.0f},
                             .bends = bends,
                             .kindA = EndKind::Hooked};
            d.length = static_cast<float>(polylineLength(d.endA, d.bends, d.endB)) - off; // B `off` px too far
            Rope r = makeRope(d);
            r.solve(gravityOf(0.0f));
            EXPECT_NEAR(euclideanLength(r), d.length, 1e-4) << bends.size() << " bends, off " << off;
            EXPECT_NEAR(r.currentLength(), d.length, 1e-4);
            EXPECT_EQ(r.endA().position, d.endA);
        }
    }
}

TEST(Rope, RigidSolveWithFreeEndsRestoresSetLengthThroughPulleys) {
    RopeDef<float> d{.endA = {20.0f, 90.0f}, .endB = {210.0f, 110.0f}, .bends = {{60.0f, 20.0f}, {160.0f, 20.0f}}};
    d.length = 250.0f; // the polyline is about 284.4 px
    Rope r = makeRope(d);
    r.solve(gravityOf(0.0f));
    EXPECT_NEAR(euclideanLength(r), 250.0, 1e-4);
}

TEST(Rope, RigidSolveRestoresSetLengthUnderItsOwnMetric) {
    // Every metric is positively homogeneous, so moving an end along its normalised direction by
    // the error fixes the length as that metric measures it, in one solve.
    for (Metric m : {Metric::Magnitude, Metric::Manhattan, Metric::Octagonal}) {
        RopeDef<float> d{.endA = {0.0f, 0.0f},
                         .endB = {130.0f, 90.0f},
                         .bends = {{50.0f, 30.0f}},
                         .length = 120.0f,
                         .metric = m,
                         .kindA = EndKind::Hooked};
        Rope r = makeRope(d);
        r.solve(gravityOf(0.0f));
        const Vec2<float> bend{50.0f, 30.0f};
        const double own = length(bend - d.endA, m) + static_cast<double>(length(r.endB().position - bend, m));
        EXPECT_NEAR(own, 120.0, 1e-4) << metricName(m);
        EXPECT_NEAR(r.currentLength(), 120.0f, 1e-4f) << metricName(m);
    }
}

TEST(Rope, StiffnessFixesThatShareOfTheError) {
    for (float k : {0.0f, 0.2f, 0.5f, 1.0f}) {
        RopeDef<float> d{
            .endA = {0.0f, 0.0f}, .endB = {0.0f, 150.0f}, .length = 100.0f, .stiffness = k, .kindA = EndKind::Hooked};
        Rope r = makeRope(d);
        r.solve(gravityOf(0.0f));
        EXPECT_NEAR(euclideanLength(r), 150.0 - 50.0 * k, 1e-4) << "stiffness " << k;
    }
}

// ---------------------------------------------------------------------------------------------
// How corrections are shared

TEST(Rope, FreeEndsReceiveEqualAndOppositeCorrections) {
    for (float setLength : {100.0f, 150.0f}) { // stretched by 25 px, then compressed by 25 px
        for (Metric m : {Metric::Magnitude, Metric::Manhattan, Metric::Octagonal}) {
            RopeDef<float> d;
            d.endA = {10.0f, 20.0f};
            d.endB = {110.0f, 95.0f}; // 125 px away (Euclidean)
            d.length = setLength;
            d.metric = m;
            Rope r = makeRope(d);
            const float error = r.currentLength() - setLength;
            r.solve(gravityOf(0.0f));
            const D2 da = moved(d.endA, r.endA().position);
            const D2 db = moved(d.endB, r.endB().position);
            EXPECT_NEAR(da.x, -db.x, 1e-5) << metricName(m);
            EXPECT_NEAR(da.y, -db.y, 1e-5) << metricName(m);
            // Each end takes half the error, measured in the rope's metric, along the rope.
            const Vec2<float> fa{static_cast<float>(da.x), static_cast<float>(da.y)};
            EXPECT_NEAR(length(fa, m), std::fabs(error) / 2.0f, 1e-4f) << metricName(m);
            EXPECT_NEAR(std::fabs(cosTo(da, d.endA, d.endB)), 1.0, 1e-9) << metricName(m);
            EXPECT_NEAR(r.currentLength(), setLength, 1e-4f) << metricName(m);
        }
    }
}

TEST(Rope, FreeEndsThroughPulleysEachMoveHalfTowardTheirPulley) {
    RopeDef<float> d{.endA = {0.0f, 100.0f}, .endB = {260.0f, 120.0f}, .bends = {{30.0f, 20.0f}, {200.0f, 20.0f}}};
    d.length = static_cast<float>(polylineLength(d.endA, d.bends, d.endB) - 30.0); // 30 px too long
    Rope r = makeRope(d);
    r.solve(gravityOf(0.0f));
    const D2 da = moved(d.endA, r.endA().position);
    const D2 db = moved(d.endB, r.endB().position);
    EXPECT_NEAR(norm(da), 15.0, 1e-4);
    EXPECT_NEAR(norm(db), 15.0, 1e-4);
    EXPECT_NEAR(cosTo(da, d.endA, d.bends.front()), 1.0, 1e-9); // toward its own pulley
    EXPECT_NEAR(cosTo(db, d.endB, d.bends.back()), 1.0, 1e-9);
    EXPECT_EQ(r.bends()[0].point, d.bends[0]); // pulleys never move
    EXPECT_EQ(r.bends()[1].point, d.bends[1]);
}

TEST(Rope, CorrectionIsSharedInProportionToInverseMass) {
    RopeDef<float> d;
    d.endA = {0.0f, 0.0f};
    d.endB = {0.0f, 140.0f};
    d.length = 100.0f;     // 40 px too long
    d.inverseMassA = 3.0f; // A is three times lighter: it takes 3/4 of the correction
    d.inverseMassB = 1.0f;
    Rope r = makeRope(d);
    r.solve(gravityOf(0.0f));
    EXPECT_NEAR(r.endA().position.y, 30.0f, 1e-4f);
    EXPECT_NEAR(r.endB().position.y, 130.0f, 1e-4f);
    EXPECT_EQ(r.endA().position.x, 0.0f);
    EXPECT_EQ(r.endB().position.x, 0.0f);
}

TEST(Rope, LockedEndAbsorbsNothingAndFreeEndTakesWholeCorrection) {
    for (RopeEnd locked : {RopeEnd::A, RopeEnd::B}) {
        RopeDef<float> d;
        d.endA = {50.0f, 50.0f};
        d.endB = {110.0f, 130.0f}; // 100 px away
        d.length = 80.0f;
        d.kindA = locked == RopeEnd::A ? EndKind::Hooked : EndKind::Free;
        d.kindB = locked == RopeEnd::B ? EndKind::Hooked : EndKind::Free;
        d.inverseMassA = 0.25f; // masses do not matter when one end is locked
        d.inverseMassB = 4.0f;
        Rope r = makeRope(d);
        r.solve(gravityOf(0.0f));
        const Vec2<float> fixedStart = locked == RopeEnd::A ? d.endA : d.endB;
        const Vec2<float> freeStart = locked == RopeEnd::A ? d.endB : d.endA;
        const RopeEnd freeEnd = locked == RopeEnd::A ? RopeEnd::B : RopeEnd::A;
        EXPECT_EQ(r.end(locked).position, fixedStart);
        const D2 dm = moved(freeStart, r.end(freeEnd).position);
        EXPECT_NEAR(norm(dm), 20.0, 1e-4);
        EXPECT_NEAR(cosTo(dm, freeStart, fixedStart), 1.0, 1e-9);
    }
}

TEST(Rope, BothEndsLockedNothingMovesOverManySteps) {
    RopeDef<float> d{.endA = {10.0f, 10.0f}, .endB = {150.0f, 70.0f}, .bends = {{80.0f, 5.0f}}};
    d.velocityA = {2.0f, -1.0f}; // a locked end ignores a given velocity
    d.velocityB = {-3.0f, 4.0f};
    d.length = 50.0f; // far too short: the constraint wants to move both ends
    d.kindA = d.kindB = EndKind::Hooked;
    Rope r = makeRope(d);
    const StepContext<float> ctx = gravityOf(0.28125f);
    for (int i = 0; i < 10000; ++i) r.step(ctx);
    EXPECT_EQ(r.endA().position, d.endA);
    EXPECT_EQ(r.endB().position, d.endB);
    EXPECT_EQ(r.bends()[0].point, d.bends[0]);
    EXPECT_EQ(r.endA().velocity(), (Vec2<float>{0.0f, 0.0f}));
    EXPECT_EQ(r.endB().velocity(), (Vec2<float>{0.0f, 0.0f}));
}

// ---------------------------------------------------------------------------------------------
// Rod and Rope modes

TEST(Rope, RodModeCorrectsCompression) {
    RopeDef<float> d;
    d.endA = {0.0f, 0.0f};
    d.endB = {30.0f, 40.0f}; // 50 px, set 100: compressed
    d.length = 100.0f;
    d.kindA = EndKind::Hooked;
    d.mode = RopeMode::Rod;
    Rope r = makeRope(d);
    r.solve(gravityOf(0.0f));
    EXPECT_NEAR(euclideanLength(r), 100.0, 1e-4);
    EXPECT_NEAR(r.endB().position.x, 60.0f, 1e-4f); // pushed out along the rope
    EXPECT_NEAR(r.endB().position.y, 80.0f, 1e-4f);
}

TEST(Rope, RopeModeLeavesShortRopeSlack) {
    RopeDef<float> d{.endA = {0.0f, 0.0f}, .endB = {30.0f, 40.0f}, .length = 100.0f, .mode = RopeMode::Rope};
    Rope r = makeRope(d); // both ends free: neither may be pushed apart
    r.solve(gravityOf(0.0f));
    EXPECT_EQ(r.endA().position, d.endA);
    EXPECT_EQ(r.endB().position, d.endB);
}

TEST(Rope, RopeModeCorrectsStretch) {
    RopeDef<float> d;
    d.endA = {0.0f, 0.0f};
    d.endB = {90.0f, 120.0f}; // 150 px, set 100: stretched
    d.length = 100.0f;
    d.kindA = EndKind::Hooked;
    d.mode = RopeMode::Rope;
    Rope r = makeRope(d);
    r.solve(gravityOf(0.0f));
    EXPECT_NEAR(euclideanLength(r), 100.0, 1e-4);
}

TEST(Rope, SlackRopeEndFallsFreelyUntilTaut) {
    // A slack Rope-mode end is a free particle: y_n = y_0 + g·n(n+1)/2 (Verlet from rest) until
    // the rope is taut, then it hangs at the set length. A Rod would push it out at frame 1.
    const float g = 0.25f;
    RopeDef<float> d{.endA = {0.0f, 0.0f},
                     .endB = {0.0f, 20.0f},
                     .length = 100.0f,
                     .mode = RopeMode::Rope,
                     .kindA = EndKind::Hooked};
    Rope r = makeRope(d);
    // y_24 = 20 + 0.25·300 = 95 px (still slack); y_25 would be 101.25 px. All exact in float.
    for (int n = 1; n <= 24; ++n) {
        r.step(gravityOf(g));
        EXPECT_EQ(r.endB().position.y, 20.0f + g * static_cast<float>(n * (n + 1) / 2)) << "frame " << n;
        EXPECT_EQ(r.endB().position.x, 0.0f);
    }
    r.step(gravityOf(g)); // frame 25: taut, pulled back to the set length
    EXPECT_NEAR(r.endB().position.y, 100.0f, 1e-4f);
    for (int i = 0; i < 3000; ++i) r.step(gravityOf(g));
    EXPECT_NEAR(r.endB().position.y, 100.0f, 1e-3f);
}

// ---------------------------------------------------------------------------------------------
// The pendulum

TEST(Rope, RigidPendulumPeriodMatchesSmallAngleFormula) {
    // L = 100 px, g = 0.05 px/frame²: T = 2π·sqrt(L/g) = 280.99 frames, so one frame is a small
    // step (ω·dt = 0.022) and Verlet's own period error (about (ω·dt)²/24) is negligible.
    const float L = 100.0f;
    const float g = 0.05f;
    const double analytic = 2.0 * kPi * std::sqrt(L / g);
    Rope r = makeRope(pendulum(L, 0.1f)); // about 5.7°: large-amplitude correction θ²/16 = 0.06 %
    const StepContext<float> ctx = gravityOf(g);
    // Zero crossings of x (the bob passing under the pivot), linearly interpolated in time.
    double first = -1.0, last = -1.0;
    int crossings = 0;
    float x0 = r.endB().position.x;
    for (int f = 1; f <= 3000; ++f) { // about 10.7 periods
        r.step(ctx);
        const float x1 = r.endB().position.x;
        if ((x0 > 0.0f) != (x1 > 0.0f)) {
            const double t = (f - 1) + static_cast<double>(x0) / (static_cast<double>(x0) - x1);
            if (first < 0.0) first = t;
            last = t;
            ++crossings;
        }
        x0 = x1;
    }
    ASSERT_GE(crossings, 20);
    const double measured = 2.0 * (last - first) / (crossings - 1);
    RecordProperty("measured_period_frames", std::to_string(measured));
    RecordProperty("analytic_period_frames", std::to_string(analytic));
    EXPECT_NEAR(measured / analytic, 1.0, 0.02);
    // The rod stays rigid the whole time.
    EXPECT_NEAR(euclideanLength(r), L, 1e-3);
}

TEST(Rope, RigidPendulumEnergyDoesNotGrowOver10000Frames) {
    // θ0 = 0.5 rad, L = 100 px, g = 0.05 px/frame², friction 1, stiffness 1, A locked: the rod
    // is solved exactly every frame (no solve error), so any growth would come from the solver.
    //
    // Tolerance. Energy uses the Verlet velocity pos − previous, which is the velocity half a
    // frame ago; that alone makes the measured kinetic energy differ from the true one by up to
    // |v·a|/2 ≤ vmax·amax/2 (amax = g·sin θ0 + vmax²/L), even for an exactly conservative
    // integrator, so a single frame may exceed E0 by that much: 0.020 px²/frame² here (3.3 % of
    // the swing energy 0.612). Averaged over a whole period the lag cancels, so the mean over
    // the last period must not exceed the mean over the first by more than float rounding of
    // the positions (g·ulp(100 px) ≈ 4e-7), allowed as 1e-6 px²/frame².
    const float L = 100.0f;
    const float g = 0.05f;
    const float theta0 = 0.5f;
    Rope r = makeRope(pendulum(L, theta0));
    const StepContext<float> ctx = gravityOf(g);
    const double e0 = pendulumEnergy(r, g); // released at rest
    const double vmax = std::sqrt(2.0 * g * L * (1.0 - std::cos(theta0)));
    const double amax = g * std::sin(theta0) + vmax * vmax / L;
    const double frameTolerance = 0.5 * vmax * amax + 1e-6;
    const int frames = 10000;
    const int period = static_cast<int>(std::lround(2.0 * kPi * std::sqrt(L / g)));
    std::vector<double> energy(frames + 1);
    energy[0] = e0;
    double worstExcess = -1e30;
    for (int f = 1; f <= frames; ++f) {
        r.step(ctx);
        energy[f] = pendulumEnergy(r, g);
        worstExcess = std::max(worstExcess, energy[f] - e0);
        ASSERT_LE(energy[f], e0 + frameTolerance) << "frame " << f;
    }
    auto periodMean = [&](int from) {
        double s = 0.0;
        for (int i = from; i < from + period; ++i) s += energy[i];
        return s / period;
    };
    const double bottom = -static_cast<double>(g) * L; // energy of the bob hanging at rest
    const double firstSwing = periodMean(1) - bottom;
    const double lastSwing = periodMean(frames - period + 1) - bottom;
    RecordProperty("worst_excess_over_e0", std::to_string(worstExcess));
    RecordProperty("swing_energy_first_period", std::to_string(firstSwing));
    RecordProperty("swing_energy_last_period", std::to_string(lastSwing));
    EXPECT_LE(lastSwing, firstSwing + 1e-6);
    EXPECT_NEAR(euclideanLength(r), L, 1e-3);
}

TEST(Rope, SeedSolverDampsSwingAtRateGravityOverLength) {
    // The seed's solver moves the end along its direction to the pivot *after* the Verlet move,
    // which shrinks each frame's tangential step by L/(L + g) (gravity pushes the predicted point
    // g px outward): the angular velocity loses g/L per frame, so the swing energy decays as
    // exp(−n·g/L) even with friction 1. (A correction along the previous frame's direction
    // would not damp.) Measured on the period-averaged swing energy, within 5 %.
    struct Case {
        float length, gravity;
    };
    for (Case c : {Case{100.0f, 0.05f}, Case{50.0f, 0.05f}, Case{100.0f, 0.1f}}) {
        Rope r = makeRope(pendulum(c.length, 0.1f));
        const StepContext<float> ctx = gravityOf(c.gravity);
        const int frames = 4000;
        const int period = static_cast<int>(std::lround(2.0 * kPi * std::sqrt(c.length / c.gravity)));
        const double bottom = -static_cast<double>(c.gravity) * c.length;
        std::vector<double> swing(frames + 1);
        for (int f = 1; f <= frames; ++f) {
            r.step(ctx);
            swing[f] = pendulumEnergy(r, c.gravity) - bottom;
        }
        auto periodMean = [&](int from) {
            double s = 0.0;
            for (int i = from; i < from + period; ++i) s += swing[i];
            return s / period;
        };
        const double early = periodMean(1);
        const double late = periodMean(frames - period + 1);
        const double rate = -std::log(late / early) / (frames - period);
        const double expected = static_cast<double>(c.gravity) / c.length;
        EXPECT_NEAR(rate / expected, 1.0, 0.05) << "L " << c.length << " g " << c.gravity << " rate " << rate;
    }
}

// ---------------------------------------------------------------------------------------------
// Metrics at rest: the seed's observation that the Manhattan rope is shorter

TEST(Rope, ManhattanRopeAt45DegreesIsShorterBySqrt2) {
    // Solved to set length L under Manhattan, a segment at angle a has true length
    // L / (|cos a| + |sin a|): L/sqrt(2) at 45°, L on the axes. Magnitude is L everywhere.
    const float setLength = 100.0f;
    for (int deg = 0; deg <= 90; deg += 5) {
        const double a = deg * kPi / 180.0;
        for (Metric m : {Metric::Manhattan, Metric::Magnitude}) {
            RopeDef<float> d;
            d.endA = {0.0f, 0.0f};
            d.endB = {150.0f * static_cast<float>(std::cos(a)), 150.0f * static_cast<float>(std::sin(a))};
            d.length = setLength;
            d.kindA = EndKind::Hooked;
            d.metric = m;
            Rope r = makeRope(d);
            r.solve(gravityOf(0.0f));
            const double expected =
                m == Metric::Magnitude ? setLength : setLength / (std::fabs(std::cos(a)) + std::fabs(std::sin(a)));
            EXPECT_NEAR(euclideanLength(r), expected, 1e-3) << metricName(m) << " at " << deg << " deg";
            EXPECT_NEAR(r.trueLength(), expected, 1e-3) << metricName(m) << " at " << deg << " deg";
            if (m == Metric::Manhattan && deg % 90 != 0) {
                EXPECT_LT(r.trueLength(), setLength - 0.1f) << deg;
            }
        }
    }
    // The worst case, stated plainly: at 45° the true length is set/sqrt(2) = 70.71 px.
    RopeDef<float> d{.endA = {0.0f, 0.0f},
                     .endB = {80.0f, 80.0f},
                     .length = setLength,
                     .metric = Metric::Manhattan,
                     .kindA = EndKind::Hooked};
    Rope r = makeRope(d);
    r.solve(gravityOf(0.0f));
    EXPECT_NEAR(r.trueLength(), setLength / std::sqrt(2.0f), 1e-4f);
    EXPECT_NEAR(r.endB().position.x, 50.0f, 1e-4f);
    EXPECT_NEAR(r.endB().position.y, 50.0f, 1e-4f);
}

TEST(Rope, ManhattanHangingFromDiagonalPulleyIsShorterByItsDiagonalShare) {
    // A locked at (0, 0), a pulley at (100, 100): the first segment is a fixed 45° diagonal whose
    // Manhattan length is 200 px but true length 141.42 px. The rest (set 300 − 200 = 100 px)
    // hangs straight down from the pulley, where Manhattan is exact. At rest:
    //   true = 300 − 200 + 200/sqrt(2) = 241.42 px, B at (100, 200).
    // Magnitude on the same data hangs its 158.58 px remainder: B at (100, 258.58), true 300.
    // Octagonal measures the diagonal as 29/32·100 + 61/128·100 = 138.28 px: true 303.14 px.
    struct Case {
        Metric metric;
        double diagonalAsMeasured; // px, the first segment's length under the metric
    };
    const double diagonal = 100.0 * std::sqrt(2.0);
    for (Case c : {Case{Metric::Manhattan, 200.0}, Case{Metric::Magnitude, diagonal},
                   Case{Metric::Octagonal, 100.0 * 29.0 / 32.0 + 100.0 * 61.0 / 128.0}}) {
        RopeDef<float> d;
        d.endA = {0.0f, 0.0f};
        d.bends = {{100.0f, 100.0f}};
        d.endB = {130.0f, 180.0f}; // released off the vertical
        d.length = 300.0f;
        d.kindA = EndKind::Hooked;
        d.metric = c.metric;
        d.friction = 0.98f;
        Rope r = makeRope(d);
        const StepContext<float> ctx = gravityOf(0.25f);
        for (int i = 0; i < 5000; ++i) r.step(ctx);
        const double hang = 300.0 - c.diagonalAsMeasured;
        EXPECT_LT(kinetic(r), 1e-8) << metricName(c.metric) << " has not come to rest";
        EXPECT_NEAR(r.endB().position.x, 100.0f, 0.01f) << metricName(c.metric);
        EXPECT_NEAR(r.endB().position.y, 100.0 + hang, 0.01) << metricName(c.metric);
        EXPECT_NEAR(euclideanLength(r), diagonal + hang, 0.01) << metricName(c.metric);
        EXPECT_NEAR(r.currentLength(), 300.0f, 1e-3f) << metricName(c.metric);
    }
}

// ---------------------------------------------------------------------------------------------
// Bouncy vs rigid

TEST(Rope, BouncyStretchOscillationDecaysAsClosedForm) {
    // Along a hanging line with no gravity the stretch x obeys x' = (1 − k)(2x − x_prev), whose
    // solution from rest is x_n = x_0 · (1 − k)^(n/2) · cos(n·φ), cos φ = sqrt(1 − k).
    // Rigid (k = 1) gives x_1 = 0: the error is gone in one frame.
    for (float k : {0.2f, 0.5f, 1.0f}) {
        RopeDef<float> d{
            .endA = {0.0f, 0.0f}, .endB = {0.0f, 140.0f}, .length = 100.0f, .stiffness = k, .kindA = EndKind::Hooked};
        Rope r = makeRope(d);
        const double x0 = 40.0;
        const double phi = std::acos(std::sqrt(1.0 - k));
        for (int n = 1; n <= 60; ++n) {
            r.step(gravityOf(0.0f));
            const double expected = x0 * std::pow(1.0 - k, n / 2.0) * std::cos(n * phi);
            EXPECT_NEAR(r.endB().position.y - 100.0, expected, 1e-3) << "k " << k << " frame " << n;
        }
    }
}

TEST(Rope, BouncyRopeHangsStretchedByOneMinusKGOverK) {
    // Under gravity g the bouncy rope's fixed point is x = (1 − k)(x + g): it rests stretched by
    // (1 − k)·g/k px (1 px for k = 0.2, g = 0.25); the rigid one at exactly its set length.
    const float g = 0.25f;
    for (float k : {0.2f, 0.5f, 1.0f}) {
        RopeDef<float> d{
            .endA = {0.0f, 0.0f}, .endB = {0.0f, 100.0f}, .length = 100.0f, .stiffness = k, .kindA = EndKind::Hooked};
        Rope r = makeRope(d);
        for (int i = 0; i < 2000; ++i) r.step(gravityOf(g));
        EXPECT_NEAR(r.endB().position.y, 100.0 + (1.0 - k) * g / k, 1e-3) << "k " << k;
    }
}

TEST(Rope, BouncyTakesMoreFramesToComeToRestThanRigid) {
    // The same data for both: A locked, B released at rest 40 px beyond a 100 px set length,
    // straight below A, g = 0.25 px/frame², friction 1. Rest: kinetic energy of the ends below
    // 1e-6 px²/frame² from that frame to the end of the run.
    RopeDef<float> d{
        .endA = {0.0f, 0.0f}, .endB = {0.0f, 140.0f}, .length = 100.0f, .stiffness = 1.0f, .kindA = EndKind::Hooked};
    const StepContext<float> ctx = gravityOf(0.25f);
    const int rigid = restFrame(makeRope(d), ctx, 1e-6, 2000);
    d.stiffness = 0.2f;
    const int bouncy = restFrame(makeRope(d), ctx, 1e-6, 2000);
    RecordProperty("rigid_rest_frame", rigid);
    RecordProperty("bouncy_rest_frame", bouncy);
    EXPECT_LE(rigid, 3);
    EXPECT_LE(bouncy, 2000) << "bouncy never came to rest";
    // From the closed form, the bouncy amplitude falls as 0.8^(n/2): it needs about 80 frames
    // to bring a 40 px stretch to a kinetic energy of 1e-6.
    EXPECT_GT(bouncy, 50);
    EXPECT_GT(bouncy, rigid);
}

// ---------------------------------------------------------------------------------------------
// The cached inner length

namespace {

// A deque of bends that counts every element access, to show that a step's work does not
// depend on the number of bends without timing anything.
struct CountingBends {
    std::deque<Bend<float>> items;
    mutable std::uint64_t accesses = 0;

    std::size_t size() const { return items.size(); }
    std::size_t max_size() const { return items.max_size(); }
    bool empty() const { return items.empty(); }
    void clear() { items.clear(); }
    void push_back(const Bend<float>& b) { items.push_back(b); }
    void push_front(const Bend<float>& b) { items.push_front(b); }
    void pop_back() { items.pop_back(); }
    void pop_front() { items.pop_front(); }
    Bend<float>& front() {
        ++accesses;
        return items.front();
    }
    const Bend<float>& front() const {
        ++accesses;
        return items.front();
    }
    Bend<float>& back() {
        ++accesses;
        return items.back();
    }
    const Bend<float>& back() const {
        ++accesses;
        return items.back();
    }
    Bend<float>& operator[](std::size_t i) {
        ++accesses;
        return items[i];
    }
    const Bend<float>& operator[](std::size_t i) const {
        ++accesses;
        return items[i];
    }
};

using CountingRope = BasicRope<float, CountingBends>;

// A zig-zag of `bends` pulleys from x = 20 to x = 20 + 4·(bends − 1).
RopeDef<float> zigzag(int bends) {
    RopeDef<float> d;
    d.endA = {0.0f, 50.0f};
    for (int i = 0; i < bends; ++i)
        d.bends.push_back({20.0f + 4.0f * static_cast<float>(i), (i % 2 == 0) ? 0.0f : 3.0f});
    d.endB = {d.bends.back().x + 20.0f, 60.0f};
    d.kindA = EndKind::Hooked;
    return d;
}

} // namespace

TEST(Rope, InnerLengthCacheEqualsSumOfInnerSegments) {
    for (Metric m : {Metric::Magnitude, Metric::Manhattan, Metric::Octagonal}) {
        for (int n : {0, 1, 2, 3, 200}) {
            RopeDef<float> d = n == 0 ? RopeDef<float>{} : zigzag(n);
            if (n == 0) d.endB = {30.0f, 40.0f};
            d.metric = m;
            d.length = 100.0f;
            Rope r = makeRope(d);
            double inner = 0.0;
            for (int i = 0; i + 1 < n; ++i) inner += length(d.bends[i + 1] - d.bends[i], m);
            EXPECT_NEAR(r.innerLength(), inner, 1e-6 * (1.0 + inner)) << metricName(m) << ", " << n << " bends";
            // The full length is the two end segments plus the cached part.
            double full = 0.0;
            std::vector<Vec2<float>> pts;
            r.points(pts);
            for (std::size_t i = 0; i + 1 < pts.size(); ++i) full += length(pts[i + 1] - pts[i], m);
            EXPECT_NEAR(r.currentLength(), full, 1e-5 * (1.0 + full)) << metricName(m) << ", " << n << " bends";
            // Stepping moves only the ends: the cache stays right.
            for (int i = 0; i < 50; ++i) r.step(gravityOf(0.25f));
            EXPECT_NEAR(r.innerLength(), inner, 1e-6 * (1.0 + inner)) << metricName(m) << ", " << n << " bends";
        }
    }
}

TEST(Rope, StepDoesTheSameWorkWithTwoOrTwoHundredBends) {
    // Count bend accesses per step (integrate + solve): a step that summed the segments would
    // touch all 200 bends.
    auto accessesPerStep = [](int bends) {
        RopeDef<float> d = zigzag(bends);
        d.length = 120.0f;
        auto made = CountingRope::create(d);
        EXPECT_TRUE(made.ok());
        CountingRope r = std::move(made).value();
        const StepContext<float> ctx{Vec2<float>{0.0f, 0.25f}, nullptr};
        r.step(ctx); // the first step is not counted
        const std::uint64_t before = r.bends().accesses;
        for (int i = 0; i < 100; ++i) r.step(ctx);
        return r.bends().accesses - before;
    };
    const std::uint64_t two = accessesPerStep(2);
    const std::uint64_t many = accessesPerStep(200);
    RecordProperty("bend_accesses_per_100_steps_2_bends", std::to_string(two));
    RecordProperty("bend_accesses_per_100_steps_200_bends", std::to_string(many));
    EXPECT_GT(two, 0u); // the counter does see the solver's reads
    EXPECT_EQ(many, two);
}

// ---------------------------------------------------------------------------------------------
// Validation

namespace {

RopeDef<float> validDef() {
    RopeDef<float> d{.endA = {10.0f, 10.0f}, .endB = {90.0f, 40.0f}, .bends = {{50.0f, 5.0f}}, .length = 96.0f};
    return d;
}

// create() must refuse def with a message containing `mentions`.
void expectRefused(const RopeDef<float>& def, const std::string& mentions, const std::string& what) {
    auto made = Rope::create(def);
    ASSERT_FALSE(made.ok()) << what << " was accepted";
    EXPECT_NE(made.error().message.find(mentions), std::string::npos)
        << what << ": message \"" << made.error().message << "\" does not mention " << mentions;
}

} // namespace

TEST(Rope, CreateAcceptsAValidDefinition) {
    auto made = Rope::create(validDef());
    ASSERT_TRUE(made.ok()) << made.error().message;
    EXPECT_EQ(made.value().endA().position, (Vec2<float>{10.0f, 10.0f}));
    EXPECT_EQ(made.value().endB().position, (Vec2<float>{90.0f, 40.0f}));
    EXPECT_EQ(made.value().bends().size(), 1u);
    EXPECT_EQ(made.value().length(), 96.0f);
    // The ends of the closed intervals are allowed.
    for (float v : {0.0f, 1.0f}) {
        RopeDef<float> d = validDef();
        d.stiffness = v;
        d.friction = v;
        EXPECT_TRUE(Rope::create(d).ok()) << v;
    }
}

TEST(Rope, CreateRefusesNonFinitePositions) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (float bad : {nan, inf, -inf}) {
        RopeDef<float> d = validDef();
        d.endA.x = bad;
        expectRefused(d, "end A", "end A x = " + std::to_string(bad));
        d = validDef();
        d.endB.y = bad;
        expectRefused(d, "end B", "end B y = " + std::to_string(bad));
        d = validDef();
        d.bends[0].y = bad;
        expectRefused(d, "bend", "bend y = " + std::to_string(bad));
        d = validDef();
        d.velocityB.x = bad;
        expectRefused(d, "velocity", "velocity B x = " + std::to_string(bad));
    }
}

TEST(Rope, CreateRefusesLengthNotAboveZero) {
    for (float bad : {0.0f, -0.0f, -1.0f, -96.0f, std::numeric_limits<float>::quiet_NaN(),
                      std::numeric_limits<float>::infinity()}) {
        RopeDef<float> d = validDef();
        d.length = bad;
        expectRefused(d, "length", "length " + std::to_string(bad));
    }
}

TEST(Rope, CreateRefusesStiffnessOutsideZeroToOne) {
    for (float bad : {-0.01f, 1.01f, 2.0f, std::numeric_limits<float>::quiet_NaN()}) {
        RopeDef<float> d = validDef();
        d.stiffness = bad;
        expectRefused(d, "stiffness", "stiffness " + std::to_string(bad));
    }
}

TEST(Rope, CreateRefusesFrictionOutsideZeroToOne) {
    for (float bad : {-0.5f, 1.0001f, 3.0f, std::numeric_limits<float>::infinity()}) {
        RopeDef<float> d = validDef();
        d.friction = bad;
        expectRefused(d, "friction", "friction " + std::to_string(bad));
    }
}

TEST(Rope, SetLengthRefusesBadValuesAndLeavesRopeUnchanged) {
    Rope r = makeRope(validDef());
    for (float bad : {0.0f, -5.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
        const Status s = r.setLength(bad);
        ASSERT_FALSE(s.ok()) << "setLength(" << bad << ") was accepted";
        EXPECT_NE(s.error().message.find("length"), std::string::npos) << s.error().message;
        EXPECT_EQ(r.length(), 96.0f);
    }
    EXPECT_EQ(r.endA().position, (Vec2<float>{10.0f, 10.0f}));
    EXPECT_EQ(r.endB().position, (Vec2<float>{90.0f, 40.0f}));
    EXPECT_TRUE(r.setLength(120.0f).ok());
    EXPECT_EQ(r.length(), 120.0f);
}

TEST(Rope, SetStiffnessRefusesBadValuesAndLeavesRopeUnchanged) {
    RopeDef<float> d = validDef();
    d.stiffness = 0.2f;
    Rope r = makeRope(d);
    for (float bad : {-0.1f, 1.5f, std::numeric_limits<float>::quiet_NaN()}) {
        const Status s = r.setStiffness(bad);
        ASSERT_FALSE(s.ok()) << "setStiffness(" << bad << ") was accepted";
        EXPECT_NE(s.error().message.find("stiffness"), std::string::npos) << s.error().message;
        EXPECT_EQ(r.stiffness(), 0.2f);
    }
    EXPECT_TRUE(r.setStiffness(1.0f).ok());
    EXPECT_EQ(r.stiffness(), 1.0f);
}
