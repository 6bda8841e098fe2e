// The wrap around 45° slopes, on small ASCII maps with 8 px tiles, analytic where it can be: the
// bend lands exactly on a slope's tip, a straight ramp of several tiles takes no bend where its
// tiles meet, the 135° top of a ramp bends the rope, a tip unwraps when the rope swings back, a
// pinch between two tips wraps from either side. Every state is judged by the exact checker
// (exact_check.hpp), which finds the slopes' convex vertices from the triangles themselves.
//
// The ends collide with the triangles themselves (collide.hpp): SlopeWrap.RopesStartInASlopesEmptyHalf
// starts ropes inside a slope's square, on its free side.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "support/exact_harness.hpp"
#include "support/scenes.hpp"
#include "umirope/rope.hpp"
#include "umirope_tools/check.hpp"

using namespace umirope;
using namespace umirope::testing;

namespace {

Rope lockedRope(const TileMap& map, Vec2<float> a, Vec2<float> b, Metric metric = Metric::Magnitude) {
    RopeDef<float> def;
    def.endA = a;
    def.endB = b;
    def.kindA = def.kindB = EndKind::Hooked;
    def.length = 1000.0f;
    def.metric = metric;
    auto r = Rope::create(def, &map);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return std::move(r).value();
}

std::vector<Vec2<float>> bends(const Rope& rope) {
    std::vector<Vec2<float>> out;
    for (std::size_t i = 0; i < rope.bends().size(); ++i) out.push_back(rope.bends()[i].point);
    return out;
}

// Drives end B to target in steps of `speed` px, the exact checker after every step; then the
// double checker (check.hpp) on the result.
void driveB(Rope& rope, const TileMap& map, Vec2<float> target, float speed) {
    const std::string p = driveChecked(rope, map, RopeEnd::B, target, speed);
    ASSERT_EQ(p, "") << "at " << speed << " px/frame";
    EXPECT_TRUE(checkRope(map, rope).empty()) << exact::ropeText(rope);
    EXPECT_EQ(rope.endB().position, target) << "end B stopped short at " << speed << " px/frame";
}

// A lone ◢ at (2, 2): tips (24, 16) and (16, 24) on its face x + y = 40, right angle (24, 24),
// cut-off corner (16, 16).
const char* kLoneSlope = "......\n......\n../...\n......\n......\n";

// A straight ramp of three ◢ over full tiles, its foot on the map's bottom edge: face from the
// foot (8, 40) to the top tip (32, 16), on the line x + y = 48; joints (16, 32) and (24, 24).
const char* kRamp = "......\n......\n.../..\n../#..\n./##..\n";

// ◢ at (2, 1) meeting a flat top (3, 1), (4, 1): the top of the ramp (24, 8) spans 135°.
const char* kRampTop = "......\n../##.\n.#####\n";

// ◤ at (2, 1) over ◢ at (1, 2): their tips meet at (16, 16), a pinch.
const char* kTipPinch = ".....\n..r..\n./...\n.....\n";

} // namespace

TEST(SlopeWrap, WrapsExactlyAtASlopesTipOnTheTurningSide) {
    const TileMap map = mapOf(kLoneSlope);
    for (float speed : {0.25f, 1.0f, 7.0f, 1000.0f, 100000.0f}) {
        // A right of the tip; B swings down the left side. The segment A -> (0, 36) would cut the
        // triangle (at x = 24 it is at y = 21.6, inside the tile's right edge).
        Rope rope = lockedRope(map, {40, 12}, {0, 12});
        driveB(rope, map, {0, 36}, speed);
        ASSERT_EQ(bends(rope), (std::vector<Vec2<float>>{{24, 16}})) << exact::ropeText(rope) << " at " << speed;
        // in = (-16, 4), out = (-24, 20): cross = -224, a turn of -1 with the tip's sector (between
        // straight down and down-left) inside it.
        EXPECT_EQ(rope.bends()[0].side, -1);
    }
}

