// The exact reference checker itself (exact_check.hpp), on hand-made polylines: each invariant
// fires on a polyline that breaks it, and legal ropes (flush along a wall, through a pinch,
// touching a corner) pass. Tiles are 8 px.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "checkers/exact_check.hpp"
#include "support/scenes.hpp"
#include "umirope/fixed.hpp"
#include "umirope/rope.hpp"

using namespace umirope;
using namespace umirope::exact;
using umirope::testing::mapOf;

namespace {

// One tile (2, 2): [16, 24] x [16, 24] px.
const char* kOne = ".....\n"
                   ".....\n"
                   "..#..\n"
                   ".....\n"
                   ".....\n";
// Two tiles side by side, (2, 2) and (3, 2): a vertical crack at x = 24, y in (16, 24).
const char* kPairX = "......\n"
                     "......\n"
                     "..##..\n"
                     "......\n"
                     "......\n";
// Two tiles stacked, (2, 2) and (2, 3): a horizontal crack at y = 24, x in (16, 24).
const char* kPairY = ".....\n"
                     ".....\n"
                     "..#..\n"
                     "..#..\n"
                     ".....\n";
// A 2x2 block, tiles (2..3, 2..3): vertex (24, 24) has four solid tiles around it.
const char* kBlock = "......\n"
                     "......\n"
                     "..##..\n"
                     "..##..\n"
                     "......\n"
                     "......\n";
// A pinch: tiles (2, 2) and (3, 3) touch at vertex (24, 24).
const char* kPinch = "......\n"
                     "......\n"
                     "..#...\n"
                     "...#..\n"
                     "......\n"
                     "......\n";
// An L of three tiles (2, 2), (3, 2), (2, 3): vertex (24, 24) is a concave corner.
const char* kEll = "......\n"
                   "......\n"
                   "..##..\n"
                   "..#...\n"
                   "......\n"
                   "......\n";

std::vector<Violation> check(const char* ascii, std::vector<Vec2<float>> pts, std::vector<int> sides = {}) {
    const TileMap map = mapOf(ascii);
    return checkPolylineF(map, pts, sides);
}

bool fires(const std::vector<Violation>& v, int invariant, const std::string& words) {
    for (const auto& x : v)
        if (x.invariant == invariant && x.what.find(words) != std::string::npos) return true;
    return false;
}

} // namespace

// --- invariant 1 -----------------------------------------------------------------------------

TEST(ExactCheck, BendOffAGridVertexBreaksInvariant1) {
    // Half a pixel above the corner (16, 16); both segments stay in open space.
    const auto v = check(kOne, {{4, 28}, {16, 15.5f}, {28, 12}}, {1});
    EXPECT_TRUE(fires(v, 1, "not on a grid vertex")) << describe(v);
}

TEST(ExactCheck, BendOneUlpOffACornerBreaksInvariant1) {
    const auto v = check(kOne, {{4, 28}, {16, std::nextafter(16.0f, 0.0f)}, {28, 12}}, {1});
    EXPECT_TRUE(fires(v, 1, "not on a grid vertex")) << describe(v);
}

TEST(ExactCheck, BendOnAVertexInOpenSpaceBreaksInvariant1) {
    const auto v = check(kOne, {{0, 20}, {8, 8}, {20, 4}}, {1});
    EXPECT_TRUE(fires(v, 1, "0 solid tiles")) << describe(v);
    EXPECT_TRUE(fires(v, 3, "no solid tile")) << describe(v);
}

TEST(ExactCheck, BendOnAConcaveCornerBreaksInvariant1) {
    const auto v = check(kEll, {{40, 40}, {24, 24}, {40, 26}}, {1});
    EXPECT_TRUE(fires(v, 1, "3 solid tiles")) << describe(v);
}

TEST(ExactCheck, BendBetweenTwoSideBySideTilesBreaksInvariant1) {
    const auto v = check(kPairX, {{10, 10}, {24, 16}, {38, 10}}, {-1});
    EXPECT_TRUE(fires(v, 1, "side by side")) << describe(v);
}

