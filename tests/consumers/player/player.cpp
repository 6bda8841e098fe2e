// A player on a rope, as a game builds it from the installed package: the player's own physics
// moves end B (driven), the lure hangs on end A (hooked), the line's pull goes into the player's
// velocity, platforms carry the hook and push the player's end, tiles break and are placed, the
// game reads what happened from the events, and a debug drawer of its own counts what it is
// handed. Every check is asserted: the program exits 1 if the library changes underneath it.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <umirope/debug_draw.hpp>
#include <umirope/umirope.hpp>
using namespace umirope;

namespace {

int checks = 0, failures = 0;
void check(bool ok, const std::string& what) {
    ++checks;
    if (ok) return;
    ++failures;
    std::printf("FAILED: %s\n", what.c_str());
}

// The events of one kind since the last step (World::events()).
std::vector<RopeEvent<float>> eventsOf(const World& world, EventKind kind) {
    std::vector<RopeEvent<float>> out;
    for (const RopeEvent<float>& e : world.events())
        if (e.kind == kind) out.push_back(e);
    return out;
}

// A 40 x 25 room of 8 px tiles, empty: the game adds what each part needs.
World room() { return World::create(WorldDef<float>{{0.0f, 0.0f}}, TileMap::create(40, 25).value()).value(); }

RopeDef<float> line(Vec2<float> hook, Vec2<float> hand) {
    RopeDef<float> def;
    def.endA = hook;
    def.endB = hand;
    def.length = length(hand - hook, Metric::Magnitude);
    def.kindA = EndKind::Hooked; // the lure, stuck in the scenery
    def.kindB = EndKind::Driven; // the player's hand: the game moves it
    def.mode = RopeMode::Rope;   // pulls, never pushes
    return def;
}

// The player swings under a hook: gravity and the line's pull go into its velocity, and
// driveEnd moves the hand there (the world's gravity is 0: the game owns the player's physics).
void swing() {
    World world = room();
    check(world.setTile(10, 2, TileShape::Full).ok(), "a ceiling tile for the hook");
    const RopeId rope = world.createRope(line({84, 24}, {144, 24})).value();
    Vec2<float> player{144, 24}, velocity{0, 0};
    float leftmost = player.x, worstStretch = 0;
    int crossings = 0;
    for (int frame = 0; frame < 240; ++frame) {
        const RopePull<float> pull = world.pull(rope, RopeEnd::B, 0.5f).value();
        velocity = velocity + Vec2<float>{0, 0.25f} + pull.pull;
        const DriveReport<float> moved = world.driveEnd(rope, RopeEnd::B, player + velocity).value();
        if ((player.x - 84) * (moved.stopped.x - 84) < 0) ++crossings;
        player = moved.stopped;
        world.step();
        leftmost = std::fmin(leftmost, player.x);
        worstStretch = std::fmax(worstStretch, pull.stretch);
    }
    std::printf("swing: reached x = %.1f px (hook at 84), crossed under the hook %d times, stretch at most %.2f px\n",
                leftmost, crossings, worstStretch);
    check(leftmost < 84 - 30, "the swing carries the player past the hook to the other side");
    check(crossings >= 2, "the player swings back and forth under the hook");
    check(worstStretch < 12, "the pull keeps the player on the line (stretch " + std::to_string(worstStretch) + ")");
}

// A platform carries the lure hooked under it; another runs into the player's hand and pushes it.
void platforms() {
    World world = room();
    const BoxId lift = world.createBox(BoxDef<float>{{160, 80}, {32, 8}}).value();
    const RopeId hooked = world.createRope(line({176, 88}, {176, 140})).value();
    bool carriedEveryFrame = true;
    for (int frame = 1; frame <= 20; ++frame) {
        check(world.moveBox(lift, {160.0f + 2.0f * frame, 80}).ok(), "moveBox");
        world.step();
        const auto carried = eventsOf(world, EventKind::EndCarried);
        carriedEveryFrame = carriedEveryFrame && carried.size() == 1 && carried[0].box == lift &&
                            carried[0].rope == hooked && carried[0].end == RopeEnd::A;
    }
    check(carriedEveryFrame, "the lift carries the hooked end, one event a frame naming it");
    check(world.rope(hooked).endA().position == Vec2<float>{216, 88}, "the lure rode 40 px with the lift");
    check(world.rope(hooked).endB().position == Vec2<float>{176, 140},
          "the player's hand stayed where the game put it");

    const BoxId door = world.createBox(BoxDef<float>{{150, 136}, {16, 16}}).value();
    check(world.moveBox(door, {162, 136}).ok(), "moveBox");
    world.step();
    const auto pushed = eventsOf(world, EventKind::EndPushed);
    check(pushed.size() == 1 && pushed[0].box == door && pushed[0].end == RopeEnd::B,
          "the sliding door pushes the player's hand, and says so");
    check(world.rope(hooked).endB().position == Vec2<float>{178, 140}, "the hand is on the door's leading face");
}

// The hand walks past a block: the line wraps its corner and unwraps off it (the hand's move is
// the cause); the block breaks under a bend; a block placed across the line cuts it.
void wrapsTilesAndCuts() {
    World world = room();
    check(world.setTile(4, 4, TileShape::Full).ok(), "a block at x, y 32..40 px");
    const RopeId rope = world.createRope(line({20, 20}, {60, 20})).value();
    check(world.driveEnd(rope, RopeEnd::B, {60, 60}).ok(), "driveEnd");
    const auto wraps = eventsOf(world, EventKind::Wrapped);
    check(wraps.size() == 1 && wraps[0].point == Vec2<float>{40, 32} && wraps[0].cause == EventCause::EndMove,
          "walking down past the block wraps its top-right corner");
    world.step();
    check(world.driveEnd(rope, RopeEnd::B, {60, 20}).ok(), "driveEnd");
    const auto unwraps = eventsOf(world, EventKind::Unwrapped);
    check(unwraps.size() == 1 && unwraps[0].cause == EventCause::EndMove, "walking back unwraps it");
    world.step();

    check(world.driveEnd(rope, RopeEnd::B, {60, 60}).ok(), "driveEnd");
    world.step();
    world.step(); // the walk's events are gone: what follows is the tile's
    check(world.setTile(4, 4, TileShape::Empty).ok(), "the block breaks");
    const auto released = eventsOf(world, EventKind::Unwrapped);
    check(released.size() == 1 && released[0].cause == EventCause::TileEdit && world.rope(rope).bends().empty(),
          "the line lets go of the broken block's corner and runs straight");

    check(world.setTile(5, 5, TileShape::Full).ok(), "a block falls across the line");
    const auto cuts = eventsOf(world, EventKind::Cut);
    check(cuts.size() == 1 && cuts[0].rope == rope && cuts[0].reason == CutReason::TilePlaced &&
              cuts[0].cause == EventCause::TileEdit,
          "the line is cut, and the event says a tile was placed on it");
    check(!world.contains(rope), "the cut rope's id is refused from now on");
}

// The game's own debug drawer, counting what drawWorld hands it.
class Counter : public DebugDraw {
public:
    int segments[8] = {}, points[8] = {};
    void segment(Vec2<float>, Vec2<float>, DebugKind kind) override { ++segments[static_cast<int>(kind)]; }
    void point(Vec2<float>, DebugKind kind) override { ++points[static_cast<int>(kind)]; }
};

void debugDraw() {
    World world = room();
    check(world.setTile(4, 4, TileShape::Full).ok(), "a block");
    (void)world.createBox(BoxDef<float>{{160, 80}, {32, 8}}).value();
    const RopeId rope = world.createRope(line({20, 20}, {60, 20})).value();
    check(world.driveEnd(rope, RopeEnd::B, {60, 60}).ok(), "driveEnd");
    Counter count;
    drawWorld(world, count);
    check(count.segments[static_cast<int>(DebugKind::Face)] == 4, "the block's four faces");
    check(count.segments[static_cast<int>(DebugKind::BoxFace)] == 4, "the platform's four sides");
    check(count.segments[static_cast<int>(DebugKind::Segment)] == 2, "the line's two segments");
    check(count.points[static_cast<int>(DebugKind::Bend)] == 1, "its bend");
    check(count.points[static_cast<int>(DebugKind::HeldEnd)] == 2, "its hooked and driven ends");
}

} // namespace

int main() {
    swing();
    platforms();
    wrapsTilesAndCuts();
    debugDraw();
    if (failures > 0) {
        std::printf("player: %d of %d checks failed\n", failures, checks);
        return 1;
    }
    std::printf("player: all %d checks passed\n", checks);
    return 0;
}