TEST(SlopeWrap, RopesStartInASlopesEmptyHalf) {
    // The ends collide with the triangle, not the square: a rope may start with end A in the
    // lone ◢'s empty half (x + y < 40 inside its square [16, 24]²), or on its face, and wraps
    // the tip when B swings round.
    const TileMap map = mapOf(kLoneSlope);
    for (Vec2<float> a : {Vec2<float>{17, 21}, Vec2<float>{20, 20}, Vec2<float>{23.5f, 16.25f}}) {
        for (float speed : {0.5f, 7.0f, 1000.0f}) {
            Rope rope = lockedRope(map, a, {a.x, 0});
            ASSERT_EQ(exact::describe(exact::checkRope(map, rope)), "");
            driveB(rope, map, {40, 0}, speed);
            driveB(rope, map, {40, 30}, speed);
            // From A in the square the segment to (40, 30) would cross the triangle: bent on the tip.
            EXPECT_EQ(bends(rope), (std::vector<Vec2<float>>{{24, 16}})) << exact::ropeText(rope) << " at " << speed;
            driveB(rope, map, {a.x, 0}, speed);
            EXPECT_EQ(rope.bends().size(), 0u) << exact::ropeText(rope) << " at " << speed;
        }
    }
    // A start an ulp inside the solid half is refused.
    RopeDef<float> def{.endA = {20.0f, std::nextafter(20.0f, 30.0f)}, .endB = {20.0f, 0.0f}, .length = 100.0f};
    EXPECT_FALSE(Rope::create(def, &map).ok());
}

TEST(SlopeWrap, UnwrapsOffATipWhenSwingingBack) {
    const TileMap map = mapOf(kLoneSlope);
    for (float speed : {0.5f, 3.0f, 1000.0f}) {
        Rope rope = lockedRope(map, {40, 12}, {0, 12});
        driveB(rope, map, {0, 36}, speed);
        ASSERT_EQ(rope.bends().size(), 1u);
        driveB(rope, map, {0, 12}, speed);
        EXPECT_EQ(rope.bends().size(), 0u) << exact::ropeText(rope) << " at " << speed;
        EXPECT_EQ(rope.stats().unwraps, 1u);
    }
}

TEST(SlopeWrap, RopeThroughASlopesEmptyHalfTakesNoBend) {
    // The slope's face is x + y = 40; its square's empty half is 32 <= x + y < 40. The rope swings
    // down to A (0, 38) -> B (38, 0), across the empty half and the cut-off corner's side: the
    // swept region stays in x + y <= 38, so no bend (the cut-off corner (16, 16) is no corner).
    const TileMap map = mapOf(kLoneSlope);
    EXPECT_FALSE(map.isConvexCorner(2, 2));
    for (float speed : {0.5f, 3.0f, 1000.0f}) {
        Rope rope = lockedRope(map, {0, 38}, {38, -40});
        driveB(rope, map, {38, 0}, speed);
        EXPECT_EQ(rope.bends().size(), 0u) << exact::ropeText(rope) << " at " << speed;
        // And on past the face: now it wraps, at the upper tip (24, 16).
        driveB(rope, map, {38, 12}, speed);
        EXPECT_EQ(bends(rope), (std::vector<Vec2<float>>{{24, 16}})) << exact::ropeText(rope) << " at " << speed;
    }
}

TEST(SlopeWrap, RopeSweptOntoAStraightRampLiesFlushWithNoBendAtTheJoints) {
    const TileMap map = mapOf(kRamp);
    EXPECT_FALSE(map.isConvexCorner(2, 4)); // the joints are flat (180°)
    EXPECT_FALSE(map.isConvexCorner(3, 3));
    for (float speed : {0.125f, 1.0f, 5.0f, 1000.0f, 100000.0f}) {
        // A on the face's line past the top tip; B swings down onto the line x + y = 48.
        Rope rope = lockedRope(map, {48, 0}, {0, 8});
        driveB(rope, map, {0, 48}, speed);
        // Lying exactly along the face, through both joints, the tips and the foot: straight.
        EXPECT_EQ(rope.bends().size(), 0u) << exact::ropeText(rope) << " at " << speed;
        // Swept on past the face: the rope bends once, at the ramp's foot (the farthest corner on
        // the line), flush along the whole face, never at a joint.
        driveB(rope, map, {0, 60}, speed);
        EXPECT_EQ(bends(rope), (std::vector<Vec2<float>>{{8, 40}})) << exact::ropeText(rope) << " at " << speed;
        // And back: straight again.
        driveB(rope, map, {0, 8}, speed);
        EXPECT_EQ(rope.bends().size(), 0u) << exact::ropeText(rope) << " at " << speed;
    }
}

