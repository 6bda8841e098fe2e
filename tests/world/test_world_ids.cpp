// World's ids: create and destroy, and a stale, destroyed, foreign or null id refused with a
// message, never reaching another rope; snapshots of worlds with destroyed slots.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "umirope/snapshot.hpp"
#include "umirope/world.hpp"
#include "umirope_tools/hash.hpp"

using namespace umirope;

namespace {

RopeDef<float> hanging(float x, float length) {
    RopeDef<float> d{.endA = {x, 20.0f}, .endB = {x + 30.0f, 40.0f}, .length = length, .kindA = EndKind::Hooked};
    return d;
}

World emptyWorld() { return World::create(WorldDef<float>{}).value(); }

bool says(const Status& s, const std::string& what) {
    return !s.ok() && s.error().message.find(what) != std::string::npos;
}
template <class V>
bool says(const Result<V>& r, const std::string& what) {
    return !r.ok() && r.error().message.find(what) != std::string::npos;
}

} // namespace

TEST(WorldIds, DestroyRemovesTheRopeAndRefusesItsId) {
    World w = emptyWorld();
    const RopeId a = w.createRope(hanging(0.0f, 50.0f)).value();
    const RopeId b = w.createRope(hanging(100.0f, 60.0f)).value();
    ASSERT_EQ(w.ropeCount(), 2u);
    ASSERT_TRUE(w.destroyRope(a).ok());
    EXPECT_EQ(w.ropeCount(), 1u);
    EXPECT_EQ(w.findRope(a), nullptr);
    EXPECT_FALSE(w.contains(a));
    EXPECT_TRUE(says(w.destroyRope(a), "destroyed"));
    EXPECT_TRUE(
        says(w.setLength(a, 10.0f), "setLength: rope id {index 0, generation 1} names a rope that was destroyed"));
    EXPECT_TRUE(says(w.reel(a, 1.0f, 1.0f), "destroyed"));
    EXPECT_TRUE(says(w.setEndKind(a, RopeEnd::B, EndKind::Hooked), "destroyed"));
    EXPECT_TRUE(says(w.setVelocity(a, RopeEnd::B, {1.0f, 0.0f}), "destroyed"));
    EXPECT_TRUE(says(w.setStiffness(a, 0.5f), "destroyed"));
    EXPECT_TRUE(says(w.driveEnd(a, RopeEnd::A, {1.0f, 1.0f}), "destroyed"));
    try {
        (void)w.rope(a);
        FAIL() << "rope() on a destroyed id did not throw";
    } catch (const std::out_of_range& e) {
        EXPECT_NE(std::string(e.what()).find("destroyed"), std::string::npos) << e.what();
    }
    // The other rope is untouched and still stepped.
    EXPECT_EQ(w.rope(b).length(), 60.0f);
    w.step(10);
    int seen = 0;
    for (const Rope& r : w.ropes()) {
        EXPECT_EQ(&r, w.findRope(b));
        ++seen;
    }
    EXPECT_EQ(seen, 1);
    EXPECT_EQ(w.ropeIds(), std::vector<RopeId>{b});
}

TEST(WorldIds, StaleIdNeverNamesTheRopeThatReusesItsSlot) {
    World w = emptyWorld();
    const RopeId old = w.createRope(hanging(0.0f, 50.0f)).value();
    ASSERT_TRUE(w.destroyRope(old).ok());
    const RopeId reused = w.createRope(hanging(0.0f, 77.0f)).value();
    EXPECT_EQ(reused.index, old.index); // the lowest free slot is taken again
    EXPECT_EQ(reused.generation, old.generation + 1);
    EXPECT_NE(reused, old);
    EXPECT_EQ(w.findRope(old), nullptr);
    EXPECT_TRUE(says(w.setLength(old, 5.0f), "destroyed"));
    EXPECT_EQ(w.rope(reused).length(), 77.0f); // the refusal did not reach the new rope
    EXPECT_EQ(w.slotCount(), 1u);
}

