// Moving boxes (issue 17): kinematic boxes the game moves each frame, at any speed. The rope wraps
// round their corners, a bend on a corner moves with the box and unwraps off it, ends ride and
// are pushed, and a box that would trap the line cuts it. Every frame is judged by a check of its
// own (GMP rationals, so it cannot round) and by the
// toolkit's tile checker.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/scenes.hpp"
#include "umirope/umirope.hpp"
#include "umirope_tools/cave.hpp"
#include "umirope_tools/check.hpp"

using namespace umirope;

namespace {

// The orientation of three points in exact rationals (GMP): no rounding at all.
int orient(Vec2<float> a, Vec2<float> b, Vec2<float> c) {
    auto q = [](float v) { return mpq_class(static_cast<double>(v)); };
    const mpq_class v = (q(b.x) - q(a.x)) * (q(c.y) - q(a.y)) - (q(b.y) - q(a.y)) * (q(c.x) - q(a.x));
    return sgn(v);
}

// Does segment a-b meet the open box? Separating axes x, y and the segment's normal.
bool meetsOpenBox(Vec2<float> a, Vec2<float> b, const Box<float>& box) {
    if (!(std::min(a.x, b.x) < box.hi.x && box.lo.x < std::max(a.x, b.x))) return false;
    if (!(std::min(a.y, b.y) < box.hi.y && box.lo.y < std::max(a.y, b.y))) return false;
    if (a == b) return true;
    const Vec2<float> c[4] = {box.lo, {box.hi.x, box.lo.y}, box.hi, {box.lo.x, box.hi.y}};
    bool pos = false, neg = false;
    for (const auto& q : c) {
        pos = pos || orient(a, b, q) > 0;
        neg = neg || orient(a, b, q) < 0;
    }
    return pos && neg;
}

// Every rope of the world clear of every box and of the tiles (the toolkit's segment and point
// tests), and turning round each box corner it bends on, strictly, with the box inside the turn.
// Returns the number of bends on box corners.
int checkWorld(const World& w, int frame) {
    int onBoxes = 0;
    std::vector<Vec2<float>> pts;
    auto d = [](Vec2<float> p) { return Vec2<double>{p.x, p.y}; };
    for (const Rope& r : w.ropes()) {
        r.points(pts);
        for (std::size_t k = 0; k + 1 < pts.size(); ++k)
            EXPECT_FALSE(segmentCrossesSolid(*w.map(), d(pts[k]), d(pts[k + 1])))
                << "frame " << frame << ": segment " << k;
        EXPECT_FALSE(pointInSolid(*w.map(), d(pts.front())) || pointInSolid(*w.map(), d(pts.back())))
            << "frame " << frame;
        for (const Box<float>& b : w.boxes()) {
            for (std::size_t k = 0; k + 1 < pts.size(); ++k)
                EXPECT_FALSE(meetsOpenBox(pts[k], pts[k + 1], b))
                    << "frame " << frame << ": segment " << k << " (" << pts[k].x << ", " << pts[k].y << ")-("
                    << pts[k + 1].x << ", " << pts[k + 1].y << ") enters box (" << b.lo.x << ", " << b.lo.y << ")-("
                    << b.hi.x << ", " << b.hi.y << ")";
            for (std::size_t k = 1; k + 1 < pts.size(); ++k) {
                if (!((pts[k].x == b.lo.x || pts[k].x == b.hi.x) && (pts[k].y == b.lo.y || pts[k].y == b.hi.y)))
                    continue;
                ++onBoxes;
                // The far corner, inside the box's quadrant at this one, lies inside the turn.
                const Vec2<float> far{pts[k].x == b.lo.x ? b.hi.x : b.lo.x, pts[k].y == b.lo.y ? b.hi.y : b.lo.y};
                const int turn = orient(pts[k], pts[k - 1], pts[k + 1]);
                EXPECT_NE(turn, 0) << "frame " << frame << ": straight at bend " << k;
                EXPECT_TRUE(orient(pts[k], pts[k - 1], far) == turn && orient(pts[k], far, pts[k + 1]) == turn)
                    << "frame " << frame << ": bend " << k << " does not turn round the box";
            }
        }
    }
    return onBoxes;
}

// An empty 200 x 64 map of 8 px tiles, a hook at (256, 64) and a rope hanging 200 px from it.
// (Both ends locked: a line held taut, whose shape is the scenery's alone.)
struct HangingRope {
    World world = World::create(WorldDef<float>{}, TileMap::create(200, 64).value()).value();
    RopeId rope;
    explicit HangingRope(bool lockedB = false) {
        RopeDef<float> def;
        def.endA = {256.0f, 64.0f};
        def.endB = {256.0f, 264.0f};
        def.length = 200.0f;
        def.kindA = EndKind::Hooked;
        def.kindB = lockedB ? EndKind::Hooked : EndKind::Free;
        rope = world.createRope(def).value();
    }
};

} // namespace

