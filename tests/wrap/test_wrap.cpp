// Wrapping and unwrapping around tile corners: the cases where simple code fails.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "support/scenes.hpp"
#include "support/wrap_harness.hpp"
#include "umirope/rope.hpp"
#include "umirope_tools/check.hpp"

using namespace umirope;
using namespace umirope::testing;

namespace {

Rope kinematicRope(const TileMap& map, Vec2<float> a, Vec2<float> b) {
    RopeDef<float> def;
    def.endA = a;
    def.endB = b;
    def.kindA = def.kindB = EndKind::Hooked;
    def.length = 1000.0f;
    auto r = Rope::create(def, &map);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return std::move(r).value();
}

// Drives end B through the given points in small steps, checking the invariants every step.
void driveChecked(Rope& rope, const TileMap& map, std::initializer_list<Vec2<float>> points, float step = 1.0f) {
    for (Vec2<float> target : points) {
        for (int guard = 0; guard < 100000; ++guard) {
            const Vec2<float> b = rope.endB().position;
            const Vec2<float> d = target - b;
            const float len = length(d, Metric::Magnitude);
            const Vec2<float> next = len <= step ? target : b + d * (step / len);
            ASSERT_TRUE(rope.driveEnd(RopeEnd::B, next, &map).ok());
            ASSERT_EQ(violations(map, rope), "") << "driving to (" << target.x << ", " << target.y << ")";
            if (next == target) break;
        }
    }
}

// One 2x2 block of tiles at tiles (4..5, 4..5): corners at 32 and 48 px.
const char* kBlock = "..........\n"
                     "..........\n"
                     "..........\n"
                     "..........\n"
                     "....##....\n"
                     "....##....\n"
                     "..........\n"
                     "..........\n"
                     "..........\n"
                     "..........\n";

} // namespace

TEST(Wrap, SwingPastACornerBendsThereAndStraightensBack) {
    const TileMap map = mapOf(kBlock);
    // A above-left of the block, B to its left: swing B under the block.
    Rope rope = kinematicRope(map, {20, 20}, {20, 60});
    driveChecked(rope, map, {{40, 60}, {60, 60}});
    ASSERT_EQ(rope.bends().size(), 1u);
    EXPECT_EQ(rope.bends()[0].point, (Vec2<float>{32, 48})); // the block's bottom-left corner
    // Solid inside the turn: walking A -> bend -> B turns toward the block.
    driveChecked(rope, map, {{40, 60}, {20, 60}});
    EXPECT_TRUE(rope.bends().empty());
    EXPECT_EQ(rope.stats().wraps, 1u);
    EXPECT_EQ(rope.stats().unwraps, 1u);
}

TEST(Wrap, RopeLyingAlongATileEdgeBendsOnlyAtTheFarCorner) {
    const TileMap map = mapOf(kBlock);
    // The rope lies exactly along the block's top edge (y = 32) and past both its corners.
    Rope rope = kinematicRope(map, {16, 32}, {64, 32});
    EXPECT_TRUE(rope.bends().empty());
    // B drops: the rope is caught by the top-right corner; the top-left corner is only touched.
    driveChecked(rope, map, {{64, 56}});
    ASSERT_EQ(rope.bends().size(), 1u) << "a straight rope along an edge needs no bend at its near corner";
    EXPECT_EQ(rope.bends()[0].point, (Vec2<float>{48, 32}));
    // Along the edge and back up: straight again.
    driveChecked(rope, map, {{64, 32}});
    EXPECT_TRUE(rope.bends().empty());
    // Lifting B above the edge never bends the rope (the block is below).
    driveChecked(rope, map, {{64, 8}, {64, 32}});
    EXPECT_TRUE(rope.bends().empty());
}

TEST(Wrap, CollinearStaircaseCornersKeepTheFarthestOnly) {
    // A staircase whose step corners (24,16), (32,24), (40,32) lie on one line, y = x − 8.
    const TileMap map = mapOf("........\n"
                              "........\n"
                              "..#.....\n"
                              "..##....\n"
                              "..###...\n"
                              "........\n"
                              "........\n"
                              "........\n");
    // The rope lies along that line, touching every step's outer corner.
    Rope rope = kinematicRope(map, {12, 4}, {52, 44});
    EXPECT_TRUE(rope.bends().empty());
    ASSERT_EQ(violations(map, rope), "");
    // B swings down into the steps: the farthest corner of the line takes the rope, then the
    // lowest step's bottom corner; the nearer collinear corners are only touched.
    driveChecked(rope, map, {{30, 60}});
    ASSERT_EQ(rope.bends().size(), 2u);
    EXPECT_EQ(rope.bends()[0].point, (Vec2<float>{40, 32}));
    EXPECT_EQ(rope.bends()[1].point, (Vec2<float>{40, 40}));
    driveChecked(rope, map, {{52, 44}});
    EXPECT_TRUE(rope.bends().empty());
}

