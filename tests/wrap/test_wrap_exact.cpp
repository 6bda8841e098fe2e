// One test for each of the seven failure classes of issue 12, on the concrete cases,
// judged by the exact checker (exact_check.hpp) after every motion. The maps and paths are in
// tests/data/repro (README there). Tiles are 8 px.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "support/cli_run.hpp"
#include "support/exact_harness.hpp"
#include "umirope_tools/stress.hpp"

using namespace umirope;
using namespace umirope::testing;

namespace {

const std::string kRepro = std::string(UMIROPE_SOURCE_DIR) + "/tests/data/repro/";

// A rope from def's points (bends given), both ends locked; the test fails if create() refuses.
Rope ropeThrough(const TileMap& map, Vec2<float> a, std::vector<Vec2<float>> bends, Vec2<float> b) {
    RopeDef<float> def{.endA = a, .endB = b, .bends = std::move(bends)};
    def.kindA = def.kindB = EndKind::Hooked;
    def.length = 1000.0f;
    auto r = Rope::create(def, &map);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return std::move(r).value();
}

// True when every leg between consecutive resampled targets (from the path's start) is exactly
// free. Resampling rounds its points, so a leg can cut a corner the path only touches; then
// driveEnd is right to stop end B, and only trace itself can be blamed.
bool resampledLegsFree(const TileMap& map, const std::vector<Vec2<float>>& path, float speed) {
    auto frames = resamplePath(path, speed);
    if (!frames) return false;
    Vec2<float> prev = path.front();
    for (const auto& f : frames.value())
        for (const auto& t : f) {
            if (!freeSegment(map, prev, t)) return false;
            prev = t;
        }
    return true;
}

} // namespace

// 1. `umirope stress --seed 31` (200 ropes x 2000 frames, 40 px/frame) folded rope 6 of cave 19
// at frame 256: end B slid up the face x = 360 through its own bend (360, 32) in one motion.
TEST(WrapExact, StressSeed31BreaksNoRope) {
    StressDef def;
    def.seed = 31;
    def.ropes = 200;
    def.frames = 2000;
    auto report = runStress(def);
    ASSERT_TRUE(report.ok()) << report.error().message;
    std::string first;
    for (const auto& p : report.value().firstProblems) first += p + "\n";
    EXPECT_EQ(report.value().broken(), 0u) << first;
}

TEST(WrapExact, StressSeed31FoldAtCave19DoesNotFold) {
    // The state of cave 19, rope 6 before frame 256 and the motion of that frame, exactly.
    const TileMap map = reproMap("stress31_cave19.txt");
    Rope rope = ropeThrough(map, {347.994446f, 17.8309078f}, {{360, 32}}, {360, 63.4495773f});
    ASSERT_EQ(exactProblem(map, rope, "start"), "");
    ASSERT_TRUE(rope.driveEnd(RopeEnd::B, {340.857758f, 28.3817539f}, &map).ok());
    EXPECT_EQ(exactProblem(map, rope, "after the slide up x = 360"), "");
}

// 2. An end passing exactly through its own bend point in one motion keeps the bend and the
// rope folds: the ceiling row, anchor (8.5, 8.5), end B sliding along the ceiling's underside
// past the bend (16, 16).
TEST(WrapExact, EndSlidingThroughItsBendAlongTheCeilingDoesNotFold) {
    const TileMap map = reproMap("fold_slide.txt");
    const auto path = reproPath("fold_slide.path");
    ASSERT_EQ(path.size(), 4u);
    for (float speed : {23.0f, 27.0f, 1000.0f}) {
        SCOPED_TRACE("speed " + std::to_string(speed) + " px/frame");
        EXPECT_EQ(traceChecked(map, {8.5f, 8.5f}, path, speed), "");
    }
}