TEST(WorldIds, ForeignAndNullIdsAreRefused) {
    World one = emptyWorld();
    World two = emptyWorld();
    const RopeId mine = one.createRope(hanging(0.0f, 50.0f)).value();
    (void)two.createRope(hanging(0.0f, 90.0f)).value(); // same slot and generation in two
    EXPECT_EQ(two.findRope(mine), nullptr);
    EXPECT_TRUE(says(two.setLength(mine, 5.0f), "belongs to another world"));
    EXPECT_EQ(two.ropes().begin()->length(), 90.0f);
    EXPECT_EQ(one.findRope(RopeId{}), nullptr);
    EXPECT_TRUE(says(one.destroyRope(RopeId{}), "is null"));
    EXPECT_THROW((void)one.rope(RopeId{}), std::out_of_range);
    // A copy of a world is the same world at another moment: its ids name the same ropes.
    World copy = one;
    ASSERT_NE(copy.findRope(mine), nullptr);
    EXPECT_EQ(copy.rope(mine).length(), 50.0f);
}

TEST(WorldIds, ByIdOperationsReachTheirRope) {
    World w = emptyWorld();
    const RopeId a = w.createRope(hanging(0.0f, 50.0f)).value();
    const RopeId b = w.createRope(hanging(100.0f, 60.0f)).value();
    ASSERT_TRUE(w.setLength(a, 40.0f).ok());
    ASSERT_TRUE(w.reel(b, 10.0f, 1.0f).ok());
    ASSERT_TRUE(w.setStiffness(a, 0.5f).ok());
    ASSERT_TRUE(w.setEndKind(b, RopeEnd::A, EndKind::Free).ok());
    ASSERT_TRUE(w.setVelocity(b, RopeEnd::B, {2.0f, 0.0f}).ok());
    const auto at = w.driveEnd(a, RopeEnd::A, {5.0f, 25.0f});
    ASSERT_TRUE(at.ok());
    EXPECT_EQ(at.value().stopped, (Vec2<float>{5.0f, 25.0f}));
    EXPECT_FALSE(at.value().blocked);
    EXPECT_EQ(w.rope(a).length(), 40.0f);
    EXPECT_EQ(w.rope(a).stiffness(), 0.5f);
    EXPECT_EQ(w.rope(b).length(), 50.0f);
    EXPECT_FALSE(w.rope(b).endA().held());
    EXPECT_EQ(w.rope(b).endB().velocity(), (Vec2<float>{2.0f, 0.0f}));
    EXPECT_TRUE(says(w.setLength(a, -1.0f), "length")); // the rope's own refusal comes through
}

TEST(WorldIds, SnapshotKeepsHolesAndGenerations) {
    World w = emptyWorld();
    const RopeId a = w.createRope(hanging(0.0f, 50.0f)).value();
    const RopeId b = w.createRope(hanging(100.0f, 60.0f)).value();
    const RopeId c = w.createRope(hanging(200.0f, 70.0f)).value();
    ASSERT_TRUE(w.destroyRope(b).ok());
    w.step(30);
    const std::vector<std::uint8_t> bytes = saveSnapshot(w).value();
    auto loaded = loadSnapshot<float>(bytes);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    World back = std::move(loaded).value();
    EXPECT_EQ(back.slotCount(), 3u);
    EXPECT_EQ(back.ropeCount(), 2u);
    EXPECT_EQ(stateHash(back), stateHash(w));
    EXPECT_EQ(saveSnapshot(back).value(), bytes);
    // A loaded world has the saved world's tag (snapshot version 3): the ids the game held name
    // the same ropes, and its own ids keep the slots and generations.
    ASSERT_NE(back.findRope(a), nullptr);
    EXPECT_EQ(stateHash(*back.findRope(a)), stateHash(w.rope(a)));
    EXPECT_EQ(back.findRope(b), nullptr); // destroyed before the save: still refused
    EXPECT_EQ(back.ropeIds(), w.ropeIds());
    const std::vector<RopeId> ids = back.ropeIds();
    ASSERT_EQ(ids.size(), 2u);
    EXPECT_EQ(ids[0].index, a.index);
    EXPECT_EQ(ids[0].generation, a.generation);
    EXPECT_EQ(ids[1].index, c.index);
    // Both continue the same way, and both reuse the hole the same way.
    const RopeId wNew = w.createRope(hanging(100.0f, 65.0f)).value();
    const RopeId backNew = back.createRope(hanging(100.0f, 65.0f)).value();
    EXPECT_EQ(wNew.index, b.index);
    EXPECT_EQ(backNew.index, wNew.index);
    EXPECT_EQ(backNew.generation, wNew.generation);
    w.step(60);
    back.step(60);
    EXPECT_EQ(stateHash(back), stateHash(w));
}