TEST(Wrap, TilesTouchingOnlyAtACornerPinchTheRope) {
    // Two tiles meeting only at (24, 24): the rope may pass through the pinch point.
    const TileMap map = mapOf("......\n"
                              "......\n"
                              "...#..\n"
                              "..#...\n"
                              "......\n"
                              "......\n");
    Rope rope = kinematicRope(map, {4, 4}, {44, 44}); // exactly through the pinch point
    EXPECT_TRUE(rope.bends().empty());
    ASSERT_EQ(violations(map, rope), "");
    // Swinging B either way is caught at the pinch vertex.
    driveChecked(rope, map, {{44, 36}});
    ASSERT_EQ(rope.bends().size(), 1u);
    EXPECT_EQ(rope.bends()[0].point, (Vec2<float>{24, 24}));
    driveChecked(rope, map, {{44, 44}});
    EXPECT_TRUE(rope.bends().empty());
    driveChecked(rope, map, {{36, 44}});
    ASSERT_EQ(rope.bends().size(), 1u);
    EXPECT_EQ(rope.bends()[0].point, (Vec2<float>{24, 24}));
    driveChecked(rope, map, {{44, 44}});
    EXPECT_TRUE(rope.bends().empty());
}

TEST(Wrap, OneFastStepCatchesSeveralCornersInOrder) {
    const TileMap map = mapOf(kBlock);
    Rope rope = kinematicRope(map, {20, 20}, {20, 60});
    // One frame: B jumps from the left of the block round its bottom to its far right top.
    ASSERT_TRUE(rope.driveEnd(RopeEnd::B, {70, 60}, &map).ok());
    ASSERT_TRUE(rope.driveEnd(RopeEnd::B, {70, 10}, &map).ok());
    ASSERT_EQ(violations(map, rope), "");
    ASSERT_EQ(rope.bends().size(), 2u);
    EXPECT_EQ(rope.bends()[0].point, (Vec2<float>{32, 48}));
    EXPECT_EQ(rope.bends()[1].point, (Vec2<float>{48, 48}));
    // 120 px back in one step unwinds both.
    ASSERT_TRUE(rope.driveEnd(RopeEnd::B, {70, 60}, &map).ok());
    ASSERT_TRUE(rope.driveEnd(RopeEnd::B, {20, 60}, &map).ok());
    EXPECT_TRUE(rope.bends().empty());
}

TEST(Wrap, EndNeverEntersASolidTileAtAnySpeed) {
    const TileMap map = mapOf(kBlock);
    for (float speed : {30.0f, 40.0f, 1000.0f, 1.0e6f}) {
        RopeDef<float> def{.endA = {4, 4},
                           .endB = {10, 40},
                           .velocityB = {speed, 0.0f},
                           .length = 500.0f,
                           .mode = RopeMode::Rope,
                           .kindA = EndKind::Hooked};
        auto made = Rope::create(def, &map);
        ASSERT_TRUE(made.ok());
        Rope rope = std::move(made).value();
        rope.step(StepContext<float>{{0.0f, 0.0f}, &map});
        // Stopped flush on the block's left face; the velocity into the wall is gone.
        EXPECT_EQ(rope.endB().position.x, 32.0f) << "speed " << speed;
        EXPECT_EQ(rope.endB().velocity().x, 0.0f) << "speed " << speed;
        EXPECT_FALSE(pointInSolid(map, toD(rope.endB().position), 0.0));
    }
}

TEST(Wrap, StoppingAtAWallKeepsTheSlidingVelocity) {
    const TileMap map = mapOf(kBlock);
    RopeDef<float> def{.endA = {4, 4},
                       .endB = {24, 30},
                       .velocityB = {20.0f, 6.0f},
                       .length = 500.0f,
                       .mode = RopeMode::Rope,
                       .kindA = EndKind::Hooked};
    Rope rope = std::move(Rope::create(def, &map)).value();
    rope.step(StepContext<float>{{0.0f, 0.0f}, &map});
    EXPECT_EQ(rope.endB().position.x, 32.0f);
    EXPECT_FLOAT_EQ(rope.endB().position.y, 36.0f); // slid the full 6 px down the face
    EXPECT_FLOAT_EQ(rope.endB().velocity().y, 6.0f);
}

TEST(Wrap, EndsDoNotSlideIntoTheCrackBetweenTwoSolidTiles) {
    // Two tiles stacked with a gap of zero: an end sliding along the lower one's top face must
    // stop at the upper one's left face, not slip between them.
    const TileMap map = mapOf("......\n"
                              "...#..\n"
                              "..##..\n"
                              "......\n");
    RopeDef<float> def{.endA = {4, 4},
                       .endB = {20, 14},
                       .velocityB = {10.0f, 6.0f},
                       .length = 500.0f,
                       .mode = RopeMode::Rope,
                       .kindA = EndKind::Hooked};
    Rope rope = std::move(Rope::create(def, &map)).value();
    rope.step(StepContext<float>{{0.0f, 0.0f}, &map});
    EXPECT_LE(rope.endB().position.x, 24.0f);
    EXPECT_EQ(violations(map, rope), "");
}