TEST(SlopeWrap, RopeSweptAcrossARampInOneMotionBendsOnlyAtItsEnds) {
    // One motion from above the ramp to below its foot, at every speed: the sweep meets the top
    // tip, the joints and the foot on one ray; the farthest blocking one takes the bend.
    const TileMap map = mapOf(kRamp);
    Rope rope = lockedRope(map, {48, 0}, {0, 8});
    driveB(rope, map, {0, 60}, 1000.0f);
    EXPECT_EQ(bends(rope), (std::vector<Vec2<float>>{{8, 40}})) << exact::ropeText(rope);
}

TEST(SlopeWrap, TopOfARampMeetingAFlatTopTakesABend) {
    const TileMap map = mapOf(kRampTop);
    EXPECT_TRUE(map.isConvexCorner(3, 1));
    for (float speed : {0.5f, 2.0f, 1000.0f, 100000.0f}) {
        Rope rope = lockedRope(map, {4, 12}, {44, -20});
        driveB(rope, map, {44, 12}, speed);
        // Over the 135° top of the ramp and the flat top's far corner.
        EXPECT_EQ(bends(rope), (std::vector<Vec2<float>>{{24, 8}, {40, 8}}))
            << exact::ropeText(rope) << " at " << speed;
        driveB(rope, map, {44, -20}, speed);
        EXPECT_EQ(rope.bends().size(), 0u) << exact::ropeText(rope) << " at " << speed;
    }
}

TEST(SlopeWrap, PinchBetweenTwoSlopeTipsWrapsFromEitherSide) {
    const TileMap map = mapOf(kTipPinch);
    for (float speed : {0.5f, 4.0f, 1000.0f}) {
        // Straight through the pinch (16, 16): free.
        Rope rope = lockedRope(map, {0, 16}, {32, 16});
        EXPECT_TRUE(exact::checkRope(map, rope).empty());
        // Swinging down: the rope left of the pinch would enter the lower tip (◢): it wraps there.
        driveB(rope, map, {32, 32}, speed);
        ASSERT_EQ(bends(rope), (std::vector<Vec2<float>>{{16, 16}})) << exact::ropeText(rope) << " at " << speed;
        EXPECT_EQ(rope.bends()[0].side, 1);
        // Swinging up: it unwraps through the straight line and wraps the upper tip (◤), same vertex.
        driveB(rope, map, {32, 0}, speed);
        ASSERT_EQ(bends(rope), (std::vector<Vec2<float>>{{16, 16}})) << exact::ropeText(rope) << " at " << speed;
        EXPECT_EQ(rope.bends()[0].side, -1);
        driveB(rope, map, {32, 16}, speed);
        EXPECT_EQ(rope.bends().size(), 0u) << exact::ropeText(rope) << " at " << speed;
    }
}

TEST(SlopeWrap, RopeRestingOverARampIsShorterWithManhattanThanWithMagnitude) {
    // The rope along the ramp's face (45°), A locked past the top tip, B free past the foot,
    // under gravity. Manhattan measures a 45° segment sqrt(2) too long, so holding the same set
    // length it pulls the rope in: its true (Euclidean) length is shorter.
    const TileMap map = mapOf(kRamp);
    float trueLength[2] = {0, 0};
    const Metric metrics[2] = {Metric::Magnitude, Metric::Manhattan};
    for (int i = 0; i < 2; ++i) {
        Rope rope = lockedRope(map, {48, 0}, {0, 8}, metrics[i]);
        driveB(rope, map, {0, 48}, 1.0f);
        ASSERT_EQ(rope.bends().size(), 0u);
        // Analytic: on the 45° face the metric's length is 48·sqrt(2) (Magnitude) or 96 (Manhattan).
        EXPECT_NEAR(rope.currentLength(), i == 0 ? 48.0f * std::sqrt(2.0f) : 96.0f, 1e-3f);
        ASSERT_TRUE(rope.setLength(48.0f * std::sqrt(2.0f)).ok());
        (void)rope.setKind(RopeEnd::B, EndKind::Free);
        StepContext<float> ctx;
        ctx.map = &map;
        ctx.gravity = {0.0f, 0.28125f};
        for (int f = 0; f < 600; ++f) {
            rope.step(ctx);
            ASSERT_EQ(exact::describe(exact::checkRope(map, rope)), "") << "frame " << f;
        }
        std::vector<Vec2<float>> pts;
        rope.points(pts);
        for (std::size_t k = 0; k + 1 < pts.size(); ++k)
            trueLength[i] += length(pts[k + 1] - pts[k], Metric::Magnitude);
    }
    // Magnitude holds its set length (67.9 px); Manhattan's rope is at most the face (56.6 px)
    // plus a little: its 45° part alone measures 80 px of its 67.9.
    EXPECT_NEAR(trueLength[0], 48.0f * std::sqrt(2.0f), 1.0f);
    EXPECT_LT(trueLength[1], 0.9f * trueLength[0]) << "Manhattan " << trueLength[1] << " Magnitude " << trueLength[0];
    std::printf("rope over a 45-degree ramp, set length 67.88 px: true length %.2f px (Magnitude), %.2f px "
                "(Manhattan)\n",
                trueLength[0], trueLength[1]);
}

