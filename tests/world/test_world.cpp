// World: made from a definition, owns ropes, steps them at a fixed 60 Hz, deterministically.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "umirope/world.hpp"

using namespace umirope;

namespace {

// Three ropes of different kinds: a locked pendulum over a pulley, a free bouncy Manhattan
// rope hanging over two pulleys, and a slack Rope-mode octagonal rope.
std::vector<RopeDef<float>> sampleRopes() {
    std::vector<RopeDef<float>> defs(3);
    defs[0].endA = {100.0f, 20.0f};
    defs[0].bends = {{140.0f, 40.0f}};
    defs[0].endB = {200.0f, 60.0f};
    defs[0].length = 140.0f;
    defs[0].kindA = EndKind::Hooked;
    defs[0].friction = 0.99f;

    defs[1].endA = {20.0f, 120.0f};
    defs[1].bends = {{40.0f, 60.0f}, {120.0f, 64.0f}};
    defs[1].endB = {150.0f, 150.0f};
    defs[1].velocityB = {1.5f, -0.5f};
    defs[1].length = 220.0f;
    defs[1].stiffness = 0.2f;
    defs[1].metric = Metric::Manhattan;

    defs[2].endA = {300.0f, 30.0f};
    defs[2].endB = {330.0f, 50.0f};
    defs[2].velocityB = {2.0f, 0.0f};
    defs[2].length = 90.0f;
    defs[2].kindA = EndKind::Hooked;
    defs[2].metric = Metric::Octagonal;
    defs[2].mode = RopeMode::Rope;
    return defs;
}

World makeWorld() {
    auto made = World::create(WorldDef<float>{});
    EXPECT_TRUE(made.ok());
    World w = std::move(made).value();
    for (const auto& d : sampleRopes()) {
        auto id = w.createRope(d);
        EXPECT_TRUE(id.ok()) << (id.ok() ? std::string() : id.error().message);
    }
    return w;
}

// Every float of the state as its bit pattern, so that -0.0 vs 0.0 or a NaN would differ.
std::vector<std::uint32_t> stateBits(const World& w) {
    std::vector<std::uint32_t> bits;
    for (const auto& r : w.ropes()) {
        for (const Particle<float>* p : {&r.endA(), &r.endB()}) {
            for (float v : {p->position.x, p->position.y, p->previous.x, p->previous.y})
                bits.push_back(std::bit_cast<std::uint32_t>(v));
        }
        for (std::size_t i = 0; i < r.bends().size(); ++i) {
            bits.push_back(std::bit_cast<std::uint32_t>(r.bends()[i].point.x));
            bits.push_back(std::bit_cast<std::uint32_t>(r.bends()[i].point.y));
        }
        bits.push_back(std::bit_cast<std::uint32_t>(r.innerLength()));
    }
    return bits;
}

} // namespace

TEST(World, DefaultGravityIsUmiharaKawases) {
    auto made = World::create(WorldDef<float>{});
    ASSERT_TRUE(made.ok());
    EXPECT_EQ(made.value().gravity(), (Vec2<float>{0.0f, 18.0f / 64.0f}));
    EXPECT_EQ(made.value().frame(), 0u);
    EXPECT_EQ(made.value().ropeCount(), 0u);
    EXPECT_EQ(World::kFramesPerSecond, 60);
}

TEST(World, CreateRefusesNonFiniteGravity) {
    for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
        WorldDef<float> def;
        def.gravity.y = bad;
        auto made = World::create(def);
        ASSERT_FALSE(made.ok()) << "gravity " << bad << " was accepted";
        EXPECT_NE(made.error().message.find("gravity"), std::string::npos) << made.error().message;
    }
}

TEST(World, CreateRopeAddsRopesInOrderAndRefusesBadOnes) {
    World w = makeWorld();
    ASSERT_EQ(w.ropeCount(), 3u);
    EXPECT_EQ(w.rope(w.ropeIds()[0]).endA().position, (Vec2<float>{100.0f, 20.0f}));
    EXPECT_EQ(w.rope(w.ropeIds()[2]).metric(), Metric::Octagonal);

    RopeDef<float> bad = sampleRopes()[0];
    bad.length = -3.0f;
    auto id = w.createRope(bad);
    ASSERT_FALSE(id.ok());
    EXPECT_NE(id.error().message.find("length"), std::string::npos) << id.error().message;
    EXPECT_EQ(w.ropeCount(), 3u); // nothing added
    auto good = w.createRope(sampleRopes()[2]);
    ASSERT_TRUE(good.ok());
    EXPECT_EQ(good.value().index, 3u);
}

