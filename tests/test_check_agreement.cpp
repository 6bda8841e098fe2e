// The two independent checkers, the float one (check.hpp, with a 1e-3 px tolerance) and the
// exact GMP one (exact_check.hpp, none), judged against each other on random segments among
// tiles, slopes and moving boxes, where the tolerance cannot change a verdict.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "exact_check.hpp"
#include "umirope_tools/cave.hpp"
#include "umirope_tools/check.hpp"

using namespace umirope;

TEST(CheckAgreement, FloatAndExactCheckersJudgeSegmentsAmongBoxesAlike) {
    // Random 6x6 maps of full tiles and slopes, one to three boxes and segments on a 1 px lattice
    // (so that faces, seams, corners and pinches are met exactly and often, and every real
    // penetration is deeper than the float checker's 1e-3 px). The exact verdict on a segment,
    // "meets the solid or has an end inside", must be the float checker's.
    Random rng(17);
    const TileShape shapes[] = {TileShape::Full, TileShape::SlopeBR, TileShape::SlopeBL, TileShape::SlopeTR,
                                TileShape::SlopeTL};
    int disagreements = 0, solid = 0;
    std::string first;
    for (int trial = 0; trial < 3000; ++trial) {
        TileMap map = TileMap::create(6, 6, 8).value();
        for (int y = 0; y < 6; ++y)
            for (int x = 0; x < 6; ++x)
                if (rng.uniform() < 0.25) map.setShape(x, y, shapes[rng.below(trial % 2 == 0 ? 1 : 5)]);
        std::vector<Box<float>> boxes;
        const int n = 1 + static_cast<int>(rng.below(3));
        for (int i = 0; i < n; ++i) {
            const float x = static_cast<float>(rng.below(44)), y = static_cast<float>(rng.below(44));
            boxes.push_back(
                {{x, y}, {x + 1.0f + static_cast<float>(rng.below(16)), y + 1.0f + static_cast<float>(rng.below(16))}});
        }
        // Ends at box corners and grid vertices half the time, anywhere on the lattice otherwise.
        auto point = [&]() -> Vec2<float> {
            if (rng.uniform() < 0.5) {
                const Box<float>& b = boxes[rng.below(boxes.size())];
                return {rng.uniform() < 0.5 ? b.lo.x : b.hi.x, rng.uniform() < 0.5 ? b.lo.y : b.hi.y};
            }
            if (rng.uniform() < 0.3)
                return {8.0f * static_cast<float>(rng.below(7)), 8.0f * static_cast<float>(rng.below(7))};
            return {static_cast<float>(rng.below(49)), static_cast<float>(rng.below(49))};
        };
        Vec2<float> a = point(), b = point();
        if (rng.uniform() < 0.3) b = {rng.uniform() < 0.5 ? a.x : b.x, rng.uniform() < 0.5 ? b.y : a.y}; // axis-aligned
        if (a == b) continue;
        const bool exact = !exact::checkPolylineF(map, boxes, {a, b}, {}).empty();
        std::vector<Box<double>> db;
        for (const Box<float>& x : boxes) db.push_back({{x.lo.x, x.lo.y}, {x.hi.x, x.hi.y}});
        const Vec2<double> da{a.x, a.y}, dbb{b.x, b.y};
        const bool approx = segmentCrossesSolid(map, da, dbb) || segmentCrossesBoxes(map, db, da, dbb) ||
                            pointInScenery(map, db, da) || pointInScenery(map, db, dbb);
        solid += exact;
        if (exact != approx) {
            ++disagreements;
            if (first.empty())
                first = exact::detail::cat("trial ", std::to_string(trial), ": exact ", exact ? "solid" : "free",
                                           ", float ", approx ? "solid" : "free", "; ",
                                           exact::describe(exact::checkPolylineF(map, boxes, {a, b}, {})), " segment (",
                                           std::to_string(a.x), ", ", std::to_string(a.y), ") -> (",
                                           std::to_string(b.x), ", ", std::to_string(b.y), ") boxes ",
                                           exact::boxesText(std::span<const Box<float>>(boxes)), "\n", map.toAscii());
        }
    }
    EXPECT_EQ(disagreements, 0) << first;
    EXPECT_GT(solid, 300) << "the cases should meet the solid often";
}