// --- invariant 2 -----------------------------------------------------------------------------

TEST(ExactCheck, SegmentThroughATileBreaksInvariant2) {
    const auto v = check(kOne, {{4, 20}, {30, 20}});
    EXPECT_TRUE(fires(v, 2, "interior of solid tile (2, 2)")) << describe(v);
}

TEST(ExactCheck, SegmentOneUlpIntoATileBreaksInvariant2) {
    // Along the top face y = 16, but end B one ulp below it: the segment dips into the tile.
    const auto v = check(kOne, {{4, 16}, {30, std::nextafter(16.0f, 17.0f)}});
    EXPECT_TRUE(fires(v, 2, "interior of solid tile (2, 2)")) << describe(v);
}

TEST(ExactCheck, SegmentThroughACornerOneUlpDeepBreaksInvariant2) {
    // The line x + y = 32 touches the corner (16, 16); shifting one end by an ulp cuts the tile.
    const auto v = check(kOne, {{4, std::nextafter(28.0f, 29.0f)}, {28, 4}});
    EXPECT_TRUE(fires(v, 2, "interior of solid tile (2, 2)")) << describe(v);
}

TEST(ExactCheck, SegmentAlongAVerticalCrackBreaksInvariant2) {
    const auto v = check(kPairX, {{24, 4}, {24, 30}});
    EXPECT_TRUE(fires(v, 2, "crack between solid tiles (2, 2) | (3, 2)")) << describe(v);
}

TEST(ExactCheck, SegmentAlongAHorizontalCrackBreaksInvariant2) {
    const auto v = check(kPairY, {{4, 24}, {30, 24}});
    EXPECT_TRUE(fires(v, 2, "crack between solid tiles (2, 2) / (2, 3)")) << describe(v);
}

TEST(ExactCheck, PointOnAFullVertexBreaksInvariant2) {
    // A rope of no length sitting on the vertex inside the 2x2 block.
    const auto v = check(kBlock, {{24, 24}, {24, 24}});
    EXPECT_TRUE(fires(v, 2, "end A at (24, 24) lies in the vertex inside four solid tiles")) << describe(v);
    EXPECT_TRUE(fires(v, 2, "segment 0")) << describe(v);
}

TEST(ExactCheck, EndInsideATileBreaksInvariant2) {
    const auto v = check(kOne, {{4, 4}, {std::nextafter(16.0f, 17.0f), 20}});
    EXPECT_TRUE(fires(v, 2, "end B at")) << describe(v);
    EXPECT_TRUE(fires(v, 2, "interior of solid tile (2, 2)")) << describe(v);
}

TEST(ExactCheck, NonFinitePointBreaksInvariant2) {
    const auto v = check(kOne, {{4, 4}, {NAN, 20}});
    EXPECT_TRUE(fires(v, 2, "not finite")) << describe(v);
}

// --- invariant 3 -----------------------------------------------------------------------------

TEST(ExactCheck, ZeroLengthSegmentBreaksInvariant3) {
    // End B sits exactly on its bend.
    const auto v = check(kOne, {{4, 28}, {16, 16}, {16, 16}}, {1});
    EXPECT_TRUE(fires(v, 3, "zero-length segment (end B")) << describe(v);
}

TEST(ExactCheck, StraightBendBreaksInvariant3) {
    const auto v = check(kOne, {{4, 16}, {16, 16}, {30, 16}}, {1});
    EXPECT_TRUE(fires(v, 3, "does not turn")) << describe(v);
}

TEST(ExactCheck, FoldedBackBendBreaksInvariant3) {
    const auto v = check(kOne, {{4, 16}, {16, 16}, {8, 16}}, {1});
    EXPECT_TRUE(fires(v, 3, "folds the rope back")) << describe(v);
}

