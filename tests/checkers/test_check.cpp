// The independent checker (check.hpp): what it reports for ropes that keep and break the
// invariants, and that hostile points are reported, never read as tile indices.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "umirope_tools/check.hpp"

using namespace umirope;

namespace {
// One solid tile at (2, 2): the square (16, 16) to (24, 24) px.
TileMap oneBlock() {
    TileMap m = TileMap::create(6, 6, 8).value();
    m.setSolid(2, 2, true);
    return m;
}
} // namespace

TEST(Checker, RopeRoundACornerHoldsAndOneThroughTheTileDoesNot) {
    const TileMap m = oneBlock();
    // From above-left, round the block's top-right corner (24, 16), down its right side.
    EXPECT_TRUE(checkRopePolyline(m, {{4, 12}, {24, 16}, {28, 40}}).empty());
    const auto through = checkRopePolyline(m, {{10, 20}, {30, 20}});
    ASSERT_EQ(through.size(), 1u);
    EXPECT_EQ(through[0].invariant, 2);
    const auto offCorner = checkRopePolyline(m, {{4, 4}, {12, 12}, {40, 4}});
    ASSERT_FALSE(offCorner.empty());
    EXPECT_EQ(offCorner[0].invariant, 1);
    // Round the corner the wrong way: the solid is outside the turn.
    const auto slack = checkRopePolyline(m, {{40, 12}, {24, 16}, {40, 20}});
    ASSERT_FALSE(slack.empty());
    EXPECT_EQ(slack[0].invariant, 3);
}

TEST(Checker, HostilePointsAreReportedNotIndexed) {
    const TileMap m = oneBlock();
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (Vec2<double> bad : {Vec2<double>{nan, 4}, Vec2<double>{4, inf}, Vec2<double>{-inf, -inf},
                             Vec2<double>{1e30, 4}, Vec2<double>{4, -1e300}}) {
        for (std::size_t at : {std::size_t{0}, std::size_t{1}, std::size_t{2}}) {
            std::vector<Vec2<double>> pts = {{4, 12}, {24, 16}, {28, 40}};
            pts[at] = bad;
            const auto v = checkRopePolyline(m, pts);
            ASSERT_FALSE(v.empty()) << bad.x << ", " << bad.y << " at " << at;
            EXPECT_EQ(v[0].invariant, 2);
            EXPECT_NE(v[0].what.find("not finite or is over"), std::string::npos) << v[0].what;
        }
        EXPECT_TRUE(segmentCrossesSolid(m, {4, 4}, bad)) << "nothing can be vouched for";
        EXPECT_FALSE(pointInSolid(m, bad));
    }
    // A bend far off the map but finite and sane: reported as off the map.
    const auto far = checkRopePolyline(m, {{4, 4}, {8.0 * 1e9, 8.0 * 1e9}, {4, 40}});
    ASSERT_FALSE(far.empty());
}

// --- Moving boxes ------------------------------------------------------------------------------

namespace {
// A box off the grid in open space beside oneBlock's tile: (30.5, 10.25) to (40.5, 20.25) px.
const Box<double> kFreeBox{{30.5, 10.25}, {40.5, 20.25}};
// A box flush against the tile's left face: (10, 4) to (16, 20) px; its bottom-right corner
// (16, 20) lies on that face and the tile's top-left corner (16, 16) on the box's right face.
const Box<double> kFlushBox{{10, 4}, {16, 20}};

bool has(const std::vector<InvariantViolation>& v, int invariant) {
    for (const auto& x : v)
        if (x.invariant == invariant) return true;
    return false;
}

std::string text(const std::vector<InvariantViolation>& v) {
    std::string s;
    for (const auto& x : v) {
        s += '[';
        s += std::to_string(x.invariant);
        s += "] ";
        s += x.what;
        s += "; ";
    }
    return s;
}
} // namespace

TEST(Checker, SegmentThroughABoxIsCaughtAndOneAlongItsFacePasses) {
    const TileMap m = oneBlock();
    const std::vector<Box<double>> boxes{kFreeBox};
    const auto through = checkRopePolyline(m, boxes, {{28, 15}, {44, 15}});
    EXPECT_TRUE(has(through, 2)) << text(through);
    EXPECT_TRUE(segmentCrossesBoxes(m, boxes, {28, 15}, {44, 15}));
    // Diagonally through a corner, deeper than the tolerance.
    EXPECT_TRUE(segmentCrossesBoxes(m, boxes, {29.5, 12.25}, {32.5, 9.25}));
    // Flush along the top face, the bottom face, down the left face; through its corner only.
    for (const std::vector<Vec2<double>>& flush :
         {std::vector<Vec2<double>>{{28, 10.25}, {44, 10.25}}, std::vector<Vec2<double>>{{28, 20.25}, {44, 20.25}},
          std::vector<Vec2<double>>{{30.5, 4}, {30.5, 40}}, std::vector<Vec2<double>>{{28.5, 12.25}, {32.5, 8.25}}}) {
        const auto v = checkRopePolyline(m, boxes, flush);
        EXPECT_TRUE(v.empty()) << text(v);
    }
    // The tiles-only overload knows nothing of the box.
    EXPECT_TRUE(checkRopePolyline(m, {{28, 15}, {44, 15}}).empty());
}

