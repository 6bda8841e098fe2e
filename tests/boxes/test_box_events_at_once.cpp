// Issue 32, "Events at once": property tests where two events of one frame meet, each swept over
// seeds (support/seeds.hpp: UMIROPE_SEED=n reruns seed n, UMIROPE_VERBOSE=1 prints every failing
// case) at box speeds 0.01, 1, 3, 40 and 1,000 px/frame, float and Q16.16:
//   1. two boxes close on a line from both sides in the same frame (face to face, or offset so
//      that a corner of one passes a corner of the other);
//   2. a box's corner arrives near a tile corner in the frame the line wraps that corner;
//   3. a box passes the rope's own end (beside it, over it, with a corner's path exactly through
//      it or along the line), with and without a wall behind the end.
// Every frame is judged by the exact GMP checker and the continuity judge, as in
// test_box_continuity.cpp. Whether the rope may be cut is decided from the geometry alone, in
// GMP rationals on the stored coordinates: the final gap between the two solids that close on
// the line or on the end (a gap of zero, or an overlap, is a trap; any gap over zero is not).
// Every scene is built on the 2^-13 px grid inside (0, 2048) px, where float and Q16.16 hold
// each sum the scene makes exactly, so a path drawn through a point runs exactly through it; the
// ulp offsets are added afterwards, in the scalar. The long sweeps are BoxEventsAtOnceSlow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "checkers/continuity_judge.hpp"
#include "checkers/exact_check.hpp"
#include "support/exact_harness.hpp"
#include "support/seeds.hpp"
#include "umirope/umirope.hpp"
#include "umirope_tools/cave.hpp"

using namespace umirope;
using continuity::QPoint;
using umirope::testing::nudge;