// 3. A corner within float rounding of the unwrap line is lost: the anchor 1 ulp off the line
// through corners (56, 64) and (96, 112); the straight rope then cuts tile (12, 13).
TEST(WrapExact, AnchorOneUlpOffACornerLineKeepsBothCorners) {
    const TileMap map = reproMap("missed_corner.txt");
    const auto path = reproPath("missed_corner.path");
    ASSERT_EQ(path.size(), 4u);
    const Vec2<float> anchor{26.0f, 28.000002f};
    ASSERT_EQ(anchor.y, nudge(28.0f, 1)); // exactly one ulp above 28
    for (float speed : {1.0f, 25.0f, 1000.0f}) {
        SCOPED_TRACE("speed " + std::to_string(speed) + " px/frame");
        EXPECT_EQ(traceChecked(map, anchor, path, speed), "");
    }
}

TEST(WrapExact, AnchorExactlyOnACornerLineKeepsBothCorners) {
    // The control of the case above: on the line itself.
    const TileMap map = reproMap("missed_corner.txt");
    const auto path = reproPath("missed_corner.path");
    for (float speed : {1.0f, 25.0f, 1000.0f}) {
        SCOPED_TRACE("speed " + std::to_string(speed) + " px/frame");
        EXPECT_EQ(traceChecked(map, {26.0f, 28.0f}, path, speed), "");
    }
}

// 4. A pinch point is unwrapped but not wrapped again from the other side: end B, two ulps left
// of its bend on the pinch (40, 32) between tiles (5, 3) and (4, 4), slides up the face x = 40
// (pushed right, it is stopped by tile (5, 3)). The bend goes and the rope runs straight through
// the corner of tile (5, 3), 1.3e-3 px deep. (Found by WrapExactProperty's pinch sweep.)
TEST(WrapExact, EndSlidingUpAFaceThroughAPinchWrapsItFromTheOtherSide) {
    const TileMap map = reproMap("pinch_slide.txt");
    ASSERT_TRUE(map.solid(5, 3) && map.solid(4, 4) && !map.solid(4, 3) && !map.solid(5, 4)); // the pinch
    Rope rope =
        ropeThrough(map, {-0.844697058f, 33.7962723f}, {{40, 56}, {48, 56}, {48, 48}, {40, 32}}, {39.9999924f, 32.0f});
    ASSERT_EQ(exactProblem(map, rope, "start"), "");
    ASSERT_TRUE(rope.driveEnd(RopeEnd::B, {0x1.4029a6p+5f, 0x1.ffeb2cp+4f}, &map).ok()); // (40.0203362, 31.994915)
    EXPECT_EQ(exactProblem(map, rope, "after the slide through the pinch"), "");
}

// 5. An end pulled by solve() along its rope over a tangent convex corner: the straight rope
// from (25.01, 43.68) to (46.89, 7.11) touches the corner (32, 32) of tile (4, 4); one solve
// with a set length of 8 px pulls end B back along it, past the corner. Today the rope wraps
// the corner and B comes out behind it: a fold.
TEST(WrapExact, SolvePullingAnEndOverATangentCornerDoesNotFold) {
    const TileMap map = reproMap("tangent_solve.txt");
    RopeDef<float> def;
    def.endA = {0x1.9039fp+4f, 0x1.5d6862p+5f};  // (25.0141449, 43.6759682)
    def.endB = {0x1.771e86p+5f, 0x1.c74232p+2f}; // (46.889904, 7.11341524)
    def.kindA = EndKind::Hooked;
    def.length = 0x1.00e104p+3f; // 8.02746773 px
    auto made = Rope::create(def, &map);
    ASSERT_TRUE(made.ok()) << made.error().message;
    Rope rope = std::move(made).value();
    ASSERT_EQ(exactProblem(map, rope, "start"), "");
    StepContext<float> ctx{};
    ctx.map = &map;
    rope.solve(ctx);
    EXPECT_EQ(exactProblem(map, rope, "after one solve"), "");
    rope.solve(ctx);
    EXPECT_EQ(exactProblem(map, rope, "after a second solve"), "");
}

// 6. A corner lying exactly on the end's own path is missed after an earlier wrap in the same
// motion: anchor (18, 8), one tile (1, 5), the 2-point path (0, 40) -> (32, 72).
TEST(WrapExact, CornerOnTheEndsPathAfterAnEarlierWrapIsWrapped) {
    const TileMap map = reproMap("corner_on_path.txt");
    const auto path = reproPath("corner_on_path.path");
    ASSERT_EQ(path.size(), 2u);
    for (float speed : {1000.0f, 45.254834f}) {
        SCOPED_TRACE("speed " + std::to_string(speed) + " px/frame");
        EXPECT_EQ(traceChecked(map, {18.0f, 8.0f}, path, speed), "");
    }
}