TEST(World, UnknownRopeIdIsAnErrorNotAStrayRead) {
    World w = makeWorld();
    const RopeId last = w.ropeIds()[2];
    EXPECT_EQ(w.findRope(last), &w.rope(last));
    EXPECT_EQ(w.findRope(RopeId{3}), nullptr);
    EXPECT_EQ(w.findRope(RopeId{2}), nullptr); // a bare index is no id: generation 0, no world
    EXPECT_EQ(w.findRope(RopeId{0xffffffffu}), nullptr);
    EXPECT_THROW((void)w.rope(RopeId{3}), std::out_of_range);
    const World& cw = w;
    EXPECT_EQ(cw.findRope(RopeId{7}), nullptr);
    EXPECT_THROW((void)cw.rope(RopeId{7}), std::out_of_range);
}

TEST(World, StepCountsFrames) {
    World w = makeWorld();
    w.step();
    EXPECT_EQ(w.frame(), 1u);
    w.step(59);
    EXPECT_EQ(w.frame(), 60u); // one second at the fixed 60 Hz
    w.step(0);
    EXPECT_EQ(w.frame(), 60u);
    World empty = std::move(World::create(WorldDef<float>{})).value();
    empty.step(10);
    EXPECT_EQ(empty.frame(), 10u);
}

TEST(World, StepAppliesItsGravityToEveryRope) {
    // A world step is the rope's own step with the world's context: the same rope stepped by
    // hand with the same gravity ends bit-identical.
    WorldDef<float> def;
    def.gravity = {0.125f, 0.5f};
    World w = std::move(World::create(def)).value();
    std::vector<Rope> byHand;
    for (const auto& d : sampleRopes()) {
        ASSERT_TRUE(w.createRope(d).ok());
        byHand.push_back(std::move(Rope::create(d)).value());
    }
    const StepContext<float> ctx{def.gravity, nullptr};
    for (int f = 0; f < 500; ++f) {
        w.step();
        for (auto& r : byHand) r.step(ctx);
    }
    for (std::size_t i = 0; i < byHand.size(); ++i) {
        const auto& r = w.rope(w.ropeIds()[i]);
        EXPECT_EQ(r.endA().position, byHand[i].endA().position) << "rope " << i;
        EXPECT_EQ(r.endB().position, byHand[i].endB().position) << "rope " << i;
        EXPECT_EQ(r.endB().previous, byHand[i].endB().previous) << "rope " << i;
    }
    // And the ropes did move: the free end of the pendulum is not where it started.
    EXPECT_NE(w.rope(w.ropeIds()[0]).endB().position, sampleRopes()[0].endB);
}

TEST(World, SameRunTwiceIsBitIdentical) {
    World first = makeWorld();
    World second = makeWorld();
    const std::vector<std::uint32_t> start = stateBits(first);
    for (int f = 0; f < 5000; ++f) {
        first.step();
        second.step();
        if (f % 500 == 0) {
            ASSERT_EQ(stateBits(first), stateBits(second)) << "frame " << f;
        }
    }
    EXPECT_EQ(stateBits(first), stateBits(second));
    EXPECT_NE(stateBits(first), start); // it really ran
    EXPECT_EQ(first.frame(), 5000u);
}