namespace {

// ---------------------------------------------------------------------------------------------
// Exact geometry (GMP rationals), independent of the product

constexpr double kGrid = 1.0 / 8192; // every drawn coordinate is a multiple of this, px
constexpr double kSide = 2048;       // the map's side, px; coordinates stay inside (0, kSide)
constexpr int kTiles = 256;          // the map's side, tiles of 8 px

// The box speeds, px/frame: 0.01 on the grid.
constexpr double kSpeeds[] = {82 * kGrid, 1, 3, 40, 1000};
constexpr const char* kSpeedNames[] = {"0.01", "1", "3", "40", "1000"};
// Frames of motion at a speed: a slow box approaches over three frames, a fast one in one.
int motionFrames(double v) { return v >= 40 ? 1 : 3; }

double snap(double v) { return std::round(v / kGrid) * kGrid; }
double pick(Random& r, double lo, double hi) { return snap(r.uniform(lo, hi)); }

QPoint q(double x, double y) { return {mpq_class(x), mpq_class(y)}; }
template <class T>
mpq_class qOf(T v) {
    return continuity::exact(Vec2<T>{v, v}).x;
}
template <class T>
QPoint qOf(Vec2<T> v) {
    return continuity::exact(v);
}

using Poly = std::vector<QPoint>;

mpq_class cross(const QPoint& o, const QPoint& a, const QPoint& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
Poly rect(const QPoint& lo, const QPoint& hi) { return {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}; }
template <class T>
Poly rect(const Box<T>& b) {
    return rect(qOf(b.lo), qOf(b.hi));
}

// The convex hull (monotone chain), collinear points dropped.
Poly hull(Poly p) {
    std::sort(p.begin(), p.end(),
              [](const QPoint& a, const QPoint& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    p.erase(std::unique(p.begin(), p.end(), [](const QPoint& a, const QPoint& b) { return a.x == b.x && a.y == b.y; }),
            p.end());
    if (p.size() < 3) return p;
    Poly h(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && sgn(cross(h[k - 2], h[k - 1], p[i])) <= 0) --k;
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && sgn(cross(h[k - 2], h[k - 1], p[i])) <= 0) --k;
        h[k++] = p[i];
    }
    h.resize(k - 1);
    return h;
}

// Whether two closed convex sets (points, segments, polygons in order) meet: no separating
// axis among x, y and every edge's direction and normal (enough for degenerate ones too).
bool meets(const Poly& a, const Poly& b) {
    std::vector<QPoint> axes{{1, 0}, {0, 1}};
    for (const Poly* p : {&a, &b})
        for (std::size_t i = 0; i < p->size(); ++i) {
            const QPoint& s = (*p)[i];
            const QPoint& t = (*p)[(i + 1) % p->size()];
            if (s.x == t.x && s.y == t.y) continue;
            axes.push_back({t.x - s.x, t.y - s.y});
            axes.push_back({s.y - t.y, t.x - s.x});
        }
    for (const QPoint& ax : axes) {
        const auto range = [&](const Poly& p) {
            mpq_class lo = p[0].x * ax.x + p[0].y * ax.y, hi = lo;
            for (const QPoint& v : p) {
                const mpq_class d = v.x * ax.x + v.y * ax.y;
                lo = std::min(lo, d);
                hi = std::max(hi, d);
            }
            return std::pair{lo, hi};
        };
        const auto [alo, ahi] = range(a);
        const auto [blo, bhi] = range(b);
        if (ahi < blo || bhi < alo) return false;
    }
    return true;
}

// Whether the closed segment a-b meets the open box (lo, hi): the rule createBox applies.
bool segmentMeetsOpenBox(const QPoint& a, const QPoint& b, const QPoint& lo, const QPoint& hi) {
    mpq_class t0 = 0, t1 = 1;
    const mpq_class pa[2] = {a.x, a.y}, pb[2] = {b.x, b.y}, l[2] = {lo.x, lo.y}, h[2] = {hi.x, hi.y};
    for (int k = 0; k < 2; ++k) {
        const mpq_class d = pb[k] - pa[k];
        if (d == 0) {
            if (!(l[k] < pa[k] && pa[k] < h[k])) return false;
            continue;
        }
        mpq_class u = (l[k] - pa[k]) / d, v = (h[k] - pa[k]) / d;
        if (u > v) std::swap(u, v);
        t0 = std::max(t0, u);
        t1 = std::min(t1, v);
    }
    return t0 < t1;
}

// Two closed boxes' contact: apart (a gap over 0), touching at one corner point, touching along
// a segment of positive length, or overlapping interiors.
enum class Contact { Apart, Point, Segment, Overlap };
template <class T>
Contact contact(const Box<T>& a, const Box<T>& b) {
    const mpq_class dx = std::max(qOf(a.lo.x) - qOf(b.hi.x), qOf(b.lo.x) - qOf(a.hi.x));
    const mpq_class dy = std::max(qOf(a.lo.y) - qOf(b.hi.y), qOf(b.lo.y) - qOf(a.hi.y));
    if (dx > 0 || dy > 0) return Contact::Apart;
    if (dx < 0 && dy < 0) return Contact::Overlap;
    return dx == 0 && dy == 0 ? Contact::Point : Contact::Segment;
}
template <class T>
bool inClosed(const Box<T>& b, const QPoint& p) {
    return qOf(b.lo.x) <= p.x && p.x <= qOf(b.hi.x) && qOf(b.lo.y) <= p.y && p.y <= qOf(b.hi.y);
}

// ---------------------------------------------------------------------------------------------
// Scenes: drawn in double on the grid, mirrored and transposed exactly, held in T

// A reflection of the square map: x and y mirrored (v -> kSide - v) and swapped as told.
struct Mirror {
    bool flipX = false, flipY = false, swap = false;
    Vec2<double> operator()(Vec2<double> p) const {
        if (flipX) p.x = kSide - p.x;
        if (flipY) p.y = kSide - p.y;
        if (swap) std::swap(p.x, p.y);
        return p;
    }
    // The box [lo, lo + size] mirrored: its new top-left corner and size.
    std::pair<Vec2<double>, Vec2<double>> box(Vec2<double> lo, Vec2<double> size) const {
        const Vec2<double> a = (*this)(lo), b = (*this)({lo.x + size.x, lo.y + size.y});
        return {{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::abs(b.x - a.x), std::abs(b.y - a.y)}};
    }
    static Mirror draw(Random& r) { return {r.below(2) == 1, r.below(2) == 1, r.below(2) == 1}; }
};

TileMap emptyMap() { return TileMap::create(kTiles, kTiles, 8).value(); }

bool onMap(Vec2<double> p) { return p.x > 8 && p.x < kSide - 8 && p.y > 8 && p.y < kSide - 8; }

template <class T>
T held(double v) {
    return ScalarTraits<T>::fromFloat(static_cast<float>(v)); // exact: v is on the grid below 2048
}
template <class T>
Vec2<T> held(Vec2<double> v) {
    return {held<T>(v.x), held<T>(v.y)};
}
template <class T>
const char* scalarName() {
    return std::is_same_v<T, float> ? "float" : "Q16.16";
}
template <class T>
std::string text(T v) {
    char buf[48];
    if constexpr (std::is_same_v<T, float>)
        std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
    else
        std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(v.raw()) / 65536.0);
    return buf;
}
template <class T>
std::string text(Vec2<T> v) {
    return "(" + text(v.x) + ", " + text(v.y) + ")";
}

// A box's motion over the frames of a case: where it starts and where each frame sends it.
template <class T>
struct BoxPlan {
    Vec2<T> size{};
    Vec2<T> start{}; // top-left corner before the first frame, px
    Vec2<T> final{}; // after the last frame of motion, px
    std::vector<Vec2<T>> frames;
    Box<T> at(Vec2<T> lo) const { return {lo, {lo.x + size.x, lo.y + size.y}}; }
    std::string describe() const {
        return "box " + text(start) + " size " + text(size) + " -> " + text(final) + " in " +
               std::to_string(frames.size()) + " frame(s)";
    }
};

// A box moving by d px in each of n frames, landing on finalLo exactly (all on the grid).
template <class T>
BoxPlan<T> plan(Vec2<double> finalLo, Vec2<double> size, Vec2<double> d, int n, const Mirror& m) {
    BoxPlan<T> p;
    const auto [lo, sz] = m.box(finalLo, size);
    p.size = held<T>(sz);
    p.final = held<T>(lo);
    for (int k = n; k >= 0; --k) {
        const Vec2<double> lo = m.box({finalLo.x - k * d.x, finalLo.y - k * d.y}, size).first;
        if (k == n)
            p.start = held<T>(lo);
        else
            p.frames.push_back(held<T>(lo));
    }
    return p;
}

// The scalar's axis and sign that the canonical axis (0: x, 1: y, pointing +) becomes.
struct HeldAxis {
    int axis = 0;
    int sign = 1;
};
HeldAxis heldAxis(const Mirror& m, int canonical) {
    const bool flipped = canonical == 0 ? m.flipX : m.flipY;
    return {m.swap ? 1 - canonical : canonical, flipped ? -1 : 1};
}
template <class T>
T& along(Vec2<T>& v, int axis) {
    return axis == 0 ? v.x : v.y;
}
template <class T>
T along(const Vec2<T>& v, int axis) {
    return axis == 0 ? v.x : v.y;
}

// Moves the plan's final position by ulps of the scalar along a canonical axis (+: the axis's
// way); with `all`, the start and every frame too (an offset across the motion).
template <class T>
void nudgePlan(BoxPlan<T>& p, const Mirror& m, int canonical, int ulps, bool all) {
    const HeldAxis a = heldAxis(m, canonical);
    T& f = along(p.final, a.axis);
    f = nudge(f, a.sign * ulps);
    if (all) {
        T& s = along(p.start, a.axis);
        s = nudge(s, a.sign * ulps);
        for (Vec2<T>& v : p.frames) along(v, a.axis) = nudge(along(v, a.axis), a.sign * ulps);
    }
    p.frames.back() = p.final;
}

// The closed region a box plan sweeps (the hull of its start and final extents, px).
template <class T>
Poly sweptRegion(const BoxPlan<T>& p) {
    Poly pts = rect(p.at(p.start));
    const Poly f = rect(p.at(p.final));
    pts.insert(pts.end(), f.begin(), f.end());
    return hull(pts);
}

// ---------------------------------------------------------------------------------------------
// One case: a world, one rope, its boxes, judged after every motion

template <class T>
struct Case {
    using World = BasicWorld<T>;
    std::optional<World> w;
    RopeId rope{};
    std::vector<BoxId> boxes;
    std::optional<continuity::LineJudge<T, std::deque<Bend<T>>>> judge;
    std::string what;    // the scene, enough to rebuild it
    std::string problem; // the first problem: "<category>: ..."
    int frame = 0;

