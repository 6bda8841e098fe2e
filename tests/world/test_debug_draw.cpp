// debug_draw.hpp: what a game's drawer is handed for a world it knows, counted by kind and
// checked where the geometry fixes the answer (a lone tile's four faces, a slope beside a
// square, a rope over a pulley, a box's sides).
#include <gtest/gtest.h>

#include <map>
#include <utility>
#include <vector>

#include "support/scenes.hpp"
#include "umirope/debug_draw.hpp"
#include "umirope/world.hpp"

namespace {

using namespace umirope;
using umirope::testing::mapOf;

struct Recorder : DebugDraw {
    std::map<DebugKind, std::vector<std::pair<Vec2<float>, Vec2<float>>>> segments;
    std::map<DebugKind, std::vector<Vec2<float>>> points;
    void segment(Vec2<float> a, Vec2<float> b, DebugKind kind) override { segments[kind].push_back({a, b}); }
    void point(Vec2<float> p, DebugKind kind) override { points[kind].push_back(p); }
    std::size_t count(DebugKind kind) const { return segments.count(kind) ? segments.at(kind).size() : 0; }
};

TEST(DebugDraw, ALoneTileShowsItsFourFacesAndTouchingTilesHideTheirShared) {
    Recorder one;
    drawScenery(mapOf("...\n.#.\n...\n"), one);
    EXPECT_EQ(one.count(DebugKind::Face), 4u);
    // Its top face runs along y = 8 from x = 8 to 16.
    bool top = false;
    for (const auto& [a, b] : one.segments[DebugKind::Face])
        top = top || (a == Vec2<float>{8.0f, 8.0f} && b == Vec2<float>{16.0f, 8.0f});
    EXPECT_TRUE(top);
    // Two squares side by side: the face between them is inside the solid.
    Recorder two;
    drawScenery(mapOf("....\n.##.\n....\n"), two);
    EXPECT_EQ(two.count(DebugKind::Face), 6u);
}

TEST(DebugDraw, ASlopeShowsItsLegsAndDiagonalAndLeavesTheSquareBesideItsFace) {
    // '#' then '/' (◢, solid bottom-right): the slope's left side is only a corner, so the
    // square's right face borders free space; the slope's legs are its right and bottom sides.
    Recorder r;
    drawScenery(mapOf("#/\n"), r);
    EXPECT_EQ(r.count(DebugKind::Face), 6u);
    ASSERT_EQ(r.count(DebugKind::Slope), 1u);
    EXPECT_EQ(r.segments[DebugKind::Slope][0].first, (Vec2<float>{8.0f, 8.0f}));
    EXPECT_EQ(r.segments[DebugKind::Slope][0].second, (Vec2<float>{16.0f, 0.0f}));
    // Facing legs of two slopes ('\' ◣ then '/' ◢ share no whole side; '/' then '\' do).
    Recorder valley, hill;
    drawScenery(mapOf("\\/\n"), valley);
    drawScenery(mapOf("/\\\n"), hill);
    EXPECT_EQ(valley.count(DebugKind::Face), 4u); // each its outer leg and its bottom
    EXPECT_EQ(hill.count(DebugKind::Face), 2u);   // the bottoms: the legs meet inside the hill
}

TEST(DebugDraw, ABeltTopIsDrawnAsBelt) {
    Recorder r;
    drawScenery(mapOf("...\n>>#\n"), r);
    EXPECT_EQ(r.count(DebugKind::Belt), 2u);
}

TEST(DebugDraw, TheWorldDrawsBoxesAndEachRopesSegmentsBendsAndEnds) {
    World world = World::create(WorldDef<float>{}, mapOf("..........\n..........\n..........\n")).value();
    (void)world.createBox({{60.0f, 4.0f}, {8.0f, 4.0f}}).value();
    RopeDef<float> def;
    def.endA = {4.0f, 4.0f};
    def.endB = {40.0f, 20.0f};
    def.length = 50.0f;
    def.kindA = EndKind::Hooked;
    (void)world.createRope(def).value();
    Recorder r;
    drawWorld(world, r);
    EXPECT_EQ(r.count(DebugKind::Face), 0u); // no tiles
    EXPECT_EQ(r.count(DebugKind::BoxFace), 4u);
    ASSERT_EQ(r.count(DebugKind::Segment), 1u);
    EXPECT_EQ(r.segments[DebugKind::Segment][0].first, def.endA);
    EXPECT_EQ(r.segments[DebugKind::Segment][0].second, def.endB);
    EXPECT_EQ(r.points[DebugKind::HeldEnd].size(), 1u);
    EXPECT_EQ(r.points[DebugKind::FreeEnd].size(), 1u);
    EXPECT_EQ(r.points.count(DebugKind::Bend), 0u);
}

TEST(DebugDraw, APulleyLineDrawsTwoSegmentsAndItsBend) {
    World world = World::create(WorldDef<float>{}).value();
    RopeDef<float> def;
    def.endA = {0.0f, 0.0f};
    def.bends = {{30.0f, 0.0f}};
    def.endB = {30.0f, 40.0f};
    def.length = 70.0f;
    def.kindA = EndKind::Hooked;
    (void)world.createRope(def).value();
    Recorder r;
    drawWorld(world, r);
    ASSERT_EQ(r.count(DebugKind::Segment), 2u);
    EXPECT_EQ(r.segments[DebugKind::Segment][1].first, (Vec2<float>{30.0f, 0.0f}));
    ASSERT_EQ(r.points[DebugKind::Bend].size(), 1u);
    EXPECT_EQ(r.points[DebugKind::Bend][0], (Vec2<float>{30.0f, 0.0f}));
}

} // namespace
