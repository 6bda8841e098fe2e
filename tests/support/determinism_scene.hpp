#pragma once
// The determinism scene (issue 6), shared by tests/world/test_determinism.cpp, tests/test_snapshot.cpp
// and the cross-compiler program tests/hash/fixed_hash.cpp: a 40×30 map of 8 px tiles with a
// block, a pillar and a floor; three ropes that wrap, unwrap, reel and swing.
#include <cstdint>

#include "umirope/world.hpp"
#include "umirope_tools/hash.hpp"

namespace umirope::scene {

/// Hashes after kFrames frames, committed. If the rope code changes on purpose, rerun the
/// tests, and update these in the same commit with a message saying why.
inline constexpr int kFrames = 10000;
inline constexpr std::uint64_t kFloatHash = 0x2ba407a98d3d0536ull;
inline constexpr std::uint64_t kFixedHash = 0x1aab34ebb7f998a8ull;

inline TileMap determinismMap() {
    TileMap m = TileMap::create(40, 30, 8).value();
    for (int x = 18; x < 22; ++x)
        for (int y = 10; y < 12; ++y) m.setSolid(x, y, true);
    for (int y = 15; y < 19; ++y) m.setSolid(12, y, true);
    for (int x = 0; x < 40; ++x) m.setSolid(x, 29, true);
    for (int y = 0; y < 29; ++y) {
        m.setSolid(0, y, true);
        m.setSolid(39, y, true);
    }
    return m;
}

template <class T, class B = std::deque<Bend<T>>>
BasicWorld<T, B> makeWorld() {
    using S = ScalarTraits<T>;
    auto at = [](float x, float y) { return Vec2<T>{S::fromFloat(x), S::fromFloat(y)}; };
    BasicWorld<T, B> w = BasicWorld<T, B>::create(WorldDef<T>{}, determinismMap()).value();
    RopeDef<T> hook; // hung from a hook, released sideways: swings round the pillar
    hook.endA = at(100, 100);
    hook.endB = at(40, 100);
    hook.length = S::fromInt(60);
    hook.kindA = EndKind::Hooked;
    hook.metric = Metric::Manhattan;
    hook.divide = Divide::Table;
    (void)w.createRope(hook).value();
    RopeDef<T> over; // over the block, both ends free
    over.endA = at(130, 130);
    over.endB = at(190, 120);
    over.bends = {at(144, 80), at(176, 80)};
    over.velocityA = at(1.5f, 0);
    over.length = S::fromInt(120);
    over.metric = Metric::Magnitude;
    (void)w.createRope(over).value();
    RopeDef<T> bouncy; // a soft rope from the ceiling round the block's right side
    bouncy.endA = at(200, 40);
    bouncy.endB = at(260, 40);
    bouncy.length = S::fromInt(70);
    bouncy.kindA = EndKind::Hooked;
    bouncy.stiffness = S::fromFloat(0.2f);
    bouncy.friction = S::fromFloat(0.99f);
    bouncy.metric = Metric::Octagonal;
    (void)w.createRope(bouncy).value();
    return w;
}

/// One frame of the scene's script: reel the hook rope in and out, then step.
template <class T, class B>
void stepScript(BasicWorld<T, B>& w) {
    using S = ScalarTraits<T>;
    const std::uint64_t f = w.frame();
    const std::vector<RopeId> ids = w.ropeIds(); // hook, over, bouncy
    const T delta = (f % 600) < 300 ? S::fromFloat(0.125f) : S::fromFloat(-0.125f);
    (void)w.reel(ids[0], delta, S::fromInt(20));
    if (f % 1000 == 500) (void)w.setVelocity(ids[2], RopeEnd::B, Vec2<T>{S::fromInt(-6), S::fromInt(-3)});
    w.step();
}

/// Runs the scene for frames frames and returns the final state hash.
template <class T, class B = std::deque<Bend<T>>>
std::uint64_t runHash(int frames) {
    BasicWorld<T, B> w = makeWorld<T, B>();
    for (int i = 0; i < frames; ++i) stepScript(w);
    return stateHash(w);
}

} // namespace umirope::scene
