// Adversarial cases for the ends and the wrap on 45° slopes, every state judged by the exact
// checker (exact_check.hpp: GMP rationals, zero tolerance, no product code), float and Q16.16:
// ends driven exactly along a diagonal face and through a slope's tip, ulp-perturbed on both
// sides of the diagonal and of lines through two convex corners; ends sliding down a ramp into a
// V valley; a pinch of two tips; a rope wrapped on a tip with its end pulled exactly through the
// bend; a rope flush on a ramp while the far end swings; 0.01 to 1e6 px/frame; both ends free in
// a World falling onto random slope maps; an end resting on a ramp for 10,000 frames.
// A driven end that arrives at its target went there in a straight line: that segment is judged
// too (an end may not tunnel through a tip and land free on the other side).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

#include "support/exact_harness.hpp"
#include "support/sanitizer.hpp"
#include "support/scenes.hpp"
#include "support/seeds.hpp"
#include "umirope/detail/world_impl.hpp" // BasicWorld<Fixed> too
#include "umirope/world.hpp"

using namespace umirope;
using namespace umirope::testing;

namespace {

// A lone ◢ at (2, 2): face x + y = 40 from tip (24, 16) to tip (16, 24).
const char* kLoneSlope = "......\n......\n../...\n......\n......\n";
// Three ◢ over full tiles: the face x + y = 48 from the foot (8, 40) to the top tip (32, 16).
const char* kRamp = "......\n......\n.../..\n../#..\n./##..\n";
// ◣ at (1, 2) then ◢ at (2, 2) over a floor: a V, faces y = x + 8 and x + y = 40, bottom (16, 24).
const char* kValley = "....\n....\n.\\/.\n####\n";
// ◤ at (2, 1) over ◢ at (1, 2): the tips meet at (16, 16).
const char* kTipPinch = ".....\n..r..\n./...\n.....\n";

const float kSpeeds[] = {0.01f, 0.37f, 1.0f, 7.5f, 40.0f, 1000.0f, 1.0e5f, 1.0e6f};
// For the random cases (0.01 px/frame is in the fixed ones above).
const float kQuickSpeeds[] = {0.37f, 1.0f, 7.5f, 40.0f, 1000.0f, 1.0e5f, 1.0e6f};

template <class T>
Vec2<float> f2(Vec2<T> p) {
    return {toF(p.x), toF(p.y)};
}

// The exact checker on a point or a segment of the scalar's own values (Q16.16 is not always a
// float: above 256 px a raw unit is below a float's ulp).
template <class T>
exact::QPoint rational(Vec2<T> p) {
    exact::QPoint q;
    (void)exact::toRational(p.x, q.x);
    (void)exact::toRational(p.y, q.y);
    return q;
}
template <class T>
bool freeSegmentT(const TileMap& map, Vec2<T> a, Vec2<T> b) {
    return exact::checkPolyline(map, {rational(a), rational(b)}, {}).empty();
}

// One driveEnd to next, the exact checker after it; a motion that arrives where it aimed must
// have a free segment. "" when all is well; *stuck when the end did not move.
template <class T>
std::string stepTo(BasicRope<T>& rope, const TileMap& map, RopeEnd end, Vec2<T> next, int i, bool* stuck) {
    const Vec2<T> from = rope.end(end).position;
    const auto moved = rope.driveEnd(end, next, &map);
    if (!moved) return "driveEnd refused: " + moved.error().message;
    *stuck = moved.value() == from;
    const std::string step = exact::detail::cat("step ", std::to_string(i), " from ", exact::ropeText(rope));
    std::string p = exactProblem(map, rope, step);
    if (!p.empty()) return p;
    if (moved.value() == next && !freeSegmentT(map, from, next))
        return exact::detail::cat(step, ": the end arrived at (", std::to_string(toF(next.x)), ", ",
                                  std::to_string(toF(next.y)), ") through the solid from (",
                                  std::to_string(toF(from.x)), ", ", std::to_string(toF(from.y)), ")");
    if (!freeSegmentT(map, rope.end(end).position, rope.end(end).position))
        return step + ": the end is inside the solid";
    return "";
}

// Drives `end` to target in steps of at most `speed` px computed in the scalar (so they drift
// off the straight line by rounding; the last step lands on target), checked after every step.
// Returns the first problem or "", and the end's final position in *at.
template <class T>
std::string drive(BasicRope<T>& rope, const TileMap& map, RopeEnd end, Vec2<T> target, float speed,
                  Vec2<T>* at = nullptr, int maxSteps = 6000) {
    for (int i = 0; i < maxSteps; ++i) {
        const Vec2<T> from = rope.end(end).position;
        const float dx = toF(target.x) - toF(from.x), dy = toF(target.y) - toF(from.y);
        const float len = std::sqrt(dx * dx + dy * dy);
        const Vec2<T> next =
            len <= speed ? target
                         : Vec2<T>{from.x + fromF<T>(dx * (speed / len)), from.y + fromF<T>(dy * (speed / len))};
        bool stuck = false;
        const std::string p = stepTo(rope, map, end, next, i, &stuck);
        if (at) *at = rope.end(end).position;
        if (!p.empty()) return p;
        if (next == target || stuck) return "";
    }
    return "";
}

// Drives `end` from where it is to target along the exact straight line: 2^k equal steps of at
// most `speed` px (at most 2^14), each point exactly on the line (to − from has whole px
// components below 256, so every point is representable in float and in Q16.16).
template <class T>
std::string driveExactLine(BasicRope<T>& rope, const TileMap& map, RopeEnd end, Vec2<float> target, float speed,
                           Vec2<T>* at) {
    const Vec2<float> from = f2(rope.end(end).position);
    const float dx = target.x - from.x, dy = target.y - from.y;
    int n = 1;
    while (n < (1 << 14) && std::sqrt(dx * dx + dy * dy) / static_cast<float>(n) > speed) n *= 2;
    for (int i = 1; i <= n; ++i) {
        const float u = static_cast<float>(i) / static_cast<float>(n);
        bool stuck = false;
        const std::string p =
            stepTo(rope, map, end, fromF<T>(Vec2<float>{from.x + dx * u, from.y + dy * u}), i, &stuck);
        *at = rope.end(end).position;
        if (!p.empty()) return p;
        if (stuck && i < n) return "";
    }
    return "";
}

template <class T>
Result<BasicRope<T>> locked(const TileMap& map, Vec2<float> a, Vec2<float> b) {
    return straightRope<T>(map, fromF<T>(a), fromF<T>(b));
}

// ---- Along the face, through tips, ulps either side ---------------------------------------

template <class T>
void alongTheFace() {
    const TileMap map = mapOf(kRamp);
    for (float speed : kSpeeds) {
        // The end on the face's line above the top tip, driven exactly along it to past the foot.
        auto made = locked<T>(map, {44, 0}, {40, 8});
        ASSERT_TRUE(made.ok()) << made.error().message;
        BasicRope<T> rope = std::move(made).value();
        Vec2<T> at{};
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{0, 48}, speed, &at), "") << speed;
        // The face is free (closed): the end slides the whole way, nothing stops it.
        EXPECT_EQ(f2(at), (Vec2<float>{0, 48})) << speed << " px/frame";
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{40, 8}, speed, &at), "") << speed;
        EXPECT_EQ(f2(at), (Vec2<float>{40, 8})) << speed << " px/frame";
        // In steps that drift off the line by rounding: the end may catch on the face, never enter.
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(Vec2<float>{0, 48}), speed), "") << speed;
    }
}