TEST(MovingBox, SweepingIntoAHangingRopeWrapsItAtEverySpeed) {
    for (const float speed : {1.0f, 3.0f, 7.5f, 40.0f, 333.0f, 1000.0f}) {
        // The box starts left of the line and stops with its left face at x = 280, past it.
        HangingRope s;
        const float frames = std::ceil(80.0f / speed);
        const BoxId box = s.world.createBox(BoxDef<float>{{280.0f - speed * frames, 150.0f}, {32.0f, 24.0f}}).value();
        int wrappedFrames = 0;
        for (int f = 0; f < 400 && s.world.box(box).value().lo.x < 280.0f; ++f) {
            const Vec2<float> at = s.world.box(box).value().lo;
            ASSERT_TRUE(s.world.moveBox(box, Vec2<float>{at.x + speed, at.y}));
            s.world.step();
            ASSERT_TRUE(s.world.cutRopes().empty()) << "speed " << speed << " frame " << f;
            if (checkWorld(s.world, f) > 0) ++wrappedFrames;
            if (::testing::Test::HasFailure()) return;
        }
        // Once the box has passed the hook's x, the line is caught on its leading corners.
        EXPECT_GT(wrappedFrames, 0) << "speed " << speed;
        const Rope& r = s.world.rope(s.rope);
        const Box<float> b = s.world.box(box).value();
        ASSERT_GE(r.bends().size(), 1u) << "speed " << speed;
        EXPECT_EQ(r.bends()[0].point, (Vec2<float>{b.hi.x, b.lo.y})) << "speed " << speed;
    }
}

// World::stepBoxes is step()'s box phase alone (the fair stress splits a box's move with it): the
// box goes, the line wraps on it, the ropes do not step and no frame is counted; step() after it
// is the rest of the one step() it splits.
TEST(MovingBox, StepBoxesMovesTheBoxesAndLeavesTheRopesUnstepped) {
    HangingRope split, whole;
    std::vector<BoxId> boxes;
    for (HangingRope* s : {&split, &whole}) {
        ASSERT_TRUE(s->world.setVelocity(s->rope, RopeEnd::B, Vec2<float>{3.0f, 0.0f}));
        boxes.push_back(s->world.createBox(BoxDef<float>{{200.0f, 150.0f}, {32.0f, 24.0f}}).value());
        ASSERT_TRUE(s->world.moveBox(boxes.back(), Vec2<float>{280.0f, 150.0f})); // through the line
    }
    const Vec2<float> endB = split.world.rope(split.rope).endB().position;
    split.world.stepBoxes();
    EXPECT_EQ(split.world.box(boxes[0]).value().lo, (Vec2<float>{280.0f, 150.0f}));
    EXPECT_EQ(split.world.frame(), 0u);
    EXPECT_TRUE(split.world.cutRopes().empty());
    const Rope& r = split.world.rope(split.rope);
    EXPECT_EQ(r.endB().position, endB); // not stepped: its velocity is not applied yet
    ASSERT_EQ(r.bends().size(), 2u);    // but wrapped on the box's leading corners
    EXPECT_EQ(r.bends()[0].point, (Vec2<float>{312.0f, 150.0f}));
    EXPECT_EQ(r.bends()[1].point, (Vec2<float>{312.0f, 174.0f}));
    checkWorld(split.world, 0);
    split.world.step();
    whole.world.step();
    EXPECT_EQ(split.world.frame(), 1u);
    std::vector<Vec2<float>> a, b;
    split.world.rope(split.rope).points(a);
    whole.world.rope(whole.rope).points(b);
    EXPECT_EQ(a, b);
    EXPECT_NE(a.back(), endB);
}