    bool fail(const std::string& category, const std::string& detail) {
        if (problem.empty()) problem = category + ": " + what + "; frame " + std::to_string(frame) + ": " + detail;
        return false;
    }
    std::string failed(const std::string& category, const std::string& detail) {
        fail(category, detail);
        return problem;
    }
    bool build(TileMap map, const RopeDef<T>& d, const std::vector<BoxPlan<T>>& plans) {
        auto made = World::create(WorldDef<T>{Vec2<T>{}}, std::move(map));
        if (!made) return fail("refused", "World::create: " + made.error().message);
        w.emplace(std::move(made).value());
        auto r = w->createRope(d);
        if (!r) return fail("refused", "createRope: " + r.error().message);
        rope = r.value();
        for (const BoxPlan<T>& p : plans) {
            auto b = w->createBox(BoxDef<T>{p.start, p.size});
            if (!b) return fail("refused", "createBox: " + b.error().message);
            boxes.push_back(b.value());
        }
        judge.emplace(*w, rope, boxes);
        return judged("built");
    }
    bool cut() const { return !w->contains(rope); }
    // The cut of this case's rope in the last step, if any.
    std::optional<RopeCut<T>> cutNow() const {
        for (const RopeCut<T>& c : w->cuts())
            if (c.rope == rope) return c;
        return std::nullopt;
    }
    std::string cutText() const {
        const auto c = cutNow();
        if (!c) return "(cut, not in cuts())";
        std::string by = "no box";
        for (std::size_t i = 0; i < boxes.size(); ++i)
            if (c->box == boxes[i]) by = "box " + std::to_string(i);
        return std::string("cut: ") + describe(c->reason) + ", " + by + ", at " + text(c->point);
    }
    std::string state() const {
        if (cut()) return cutText();
        return "rope " + exact::ropeText(w->rope(rope)) + " boxes " + exact::boxesText(w->boxes());
    }
    // The GMP checker and the continuity judge on the state now; false on a problem.
    bool judged(const char* after) {
        if (cut()) return true;
        const auto v = exact::checkRope(*w->map(), w->boxes(), w->rope(rope));
        if (!v.empty())
            return fail("checker", std::string("after ") + after + ": " + exact::describe(v) + "; " + state());
        const std::string c = judge->check();
        if (!c.empty()) return fail("judge", std::string("after ") + after + ": " + c);
        return true;
    }
    bool moveBoxes(const std::vector<BoxPlan<T>>& plans, std::size_t f) {
        for (std::size_t i = 0; i < plans.size(); ++i) {
            const Vec2<T> to = f < plans[i].frames.size() ? plans[i].frames[f] : plans[i].final;
            if (!w->moveBox(boxes[i], to)) return fail("refused", "moveBox " + std::to_string(i) + " to " + text(to));
        }
        return true;
    }
    bool step() {
        w->step();
        ++frame;
        return judged("step");
    }
    Box<T> box(std::size_t i) const { return w->box(boxes[i]).value(); }
};

// Counts of a sweep by outcome, printed after it: what the report cites.
struct Tally {
    int cases = 0, held = 0;
    std::map<std::string, int> failed; // by category
    std::map<std::string, int> notes;  // what the cases did, to show they test what they claim
    std::string line(const std::string& what) const {
        std::string out =
            "[ at once ] " + what + ": " + std::to_string(cases) + " cases, " + std::to_string(held) + " held";
        for (const auto& [k, n] : failed) out += ", " + std::to_string(n) + " " + k;
        for (const auto& [k, n] : notes) out += "; " + k + " in " + std::to_string(n);
        return out;
    }
};

// Runs one case and records it; returns its problem ("" when it held).
template <class T>
std::string record(Tally& t, Case<T>& c) {
    ++t.cases;
    if (c.problem.empty()) {
        ++t.held;
        return "";
    }
    ++t.failed[c.problem.substr(0, c.problem.find(':'))];
    if (umirope::testing::verboseRun()) std::printf("  %s\n", c.problem.c_str());
    return c.problem;
}

RopeDef<float> ropeShape(Vec2<double> a, Vec2<double> b, bool freeA, bool freeB) {
    RopeDef<float> d;
    d.endA = {static_cast<float>(a.x), static_cast<float>(a.y)};
    d.endB = {static_cast<float>(b.x), static_cast<float>(b.y)};
    d.kindA = !freeA ? EndKind::Hooked : EndKind::Free;
    d.kindB = !freeB ? EndKind::Hooked : EndKind::Free;
    d.mode = RopeMode::Rope; // slack: no length correction pulls a free end off its path
    d.length = 4000;
    return d;
}
template <class T>
RopeDef<T> inScalar(const RopeDef<float>& f, Vec2<T> a, Vec2<T> b) {
    RopeDef<T> d;
    d.endA = a;
    d.endB = b;
    d.kindA = f.kindA;
    d.kindB = f.kindB;
    d.mode = f.mode;
    d.length = ScalarTraits<T>::fromFloat(f.length);
    return d;
}

} // namespace

// =============================================================================================
// 1. Two boxes meet with a rope between

