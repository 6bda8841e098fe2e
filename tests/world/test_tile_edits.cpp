// World::setTile: a breakable block, a door, a switch. The line follows a tile that goes (its
// bend lets go and it tightens onto what is behind) and is cut by a tile placed across it, with
// the reason; the GMP checker judges every rope after every edit.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "checkers/exact_check.hpp"
#include "support/scenes.hpp"
#include "umirope/umirope.hpp"
#include "umirope_tools/cave.hpp"

namespace {

using namespace umirope;
using umirope::testing::eventsOfKind;

std::string violations(const World& w) {
    std::string out;
    for (const Rope& r : w.ropes())
        for (const auto& v : exact::checkRope(*w.map(), w.boxes(), r)) out += v.what + "\n";
    return out;
}

// A 12 x 12 room of 8 px tiles with one tile T at cell (4, 4), x and y 32..40 px. The line runs
// from A (20, 20), hooked, to B, driven from (60, 20) down to (48, 60): it wraps T's top-right
// corner (40, 32) on the way.
struct Block {
    World w = World::create(WorldDef<float>{}, TileMap::create(12, 12).value()).value();
    RopeId id{};
    explicit Block(bool lower = false) {
        EXPECT_TRUE(w.setTile(4, 4, TileShape::Full).ok());
        if (lower) {
            EXPECT_TRUE(w.setTile(4, 6, TileShape::Full).ok()); // T2, x 32..40, y 48..56
        }
        RopeDef<float> d{.endA = {20.0f, 20.0f}, .endB = {60.0f, 20.0f}, .length = 200.0f, .mode = RopeMode::Rope};
        d.kindA = EndKind::Hooked;
        d.kindB = EndKind::Driven;
        id = w.createRope(d).value();
        EXPECT_TRUE(w.driveEnd(id, RopeEnd::B, {48.0f, 60.0f}).ok());
        w.step(); // the drive's events go with this step's; the next edit's stand alone
        w.step();
    }
    const Rope& rope() const { return w.rope(id); }
};

TEST(TileEdit, ABendWhoseTileIsRemovedLetsGoAndTheLineRunsStraight) {
    Block s;
    ASSERT_EQ(s.rope().bends().size(), 1u);
    ASSERT_EQ(s.rope().bends()[0].point, (Vec2<float>{40.0f, 32.0f}));
    ASSERT_TRUE(s.w.setTile(4, 4, TileShape::Empty).ok());
    EXPECT_TRUE(s.rope().bends().empty());
    const auto unwraps = eventsOfKind(s.w, EventKind::Unwrapped);
    ASSERT_EQ(unwraps.size(), 1u);
    EXPECT_EQ(unwraps[0].point, (Vec2<float>{40.0f, 32.0f}));
    EXPECT_EQ(unwraps[0].cause, EventCause::TileEdit);
    EXPECT_EQ(s.rope().stats().unwraps, 1u);
    EXPECT_EQ(violations(s.w), "");
}

TEST(TileEdit, TheLineTightensOntoTheTileBehindTheOneRemoved) {
    // T2 lies across the straight line A-B, in the shadow of the bend on T: once T goes, the
    // line swings onto T2's top-right corner (40, 48).
    Block s(true);
    ASSERT_EQ(s.rope().bends().size(), 1u);
    ASSERT_TRUE(s.w.setTile(4, 4, TileShape::Empty).ok());
    ASSERT_EQ(s.rope().bends().size(), 1u);
    EXPECT_EQ(s.rope().bends()[0].point, (Vec2<float>{40.0f, 48.0f}));
    const auto wraps = eventsOfKind(s.w, EventKind::Wrapped);
    ASSERT_EQ(wraps.size(), 1u);
    EXPECT_EQ(wraps[0].point, (Vec2<float>{40.0f, 48.0f}));
    EXPECT_EQ(wraps[0].cause, EventCause::TileEdit);
    EXPECT_EQ(eventsOfKind(s.w, EventKind::Unwrapped).size(), 1u);
    EXPECT_TRUE(s.w.cutRopes().empty());
    EXPECT_EQ(violations(s.w), "");
}

TEST(TileEdit, ATilePlacedAcrossTheLineOrOnAnEndCutsItWithThatReason) {
    for (const auto& [cx, cy] : {std::pair{5, 6}, std::pair{2, 2}}) { // on segment T-B; on A (20, 20)
        Block s;
        ASSERT_TRUE(s.w.setTile(cx, cy, TileShape::Full).ok());
        EXPECT_FALSE(s.w.contains(s.id)) << cx << ", " << cy;
        ASSERT_EQ(s.w.cuts().size(), 1u);
        EXPECT_EQ(s.w.cuts()[0].reason, CutReason::TilePlaced);
        EXPECT_EQ(s.w.cuts()[0].box, BoxId{});
        const auto cuts = eventsOfKind(s.w, EventKind::Cut);
        ASSERT_EQ(cuts.size(), 1u);
        EXPECT_EQ(cuts[0].cause, EventCause::TileEdit);
        EXPECT_EQ(cuts[0].reason, CutReason::TilePlaced);
        EXPECT_STREQ(describe(cuts[0].reason), "tile placed");
        // The cut is listed until the next step, like a box's.
        s.w.step();
        EXPECT_TRUE(s.w.cuts().empty());
    }
}

TEST(TileEdit, ATilePlacedFlushAgainstTheLineLeavesItButOneClosingTheSeamCutsIt) {
    World w = World::create(WorldDef<float>{}, TileMap::create(12, 12).value()).value();
    RopeDef<float> d{.endA = {20.0f, 24.0f}, .endB = {60.0f, 24.0f}, .length = 40.0f};
    d.kindA = d.kindB = EndKind::Hooked;
    const RopeId id = w.createRope(d).value();
    ASSERT_TRUE(w.setTile(4, 3, TileShape::Full).ok()); // its top face is the line: y = 24
    EXPECT_TRUE(w.contains(id)) << (w.cuts().empty() ? "" : describe(w.cuts()[0].reason));
    ASSERT_TRUE(w.setTile(5, 3, TileShape::SlopeTL).ok()); // ◤ below, its tip away from the line
    EXPECT_TRUE(w.contains(id)) << (w.cuts().empty() ? "" : describe(w.cuts()[0].reason));
    // A ◢ above the full tile: its bottom face and the tile's top close on the line, a crack
    // inside the solid.
    ASSERT_TRUE(w.setTile(4, 2, TileShape::SlopeBR).ok());
    EXPECT_FALSE(w.contains(id));
    ASSERT_EQ(w.cuts().size(), 1u);
    EXPECT_EQ(w.cuts()[0].reason, CutReason::TilePlaced);
}

TEST(TileEdit, BadEditsAreRefusedWithAReason) {
    World noMap;
    EXPECT_NE(noMap.setTile(0, 0, TileShape::Full).error().message.find("no map"), std::string::npos);
    World w = World::create(WorldDef<float>{}, TileMap::create(12, 10).value()).value();
    const Status out = w.setTile(12, 3, TileShape::Full);
    ASSERT_FALSE(out.ok());
    EXPECT_NE(out.error().message.find("(12, 3) is outside the 12 x 10 map"), std::string::npos) << out.error().message;
    EXPECT_FALSE(w.setTile(-1, 0, TileShape::Full).ok());
    EXPECT_FALSE(w.setTile(0, 0, static_cast<TileShape>(6)).ok());
    EXPECT_FALSE(w.setBelt(0, 0, std::numeric_limits<float>::quiet_NaN()).ok());
    EXPECT_FALSE(w.setBelt(0, 20, 1.0f).ok());
    EXPECT_EQ(w.map()->solidCount(), 0);
    ASSERT_TRUE(w.setBelt(3, 3, -1.5f).ok());
    EXPECT_EQ(w.map()->shape(3, 3), TileShape::Full);
    EXPECT_EQ(w.map()->beltSpeed(3, 3), -1.5f);
}

// Cells toggled next to every rope, frame after frame, in random caves with slopes and moving
// boxes: every rope left standing holds every invariant, exactly; the ones cut are cut for a
// tile placed on them (or a box's trap).
TEST(TileEdit, CellsToggledBesideTheRopesKeepEveryInvariant) {
    int edits = 0, released = 0, cut = 0, checked = 0;
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        World w = umirope::testing::caveWorld(seed, 32, 24, 0.3, 0.3);
        Random rng(seed * 7717);
        auto point = [&] { return Vec2<float>{float(rng.uniform(8, 248)), float(rng.uniform(8, 184))}; };
        umirope::testing::hangingRopes(w, rng, {.tries = 300, .spread = 50.0f, .drop = 60.0f, .throwSpeed = 5.0f});
        for (int tries = 0; tries < 50 && w.boxes().size() < 2; ++tries)
            (void)w.createBox(BoxDef<float>{point(), {16.0f, 8.0f}});
        const std::vector<BoxId> boxes = w.boxIds();
        for (int f = 0; f < 150 && w.ropeCount() > 0; ++f) {
            for (const BoxId b : boxes)
                ASSERT_TRUE(w.moveBox(b, w.box(b).value().lo + Vec2<float>{float(rng.uniform(-3, 3)), 0.0f}));
            w.step();
            // A cell next to a rope's point: a bend's own tile, an end's, or one beside them.
            const std::vector<RopeId> ids = w.ropeIds();
            const Rope& r = w.rope(ids[rng.below(ids.size())]);
            std::vector<Vec2<float>> pts;
            r.points(pts);
            const Vec2<float> at = pts[rng.below(pts.size())];
            const int cx = int(at.x / 8.0f) + int(rng.below(3)) - 1, cy = int(at.y / 8.0f) + int(rng.below(3)) - 1;
            if (cx < 0 || cy < 0 || cx >= 32 || cy >= 24) continue;
            const TileShape now = w.map()->shape(cx, cy);
            const TileShape next =
                now != TileShape::Empty ? TileShape::Empty : static_cast<TileShape>(1 + rng.below(5));
            ASSERT_TRUE(w.setTile(cx, cy, next).ok());
            ++edits;
            released += static_cast<int>(eventsOfKind(w, EventKind::Unwrapped).size());
            for (const RopeCut<float>& c : w.cuts()) EXPECT_EQ(c.reason, CutReason::TilePlaced) << "seed " << seed;
            cut += static_cast<int>(w.cuts().size());
            ASSERT_EQ(violations(w), "") << "seed " << seed << " frame " << f << " cell " << cx << ", " << cy;
            checked += static_cast<int>(w.ropeCount());
        }
    }
    EXPECT_GT(released, 20);
    EXPECT_GT(cut, 20);
    std::printf("tile edits: %d edits, %d unwraps, %d cut, %d ropes checked after them\n", edits, released, cut,
                checked);
}

} // namespace