TEST(MovingBox, ABendOnACornerMovesWithTheBox) {
    HangingRope s;
    const BoxId box = s.world.createBox(BoxDef<float>{{200.0f, 150.0f}, {32.0f, 24.0f}}).value();
    ASSERT_TRUE(s.world.moveBox(box, Vec2<float>{280.0f, 150.0f})); // through the line in one frame
    s.world.step();
    checkWorld(s.world, 0);
    ASSERT_GE(s.world.rope(s.rope).bends().size(), 1u);
    for (int f = 1; f <= 20; ++f) {
        const Vec2<float> at = s.world.box(box).value().lo;
        ASSERT_TRUE(s.world.moveBox(box, Vec2<float>{at.x + 1.0f, at.y - 2.0f}));
        s.world.step();
        checkWorld(s.world, f);
        const Box<float> b = s.world.box(box).value();
        ASSERT_GE(s.world.rope(s.rope).bends().size(), 1u) << "frame " << f;
        EXPECT_EQ(s.world.rope(s.rope).bends()[0].point, (Vec2<float>{b.hi.x, b.lo.y})) << "frame " << f;
    }
}

TEST(MovingBox, TheLineUnwrapsOffACornerThatMovesBack) {
    for (const float speed : {1.0f, 6.0f, 90.0f, 1000.0f}) {
        HangingRope s(true);
        const BoxId box = s.world.createBox(BoxDef<float>{{200.0f, 150.0f}, {32.0f, 24.0f}}).value();
        ASSERT_TRUE(s.world.moveBox(box, Vec2<float>{300.0f, 150.0f}));
        s.world.step();
        ASSERT_GE(s.world.rope(s.rope).bends().size(), 1u);
        for (int f = 0; f < 300 && s.world.box(box).value().lo.x > 100.0f; ++f) {
            // While the box's right face is past the line, the line is held on its corners.
            if (s.world.box(box).value().hi.x > 256.0f) {
                EXPECT_EQ(s.world.rope(s.rope).bends().size(), 2u) << f;
            }
            const Vec2<float> at = s.world.box(box).value().lo;
            ASSERT_TRUE(s.world.moveBox(box, Vec2<float>{at.x - speed, at.y}));
            s.world.step();
            ASSERT_TRUE(s.world.cutRopes().empty()) << "speed " << speed << " frame " << f;
            checkWorld(s.world, f);
            if (::testing::Test::HasFailure()) return;
        }
        EXPECT_EQ(s.world.rope(s.rope).bends().size(), 0u) << "speed " << speed;
        EXPECT_EQ(s.world.rope(s.rope).trueLength(), 200.0f) << "speed " << speed; // straight again
    }
}

TEST(MovingBox, ABoxCarryingTheLineIntoAWallCutsIt) {
    TileMap m = TileMap::create(64, 64).value();
    for (int cy = 0; cy < 64; ++cy) m.setSolid(40, cy, true); // a wall from x = 320 px
    World w = World::create(WorldDef<float>{}, m).value();
    RopeDef<float> def;
    def.endA = {300.0f, 40.0f};
    def.endB = {300.0f, 240.0f};
    def.length = 200.0f;
    def.kindA = EndKind::Hooked;
    const RopeId id = w.createRope(def).value();
    const BoxId box = w.createBox(BoxDef<float>{{250.0f, 120.0f}, {40.0f, 16.0f}}).value();
    bool cut = false;
    for (int f = 0; f < 40 && !cut; ++f) {
        const Vec2<float> at = w.box(box).value().lo;
        ASSERT_TRUE(w.moveBox(box, Vec2<float>{at.x + 4.0f, at.y}));
        w.step();
        cut = !w.cutRopes().empty();
        if (!cut) checkWorld(w, f);
    }
    ASSERT_TRUE(cut);
    EXPECT_EQ(w.cutRopes().front(), id);
    EXPECT_FALSE(w.contains(id));
    EXPECT_FALSE(w.setLength(id, 10.0f)); // the id is refused like a destroyed rope's
}

