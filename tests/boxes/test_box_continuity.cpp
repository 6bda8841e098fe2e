// Issue 32's moving-platform scenes (../shared/cases/platforms/, copied into tests), each at
// 0.01, 1, 3, 40 and 1,000 px/frame where the scene allows, float and Q16.16, every frame judged
// by the exact GMP checker (exact_check.hpp) and by the continuity judge
// (continuity_judge.hpp): the line's way round every solid changes only as the motion carries
// it. The judge's own tests come first: its event rules against the plain geometry of paths
// the motion does not touch, and the existing moving-box scenes, which it must pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "checkers/continuity_judge.hpp"
#include "checkers/exact_check.hpp"
#include "support/cli_run.hpp"
#include "umirope/umirope.hpp"
#include "umirope_game/level.hpp"

using namespace umirope;
using continuity::Observation;
using continuity::Puncture;
using continuity::QPoint;

namespace {

// ---------------------------------------------------------------------------------------------
// The judge against geometry

// Orientation of c about a-b, exactly.
int orient(const QPoint& a, const QPoint& b, const QPoint& c) {
    return sgn((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}
// Whether the closed segments a-b and c-d meet (collinear overlaps count).
bool segmentsMeet(const QPoint& a, const QPoint& b, const QPoint& c, const QPoint& d) {
    const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    const auto on = [](const QPoint& p, const QPoint& q, const QPoint& r) {
        return orient(p, q, r) == 0 && std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) &&
               std::min(p.y, q.y) <= r.y && r.y <= std::max(p.y, q.y);
    };
    return on(a, b, c) || on(a, b, d) || on(c, d, a) || on(c, d, b);
}

// A random rational in [lo, hi] with an odd denominator mixed in (off the dyadic grid).
mpq_class randomQ(std::mt19937& rng, int lo, int hi) {
    std::uniform_int_distribution<int> d(lo * 997, hi * 997);
    mpq_class q(d(rng), 997);
    q.canonicalize();
    return q;
}

// An empty map: the judge's solids are the punctures the test gives as boxes.
const TileMap& emptyMap() {
    static const TileMap m = TileMap::create(4, 4, 8).value();
    return m;
}

Observation observation(std::vector<QPoint> line, std::vector<Puncture> boxes) {
    Observation o;
    o.alive = true;
    o.line = std::move(line);
    o.boxes = std::move(boxes);
    return o;
}

} // namespace

TEST(ContinuityJudge, APunctureCrossingAnotherRayConjugatesItsLetter) {
    // Solid 0 still at (0.3, 0); solid 1 passes right over it, through 0's ray (y down: above is
    // smaller y). A line high above crosses both rays: 1 then 0 before, 0 then 1 after.
    const continuity::Judge j(emptyMap());
    const QPoint i{mpq_class(3, 10), 0};
    const QPoint from{mpq_class(-11, 10), mpq_class(-41, 20)}, to{mpq_class(12, 10), mpq_class(-207, 100)};
    const std::vector<QPoint> high{{-3, -5}, {3, -5}}, low{{-3, -1}, {3, -1}};
    for (const auto& line : {high, low}) {
        const Observation before = observation(line, {{0, i}, {1, from}});
        const Observation after = observation(line, {{0, i}, {1, to}});
        EXPECT_EQ(j.compare(before, after), "");
    }
    std::string problem;
    EXPECT_EQ(j.word(high, {{0, i}, {1, from}}, problem), (continuity::Word{2, 1}));
    EXPECT_EQ(j.word(high, {{0, i}, {1, to}}, problem), (continuity::Word{1, 2}));
    // A line that the motion does change, judged as if it had not moved: flagged.
    EXPECT_NE(j.compare(observation({{0, -3}, {0, 3}}, {{1, from}}), observation({{0, -3}, {0, 3}}, {{1, to}})), "");
    EXPECT_EQ(problem, "");
}

TEST(ContinuityJudge, EventRulesAgreeWithTheGeometryOfUntouchedPaths) {
    // Random punctures, some moving straight, an end moving straight; a random path that no
    // moving puncture's track meets keeps its place under the motion (the isotopy can be taken
    // near the tracks), so its word after, from the geometry, must be the word before carried by
    // the judge's events. B's own motion extends the path by the segment it travels.
    std::mt19937 rng(32);
    int judged = 0, changed = 0;
    for (int trial = 0; trial < 3000 && judged < 600; ++trial) {
        const int n = 2 + static_cast<int>(rng() % 4), moving = 1 + static_cast<int>(rng() % 2);
        std::vector<Puncture> before, after;
        for (int k = 0; k < n; ++k) {
            const QPoint p{randomQ(rng, -10, 10), randomQ(rng, -10, 10)};
            before.push_back({k, p});
            after.push_back({k, k < moving ? QPoint{randomQ(rng, -10, 10), randomQ(rng, -10, 10)} : p});
        }
        std::vector<QPoint> path;
        const int points = 2 + static_cast<int>(rng() % 4);
        for (int k = 0; k < points; ++k) path.push_back({randomQ(rng, -12, 12), randomQ(rng, -12, 12)});
        const QPoint b1 = rng() % 2 ? path.back() : QPoint{randomQ(rng, -12, 12), randomQ(rng, -12, 12)};
        std::vector<QPoint> moved = path;
        moved.push_back(b1);
        bool clear = true;
        for (int k = 0; k < moving && clear; ++k) {
            for (std::size_t s = 0; s + 1 < moved.size() && clear; ++s)
                clear = !segmentsMeet(before[k].at, after[k].at, moved[s], moved[s + 1]);
        }
        for (int k = moving; k < n && clear; ++k)
            for (std::size_t s = 0; s + 1 < moved.size() && clear; ++s)
                clear = !segmentsMeet(before[k].at, before[k].at, moved[s], moved[s + 1]);
        for (int k = 0; k < moving && clear; ++k)
            for (int m = k + 1; m < moving && clear; ++m)
                clear = !segmentsMeet(before[k].at, after[k].at, before[m].at, after[m].at);
        if (!clear) continue;
        const continuity::Judge j(emptyMap());
        std::string problem;
        const auto w0 = j.word(path, before, problem), w1 = j.word(moved, after, problem);
        if (!problem.empty()) continue; // a degenerate draw: never on these odd denominators
        ++judged;
        changed += w0 != w1 ? 1 : 0;
        ASSERT_EQ(j.compare(observation(path, before), observation(moved, after)), "") << "trial " << trial;
    }
    EXPECT_GE(judged, 600);
    EXPECT_GT(changed, 100); // the events did change words: the rules were exercised
}

namespace {

// ---------------------------------------------------------------------------------------------
// Scenes

template <class T>
T num(float v) {
    return ScalarTraits<T>::fromFloat(v);
}
template <class T>
Vec2<T> at(float x, float y) {
    return {num<T>(x), num<T>(y)};
}
template <class T>
const char* scalarName() {
    return std::is_same_v<T, float> ? "float" : "Q16.16";
}

std::string asciiMap(int w, int h, int tx, int ty, char tile) {
    std::string m;
    for (int y = 0; y < h; ++y) {
        std::string row(static_cast<std::size_t>(w), '.');
        if (y == ty) row[static_cast<std::size_t>(tx)] = tile;
        m += row + "\n";
    }
    return m;
}

// A world, one rope and its boxes, judged after every motion by the GMP checker and the
// continuity judge; the first problem fails the test with the scene's name and frame.
template <class T>
struct Scene {
    using World = BasicWorld<T>;
    World w;
    RopeId rope{};
    std::vector<BoxId> boxes;
    std::optional<continuity::LineJudge<T, std::deque<Bend<T>>>> judge;
    std::string name;
    int frame = 0;

