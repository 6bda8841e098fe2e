// World::events(): what a game reads after a step. Each case makes one thing happen and checks
// the event that says so (kind, cause, end, place, what was hit); the sweep checks that the
// events and every rope's RopeStats tell the same story, frame by frame, among moving boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "support/scenes.hpp"
#include "umirope/umirope.hpp"
#include "umirope_tools/cave.hpp"

namespace {

using namespace umirope;
using umirope::testing::eventsOfKind;
using umirope::testing::mapOf;

// A block of 2 x 2 tiles at (32..48, 32..48) px in a 12 x 12 room of 8 px tiles, walled below.
TileMap blockRoom() {
    return mapOf("............\n"
                 "............\n"
                 "............\n"
                 "............\n"
                 "....##......\n"
                 "....##......\n"
                 "............\n"
                 "............\n"
                 "............\n"
                 "............\n"
                 "............\n"
                 "############\n");
}

TEST(Events, ADrivenEndWrapsACornerAndUnwrapsOffItWithTheEndMoveAsCause) {
    World w = World::create(WorldDef<float>{}, blockRoom()).value();
    RopeDef<float> d{.endA = {40.0f, 20.0f}, .endB = {60.0f, 20.0f}, .length = 200.0f, .mode = RopeMode::Rope};
    d.kindA = EndKind::Hooked;
    d.kindB = EndKind::Driven;
    const RopeId id = w.createRope(d).value();
    // B goes down to the right of the block: the line from A catches its top-right corner.
    ASSERT_TRUE(w.driveEnd(id, RopeEnd::B, {60.0f, 60.0f}).ok());
    const auto wraps = eventsOfKind(w, EventKind::Wrapped);
    ASSERT_EQ(wraps.size(), 1u);
    EXPECT_EQ(wraps[0].rope, id);
    EXPECT_EQ(wraps[0].end, RopeEnd::B);
    EXPECT_EQ(wraps[0].cause, EventCause::EndMove);
    EXPECT_EQ(wraps[0].point, (Vec2<float>{48.0f, 32.0f}));
    // A call's events stay for the step after it, then go with that step's.
    w.step();
    EXPECT_EQ(eventsOfKind(w, EventKind::Wrapped).size(), 1u);
    w.step();
    EXPECT_TRUE(eventsOfKind(w, EventKind::Wrapped).empty());
    ASSERT_TRUE(w.driveEnd(id, RopeEnd::B, {60.0f, 20.0f}).ok());
    const auto unwraps = eventsOfKind(w, EventKind::Unwrapped);
    ASSERT_EQ(unwraps.size(), 1u);
    EXPECT_EQ(unwraps[0].point, (Vec2<float>{48.0f, 32.0f}));
    EXPECT_EQ(unwraps[0].end, RopeEnd::B);
    EXPECT_EQ(w.rope(id).stats().wraps, 1u);
    EXPECT_EQ(w.rope(id).stats().unwraps, 1u);
}

TEST(Events, AFallingEndStoppedByTheFloorSaysWhichTileAndItsNormal) {
    World w = World::create(WorldDef<float>{{0.0f, 0.5f}}, blockRoom()).value();
    RopeDef<float> d{.endA = {84.0f, 4.0f}, .endB = {84.0f, 40.0f}, .length = 200.0f, .mode = RopeMode::Rope};
    d.kindA = EndKind::Hooked;
    const RopeId id = w.createRope(d).value();
    std::vector<RopeEvent<float>> blocks;
    for (int f = 0; f < 60 && blocks.empty(); ++f) {
        w.step();
        blocks = eventsOfKind(w, EventKind::EndBlocked);
    }
    ASSERT_EQ(blocks.size(), 1u);
    EXPECT_EQ(blocks[0].rope, id);
    EXPECT_EQ(blocks[0].end, RopeEnd::B);
    EXPECT_EQ(blocks[0].point, (Vec2<float>{84.0f, 88.0f})); // on the floor's top, y = 11 tiles
    EXPECT_EQ(blocks[0].normal, (Vec2<float>{0.0f, -1.0f}));
    EXPECT_EQ(blocks[0].hit, DriveHit::Tile);
    EXPECT_EQ(blocks[0].tileX, 10);
    EXPECT_EQ(blocks[0].tileY, 11);
    EXPECT_EQ(blocks[0].shape, TileShape::Full);
    EXPECT_EQ(w.rope(id).endB().position, blocks[0].point);
}

// BoxAndLine in an open room of 30 x 20 tiles.
umirope::testing::BoxAndLine boxScene(Vec2<float> b, EndKind kind) {
    return {World::create(WorldDef<float>{}, TileMap::create(30, 20).value()).value(), b, kind};
}

TEST(Events, ABoxCarryingAHookedEndAndPushingADrivenOneSaysSoOnceAFrame) {
    umirope::testing::BoxAndLine hooked = boxScene({80.0f, 44.0f}, EndKind::Hooked);
    // A fast box: its step is split into parts, but the end is carried once this frame.
    ASSERT_TRUE(hooked.world.moveBox(hooked.box, {200.0f, 40.0f}).ok());
    hooked.world.step();
    const auto carried = eventsOfKind(hooked.world, EventKind::EndCarried);
    ASSERT_EQ(carried.size(), 1u);
    EXPECT_EQ(carried[0].box, hooked.box);
    EXPECT_EQ(carried[0].end, RopeEnd::B);
    EXPECT_EQ(carried[0].cause, EventCause::Box);
    EXPECT_EQ(carried[0].point, (Vec2<float>{200.0f, 44.0f}));

    umirope::testing::BoxAndLine driven = boxScene({76.0f, 44.0f}, EndKind::Driven);
    ASSERT_TRUE(driven.world.moveBox(driven.box, {72.0f, 40.0f}).ok());
    driven.world.step();
    const auto pushed = eventsOfKind(driven.world, EventKind::EndPushed);
    ASSERT_EQ(pushed.size(), 1u);
    EXPECT_EQ(pushed[0].box, driven.box);
    EXPECT_EQ(pushed[0].point, (Vec2<float>{72.0f, 44.0f}));
    EXPECT_TRUE(eventsOfKind(driven.world, EventKind::EndCarried).empty());
}

TEST(Events, ABoxSweepingIntoTheLineWrapsItWithTheBoxAsCause) {
    World w = World::create(WorldDef<float>{}, TileMap::create(200, 64).value()).value();
    RopeDef<float> d{.endA = {256.0f, 64.0f}, .endB = {256.0f, 264.0f}, .length = 200.0f};
    d.kindA = d.kindB = EndKind::Hooked;
    const RopeId id = w.createRope(d).value();
    const BoxId box = w.createBox(BoxDef<float>{{200.0f, 150.0f}, {32.0f, 24.0f}}).value();
    ASSERT_TRUE(w.moveBox(box, {280.0f, 150.0f}).ok());
    w.step();
    const auto wraps = eventsOfKind(w, EventKind::Wrapped);
    ASSERT_GE(wraps.size(), 1u);
    for (const auto& e : wraps) EXPECT_EQ(e.cause, EventCause::Box);
    EXPECT_EQ(wraps.size(), w.rope(id).stats().wraps);
    // The bend the line keeps is one the events named.
    ASSERT_GE(w.rope(id).bends().size(), 1u);
    bool named = false;
    for (const auto& e : wraps) named = named || e.point == w.rope(id).bends()[0].point;
    EXPECT_TRUE(named);
}

TEST(Events, ACutSaysWhyWhereAndWhichBox) {
    TileMap m = TileMap::create(64, 64).value();
    for (int cy = 0; cy < 64; ++cy) m.setSolid(40, cy, true); // a wall from x = 320 px
    World w = World::create(WorldDef<float>{}, m).value();
    RopeDef<float> d{.endA = {300.0f, 40.0f}, .endB = {300.0f, 240.0f}, .length = 200.0f};
    d.kindA = EndKind::Hooked;
    const RopeId id = w.createRope(d).value();
    const BoxId box = w.createBox(BoxDef<float>{{250.0f, 120.0f}, {40.0f, 16.0f}}).value();
    std::vector<RopeEvent<float>> cuts;
    for (int f = 0; f < 40 && cuts.empty(); ++f) {
        ASSERT_TRUE(w.moveBox(box, w.box(box).value().lo + Vec2<float>{4.0f, 0.0f}).ok());
        w.step();
        cuts = eventsOfKind(w, EventKind::Cut);
    }
    ASSERT_EQ(cuts.size(), 1u);
    ASSERT_EQ(w.cuts().size(), 1u);
    EXPECT_EQ(cuts[0].rope, id);
    EXPECT_EQ(cuts[0].box, box);
    EXPECT_EQ(cuts[0].reason, w.cuts()[0].reason);
    EXPECT_EQ(cuts[0].point, w.cuts()[0].point);
    EXPECT_EQ(cuts[0].cause, EventCause::Box);
    // Nothing the box did to the line on the way to the cut is listed: the rope is gone.
    for (const auto& e : w.events()) EXPECT_TRUE(e.kind == EventKind::Cut || e.cause == EventCause::EndMove);
}

TEST(Events, ThreeCausesInOneFrameComeInTheOrderTheyHappened) {
    // Between two steps the hand walks round a block (a wrap on its top-right corner (48, 32), its
    // move the cause) and the tile under that corner breaks (the tile edit: the line lets go and
    // catches the corners behind, (40, 32) and then (48, 40) below it); the step then moves the lift the lure hangs
    // under (a carry, the box). After the step the list holds them all, in that order, once.
    World w = World::create(WorldDef<float>{}, blockRoom()).value();
    const BoxId lift = w.createBox(BoxDef<float>{{8.0f, 8.0f}, {16.0f, 8.0f}}).value();
    RopeDef<float> d{.endA = {20.0f, 16.0f}, .endB = {60.0f, 20.0f}, .length = 200.0f, .mode = RopeMode::Rope};
    d.kindA = EndKind::Hooked; // on the lift's bottom face
    d.kindB = EndKind::Driven;
    const RopeId id = w.createRope(d).value();
    w.step();
    ASSERT_TRUE(w.driveEnd(id, RopeEnd::B, {60.0f, 60.0f}).ok());
    ASSERT_TRUE(w.setTile(5, 4, TileShape::Empty).ok());
    ASSERT_TRUE(w.moveBox(lift, {10.0f, 8.0f}).ok());
    w.step();
    std::vector<std::pair<EventKind, EventCause>> seen;
    for (const RopeEvent<float>& e : w.events())
        if (e.kind != EventKind::EndBlocked) seen.emplace_back(e.kind, e.cause);
    const std::vector<std::pair<EventKind, EventCause>> expected{{EventKind::Wrapped, EventCause::EndMove},
                                                                 {EventKind::Unwrapped, EventCause::TileEdit},
                                                                 {EventKind::Wrapped, EventCause::TileEdit},
                                                                 {EventKind::Wrapped, EventCause::TileEdit},
                                                                 {EventKind::EndCarried, EventCause::Box}};
    EXPECT_EQ(seen, expected);
    ASSERT_EQ(w.rope(id).bends().size(), 2u);
    EXPECT_EQ(w.rope(id).bends()[0].point, (Vec2<float>{40.0f, 32.0f}));
    EXPECT_EQ(w.rope(id).bends()[1].point, (Vec2<float>{48.0f, 40.0f}));
    EXPECT_EQ(w.rope(id).endA().position, (Vec2<float>{22.0f, 16.0f}));
    w.step();
    EXPECT_TRUE(w.events().empty());
}

// Per rope, what the events counted: wraps, unwraps, end blocks.
struct Tally {
    std::uint64_t wraps = 0, unwraps = 0, blocks = 0;
};

// The sweeps' scene in a cave: 8 ropes of random kinds hung in it, then up to 3 boxes of 8 to
// 32 px where they fit, drawn from rng in that order. The boxes' ids.
std::vector<BoxId> ropesAndBoxes(World& w, Random& rng) {
    auto point = [&] { return Vec2<float>{float(rng.uniform(8, 312)), float(rng.uniform(8, 232))}; };
    umirope::testing::HangingRopes ropes{.count = 8, .tries = 300, .throwSpeed = 6.0f};
    ropes.kinds = [](RopeDef<float>& d, Random& r) {
        d.kindA = r.below(4) == 0 ? EndKind::Free : EndKind::Hooked;
        d.kindB = static_cast<EndKind>(r.below(3));
    };
    umirope::testing::hangingRopes(w, rng, ropes);
    std::vector<BoxId> boxes;
    for (int tries = 0; tries < 200 && boxes.size() < 3; ++tries)
        if (auto b = w.createBox(BoxDef<float>{point(), {float(8 + rng.below(25)), float(8 + rng.below(25))}}))
            boxes.push_back(b.value());
    return boxes;
}

TEST(Events, AgreeWithEveryRopesStatsAmongMovingBoxes) {
    std::uint64_t checked = 0, carried = 0, pushed = 0, cut = 0;
    for (std::uint64_t seed = 1; seed <= 24; ++seed) {
        World w = umirope::testing::caveWorld(seed, 40, 30, 0.25, 0.3);
        Random rng(seed * 104729);
        const std::vector<BoxId> boxes = ropesAndBoxes(w, rng);
        std::map<std::uint32_t, Tally> seen; // by slot: a slot holds one rope here (none is made later)
        for (int f = 0; f < 200; ++f) {
            for (const BoxId b : boxes) {
                const Vec2<float> at = w.box(b).value().lo;
                ASSERT_TRUE(w.moveBox(b, at + Vec2<float>{float(rng.uniform(-6, 6)), float(rng.uniform(-6, 6))}));
            }
            for (const RopeId id : w.ropeIds()) {
                if (w.rope(id).endB().kind != EndKind::Driven || rng.below(2) != 0) continue;
                const Vec2<float> step{float(rng.uniform(-5, 5)), float(rng.uniform(-5, 5))};
                ASSERT_TRUE(w.driveEnd(id, RopeEnd::B, w.rope(id).endB().position + step));
            }
            w.step();
            for (const RopeEvent<float>& e : w.events()) {
                Tally& t = seen[e.rope.index];
                t.wraps += e.kind == EventKind::Wrapped;
                t.unwraps += e.kind == EventKind::Unwrapped;
                t.blocks += e.kind == EventKind::EndBlocked;
                carried += e.kind == EventKind::EndCarried;
                pushed += e.kind == EventKind::EndPushed;
                cut += e.kind == EventKind::Cut;
                const bool names =
                    e.kind == EventKind::EndCarried || e.kind == EventKind::EndPushed || e.hit == DriveHit::Box;
                if (names) {
                    EXPECT_TRUE(w.box(e.box).ok()) << "seed " << seed << " frame " << f << ": " << describe(e.kind);
                }
            }
            for (const RopeId id : w.ropeIds()) {
                const RopeStats& s = w.rope(id).stats();
                const Tally& t = seen[id.index];
                ASSERT_EQ(t.wraps, s.wraps) << "seed " << seed << " frame " << f;
                ASSERT_EQ(t.unwraps, s.unwraps) << "seed " << seed << " frame " << f;
                ASSERT_EQ(t.blocks, s.endBlocks) << "seed " << seed << " frame " << f;
                ++checked;
            }
        }
    }
    // The sweep saw what it is for: boxes carrying and pushing ends, and lines cut.
    EXPECT_GT(carried, 0u);
    EXPECT_GT(pushed, 0u);
    std::printf("events: %llu rope-frames agree; %llu carried, %llu pushed, %llu cut\n",
                static_cast<unsigned long long>(checked), static_cast<unsigned long long>(carried),
                static_cast<unsigned long long>(pushed), static_cast<unsigned long long>(cut));
}

// step() runs each rope's box step and then its own, rope by rope. That must be the two phases
// run one after the other (stepBoxes(), then step() with the boxes where they went): the same
// ropes to the bit, and the same events in the same order, the box steps' first.
TEST(Events, StepIsTheBoxPhaseThenTheRopesOwnPhase) {
    std::uint64_t frames = 0, boxEvents = 0;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        World one = umirope::testing::caveWorld(seed, 40, 30, 0.25, 0.3);
        Random rng(seed * 7919);
        const std::vector<BoxId> boxes = ropesAndBoxes(one, rng);
        World two = one;
        for (int f = 0; f < 150; ++f) {
            for (const BoxId b : boxes) {
                const Vec2<float> at =
                    one.box(b).value().lo + Vec2<float>{float(rng.uniform(-6, 6)), float(rng.uniform(-6, 6))};
                ASSERT_TRUE(one.moveBox(b, at));
                ASSERT_TRUE(two.moveBox(b, at));
            }
            for (const RopeId id : one.ropeIds()) {
                if (one.rope(id).endB().kind != EndKind::Driven || rng.below(2) != 0) continue;
                const Vec2<float> to =
                    one.rope(id).endB().position + Vec2<float>{float(rng.uniform(-5, 5)), float(rng.uniform(-5, 5))};
                ASSERT_TRUE(one.driveEnd(id, RopeEnd::B, to));
                ASSERT_TRUE(two.driveEnd(id, RopeEnd::B, to));
            }
            one.step();
            two.stepBoxes();
            std::vector<RopeEvent<float>> phased(two.events().begin(), two.events().end());
            two.step();
            phased.insert(phased.end(), two.events().begin(), two.events().end());
            ASSERT_EQ(one.events().size(), phased.size()) << "seed " << seed << " frame " << f;
            for (std::size_t k = 0; k < phased.size(); ++k) {
                const RopeEvent<float>& a = one.events()[k];
                const RopeEvent<float>& b = phased[k];
                ASSERT_TRUE(a.kind == b.kind && a.cause == b.cause && a.rope == b.rope && a.end == b.end &&
                            a.point == b.point && a.box == b.box)
                    << "seed " << seed << " frame " << f << " event " << k << ": " << describe(a.kind) << " vs "
                    << describe(b.kind);
                boxEvents += a.cause == EventCause::Box;
            }
            ASSERT_EQ(one.ropeIds(), two.ropeIds()) << "seed " << seed << " frame " << f;
            for (const RopeId id : one.ropeIds()) {
                std::vector<Vec2<float>> p, q;
                one.rope(id).points(p);
                two.rope(id).points(q);
                const bool same = p == q && one.rope(id).endA().previous == two.rope(id).endA().previous &&
                                  one.rope(id).endB().previous == two.rope(id).endB().previous;
                ASSERT_TRUE(same) << "seed " << seed << " frame " << f;
            }
            ++frames;
        }
    }
    EXPECT_GT(boxEvents, 0u); // the boxes did reach the ropes
    std::printf("phases: %llu frames alike, %llu box events\n", static_cast<unsigned long long>(frames),
                static_cast<unsigned long long>(boxEvents));
}

} // namespace
