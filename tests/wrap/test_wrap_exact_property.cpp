// Property tests of the wrap on the hard cases, judged after EVERY motion by the exact checker
// (exact_check.hpp): anchors a few ulps off lines through two corners, motions exactly through
// bend points, ends sliding along faces through bends, pinch points, motions along grid lines and
// 45° diagonals through vertices, both ends driven, 0.01 to 100000 px/frame, float and Q16.16.
// Each failure names its seed: rerun it with --gtest_filter and UMIROPE_SEED=n (UMIROPE_VERBOSE=1
// prints every motion).
// The default run stays small; the suites ending in Slow (ctest label `slow`) sweep more seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "support/exact_harness.hpp"
#include "support/seeds.hpp"

using namespace umirope;
using namespace umirope::testing;

namespace {

struct HardCase {
    int focus = -1;          ///< target kind to favour (see hardTarget), -1 none
    bool bothEnds = false;   ///< drive end A too
    bool pinchy = false;     ///< many pinch points, fewer plain tiles
    bool cornerLine = false; ///< anchor a few ulps off the line through two convex corners
    bool dynamic = false;    ///< between drives: free ends, reel, step() with gravity
    int motions = 10;        ///< drives per rope
    int maxSteps = 48;       ///< steps per drive (a slow drive stops short of its target)
    double slopes = 0.0;     ///< chance a solid tile is a 45° slope (hardMap)
    int ramps = 0;           ///< straight ramps of slope tiles stamped in
};

template <class T>
std::vector<Vec2<float>> pointsF(const BasicRope<T>& rope) {
    std::vector<Vec2<T>> pts;
    rope.points(pts);
    std::vector<Vec2<float>> out;
    for (auto p : pts) out.push_back({toF(p.x), toF(p.y)});
    return out;
}

// One random rope on one random map, driven through hard motions. "" when every state was exact.
template <class T>
std::string runHardCase(std::uint64_t seed, const HardCase& hc) {
    Random rng(seed);
    const TileMap map = hardMap(rng, 10, 10, hc.pinchy ? 0.12 : 0.25, hc.pinchy ? 8 : 1, 8, hc.slopes, hc.ramps);
    const auto corners = convexCorners(map);
    if (corners.size() < 2) return "";
    // Starts anywhere free, a slope's empty half included (the ends collide with the triangles).
    const TileMap& ends = map;
    const Vec2<float> centre{40, 40};
    Vec2<float> a{}, b{};
    bool placed = false;
    for (int tries = 0; tries < 200 && !placed; ++tries) {
        if (hc.cornerLine) {
            const Vec2<float> c1 = corners[rng.below(corners.size())], c2 = corners[rng.below(corners.size())];
            const float u = static_cast<float>(rng.uniform(-3.0, -0.05));
            a = maybeNudge(rng, Vec2<float>{c1.x + (c2.x - c1.x) * u, c1.y + (c2.y - c1.y) * u});
        } else {
            a = hardTarget(rng, map, corners, centre, centre);
        }
        b = hardTarget(rng, map, corners, a, a);
        const Vec2<T> at = fromF<T>(a), bt = fromF<T>(b);
        a = {toF(at.x), toF(at.y)};
        b = {toF(bt.x), toF(bt.y)};
        placed = !(a == b) && freePoint(ends, a) && freePoint(ends, b) && freeSegment(ends, a, b);
    }
    if (!placed) return "";
    auto made = straightRope<T>(map, fromF<T>(a), fromF<T>(b));
    if (!made) // the start is exactly free, so create() must take it
        return "seed " + std::to_string(seed) + ": create() refused a free start: " + made.error().message;
    BasicRope<T> rope = std::move(made).value();
    const std::string where = "seed " + std::to_string(seed) + " map\n" + map.toAscii();
    std::string p = exactProblem(map, rope, "start");
    if (!p.empty()) return where + p;
    StepContext<T> ctx{};
    ctx.map = &map;
    ctx.gravity = {fromF<T>(0.0f), fromF<T>(0.28125f)};
    for (int m = 0; m < hc.motions; ++m) {
        const RopeEnd end = hc.bothEnds && rng.below(2) == 0 ? RopeEnd::A : RopeEnd::B;
        const auto pts = pointsF(rope);
        const Vec2<float> at = end == RopeEnd::A ? pts.front() : pts.back();
        const Vec2<float> pivot = end == RopeEnd::A ? pts[1] : pts[pts.size() - 2];
        const Vec2<float> target = hardTarget(rng, map, corners, at, pivot, hc.focus);
        const float speed = hardSpeed(rng);
        if (verboseRun())
            std::fprintf(stderr, "motion %d: %s to (%.9g, %.9g) at %g px/frame from %s\n", m,
                         end == RopeEnd::A ? "A" : "B", target.x, target.y, speed, exact::ropeText(rope).c_str());
        p = driveChecked(rope, map, end, fromF<T>(target), speed, hc.maxSteps);
        if (!p.empty())
            return where + "motion " + std::to_string(m) + " at " + std::to_string(speed) + " px/frame: " + p;
        if (hc.dynamic && rng.below(2) == 0) {
            (void)rope.setKind(RopeEnd::B, EndKind::Free);
            if (hc.bothEnds) (void)rope.setKind(RopeEnd::A, rng.below(2) == 0 ? EndKind::Hooked : EndKind::Free);
            // A length near the rope's own (the drives left it at 1000 px), then a reel.
            const float now = toF(rope.currentLength());
            (void)rope.setLength(fromF<T>(std::max(1.0f, now * static_cast<float>(rng.uniform(0.7, 1.05)))));
            (void)rope.reel(fromF<T>(static_cast<float>(rng.uniform(-4.0, 8.0))), fromF<T>(1.0f));
            for (int f = 0; f < 8; ++f) {
                if (rng.below(2))
                    rope.step(ctx);
                else
                    rope.solve(ctx);
                if (verboseRun()) std::fprintf(stderr, "  frame %d: %s\n", f, exact::ropeText(rope).c_str());
                p = exactProblem(map, rope, "dynamic frame " + std::to_string(f));
                if (!p.empty()) return where + "after motion " + std::to_string(m) + ": " + p;
            }
            (void)rope.setKind(RopeEnd::A, EndKind::Hooked);
            (void)rope.setKind(RopeEnd::B, EndKind::Hooked);
            (void)rope.setLength(fromF<T>(1000.0f));
        }
    }
    return "";
}

// Seeds [first, first + count) through the shared sweep (support/seeds.hpp).
template <class T>
void sweep(std::uint64_t first, int count, const HardCase& hc) {
    const SweepTally t = sweepSeeds(first, count, "ropes broke an invariant",
                                    [&](std::uint64_t seed) { return runHardCase<T>(seed, hc); });
    if (hc.slopes > 0.0)
        std::printf("slopes: seeds %llu +%d, %d broken\n", static_cast<unsigned long long>(t.ran.first), t.ran.count,
                    t.broken);
}

HardCase focused(int focus) {
    HardCase hc;
    hc.focus = focus;
    return hc;
}

} // namespace