// Targets on the face's line, and ±1..3 ulps (raw steps for Q16.16) off it on both sides.
template <class T>
void ulpsOffTheFace() {
    const TileMap map = mapOf(kRamp);
    Random rng(7);
    for (int k = 0; k < sanitizerScaled(400); ++k) { // a quarter under ASan/UBSan (sanitizer.hpp)
        const float speed = kQuickSpeeds[rng.below(std::size(kQuickSpeeds))];
        const float u = static_cast<float>(rng.uniform(4.0, 44.0));
        auto made = locked<T>(map, {44, 0}, {u - 6.0f, 48.0f - u - 6.0f});
        if (!made) continue; // the start's own rounding put it off the free side
        BasicRope<T> rope = std::move(made).value();
        const T x = fromF<T>(u);
        Vec2<T> target{x, fromF<T>(48.0f) - x};
        const int nx = static_cast<int>(rng.below(7)) - 3, ny = static_cast<int>(rng.below(7)) - 3;
        target = {nudge(target.x, nx), nudge(target.y, ny)};
        ASSERT_EQ(drive(rope, map, RopeEnd::B, target, speed), "")
            << "k " << k << " target (" << toF(target.x) << ", " << toF(target.y) << ") at " << speed;
        // And along the face from there, a few ulps to either side.
        const T y2 = fromF<T>(48.0f) - fromF<T>(static_cast<float>(rng.uniform(-4.0, 56.0)));
        const Vec2<T> on{fromF<T>(48.0f) - y2, y2};
        const Vec2<T> t2{nudge(on.x, static_cast<int>(rng.below(5)) - 2),
                         nudge(on.y, static_cast<int>(rng.below(5)) - 2)};
        ASSERT_EQ(drive(rope, map, RopeEnd::B, t2, speed), "") << "k " << k << " slide at " << speed;
    }
}

