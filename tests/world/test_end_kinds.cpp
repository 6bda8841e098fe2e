// The three kinds of rope end (particle.hpp's EndKind) as a game meets them: a hooked end rides
// the box or belt it hangs on, a driven end is the game's alone (pushed out of a box's way, never
// carried), and the values a game hangs on its ropes and boxes.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "support/scenes.hpp"
#include "umirope/world.hpp"

namespace {

using namespace umirope;
using umirope::testing::mapOf;

// 20 x 10 tiles of 8 px, open but for the floor row.
TileMap openRoom() {
    return mapOf("....................\n"
                 "....................\n"
                 "....................\n"
                 "....................\n"
                 "....................\n"
                 "....................\n"
                 "....................\n"
                 "....................\n"
                 "....................\n"
                 "####################\n");
}

// BoxAndLine in the open room, under a gravity of 0.25 px/frame² (which held ends ignore).
struct BoxAndLine : umirope::testing::BoxAndLine {
    BoxAndLine(Vec2<float> b, EndKind kind)
        : umirope::testing::BoxAndLine(World::create(WorldDef<float>{{0.0f, 0.25f}}, openRoom()).value(), b, kind) {}
};

TEST(EndKind, ABoxCarriesAHookedEndOnItsTrailingFaceButLeavesADrivenOne) {
    // End B on the box's left face; the box moves 8 px right, away from it.
    BoxAndLine hooked({80.0f, 44.0f}, EndKind::Hooked), driven({80.0f, 44.0f}, EndKind::Driven);
    for (BoxAndLine* s : {&hooked, &driven}) {
        ASSERT_TRUE(s->world.moveBox(s->box, {88.0f, 40.0f}).ok());
        s->world.step();
        EXPECT_TRUE(s->world.cuts().empty());
    }
    EXPECT_EQ(hooked.endB(), (Vec2<float>{88.0f, 44.0f})); // rode the face
    EXPECT_EQ(driven.endB(), (Vec2<float>{80.0f, 44.0f})); // where the game left it
}

TEST(EndKind, ABoxRunningIntoADrivenEndPushesItOutThroughItsLeadingFace) {
    // End B 4 px left of the box; the box moves 8 px left, over it.
    BoxAndLine driven({76.0f, 44.0f}, EndKind::Driven);
    ASSERT_TRUE(driven.world.moveBox(driven.box, {72.0f, 40.0f}).ok());
    driven.world.step();
    EXPECT_TRUE(driven.world.cuts().empty());
    EXPECT_EQ(driven.endB(), (Vec2<float>{72.0f, 44.0f}));
    EXPECT_EQ(driven.world.rope(driven.rope).endB().kind, EndKind::Driven);
    // Pushed, it stays held: gravity and the line leave it where the box put it.
    driven.world.step(10);
    EXPECT_EQ(driven.endB(), (Vec2<float>{72.0f, 44.0f}));
}

TEST(EndKind, ABoxRidingUnderADrivenEndLiftsItButNeverCarriesItSideways) {
    // End B on the box's top face. Sideways the box slides under it; rising, it pushes it up.
    BoxAndLine driven({88.0f, 40.0f}, EndKind::Driven);
    ASSERT_TRUE(driven.world.moveBox(driven.box, {84.0f, 40.0f}).ok());
    driven.world.step();
    EXPECT_EQ(driven.endB(), (Vec2<float>{88.0f, 40.0f}));
    ASSERT_TRUE(driven.world.moveBox(driven.box, {84.0f, 36.0f}).ok());
    driven.world.step();
    EXPECT_TRUE(driven.world.cuts().empty());
    EXPECT_EQ(driven.endB(), (Vec2<float>{88.0f, 36.0f}));
}

TEST(EndKind, ABeltCarriesAHookedEndButNotADrivenOne) {
    TileMap map = openRoom();
    for (int cx = 2; cx <= 12; ++cx) ASSERT_TRUE(map.setBelt(cx, 9, 1.0f));
    for (const EndKind kind : {EndKind::Hooked, EndKind::Driven}) {
        World w = World::create(WorldDef<float>{}, map).value();
        RopeDef<float> d{.endA = {50.0f, 72.0f}, .endB = {50.0f, 20.0f}, .length = 52.0f};
        d.kindA = kind;
        d.kindB = EndKind::Hooked;
        const RopeId id = w.createRope(d).value();
        w.step(5);
        EXPECT_EQ(w.rope(id).endA().position, (Vec2<float>{kind == EndKind::Hooked ? 55.0f : 50.0f, 72.0f}))
            << static_cast<int>(kind);
    }
}

TEST(EndKind, UnknownKindsAndEndsAreRefusedAndChangeNothing) {
    World w = World::create(WorldDef<float>{}, openRoom()).value();
    RopeDef<float> d{.endA = {20.0f, 20.0f}, .endB = {60.0f, 20.0f}, .length = 40.0f};
    d.kindB = static_cast<EndKind>(7);
    auto bad = w.createRope(d);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("end kind"), std::string::npos) << bad.error().message;
    d.kindB = EndKind::Driven;
    const RopeId id = w.createRope(d).value();
    const Status kind = w.setEndKind(id, RopeEnd::A, static_cast<EndKind>(3));
    ASSERT_FALSE(kind.ok());
    EXPECT_NE(kind.error().message.find("setEndKind: end kind is not free, hooked or driven"), std::string::npos)
        << kind.error().message;
    EXPECT_FALSE(w.setEndKind(id, static_cast<RopeEnd>(5), EndKind::Hooked).ok());
    EXPECT_EQ(w.rope(id).endA().kind, EndKind::Free);
    EXPECT_EQ(w.rope(id).endB().kind, EndKind::Driven);
    // A driven end made free starts at rest and falls like any free end.
    w.step(3);
    ASSERT_TRUE(w.setEndKind(id, RopeEnd::B, EndKind::Free).ok());
    EXPECT_EQ(w.rope(id).endB().velocity(), (Vec2<float>{}));
}

TEST(UserData, RopesAndBoxesKeepTheGamesValues) {
    World w = World::create(WorldDef<float>{}, openRoom()).value();
    RopeDef<float> d{.endA = {20.0f, 20.0f}, .endB = {60.0f, 20.0f}, .length = 40.0f, .userData = 42};
    const RopeId rope = w.createRope(d).value();
    EXPECT_EQ(w.rope(rope).userData(), 42u);
    ASSERT_TRUE(w.setUserData(rope, ~std::uint64_t{0}).ok());
    EXPECT_EQ(w.rope(rope).userData(), ~std::uint64_t{0});
    const BoxId first = w.createBox(BoxDef<float>{{80.0f, 8.0f}, {8.0f, 8.0f}, 7}).value();
    const BoxId second = w.createBox(BoxDef<float>{{120.0f, 8.0f}, {8.0f, 8.0f}, 9}).value();
    ASSERT_TRUE(w.setBoxUserData(second, 10).ok());
    ASSERT_TRUE(w.destroyBox(first).ok());
    // The second box moved down one place in the dense store; its value went with it.
    EXPECT_EQ(w.boxUserData(second).value(), 10u);
    const auto gone = w.boxUserData(first);
    ASSERT_FALSE(gone.ok());
    EXPECT_NE(gone.error().message.find("destroyed"), std::string::npos) << gone.error().message;
    EXPECT_FALSE(w.setBoxUserData(first, 1).ok());
    ASSERT_TRUE(w.destroyRope(rope).ok());
    EXPECT_FALSE(w.setUserData(rope, 1).ok());
}

} // namespace