TEST(WrapExactProperty, AnchorsWithinUlpsOfCornerLinesKeepInvariants) {
    HardCase hc = focused(3);
    hc.cornerLine = true;
    sweep<float>(1000, 120, hc);
}

TEST(WrapExactProperty, MotionsExactlyThroughBendPointsKeepInvariants) { sweep<float>(2000, 120, focused(4)); }

TEST(WrapExactProperty, SlidingAlongFacesThroughBendsKeepsInvariants) { sweep<float>(3000, 120, focused(5)); }

TEST(WrapExactProperty, PinchPointsKeepInvariants) {
    HardCase hc = focused(1);
    hc.pinchy = true;
    sweep<float>(4000, 120, hc);
}

TEST(WrapExactProperty, MotionsAlongGridLinesAndDiagonalsThroughVerticesKeepInvariants) {
    sweep<float>(5000, 60, focused(1));
    sweep<float>(5500, 60, focused(2));
}

TEST(WrapExactProperty, BothEndsDrivenKeepInvariants) {
    HardCase hc;
    hc.bothEnds = true;
    sweep<float>(6000, 120, hc);
}

TEST(WrapExactProperty, StepsSolvesAndReelsBetweenDrivesKeepInvariants) {
    HardCase hc;
    hc.dynamic = true;
    hc.bothEnds = true;
    sweep<float>(7000, 120, hc);
}