TEST(MovingBox, AFreeEndOnTopRidesAndAnEndInTheWayIsPushed) {
    World w = World::create(WorldDef<float>{}, TileMap::create(64, 64).value()).value();
    const BoxId box = w.createBox(BoxDef<float>{{100.0f, 200.0f}, {64.0f, 16.0f}}).value();
    RopeDef<float> def;
    def.endA = {120.0f, 40.0f};
    def.endB = {120.0f, 199.0f};
    def.length = 400.0f; // slack: the rope pulls on nothing
    def.mode = RopeMode::Rope;
    def.kindA = EndKind::Hooked;
    const RopeId id = w.createRope(def).value();
    for (int f = 0; f < 30; ++f) w.step(); // falls onto the box's top and rests
    ASSERT_EQ(w.rope(id).endB().position.y, 200.0f);
    for (int f = 0; f < 20; ++f) {
        const Vec2<float> before = w.rope(id).endB().position;
        const Vec2<float> at = w.box(box).value().lo;
        ASSERT_TRUE(w.moveBox(box, Vec2<float>{at.x + 1.5f, at.y - 1.0f}));
        w.step();
        checkWorld(w, f);
        EXPECT_EQ(w.rope(id).endB().position.x, before.x + 1.5f) << "frame " << f;
        EXPECT_EQ(w.rope(id).endB().position.y, w.box(box).value().lo.y) << "frame " << f;
    }
    // A locked end standing in the box's way is pushed out through its leading face.
    RopeDef<float> in;
    in.endA = {400.0f, 40.0f};
    in.endB = {400.0f, 150.0f};
    in.length = 110.0f;
    in.kindA = in.kindB = EndKind::Hooked;
    const RopeId pushed = w.createRope(in).value();
    const BoxId pusher = w.createBox(BoxDef<float>{{300.0f, 140.0f}, {20.0f, 20.0f}}).value();
    ASSERT_TRUE(w.moveBox(pusher, Vec2<float>{390.0f, 140.0f}));
    w.step();
    checkWorld(w, 99);
    EXPECT_EQ(w.rope(pushed).endB().position, (Vec2<float>{410.0f, 150.0f}));
}

// A box rising under a hook on its top pushes the free end hanging straight above onto the hook's
// very point: the line shrinks to a point, which is no trap (it was cut as crushed). The end then
// flies on at the box's speed, the line no longer than its length.
TEST(MovingBox, ALiftPushingTheFreeEndOntoTheHookKeepsTheLine) {
    for (const float rise : {0.5f, 3.0f, 40.0f, 76.0f, 1000.0f}) {
        World w = World::create(WorldDef<float>{}, TileMap::create(64, 256).value()).value();
        const float top = 1500.0f, gap = 30.0f;
        const BoxId lift = w.createBox(BoxDef<float>{{100.0f, top}, {17.0f, 27.0f}}).value();
        RopeDef<float> def;
        def.endA = {110.3125f, top};
        def.endB = {110.3125f, top - gap};
        def.length = 52.5f;
        def.kindA = EndKind::Hooked;
        const RopeId id = w.createRope(def).value();
        // The lift rises by `rise` a frame until it has passed where B started.
        for (int f = 0; f < 400 && w.box(lift).value().lo.y > top - gap - rise; ++f) {
            const Vec2<float> at = w.box(lift).value().lo;
            ASSERT_TRUE(w.moveBox(lift, Vec2<float>{at.x, at.y - rise}));
            w.step();
            ASSERT_TRUE(w.cutRopes().empty()) << "rise " << rise << " frame " << f;
            checkWorld(w, f);
            if (::testing::Test::HasFailure()) return;
        }
        const Rope& r = w.rope(id);
        EXPECT_EQ(r.endA().position.y, w.box(lift).value().lo.y) << "rise " << rise;
        EXPECT_LE(r.endB().position.y, r.endA().position.y) << "rise " << rise;
    }
}