// 7. `umirope trace` refuses valid paths that only touch a corner or pass through a pinch
// exactly ("end B is blocked by a solid tile"), depending on the speed. (At these speeds one
// resampled leg, between two rounded points, cuts the corner by ~1e-6 px: the refusal comes
// from trace's resampling, not from driveEnd.)
TEST(WrapExact, TraceAcceptsAPathTouchingACorner) {
    for (const char* speed : {"0.01", "7"}) {
        const CliRun r = runUmirope("trace --map '" + kRepro + "tangent_corner.txt' --anchor 2,2 --path-file '" +
                                    kRepro + "tangent_corner.path' --speed " + speed);
        EXPECT_EQ(r.code, 0) << "speed " << speed << ": " << r.err;
        EXPECT_TRUE(r.err.find("blocked") == std::string::npos) << r.err;
        // In process: the rope stays exact; driveEnd may stop B only where a rounded leg cuts in.
        const TileMap map = reproMap("tangent_corner.txt");
        const auto path = reproPath("tangent_corner.path");
        bool blocked = false;
        EXPECT_EQ(traceChecked(map, {2, 2}, path, std::stof(speed), &blocked), "");
        if (resampledLegsFree(map, path, std::stof(speed))) {
            EXPECT_FALSE(blocked) << "speed " << speed << ": driveEnd stopped end B short on free legs";
        }
    }
}

TEST(WrapExact, TraceAcceptsAPathThroughAPinch) {
    for (const char* speed : {"0.3", "0.7", "3", "7"}) {
        const CliRun r = runUmirope("trace --map '" + kRepro + "pinch_diagonal.txt' --anchor 2,2 --path-file '" +
                                    kRepro + "pinch_diagonal.path' --speed " + speed);
        EXPECT_EQ(r.code, 0) << "speed " << speed << ": " << r.err;
        EXPECT_TRUE(r.err.find("blocked") == std::string::npos) << r.err;
        // In process: the rope stays exact; driveEnd may stop B only where a rounded leg cuts in.
        const TileMap map = reproMap("pinch_diagonal.txt");
        const auto path = reproPath("pinch_diagonal.path");
        bool blocked = false;
        EXPECT_EQ(traceChecked(map, {2, 2}, path, std::stof(speed), &blocked), "");
        if (resampledLegsFree(map, path, std::stof(speed))) {
            EXPECT_FALSE(blocked) << "speed " << speed << ": driveEnd stopped end B short on free legs";
        }
    }
}

// Found by the slow sweep: floor(x / 8) of a subnormal x rounds (the quotient underflows to 0),
// so a point an ulp left of the map was put in column 0 and called inside its solid tile.
TEST(WrapExact, SubnormalCoordinatesFallInTheRightCell) {
    auto made = TileMap::fromAscii("#.\n..\n");
    ASSERT_TRUE(made.ok());
    const TileMap& map = made.value();
    const float left = -std::numeric_limits<float>::denorm_min() * 3.0f; // -4.2e-45 px
    const float right = std::numeric_limits<float>::denorm_min() * 3.0f;
    Rope rope = ropeThrough(map, {left, 4.0f}, {}, {left, 12.0f});
    EXPECT_EQ(exactProblem(map, rope, "start"), "");
    RopeDef<float> inside{.endA = {right, 4.0f}, .endB = {right, 12.0f}, .length = 8.0f};
    EXPECT_FALSE(Rope::create(inside, &map).ok()) << "an end 3 subnormal ulps inside tile (0, 0)";
    // End B driven from the left straight through tile (0, 0) stops on its left face, x = 0.
    auto moved = rope.driveEnd(RopeEnd::B, {right, 4.0f}, &map);
    ASSERT_TRUE(moved.ok());
    EXPECT_EQ(moved.value().x, 0.0f);
    EXPECT_EQ(exactProblem(map, rope, "drive"), "");
}
