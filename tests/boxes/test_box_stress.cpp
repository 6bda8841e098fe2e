// The stress run with moving boxes (issue 17; stress.hpp, `umirope stress --boxes N`): random
// caves, kinematic boxes on random paths (8 to 48 px, through tiles too, up to --box-speed
// px/frame), every rope checked every frame against the tiles and the boxes by the independent
// checker (check.hpp), and in the runs marked exact by the exact GMP checker too (exact_check.hpp:
// zero tolerance, stored sides). Ropes the trap rule cuts are counted apart and are not broken; nothing
// else may break, in float and in Q16.16. The long sweeps are the BoxStressSlow suite (ctest
// label `slow`). The fair run (boxes in free lanes, judged against a 64-sub-step reference) is the
// FairBoxStress suite, its sweep FairBoxStressSlow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <initializer_list>
#include <span>
#include <string>
#include <type_traits>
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

// The typed tests below run once for float (BoxStress/0) and once for Q16.16 (/1).
template <class T>
class BoxStress : public ::testing::Test {};
using Scalars = ::testing::Types<float, Fixed>;
TYPED_TEST_SUITE(BoxStress, Scalars);

} // namespace

TEST(BoxStress, FloatSeeds1To8BreakNothing) { sweep(1, 8, false, 16, 400); }
TEST(BoxStress, FixedSeeds1To4BreakNothing) { sweep(1, 4, true, 16, 400); }
TEST(BoxStress, FloatBoxesAt1000PxPerFrameBreakNothing) { sweep(9, 10, false, 16, 400, 1000.0f); }

TYPED_TEST(BoxStress, ExactCheckerSeeds11To12BreakNothing) {
    sweep(11, 12, std::is_same_v<TypeParam, Fixed>, 16, 300, 100.0f, true);
}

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

// --- Fair boxes (issue 32, StressDef::fairBoxes): boxes only in free lanes, every cave run again
// with each box move in 64 sub-steps, and the cuts that reference does not make counted as
// spurious. The quick tests ask for nothing broken; the slow sweep asks for no spurious cut too
// (it fails until the box step orders its events: the numbers are in the commit that added it).

namespace {

StressDef fair(std::uint64_t seed, bool fixedPoint, int ropes, int frames, float boxSpeed) {
    StressDef d = boxed(seed, fixedPoint, ropes, frames, boxSpeed);
    d.fairBoxes = true;
    return d;
}

// The gap between two boxes, px: the larger of the gaps along x and along y (0 or less: they
// touch or overlap).
double gapBetween(double alx, double aly, double ahx, double ahy, double blx, double bly, double bhx, double bhy) {
    return std::max(std::max(blx - ahx, alx - bhx), std::max(bly - ahy, aly - bhy));
}

// An independent judge of the lanes: every box keeps at least 1 px (less a rounding) from every
// solid tile (a slope counted whole) and from every other box, every frame.
template <class T, class B>
std::vector<std::string> laneJudge(const TileMap& map, std::span<const Box<T>> boxes, const BasicRope<T, B>&) {
    using Tr = ScalarTraits<T>;
    constexpr double kGap = 1.0 - 1e-3;
    std::vector<std::string> out;
    const double ts = map.tileSize();
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const double lx = Tr::toFloat(boxes[i].lo.x), ly = Tr::toFloat(boxes[i].lo.y);
        const double hx = Tr::toFloat(boxes[i].hi.x), hy = Tr::toFloat(boxes[i].hi.y);
        for (int cy = static_cast<int>(std::floor((ly - 1) / ts)); cy <= static_cast<int>((hy + 1) / ts); ++cy)
            for (int cx = static_cast<int>(std::floor((lx - 1) / ts)); cx <= static_cast<int>((hx + 1) / ts); ++cx)
                if (map.solid(cx, cy) &&
                    gapBetween(lx, ly, hx, hy, cx * ts, cy * ts, (cx + 1) * ts, (cy + 1) * ts) < kGap)
                    out.push_back("box " + std::to_string(i) + " within 1 px of tile (" + std::to_string(cx) + ", " +
                                  std::to_string(cy) + ")");
        for (std::size_t k = i + 1; k < boxes.size(); ++k)
            if (gapBetween(lx, ly, hx, hy, Tr::toFloat(boxes[k].lo.x), Tr::toFloat(boxes[k].lo.y),
                           Tr::toFloat(boxes[k].hi.x), Tr::toFloat(boxes[k].hi.y)) < kGap)
                out.push_back("boxes " + std::to_string(i) + " and " + std::to_string(k) + " within 1 px");
    }
    return out;
}

// Runs the fair stress on seeds [first, last] at each speed; fails naming each seed that broke,
// and with noSpurious each seed that cut a rope the reference did not. Records both cut rates.
void fairSweep(std::uint64_t first, std::uint64_t last, bool fixedPoint, int ropes, int frames,
               std::initializer_list<float> speeds, bool noSpurious) {
    for (const float speed : speeds) {
        std::string failed;
        std::uint64_t cut = 0, referenceCut = 0, spurious = 0, placed = 0;
        for (std::uint64_t seed = first; seed <= last; ++seed) {
            auto r = runStress(fair(seed, fixedPoint, ropes, frames, speed));
            ASSERT_TRUE(r.ok()) << r.error().message;
            const StressReport& s = r.value();
            cut += s.cut;
            referenceCut += s.referenceCut;
            spurious += s.spurious;
            placed += s.boxes;
            if (s.broken() == 0 && (!noSpurious || s.spurious == 0)) continue;
            failed += "seed " + std::to_string(seed) + ": " + std::to_string(s.broken()) + " broken, " +
                      std::to_string(s.spurious) + " spurious";
            for (const auto& p : s.firstProblems) failed += "\n  " + p;
            for (const auto& p : s.firstSpurious) failed += "\n  spurious: " + p;
            failed += '\n';
        }
        const std::uint64_t all = (last - first + 1) * static_cast<std::uint64_t>(ropes);
        EXPECT_EQ(failed, "") << (fixedPoint ? "Q16.16" : "float") << ", boxes at " << speed << " px/frame: cut " << cut
                              << " of " << all << ", the reference " << referenceCut << ", spurious " << spurious;
        EXPECT_GT(placed, 0u);
        ::testing::Test::RecordProperty("cut_at_" + std::to_string(static_cast<int>(speed)),
                                        std::to_string(cut) + " coarse, " + std::to_string(referenceCut) +
                                            " reference, " + std::to_string(spurious) + " spurious of " +
                                            std::to_string(all));
    }
}

} // namespace