TEST(MovingBox, BadBoxesAreRefusedWithAReason) {
    HangingRope s;
    const float nan = std::nanf("");
    EXPECT_FALSE(s.world.createBox(BoxDef<float>{{nan, 0.0f}, {8.0f, 8.0f}}));
    EXPECT_FALSE(s.world.createBox(BoxDef<float>{{0.0f, 0.0f}, {0.0f, 8.0f}}));
    EXPECT_FALSE(s.world.createBox(BoxDef<float>{{0.0f, 0.0f}, {1.0e30f, 8.0f}}));
    const auto over = s.world.createBox(BoxDef<float>{{240.0f, 100.0f}, {32.0f, 8.0f}});
    ASSERT_FALSE(over);
    EXPECT_NE(over.error().message.find("over a rope"), std::string::npos);
    const BoxId b = s.world.createBox(BoxDef<float>{{0.0f, 0.0f}, {8.0f, 8.0f}}).value();
    EXPECT_FALSE(s.world.moveBox(b, Vec2<float>{std::numeric_limits<float>::infinity(), 0.0f}));
    ASSERT_TRUE(s.world.destroyBox(b));
    EXPECT_FALSE(s.world.moveBox(b, Vec2<float>{1.0f, 1.0f}));
    EXPECT_FALSE(s.world.box(b));
    // Snapshots hold boxes (version 3): the box comes back, under the same id.
    const BoxId kept = s.world.createBox(BoxDef<float>{{0.0f, 0.0f}, {8.0f, 8.0f}}).value();
    const World back = loadSnapshot<float>(saveSnapshot(s.world).value()).value();
    EXPECT_EQ(back.box(kept).value(), s.world.box(kept).value());
    const Status saved = saveSnapshotFile(s.world, "/nonexistent-dir/x.snap");
    ASSERT_FALSE(saved);
    EXPECT_NE(saved.error().message.find("/nonexistent-dir/x.snap"), std::string::npos);
    ASSERT_TRUE(s.world.destroyBox(kept));
    World noMap = World::create(WorldDef<float>{}).value();
    EXPECT_FALSE(noMap.createBox(BoxDef<float>{{0.0f, 0.0f}, {8.0f, 8.0f}}));
}

// Random caves (slopes too), ropes hanging and swinging in them, and boxes flying along random
// waypoints at up to 100 px/frame, through the tiles as well: every frame, no segment enters a
// box or a tile. A rope a box traps is cut (counted, not a failure); most ropes are not.
TEST(MovingBox, RandomBoxesThroughRandomCavesNeverLetTheLineThrough) {
    int cut = 0, ropes = 0, bentOnBoxes = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        World w = umirope::testing::caveWorld(seed, 40, 30, 0.30, 0.3);
        Random rng(seed * 7919);
        auto point = [&] { return Vec2<float>{float(rng.uniform(8, 312)), float(rng.uniform(8, 232))}; };
        umirope::testing::hangingRopes(w, rng, {});
        std::vector<BoxId> boxes;
        std::vector<Vec2<float>> goals;
        std::vector<float> speeds;
        for (int tries = 0; tries < 200 && boxes.size() < 3; ++tries) {
            const auto b = w.createBox(BoxDef<float>{point(), {float(8 + rng.below(33)), float(8 + rng.below(33))}});
            if (!b) continue;
            boxes.push_back(b.value());
            goals.push_back(point());
            speeds.push_back(float(rng.uniform(0.5, 100.0)));
        }
        ropes += static_cast<int>(w.ropeCount());
        for (int f = 0; f < 300; ++f) {
            for (std::size_t i = 0; i < boxes.size(); ++i) {
                const Vec2<float> at = w.box(boxes[i]).value().lo, to = goals[i] - at;
                const float d = length(to, Metric::Magnitude);
                if (d <= speeds[i]) {
                    ASSERT_TRUE(w.moveBox(boxes[i], goals[i]));
                    goals[i] = point();
                    speeds[i] = float(rng.uniform(0.5, 100.0));
                } else {
                    ASSERT_TRUE(w.moveBox(boxes[i], at + to * (speeds[i] / d)));
                }
            }
            w.step();
            cut += static_cast<int>(w.cutRopes().size());
            bentOnBoxes += checkWorld(w, f);
            ASSERT_FALSE(::testing::Test::HasFailure()) << "seed " << seed << " frame " << f;
        }
    }
    // The sweep did what it is for: lines caught on boxes. (Most ropes end cut: boxes this fast
    // through a cave carry nearly every line they catch into a wall.)
    EXPECT_GT(bentOnBoxes, 100);
    std::printf("random boxes: %d ropes, %d cut, %d bend-frames on boxes\n", ropes, cut, bentOnBoxes);
}