namespace {

// Canonical picture (then mirrored or transposed): box L closes from the left, R from the right,
// along x. Face to face, their y ranges overlap by 1 px or more and they end a gap g apart (0,
// ± a few ulps, or more); offset, R lies h > 0 below L, and their corners pass each other. The
// line runs from A above both to B below both, between them: L on one side, R on the other.
// What a sweep of family 1 judges: the outcome (cut exactly when the gap closes, with a reason
// and a box of the two), or only the place a right cut names ("none" for the other cases).
enum class Judged { Outcome, Place };

template <class T>
std::string twoBoxesMeet(std::uint64_t seed, int speed, Random& r, Tally& t, Judged judged) {
    const double v = kSpeeds[speed], travel = v * motionFrames(v);
    const Mirror m = Mirror::draw(r);
    const bool faceToFace = r.below(5) < 3;
    const Vec2<double> ls{pick(r, 4, 40), pick(r, 4, 40)}, rs{pick(r, 4, 40), pick(r, 4, 40)};
    const double mx = pick(r, 1140, 1180), lTop = pick(r, 1000, 1040);
    double rTop = 0, lHi = 0, rLo = 0;
    int ulps = 0; // on R's final x, in the scalar
    std::string kind;
    if (faceToFace) {
        rTop = pick(r, lTop - rs.y + 1, lTop + ls.y - 1);
        const int g = static_cast<int>(r.below(6));
        double gap = 0;
        if (g == 1 || g == 2) ulps = (g == 1 ? 1 : -1) * static_cast<int>(1 + r.below(3));
        if (g == 3) gap = pick(r, 0.25, 10);
        if (g == 4) gap = kGrid;
        if (g == 5) gap = -std::min(pick(r, 0.25, 4), travel); // overlap, the start still apart
        lHi = mx;
        rLo = mx + gap;
        kind = "face to face, gap " + std::to_string(gap) + " + " + std::to_string(ulps) + " ulps";
    } else {
        const int g = static_cast<int>(r.below(3));
        const double h = g == 0 ? kGrid : g == 1 ? pick(r, 0.25, 6) : pick(r, 6, 30);
        rTop = lTop + ls.y + h;
        lHi = mx + pick(r, -10, 30);
        rLo = mx + pick(r, -10, 30);
        kind = "offset by " + std::to_string(h) + " (corners pass)";
    }
    // The line: between the boxes' starts, then extended to A above and B below.
    const double lStartHi = lHi - travel, rStartLo = rLo + travel;
    const double top = std::min(lTop, rTop), bottom = std::max(lTop + ls.y, rTop + rs.y);
    Vec2<double> u, d;
    if (faceToFace || lStartHi + 2 < rStartLo) {
        const double g0 = rStartLo - lStartHi;
        u = {lStartHi + g0 * r.uniform(0.05, 0.95), top};
        d = {lStartHi + g0 * r.uniform(0.05, 0.95), bottom};
        if (faceToFace && r.below(4) == 0) u.x = d.x = mx; // straight down where L's face ends
    } else { // the starts overlap in x: the line slants through the gap, past L's bottom-right
        u = {lStartHi + pick(r, kGrid, 4), lTop + ls.y}; // and R's top-left corners
        d = {rStartLo - pick(r, kGrid, 4), rTop};
    }
    const double eA = pick(r, 8, 80), eB = pick(r, 8, 80), dy = d.y - u.y;
    const Vec2<double> a{snap(u.x - (d.x - u.x) * (u.y - (top - eA)) / dy), top - eA};
    const Vec2<double> b{snap(d.x + (d.x - u.x) * ((bottom + eB) - d.y) / dy), bottom + eB};
    const Vec2<double> step{v, 0};
    std::vector<BoxPlan<T>> plans{plan<T>({lHi - ls.x, lTop}, ls, step, motionFrames(v), m),
                                  plan<T>({rLo, rTop}, rs, {-v, 0}, motionFrames(v), m)};
    if (ulps != 0) nudgePlan(plans[1], m, 0, ulps, false); // R's final x only
    const Vec2<T> ta = held<T>(m(a)), tb = held<T>(m(b));
    // Preconditions, exactly: the line meets neither box's start, A and B lie off both sweeps,
    // and the line has L on one side and R on the other.
    const Poly line{qOf(ta), qOf(tb)};
    if (!onMap(m(a)) || !onMap(m(b))) return "skip";
    for (const BoxPlan<T>& p : plans)
        if (meets(line, rect(p.at(p.start))) || meets({qOf(ta)}, sweptRegion(p)) || meets({qOf(tb)}, sweptRegion(p)))
            return "skip";
    if (sgn(cross(qOf(ta), qOf(tb), qOf(plans[0].start))) * sgn(cross(qOf(ta), qOf(tb), qOf(plans[1].start))) >= 0)
        return "skip";

    Case<T> c;
    c.what = std::string(scalarName<T>()) + ", seed " + std::to_string(seed) + ", " + kSpeedNames[speed] +
             " px/frame, " + kind + (m.swap ? ", closing along y" : "") + ": rope A " + text(ta) + " B " + text(tb) +
             " locked; L " + plans[0].describe() + "; R " + plans[1].describe();
    if (!c.build(emptyMap(), inScalar(ropeShape(a, b, false, false), ta, tb), plans)) return c.problem;
    const int n = motionFrames(v);
    for (int f = 0; f <= n && !c.cut(); ++f) { // the last frame: boxes still
        if (f < n && !c.moveBoxes(plans, static_cast<std::size_t>(f))) return c.problem;
        if (!c.step()) return c.problem;
        const Contact k = contact(c.box(0), c.box(1));
        const bool trap = k == Contact::Segment || k == Contact::Overlap;
        if (k == Contact::Point) return "skip"; // a line may pass a single point of contact: no verdict
        if (trap && judged == Judged::Outcome) ++t.notes["closed to a gap of 0"];
        if (!trap && c.cut()) {
            c.fail("cut", "the boxes are apart (a gap over 0) but the rope was " + c.cutText());
            break;
        }
        if (trap && !c.cut()) {
            c.fail("not cut", "the boxes closed to a gap of 0 with the line between, but it is " + c.state());
            break;
        }
        if (trap && judged == Judged::Place) {
            const auto cut = c.cutNow();
            if (!cut || !(cut->box == c.boxes[0] || cut->box == c.boxes[1])) return "none";
            ++t.notes["cut where the boxes met"];
            if (!inClosed(c.box(0), qOf(cut->point)) || !inClosed(c.box(1), qOf(cut->point)))
                c.fail("place", "the cut's point is not where the boxes meet: " + c.cutText() + "; boxes " +
                                    exact::boxesText(c.w->boxes()));
            return c.problem;
        }
        if (trap) {
            const auto cut = c.cutNow();
            if (!cut) {
                c.fail("reason", "cut but not listed in cuts()");
            } else if (cut->reason != CutReason::LineCrushed && cut->reason != CutReason::InSeam) {
                c.fail("reason", "want line crushed or in a seam, got " + c.cutText());
            } else if (!(cut->box == c.boxes[0] || cut->box == c.boxes[1])) {
                c.fail("reason", "names no box of the two: " + c.cutText());
            }
        }
    }
    if (judged == Judged::Place) return "none";
    return c.problem;
}

} // namespace

