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
    for (Vec2<double> bad : {Vec2<double>{nan, 4}, Vec2<double>{4, inf}, Vec2<double>{-inf, -inf}, Vec2<double>{1e30, 4},
                             Vec2<double>{4, -1e300}}) {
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