namespace {

// The invariants each checker finds broken on a polyline (bit i: invariant i; 0: none), the
// bends' sides taken from the turns (so the exact checker judges the geometry, not stored signs).
struct Verdicts {
    unsigned exact = 0;
    unsigned tolerant = 0;
    std::string what;
};

Verdicts judge(const TileMap& map, const std::vector<Vec2<float>>& pts) {
    std::vector<int> sides;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        const double c = static_cast<double>(pts[i].x - pts[i - 1].x) * (pts[i + 1].y - pts[i].y) -
                         static_cast<double>(pts[i].y - pts[i - 1].y) * (pts[i + 1].x - pts[i].x);
        sides.push_back(c > 0 ? 1 : (c < 0 ? -1 : 0));
    }
    Verdicts v;
    const auto e = exact::checkPolylineF(map, pts, sides);
    for (const auto& x : e) v.exact |= 1u << x.invariant;
    std::vector<Vec2<double>> d;
    for (auto p : pts) d.push_back({p.x, p.y});
    const auto t = checkRopePolyline(map, d);
    for (const auto& x : t) v.tolerant |= 1u << x.invariant;
    v.what = exact::describe(e);
    for (const auto& x : t) v.what += " | " + x.what;
    return v;
}

} // namespace

TEST(SlopeCheck, BothCheckersReadTheSlopesTriangles) {
    const TileMap lone = mapOf(kLoneSlope), ramp = mapOf(kRamp), top = mapOf(kRampTop), pinch = mapOf(kTipPinch);
    const TileMap crack = mapOf("../#.\n.....\n");    // ◢ (2, 0) against a full tile: a crack at x = 24
    const TileMap notCrack = mapOf(".#/..\n.....\n"); // a full tile against ◢'s cut-off side
    const struct {
        const TileMap* map;
        std::vector<Vec2<float>> pts;
        int invariant; // one both checkers must report, 0: none at all
        const char* why;
    } cases[] = {
        {&lone, {{0, 38}, {38, 0}}, 0, "across the empty half (x + y = 38 < 40)"},
        {&lone, {{0, 41}, {41, 0}}, 2, "through the solid half (x + y = 41)"},
        {&lone, {{8, 32}, {32, 8}}, 0, "flush along the face, through both tips"},
        {&lone, {{40, 12}, {24, 16}, {0, 36}}, 0, "round the upper tip"},
        {&lone, {{0, 12}, {16, 16}, {12, 0}}, 1, "a bend on the cut-off corner"},
        {&lone, {{40, 12}, {24, 16}, {32, 0}}, 3, "a bend on the tip turning away from it"},
        {&lone, {{4, 28}, {24, 24}, {28, 4}}, 0, "round the right angle"},
        {&ramp, {{48, 0}, {0, 48}}, 0, "flush along a straight ramp of three tiles"},
        {&ramp, {{48, 0}, {24, 24}, {0, 40}}, 1, "a bend on a flat joint of the ramp"},
        {&ramp, {{48, 0}, {8, 40}, {0, 60}}, 0, "along the ramp, round its foot"},
        {&ramp, {{48, 0}, {32, 16}, {0, 60}}, 2, "round the top tip, then through the ramp"},
        {&top, {{4, 12}, {24, 8}, {40, 8}, {44, 12}}, 0, "over the 135° top of the ramp"},
        {&top, {{4, 12}, {24, 8}, {44, 12}}, 2, "over the top of the ramp, then through the flat top"},
        {&pinch, {{0, 16}, {32, 16}}, 0, "straight through a pinch of two tips"},
        {&pinch, {{0, 16}, {16, 16}, {32, 32}}, 0, "round the lower tip of the pinch"},
        {&pinch, {{0, 16}, {16, 16}, {32, 0}}, 0, "round the upper tip of the pinch"},
        {&pinch, {{0, 8}, {24, 24}}, 2, "through the lower tip"},
        {&crack, {{24, -4}, {24, 12}}, 2, "along the crack between ◢'s right side and a full tile"},
        {&notCrack, {{16, -4}, {16, 12}}, 0, "along a full tile's face beside ◢'s cut-off side"},
    };
    for (const auto& c : cases) {
        const Verdicts v = judge(*c.map, c.pts);
        if (c.invariant == 0) {
            EXPECT_EQ(v.exact, 0u) << c.why << ": " << v.what;
            EXPECT_EQ(v.tolerant, 0u) << c.why << ": " << v.what;
        } else {
            EXPECT_TRUE(v.exact & (1u << c.invariant)) << c.why << ": " << v.what;
            EXPECT_TRUE(v.tolerant & (1u << c.invariant)) << c.why << ": " << v.what;
        }
    }
    // A segment a few ulps into the face: only the exact checker sees it (the other allows 1e-3 px).
    const float in = std::nextafter(20.0f, 30.0f);
    EXPECT_EQ(judge(lone, {{0, 2 * in}, {2 * in, 0}}).exact, 1u << 2);
    EXPECT_EQ(judge(lone, {{0, 2 * in}, {2 * in, 0}}).tolerant, 0u);
    EXPECT_EQ(judge(lone, {{0, 40}, {40, 0}}).exact, 0u);
}