TEST(ExactCheck, WrongStoredSideBreaksInvariant3) {
    const auto v = check(kOne, {{4, 28}, {16, 16}, {28, 12}}, {-1});
    EXPECT_TRUE(fires(v, 3, "turns +1 but stores side -1")) << describe(v);
    EXPECT_EQ(v.size(), 1u) << describe(v);
}

TEST(ExactCheck, SolidOutsideTheTurnBreaksInvariant3) {
    // The rope bends up over the corner (16, 16) while the tile lies below: nothing holds it.
    const auto v = check(kOne, {{4, 10}, {16, 16}, {30, 10}}, {-1});
    EXPECT_TRUE(fires(v, 3, "no solid tile of the corner lies inside the turn")) << describe(v);
    EXPECT_EQ(v.size(), 1u) << describe(v);
}

TEST(ExactCheck, BendOnThePinchTurningAroundNeitherTileBreaksInvariant3) {
    // At the pinch (24, 24) the rope runs along two faces and turns around the free tile (3, 2).
    const auto v = check(kPinch, {{40, 24}, {24, 24}, {24, 8}}, {1});
    EXPECT_TRUE(fires(v, 3, "no solid tile")) << describe(v);
}

// --- legal ropes ----------------------------------------------------------------------------

TEST(ExactCheck, RopeWrappedAroundACornerPasses) {
    const auto v = check(kOne, {{4, 28}, {16, 16}, {28, 12}}, {1});
    EXPECT_TRUE(v.empty()) << describe(v);
}

TEST(ExactCheck, RopeFlushAlongAWallPasses) {
    // Straight along the top faces of two tiles (not a crack: the tiles above are empty).
    EXPECT_TRUE(check(kPairX, {{4, 16}, {44, 16}}).empty());
    // Along the block's outer left face.
    EXPECT_TRUE(check(kBlock, {{16, 4}, {16, 44}}).empty());
    // Bent at (16, 16): along the top face, then down the left face.
    const auto v = check(kOne, {{40, 16}, {16, 16}, {16, 40}}, {-1});
    EXPECT_TRUE(v.empty()) << describe(v);
}

TEST(ExactCheck, RopeThroughAPinchPasses) {
    // Diagonally through the two free quadrants.
    auto v = check(kPinch, {{16, 32}, {32, 16}});
    EXPECT_TRUE(v.empty()) << describe(v);
    // Along the grid lines through the pinch: each half runs along a face.
    v = check(kPinch, {{8, 24}, {40, 24}});
    EXPECT_TRUE(v.empty()) << describe(v);
    v = check(kPinch, {{24, 8}, {24, 40}});
    EXPECT_TRUE(v.empty()) << describe(v);
}

TEST(ExactCheck, RopeWrappedAroundAPinchPasses) {
    // Around the lower tile (3, 3) at the pinch vertex (24, 24).
    const auto v = check(kPinch, {{12, 36}, {24, 24}, {36, 20}}, {1});
    EXPECT_TRUE(v.empty()) << describe(v);
}

TEST(ExactCheck, RopeTouchingACornerPasses) {
    // The line x + y = 32 touches the tile at its corner (16, 16) only.
    EXPECT_TRUE(check(kOne, {{4, 28}, {28, 4}}).empty());
    // Ending exactly on the corner, and on a face.
    EXPECT_TRUE(check(kOne, {{4, 4}, {16, 16}}).empty());
    EXPECT_TRUE(check(kOne, {{20, 4}, {20, 16}}).empty());
}

TEST(ExactCheck, RopeOutsideTheMapPasses) {
    EXPECT_TRUE(check(kOne, {{-1.0e6f, -3}, {-5, 1.0e6f}}).empty());
    // Along the map's border, and through it.
    EXPECT_TRUE(check(kOne, {{0, -10}, {0, 50}}).empty());
    EXPECT_TRUE(check(kOne, {{-100, 4}, {100, 4}}).empty());
}