// Ropes and boxes draw their ids from one table: no index names both, an id of one kind made
// from the other's index is refused saying what it names, and a freed entry goes to either.
TEST(WorldIds, RopesAndBoxesShareOneTableOfIds) {
    TileMap map = TileMap::create(20, 10, 8).value();
    World w = World::create(WorldDef<float>{}, map).value();
    const RopeId r0 = w.createRope(hanging(0.0f, 50.0f)).value();
    const BoxId b1 = w.createBox(BoxDef<float>{{100.0f, 60.0f}, {8.0f, 8.0f}}).value();
    const RopeId r2 = w.createRope(hanging(40.0f, 50.0f)).value();
    EXPECT_EQ(r0.index, 0u);
    EXPECT_EQ(b1.index, 1u);
    EXPECT_EQ(r2.index, 2u);
    const RopeId asRope{b1.index, b1.generation, b1.world};
    EXPECT_TRUE(says(w.reel(asRope, 1.0f, 8.0f), "names a box, not a rope"));
    EXPECT_EQ(w.findRope(asRope), nullptr);
    const BoxId asBox{r2.index, r2.generation, r2.world};
    EXPECT_TRUE(says(w.moveBox(asBox, {0.0f, 0.0f}), "box id names a rope, not a box"));
    EXPECT_FALSE(w.box(asBox).ok());
    // The box's entry, freed, goes to the next rope; the old box id is refused as destroyed.
    ASSERT_TRUE(w.destroyBox(b1).ok());
    const RopeId r1 = w.createRope(hanging(80.0f, 50.0f)).value();
    EXPECT_EQ(r1.index, 1u);
    EXPECT_EQ(r1.generation, 2u);
    EXPECT_TRUE(says(w.moveBox(b1, {0.0f, 0.0f}), "box id names a box that was destroyed"));
    // Its cell is the third (cells are the ropes' own), and a snapshot keeps it all.
    EXPECT_EQ(w.slotCount(), 3u);
    World back = loadSnapshot<float>(saveSnapshot(w).value()).value();
    EXPECT_EQ(back.ropeIds(), w.ropeIds());
    EXPECT_TRUE(says(back.moveBox(b1, {0.0f, 0.0f}), "box id names a box that was destroyed"));
    const BoxId next = back.createBox(BoxDef<float>{{100.0f, 60.0f}, {8.0f, 8.0f}}).value();
    EXPECT_EQ(next, w.createBox(BoxDef<float>{{100.0f, 60.0f}, {8.0f, 8.0f}}).value());
    EXPECT_EQ(next.index, 3u);
}

TEST(WorldIds, ValueOnAnErrorThrowsItsMessage) {
    World w = emptyWorld();
    RopeDef<float> bad = hanging(0.0f, 0.0f);
    const auto id = w.createRope(bad);
    ASSERT_FALSE(id.ok());
    try {
        (void)id.value();
        FAIL() << "value() on an error did not throw";
    } catch (const BadResultAccess& e) {
        EXPECT_EQ(std::string(e.what()), id.error().message);
    }
    const Status fine;
    EXPECT_TRUE(fine.ok());
    EXPECT_TRUE(static_cast<bool>(fine));
    EXPECT_THROW((void)fine.error(), BadResultAccess);
}

TEST(Status, CopiesAndMovesKeepTheError) {
    // A game keeps a refusal (a copy in a log, a move into a queue): the message must survive
    // both, and the original copied from must keep its own.
    World w = emptyWorld();
    const Status refused = w.moveBox(BoxId{}, {0.0f, 0.0f});
    ASSERT_FALSE(refused.ok());
    const std::string message = refused.error().message;
    EXPECT_NE(message.find("moveBox"), std::string::npos) << message;
    Status copy = refused;
    EXPECT_FALSE(copy.ok());
    EXPECT_EQ(copy.error().message, message);
    EXPECT_EQ(refused.error().message, message);
    Status moved = std::move(copy);
    EXPECT_FALSE(moved.ok());
    EXPECT_EQ(moved.error().message, message);
    Status assigned;
    assigned = refused;
    EXPECT_EQ(assigned.error().message, message);
    assigned = Status{};
    EXPECT_TRUE(assigned.ok());
    EXPECT_THROW((void)assigned.error(), BadResultAccess);
}
