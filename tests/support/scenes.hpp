// Scene builders shared by the suites: maps from ASCII, random tiles and boxes on a lattice,
// random free points. Each draws from the caller's Random in a fixed order, so that a suite that
// moves to them draws the cases it drew before.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "support/exact_harness.hpp"
#include "umirope/box.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/world.hpp"
#include "umirope_tools/cave.hpp"

namespace umirope::testing {

/// The point (x, y), px, in the scalar T (float or Q16.16, as it rounds).
template <class T>
Vec2<T> at(float x, float y) {
    return {ScalarTraits<T>::fromFloat(x), ScalarTraits<T>::fromFloat(y)};
}

/// The map an ASCII picture draws (8 px tiles unless told); a picture the loader refuses fails
/// the test with the loader's message, and gives an empty map.
inline TileMap mapOf(const char* ascii, int tileSize = 8) {
    auto m = TileMap::fromAscii(ascii, tileSize, "test");
    EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
    return m.ok() ? std::move(m).value() : TileMap::create(1, 1, tileSize).value();
}

/// A w x h map of 8 px tiles, each solid with chance `density`: a full tile, or with `slopes`
/// any of the full tile and the four 45° slopes, equally likely.
inline TileMap randomTiles(Random& rng, int w, int h, double density, bool slopes) {
    static constexpr TileShape kShapes[] = {TileShape::Full, TileShape::SlopeBR, TileShape::SlopeBL, TileShape::SlopeTR,
                                            TileShape::SlopeTL};
    TileMap map = TileMap::create(w, h, 8).value();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (rng.uniform() < density) map.setShape(x, y, kShapes[rng.below(slopes ? 5 : 1)]);
    return map;
}

/// One to three boxes with corners on the 1 px lattice in [0, 44) px, 1 to 16 px a side; with
/// `onGrid`, each box is instead on the 8 px tile grid half the time (then 8 or 16 px a side),
/// so that its corners meet tiles' corners and faces.
inline std::vector<Box<float>> randomBoxes(Random& rng, bool onGrid) {
    std::vector<Box<float>> boxes;
    const int n = 1 + static_cast<int>(rng.below(3));
    for (int i = 0; i < n; ++i) {
        const float step = onGrid && rng.uniform() < 0.5 ? 8.0f : 1.0f;
        const float x = step * static_cast<float>(rng.below(static_cast<std::uint64_t>(44 / step)));
        const float y = step * static_cast<float>(rng.below(static_cast<std::uint64_t>(44 / step)));
        boxes.push_back({{x, y},
                         {x + step * (1.0f + static_cast<float>(rng.below(step > 1.0f ? 2 : 16))),
                          y + step * (1.0f + static_cast<float>(rng.below(step > 1.0f ? 2 : 16)))}});
    }
    return boxes;
}

/// A point of the 1 px lattice on a 6 x 6 map of 8 px tiles: a corner of one of the boxes with
/// chance `atBox`, else a grid vertex with chance `atVertex`, else any lattice point.
inline Vec2<float> latticePoint(Random& rng, const std::vector<Box<float>>& boxes, double atBox, double atVertex) {
    if (rng.uniform() < atBox) {
        const Box<float>& b = boxes[rng.below(boxes.size())];
        return {rng.uniform() < 0.5 ? b.lo.x : b.hi.x, rng.uniform() < 0.5 ? b.lo.y : b.hi.y};
    }
    if (rng.uniform() < atVertex)
        return {8.0f * static_cast<float>(rng.below(7)), 8.0f * static_cast<float>(rng.below(7))};
    return {static_cast<float>(rng.below(49)), static_cast<float>(rng.below(49))};
}

/// The boxes in double, for the float checker (check.hpp).
inline std::vector<Box<double>> boxesInDouble(const std::vector<Box<float>>& boxes) {
    std::vector<Box<double>> out;
    for (const Box<float>& b : boxes) out.push_back({{b.lo.x, b.lo.y}, {b.hi.x, b.hi.y}});
    return out;
}

/// A random free point of the map, px, as float coordinates the scalar T holds exactly; a third
/// of them on a grid line or vertex (resting on faces, in corners). False after 100 tries.
template <class T>
bool randomFreeSpot(Random& rng, const TileMap& map, Vec2<float>& out) {
    const float ts = static_cast<float>(map.tileSize());
    for (int tries = 0; tries < 100; ++tries) {
        Vec2<float> p{static_cast<float>(rng.uniform(0.0, map.width() * ts)),
                      static_cast<float>(rng.uniform(0.0, map.height() * ts))};
        const int snap = static_cast<int>(rng.below(6));
        if (snap == 0 || snap == 2) p.x = std::round(p.x / ts) * ts;
        if (snap == 1 || snap == 2) p.y = std::round(p.y / ts) * ts;
        const Vec2<T> held = fromF<T>(p);
        p = {toF(held.x), toF(held.y)};
        if (freePoint(map, p)) {
            out = p;
            return true;
        }
    }
    return false;
}

/// The events of one kind in world.events(), in order.
inline std::vector<RopeEvent<float>> eventsOfKind(const World& world, EventKind kind) {
    std::vector<RopeEvent<float>> out;
    for (const RopeEvent<float>& e : world.events())
        if (e.kind == kind) out.push_back(e);
    return out;
}

/// In `world`: a 16 x 8 px box at (80, 40) and a slack line of 200 px from (20, 20), hooked, to
/// `b`, end B of `kind`.
struct BoxAndLine {
    World world;
    BoxId box{};
    RopeId rope{};
    BoxAndLine(World w, Vec2<float> b, EndKind kind) : world(std::move(w)) {
        box = world.createBox(BoxDef<float>{{80.0f, 40.0f}, {16.0f, 8.0f}}).value();
        RopeDef<float> d{.endA = {20.0f, 20.0f}, .endB = b, .length = 200.0f, .mode = RopeMode::Rope};
        d.kindA = EndKind::Hooked;
        d.kindB = kind;
        rope = world.createRope(d).value();
    }
    Vec2<float> endB() const { return world.rope(rope).endB().position; }
};

/// A float world (the default gravity) in random cave `seed` of w x h tiles of 8 px, with the
/// given density and chance of slopes (CaveDef).
inline World caveWorld(std::uint64_t seed, int w, int h, double density, double slopes) {
    CaveDef cave;
    cave.width = w;
    cave.height = h;
    cave.density = density;
    cave.slopes = slopes;
    return World::create(WorldDef<float>{}, randomCave(seed, cave).value()).value();
}

/// How hangingRopes draws a rope: end A at a random point at least 8 px inside the map, end B
/// `spread` px either side of it and 10 to `drop` px below, thrown sideways at up to `throwSpeed`
/// px/frame; A hooked, unless `kinds` (called between the length and the throw, so its draws come
/// in that order) says otherwise.
struct HangingRopes {
    int count = 6;
    int tries = 200;
    float spread = 60.0f;
    float drop = 80.0f;
    float throwSpeed = 4.0f;
    std::function<void(RopeDef<float>&, Random&)> kinds{};
};

/// Adds up to spec.count ropes (in spec.tries draws) that createRope takes: ends in free space,
/// the segment between them clear.
inline void hangingRopes(World& w, Random& rng, const HangingRopes& spec) {
    const double xMax = w.map()->width() * 8.0 - 8.0, yMax = w.map()->height() * 8.0 - 8.0;
    auto point = [&] { return Vec2<float>{float(rng.uniform(8, xMax)), float(rng.uniform(8, yMax))}; };
    for (int tries = 0; tries < spec.tries && w.ropeCount() < static_cast<std::size_t>(spec.count); ++tries) {
        RopeDef<float> d;
        d.endA = point();
        d.endB = d.endA + Vec2<float>{float(rng.uniform(-spec.spread, spec.spread)), float(rng.uniform(10, spec.drop))};
        d.length = length(d.endB - d.endA, Metric::Magnitude);
        d.kindA = EndKind::Hooked;
        if (spec.kinds) spec.kinds(d, rng);
        d.velocityB = {float(rng.uniform(-spec.throwSpeed, spec.throwSpeed)), 0.0f};
        if (d.length > 1.0f) (void)w.createRope(d);
    }
}

} // namespace umirope::testing