TEST(ExactCheck, ConvertsFloatAndFixedExactly) {
    mpq_class q;
    ASSERT_TRUE(toRational(std::nextafter(28.0f, 29.0f), q));
    EXPECT_EQ(q, mpq_class(28) + mpq_class(1, 1 << 19)); // an ulp at 28 is 2^-19
    ASSERT_TRUE(toRational(Fixed::fromRaw(3), q));
    EXPECT_EQ(q, mpq_class(3, 65536));
    ASSERT_TRUE(toRational(Fixed::fromRaw(-65536 * 5 - 1), q));
    EXPECT_EQ(q, mpq_class(-5) - mpq_class(1, 65536));
    EXPECT_FALSE(toRational(Fixed::highest(), q));
    EXPECT_FALSE(toRational(INFINITY, q));
}

TEST(ExactCheck, ChecksARopeThroughThePublicApi) {
    const TileMap map = mapOf(kOne);
    RopeDef<float> def;
    def.endA = {4, 28};
    def.endB = {28, 12};
    def.bends = {{16, 16}};
    def.length = 40.0f;
    auto rope = Rope::create(def, &map);
    ASSERT_TRUE(rope.ok()) << rope.error().message;
    EXPECT_EQ(describe(checkRope(map, rope.value())), "");

    RopeDef<Fixed> fdef;
    fdef.endA = {Fixed{4}, Fixed{28}};
    fdef.endB = {Fixed{28}, Fixed{12}};
    fdef.bends = {{Fixed{16}, Fixed{16}}};
    fdef.length = Fixed{40};
    auto frope = BasicRope<Fixed>::create(fdef, &map);
    ASSERT_TRUE(frope.ok()) << frope.error().message;
    EXPECT_EQ(describe(checkRope(map, frope.value())), "");
}

// --- moving boxes -----------------------------------------------------------------------------

namespace {
// A box off the grid in open space: (30.5, 10.25) to (38.5, 20.25) px, right of kOne's tile.
const Box<float> kFreeBox{{30.5f, 10.25f}, {38.5f, 20.25f}};
// A box flush against kOne's tile from the left: (10, 4) to (16, 20) px.
const Box<float> kFlushBox{{10, 4}, {16, 20}};

std::vector<Violation> checkBoxes(const char* ascii, std::vector<Box<float>> boxes, std::vector<Vec2<float>> pts,
                                  std::vector<int> sides = {}) {
    const TileMap map = mapOf(ascii);
    return checkPolylineF(map, boxes, pts, sides);
}
} // namespace

TEST(ExactCheck, SegmentThroughABoxBreaksInvariant2) {
    EXPECT_TRUE(fires(checkBoxes(kOne, {kFreeBox}, {{28, 15}, {39, 15}}), 2, "moving box"));
    // An ulp of a float into the box's top face.
    const float below = std::nextafter(10.25f, 11.0f);
    EXPECT_TRUE(fires(checkBoxes(kOne, {kFreeBox}, {{28, below}, {39, below}}), 2, "moving box"));
    // The tiles alone see nothing.
    EXPECT_TRUE(check(kOne, {{28, 15}, {39, 15}}).empty());
}

TEST(ExactCheck, RopeFlushAlongABoxFacePasses) {
    for (const std::vector<Vec2<float>>& flush :
         {std::vector<Vec2<float>>{{28, 10.25f}, {39, 10.25f}}, std::vector<Vec2<float>>{{38.5f, 2}, {38.5f, 39}},
          std::vector<Vec2<float>>{{28.5f, 12.25f}, {32.5f, 8.25f}}}) {
        const auto v = checkBoxes(kOne, {kFreeBox}, flush);
        EXPECT_TRUE(v.empty()) << describe(v);
    }
}