namespace {

// A diamond of four slopes (/\ over 7r) and a pyramid (/\ over /##\), 8 px tiles.
const char* kSlopeObstacles = "................\n"
                              "................\n"
                              "..../\\..........\n"
                              "....7r..../\\....\n"
                              "........./##\\...\n"
                              "................\n"
                              "................\n"
                              "................\n";

// End B under both obstacles, up the right side, and back the same way (points, px).
const std::vector<Vec2<float>> kRoundTrip = {{4, 52},  {60, 52},  {124, 52}, {124, 4}, {84, 4},
                                             {124, 4}, {124, 52}, {60, 52},  {4, 52}};

} // namespace

TEST(SlopeWrap, TraceRoundTripAroundSlopeObstaclesEndsStraight) {
    const TileMap map = mapOf(kSlopeObstacles);
    ASSERT_EQ(map.slopeCount(), 8);
    // In process, every state judged by the exact checker.
    for (float speed : {1.0f, 7.0f, 1000.0f}) {
        bool blocked = false;
        EXPECT_EQ(traceChecked(map, {4, 4}, kRoundTrip, speed, &blocked), "") << speed << " px/frame";
        EXPECT_FALSE(blocked) << speed << " px/frame";
    }
    // And `umirope trace`, which reads the ASCII slopes: the last frame's rope is straight, and on
    // the way the rope did wrap the slopes.
    const std::string mapFile = tempFilePath("umirope_slopes_", ".txt"),
                      pathFile = tempFilePath("umirope_slopes_", ".path");
    {
        std::ofstream m(mapFile), p(pathFile);
        m << kSlopeObstacles;
        for (auto v : kRoundTrip) p << v.x << ' ' << v.y << '\n';
    }
    for (const char* speed : {"1", "7", "1000"}) {
        const CliRun r =
            runUmirope("trace --map '" + mapFile + "' --anchor 4,4 --path-file '" + pathFile + "' --speed " + speed);
        ASSERT_EQ(r.code, 0) << r.err;
        std::size_t most = 0, last = 0;
        std::istringstream lines(r.out);
        for (std::string line; std::getline(lines, line);) {
            const auto j = nlohmann::json::parse(line);
            last = j["points"].size();
            most = std::max(most, last);
        }
        EXPECT_EQ(last, 2u) << "the rope ends with " << (last - 2) << " bends at " << speed << " px/frame";
        // (At 1000 px/frame the whole path is one frame: only its end is printed.)
        if (std::string(speed) != "1000") {
            EXPECT_GE(most, 4u) << "the rope never wrapped the slopes at " << speed;
        }
    }
    std::remove(mapFile.c_str());
    std::remove(pathFile.c_str());
}