TEST(World, StateStaysFiniteOverALongRun) {
    World w = makeWorld();
    w.step(20000);
    for (const auto& r : w.ropes()) {
        for (const Particle<float>* p : {&r.endA(), &r.endB()}) {
            EXPECT_TRUE(std::isfinite(p->position.x) && std::isfinite(p->position.y));
            EXPECT_TRUE(std::isfinite(p->previous.x) && std::isfinite(p->previous.y));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Invariant 3 at the door: a bend lies on a convex corner and the rope turns there with solid
// inside the turn (issue 32, point 7).

namespace {

template <class T>
Vec2<T> pt(float x, float y) {
    return {ScalarTraits<T>::fromFloat(x), ScalarTraits<T>::fromFloat(y)};
}

// One solid tile [80, 88]² in a 20×20 map of 8 px tiles, and a rope bent on its corner (80, 80).
template <class T>
std::string createOnCorner(Vec2<T> a, Vec2<T> b) {
    TileMap map = TileMap::create(20, 20, 8).value();
    map.setSolid(10, 10, true);
    BasicWorld<T> w = BasicWorld<T>::create(WorldDef<T>{}, map).value();
    RopeDef<T> def;
    def.endA = a;
    def.endB = b;
    def.bends = {pt<T>(80, 80)};
    def.length = ScalarTraits<T>::fromInt(100);
    const auto id = w.createRope(def);
    const auto rope = BasicRope<T>::create(def, w.map());
    EXPECT_EQ(id.ok(), rope.ok()); // the world and the rope refuse alike
    if (!rope.ok()) {
        EXPECT_EQ(id.error().message, rope.error().message);
    }
    return id.ok() ? std::string("(created)") : id.error().message;
}

template <class T>
void expectBendsTurningAwayRefused() {
    // The case: A and B both up-left of the corner, the tile down-right of it. The line
    // turns there with nothing inside the turn: held on air.
    EXPECT_EQ(createOnCorner<T>(pt<T>(40, 60), pt<T>(60, 40)),
              "rope bend 0 at (80, 80) turns away from the solid there: no solid lies inside its turn");
    // Round the corner the other way, over the tile's top-left: the tile is inside the turn.
    EXPECT_EQ(createOnCorner<T>(pt<T>(70, 100), pt<T>(100, 70)), "(created)");
    // Straight through the corner: no turn at all.
    EXPECT_EQ(createOnCorner<T>(pt<T>(60, 60), pt<T>(70, 70)).find("rope bend 0 at (80, 80) does not turn"), 0u);
}

} // namespace

TEST(World, CreateRopeRefusesABendWithNoSolidInsideItsTurn) {
    expectBendsTurningAwayRefused<float>();
    expectBendsTurningAwayRefused<Fixed>();
}

TEST(World, CreateRopeTakesABendOnABoxCornerThatTurnsRoundTheBox) {
    World w = World::create(WorldDef<float>{}, TileMap::create(40, 30, 8).value()).value();
    ASSERT_TRUE(w.createBox(BoxDef<float>{{120.0f, 80.0f}, {32.0f, 16.0f}}).ok());
    RopeDef<float> def;
    def.endA = {100.0f, 100.0f};
    def.bends = {{120.0f, 80.0f}, {152.0f, 80.0f}}; // over the box's two top corners
    def.endB = {180.0f, 110.0f};
    def.length = 110.0f;
    const auto draped = w.createRope(def);
    ASSERT_TRUE(draped.ok()) << draped.error().message;
    // Without the box, the same corners are air.
    const auto alone = Rope::create(def, w.map());
    ASSERT_FALSE(alone.ok());
    EXPECT_EQ(alone.error().message, "rope bend 0 at (120, 80) is not on a convex corner of the tiles");
    // Over the top-left corner from above: the box is not inside the turn.
    def.endA = {100.0f, 60.0f};
    const auto away = w.createRope(def);
    ASSERT_FALSE(away.ok());
    EXPECT_EQ(away.error().message,
              "rope bend 0 at (120, 80) turns away from the solid there: no solid lies inside its turn");
    // A point on the box's top face is no corner.
    def.bends = {{130.0f, 80.0f}, {152.0f, 80.0f}};
    const auto face = w.createRope(def);
    ASSERT_FALSE(face.ok());
    EXPECT_EQ(face.error().message, "rope bend 0 at (130, 80) is not on a convex corner of the tiles and boxes");
    // Through the box: refused by the same validator.
    def.endA = {100.0f, 100.0f};
    def.bends = {};
    def.endB = {160.0f, 90.0f};
    const auto through = w.createRope(def);
    ASSERT_FALSE(through.ok());
    EXPECT_EQ(through.error().message, "the starting rope runs through moving box 0 (segment 0)");
}
