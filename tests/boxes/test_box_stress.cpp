// The stress run with moving boxes (issue 17; stress.hpp, `umirope stress --boxes N`): random
// caves, kinematic boxes on random paths (8 to 48 px, through tiles too, up to --box-speed
// px/frame), every rope checked every frame against the tiles and the boxes by the independent
// checker (check.hpp), and in the runs marked exact by the exact GMP checker too (exact_check.hpp:
// zero tolerance, stored sides). Ropes the trap rule cuts are counted apart and are not broken; nothing
// else may break, in float and in Q16.16. The long sweeps are the BoxStressSlow suite (ctest
// label `slow`).
#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <vector>

#include "checkers/exact_check.hpp"
#include "umirope_tools/stress.hpp"

using namespace umirope;

namespace {

// The exact checker as the stress run's second judge.
template <class T, class B>
std::vector<std::string> exactJudge(const TileMap& map, std::span<const Box<T>> boxes, const BasicRope<T, B>& rope) {
    std::vector<std::string> out;
    for (const auto& v : exact::checkRope(map, boxes, rope))
        out.push_back(exact::detail::cat("exact [", std::to_string(v.invariant), "] ", v.what, "; rope ",
                                         exact::ropeText(rope), "; boxes ", exact::boxesText(boxes)));
    return out;
}

StressDef boxed(std::uint64_t seed, bool fixedPoint, int ropes, int frames, float boxSpeed = 100.0f,
                bool exact = false) {
    StressDef d;
    if (exact) {
        d.judgeFloat = exactJudge<float, std::deque<Bend<float>>>;
        d.judgeFixed = exactJudge<Fixed, std::deque<Bend<Fixed>>>;
    }
    d.seed = seed;
    d.ropes = ropes;
    d.frames = frames;
    d.boxes = 4;
    d.boxSpeed = boxSpeed;
    d.fixedPoint = fixedPoint;
    return d;
}

// Runs seeds [first, last]; fails naming each seed that broke and its first problems.
void sweep(std::uint64_t first, std::uint64_t last, bool fixedPoint, int ropes, int frames, float boxSpeed = 100.0f,
           bool exact = false) {
    std::string broken;
    std::uint64_t cut = 0, placed = 0, checked = 0;
    for (std::uint64_t seed = first; seed <= last; ++seed) {
        auto r = runStress(boxed(seed, fixedPoint, ropes, frames, boxSpeed, exact));
        ASSERT_TRUE(r.ok()) << r.error().message;
        const StressReport& s = r.value();
        cut += s.cut;
        placed += s.boxes;
        checked += s.ropeFrames;
        if (s.broken() == 0) continue;
        broken += "seed " + std::to_string(seed) + ": " + std::to_string(s.broken()) + " broken";
        for (const auto& p : s.firstProblems) {
            broken += "\n  ";
            broken += p;
        }
        broken += '\n';
    }
    EXPECT_EQ(broken, "") << (fixedPoint ? "Q16.16" : "float") << ", boxes up to " << boxSpeed << " px/frame";
    EXPECT_GT(placed, 0u);
    EXPECT_GT(checked, 0u);
    ::testing::Test::RecordProperty("cut", std::to_string(cut));
}

} // namespace

TEST(BoxStress, FloatSeeds1To8BreakNothing) { sweep(1, 8, false, 16, 400); }
TEST(BoxStress, FixedSeeds1To4BreakNothing) { sweep(1, 4, true, 16, 400); }
TEST(BoxStress, FloatBoxesAt1000PxPerFrameBreakNothing) { sweep(9, 10, false, 16, 400, 1000.0f); }

TEST(BoxStress, ExactCheckerFloatSeeds11To12BreakNothing) { sweep(11, 12, false, 16, 300, 100.0f, true); }
TEST(BoxStress, ExactCheckerFixedSeeds11To12BreakNothing) { sweep(11, 12, true, 16, 300, 100.0f, true); }

TEST(BoxStress, PlacesBoxesAndChecksEveryLiveRopeEveryFrame) {
    auto r = runStress(boxed(3, false, 8, 50));
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r.value().maps, 1);
    EXPECT_GT(r.value().boxes, 0u);
    EXPECT_LE(r.value().boxes, 4u);
    // Every rope every frame, less the frames after a rope was cut.
    EXPECT_LE(r.value().ropeFrames, 8u * 50u);
    EXPECT_GE(r.value().ropeFrames + r.value().cut * 50u, 8u * 50u);
}

TEST(BoxStress, SameSeedSameReport) {
    for (bool fixedPoint : {false, true}) {
        auto a = runStress(boxed(5, fixedPoint, 8, 120));
        auto b = runStress(boxed(5, fixedPoint, 8, 120));
        ASSERT_TRUE(a.ok() && b.ok());
        EXPECT_EQ(a.value().ropeFrames, b.value().ropeFrames);
        EXPECT_EQ(a.value().wraps, b.value().wraps);
        EXPECT_EQ(a.value().unwraps, b.value().unwraps);
        EXPECT_EQ(a.value().cut, b.value().cut);
    }
}

TEST(BoxStress, RefusesOutOfRangeBoxSettings) {
    StressDef d = boxed(1, false, 1, 1);
    d.boxes = -1;
    EXPECT_FALSE(runStress(d).ok());
    d.boxes = 65;
    EXPECT_FALSE(runStress(d).ok());
    d = boxed(1, false, 1, 1, 0.0f);
    EXPECT_FALSE(runStress(d).ok());
    d = boxed(1, false, 1, 1, 100001.0f);
    EXPECT_FALSE(runStress(d).ok());
}

TEST(BoxStressSlow, FloatSeeds1To100BreakNothing) { sweep(1, 100, false, 32, 1200); }
TEST(BoxStressSlow, FixedSeeds1To50BreakNothing) { sweep(1, 50, true, 32, 1200); }
TEST(BoxStressSlow, FloatBoxesAt1000PxPerFrameSeeds1To30BreakNothing) { sweep(1, 30, false, 32, 1200, 1000.0f); }
TEST(BoxStressSlow, FixedBoxesAt1000PxPerFrameSeeds1To20BreakNothing) { sweep(1, 20, true, 32, 1200, 1000.0f); }
TEST(BoxStressSlow, ExactCheckerFloatSeeds1To20BreakNothing) { sweep(1, 20, false, 16, 600, 100.0f, true); }
TEST(BoxStressSlow, ExactCheckerFixedSeeds1To20BreakNothing) { sweep(1, 20, true, 16, 600, 100.0f, true); }
