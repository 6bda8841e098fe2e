// World::setBoxVelocity: a kinematic box that moves by its velocity each step, as Box2D's
// kinematic bodies do. Judged against the way a game moved boxes before: moveBox to its place
// plus the velocity, every frame. The two must step the world to the same bits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/scenes.hpp"
#include "umirope/umirope.hpp"

namespace {

using namespace umirope;
using umirope::testing::at;
using umirope::testing::mapOf;

// A room with a ledge; a lift of 24 x 8 px under a hook, a rope hooked on its top face and
// hanging off its left corner with a free end, and a second rope driven across its path.
template <class T>
struct LiftRoom {
    BasicWorld<T> world;
    BoxId lift;

    LiftRoom()
        : world(BasicWorld<T>::create(WorldDef<T>{at<T>(0.0f, 0.25f)}, mapOf("....................\n"
                                                                             "....................\n"
                                                                             "....................\n"
                                                                             "....................\n"
                                                                             "..........###.......\n"
                                                                             "....................\n"
                                                                             "....................\n"
                                                                             "....................\n"
                                                                             "....................\n"
                                                                             "....................\n"
                                                                             "....................\n"
                                                                             "....................\n"
                                                                             "....................\n"
                                                                             "....................\n"
                                                                             "....................\n"
                                                                             "####################\n"))
                    .value()) {
        lift = world.createBox(BoxDef<T>{at<T>(40.0f, 80.0f), at<T>(24.0f, 8.0f)}).value();
        RopeDef<T> hung{
            .endA = at<T>(52.0f, 80.0f), .endB = at<T>(30.0f, 96.0f), .length = ScalarTraits<T>::fromInt(40)};
        hung.kindA = EndKind::Hooked;
        hung.bends = {at<T>(40.0f, 80.0f)};
        EXPECT_TRUE(world.createRope(hung).ok());
        RopeDef<T> driven{
            .endA = at<T>(8.0f, 20.0f), .endB = at<T>(120.0f, 60.0f), .length = ScalarTraits<T>::fromInt(140)};
        driven.kindA = EndKind::Hooked;
        driven.kindB = EndKind::Driven;
        EXPECT_TRUE(world.createRope(driven).ok());
    }
};

// The lift's path: up and right, then (frame 40 on) down and left, then back at frame 80.
template <class T>
Vec2<T> liftVelocity(int frame) {
    if (frame < 40) return at<T>(0.75f, -0.5f);
    if (frame < 80) return at<T>(-1.25f, 0.375f);
    return at<T>(0.5f, 0.0f);
}

template <class T>
void expectVelocityIsMoveBoxEachFrame() {
    LiftRoom<T> byVelocity, byMove;
    std::size_t events = 0;
    for (int f = 0; f < 120; ++f) {
        if (f == 0 || f == 40 || f == 80) {
            ASSERT_TRUE(byVelocity.world.setBoxVelocity(byVelocity.lift, liftVelocity<T>(f)));
        }
        const Vec2<T> lo = byMove.world.box(byMove.lift).value().lo;
        ASSERT_TRUE(byMove.world.moveBox(byMove.lift, lo + liftVelocity<T>(f)));
        byVelocity.world.step();
        byMove.world.step();
        ASSERT_EQ(byVelocity.world.box(byVelocity.lift).value(), byMove.world.box(byMove.lift).value())
            << "frame " << f;
        ASSERT_EQ(byVelocity.world.events().size(), byMove.world.events().size()) << "frame " << f;
        events += byVelocity.world.events().size();
        const auto ids = byVelocity.world.ropeIds(), others = byMove.world.ropeIds();
        ASSERT_EQ(ids.size(), others.size()) << "frame " << f;
        for (std::size_t k = 0; k < ids.size(); ++k) {
            std::vector<Vec2<T>> p, q;
            byVelocity.world.rope(ids[k]).points(p);
            byMove.world.rope(others[k]).points(q);
            ASSERT_TRUE(p == q) << "frame " << f;
        }
    }
    EXPECT_GT(events, 0u); // the lift did carry the line
    EXPECT_EQ(byVelocity.world.boxVelocity(byVelocity.lift).value(), liftVelocity<T>(80));
}

TEST(BoxVelocity, MovesTheBoxEachStepAsMoveBoxToItsPlacePlusTheVelocity) {
    expectVelocityIsMoveBoxEachFrame<float>();
    expectVelocityIsMoveBoxEachFrame<Fixed>();
}

TEST(BoxVelocity, AMoveBoxTargetWinsForItsStepAndTheVelocityGoesOnFromThere) {
    LiftRoom<float> room;
    World& w = room.world;
    ASSERT_TRUE(w.setBoxVelocity(room.lift, {1.0f, 0.0f}));
    w.step();
    EXPECT_EQ(w.box(room.lift).value().lo, (Vec2<float>{41.0f, 80.0f}));
    ASSERT_TRUE(w.moveBox(room.lift, {44.0f, 78.0f}));
    w.step();
    EXPECT_EQ(w.box(room.lift).value().lo, (Vec2<float>{44.0f, 78.0f}));
    w.step();
    EXPECT_EQ(w.box(room.lift).value().lo, (Vec2<float>{45.0f, 78.0f}));
    // stepBoxes() moves to moveBox targets alone; the step that follows in that frame does not
    // add the velocity to a box moveBox placed.
    ASSERT_TRUE(w.moveBox(room.lift, {47.0f, 78.0f}));
    w.stepBoxes();
    EXPECT_EQ(w.box(room.lift).value().lo, (Vec2<float>{47.0f, 78.0f}));
    w.step();
    EXPECT_EQ(w.box(room.lift).value().lo, (Vec2<float>{47.0f, 78.0f}));
    w.step();
    EXPECT_EQ(w.box(room.lift).value().lo, (Vec2<float>{48.0f, 78.0f}));
    // Velocity 0: the box stands, and the boxes settle.
    ASSERT_TRUE(w.setBoxVelocity(room.lift, {0.0f, 0.0f}));
    w.step(5);
    EXPECT_EQ(w.box(room.lift).value().lo, (Vec2<float>{48.0f, 78.0f}));
}

TEST(BoxVelocity, RefusesVelocitiesThatAreNotFiniteOrPastTheLimit) {
    LiftRoom<float> room;
    World& w = room.world;
    ASSERT_TRUE(w.setBoxVelocity(room.lift, {0.5f, 0.0f}));
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (const Vec2<float> v : {Vec2<float>{nan, 0.0f}, Vec2<float>{0.0f, inf}, Vec2<float>{-inf, 0.0f},
                                Vec2<float>{0.0f, 2.0f * kCoordinateLimit}}) {
        const Status s = w.setBoxVelocity(room.lift, v);
        ASSERT_FALSE(s.ok());
        EXPECT_NE(s.error().message.find("setBoxVelocity: the velocity is"), std::string::npos) << s.error().message;
    }
    EXPECT_EQ(w.boxVelocity(room.lift).value(), (Vec2<float>{0.5f, 0.0f})); // refused: unchanged
    auto made = w.createBox(BoxDef<float>{{120.0f, 8.0f}, {8.0f, 8.0f}, 0, {nan, 1.0f}});
    ASSERT_FALSE(made.ok());
    EXPECT_NE(made.error().message.find("createBox: the velocity is not finite"), std::string::npos);
    EXPECT_EQ(w.boxIds().size(), 1u);
    EXPECT_FALSE(w.setBoxVelocity(BoxId{}, {1.0f, 0.0f}).ok());
    EXPECT_FALSE(w.boxVelocity(BoxId{}).ok());
}

TEST(BoxVelocity, ABoxThatWouldLeaveTheAcceptedRangeStopsAtItsEdge) {
    LiftRoom<float> room;
    World& w = room.world;
    const float x = kCoordinateLimit - 24.0f; // its right side 16 px short of the limit
    const BoxId far = w.createBox(BoxDef<float>{{x, 8.0f}, {8.0f, 8.0f}, 0, {10.0f, 0.0f}}).value();
    w.step();
    EXPECT_EQ(w.box(far).value().lo, (Vec2<float>{x + 10.0f, 8.0f}));
    w.step(); // the right side would reach the limit itself: the box stays
    EXPECT_EQ(w.box(far).value().lo, (Vec2<float>{x + 10.0f, 8.0f}));
    EXPECT_EQ(w.boxVelocity(far).value(), (Vec2<float>{0.0f, 0.0f}));
}

template <class T>
void expectSavedMovingBoxGoesOn() {
    LiftRoom<T> room;
    ASSERT_TRUE(room.world.setBoxVelocity(room.lift, liftVelocity<T>(0)));
    room.world.step(30);
    // A moveBox pending at the save: the loaded world takes it, not the velocity, next step.
    ASSERT_TRUE(room.world.moveBox(room.lift, room.world.box(room.lift).value().lo + at<T>(1.0f, 1.0f)));
    auto back = loadSnapshot<T>(saveSnapshot(room.world).value());
    ASSERT_TRUE(back.ok()) << back.error().message;
    BasicWorld<T> loaded = std::move(back).value();
    EXPECT_EQ(loaded.boxVelocity(room.lift).value(), liftVelocity<T>(0));
    for (int f = 0; f < 200; ++f) {
        room.world.step();
        loaded.step();
    }
    EXPECT_EQ(saveSnapshot(loaded).value(), saveSnapshot(room.world).value());
}

TEST(BoxVelocity, ASavedMovingBoxGoesOnAsIfNeverSaved) {
    expectSavedMovingBoxGoesOn<float>();
    expectSavedMovingBoxGoesOn<Fixed>();
}

} // namespace
