// Property tests: random caves, random motions at 0.5 to 40 px/frame; the independent checker
// (check.hpp) must find no broken invariant, and a retraced path must restore every bend.
#include <gtest/gtest.h>

#include <cmath>

#include "support/seeds.hpp"
#include "support/wrap_harness.hpp"
#include "umirope/path.hpp"

using namespace umirope;
using namespace umirope::testing;

namespace {

struct Walk {
    std::vector<Vec2<float>> positions;          // end B after each frame
    std::vector<std::vector<Vec2<float>>> bends; // the bends after each frame
};

// Drives end B (A locked) on a random walk whose every frame is an unobstructed straight move,
// so that retracing it backwards is the exact reverse motion.
// slopes: the cave's CaveDef::slopes. The walk's moves are chosen free of the slopes' whole
// squares (the ends' collision treats a slope as a full tile); the rope is judged on the slopes.
void randomWalkRetrace(std::uint64_t seed, int frames, std::int64_t& checkedFrames, double slopes = 0.0) {
    CaveDef cd;
    cd.width = 40;
    cd.height = 30;
    cd.density = 0.40;
    cd.smoothing = 2;
    cd.slopes = slopes;
    auto cave = randomCave(seed, cd);
    ASSERT_TRUE(cave.ok());
    const TileMap& map = cave.value();
    TileMap ends = map;
    for (int y = 0; y < map.height(); ++y)
        for (int x = 0; x < map.width(); ++x)
            if (map.solid(x, y)) ends.setSolid(x, y, true);
    Random rng(seed * 7919 + 1);
    Vec2<float> a{}, b{};
    for (int tries = 0;; ++tries) {
        ASSERT_LT(tries, 10000);
        a = randomFreePoint(ends, rng);
        b = randomFreePoint(ends, rng);
        if (!segmentCrossesSolid(ends, toD(a), toD(b), 0.0) && length(b - a, Metric::Magnitude) > 1.0f) break;
    }
    RopeDef<float> def;
    def.endA = a;
    def.endB = b;
    def.kindA = def.kindB = EndKind::Hooked;
    def.length = 1000.0f;
    auto made = Rope::create(def, &map);
    ASSERT_TRUE(made.ok()) << made.error().message;
    Rope rope = std::move(made).value();
    Walk walk;
    walk.positions.push_back(b);
    walk.bends.push_back({});
    const double speedMax = rng.uniform(0.5, 40.0);
    double heading = rng.uniform(0, 2 * M_PI);
    for (int f = 0; f < frames; ++f) {
        const Vec2<float> here = rope.endB().position;
        Vec2<float> target{};
        bool found = false;
        for (int tries = 0; tries < 64 && !found; ++tries) {
            const double speed = rng.uniform(0.5, speedMax);
            heading += rng.uniform(-0.6, 0.6) + (tries > 8 ? rng.uniform(0, 2 * M_PI) : 0.0);
            target = {static_cast<float>(here.x + speed * std::cos(heading)),
                      static_cast<float>(here.y + speed * std::sin(heading))};
            if (!segmentCrossesSolid(ends, toD(here), toD(target), 0.0) && !pointInSolid(ends, toD(target), 0.0) &&
                target.x > 0 && target.y > 0)
                found = true;
        }
        if (!found) break;
        const auto moved = rope.driveEnd(RopeEnd::B, target, &map);
        ASSERT_TRUE(moved.ok());
        ASSERT_EQ(moved.value(), target) << "an unobstructed move was blocked, seed " << seed << " frame " << f;
        const std::string v = violations(map, rope);
        if (!v.empty()) {
            std::fprintf(stderr, "moved from (%.9g, %.9g) to (%.9g, %.9g)\nbefore:", here.x, here.y, target.x,
                         target.y);
            for (auto p : walk.bends.back()) std::fprintf(stderr, " (%.9g, %.9g)", p.x, p.y);
            std::fprintf(stderr, "\n");
            dumpRope(map, rope);
        }
        ASSERT_EQ(v, "") << "seed " << seed << " frame " << f;
        walk.positions.push_back(target);
        walk.bends.push_back(bendPoints(rope));
        ++checkedFrames;
    }
    // Retrace: the bends must come back, frame by frame, and the rope ends straight.
    for (std::size_t k = walk.positions.size() - 1; k > 0; --k) {
        const auto moved = rope.driveEnd(RopeEnd::B, walk.positions[k - 1], &map);
        ASSERT_TRUE(moved.ok());
        const std::string v = violations(map, rope);
        ASSERT_EQ(v, "") << "retrace, seed " << seed << " step " << k;
        ASSERT_EQ(bendPoints(rope), walk.bends[k - 1])
            << "retrace differs, seed " << seed << " at frame " << k - 1 << " of " << walk.positions.size() - 1;
        ++checkedFrames;
    }
    EXPECT_TRUE(rope.bends().empty());
}

// Seeds [1, count] (a quarter under ASan/UBSan, one with UMIROPE_SEED: support/seeds.hpp), each
// a walk of 120 frames in a cave whose solid tiles are slopes with chance `slopes`.
void walksRetrace(int count, double slopes, const char* where) {
    std::int64_t checked = 0;
    const SeedRange run = seedsToRun(1, count);
    if (run.count == 0) return; // UMIROPE_SEED names a seed of another sweep
    for (int i = 0; i < run.count; ++i) {
        randomWalkRetrace(run.first + static_cast<std::uint64_t>(i), 120, checked, slopes);
        if (::testing::Test::HasFatalFailure()) return;
    }
    EXPECT_GT(checked, 100 * run.count);
    std::printf("checked %lld frames%s\n", static_cast<long long>(checked), where);
}

} // namespace

TEST(WrapProperty, RandomWalksKeepInvariantsAndRetraceExactly) { walksRetrace(300, 0.0, ""); }

// The same in caves with slopes (CaveDef::slopes 0.5): tips, ramps and their 135° tops.
TEST(WrapProperty, RandomWalksRoundSlopesKeepInvariantsAndRetraceExactly) {
    walksRetrace(150, 0.5, " in caves with slopes");
}