// UMIROPE_SEED=n reruns one seed of every sweep (n, as a failure names it).
TEST(WrapExactProperty, FixedPointRopesKeepInvariants) {
    HardCase hc;
    hc.bothEnds = true;
    sweep<Fixed>(8000, 80, hc);
    HardCase line = focused(3);
    line.cornerLine = true;
    sweep<Fixed>(8500, 40, line);
    HardCase dyn;
    dyn.dynamic = true;
    sweep<Fixed>(8800, 40, dyn);
}

// A path whose every leg lies in free space, each leg driven in one motion, and then driven
// back: at each point of the path the rope has the same bends going and coming (the bends
// depend only on the way the end went round the corners).
namespace {

// Seeds [first, last); at least minRan of them must give a path the product drives unblocked.
void pathsForwardAndBack(std::uint64_t first, std::uint64_t last, double slopes, int ramps, int minRan) {
    int broken = 0, ran = 0;
    std::string shown;
    for (std::uint64_t seed = first; seed < last; ++seed) {
        Random rng(seed);
        const TileMap map = hardMap(rng, 10, 10, 0.2, 2, 8, slopes, ramps);
        const auto corners = convexCorners(map);
        if (corners.size() < 2) continue;
        const TileMap& ends = map; // where the ends go: anywhere free, a slope's empty half too
        const Vec2<float> centre{40, 40};
        std::vector<Vec2<float>> path;
        Vec2<float> anchor = hardTarget(rng, map, corners, centre, centre);
        Vec2<float> start = hardTarget(rng, map, corners, anchor, anchor);
        if (!freePoint(ends, anchor) || !freePoint(ends, start) || !freeSegment(ends, anchor, start) || anchor == start)
            continue;
        path.push_back(start);
        for (int tries = 0; tries < 400 && path.size() < 10; ++tries) {
            const Vec2<float> t = hardTarget(rng, map, corners, path.back(), anchor, static_cast<int>(rng.below(8)));
            if (freePoint(ends, t) && freeSegment(ends, path.back(), t) && !(t == path.back())) path.push_back(t);
        }
        auto made = straightRope<float>(map, anchor, start);
        if (!made) continue;
        Rope rope = std::move(made).value();
        ++ran;
        std::vector<std::vector<Vec2<float>>> going;
        std::string problem;
        auto bendsNow = [&] {
            std::vector<Vec2<float>> pts = pointsF(rope);
            return std::vector<Vec2<float>>(pts.begin() + 1, pts.end() - 1);
        };
        auto text = [](const std::vector<Vec2<float>>& v) {
            std::string s;
            for (auto p : v) s += exact::detail::cat("(", std::to_string(p.x), ", ", std::to_string(p.y), ") ");
            return s;
        };
        going.push_back(bendsNow());
        bool blocked = false;
        for (std::size_t i = 1; i < path.size() && problem.empty() && !blocked; ++i) {
            const auto moved = rope.driveEnd(RopeEnd::B, path[i], &map);
            blocked = !moved || !(moved.value() == path[i]);
            problem = exactProblem(map, rope, "forward to point " + std::to_string(i));
            going.push_back(bendsNow());
        }
        if (blocked && problem.empty()) {
            --ran; // the product stopped the end on a free path: trace's business (test_wrap_exact)
            continue;
        }
        for (std::size_t i = going.size() - 1; i-- > 0 && problem.empty();) {
            const auto moved = rope.driveEnd(RopeEnd::B, path[i], &map);
            problem = exactProblem(map, rope, "back to point " + std::to_string(i));
            if (problem.empty() && (!moved || !(moved.value() == path[i])))
                problem = "blocked going back to point " + std::to_string(i);
            if (problem.empty() && bendsNow() != going[i])
                problem =
                    "at point " + std::to_string(i) + " going: " + text(going[i]) + "coming back: " + text(bendsNow());
        }
        if (!problem.empty() && ++broken <= 3)
            shown += "seed " + std::to_string(seed) + " anchor (" + std::to_string(anchor.x) + ", " +
                     std::to_string(anchor.y) + "): " + problem + "\n" + map.toAscii() + "\n";
    }
    EXPECT_GE(ran, minRan);
    EXPECT_EQ(broken, 0) << broken << " of " << ran << " paths; the first:\n" << shown;
    std::printf("%d paths driven forward and back, %d broken\n", ran, broken);
}

} // namespace