TEST(Checker, BendOnABoxCornerPassesAndTheWrongTurnDoesNot) {
    const TileMap m = oneBlock();
    const std::vector<Box<double>> boxes{kFreeBox};
    // From above-left round the top-right corner (40.5, 10.25) and down past the box.
    const auto round = checkRopePolyline(m, boxes, {{28, 4}, {40.5, 10.25}, {44, 30}});
    EXPECT_TRUE(round.empty()) << text(round);
    // The same corner turned the other way: the box is outside the turn.
    const auto slack = checkRopePolyline(m, boxes, {{28, 4}, {40.5, 10.25}, {44, 2}});
    EXPECT_TRUE(has(slack, 3)) << text(slack);
    // A bend an ulp of a double off the corner is on no corner.
    const auto off = checkRopePolyline(m, boxes, {{28, 4}, {40.5, 10.25 - 1e-9}, {44, 30}});
    EXPECT_TRUE(has(off, 1)) << text(off);
    // Without the box there is nothing to bend round.
    const auto gone = checkRopePolyline(m, std::vector<Box<double>>{}, {{28, 4}, {40.5, 10.25}, {44, 30}});
    EXPECT_TRUE(has(gone, 1)) << text(gone);
    // The tile's own corner is still a corner with the box about.
    const auto tile = checkRopePolyline(m, boxes, {{4, 12}, {24, 16}, {28, 40}});
    EXPECT_TRUE(tile.empty()) << text(tile);
}

TEST(Checker, EndOnABoxFacePassesAndOneInsideDoesNot) {
    const TileMap m = oneBlock();
    const std::vector<Box<double>> boxes{kFreeBox};
    const auto resting = checkRopePolyline(m, boxes, {{35, 20.25}, {35, 40}});
    EXPECT_TRUE(resting.empty()) << text(resting);
    const auto onTop = checkRopePolyline(m, boxes, {{44, 2}, {35, 10.25}});
    EXPECT_TRUE(onTop.empty()) << text(onTop);
    const auto inside = checkRopePolyline(m, boxes, {{35, 15}, {35, 15}});
    EXPECT_TRUE(has(inside, 4)) << text(inside);
    EXPECT_TRUE(pointInScenery(m, boxes, {35, 15}));
    EXPECT_FALSE(pointInScenery(m, boxes, {35, 20.25}));
    EXPECT_TRUE(pointInScenery(m, boxes, {20, 20})); // in the tile
}

TEST(Checker, BoxFlushOnATileMakesASeamAndNoCorners) {
    const TileMap m = oneBlock();
    const std::vector<Box<double>> boxes{kFlushBox};
    // Along x = 16 between the box and the tile: inside the union.
    const auto seam = checkRopePolyline(m, boxes, {{16, 17}, {16, 19}});
    EXPECT_TRUE(has(seam, 2)) << text(seam);
    EXPECT_TRUE(has(seam, 4)) << text(seam); // both ends are on the seam too
    // Along x = 16 below the box: the tile's face alone, free.
    const auto face = checkRopePolyline(m, boxes, {{16, 21}, {16, 40}});
    EXPECT_TRUE(face.empty()) << text(face);
    // The box's corner on the tile's face, and the tile's corner under the box's face: no corners.
    const auto boxCorner = checkRopePolyline(m, boxes, {{30, 40}, {16, 20}, {4, 30}});
    EXPECT_TRUE(has(boxCorner, 1)) << text(boxCorner);
    const auto tileCorner = checkRopePolyline(m, boxes, {{28, 4}, {16, 16}, {4, 8}});
    EXPECT_TRUE(has(tileCorner, 1)) << text(tileCorner);
    // The box's free top-right corner (16, 4) is one.
    const auto free = checkRopePolyline(m, boxes, {{4, 0}, {16, 4}, {20, 12}});
    EXPECT_TRUE(free.empty()) << text(free);
}

TEST(Checker, TwoBoxesFaceToFaceMakeASeam) {
    const TileMap m = oneBlock();
    const std::vector<Box<double>> boxes{{{30, 30}, {36, 40}}, {{36, 32}, {44, 38}}};
    const auto seam = checkRopePolyline(m, boxes, {{36, 28}, {36, 42}});
    EXPECT_TRUE(has(seam, 2)) << text(seam);
    EXPECT_TRUE(segmentCrossesBoxes(m, boxes, {36, 33}, {36, 37}));
    EXPECT_FALSE(segmentCrossesBoxes(m, boxes, {36, 28}, {36, 31.9}));
    // Two corners touching diagonally are a pinch: a rope passes between them.
    const std::vector<Box<double>> pinch{{{30, 30}, {36, 36}}, {{36, 36}, {42, 42}}};
    const auto through = checkRopePolyline(m, pinch, {{30, 42}, {42, 30}});
    EXPECT_TRUE(through.empty()) << text(through);
}

TEST(Checker, RopeOfAWorldIsCheckedAgainstItsBoxes) {
    const TileMap m = oneBlock();
    RopeDef<float> def{.endA = {28, 15}, .endB = {44, 15}, .length = 16.0f};
    auto rope = Rope::create(def, &m);
    ASSERT_TRUE(rope.ok()) << rope.error().message;
    const std::vector<Box<float>> boxes{{{30.5f, 10.25f}, {40.5f, 20.25f}}};
    EXPECT_TRUE(has(checkRope(m, std::span<const Box<float>>(boxes), rope.value()), 2));
    EXPECT_TRUE(checkRope(m, std::span<const Box<float>>{}, rope.value()).empty());
}
