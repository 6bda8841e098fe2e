// What a game building on World reaches for first (issue 33): the line's pull at an end, a
// World held as a plain member, the boxes' ids, ends that are not A or B, and ASCII maps whose
// rows are short. Each test is what a game relies on; the analytic ones use pulleys (bends in a
// world without a map), so that lengths and directions are exact.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/scenes.hpp"
#include "umirope/detail/world_impl.hpp" // BasicWorld<Fixed> too
#include "umirope/fixed.hpp"
#include "umirope/pull.hpp"
#include "umirope/world.hpp"

namespace {

using namespace umirope;
using umirope::testing::mapOf;

// A(0, 0) locked, one pulley at (30, 0), B(30, 40): 70 px of line set to `length` px.
template <class T>
RopeDef<T> pulleyLine(float length) {
    using S = ScalarTraits<T>;
    RopeDef<T> def;
    def.endA = {S::fromInt(0), S::fromInt(0)};
    def.bends = {{S::fromInt(30), S::fromInt(0)}};
    def.endB = {S::fromInt(30), S::fromInt(40)};
    def.length = S::fromFloat(length);
    def.kindA = EndKind::Hooked;
    return def;
}

template <class T>
void expectPullsTowardTheBend() {
    using S = ScalarTraits<T>;
    BasicWorld<T> world = BasicWorld<T>::create(WorldDef<T>{}).value();
    const RopeId id = world.createRope(pulleyLine<T>(60.0f)).value();
    const T spring = S::fromFloat(1.0f / 32.0f);
    // B: straight up to the pulley, 10 px of stretch, 10/32 px/frame² of pull.
    const RopePull<T> b = world.pull(id, RopeEnd::B, spring).value();
    EXPECT_EQ(S::toFloat(b.pivot.x), 30.0f);
    EXPECT_EQ(S::toFloat(b.pivot.y), 0.0f);
    EXPECT_EQ(S::toFloat(b.direction.x), 0.0f);
    EXPECT_EQ(S::toFloat(b.direction.y), -1.0f);
    EXPECT_EQ(S::toFloat(b.stretch), 10.0f);
    EXPECT_EQ(S::toFloat(b.pull.x), 0.0f);
    EXPECT_EQ(S::toFloat(b.pull.y), -10.0f / 32.0f);
    // A: along the top to the same pulley, the same stretch, pulled right.
    const RopePull<T> a = world.pull(id, RopeEnd::A, spring).value();
    EXPECT_EQ(S::toFloat(a.pivot.x), 30.0f);
    EXPECT_EQ(S::toFloat(a.direction.x), 1.0f);
    EXPECT_EQ(S::toFloat(a.direction.y), 0.0f);
    EXPECT_EQ(S::toFloat(a.pull.x), 10.0f / 32.0f);
}

TEST(RopePull, PullsEachEndTowardItsOwnBendBySpringTimesStretch) { expectPullsTowardTheBend<float>(); }

TEST(RopePull, PullsEachEndTowardItsOwnBendBySpringTimesStretchFixed) { expectPullsTowardTheBend<Fixed>(); }

TEST(RopePull, ASlackLineHasAPivotAndDirectionButNoPull) {
    World world = World::create(WorldDef<float>{}).value();
    const RopeId id = world.createRope(pulleyLine<float>(90.0f)).value();
    const RopePull<float> p = world.pull(id, RopeEnd::B, 0.5f).value();
    EXPECT_EQ(p.stretch, -20.0f);
    EXPECT_EQ(p.direction.y, -1.0f);
    EXPECT_EQ(p.pull.x, 0.0f);
    EXPECT_EQ(p.pull.y, 0.0f);
}

TEST(RopePull, ABendlessLinePullsTowardTheOtherEndAtThreeFourFive) {
    // A 3-4-5 triangle: the direction is (3/5, 4/5) to the float's rounding of d · (1/5).
    World world = World::create(WorldDef<float>{}).value();
    RopeDef<float> def;
    def.endA = {30.0f, 40.0f};
    def.endB = {0.0f, 0.0f};
    def.length = 45.0f;
    const RopeId id = world.createRope(def).value();
    const RopePull<float> p = world.pull(id, RopeEnd::B, 0.25f).value();
    EXPECT_EQ(p.pivot.x, 30.0f);
    EXPECT_EQ(p.pivot.y, 40.0f);
    EXPECT_FLOAT_EQ(p.direction.x, 0.6f);
    EXPECT_FLOAT_EQ(p.direction.y, 0.8f);
    EXPECT_NEAR(std::hypot(p.direction.x, p.direction.y), 1.0, 1e-6);
    EXPECT_EQ(p.stretch, 5.0f);
    EXPECT_FLOAT_EQ(p.pull.x, 0.25f * 5.0f * 0.6f);
    EXPECT_FLOAT_EQ(p.pull.y, 0.25f * 5.0f * 0.8f);
}

TEST(RopePull, RefusesABadEndSpringOrRope) {
    World world = World::create(WorldDef<float>{}).value();
    const RopeId id = world.createRope(pulleyLine<float>(60.0f)).value();
    for (const float spring :
         {-1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
        const auto p = world.pull(id, RopeEnd::B, spring);
        ASSERT_FALSE(p.ok()) << spring;
        EXPECT_NE(p.error().message.find("spring"), std::string::npos) << p.error().message;
    }
    const auto notAnEnd = world.pull(id, static_cast<RopeEnd>(5), 0.5f);
    ASSERT_FALSE(notAnEnd.ok());
    EXPECT_NE(notAnEnd.error().message.find("not A or B"), std::string::npos) << notAnEnd.error().message;
    ASSERT_TRUE(world.destroyRope(id).ok());
    const auto gone = world.pull(id, RopeEnd::B, 0.5f);
    ASSERT_FALSE(gone.ok());
    EXPECT_NE(gone.error().message.find("destroyed"), std::string::npos) << gone.error().message;
}

TEST(WorldApi, AnEndThatIsNotAOrBIsRefusedAndChangesNothing) {
    World world = World::create(WorldDef<float>{}, mapOf("......\n......\n......\n")).value();
    RopeDef<float> def;
    def.endA = {4.0f, 4.0f};
    def.endB = {20.0f, 12.0f};
    def.length = 20.0f;
    def.velocityB = {1.0f, 0.5f};
    const RopeId id = world.createRope(def).value();
    const RopeEnd bad = static_cast<RopeEnd>(5);
    const Particle<float> before = world.rope(id).endB();
    const auto driven = world.driveEnd(id, bad, {30.0f, 12.0f});
    ASSERT_FALSE(driven.ok());
    EXPECT_NE(driven.error().message.find("not A or B"), std::string::npos) << driven.error().message;
    const Status velocity = world.setVelocity(id, bad, {3.0f, 3.0f});
    ASSERT_FALSE(velocity.ok());
    EXPECT_NE(velocity.error().message.find("not A or B"), std::string::npos) << velocity.error().message;
    EXPECT_FALSE(world.setEndKind(id, bad, EndKind::Hooked).ok());
    const Particle<float> after = world.rope(id).endB();
    EXPECT_EQ(after.position, before.position);
    EXPECT_EQ(after.previous, before.previous);
    EXPECT_EQ(after.held(), before.held());
    EXPECT_FALSE(world.rope(id).endA().held());
}

struct GameWithAWorld {
    World world; // a plain member: no factory call, no optional
    int score = 0;
};

TEST(WorldApi, ADefaultWorldIsEmptyAndMakesRopesOfItsOwn) {
    GameWithAWorld one, two;
    EXPECT_EQ(one.world.ropeCount(), 0u);
    EXPECT_EQ(one.world.map(), nullptr);
    EXPECT_EQ(one.world.gravity(), WorldDef<float>{}.gravity);
    RopeDef<float> def = pulleyLine<float>(70.0f);
    const RopeId id = one.world.createRope(def).value();
    EXPECT_TRUE(one.world.contains(id));
    // Each default world has a tag of its own: one's ids name nothing in the other.
    EXPECT_NE(id.world, 0u);
    EXPECT_FALSE(two.world.contains(id));
    one.world.step(10);
    EXPECT_EQ(one.world.frame(), 10u);
    // Assigning a created world gives the member a map.
    one.world = World::create(WorldDef<float>{}, mapOf("....\n....\n")).value();
    EXPECT_NE(one.world.map(), nullptr);
    EXPECT_FALSE(one.world.contains(id));
}

TEST(WorldApi, BoxIdsNameTheBoxesInTheOrderOfBoxes) {
    World world = World::create(WorldDef<float>{}, mapOf("........\n........\n........\n")).value();
    std::vector<BoxId> made;
    for (int i = 0; i < 3; ++i) made.push_back(world.createBox({{float(20 * i), 0.0f}, {8.0f, 8.0f}}).value());
    ASSERT_TRUE(world.destroyBox(made[1]).ok());
    const std::vector<BoxId> ids = world.boxIds();
    ASSERT_EQ(ids.size(), 2u);
    EXPECT_EQ(ids[0], made[0]);
    EXPECT_EQ(ids[1], made[2]);
    for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(world.box(ids[i]).value(), world.boxes()[i]);
    // A box made in the freed slot is listed last, as boxes() lists it.
    const BoxId again = world.createBox({{0.0f, 12.0f}, {4.0f, 4.0f}}).value();
    EXPECT_EQ(world.boxIds().back(), again);
    EXPECT_EQ(world.box(again).value(), world.boxes().back());
}

TEST(TileMapAscii, AShortRowIsRefusedWithItsLine) {
    // One '#' missing from the middle row would make a hole in the right wall.
    const auto holed = TileMap::fromAscii("####\n#..\n####\n", 8, "walls.txt");
    ASSERT_FALSE(holed.ok());
    EXPECT_EQ(holed.error().message,
              "walls.txt:2: row of 3 tiles, but line 1 has 4: every row needs all its tiles ('.' for empty)");
    // An empty line inside the map is a short row too; comments and trailing empty lines are not.
    const auto gap = TileMap::fromAscii("####\n\n####\n", 8, "gap.txt");
    ASSERT_FALSE(gap.ok());
    EXPECT_NE(gap.error().message.find("gap.txt:2: row of 0 tiles"), std::string::npos) << gap.error().message;
    const auto fine = TileMap::fromAscii("; a comment\n####\n#..#\n####\n\n\n", 8, "fine.txt");
    ASSERT_TRUE(fine.ok()) << fine.error().message;
    EXPECT_EQ(fine.value().width(), 4);
    EXPECT_EQ(fine.value().height(), 3);
}

} // namespace

namespace {

TEST(WorldApi, AReferenceToARopeStaysValidAsMoreRopesAreMade) {
    // The README's `const Rope& rope = world.rope(id)`, kept while the game makes more ropes:
    // with the slots in a std::vector this was a heap use-after-free once it grew.
    World world = World::create(WorldDef<float>{}).value();
    const RopeId first = world.createRope(pulleyLine<float>(70.0f)).value();
    const Rope& held = world.rope(first);
    const Rope* const where = &held;
    std::vector<RopeId> more;
    for (int i = 0; i < 1000; ++i) {
        RopeDef<float> def = pulleyLine<float>(70.0f);
        def.endA.x = -static_cast<float>(i); // left of the pulley: the line turns there
        more.push_back(world.createRope(def).value());
    }
    for (std::size_t i = 0; i < more.size(); i += 2) ASSERT_TRUE(world.destroyRope(more[i]).ok());
    EXPECT_EQ(world.findRope(first), where);
    EXPECT_EQ(held.endB().position, (Vec2<float>{30.0f, 40.0f}));
    world.step(5);
    EXPECT_EQ(&world.rope(first), where);
    EXPECT_EQ(held.endB().position, world.rope(first).endB().position);
}

TEST(WorldApi, APulleyThatDoesNotTurnTheLineIsRefused) {
    // Found by the test above under the sanitizers: with end A on the pulley (or in line with it
    // and B) the bend has no side, and a debug build stopped on an assertion.
    World world = World::create(WorldDef<float>{}).value();
    for (const Vec2<float> a : {Vec2<float>{30.0f, 0.0f}, Vec2<float>{30.0f, -20.0f}}) {
        RopeDef<float> def = pulleyLine<float>(70.0f);
        def.endA = a;
        const auto made = world.createRope(def);
        ASSERT_FALSE(made.ok()) << a.x << "," << a.y;
        EXPECT_NE(made.error().message.find("rope bend 0 at"), std::string::npos) << made.error().message;
        EXPECT_NE(made.error().message.find("does not turn"), std::string::npos) << made.error().message;
    }
    EXPECT_EQ(world.ropeCount(), 0u);
}

TEST(WorldApi, ACopiedWorldHasRopesOfItsOwnAndStepsAsTheOriginal) {
    World world = World::create(WorldDef<float>{}).value();
    std::vector<RopeId> ids;
    for (int i = 0; i < 30; ++i) {
        RopeDef<float> def = pulleyLine<float>(60.0f + static_cast<float>(i));
        ids.push_back(world.createRope(def).value());
    }
    ASSERT_TRUE(world.destroyRope(ids[7]).ok());
    World copy = world;
    world.step(20);
    copy.step(20);
    for (std::size_t i = 0; i < ids.size(); ++i) {
        ASSERT_EQ(world.contains(ids[i]), copy.contains(ids[i])) << i;
        if (!world.contains(ids[i])) continue;
        EXPECT_NE(&world.rope(ids[i]), &copy.rope(ids[i]));
        EXPECT_EQ(world.rope(ids[i]).endB().position, copy.rope(ids[i]).endB().position) << i;
    }
    // Assigned over, the copy keeps its own ropes too.
    World third = World::create(WorldDef<float>{}).value();
    third = copy;
    EXPECT_EQ(third.ropeCount(), copy.ropeCount());
    EXPECT_NE(&third.rope(ids[0]), &copy.rope(ids[0]));
}

} // namespace

namespace {

// Ropes hooked above a square tile, a slope and a box, each end driven into one of them.
struct DriveScene {
    World world = World::create(WorldDef<float>{}, mapOf("..............\n"
                                                         "..............\n"
                                                         "....#.........\n"
                                                         "..............\n"
                                                         "......./......\n"
                                                         "..............\n"))
                      .value();
    BoxId box = world.createBox({{80.0f, 20.0f}, {16.0f, 8.0f}}).value(); // x 80-96, y 20-28
    RopeId hang(Vec2<float> hook, Vec2<float> end) {
        RopeDef<float> def;
        def.endA = hook;
        def.endB = end;
        def.length = 40.0f;
        def.kindA = EndKind::Hooked;
        return world.createRope(def).value();
    }
};

TEST(DriveReport, ReachingTheTargetReportsNoFace) {
    DriveScene s;
    const RopeId id = s.hang({4.0f, 4.0f}, {12.0f, 12.0f});
    const DriveReport<float> r = s.world.driveEnd(id, RopeEnd::B, {20.0f, 4.0f}).value();
    EXPECT_EQ(r.stopped, (Vec2<float>{20.0f, 4.0f}));
    EXPECT_FALSE(r.blocked);
    EXPECT_EQ(r.normal, (Vec2<float>{}));
    EXPECT_EQ(r.hit, DriveHit::None);
}

TEST(DriveReport, ATileFaceGivesItsNormalCellAndShape) {
    DriveScene s;
    const RopeId id = s.hang({4.0f, 20.0f}, {20.0f, 20.0f});
    const DriveReport<float> r = s.world.driveEnd(id, RopeEnd::B, {38.0f, 20.0f}).value();
    EXPECT_EQ(r.stopped, (Vec2<float>{32.0f, 20.0f})); // on the square's left face
    EXPECT_TRUE(r.blocked);
    EXPECT_EQ(r.normal, (Vec2<float>{-1.0f, 0.0f}));
    EXPECT_EQ(r.hit, DriveHit::Tile);
    EXPECT_EQ(r.tileX, 4);
    EXPECT_EQ(r.tileY, 2);
    EXPECT_EQ(r.shape, TileShape::Full);
    // Slanting into the face, the end slides along it: still blocked by the same face.
    const DriveReport<float> slide = s.world.driveEnd(id, RopeEnd::B, {36.0f, 22.0f}).value();
    EXPECT_TRUE(slide.blocked);
    EXPECT_EQ(slide.stopped.x, 32.0f);
    EXPECT_EQ(slide.stopped.y, 22.0f);
    EXPECT_EQ(slide.normal, (Vec2<float>{-1.0f, 0.0f}));
    EXPECT_EQ(slide.tileX, 4);
}

TEST(DriveReport, ASlopeGivesItsDiagonalNormal) {
    DriveScene s;
    // Just past the ◢'s face (x + y = 96 at x = 60 is y = 36): the end stays on the face.
    const RopeId id = s.hang({60.0f, 4.0f}, {60.0f, 28.0f});
    const DriveReport<float> r = s.world.driveEnd(id, RopeEnd::B, {60.0f, 37.0f}).value();
    EXPECT_TRUE(r.blocked);
    EXPECT_FLOAT_EQ(r.normal.x, -0.70710678f); // the face looks up and left
    EXPECT_FLOAT_EQ(r.normal.y, -0.70710678f);
    EXPECT_EQ(r.hit, DriveHit::Tile) << r.stopped.x << "," << r.stopped.y;
    EXPECT_EQ(r.shape, TileShape::SlopeBR);
    EXPECT_EQ(r.tileX, 7);
    EXPECT_EQ(r.tileY, 4);
    // Far past it the end slides down the face and off its lower tip: the face turned the
    // motion (blocked, its normal), but the end rests on nothing.
    const RopeId off = s.hang({58.0f, 4.0f}, {58.0f, 28.0f});
    const DriveReport<float> slid = s.world.driveEnd(off, RopeEnd::B, {58.0f, 45.0f}).value();
    EXPECT_TRUE(slid.blocked);
    EXPECT_FLOAT_EQ(slid.normal.x, -0.70710678f);
    EXPECT_LT(slid.stopped.x, 56.0f);
    EXPECT_EQ(slid.hit, DriveHit::None);
}

TEST(DriveReport, ABoxFaceNamesTheBox) {
    DriveScene s;
    const RopeId id = s.hang({88.0f, 4.0f}, {88.0f, 12.0f});
    const DriveReport<float> r = s.world.driveEnd(id, RopeEnd::B, {88.0f, 26.0f}).value();
    EXPECT_EQ(r.stopped, (Vec2<float>{88.0f, 20.0f})); // on the box's top face
    EXPECT_TRUE(r.blocked);
    EXPECT_EQ(r.normal, (Vec2<float>{0.0f, -1.0f}));
    EXPECT_EQ(r.hit, DriveHit::Box);
    EXPECT_EQ(r.box, s.box);
}

} // namespace
