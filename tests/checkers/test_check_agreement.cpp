// The two independent checkers, the float one (check.hpp, with a 1e-3 px tolerance) and the
// exact GMP one (exact_check.hpp, none), judged against each other on random segments among
// tiles, slopes and moving boxes, where the tolerance cannot change a verdict.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "checkers/exact_check.hpp"
#include "support/scenes.hpp"
#include "umirope_tools/cave.hpp"
#include "umirope_tools/check.hpp"

using namespace umirope;
using namespace umirope::testing;

namespace {

// 3000 random 6x6 scenes from Random(seed): tiles (slopes in every other trial), then one to
// three boxes. judge(rng, map, boxes) draws the rest and returns "" when the checkers agree,
// else what they said; the first disagreement is shown with its trial.
template <class Judge>
void judgeScenes(std::uint64_t seed, bool boxesOnGrid, Judge judge) {
    Random rng(seed);
    int disagreements = 0;
    std::string first;
    for (int trial = 0; trial < 3000; ++trial) {
        const TileMap map = randomTiles(rng, 6, 6, 0.25, trial % 2 != 0);
        const std::vector<Box<float>> boxes = randomBoxes(rng, boxesOnGrid);
        const std::string d = judge(rng, map, boxes);
        if (d.empty()) continue;
        ++disagreements;
        if (first.empty()) first = "trial " + std::to_string(trial) + ": " + d + "\n" + map.toAscii();
    }
    EXPECT_EQ(disagreements, 0) << first;
}

} // namespace

TEST(CheckAgreement, FloatAndExactCheckersJudgeSegmentsAmongBoxesAlike) {
    // Random 6x6 maps of full tiles and slopes, one to three boxes and segments on a 1 px lattice
    // (so that faces, seams, corners and pinches are met exactly and often, and every real
    // penetration is deeper than the float checker's 1e-3 px). The exact verdict on a segment,
    // "meets the solid or has an end inside", must be the float checker's.
    int solid = 0;
    judgeScenes(17, false, [&](Random& rng, const TileMap& map, const std::vector<Box<float>>& boxes) -> std::string {
        // Ends at box corners and grid vertices half the time, anywhere on the lattice otherwise.
        Vec2<float> a = latticePoint(rng, boxes, 0.5, 0.3);
        Vec2<float> b = latticePoint(rng, boxes, 0.5, 0.3);
        if (rng.uniform() < 0.3) b = {rng.uniform() < 0.5 ? a.x : b.x, rng.uniform() < 0.5 ? b.y : a.y}; // axis-aligned
        if (a == b) return "";
        const auto found = exact::checkPolylineF(map, boxes, {a, b}, {});
        const bool exact = !found.empty();
        const std::vector<Box<double>> db = boxesInDouble(boxes);
        const Vec2<double> da{a.x, a.y}, dbb{b.x, b.y};
        const bool approx = segmentCrossesSolid(map, da, dbb) || segmentCrossesBoxes(map, db, da, dbb) ||
                            pointInScenery(map, db, da) || pointInScenery(map, db, dbb);
        solid += exact;
        if (exact == approx) return "";
        return exact::detail::cat("exact ", exact ? "solid" : "free", ", float ", approx ? "solid" : "free", "; ",
                                  exact::describe(found), " segment (", std::to_string(a.x), ", ", std::to_string(a.y),
                                  ") -> (", std::to_string(b.x), ", ", std::to_string(b.y), ") boxes ",
                                  exact::boxesText(std::span<const Box<float>>(boxes)));
    });
    EXPECT_GT(solid, 300) << "the cases should meet the solid often";
}

TEST(CheckAgreement, FloatAndExactCheckersFindTheSameCornersAmongBoxes) {
    // Invariant 1 alone: is the bend on a convex corner of the union of tiles and boxes? Bends at
    // box corners, grid vertices and lattice points, among random tiles, slopes and boxes that
    // often touch the tiles and each other (1 px lattice, 8 px tiles; half the boxes on the grid).
    int corners = 0;
    judgeScenes(1717, true, [&](Random& rng, const TileMap& map, const std::vector<Box<float>>& boxes) -> std::string {
        const Vec2<float> c = latticePoint(rng, boxes, 0.6, 0.7);
        const std::vector<Vec2<float>> pts{{c.x - 13.0f, c.y - 29.0f}, c, {c.x + 31.0f, c.y - 7.0f}};
        bool exact = false;
        for (const auto& v : exact::checkPolylineF(map, boxes, pts, {1}))
            if (v.invariant == 1) exact = true;
        bool approx = false;
        for (const auto& v :
             checkRopePolyline(map, boxesInDouble(boxes), {{pts[0].x, pts[0].y}, {c.x, c.y}, {pts[2].x, pts[2].y}}))
            if (v.invariant == 1) approx = true;
        corners += !exact;
        if (exact == approx) return "";
        return exact::detail::cat("exact ", exact ? "no corner" : "corner", ", float ", approx ? "no corner" : "corner",
                                  " at (", std::to_string(c.x), ", ", std::to_string(c.y), ") boxes ",
                                  exact::boxesText(std::span<const Box<float>>(boxes)));
    });
    EXPECT_GT(corners, 300) << "the cases should land on corners often";
}