TEST(ExactCheck, RopeWrappedAroundABoxCornerPasses) {
    // Round the top-right corner (38.5, 10.25), turning +1 (clockwise on screen, y down).
    const auto v = checkBoxes(kOne, {kFreeBox}, {{28, 4}, {38.5f, 10.25f}, {39, 30}}, {1});
    EXPECT_TRUE(v.empty()) << describe(v);
    // The same corner turned the other way has the box outside the turn.
    EXPECT_TRUE(fires(checkBoxes(kOne, {kFreeBox}, {{28, 4}, {38.5f, 10.25f}, {39, 2}}, {-1}), 3, "inside the turn"));
    // An ulp off the corner: on no vertex and no corner.
    EXPECT_TRUE(fires(checkBoxes(kOne, {kFreeBox}, {{28, 4}, {38.5f, std::nextafter(10.25f, 0.0f)}, {39, 30}}, {1}), 1,
                      "box corner"));
}

TEST(ExactCheck, EndOnABoxFacePassesAndInsideBreaksInvariant2) {
    auto v = checkBoxes(kOne, {kFreeBox}, {{35, 20.25f}, {35, 39}});
    EXPECT_TRUE(v.empty()) << describe(v);
    v = checkBoxes(kOne, {kFreeBox}, {{35, 15}, {35, 39}});
    EXPECT_TRUE(fires(v, 2, "end A")) << describe(v);
}

TEST(ExactCheck, BoxFlushOnATileMakesASeamAndNoCorners) {
    // Along x = 16 between the box's right face and the tile's left face.
    EXPECT_TRUE(fires(checkBoxes(kOne, {kFlushBox}, {{16, 17}, {16, 19}}), 2, "seam"));
    // Below the box it is the tile's face alone.
    auto v = checkBoxes(kOne, {kFlushBox}, {{16, 21}, {16, 39}});
    EXPECT_TRUE(v.empty()) << describe(v);
    // The box's corner (16, 20) on the tile's face; the tile's corner (16, 16) on the box's face.
    EXPECT_TRUE(fires(checkBoxes(kOne, {kFlushBox}, {{30, 39}, {16, 20}, {4, 30}}, {1}), 1, "convex corner of the"));
    EXPECT_TRUE(fires(checkBoxes(kOne, {kFlushBox}, {{28, 4}, {16, 16}, {4, 8}}, {1}), 1, "convex corner of the"));
    // Its free corner (16, 4) is one.
    v = checkBoxes(kOne, {kFlushBox}, {{4, 0}, {16, 4}, {20, 12}}, {1});
    EXPECT_TRUE(v.empty()) << describe(v);
}

TEST(ExactCheck, TwoBoxesFaceToFaceMakeASeamAndCornerToCornerAPinch) {
    EXPECT_TRUE(fires(checkBoxes(kOne, {{{30, 26}, {34, 36}}, {{34, 28}, {38, 34}}}, {{34, 25}, {34, 37}}), 2, "seam"));
    const auto v = checkBoxes(kOne, {{{28, 28}, {33, 33}}, {{33, 33}, {38, 38}}}, {{28, 38}, {38, 28}});
    EXPECT_TRUE(v.empty()) << describe(v);
}

TEST(ExactCheck, ChecksARopeAgainstBoxesThroughThePublicApi) {
    const TileMap map = mapOf(kOne);
    RopeDef<Fixed> def;
    def.endA = {Fixed{28}, Fixed{15}};
    def.endB = {Fixed{39}, Fixed{15}};
    def.length = Fixed{11};
    auto rope = BasicRope<Fixed>::create(def, &map);
    ASSERT_TRUE(rope.ok()) << rope.error().message;
    const std::vector<Box<Fixed>> boxes{{{Fixed{30}, Fixed{10}}, {Fixed{38}, Fixed{20}}}};
    EXPECT_TRUE(fires(checkRope(map, std::span<const Box<Fixed>>(boxes), rope.value()), 2, "moving box"));
    EXPECT_EQ(describe(checkRope(map, std::span<const Box<Fixed>>{}, rope.value())), "");
}