    Scene(TileMap map, std::string what, bool gravity = false)
        : w(World::create(gravity ? WorldDef<T>{} : WorldDef<T>{at<T>(0, 0)}, std::move(map)).value()),
          name(std::string(scalarName<T>()) + ", " + std::move(what)) {}
    void lockedRope(Vec2<float> a, Vec2<float> b, float length, bool lockedB = true) {
        RopeDef<T> d;
        d.endA = at<T>(a.x, a.y);
        d.endB = at<T>(b.x, b.y);
        d.length = num<T>(length);
        d.kindA = EndKind::Hooked;
        d.kindB = lockedB ? EndKind::Hooked : EndKind::Free;
        rope = w.createRope(d).value();
    }
    BoxId box(Vec2<float> lo, Vec2<float> size) {
        boxes.push_back(w.createBox(BoxDef<T>{at<T>(lo.x, lo.y), at<T>(size.x, size.y)}).value());
        if (judge) judge->track(boxes.back());
        return boxes.back();
    }
    void watch() { judge.emplace(w, rope, boxes); }
    bool cut() const { return !w.contains(rope); }
    // Judges the state now against the last; false (and the test fails) on a problem.
    bool judged(const char* after) {
        if (cut()) return true;
        const auto v = exact::checkRope(*w.map(), w.boxes(), w.rope(rope));
        EXPECT_TRUE(v.empty()) << name << ", " << after << " " << frame << ": " << exact::describe(v) << " rope "
                               << exact::ropeText(w.rope(rope)) << " boxes " << exact::boxesText(w.boxes());
        const std::string c = judge->check();
        EXPECT_EQ(c, "") << name << ", " << after << " " << frame;
        return v.empty() && c.empty();
    }
    bool move(BoxId b, Vec2<T> to) {
        EXPECT_TRUE(w.moveBox(b, to)) << name;
        return true;
    }
    // One frame: the world steps, then both judges look.
    bool step() {
        w.step();
        ++frame;
        return judged("frame");
    }
    std::string line() const {
        if (cut()) return "(cut)";
        return exact::ropeText(w.rope(rope));
    }
    std::vector<Vec2<T>> points() const {
        std::vector<Vec2<T>> p;
        if (!cut()) w.rope(rope).points(p);
        return p;
    }
};

template <class T>
void trailingFace(float speed, Vec2<float> hook, Vec2<float> end, bool endIsA, const char* what) {
    // A locked end on a 24x8 box's left face; the box moves right, away from it, each frame.
    Scene<T> s(TileMap::create(400, 40, 8).value(), std::string(what) + " at " + std::to_string(speed) + " px/frame",
               true);
    s.lockedRope(endIsA ? end : hook, endIsA ? hook : end, 70, !endIsA);
    s.box({end.x, 64}, {24, 8});
    s.watch();
    const int frames = speed >= 40 ? 2 : 12;
    Vec2<T> want = at<T>(end.x, end.y), lo = at<T>(end.x, 64);
    for (int f = 0; f < frames; ++f) {
        lo.x = lo.x + num<T>(speed);
        want.x = lo.x;
        s.move(s.boxes[0], lo);
        if (!s.step()) return;
        ASSERT_FALSE(s.cut()) << s.name << ": cut on frame " << s.frame << ", want the end carried";
        const auto& r = s.w.rope(s.rope);
        EXPECT_EQ(endIsA ? r.endA().position : r.endB().position, want)
            << s.name << ", frame " << s.frame << ": the end left the face; rope " << s.line();
    }
}

} // namespace

TEST(BoxContinuity, ALockedEndOnTheTrailingFaceIsCarried) {
    for (const float v : {0.01f, 1.0f, 3.0f, 40.0f, 1000.0f}) {
        trailingFace<float>(v, {120, 100}, {157, 68}, true, "end A (157, 68), other end free");
        trailingFace<float>(v, {160, 8}, {160, 68.5f}, false, "end B (160, 68.5), hook (160, 8)");
        trailingFace<float>(v, {150, 8}, {160, 68.5f}, false, "end B (160, 68.5), hook (150, 8)");
        trailingFace<Fixed>(v, {120, 100}, {157, 68}, true, "end A (157, 68), other end free");
        trailingFace<Fixed>(v, {160, 8}, {160, 68.5f}, false, "end B (160, 68.5), hook (160, 8)");
        trailingFace<Fixed>(v, {150, 8}, {160, 68.5f}, false, "end B (160, 68.5), hook (150, 8)");
    }
}

namespace {

template <class T>
void sideFace(float speed, float dir) {
    // End B locked on a 24x40 box's left face at (160, 84); the box moves straight up or down,
    // along that face: the end rides the face, at the same height on it, every frame.
    Scene<T> s(TileMap::create(60, 60, 8).value(),
               std::string(dir < 0 ? "up" : "down") + " at " + std::to_string(speed) + " px/frame");
    s.lockedRope({100, 200}, {160, 84}, 140);
    s.box({160, 64}, {24, 40});
    s.watch();
    const int frames = speed >= 40 ? 2 : 12;
    Vec2<T> want = at<T>(160, 84), lo = at<T>(160, 64);
    const T dy = num<T>(dir * speed);
    for (int f = 0; f < frames; ++f) {
        lo.y = lo.y + dy;
        want.y = want.y + dy;
        s.move(s.boxes[0], lo);
        if (!s.step()) return;
        ASSERT_FALSE(s.cut()) << s.name << ": cut on frame " << s.frame;
        // On the face exactly; at the height carried, to the scalar's rounding of each move.
        const Vec2<T> end = s.w.rope(s.rope).endB().position;
        EXPECT_EQ(end.x, lo.x) << s.name << ", frame " << s.frame << ": off the face: " << s.line();
        EXPECT_NEAR(ScalarTraits<T>::toFloat(end.y), ScalarTraits<T>::toFloat(want.y), 1.0 / 64)
            << s.name << ", frame " << s.frame << ": " << s.line();
    }
}

} // namespace

TEST(BoxContinuity, ALockedEndOnASideFaceRidesTheBoxAlongIt) {
    for (const float v : {0.01f, 1.0f, 3.0f, 40.0f, 1000.0f})
        for (const float dir : {-1.0f, 1.0f}) {
            sideFace<float>(v, dir);
            sideFace<Fixed>(v, dir);
        }
}

namespace {

template <class T>
void faceThroughTile(float speed, char tile) {
    // The line lies along a 32x48 box's left face (bends on its two left corners); the box
    // moves left through a small tile (10, 15) = [80, 88] x [120, 128] within the face's height.
    // The line is caught between face and tile: cut once the face reaches x = 88, never carried
    // through to the tile's far side.
    Scene<T> s(TileMap::fromAscii(asciiMap(48, 40, 10, 15, tile)).value(),
               std::string("tile '") + tile + "' at " + std::to_string(speed) + " px/frame");
    s.lockedRope({200, 40}, {200, 240}, 200);
    s.box({210, 100}, {32, 48});
    s.watch();
    const float start = speed < 1 ? 88.5f : 150.0f; // where the face catches the line
    s.move(s.boxes[0], at<T>(start, 100));
    if (!s.step()) return;
    ASSERT_FALSE(s.cut()) << s.name;
    ASSERT_EQ(s.w.rope(s.rope).bends().size(), 2u) << s.name << ": " << s.line();
    T x = num<T>(start);
    const T stop = num<T>(-40), v = num<T>(speed), tileRight = num<T>(88);
    while (x > stop && !s.cut()) {
        const T was = x;
        x = std::max(stop, x - v);
        s.move(s.boxes[0], Vec2<T>{x, num<T>(100)});
        if (!s.step()) return;
        if (s.cut()) {
            EXPECT_LE(x, tileRight) << s.name << ": cut before the face reached the tile";
            EXPECT_GT(was, tileRight) << s.name;
        }
    }
    EXPECT_TRUE(s.cut()) << s.name << ": the line passed through the tile: " << s.line();
}

} // namespace

TEST(BoxContinuity, ALineOnALeadingFaceIsCutAtATileNeverCarriedThrough) {
    for (const float v : {0.01f, 1.0f, 3.0f, 16.0f, 30.0f, 40.0f, 50.0f, 110.0f, 1000.0f})
        for (const char tile : {'#', 'r'}) {
            faceThroughTile<float>(v, tile);
            faceThroughTile<Fixed>(v, tile);
        }
}

namespace {

template <class T>
void releaseUnderLedge(float speed, char tile) {
    // A 32x16 box lifts a taut line over its top corners, then falls at a constant speed through
    // a one-tile ledge (24, 15) = [192, 200] x [120, 128] under the line. The line slips off the
    // box as it passes below and ends straight: nothing holds it, nothing traps it.
    Scene<T> s(TileMap::fromAscii(asciiMap(48, 40, 24, 15, tile)).value(),
               std::string("ledge '") + tile + "' at " + std::to_string(speed) + " px/frame");
    s.lockedRope({364, 104}, {24, 117}, 341);
    s.box({176, 130}, {32, 16});
    s.watch();
    s.move(s.boxes[0], at<T>(176, -12));
    if (!s.step()) return;
    ASSERT_EQ(s.w.rope(s.rope).bends().size(), 2u) << s.name << ": the lift, " << s.line();
    T y = num<T>(-12);
    const T bottom = num<T>(196), v = num<T>(speed);
    while (y < bottom) {
        y = std::min(bottom, y + v);
        s.move(s.boxes[0], Vec2<T>{num<T>(176), y});
        if (!s.step()) return;
        ASSERT_FALSE(s.cut()) << s.name << ": cut on frame " << s.frame << ", box at y " << ScalarTraits<T>::toFloat(y)
                              << "; nothing traps the line";
    }
    EXPECT_EQ(s.points().size(), 2u) << s.name << ": not straight: " << s.line();
}

} // namespace

TEST(BoxContinuity, ALineReleasedOffAFallingBoxStaysAboveTheLedge) {
    // 0.01 px/frame would take 20,000 frames: the slowest speed here is 1 px/frame.
    for (const float v : {1.0f, 3.0f, 30.0f, 35.0f, 37.0f, 40.0f, 45.0f, 70.0f, 100.0f, 208.0f, 1000.0f})
        for (const char tile : {'#', 'r'}) {
            releaseUnderLedge<float>(v, tile);
            releaseUnderLedge<Fixed>(v, tile);
        }
}

namespace {

template <class T>
void hookBelowCorner(float dy) {
    // A lure (end A, locked) hooked on a 16x34 lift's right face 20 px below its top-right
    // corner; the line runs up the face and over the top to end B. The lift moves down dy px in
    // one frame: the hook is carried down with the face.
    Scene<T> s(TileMap::create(60, 40, 8).value(), "lift down " + std::to_string(dy) + " px");
    s.box({350, 96}, {16, 34});
    s.lockedRope({366, 116}, {366, 60}, 160);
    s.watch();
    ASSERT_TRUE(s.w.driveEnd(s.rope, RopeEnd::B, at<T>(215, 97))) << s.name;
    if (!s.judged("driveEnd")) return;
    ASSERT_GE(s.w.rope(s.rope).bends().size(), 2u) << s.name << ": " << s.line();
    s.move(s.boxes[0], at<T>(350, 96) + Vec2<T>{num<T>(0), num<T>(dy)});
    if (!s.step()) return;
    ASSERT_FALSE(s.cut()) << s.name << ": cut, want the hook carried";
    EXPECT_EQ(s.w.rope(s.rope).endA().position, (at<T>(366, 116) + Vec2<T>{num<T>(0), num<T>(dy)}))
        << s.name << ": " << s.line();
}

} // namespace

TEST(BoxContinuity, AHookBelowALiftsCornerIsCarriedDown) {
    for (const float dy : {0.01f, 1.0f, 3.0f, 10.0f, 19.5f, 20.0f, 25.0f, 40.0f, 60.0f, 1000.0f}) {
        hookBelowCorner<float>(dy);
        hookBelowCorner<Fixed>(dy);
    }
}

namespace {

// A 24x8 box flies up through a taut line from (130, 171) to (229.5, 32) in `steps` equal
// frames; the tile (a slope '/' at (26, 5), or '#' at (26, 4)) lies in the wedge between the
// line's legs to the box's top corners. Returns the final line (empty: cut).
template <class T>
std::vector<Vec2<T>> flyOverWedge(char tile, int steps) {
    Scene<T> s(TileMap::fromAscii(asciiMap(48, 40, 26, tile == '#' ? 4 : 5, tile)).value(),
               std::string("tile '") + tile + "', " + std::to_string(steps) + " step(s)");
    s.lockedRope({374.5f, 100}, {129, 86}, 246.4f);
    s.box({130, 171}, {24, 8});
    s.watch();
    for (int i = 1; i <= steps; ++i) {
        const float t = float(i) / float(steps);
        s.move(s.boxes[0], at<T>(130 + t * (229.5f - 130), 171 + t * (32 - 171)));
        if (!s.step()) return {};
        EXPECT_FALSE(s.cut()) << s.name << ": cut on frame " << i;
        if (s.cut()) return {};
    }
    return s.points();
}

template <class T>
void overWedge(char tile) {
    const auto one = flyOverWedge<T>(tile, 1), fine = flyOverWedge<T>(tile, 64);
    EXPECT_FALSE(fine.empty()) << scalarName<T>() << " '" << tile << "': the 64-step reference";
    EXPECT_EQ(one, fine) << scalarName<T>() << " '" << tile << "': one frame and 64 end on different lines";
}

} // namespace

TEST(BoxContinuity, ABoxFlyingUpThroughALineSweepsTheWedgeUnderItsTop) {
    // The flight is one fixed motion; its speed is what one frame or 64 give.
    for (const char tile : {'/', '#'}) {
        overWedge<float>(tile);
        overWedge<Fixed>(tile);
    }
}

namespace {

template <class T>
void boxesMeet(float v) {
    // Two 20x40 boxes close on a taut vertical line (x = 200) from both sides at one height,
    // until both stand at x = 190. The line is pinched between them: cut, never passed through.
    Scene<T> s(TileMap::create(64, 40, 8).value(), "boxes meet at " + std::to_string(v) + " px/frame");
    s.lockedRope({200, 40}, {200, 240}, 200);
    // At 0.01 px/frame they start 1 px short of the line, so that they meet in 100 frames.
    const float l0 = v < 1 ? 179.0f : 120.0f, r0 = v < 1 ? 201.0f : 260.0f;
    const BoxId L = s.box({l0, 120}, {20, 40}), R = s.box({r0, 120}, {20, 40});
    s.watch();
    T xl = num<T>(l0), xr = num<T>(r0);
    const T meet = num<T>(190), step = num<T>(v);
    while (!s.cut() && !(xl == meet && xr == meet)) {
        xl = std::min(xl + step, meet);
        xr = std::max(xr - step, meet);
        s.move(L, Vec2<T>{xl, num<T>(120)});
        s.move(R, Vec2<T>{xr, num<T>(120)});
        if (!s.step()) return;
    }
    EXPECT_TRUE(s.cut()) << s.name << ": a box passed through the line: " << s.line();
}

} // namespace

TEST(BoxContinuity, TwoBoxesClosingOnALineCutIt) {
    for (const float v : {0.01f, 1.0f, 3.0f, 25.0f, 40.0f, 100.0f, 1000.0f}) {
        boxesMeet<float>(v);
        boxesMeet<Fixed>(v);
    }
}

namespace {

template <class T>
void destroyBox(float v) {
    // A 20x20 box sweeps through a taut line and wraps it over two corners; the game destroys
    // the box: the line lets go of the corners that are gone and ends straight.
    Scene<T> s(TileMap::create(64, 40, 8).value(), "wrapped at " + std::to_string(v) + " px/frame");
    s.lockedRope({200, 40}, {200, 140}, 100);
    s.box({230, 80}, {20, 20});
    s.watch();
    T x = num<T>(230);
    const T stop = num<T>(150);
    while (x > stop) {
        x = std::max(stop, x - num<T>(v));
        s.move(s.boxes[0], Vec2<T>{x, num<T>(80)});
        if (!s.step()) return;
        ASSERT_FALSE(s.cut()) << s.name;
    }
    ASSERT_EQ(s.w.rope(s.rope).bends().size(), 2u) << s.name << ": " << s.line();
    ASSERT_TRUE(s.w.destroyBox(s.boxes[0])) << s.name;
    if (!s.judged("destroyBox")) return;
    for (int f = 0; f < 600; ++f)
        if (!s.step()) return;
    EXPECT_EQ(s.points().size(), 2u) << s.name << ": bends on corners that are gone: " << s.line();
}

} // namespace

TEST(BoxContinuity, ADestroyedBoxLetsGoOfTheLine) {
    // 0.01 px/frame would take 8,000 frames to wrap: the slowest here is 1 px/frame.
    for (const float v : {1.0f, 3.0f, 40.0f, 1000.0f}) {
        destroyBox<float>(v);
        destroyBox<Fixed>(v);
    }
}

TEST(BoxContinuity, Level6HookOnTheFerrysTrailingFaceDoesNotSnap) {
    // The game: wait 8 frames, cast down-right; the lure hooks the ferry's trailing (left) face
    // on frame 29 as the ferry moves away. Nothing near traps the line: no snap.
    const auto r = umirope::testing::runUmirope(
        "play levels/level6.txt --replay tests/data/level6_hook_trailing_face.replay --json", UMIROPE_SOURCE_DIR);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_GE(j["stats"]["hooks"].get<int>(), 1) << r.out;
    EXPECT_EQ(j["stats"]["snaps"].get<int>(), 0) << r.out;
}

TEST(ContinuityJudge, PassesLevel6sFerryReplays) {
    // The shipped wrap replay and the trailing-face one, every frame's line and ferry read back
    // from --trace-json (9 digits give back the floats): the judge finds nothing to flag.
    auto level = game::loadLevel(std::string(UMIROPE_SOURCE_DIR) + "/levels/level6.txt");
    ASSERT_TRUE(level.ok()) << level.error().message;
    const continuity::Judge judge(level.value().map);
    for (const char* replay : {"levels/level6.wrap.replay", "tests/data/level6_hook_trailing_face.replay"}) {
        const std::string out = umirope::testing::tempFilePath("umirope_continuity_", ".jsonl");
        const auto r = umirope::testing::runUmirope(
            std::string("play levels/level6.txt --replay ") + replay + " --trace-json " + out, UMIROPE_SOURCE_DIR);
        ASSERT_EQ(r.code, 0) << r.err;
        std::ifstream in(out);
        std::string text;
        Observation last;
        int judged = 0;
        while (std::getline(in, text)) {
            const auto f = nlohmann::json::parse(text);
            Observation now;
            for (const auto& p : f["rope"]) now.line.push_back(continuity::exact(Vec2<float>{p[0], p[1]}));
            now.alive = !now.line.empty();
            for (const auto& b : f["platforms"]) {
                const float x = b[0], y = b[1], w = b[2], h = b[3];
                now.boxes.push_back(judge.boxPuncture(static_cast<int>(now.boxes.size()),
                                                      continuity::exact(Vec2<float>{x, y}),
                                                      continuity::exact(Vec2<float>{x + w, y + h})));
            }
            if (last.alive && now.alive) {
                ++judged;
                ASSERT_EQ(judge.compare(last, now), "") << replay << ", frame " << f["frame"];
            }
            last = std::move(now);
        }
        std::remove(out.c_str());
        EXPECT_GE(judged, 15) << replay; // the trailing-face line snaps on frame 30 today
        std::printf("[ level6 continuity ] %s: %d frame pairs judged\n", replay, judged);
    }
}

// ---------------------------------------------------------------------------------------------
// The judge on legitimate motion: the scenes of test_moving_box.cpp, float and Q16.16

namespace {

template <class T>
void sweepIntoHangingLine(float speed) {
    Scene<T> s(TileMap::create(200, 64).value(), "sweep at " + std::to_string(speed) + " px/frame", true);
    s.lockedRope({256, 64}, {256, 264}, 200, false);
    const float frames = std::ceil(80.0f / speed);
    s.box({280.0f - speed * frames, 150}, {32, 24});
    s.watch();
    for (int f = 0; f < 400 && s.w.box(s.boxes[0]).value().lo.x < num<T>(280); ++f) {
        const Vec2<T> lo = s.w.box(s.boxes[0]).value().lo;
        s.move(s.boxes[0], Vec2<T>{lo.x + num<T>(speed), lo.y});
        if (!s.step()) return;
        ASSERT_FALSE(s.cut()) << s.name;
    }
    EXPECT_GE(s.w.rope(s.rope).bends().size(), 1u) << s.name; // the judge saw a wrap
    for (int f = 0; f < 120; ++f)                             // the free end swings under the box
        if (!s.step()) return;
}

template <class T>
void unwrapMovingBack(float speed) {
    Scene<T> s(TileMap::create(200, 64).value(), "back at " + std::to_string(speed) + " px/frame", true);
    s.lockedRope({256, 64}, {256, 264}, 200, true);
    s.box({200, 150}, {32, 24});
    s.watch();
    s.move(s.boxes[0], at<T>(300, 150));
    if (!s.step()) return;
    for (int f = 0; f < 300 && s.w.box(s.boxes[0]).value().lo.x > num<T>(100); ++f) {
        const Vec2<T> lo = s.w.box(s.boxes[0]).value().lo;
        s.move(s.boxes[0], Vec2<T>{lo.x - num<T>(speed), lo.y});
        if (!s.step()) return;
        ASSERT_FALSE(s.cut()) << s.name;
    }
    EXPECT_EQ(s.points().size(), 2u) << s.name;
}

template <class T>
void carriedAndRiding() {
    // A bend riding a corner up and right; a box carrying the line into a wall (cut, the frames
    // before judged); a free end resting on a rising box's top.
    {
        Scene<T> s(TileMap::create(200, 64).value(), "bend rides", true);
        s.lockedRope({256, 64}, {256, 264}, 200, false);
        s.box({200, 150}, {32, 24});
        s.watch();
        s.move(s.boxes[0], at<T>(280, 150));
        if (!s.step()) return;
        for (int f = 1; f <= 20; ++f) {
            const Vec2<T> lo = s.w.box(s.boxes[0]).value().lo;
            s.move(s.boxes[0], Vec2<T>{lo.x + num<T>(1), lo.y - num<T>(2)});
            if (!s.step()) return;
        }
    }
    {
        TileMap m = TileMap::create(64, 64).value();
        for (int cy = 0; cy < 64; ++cy) m.setSolid(40, cy, true);
        Scene<T> s(std::move(m), "into a wall", true);
        s.lockedRope({300, 40}, {300, 240}, 200, false);
        s.box({250, 120}, {40, 16});
        s.watch();
        for (int f = 0; f < 40 && !s.cut(); ++f) {
            const Vec2<T> lo = s.w.box(s.boxes[0]).value().lo;
            s.move(s.boxes[0], Vec2<T>{lo.x + num<T>(4), lo.y});
            if (!s.step()) return;
        }
        EXPECT_TRUE(s.cut()) << s.name;
    }
    {
        Scene<T> s(TileMap::create(64, 64).value(), "free end on top", true);
        s.box({100, 200}, {64, 16});
        RopeDef<T> d;
        d.endA = at<T>(120, 40);
        d.endB = at<T>(120, 199);
        d.length = num<T>(400);
        d.mode = RopeMode::Rope;
        d.kindA = EndKind::Hooked;
        s.rope = s.w.createRope(d).value();
        s.watch();
        for (int f = 0; f < 30; ++f)
            if (!s.step()) return;
        for (int f = 0; f < 20; ++f) {
            const Vec2<T> lo = s.w.box(s.boxes[0]).value().lo;
            s.move(s.boxes[0], Vec2<T>{lo.x + num<T>(1.5f), lo.y - num<T>(1)});
            if (!s.step()) return;
        }
    }
}

} // namespace

TEST(ContinuityJudge, PassesTheMovingBoxScenes) {
    // The scenes with a free end hanging under gravity ran in float only until Q16.16 measured
    // segments over 181 px without overflow (FixedRope.HangsWithinItsLength).
    for (const float v : {1.0f, 3.0f, 7.5f, 40.0f, 333.0f, 1000.0f}) {
        sweepIntoHangingLine<float>(v);
        sweepIntoHangingLine<Fixed>(v);
    }
    for (const float v : {1.0f, 6.0f, 90.0f, 1000.0f}) {
        unwrapMovingBack<float>(v);
        unwrapMovingBack<Fixed>(v);
    }
    carriedAndRiding<float>();
    carriedAndRiding<Fixed>();
}

namespace {

// ---------------------------------------------------------------------------------------------
// A box's corner meets the rope's own free end (found by the fair box stress)

// One of four views of a canonical scene in (0, 600) px: transposed, then mirrored in x, or not.
// These keep the canonical bottom face and its corners off the top face: a free end there would
// ride the box, not be pushed or left.
struct View {
    bool mirror = false, transpose = false;
    Vec2<float> point(Vec2<float> p) const {
        if (transpose) p = {p.y, p.x};
        if (mirror) p.x = 600 - p.x;
        return p;
    }
    Vec2<float> motion(Vec2<float> d) const {
        if (transpose) d = {d.y, d.x};
        if (mirror) d.x = -d.x;
        return d;
    }
    // The box with canonical top-left lo and size, as (top-left, size) in this view.
    std::pair<Vec2<float>, Vec2<float>> box(Vec2<float> lo, Vec2<float> size) const {
        const Vec2<float> a = point(lo), b = point(lo + size);
        return {{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::abs(b.x - a.x), std::abs(b.y - a.y)}};
    }
    std::string name() const {
        return std::string(transpose ? "transposed" : "as drawn") + (mirror ? ", mirrored" : "");
    }
};

constexpr View kViews[] = {{false, false}, {true, false}, {false, true}, {true, true}};

// A multiple of 1/64 px in [lo, hi]: exact in float and Q16.16, sums of a few stay exact.
float grid64(std::mt19937& rng, float lo, float hi) {
    std::uniform_int_distribution<int> d(static_cast<int>(lo * 64), static_cast<int>(hi * 64));
    return static_cast<float>(d(rng)) / 64;
}

// A locked end A, a free end B, bends between, slack: a rope that stays as the box leaves it.
// The boxes its bends rest on are made first.
template <class T>
void slackRope(Scene<T>& s, const View& v, Vec2<float> a, std::vector<Vec2<float>> bends, Vec2<float> b) {
    RopeDef<T> d;
    d.endA = at<T>(v.point(a).x, v.point(a).y);
    d.endB = at<T>(v.point(b).x, v.point(b).y);
    float length = 8;
    Vec2<float> last = a;
    for (const Vec2<float> p : bends) {
        d.bends.push_back(at<T>(v.point(p).x, v.point(p).y));
        length += std::hypot(p.x - last.x, p.y - last.y);
        last = p;
    }
    d.length = num<T>(length + std::hypot(b.x - last.x, b.y - last.y));
    d.mode = RopeMode::Rope; // slack: a rod would push the free end out to its length
    d.kindA = EndKind::Hooked;
    auto made = s.w.createRope(d);
    ASSERT_TRUE(made) << s.name << ": " << made.error().message;
    s.rope = made.value();
}

template <class T>
void endAtCorner(std::mt19937& rng, const View& v, float speed) {
    // Free end B rests at a box's bottom-right corner, the line running down-left from it to the
    // hook. The box moves left and down, steeper than the line: its corner sweeps into the line
    // from the end itself, and the line wraps the corner (it was cut: the corner's path starting
    // on the end was taken for no crossing).
    const Vec2<float> size{grid64(rng, 4, 40), grid64(rng, 4, 40)}, c{200 + size.x, 100 + size.y};
    const Vec2<float> a{c.x - grid64(rng, 20, 90), c.y + grid64(rng, 5, 60)};
    // The corner stays right of the hook: past it, the line would run straight again.
    const float slope = (a.y - c.y) / (c.x - a.x), dx = std::min(grid64(rng, 1.0f / 64, 1) * speed, (c.x - a.x) / 2);
    const Vec2<float> d{-dx, dx * slope * 2 + 1.0f / 64};
    Scene<T> s(TileMap::create(75, 75, 8).value(), v.name() + ", box " + std::to_string(size.x) + "x" +
                                                       std::to_string(size.y) + " moving (" + std::to_string(d.x) +
                                                       ", " + std::to_string(d.y) + ") px/frame");
    const auto [lo, sz] = v.box({200, 100}, size);
    s.box(lo, sz);
    slackRope(s, v, a, {}, c);
    s.watch();
    const Vec2<float> dv = v.motion(d);
    Vec2<T> at0 = s.w.box(s.boxes[0]).value().lo;
    at0 = {at0.x + num<T>(dv.x), at0.y + num<T>(dv.y)};
    s.move(s.boxes[0], at0);
    if (!s.step()) return;
    ASSERT_FALSE(s.cut()) << s.name << ": cut, want the line wrapped on the box's corner";
    // Next to the end, the line bends on the corner the end was left at (a steep, fast box may
    // bring its bottom face past the hook's height: the line then wraps its other corner too).
    const Box<T> now = s.w.box(s.boxes[0]).value();
    const Vec2<float> want = v.point(c + d);
    Vec2<T> corner = now.lo;
    for (const Vec2<T> k : {now.lo, now.hi, Vec2<T>{now.lo.x, now.hi.y}, Vec2<T>{now.hi.x, now.lo.y}})
        if (std::hypot(ScalarTraits<T>::toFloat(k.x) - want.x, ScalarTraits<T>::toFloat(k.y) - want.y) < 1) corner = k;
    const auto& bends = s.w.rope(s.rope).bends();
    ASSERT_FALSE(bends.empty()) << s.name << ": " << s.line();
    EXPECT_EQ(bends.back().point, corner) << s.name << ": " << s.line();
}

template <class T>
void endSlidesOffFace(std::mt19937& rng, const View& v, float speed) {
    // Free end B lies on a box's bottom face, e px from its bottom-left corner, the line wrapped
    // round that corner up to the hook. The box moves right past B (and down, pushing it, or
    // along the face): when the corner passes B the line lets go of it and runs straight (it was
    // left bent the wrong way round the corner, or wrapped again on it, and cut as unheld).
    const Vec2<float> size{grid64(rng, 4, 40), grid64(rng, 4, 40)}, c{200, 100 + size.y};
    const float e = grid64(rng, 1.0f / 64, std::min(size.x - 1, 8.0f));
    const Vec2<float> a{c.x - grid64(rng, 0, 10), c.y - size.y - grid64(rng, 10, 80)}, b{c.x + e, c.y};
    const float dx = std::max(grid64(rng, 0.25f, 1) * speed, 1.0f / 64);
    const Vec2<float> d{dx, std::uniform_int_distribution<int>(0, 2)(rng) == 0 ? 0.0f : grid64(rng, 0, 1) * dx};
    Scene<T> s(TileMap::create(75, 75, 8).value(), v.name() + ", box " + std::to_string(size.x) + "x" +
                                                       std::to_string(size.y) + ", end " + std::to_string(e) +
                                                       " px from the corner, moving (" + std::to_string(d.x) + ", " +
                                                       std::to_string(d.y) + ") px/frame");
    const auto [lo, sz] = v.box({200, 100}, size);
    s.box(lo, sz);
    slackRope(s, v, a, {c}, b);
    s.watch();
    const Vec2<float> dv = v.motion(d);
    for (float moved = 0; moved <= e && s.frame < 2000;) {
        const Vec2<T> was = s.w.box(s.boxes[0]).value().lo;
        s.move(s.boxes[0], {was.x + num<T>(dv.x), was.y + num<T>(dv.y)});
        if (!s.step()) return;
        ASSERT_FALSE(s.cut()) << s.name << ": cut on frame " << s.frame << ", want the line let go";
        moved += dx;
        if (moved <= e) continue;
        EXPECT_TRUE(s.w.rope(s.rope).bends().empty())
            << s.name << ", frame " << s.frame << ": the corner passed the end; " << s.line();
    }
}

template <class T>
void endAtCornerPushed(std::mt19937& rng, const View& v, float speed, bool bottomOut) {
    // Free end B rests at a box's bottom-left corner; the box moves left and down over it. Both
    // faces meet B at once: the one its segment leaves outward pushes it (the bottom face when
    // the line runs right-down, the left face when it runs left-up), so the line stays out of
    // the box (it was pushed by the left face whatever the line did, and cut).
    const Vec2<float> size{grid64(rng, 4, 40), grid64(rng, 4, 40)}, c{200, 100 + size.y};
    const Vec2<float> off{grid64(rng, 5, 90), grid64(rng, 5, 90)};
    const Vec2<float> a = bottomOut ? c + off : c - off;
    const Vec2<float> d{-std::max(grid64(rng, 0, 1) * speed, 1.0f / 64),
                        std::max(grid64(rng, 0, 1) * speed, 1.0f / 64)};
    Scene<T> s(TileMap::create(75, 75, 8).value(), v.name() + ", box " + std::to_string(size.x) + "x" +
                                                       std::to_string(size.y) + ", line " +
                                                       (bottomOut ? "right-down" : "left-up") + ", moving (" +
                                                       std::to_string(d.x) + ", " + std::to_string(d.y) + ") px/frame");
    const auto [lo, sz] = v.box({200, 100}, size);
    s.box(lo, sz);
    slackRope(s, v, a, {}, c);
    s.watch();
    const Vec2<float> dv = v.motion(d);
    const Vec2<T> was = s.w.box(s.boxes[0]).value().lo;
    s.move(s.boxes[0], {was.x + num<T>(dv.x), was.y + num<T>(dv.y)});
    s.w.stepBoxes();
    if (!s.judged("box step")) return;
    ASSERT_FALSE(s.cut()) << s.name << ": cut, want the end pushed out";
    const Box<T> now = s.w.box(s.boxes[0]).value();
    const Vec2<T> end = s.w.rope(s.rope).endB().position, start = at<T>(v.point(c).x, v.point(c).y);
    if (bottomOut) {
        EXPECT_EQ(end, (Vec2<T>{start.x, now.hi.y})) << s.name << ": want it on the bottom face; " << s.line();
    } else {
        const T face = v.mirror ? now.hi.x : now.lo.x;
        EXPECT_EQ(end, (Vec2<T>{face, start.y})) << s.name << ": want it on the side face; " << s.line();
    }
}

template <class T>
void faceOntoTileFace(const View& v, float speed) {
    // The line runs from hook A up over a box's top-left corner and along the top of a tile
    // (144, 208)-(152, 216) to end B, both ends locked. The box rises 3 px: its top comes onto
    // the tile's top line, and the line, lifted off the tile, lies over both its top corners. (The
    // stress scenes where this order once went wrong are test_box_cut_snapshots.cpp's.)
    TileMap map = TileMap::create(75, 75, 8).value();
    const auto [tlo, tsz] = v.box({144, 208}, {8, 8});
    map.setSolid(static_cast<int>(tlo.x) / 8, static_cast<int>(tlo.y) / 8, true);
    Scene<T> s(std::move(map), v.name() + " at " + std::to_string(speed) + " px/frame");
    const auto [lo, sz] = v.box({109, 208.25f}, {15, 25});
    s.box(lo, sz);
    RopeDef<T> d;
    auto p = [&](float x, float y) { return at<T>(v.point({x, y}).x, v.point({x, y}).y); };
    d.endA = p(106, 209.125f);
    d.endB = p(176.75f, 208.375f); // below the box's top: the line from its corner runs into it
    d.bends = {p(109, 208.25f), p(144, 208), p(152, 208)};
    d.length = num<T>(80);
    d.kindA = d.kindB = EndKind::Hooked;
    auto made = s.w.createRope(d);
    ASSERT_TRUE(made) << s.name << ": " << made.error().message;
    s.rope = made.value();
    s.watch();
    const Vec2<float> up = v.motion({0, -speed});
    for (float risen = 0; risen < 3; risen += speed) {
        const Vec2<T> was = s.w.box(s.boxes[0]).value().lo;
        s.move(s.boxes[0], {was.x + num<T>(up.x), was.y + num<T>(up.y)});
        if (!s.step()) return;
        ASSERT_FALSE(s.cut()) << s.name << ": cut on frame " << s.frame << ", want the line lifted";
    }
    const Box<T> now = s.w.box(s.boxes[0]).value();
    const auto& bends = s.w.rope(s.rope).bends();
    ASSERT_EQ(bends.size(), 2u) << s.name << ": want the box's two top corners; " << s.line();
    const Vec2<T> corners[] = {now.lo, now.hi, {now.lo.x, now.hi.y}, {now.hi.x, now.lo.y}};
    for (const Bend<T>& b : bends)
        EXPECT_NE(std::find(std::begin(corners), std::end(corners), b.point), std::end(corners))
            << s.name << ": a bend off the box's corners; " << s.line();
}

template <class T>
void cornerMeetsEndSweep() {
    std::mt19937 rng(32);
    for (const float speed : {0.01f, 1.0f, 3.0f, 40.0f, 1000.0f})
        for (const View& v : kViews)
            for (int k = 0; k < 8; ++k) {
                endAtCorner<T>(rng, v, speed);
                endSlidesOffFace<T>(rng, v, speed);
                // Transposed, the canonical bottom-left corner is a top one: the end would ride.
                if (!v.transpose) endAtCornerPushed<T>(rng, v, speed, k % 2 == 0);
            }
}

} // namespace

TEST(BoxContinuity, ABoxFaceComingOntoATilesFaceLiftsTheLineOffIt) {
    for (const float v : {1.0f / 64, 1.0f, 3.0f, 40.0f})
        for (const View& view : kViews) {
            faceOntoTileFace<float>(view, v);
            faceOntoTileFace<Fixed>(view, v);
        }
}

TEST(BoxContinuity, ABoxCornerLeavingAFreeEndWrapsOrLetsGoOfTheLine) {
    cornerMeetsEndSweep<float>();
    cornerMeetsEndSweep<Fixed>();
}