template <class T>
void throughATip() {
    const TileMap map = mapOf(kLoneSlope);
    // Lines through the tip (24, 16) that only touch the triangle there (the triangle's sector at
    // the tip is between straight down and down-left): the end goes straight through.
    const Vec2<float> tip{24, 16};
    const Vec2<float> dirs[] = {{1, 0}, {1, 2}, {2, 1}, {1, 1}, {0, 1}, {1, 3}, {-1, 1}};
    for (float speed : kSpeeds)
        for (Vec2<float> d : dirs) {
            const Vec2<float> from{tip.x - 12 * d.x, tip.y - 12 * d.y}, to{tip.x + 12 * d.x, tip.y + 12 * d.y};
            // (0, 1) runs down the triangle's right side, (-1, 1) along its face: both touch only.
            auto made = locked<T>(map, {40, 0}, from);
            ASSERT_TRUE(made.ok()) << made.error().message;
            BasicRope<T> rope = std::move(made).value();
            Vec2<T> at{};
            ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, to, speed, &at), "") << d.x << "," << d.y;
            EXPECT_EQ(f2(at), to) << "through the tip along (" << d.x << ", " << d.y << ") at " << speed
                                  << " px/frame: stopped at (" << toF(at.x) << ", " << toF(at.y) << ") "
                                  << exact::ropeText(rope);
            // Back in drifting steps: safety only (a step rounded to the tip's wrong side catches).
            ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(from), speed), "") << d.x << "," << d.y;
        }
    // The same lines moved by ±1..3 ulps: either side of the tip, the end stops or goes by.
    Random rng(11);
    for (int k = 0; k < sanitizerScaled(600); ++k) { // a quarter under ASan/UBSan (sanitizer.hpp)
        const Vec2<float> d = dirs[rng.below(std::size(dirs))];
        const float speed = kQuickSpeeds[rng.below(std::size(kQuickSpeeds))];
        const float reach = static_cast<float>(rng.uniform(1.0, 20.0));
        Vec2<float> from{tip.x - reach * d.x, tip.y - reach * d.y}, to{tip.x + reach * d.x, tip.y + reach * d.y};
        from = maybeNudge(rng, from);
        to = {nudge(to.x, static_cast<int>(rng.below(7)) - 3), nudge(to.y, static_cast<int>(rng.below(7)) - 3)};
        if (!freePoint(map, from)) continue;
        auto made = locked<T>(map, {40, 0}, from);
        if (!made) continue;
        BasicRope<T> rope = std::move(made).value();
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(to), speed), "")
            << "k " << k << " from (" << from.x << ", " << from.y << ") to (" << to.x << ", " << to.y << ") at "
            << speed;
    }
}

// The typed tests below run once for float (SlopeAdversary/0) and once for Q16.16 (/1).
template <class T>
class SlopeAdversary : public ::testing::Test {};
using Scalars = ::testing::Types<float, Fixed>;
TYPED_TEST_SUITE(SlopeAdversary, Scalars);

} // namespace

TYPED_TEST(SlopeAdversary, EndDrivenExactlyAlongTheFaceArrives) { alongTheFace<TypeParam>(); }
TYPED_TEST(SlopeAdversary, UlpsEitherSideOfTheFaceStayOut) { ulpsOffTheFace<TypeParam>(); }
TYPED_TEST(SlopeAdversary, EndDrivenThroughATip) { throughATip<TypeParam>(); }

namespace {

// ---- Lines through two convex corners, ulp-perturbed ------------------------------------------

template <class T>
void cornerLines() {
    // Two lone slopes and a block: tips (24, 16), (16, 24), (48, 40), (40, 48); block corners.
    const TileMap map = mapOf("........\n........\n../.....\n........\n.....\\..\n.......#\n........\n");
    const auto corners = convexCorners(map);
    ASSERT_GE(corners.size(), 6u);
    Random rng(23);
    int ran = 0;
    for (int k = 0; k < sanitizerScaled(500); ++k) { // a quarter under ASan/UBSan (sanitizer.hpp)
        const Vec2<float> c1 = corners[rng.below(corners.size())], c2 = corners[rng.below(corners.size())];
        if (c1 == c2) continue;
        const float u = static_cast<float>(rng.uniform(-2.0, -0.1));
        const Vec2<float> a = maybeNudge(rng, Vec2<float>{c1.x + (c2.x - c1.x) * u, c1.y + (c2.y - c1.y) * u});
        const Vec2<float> b = hardTarget(rng, map, corners, a, a, 3);
        if (a == b || !freePoint(map, a) || !freePoint(map, b) || !freeSegment(map, a, b)) continue;
        auto made = locked<T>(map, a, b);
        if (!made) continue;
        BasicRope<T> rope = std::move(made).value();
        ++ran;
        for (int m = 0; m < 6; ++m) {
            std::vector<Vec2<T>> pts;
            rope.points(pts);
            const Vec2<float> at = f2(pts.back()), pivot = f2(pts[pts.size() - 2]);
            const Vec2<float> t = hardTarget(rng, map, corners, at, pivot, static_cast<int>(rng.below(8)));
            const float speed = kQuickSpeeds[rng.below(std::size(kQuickSpeeds))];
            ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(t), speed, static_cast<Vec2<T>*>(nullptr), 2000), "")
                << "k " << k << " motion " << m << " to (" << t.x << ", " << t.y << ") at " << speed;
        }
    }
    EXPECT_GT(ran, sanitizerScaled(100));
}

