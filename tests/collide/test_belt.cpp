// Conveyor belts (belt.hpp): a point resting on a belt's top face is carried along it and stops
// at the belt's end; World::step carries a rope's locked ends so the rope wraps on the way.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "umirope/umirope.hpp"
#include "umirope_tools/check.hpp"

using namespace umirope;

namespace {

// 20x10 tiles of 8 px: a block at (8, 4) and a belt on row 8 from column 2 to 12 (x 16..104 px,
// top face y = 64 px) moving right at 1 px/frame.
TileMap beltUnderABlock() {
    TileMap m = TileMap::create(20, 10).value();
    m.setSolid(8, 4, true);
    for (int cx = 2; cx <= 12; ++cx) EXPECT_TRUE(m.setBelt(cx, 8, 1.0f));
    return m;
}

} // namespace

TEST(Belt, CarriesAPointAlongItsTopAndStopsAtItsEnd) {
    const TileMap m = beltUnderABlock();
    Vec2<float> p{100.5f, 64.0f};
    p = carryOnBelt(m, p);
    EXPECT_EQ(p, (Vec2<float>{101.5f, 64.0f}));
    for (int i = 0; i < 10; ++i) p = carryOnBelt(m, p);
    EXPECT_EQ(p, (Vec2<float>{104.0f, 64.0f})); // the right edge of column 12: the belt's end
    EXPECT_EQ(carryOnBelt(m, p), p);            // and it stays there
    // Off the top line, off the belt, or not finite: not moved.
    EXPECT_EQ(carryOnBelt(m, Vec2<float>{50.0f, 64.5f}), (Vec2<float>{50.0f, 64.5f}));
    EXPECT_EQ(carryOnBelt(m, Vec2<float>{8.0f, 64.0f}), (Vec2<float>{8.0f, 64.0f}));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Vec2<float> bad = carryOnBelt(m, Vec2<float>{nan, 64.0f});
    EXPECT_TRUE(std::isnan(bad.x));
    EXPECT_FALSE(beltUnder(m, Vec2<float>{nan, 64.0f}).has_value());
    EXPECT_FALSE(beltUnder(m, Vec2<float>{std::numeric_limits<float>::infinity(), 64.0f}).has_value());
}

TEST(Belt, LeftBeltsStopAtTheirLeftEndAndCoveredFacesDoNotCarry) {
    TileMap m = TileMap::create(10, 4).value();
    for (int cx = 3; cx <= 5; ++cx) ASSERT_TRUE(m.setBelt(cx, 2, -2.5f));
    Vec2<float> p{44.0f, 16.0f}; // the right end of column 5: rests on the belt
    for (int i = 0; i < 10; ++i) p = carryOnBelt(m, p);
    EXPECT_EQ(p, (Vec2<float>{24.0f, 16.0f})); // the left edge of column 3
    // A tile on top of column 4 covers its face: a point there is not carried, and the run from
    // column 5 ends at column 5's left edge.
    m.setSolid(4, 1, true);
    EXPECT_FALSE(beltUnder(m, Vec2<float>{36.0f, 16.0f}).has_value());
    EXPECT_EQ(carryOnBelt(m, Vec2<float>{42.0f, 16.0f}), (Vec2<float>{40.0f, 16.0f}));
    // Two belts meeting head-on hold a point at their joint.
    TileMap meet = TileMap::create(4, 2).value();
    ASSERT_TRUE(meet.setBelt(1, 1, 1.0f));
    ASSERT_TRUE(meet.setBelt(2, 1, -1.0f));
    EXPECT_EQ(carryOnBelt(meet, Vec2<float>{15.5f, 8.0f}), (Vec2<float>{16.0f, 8.0f}));
    EXPECT_EQ(carryOnBelt(meet, Vec2<float>{16.0f, 8.0f}), (Vec2<float>{16.0f, 8.0f}));
}

TEST(Belt, FixedPointCarriesExactlyLikeFloatOnTheGrid) {
    const TileMap m = beltUnderABlock();
    Vec2<Fixed> p{Fixed{100}, Fixed{64}};
    for (int i = 0; i < 3; ++i) p = carryOnBelt(m, p);
    EXPECT_EQ(p.x, Fixed{103});
    for (int i = 0; i < 3; ++i) p = carryOnBelt(m, p);
    EXPECT_EQ(p.x, Fixed{104});
    EXPECT_EQ(p.y, Fixed{64});
}

TEST(Belt, RefusesNonFiniteAndAbsurdSpeeds) {
    TileMap m = TileMap::create(4, 4).value();
    EXPECT_FALSE(m.setBelt(1, 1, std::numeric_limits<float>::quiet_NaN()));
    EXPECT_FALSE(m.setBelt(1, 1, std::numeric_limits<float>::infinity()));
    EXPECT_FALSE(m.setBelt(1, 1, TileMap::kMaxBeltSpeed * 2.0f));
    EXPECT_FALSE(m.setBelt(9, 1, 1.0f)); // outside the map
    EXPECT_EQ(m.beltCount(), 0u);
    EXPECT_FALSE(beltUnder(m, Vec2<float>{12.0f, 8.0f}).has_value());
}

TEST(Belt, ALureCarriedByABeltWithTheRopeWrappingOnTheWay) {
    // End A is hooked on the belt's top at x = 24 px; end B is held up right of the block. The
    // belt carries A under the block: the line catches on the block's top-left corner (64, 32),
    // then its lower-left one, and A stops at the belt's end, x = 104 px.
    World w = World::create(WorldDef<float>{{0.0f, 0.0f}}, beltUnderABlock()).value();
    RopeDef<float> def{.endA = {24.0f, 64.0f}, .endB = {90.0f, 10.0f}, .length = 200.0f};
    def.kindA = def.kindB = EndKind::Hooked;
    def.mode = RopeMode::Rope;
    const RopeId id = w.createRope(def).value();
    bool bentAtTopLeft = false;
    int framesAtEnd = 0;
    for (int frame = 0; frame < 120; ++frame) {
        w.step();
        const Rope& r = w.rope(id);
        for (const auto& b : r.bends()) bentAtTopLeft |= b.point == Vec2<float>{64.0f, 32.0f};
        EXPECT_TRUE(checkRope(*w.map(), r).empty()) << "frame " << frame;
        EXPECT_EQ(r.endB().position, (Vec2<float>{90.0f, 10.0f}));
        EXPECT_EQ(r.endA().position.y, 64.0f);
        if (r.endA().position.x == 104.0f) ++framesAtEnd;
    }
    EXPECT_TRUE(bentAtTopLeft);
    EXPECT_EQ(w.rope(id).endA().position, (Vec2<float>{104.0f, 64.0f}));
    EXPECT_EQ(framesAtEnd, 120 - 80 + 1); // reached on frame 80 (80 px at 1 px/frame), then held
    EXPECT_FALSE(w.rope(id).bends().empty());
}

TEST(Belt, FreeEndsAndMapsWithoutBeltsAreNotCarried) {
    World w = World::create(WorldDef<float>{{0.0f, 0.0f}}, beltUnderABlock()).value();
    RopeDef<float> def{.endA = {24.0f, 64.0f},
                       .endB = {24.0f, 20.0f},
                       .length = 44.0f,
                       .kindA = EndKind::Free,
                       .kindB = EndKind::Hooked};
    const RopeId id = w.createRope(def).value();
    w.step();
    EXPECT_EQ(w.rope(id).endA().position.x, 24.0f); // a free end has no friction with the belt
}