TEST(FairBoxStress, BoxesKeepAPixelFromTilesAndEachOther) {
    for (const bool fixedPoint : {false, true})
        for (const float speed : {1.0f, 100.0f})
            for (std::uint64_t seed = 1; seed <= 3; ++seed) {
                StressDef d = fair(seed, fixedPoint, 16, 150, speed);
                d.judgeFloat = laneJudge<float, std::deque<Bend<float>>>;
                d.judgeFixed = laneJudge<Fixed, std::deque<Bend<Fixed>>>;
                auto r = runStress(d);
                ASSERT_TRUE(r.ok()) << r.error().message;
                EXPECT_EQ(r.value().judged, 0u)
                    << "seed " << seed << ": " << (r.value().firstProblems.empty() ? "" : r.value().firstProblems[0]);
                EXPECT_GT(r.value().boxes, 0u) << "seed " << seed;
            }
    // The judge sees boxes that fly through rock: the boxed run without --fair.
    StressDef through = boxed(1, false, 16, 150, 100.0f);
    through.judgeFloat = laneJudge<float, std::deque<Bend<float>>>;
    auto r = runStress(through);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_GT(r.value().judged, 0u);
}

TEST(FairBoxStress, FloatSeeds1To3BreakNothing) { fairSweep(1, 3, false, 16, 300, {1.0f, 10.0f, 100.0f}, false); }
TEST(FairBoxStress, FixedSeeds1To2BreakNothing) { fairSweep(1, 2, true, 16, 300, {1.0f, 10.0f, 100.0f}, false); }

TEST(FairBoxStress, ReportsTheReferenceAndItsSpuriousCuts) {
    auto r = runStress(fair(1, false, 16, 300, 100.0f));
    ASSERT_TRUE(r.ok()) << r.error().message;
    const StressReport& s = r.value();
    EXPECT_GT(s.referenceRopeFrames, 0u);
    // Each rope is checked every frame it lives, in both runs.
    EXPECT_GE(s.ropeFrames + s.cut * 300u, 16u * 300u);
    EXPECT_GE(s.referenceRopeFrames + s.referenceCut * 300u, 16u * 300u);
    EXPECT_LE(s.spurious, s.cut);
    EXPECT_EQ(s.firstSpurious.size(), std::min<std::uint64_t>(s.spurious, 10u));
}

TEST(FairBoxStress, SameSeedSameReport) {
    for (const bool fixedPoint : {false, true}) {
        auto a = runStress(fair(4, fixedPoint, 8, 120, 10.0f));
        auto b = runStress(fair(4, fixedPoint, 8, 120, 10.0f));
        ASSERT_TRUE(a.ok() && b.ok());
        EXPECT_EQ(a.value().ropeFrames, b.value().ropeFrames);
        EXPECT_EQ(a.value().referenceRopeFrames, b.value().referenceRopeFrames);
        EXPECT_EQ(a.value().cut, b.value().cut);
        EXPECT_EQ(a.value().referenceCut, b.value().referenceCut);
        EXPECT_EQ(a.value().spurious, b.value().spurious);
    }
}

TEST(FairBoxStress, RefusesFairWithoutBoxes) {
    StressDef d = fair(1, false, 1, 1, 1.0f);
    d.boxes = 0;
    auto r = runStress(d);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("--fair needs boxes"), std::string::npos) << r.error().message;
}

// The sweep of issue 32 ("a fair box stress"): `umirope stress --boxes 4 --fair` with the
// defaults (64 ropes, 600 frames), seeds 1-100, in halves of 50 seeds (about 6 min each on an
// idle core at 1 px/frame, 7 s a seed) to stay inside ctest's timeout.
TEST(FairBoxStressSlow, Seeds1To50At1PxPerFrameNoSpuriousCut) { fairSweep(1, 50, false, 64, 600, {1.0f}, true); }
TEST(FairBoxStressSlow, Seeds51To100At1PxPerFrameNoSpuriousCut) { fairSweep(51, 100, false, 64, 600, {1.0f}, true); }
TEST(FairBoxStressSlow, Seeds1To50At10PxPerFrameNoSpuriousCut) { fairSweep(1, 50, false, 64, 600, {10.0f}, true); }
TEST(FairBoxStressSlow, Seeds51To100At10PxPerFrameNoSpuriousCut) { fairSweep(51, 100, false, 64, 600, {10.0f}, true); }
TEST(FairBoxStressSlow, Seeds1To50At100PxPerFrameNoSpuriousCut) { fairSweep(1, 50, false, 64, 600, {100.0f}, true); }
TEST(FairBoxStressSlow, Seeds51To100At100PxPerFrameNoSpuriousCut) {
    fairSweep(51, 100, false, 64, 600, {100.0f}, true);
}