TEST(WrapExactProperty, PathDrivenForwardThenBackReturnsTheSameBends) { pathsForwardAndBack(9000, 9150, 0.0, 0, 51); }

// Slopes (tips, pinches of tips, straight ramps over full tiles): every motion judged by the exact
// checker, which finds the slopes' convex vertices from the triangles themselves.
namespace {
HardCase sloped(int focus) {
    HardCase hc = focused(focus);
    hc.slopes = 0.4;
    hc.ramps = 2;
    return hc;
}
} // namespace

TEST(WrapExactProperty, SlopesKeepInvariants) {
    HardCase line = sloped(3);
    line.cornerLine = true;
    sweep<float>(20000, 80, line);
    sweep<float>(20100, 80, sloped(4)); // through bends
    sweep<float>(20200, 80, sloped(5)); // along faces
    sweep<float>(20300, 80, sloped(2)); // along 45° diagonals: the ramps' faces
    HardCase pinch = sloped(1);
    pinch.pinchy = true;
    sweep<float>(20400, 80, pinch);
    HardCase both = sloped(-1);
    both.bothEnds = true;
    both.dynamic = true;
    sweep<float>(20500, 80, both);
}

TEST(WrapExactProperty, SlopesKeepInvariantsInFixedPoint) {
    HardCase both = sloped(-1);
    both.bothEnds = true;
    sweep<Fixed>(21000, 60, both);
    HardCase line = sloped(3);
    line.cornerLine = true;
    sweep<Fixed>(21100, 30, line);
    HardCase dyn = sloped(2);
    dyn.dynamic = true;
    sweep<Fixed>(21200, 30, dyn);
}

TEST(WrapExactProperty, PathsRoundSlopesDrivenBackReturnTheSameBends) { pathsForwardAndBack(22000, 22300, 0.4, 2, 60); }

// The long sweep (ctest label `slow`, `make test-slow`): ten times the seeds of each case above.
TEST(WrapExactPropertySlow, LongSweepKeepsInvariants) {
    sweep<float>(100000, 1200, focused(3));
    sweep<float>(110000, 1200, focused(4));
    sweep<float>(120000, 1200, focused(5));
    HardCase pinch = focused(1);
    pinch.pinchy = true;
    sweep<float>(130000, 1200, pinch);
    HardCase both;
    both.bothEnds = true;
    both.dynamic = true;
    sweep<float>(140000, 1200, both);
    sweep<Fixed>(150000, 800, both);
}

TEST(WrapExactPropertySlow, LongSweepWithSlopesKeepsInvariants) {
    for (int focus = 0; focus < 8; ++focus) sweep<float>(200000 + 1000 * focus, 400, sloped(focus));
    HardCase both = sloped(-1);
    both.bothEnds = true;
    both.dynamic = true;
    sweep<float>(210000, 1200, both);
    sweep<Fixed>(220000, 800, both);
    pathsForwardAndBack(230000, 231000, 0.4, 2, 200);
}

// Denser slopes (8 in 10 solid tiles, three ramps) at seeds the sweeps above do not reach, starts
// anywhere free (a slope's empty half too): every target kind, pinches, lines through two
// corners in Q16.16, both ends driven with steps and reels between.
TEST(WrapExactPropertySlow, DenseSlopesAtMoreSeedsKeepInvariants) {
    auto dense = [](int focus) {
        HardCase hc = sloped(focus);
        hc.slopes = 0.8;
        hc.ramps = 3;
        return hc;
    };
    for (int focus = 0; focus < 8; ++focus) sweep<float>(300000 + 1000 * focus, 300, dense(focus));
    HardCase pinch = dense(1);
    pinch.pinchy = true;
    sweep<float>(310000, 600, pinch);
    HardCase line = dense(3);
    line.cornerLine = true;
    sweep<Fixed>(320000, 400, line);
    HardCase both = dense(-1);
    both.bothEnds = true;
    both.dynamic = true;
    sweep<float>(330000, 600, both);
    sweep<Fixed>(340000, 400, both);
}