// =============================================================================================
// 2. A box reaches a tile corner in the frame the rope wraps it

namespace {

// The eight directions a box may come from (each step is v px on each axis it moves along).
constexpr Vec2<double> kDirections[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};

// Canonical picture: a block of one or two tiles whose top-right corner is K = (1024, 1024). End
// A (locked) lies up-left of K; the other end goes from B0, where the line passes above-right of
// K, to B1, where the straight line would cross the block: the line wraps K in that frame. In the
// same frame a box's corner arrives near K (above the block, or beside it), a gap over 0 from the
// block all the way, having come from any of eight directions at the speed. The moving end is
// driven (before or after the box's step) or free (flying with its velocity).
template <class T>
std::string boxAtTileCorner(std::uint64_t seed, int speed, Random& r, Tally& t) {
    const double v = kSpeeds[speed];
    const Mirror m = Mirror::draw(r);
    const Vec2<double> k{1024, 1024};
    const int block = static_cast<int>(r.below(3)); // one tile, two wide, two tall
    const Vec2<double> tileLo{block == 1 ? 1008.0 : 1016.0, 1024},
        tileSize{block == 1 ? 16.0 : 8.0, block == 2 ? 16.0 : 8.0};
    const double a = pick(r, 16, 120), b = pick(r, 16, 120), slope = b / a;
    const double c0 = pick(r, 2, 60), c1 = pick(r, 1, 60);
    const Vec2<double> pa{k.x - a, k.y - b}, b0{k.x + c0, k.y + snap(c0 * slope * r.uniform(-0.6, 0.85))},
        b1{k.x + c1, k.y + snap(c1 * slope * r.uniform(1.15, 4))};
    // The box's corner near K: above the block (its bottom face a gap above K's row, its right
    // or left end anywhere near K) or beside it (its left face a gap right of K's column).
    const Vec2<double> size{pick(r, 4, 32), pick(r, 4, 32)};
    const int where = static_cast<int>(r.below(3)), gapKind = static_cast<int>(r.below(4));
    const double gap = gapKind == 0 ? 0 : gapKind == 1 ? kGrid : gapKind == 2 ? pick(r, 0.25, 1) : pick(r, 1, 4);
    const int ulps = gapKind == 0 ? 1 + static_cast<int>(r.below(3)) : 0; // the gap: a few ulps
    const int offKind = static_cast<int>(r.below(4));
    const double off = offKind == 0 ? 0 : offKind == 1 ? kGrid : offKind == 2 ? pick(r, 0.25, 3) : -pick(r, 1, 20);
    Vec2<double> lo;
    if (where == 0) lo = {k.x + off - size.x, k.y - gap - size.y}; // above, its bottom-right corner near K
    if (where == 1) lo = {k.x + off, k.y - gap - size.y};          // above-right, its bottom-left corner
    if (where == 2) lo = {k.x + gap, k.y + off};                   // beside, its top-left corner
    const Vec2<double> dir = kDirections[r.below(8)];
    BoxPlan<T> box = plan<T>(lo, size, {v * dir.x, v * dir.y}, 1, m);
    if (ulps != 0) nudgePlan(box, m, where == 2 ? 0 : 1, where == 2 ? ulps : -ulps, false);
    const int mode = static_cast<int>(r.below(3)); // 0: driven before the box's step, 1: after, 2: free
    const bool movingIsA = r.below(2) == 1;

    const auto [tl, ts] = m.box(tileLo, tileSize);
    const Vec2<T> ta = held<T>(m(pa)), tb0 = held<T>(m(b0)), tb1 = held<T>(m(b1));
    const Poly tile = rect(q(tl.x, tl.y), q(tl.x + ts.x, tl.y + ts.y)), swept = sweptRegion(box);
    // Preconditions, exactly: the block off the box's way; both ends and the moving end's path
    // off it too; the line straight to B0 clear of the block and the box's start, and straight to
    // B1 through the block (so the line wraps K); all on the map.
    for (const Vec2<double> p : {pa, b0, b1})
        if (!onMap(m(p))) return "skip";
    for (const Vec2<T> p : {box.start, box.final})
        if (!onMap({ScalarTraits<T>::toFloat(p.x), ScalarTraits<T>::toFloat(p.y)})) return "skip";
    if (meets(tile, swept) || meets({qOf(ta)}, swept) || meets({qOf(tb0), qOf(tb1)}, swept)) return "skip";
    if (meets({qOf(ta), qOf(tb0)}, tile) || meets({qOf(ta), qOf(tb0)}, rect(box.at(box.start)))) return "skip";
    if (meets({qOf(tb0), qOf(tb1)}, tile)) return "skip";
    if (!segmentMeetsOpenBox(qOf(ta), qOf(tb1), q(tl.x, tl.y), q(tl.x + ts.x, tl.y + ts.y))) return "skip";

    TileMap map = emptyMap();
    for (int cy = static_cast<int>(tl.y) / 8; cy < static_cast<int>(tl.y + ts.y) / 8; ++cy)
        for (int cx = static_cast<int>(tl.x) / 8; cx < static_cast<int>(tl.x + ts.x) / 8; ++cx)
            map.setSolid(cx, cy, true);
    const RopeEnd moving = movingIsA ? RopeEnd::A : RopeEnd::B;
    RopeDef<float> shape = movingIsA ? ropeShape(b0, pa, mode == 2, false) : ropeShape(pa, b0, false, mode == 2);
    Case<T> c;
    static const char* kModes[] = {"driven before the box's step", "driven after it", "free"};
    c.what = std::string(scalarName<T>()) + ", seed " + std::to_string(seed) + ", " + kSpeedNames[speed] +
             " px/frame: tiles " + text(held<T>(tl)) + " size " + text(held<T>(ts)) + "; pivot " + text(ta) + ", end " +
             (movingIsA ? "A" : "B") + " " + text(tb0) + " -> " + text(tb1) + " " + kModes[mode] + "; " +
             box.describe();
    if (!c.build(std::move(map), movingIsA ? inScalar(shape, tb0, ta) : inScalar(shape, ta, tb0), {box}))
        return c.problem;
    const auto drive = [&]() {
        const auto d = c.w->driveEnd(c.rope, moving, tb1);
        if (!d) return c.fail("refused", "driveEnd: " + d.error().message);
        return c.judged("driveEnd");
    };
    if (mode == 2 && !c.w->setVelocity(c.rope, moving, Vec2<T>{tb1.x - tb0.x, tb1.y - tb0.y}))
        return c.failed("refused", "setVelocity");
    if (mode == 0 && !drive()) return c.problem;
    if (!c.moveBoxes({box}, 0) || !c.step()) return c.problem;
    if (mode == 1 && !c.cut() && !drive()) return c.problem;
    if (mode == 2 && !c.cut() && !c.w->setVelocity(c.rope, moving, Vec2<T>{}))
        return c.failed("refused", "setVelocity");
    if (!c.cut() && !c.step()) return c.problem; // one frame more, the box still
    if (c.cut()) return c.failed("cut", "nothing closes to a gap of 0, but the rope was " + c.cutText());
    const Vec2<T> tk = held<T>(m(k));
    for (const Bend<T>& bend : c.w->rope(c.rope).bends())
        if (bend.point == tk) ++t.notes["wrapped K"];
    return c.problem;
}

} // namespace