TEST(CheckAgreement, FloatAndExactCheckersFindTheSameCornersAmongBoxes) {
    // Invariant 1 alone: is the bend on a convex corner of the union of tiles and boxes? Bends at
    // box corners, grid vertices and lattice points, among random tiles, slopes and boxes that
    // often touch the tiles and each other (1 px lattice, 8 px tiles).
    Random rng(1717);
    const TileShape shapes[] = {TileShape::Full, TileShape::SlopeBR, TileShape::SlopeBL, TileShape::SlopeTR,
                                TileShape::SlopeTL};
    int disagreements = 0, corners = 0;
    std::string first;
    for (int trial = 0; trial < 3000; ++trial) {
        TileMap map = TileMap::create(6, 6, 8).value();
        for (int y = 0; y < 6; ++y)
            for (int x = 0; x < 6; ++x)
                if (rng.uniform() < 0.25) map.setShape(x, y, shapes[rng.below(trial % 2 == 0 ? 1 : 5)]);
        std::vector<Box<float>> boxes;
        const int n = 1 + static_cast<int>(rng.below(3));
        for (int i = 0; i < n; ++i) {
            // Half the boxes on the tile grid, so that corners meet tiles' corners and faces.
            const float step = rng.uniform() < 0.5 ? 8.0f : 1.0f;
            const float x = step * static_cast<float>(rng.below(static_cast<std::uint64_t>(44 / step)));
            const float y = step * static_cast<float>(rng.below(static_cast<std::uint64_t>(44 / step)));
            boxes.push_back({{x, y},
                             {x + step * (1.0f + static_cast<float>(rng.below(step > 1.0f ? 2 : 16))),
                              y + step * (1.0f + static_cast<float>(rng.below(step > 1.0f ? 2 : 16)))}});
        }
        Vec2<float> c;
        if (rng.uniform() < 0.6) {
            const Box<float>& b = boxes[rng.below(boxes.size())];
            c = {rng.uniform() < 0.5 ? b.lo.x : b.hi.x, rng.uniform() < 0.5 ? b.lo.y : b.hi.y};
        } else if (rng.uniform() < 0.7) {
            c = {8.0f * static_cast<float>(rng.below(7)), 8.0f * static_cast<float>(rng.below(7))};
        } else {
            c = {static_cast<float>(rng.below(49)), static_cast<float>(rng.below(49))};
        }
        const std::vector<Vec2<float>> pts{{c.x - 13.0f, c.y - 29.0f}, c, {c.x + 31.0f, c.y - 7.0f}};
        bool exact = false;
        for (const auto& v : exact::checkPolylineF(map, boxes, pts, {1}))
            if (v.invariant == 1) exact = true;
        std::vector<Box<double>> db;
        for (const Box<float>& x : boxes) db.push_back({{x.lo.x, x.lo.y}, {x.hi.x, x.hi.y}});
        bool approx = false;
        for (const auto& v : checkRopePolyline(map, db, {{pts[0].x, pts[0].y}, {c.x, c.y}, {pts[2].x, pts[2].y}}))
            if (v.invariant == 1) approx = true;
        corners += !exact;
        if (exact != approx) {
            ++disagreements;
            if (first.empty())
                first = exact::detail::cat("trial ", std::to_string(trial), ": exact ", exact ? "no corner" : "corner",
                                           ", float ", approx ? "no corner" : "corner", " at (", std::to_string(c.x),
                                           ", ", std::to_string(c.y), ") boxes ",
                                           exact::boxesText(std::span<const Box<float>>(boxes)), "\n", map.toAscii());
        }
    }
    EXPECT_EQ(disagreements, 0) << first;
    EXPECT_GT(corners, 300) << "the cases should land on corners often";
}