// ---- A V valley, a pinch of two tips --------------------------------------------------------

template <class T>
void intoTheValley() {
    const TileMap map = mapOf(kValley);
    for (float speed : kSpeeds) {
        // Down the left face (y = x + 8) exactly, on past the bottom: stopped at the bottom (16, 24).
        auto made = locked<T>(map, {4, 0}, {4, 12});
        ASSERT_TRUE(made.ok()) << made.error().message;
        BasicRope<T> rope = std::move(made).value();
        Vec2<T> at{};
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{24, 32}, speed, &at), "") << speed;
        EXPECT_EQ(f2(at), (Vec2<float>{16, 24})) << "down the left face at " << speed << " px/frame: stopped at ("
                                                 << toF(at.x) << ", " << toF(at.y) << ") " << exact::ropeText(rope);
        // Straight down into the V from above its bottom: the bottom again.
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(Vec2<float>{16, 8}), speed, &at), "") << speed;
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{16, 40}, speed, &at), "") << speed;
        EXPECT_EQ(f2(at), (Vec2<float>{16, 24})) << "straight down at " << speed;
        // Down the right face and across: the bottom, whatever the slide.
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(Vec2<float>{28, 12}), speed, &at), "") << speed;
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(Vec2<float>{4, 36}), speed, &at), "") << speed;
    }
    // Random motions into the V from above it, a few ulps off its faces.
    Random rng(5);
    for (int k = 0; k < 600; ++k) {
        Vec2<float> from{static_cast<float>(rng.uniform(0, 32)), static_cast<float>(rng.uniform(0, 14))};
        const float s = static_cast<float>(rng.uniform(0, 30));
        Vec2<float> to = rng.below(2) ? Vec2<float>{from.x + s, from.y + s} : Vec2<float>{from.x - s, from.y + s};
        if (rng.below(3) == 0) to = {16, static_cast<float>(rng.uniform(20, 40))};
        to = maybeNudge(rng, to);
        auto made = locked<T>(map, {16, 0}, from);
        if (!made) continue;
        BasicRope<T> rope = std::move(made).value();
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(to), kQuickSpeeds[rng.below(std::size(kQuickSpeeds))]), "")
            << "k " << k << " to (" << to.x << ", " << to.y << ")";
    }
}

template <class T>
void throughThePinch() {
    const TileMap map = mapOf(kTipPinch);
    const Vec2<float> pinch{16, 16};
    // Directions that only touch both triangles at the pinch.
    const Vec2<float> dirs[] = {{1, 0}, {1, 1}, {0, 1}, {2, 1}, {1, 2}};
    Random rng(3);
    for (float speed : kSpeeds)
        for (Vec2<float> d : dirs) {
            const Vec2<float> from{pinch.x - 8 * d.x, pinch.y - 8 * d.y}, to{pinch.x + 8 * d.x, pinch.y + 8 * d.y};
            if (!freePoint(map, from) || !freePoint(map, to)) continue;
            auto made = locked<T>(map, {36, 4}, from);
            if (!made) continue;
            BasicRope<T> rope = std::move(made).value();
            ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(to), speed), "") << d.x << "," << d.y << " at " << speed;
            ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(maybeNudge(rng, from)), speed), "")
                << d.x << "," << d.y << " back at " << speed;
        }
    for (int k = 0; k < sanitizerScaled(600); ++k) { // a quarter under ASan/UBSan (sanitizer.hpp)
        const Vec2<float> d = dirs[rng.below(std::size(dirs))];
        const float r = static_cast<float>(rng.uniform(0.5, 12.0));
        const Vec2<float> from = maybeNudge(rng, Vec2<float>{pinch.x - r * d.x, pinch.y - r * d.y});
        const Vec2<float> to = maybeNudge(rng, Vec2<float>{pinch.x + r * d.x, pinch.y + r * d.y});
        if (!freePoint(map, from)) continue;
        auto made = locked<T>(map, {36, 4}, from);
        if (!made) continue;
        BasicRope<T> rope = std::move(made).value();
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(to), kQuickSpeeds[rng.below(std::size(kQuickSpeeds))]), "")
            << "k " << k << " (" << from.x << ", " << from.y << ") to (" << to.x << ", " << to.y << ")";
    }
}

// ---- Wrapped on a tip, the end pulled through the bend --------------------------------------