TEST(Wrap, BothEndsFreeWithNoBendsWrapFromEitherEnd) {
    const TileMap map = mapOf(kBlock);
    RopeDef<float> def{
        .endA = {20, 20}, .endB = {60, 20}, .velocityA = {0.0f, 3.0f}, .velocityB = {0.0f, 3.0f}, .length = 40.0f};
    auto made = Rope::create(def, &map);
    ASSERT_TRUE(made.ok());
    Rope rope = std::move(made).value();
    // Both ends fall past the block: the rope drapes over it, caught at both top corners.
    const StepContext<float> ctx{{0.0f, 0.25f}, &map};
    for (int f = 0; f < 120; ++f) {
        rope.step(ctx);
        ASSERT_EQ(violations(map, rope), "") << "frame " << f;
    }
    ASSERT_EQ(rope.bends().size(), 2u);
    EXPECT_EQ(rope.bends()[0].point, (Vec2<float>{32, 32}));
    EXPECT_EQ(rope.bends()[1].point, (Vec2<float>{48, 32}));
}

TEST(Wrap, InnerBendsSleepWhileTheEndsMove) {
    // A rope wound round a post: only the first and last bends ever change.
    const TileMap map = mapOf(kBlock);
    Rope rope = kinematicRope(map, {20, 20}, {20, 60});
    driveChecked(rope, map, {{60, 60}, {60, 20}, {40, 10}});
    ASSERT_EQ(rope.bends().size(), 3u);
    const float inner = rope.innerLength();
    EXPECT_FLOAT_EQ(inner, 32.0f); // (32,48)->(48,48)->(48,32)
    driveChecked(rope, map, {{44, 4}, {36, 12}});
    EXPECT_EQ(rope.innerLength(), inner);
}

TEST(Wrap, TracedRoundTripsEndStraightAndRetraceTheirBends) {
    struct Case {
        const char* name;
        const char* anchor;
        const char* speed;
    };
    for (const Case c : {Case{"box_loop", "4,4", "3"}, Case{"zigzag", "12,4", "6"}}) {
        const std::string dir = std::string(UMIROPE_SOURCE_DIR) + "/tests/data/cases/";
        const std::string cmd = std::string(UMIROPE_BIN_DIR) + "/umirope trace --map " + dir + c.name +
                                ".txt --anchor " + c.anchor + " --path-file " + dir + c.name + ".path --speed " +
                                c.speed;
        std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
        ASSERT_TRUE(pipe);
        std::vector<std::string> lines;
        char buf[65536];
        while (std::fgets(buf, sizeof buf, pipe.get())) lines.emplace_back(buf);
        ASSERT_GT(lines.size(), 10u) << c.name;
        EXPECT_EQ(lines.front().rfind("{\"frame\":0,", 0), 0u);
        // The last line: a straight rope, from the anchor to the path's end.
        const std::string& last = lines.back();
        const auto count = std::count(last.begin(), last.end(), '[');
        EXPECT_EQ(count, 3) << c.name << ": " << last; // points:[[ax,ay],[bx,by]]
        // Halfway the rope was wound: some frame has bends.
        std::size_t most = 0;
        for (const auto& l : lines) most = std::max<std::size_t>(most, std::count(l.begin(), l.end(), '[') - 1);
        EXPECT_GE(most, 3u) << c.name;
    }
}

TEST(Wrap, TraceRefusesBadInputWithExitCode2) {
    const std::string bin = std::string(UMIROPE_BIN_DIR) + "/umirope trace";
    const std::string dir = std::string(UMIROPE_SOURCE_DIR) + "/tests/data/cases/";
    auto run = [](const std::string& cmd) {
        const int status = std::system((cmd + " >/dev/null 2>&1").c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    };
    EXPECT_EQ(run(bin + " --map /nonexistent.txt --anchor 4,4 --path-file " + dir + "box_loop.path --speed 3"), 2);
    EXPECT_EQ(run(bin + " --map " + dir + "box_loop.txt --anchor 44,36 --path-file " + dir + "box_loop.path --speed 3"),
              2)
        << "anchor inside a solid tile";
    EXPECT_EQ(run(bin + " --map " + dir + "box_loop.txt --anchor 4,4 --path-file /nonexistent.path --speed 3"), 2);
    EXPECT_EQ(run(bin + " --map " + dir + "box_loop.txt --anchor 4,x --path-file " + dir + "box_loop.path --speed 3"),
              2);
    EXPECT_EQ(run(bin + " --map " + dir + "box_loop.txt --anchor 4,4 --path-file " + dir + "box_loop.path --speed 0"),
              2);
    EXPECT_EQ(
        run(bin + " --map " + dir + "box_loop.txt --anchor 100,40 --path-file " + dir + "box_loop.path --speed 3"), 2)
        << "the starting rope passes through the box";
}