// =============================================================================================
// 3. A box passes the rope's own end

namespace {

// Canonical picture: the end E at P; the box moves along +x (or diagonally, down or up and
// right). Its path: with P strictly inside its height (its leading face runs over P: P is
// pushed), its top face's line exactly through P (a corner's path through P; ulps either side
// too), beside P by a gap, or diagonally with one of its corners' paths exactly through P (or
// ulps off). The leading face ends short of P, exactly on it, past it by ulps, or well past (at
// 1,000 px/frame, a whole box past in one frame). The other end, locked, lies anywhere off the
// box's way, or on the line of the corner's path, ahead or behind. With a wall: the face runs P
// over towards a wall and ends a gap g from it; g <= 0 crushes the end.
enum class Pass { Inside, TopLine, Beside, Diagonal, Wall };
constexpr const char* kPassNames[] = {"face runs over the end", "top face's line through the end", "beside the end",
                                      "a corner's path through the end", "face pushes the end to a wall"};

// What boxPassesEnd watches each frame: the kind of pass, the wall (if any), and the end.
template <class T>
struct PassWatch {
    Pass kind;
    Poly wall;
    bool endFree;
    RopeEnd end;
    Vec2<T> tp; // the end, as placed
    int n;      // frames of motion
    HeldAxis motion;
};

// Steps the pass's frames: cut only for a crush against the wall, with a crush's reason; a
// locked end the face ran over rides on the leading face, its other coordinate kept.
template <class T>
std::string judgePass(Case<T>& c, const BoxPlan<T>& box, const PassWatch<T>& w, Tally& t) {
    const Pass kind = w.kind;
    const Poly& wall = w.wall;
    const bool endFree = w.endFree;
    const RopeEnd end = w.end;
    const Vec2<T> tp = w.tp;
    const int n = w.n;
    const HeldAxis motion = w.motion;
    for (int f = 0; f <= n && !c.cut(); ++f) {
        if (f < n && !c.moveBoxes({box}, static_cast<std::size_t>(f))) return c.problem;
        if (!c.step()) return c.problem;
        const Box<T> b = c.box(0);
        const bool crushed = kind == Pass::Wall && meets(rect(b), wall);
        if (!crushed && c.cut()) return c.failed("cut", "no solid traps the end, but the rope was " + c.cutText());
        if (crushed && !c.cut())
            return c.failed("not cut", "the box closed on the wall with the end between, but it is " + c.state());
        if (crushed) {
            ++t.notes["crushed"];
            // The line carried down the leading face is crushed with the end: line crushed fits too.
            const auto cut = c.cutNow();
            if (!cut || (cut->reason != CutReason::EndPinned && cut->reason != CutReason::EndCrushed &&
                         cut->reason != CutReason::InSeam && cut->reason != CutReason::LineCrushed))
                return c.failed("reason",
                                "want end pinned, end crushed, in a seam or line crushed, got " + c.cutText());
            if (cut->reason == CutReason::LineCrushed) ++t.notes["crushed, named line crushed"];
            break;
        }
        // A locked end the face ran over rides on the leading face, its other coordinate kept.
        if (endFree || (kind != Pass::Inside && kind != Pass::Wall)) continue;
        Vec2<T> want = tp;
        const T face = motion.sign > 0 ? along(b.hi, motion.axis) : along(b.lo, motion.axis);
        if (motion.sign > 0 ? face > along(tp, motion.axis) : face < along(tp, motion.axis))
            along(want, motion.axis) = face;
        const Vec2<T> got = c.w->rope(c.rope).end(end).position;
        if (f == n && !(want == tp)) ++t.notes["a locked end pushed"];
        if (!(got == want))
            return c.failed("end", "the end is at " + text(got) + ", want " + text(want) + "; " + c.state());
    }
    return c.problem;
}

template <class T>
std::string boxPassesEnd(std::uint64_t seed, int speed, Random& r, Tally& t) {
    const double v = kSpeeds[speed];
    const int n = motionFrames(v);
    const std::uint64_t units = static_cast<std::uint64_t>(std::lround(v / kGrid)) * static_cast<std::uint64_t>(n);
    const double travel = static_cast<double>(units) * kGrid;
    const Mirror m = Mirror::draw(r);
    const Pass kind = static_cast<Pass>(r.below(5));
    const Vec2<double> size{pick(r, 4, 40), pick(r, 4, 40)};
    Vec2<double> p{pick(r, 1100, 1160), pick(r, 1000, 1050)}, lo{}, step{v, 0};
    int pUlps = 0, boxUlpsAcross = 0, boxUlpsAlong = 0;
    double wallX = 0, g = 0;
    const double oUnits = static_cast<double>(1 + r.below(units - 1)) * kGrid; // in (0, travel)
    if (kind == Pass::Diagonal) {
        const double slope = r.below(2) ? 1.0 : 0.5, s = r.below(2) ? 1.0 : -1.0;
        step = {v, s * slope * v};
        const double e = 2 * kGrid * static_cast<double>(r.below(units / 2)); // the corner ends e past P
        const int corner = static_cast<int>(r.below(3));                      // leading, side, other side
        const Vec2<double> at{corner == 2 ? 0 : size.x, (corner == 1) == (s > 0) ? 0 : size.y};
        lo = {p.x + e - at.x, p.y + s * slope * e - at.y};
        pUlps = r.below(2) ? 0 : static_cast<int>(r.below(5)) - 2;
    } else if (kind == Pass::Wall) {
        wallX = 8.0 * static_cast<double>(140 + r.below(6));
        const int gk = static_cast<int>(r.below(6));
        g = gk == 1 ? kGrid : gk == 2 ? 0.5 : gk == 3 ? 2.0 : gk == 4 ? -std::min(oUnits - kGrid, 0.5) : 0;
        if (gk == 5) boxUlpsAlong = -(1 + static_cast<int>(r.below(3))); // a gap of a few ulps
        p.x = wallX - g - oUnits;
        lo = {wallX - g - size.x, p.y - snap(size.y * r.uniform(0.05, 0.95))};
    } else {
        const int ok = static_cast<int>(r.below(4));
        const double o = ok == 0 || ok == 1 ? 0 : ok == 2 ? -oUnits : oUnits;
        if (ok == 1) boxUlpsAlong = 1 + static_cast<int>(r.below(3));
        double top = p.y - snap(size.y * r.uniform(0.05, 0.95));
        if (kind == Pass::TopLine) top = p.y, boxUlpsAcross = r.below(2) ? 0 : static_cast<int>(r.below(5)) - 2;
        if (kind == Pass::Beside) top = p.y + (r.below(3) == 0 ? kGrid : pick(r, 0.01, 6));
        lo = {p.x + o - size.x, top};
    }
    BoxPlan<T> box = plan<T>(lo, size, step, n, m);
    if (boxUlpsAlong != 0) nudgePlan(box, m, 0, boxUlpsAlong, false);
    if (boxUlpsAcross != 0) nudgePlan(box, m, 1, boxUlpsAcross, true);
    // The other end O: anywhere, or on the line of the path through P, ahead or behind.
    const Vec2<double> startLo{lo.x - travel, lo.y - (step.y / v) * travel}, dirn{1, step.y / v};
    const int ak = static_cast<int>(r.below(3));
    Vec2<double> o;
    if (kind == Pass::Wall) {
        o = {p.x - pick(r, 0, 60), lo.y - pick(r, 4, 60)};
    } else if (ak == 1 && kind != Pass::Inside) { // ahead, past where the box ends
        const double ahead = std::max(0.0, lo.x + size.x - p.x) + pick(r, 1, 60);
        o = {p.x + ahead, p.y + dirn.y * ahead};
    } else if (ak == 2 && kind != Pass::Inside) { // behind, past where the box starts
        const double behind = p.x - startLo.x + pick(r, 1, 60);
        o = {p.x - behind, p.y - dirn.y * behind};
    } else {
        const double rho = pick(r, 10, 150), th = r.uniform(0, 6.283185307179586);
        o = {snap(p.x + rho * std::cos(th)), snap(p.y + rho * std::sin(th))};
    }
    const bool endFree = r.below(2) == 1, endIsA = r.below(2) == 1;
    Vec2<T> tp = held<T>(m(p));
    if (pUlps != 0) {
        const HeldAxis ax = heldAxis(m, 1);
        along(tp, ax.axis) = nudge(along(tp, ax.axis), ax.sign * pUlps);
    }
    const Vec2<T> to = held<T>(m(o));
    // Preconditions, exactly: O off the box's way; the line clear of the box's start interior (it
    // may lie along a face); both ends free of the wall; all on the map.
    const Poly swept = sweptRegion(box);
    for (const Vec2<double> x : {p, o, startLo, lo})
        if (!onMap(m(x))) return "skip";
    if (meets({qOf(to)}, swept) || meets({qOf(tp)}, rect(box.at(box.start)))) return "skip";
    const Box<T> start = box.at(box.start);
    if (segmentMeetsOpenBox(qOf(tp), qOf(to), qOf(start.lo), qOf(start.hi))) return "skip";

    TileMap map = emptyMap();
    Poly wall;
    if (kind == Pass::Wall) {
        const int y0 = static_cast<int>(std::floor((lo.y - 24) / 8)),
                  y1 = static_cast<int>(std::floor((lo.y + size.y + 24) / 8));
        const auto [wl, ws] = m.box({wallX, 8.0 * y0}, {8, 8.0 * (y1 - y0 + 1)});
        for (int cy = static_cast<int>(wl.y) / 8; cy < static_cast<int>(wl.y + ws.y) / 8; ++cy)
            for (int cx = static_cast<int>(wl.x) / 8; cx < static_cast<int>(wl.x + ws.x) / 8; ++cx)
                map.setSolid(cx, cy, true);
        wall = rect(q(wl.x, wl.y), q(wl.x + ws.x, wl.y + ws.y));
        if (meets({qOf(to)}, wall) || meets({qOf(tp)}, wall) || meets({qOf(tp), qOf(to)}, wall)) return "skip";
        if (meets(wall, rect(start))) return "skip";
    }
    const RopeDef<float> shape = endIsA ? ropeShape(p, o, endFree, false) : ropeShape(o, p, false, endFree);
    Case<T> c;
    c.what = std::string(scalarName<T>()) + ", seed " + std::to_string(seed) + ", " + kSpeedNames[speed] +
             " px/frame, " + kPassNames[static_cast<int>(kind)] + ": end " + (endIsA ? "A " : "B ") + text(tp) +
             (endFree ? " free" : " locked") + ", other end " + text(to) + " locked; " + box.describe() +
             (kind == Pass::Wall ? "; a wall of tiles, canonical x " + std::to_string(wallX) + ", gap " +
                                       std::to_string(g) + " + " + std::to_string(-boxUlpsAlong) + " ulps"
                                 : std::string());
    if (!c.build(std::move(map), endIsA ? inScalar(shape, tp, to) : inScalar(shape, to, tp), {box})) return c.problem;
    const RopeEnd end = endIsA ? RopeEnd::A : RopeEnd::B;
    return judgePass(c, box, PassWatch<T>{kind, wall, endFree, end, tp, n, heldAxis(m, 0)}, t);
}

// ---------------------------------------------------------------------------------------------
// Sweeps

// Runs draw(seed, speed, rng, tally) at every speed for the seeds [first, first + count): each
// draw is redrawn until its scene meets its preconditions ("skip" otherwise). Prints the tally.
template <class Draw>
void sweep(std::uint64_t first, int count, const std::string& what, Draw draw) {
    Tally t;
    umirope::testing::sweepSeeds(first, count, what + " cases broke", [&](std::uint64_t seed) {
        Random r(seed);
        std::string out;
        for (int s = 0; s < 5; ++s) {
            std::string p = "skip";
            for (int tries = 0; tries < 400 && p == "skip"; ++tries) p = draw(seed, s, r, t);
            if (p == "skip")
                p = "unbuilt: seed " + std::to_string(seed) + " at " + kSpeedNames[s] +
                    " px/frame: no scene met the preconditions in 400 draws";
            if (p == "none") continue; // a case this sweep does not judge
            ++t.cases;
            if (p.empty()) {
                ++t.held;
                continue;
            }
            ++t.failed[p.substr(0, p.find(':'))];
            if (umirope::testing::verboseRun()) std::printf("  %s\n", p.c_str());
            out += p + "\n";
        }
        return out;
    });
    std::printf("%s\n", t.line(what).c_str());
}

template <class T>
void twoBoxesSweep(std::uint64_t first, int count) {
    sweep(
        first, count, std::string("two boxes meet, ") + scalarName<T>(),
        [](std::uint64_t seed, int s, Random& r, Tally& t) { return twoBoxesMeet<T>(seed, s, r, t, Judged::Outcome); });
}
template <class T>
void twoBoxesPlaceSweep(std::uint64_t first, int count) {
    sweep(first, count, std::string("two boxes meet, the cut's place, ") + scalarName<T>(),
          [](std::uint64_t seed, int s, Random& r, Tally& t) { return twoBoxesMeet<T>(seed, s, r, t, Judged::Place); });
}
template <class T>
void tileCornerSweep(std::uint64_t first, int count) {
    sweep(first, count, std::string("box at a tile corner, ") + scalarName<T>(), boxAtTileCorner<T>);
}
template <class T>
void passEndSweep(std::uint64_t first, int count) {
    sweep(first, count, std::string("box passes the end, ") + scalarName<T>(), boxPassesEnd<T>);
}

template <class T>
class BoxEventsAtOnce : public ::testing::Test {};
using Scalars = ::testing::Types<float, Fixed>;
TYPED_TEST_SUITE(BoxEventsAtOnce, Scalars);

} // namespace