template <class T>
void pulledThroughTheBend() {
    const TileMap map = mapOf(kLoneSlope);
    Random rng(17);
    for (float speed : kSpeeds) {
        auto made = locked<T>(map, {40, 12}, {0, 12});
        ASSERT_TRUE(made.ok()) << made.error().message;
        BasicRope<T> rope = std::move(made).value();
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(Vec2<float>{0, 36}), speed), "");
        ASSERT_EQ(rope.bends().size(), 1u) << exact::ropeText(rope);
        ASSERT_EQ(f2(rope.bends()[0].point), (Vec2<float>{24, 16}));
        // Exactly onto the bend, along the segment (0, 36) -> (24, 16), then on past it.
        Vec2<T> at{};
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{24, 16}, speed, &at), "") << speed;
        EXPECT_EQ(f2(at), (Vec2<float>{24, 16})) << speed;
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{48, -4}, speed, &at), "") << speed;
        EXPECT_EQ(f2(at), (Vec2<float>{48, -4})) << speed;
        // Wrapped again, then pulled through the bend and a few ulps either side of it.
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(Vec2<float>{0, 12}), speed), "");
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(Vec2<float>{0, 36}), speed), "");
        const Vec2<float> past = maybeNudge(rng, Vec2<float>{48, -4});
        const Vec2<float> onto = maybeNudge(rng, Vec2<float>{24, 16});
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(onto), speed), "") << speed;
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(past), speed), "") << speed;
    }
}

// ---- Flush on a ramp while the far end swings ----------------------------------------------

template <class T>
void flushWhileSwinging() {
    const TileMap map = mapOf(kRamp);
    Random rng(29);
    for (int trial = 0; trial < sanitizerScaled(40); ++trial) { // a quarter under ASan/UBSan
        // A on the face's line past the foot, B swept onto the line above the top tip: flush.
        auto made = locked<T>(map, {0, 48}, {0, 8});
        ASSERT_TRUE(made.ok()) << made.error().message;
        BasicRope<T> rope = std::move(made).value();
        ASSERT_EQ(drive(rope, map, RopeEnd::B, fromF<T>(Vec2<float>{44, 4}), 3.0f), "");
        ASSERT_EQ(rope.bends().size(), 0u) << exact::ropeText(rope);
        ASSERT_TRUE(rope.setLength(rope.currentLength()).ok());
        (void)rope.setKind(RopeEnd::B, EndKind::Free);
        ASSERT_TRUE(rope.setVelocity(RopeEnd::B, fromF<T>(Vec2<float>{static_cast<float>(rng.uniform(-20, 20)),
                                                                      static_cast<float>(rng.uniform(-20, 20))}))
                        .ok());
        StepContext<T> ctx{};
        ctx.map = &map;
        ctx.gravity = fromF<T>(Vec2<float>{0.0f, 0.28125f});
        for (int f = 0; f < 400; ++f) {
            if (f % 100 == 50)
                (void)rope.setVelocity(RopeEnd::B, fromF<T>(Vec2<float>{static_cast<float>(rng.uniform(-60, 60)),
                                                                        static_cast<float>(rng.uniform(-60, 60))}));
            rope.step(ctx);
            ASSERT_EQ(exactProblem(map, rope, "frame " + std::to_string(f)), "") << "trial " << trial;
        }
    }
}

} // namespace

TYPED_TEST(SlopeAdversary, LinesThroughTwoCornersUlpPerturbed) { cornerLines<TypeParam>(); }
TYPED_TEST(SlopeAdversary, EndSlidesDownARampIntoAValley) { intoTheValley<TypeParam>(); }
TYPED_TEST(SlopeAdversary, EndDrivenThroughAPinchOfTwoTips) { throughThePinch<TypeParam>(); }
TYPED_TEST(SlopeAdversary, EndPulledExactlyThroughATipBend) { pulledThroughTheBend<TypeParam>(); }
TYPED_TEST(SlopeAdversary, RopeFlushOnARampWhileTheFarEndSwings) { flushWhileSwinging<TypeParam>(); }