TYPED_TEST(BoxEventsAtOnce, TwoBoxesClosingOnALineCutItOnlyAtAGapOfZero) { twoBoxesSweep<TypeParam>(1, 25); }

TYPED_TEST(BoxEventsAtOnce, TwoBoxesClosingOnALineNameWhereTheyMeetInTheCut) { twoBoxesPlaceSweep<TypeParam>(1, 25); }

TYPED_TEST(BoxEventsAtOnce, ABoxReachingATileCornerAsTheLineWrapsItCutsNothing) { tileCornerSweep<TypeParam>(1, 20); }

TYPED_TEST(BoxEventsAtOnce, ABoxPassingTheRopesEndCutsItOnlyWhenCrushed) { passEndSweep<TypeParam>(1, 25); }

TEST(BoxEventsAtOnceSlow, TwoBoxesMeetFloatSeeds1000To1249) { twoBoxesSweep<float>(1000, 250); }
TEST(BoxEventsAtOnceSlow, TwoBoxesMeetFixedSeeds1000To1249) { twoBoxesSweep<Fixed>(1000, 250); }
TEST(BoxEventsAtOnceSlow, TwoBoxesMeetWhereFloatSeeds1000To1249) { twoBoxesPlaceSweep<float>(1000, 250); }
TEST(BoxEventsAtOnceSlow, TwoBoxesMeetWhereFixedSeeds1000To1249) { twoBoxesPlaceSweep<Fixed>(1000, 250); }
TEST(BoxEventsAtOnceSlow, BoxAtATileCornerFloatSeeds1000To1249) { tileCornerSweep<float>(1000, 250); }
TEST(BoxEventsAtOnceSlow, BoxAtATileCornerFixedSeeds1000To1249) { tileCornerSweep<Fixed>(1000, 250); }
TEST(BoxEventsAtOnceSlow, BoxPassesTheEndFloatSeeds1000To1249) { passEndSweep<float>(1000, 250); }
TEST(BoxEventsAtOnceSlow, BoxPassesTheEndFixedSeeds1000To1249) { passEndSweep<Fixed>(1000, 250); }