namespace {

// ---- Both ends free in a World, falling onto random slope maps --------------------------------

template <class T>
std::string worldSeed(std::uint64_t seed, int frames, bool closed) {
    Random rng(seed);
    const char shapes[] = "........./\\7r##";
    std::string text;
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
            const char c = shapes[rng.below(sizeof(shapes) - 1)];
            // A long run is walled in: a rope falling off the map for minutes overflows Q16.16
            // (±32768 px), which says nothing of slopes.
            text += closed && (x == 0 || y == 0 || x == 15 || y == 15) ? '#' : c;
        }
        text += '\n';
    }
    TileMap map = mapOf(text.c_str());
    auto wm = BasicWorld<T>::create(WorldDef<T>{}, map);
    if (!wm) return "world refused: " + wm.error().message;
    BasicWorld<T> world = std::move(wm).value();
    std::vector<RopeId> ids;
    for (int r = 0; r < 3; ++r) {
        Vec2<float> a{}, b{};
        bool placed = false;
        for (int tries = 0; tries < 500 && !placed; ++tries) {
            a = {static_cast<float>(rng.uniform(0, 128)), static_cast<float>(rng.uniform(0, 128))};
            b = {a.x + static_cast<float>(rng.uniform(-24, 24)), a.y + static_cast<float>(rng.uniform(-24, 24))};
            if (rng.below(4) == 0) a = {std::round(a.x / 8) * 8, std::round(a.y / 8) * 8}; // on a vertex
            const Vec2<T> at = fromF<T>(a), bt = fromF<T>(b);
            a = f2(at);
            b = f2(bt);
            const auto inside = [](Vec2<float> p) { return p.x > 8 && p.x < 120 && p.y > 8 && p.y < 120; };
            placed = !(a == b) && freePoint(map, a) && freePoint(map, b) && freeSegment(map, a, b) &&
                     (!closed || (inside(a) && inside(b)));
        }
        if (!placed) continue;
        RopeDef<T> def;
        def.endA = fromF<T>(a);
        def.endB = fromF<T>(b);
        def.length =
            fromF<T>(std::max(1.0f, length(b - a, Metric::Magnitude) * static_cast<float>(rng.uniform(0.6, 1.1))));
        def.mode = rng.below(2) ? RopeMode::Rod : RopeMode::Rope;
        def.metric = static_cast<Metric>(rng.below(3));
        def.friction = fromF<T>(static_cast<float>(rng.uniform(0.97, 1.0)));
        const float v = static_cast<float>(std::exp(rng.uniform(std::log(0.01), std::log(60.0))));
        def.velocityA =
            fromF<T>(Vec2<float>{static_cast<float>(rng.uniform(-v, v)), static_cast<float>(rng.uniform(-v, v))});
        def.velocityB =
            fromF<T>(Vec2<float>{static_cast<float>(rng.uniform(-v, v)), static_cast<float>(rng.uniform(-v, v))});
        auto id = world.createRope(def);
        if (!id) return "createRope refused a free start: " + id.error().message + "\n" + text;
        ids.push_back(id.value());
    }
    for (int f = 0; f < frames; ++f) {
        world.step();
        for (RopeId id : ids) {
            const std::string p = exactProblem(map, world.rope(id), "frame " + std::to_string(f));
            if (!p.empty())
                return "seed " + std::to_string(seed) + " rope " + std::to_string(id.index) + ": " + p + "\n" + text;
        }
    }
    return "";
}

template <class T>
void worldSweep(std::uint64_t first, int count, int frames = 240) {
    sweepSeeds(first, count, "worlds broke",
               [&](std::uint64_t seed) { return worldSeed<T>(seed, frames, frames > 240); });
}

// ---- Resting on a ramp for 10,000 frames ---------------------------------------------------

template <class T>
void restsOnARamp(const char* text, Vec2<float> anchor, Vec2<float> start, bool lockedA) {
    const TileMap map = mapOf(text);
    RopeDef<T> def{.endA = fromF<T>(anchor),
                   .endB = fromF<T>(start),
                   .length = fromF<T>(length(start - anchor, Metric::Magnitude)),
                   .mode = RopeMode::Rope,
                   .kindA = lockedA ? EndKind::Hooked : EndKind::Free};
    auto made = BasicRope<T>::create(def, &map);
    ASSERT_TRUE(made.ok()) << made.error().message;
    BasicRope<T> rope = std::move(made).value();
    StepContext<T> ctx{};
    ctx.map = &map;
    ctx.gravity = fromF<T>(Vec2<float>{0.0f, 0.28125f});
    for (int f = 0; f < 10000; ++f) {
        rope.step(ctx);
        ASSERT_EQ(exactProblem(map, rope, "frame " + std::to_string(f)), "");
        ASSERT_TRUE(freeSegmentT(map, rope.endB().position, rope.endB().position)) << "frame " << f;
    }
}

} // namespace

// A quarter of the worlds (and below: of the cases, of the neighbourhoods) under ASan/UBSan
// (sanitizer.hpp); all of them in `make test`.
// Float sweeps seeds 1 to 300, Q16.16 seeds 1001 to 1150.
TYPED_TEST(SlopeAdversary, BothEndsFreeInAWorldFallingOntoSlopes) {
    worldSweep<TypeParam>(perScalar<TypeParam>(1, 1001), perScalar<TypeParam>(300, 150));
}
TEST(SlopeAdversarySlow, WorldsOnSlopesForAMinuteAndAHalf) {
    worldSweep<float>(5001, 60, 5400);
    worldSweep<Fixed>(6001, 30, 5400);
}

TYPED_TEST(SlopeAdversary, EndHeldOnARampByTheRopeNeverDrifts) {
    // B on the face x + y = 48 at (20, 28), held up the slope by A locked past the top tip.
    restsOnARamp<TypeParam>(kRamp, {44, 4}, {20, 28}, true);
}
TYPED_TEST(SlopeAdversary, EndRestingInAValleyNeverDrifts) {
    restsOnARamp<TypeParam>(kValley, {16, 2}, {11.5f, 19.5f}, true);
}

namespace {

// ---- Tile sizes other than 8 px: odd ones, 1 px, and the largest ------------------------------

template <class T>
std::string oddTileSizeCase(std::uint64_t seed, int tileSize) {
    Random rng(seed);
    const TileMap map = hardMap(rng, 8, 8, 0.3, 2, tileSize, 0.6, 2);
    const auto corners = convexCorners(map);
    if (corners.size() < 2) return "";
    const float ts = static_cast<float>(tileSize);
    const Vec2<float> centre{4 * ts, 4 * ts};
    Vec2<T> a{}, b{};
    bool placed = false;
    for (int tries = 0; tries < 200 && !placed; ++tries) {
        a = fromF<T>(hardTarget(rng, map, corners, centre, centre));
        b = fromF<T>(hardTarget(rng, map, corners, f2(a), f2(a)));
        placed = !(a == b) && freeSegmentT(map, a, a) && freeSegmentT(map, b, b) && freeSegmentT(map, a, b);
    }
    if (!placed) return "";
    auto made = straightRope<T>(map, a, b);
    if (!made) return "seed " + std::to_string(seed) + ": create() refused a free start: " + made.error().message;
    BasicRope<T> rope = std::move(made).value();
    for (int m = 0; m < 10; ++m) {
        const RopeEnd end = rng.below(2) ? RopeEnd::A : RopeEnd::B;
        std::vector<Vec2<T>> pts;
        rope.points(pts);
        const Vec2<float> at = f2(end == RopeEnd::A ? pts.front() : pts.back());
        const Vec2<float> pivot = f2(end == RopeEnd::A ? pts[1] : pts[pts.size() - 2]);
        const Vec2<float> t = hardTarget(rng, map, corners, at, pivot);
        const float speed = kQuickSpeeds[rng.below(std::size(kQuickSpeeds))] * ts / 8.0f;
        const std::string p = drive(rope, map, end, fromF<T>(t), speed, static_cast<Vec2<T>*>(nullptr), 64);
        if (!p.empty())
            return "seed " + std::to_string(seed) + " tile " + std::to_string(tileSize) + " motion " +
                   std::to_string(m) + ": " + p + "\n" + map.toAscii();
    }
    return "";
}

template <class T>
void oddTileSizes(std::uint64_t first, const std::vector<int>& sizes, int count) {
    for (int ts : sizes)
        sweepSeeds(first, count, "ropes broke with " + std::to_string(ts) + " px tiles",
                   [&](std::uint64_t seed) { return oddTileSizeCase<T>(seed, ts); });
}

} // namespace

// Float from seed 50000 with 4096 px as the largest tile, Q16.16 from 51000 with 1000 px.
TYPED_TEST(SlopeAdversary, OddTileSizesKeepInvariants) {
    oddTileSizes<TypeParam>(perScalar<TypeParam>(50000, 51000), {1, 3, 5, 7, 13, perScalar<TypeParam>(4096, 1000)}, 60);
}

namespace {

// ---- Every 2 x 2 neighbourhood of a vertex ---------------------------------------------------

template <class T>
void everyNeighbourhood(int stride, int minMotions) {
    const Vec2<float> dirs[] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 1},  {1, -1}, {-1, 1},  {-1, -1},
                                {1, 2}, {2, 1}, {-1, 2}, {2, -1}, {1, -2}, {-2, 1}, {-1, -2}, {-2, -1}};
    const Vec2<float> v{16, 16};
    Random rng(41);
    int motions = 0;
    for (int combo = 0; combo < 6 * 6 * 6 * 6; combo += stride) {
        TileMap map = TileMap::create(4, 4, 8).value();
        for (int k = 0, c = combo; k < 4; ++k, c /= 6)
            map.setShape(1 + (k & 1), 1 + (k >> 1), static_cast<TileShape>(c % 6));
        for (Vec2<float> d : dirs) {
            Vec2<float> from{v.x - 6 * d.x, v.y - 6 * d.y};
            if (rng.below(3) == 0) from = maybeNudge(rng, from);
            const Vec2<float> to{v.x + 6 * d.x, v.y + 6 * d.y};
            if (!freePoint(map, from)) continue;
            // A far outside the neighbourhood, straight above or below it, so the start is free.
            const Vec2<float> anchor{from.x, from.y < 16 ? -40.0f : 72.0f};
            if (!freeSegment(map, anchor, from)) continue;
            auto made = locked<T>(map, anchor, from);
            ASSERT_TRUE(made.ok()) << made.error().message;
            BasicRope<T> rope = std::move(made).value();
            ++motions;
            Vec2<T> at{};
            const float speed = rng.below(2) ? 1000.0f : 1.0f;
            ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, maybeNudge(rng, to), speed, &at), "")
                << "combo " << combo << " along (" << d.x << ", " << d.y << ") at " << speed << "\n"
                << map.toAscii();
            // Back through the vertex, and to it exactly.
            ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, v, speed, &at), "") << "combo " << combo << "\n"
                                                                                << map.toAscii();
            ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, from, speed, &at), "") << "combo " << combo << "\n"
                                                                                   << map.toAscii();
        }
    }
    EXPECT_GT(motions, minMotions);
}

} // namespace

// Every 7th of the 1296 neighbourhoods by default (every 28th under ASan/UBSan); all of them in
// the slow suite.
TYPED_TEST(SlopeAdversary, NeighbourhoodsOfAVertexDrivenThroughIt) {
    everyNeighbourhood<TypeParam>(7 * kSanitizerScale, sanitizerScaled(700));
}
TEST(SlopeAdversarySlow, EveryNeighbourhoodOfAVertexDrivenThroughIt) {
    everyNeighbourhood<float>(1, 5000);
    everyNeighbourhood<Fixed>(1, 5000);
}

namespace {

// ---- From far off the map, at a million px a frame -------------------------------------------

void fromFarOff(std::uint64_t seed, int count) {
    int ran = 0;
    for (int i = 0; i < count; ++i) {
        Random rng(seed + static_cast<std::uint64_t>(i));
        // Slopes on the map's border rows and columns too: the traversal enters the map through them.
        const TileMap map = hardMap(rng, 12, 12, 0.35, 1, 8, 0.7, 2);
        const auto corners = convexCorners(map);
        if (corners.size() < 2) continue;
        const float far = static_cast<float>(std::exp(rng.uniform(std::log(200.0), std::log(1.0e6))));
        const double angle = rng.uniform(0, 6.283185307179586);
        const Vec2<float> a{static_cast<float>(48 + far * std::cos(angle)),
                            static_cast<float>(48 + far * std::sin(angle))};
        const Vec2<float> b = maybeNudge(rng, Vec2<float>{a.x + static_cast<float>(rng.uniform(-3, 3)), a.y + 2.0f});
        if (!freeSegment(map, a, b)) continue;
        auto made = locked<float>(map, a, b);
        ASSERT_TRUE(made.ok()) << made.error().message;
        Rope rope = std::move(made).value();
        ++ran;
        for (int m = 0; m < 6; ++m) {
            std::vector<Vec2<float>> pts;
            rope.points(pts);
            // Across the map to a hard place, or to the far side of it, in one motion.
            const Vec2<float> t = m % 2 ? hardTarget(rng, map, corners, pts.back(), pts[pts.size() - 2])
                                        : Vec2<float>{96.0f - pts.back().x, 96.0f - pts.back().y};
            ASSERT_EQ(drive(rope, map, RopeEnd::B, t, 1.0e6f, static_cast<Vec2<float>*>(nullptr), 4), "")
                << "seed " << seed + i << " motion " << m << " to (" << t.x << ", " << t.y << ")\n"
                << map.toAscii();
        }
    }
    EXPECT_GT(ran, count / 2);
}

} // namespace

TEST(SlopeAdversary, MotionsFromFarOffTheMapAtAMillionPxAFrame) { fromFarOff(60000, sanitizerScaled(300)); }

namespace {

// ---- The crack between a slope's straight face and a full tile ---------------------------------

template <class T>
void crackBesideASlope() {
    // ◢ at (2, 1) against a full tile at (3, 1): the crack x = 24, 8 < y < 16, is solid.
    const TileMap map = mapOf("....\n../#\n....\n");
    for (float speed : kSpeeds) {
        auto made = locked<T>(map, {4, 0}, {24, 0});
        ASSERT_TRUE(made.ok()) << made.error().message;
        BasicRope<T> rope = std::move(made).value();
        Vec2<T> at{};
        // Down the crack onto the tip (24, 8): the end may slide off the tip down the diagonal
        // (a vertex with a slope around it, by design) and round under the slope; it never goes
        // down the crack (the exact checker after every step).
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{24, 30}, speed, &at), "") << speed;
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{36, 30}, speed, &at), "") << speed;
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{36, 0}, speed, &at), "") << speed;
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{0, 0}, speed, &at), "") << speed;
        // Along the top y = 8 over the tip and the full tile's top: free the whole way.
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{0, 8}, speed, &at), "") << speed;
        EXPECT_EQ(f2(at), (Vec2<float>{0, 8})) << speed << " px/frame";
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{31, 8}, speed, &at), "") << speed;
        EXPECT_EQ(f2(at), (Vec2<float>{31, 8})) << speed << " px/frame";
        // Round the right of the map to below the crack, then up it: stopped at its foot (24, 16),
        // where the floor of the slope and of the full tile meet (no face to slide along upward).
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{36, 8}, speed, &at), "") << speed;
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{36, 22}, speed, &at), "") << speed;
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{24, 22}, speed, &at), "") << speed;
        ASSERT_EQ(f2(at), (Vec2<float>{24, 22})) << speed << " px/frame";
        ASSERT_EQ(driveExactLine(rope, map, RopeEnd::B, Vec2<float>{24, 2}, speed, &at), "") << speed;
        EXPECT_EQ(f2(at), (Vec2<float>{24, 16})) << speed << " px/frame";
    }
}

} // namespace

TYPED_TEST(SlopeAdversary, CrackBesideASlopeStopsAnEndAtItsEnds) { crackBesideASlope<TypeParam>(); }
