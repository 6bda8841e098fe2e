// Quiet-move certificates (include/umirope/detail/certificate.hpp) against the exact sweep: the
// same ropes, run with RopeDef::certificates on and off, must be in the same state, bit for bit,
// after every frame and every operation. The judge is the whole state (World: saveSnapshot bytes;
// a rope on a map the test owns: both ends' position, previous and lock, the bends and their
// sides, the lengths and the stats), compared as raw bits, never with a tolerance. The
// certificate-on runs of the hard cases are also judged after every operation by the exact
// reference checker (exact_check.hpp, GMP), and the shared scene must answer most moves by
// certificate, so that a certificate that silently stops working fails a test too.
//
// Each failure names its seed (or scene), the first frame or operation where on and off differ,
// and both states. UMIROPE_SEED=n runs only seed n of a sweep (support/seeds.hpp). The default
// run stays small; the suite CertificateSlow (ctest label `slow`) sweeps many more seeds and frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <numbers>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "../../bench/scene.hpp"
#include "support/exact_harness.hpp"
#include "support/sanitizer.hpp"
#include "support/scenes.hpp"
#include "support/twins.hpp"
#include "umirope/bend_ring.hpp"
#include "umirope/detail/certificate.hpp"
#include "umirope/snapshot.hpp"
#include "umirope/world.hpp"
#include "umirope_tools/cave.hpp"
#include "umirope_tools/counted.hpp"

using namespace umirope;
using namespace umirope::testing;

namespace {

/// The end's neighbouring point (its pivot) and the point before it, px.
template <class T, class B>
void pivotOf(const BasicRope<T, B>& r, RopeEnd e, Vec2<T>& pivot, Vec2<T>& before, bool& bend) {
    std::vector<Vec2<T>> pts;
    r.points(pts);
    const std::size_t n = pts.size();
    bend = n > 2;
    if (e == RopeEnd::A) {
        pivot = pts[1];
        before = n > 2 ? pts[2] : pts[1];
    } else {
        pivot = pts[n - 2];
        before = n > 2 ? pts[n - 3] : pts[n - 2];
    }
}

// ---------------------------------------------------------------------------------------------
// The shared scene (bench/scene.hpp): a hook under a one-tile ceiling, a 2x5 column, a 160 px
// rope released horizontally, end A locked

template <class T>
RopeDef<T> sharedRope(Vec2<float> hook, Metric metric, Divide divide) {
    using S = ScalarTraits<T>;
    RopeDef<T> def{.endA = {S::fromFloat(hook.x), S::fromFloat(hook.y)},
                   .endB = {S::fromFloat(hook.x + bench::kRopeLength), S::fromFloat(hook.y)},
                   .length = S::fromFloat(bench::kRopeLength),
                   .stiffness = S::fromInt(1),
                   .metric = metric,
                   .kindA = EndKind::Hooked,
                   .divide = divide};
    return def;
}

struct SharedResult {
    std::string problem;              ///< "" when on and off agreed every frame
    std::vector<std::uint64_t> quiet; ///< quietMoves() of each certificate-on rope at the end
    std::uint64_t events = 0;         ///< wraps + unwraps over all ropes (the scene must wrap)
    std::uint64_t framesCompared = 0;
};

template <class T, class B>
SharedResult runShared(int ropes, int frames, Metric metric, Divide divide, bool exactEveryFrame) {
    using W = BasicWorld<T, B>;
    const bench::SharedLayout layout = bench::makeSharedLayout(ropes, bench::kRetroMaxCells);
    WorldDef<T> wd;
    wd.gravity = {ScalarTraits<T>::fromInt(0), ScalarTraits<T>::fromFloat(bench::kGravity)};
    WorldTwin<W> twin(wd, layout.map);
    SharedResult out;
    for (const auto& h : layout.hooks)
        if (!twin.add(sharedRope<T>(h, metric, divide))) {
            out.problem = "the shared scene's rope was refused";
            return out;
        }
    for (int f = 0; f < frames && out.problem.empty(); ++f) {
        twin.step();
        ++out.framesCompared;
        const std::string d = twin.diff();
        if (!d.empty()) out.problem = "frame " + std::to_string(f) + ": on and off differ: " + d;
        if (out.problem.empty() && exactEveryFrame) {
            const std::string x = exactWorld(*twin.on);
            if (!x.empty()) out.problem = "frame " + std::to_string(f) + ": exact checker (certificates on): " + x;
        }
        if (out.problem.empty() && twin.quietOff() != 0) out.problem = "a certificate-off rope counted quiet moves";
    }
    for (const auto& r : twin.on->ropes()) {
        out.quiet.push_back(r.quietMoves());
        out.events += r.stats().wraps + r.stats().unwraps;
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
// Random caves: many ropes, random locks, metrics, modes, speeds and far drives

struct CaveCase {
    int ropes = 8;
    int frames = 120;
    bool exact = false; ///< run the exact checker on the certificate-on world every frame
    bool copyWorld = true;
};

template <class T>
bool isFixed() {
    return std::is_same_v<T, Fixed>;
}

// A runCave seed's cave: tile size, extent, density, smoothing and border drawn from rng.
CaveDef caveOf(Random& rng) {
    CaveDef cd;
    static constexpr int kTileSizes[] = {8, 8, 8, 16, 5, 3, 1};
    cd.tileSize = kTileSizes[rng.below(7)];
    cd.width = 16 + static_cast<int>(rng.below(40));
    cd.height = 12 + static_cast<int>(rng.below(30));
    cd.density = rng.uniform(0.30, 0.50);
    cd.smoothing = static_cast<int>(rng.below(5));
    cd.border = rng.below(4) != 0;
    return cd;
}

// Its gravity: none, a random one, or (most often) Umihara's 18/64 px/frame² down.
template <class T>
WorldDef<T> caveWorldDef(Random& rng) {
    using S = ScalarTraits<T>;
    WorldDef<T> wd;
    switch (rng.below(5)) {
    case 0:
        wd.gravity = {S::fromInt(0), S::fromInt(0)};
        break;
    case 1:
        wd.gravity = {fromF<T>(static_cast<float>(rng.uniform(-2.0, 2.0))),
                      fromF<T>(static_cast<float>(rng.uniform(-2.0, 2.0)))};
        break;
    default:
        break;
    }
    return wd;
}

// What caveRope drew: no free spot left (stop adding), a rope that does not fit (draw again), or
// a definition.
enum class CaveDraw { noSpot, again, rope };

// A random rope of the cave from a free spot: random length, metric, mode, divide, stiffness,
// friction, mass, locks and a speed from very slow to very fast.
template <class T>
CaveDraw caveRope(Random& rng, const TileMap& map, RopeDef<T>& def) {
    static constexpr Metric kMetrics[] = {Metric::Magnitude, Metric::Manhattan, Metric::Octagonal};
    const float ts = static_cast<float>(map.tileSize());
    Vec2<float> a{}, b{};
    if (!randomFreeSpot<T>(rng, map, a)) return CaveDraw::noSpot;
    const double ang = rng.uniform(0.0, 6.283185307179586);
    const float len = static_cast<float>(rng.uniform(2.0, 25.0)) * ts;
    b = toFv(fromF<T>(
        Vec2<float>{a.x + len * static_cast<float>(std::cos(ang)), a.y + len * static_cast<float>(std::sin(ang))}));
    if (a == b || !freePoint(map, b) || !freeSegment(map, a, b)) return CaveDraw::again;
    def.endA = fromF<T>(a);
    def.endB = fromF<T>(b);
    const float dist = std::hypot(b.x - a.x, b.y - a.y);
    def.length = fromF<T>(std::max(1.0f, dist * static_cast<float>(rng.uniform(0.6, 1.2))));
    def.metric = kMetrics[rng.below(3)];
    def.mode = rng.below(2) ? RopeMode::Rod : RopeMode::Rope;
    def.divide = rng.below(3) == 0 ? Divide::Table : Divide::Exact;
    if (rng.below(3) == 0) def.stiffness = fromF<T>(static_cast<float>(rng.uniform(0.1, 1.0)));
    if (rng.below(3) == 0) def.friction = fromF<T>(static_cast<float>(rng.uniform(0.9, 1.0)));
    if (rng.below(4) == 0) def.inverseMassA = fromF<T>(static_cast<float>(rng.uniform(0.25, 4.0)));
    switch (rng.below(6)) {
    case 0:
        break; // both ends free
    case 1:
        def.kindB = EndKind::Hooked;
        break;
    case 5:
        def.kindA = def.kindB = EndKind::Hooked;
        break;
    default:
        def.kindA = EndKind::Hooked;
        break;
    }
    const float speed = hardSpeed(rng) * (rng.below(2) ? 0.0001f : 1.0f);
    def.velocityB = fromF<T>(Vec2<float>{speed * static_cast<float>(rng.uniform(-1.0, 1.0)),
                                         speed * static_cast<float>(rng.uniform(-1.0, 1.0))});
    if (isFixed<T>() && std::fabs(speed) > 2000.0f) def.velocityB = {};
    return CaveDraw::rope;
}

// One frame's operation on rope i of the twin, on both worlds: an end that went far is brought
// home; else, one time in 12, a random speed, a far or hard drive, a lock, a reel, or a drive
// onto its unwrap line or its pivot.
template <class T, class W>
void caveOperation(Random& rng, WorldTwin<W>& twin, std::size_t i, const TileMap& map,
                   const std::vector<Vec2<float>>& corners) {
    // Fixed holds 32767 px: its ends are kept within a few thousand px of the map.
    const float farLimit = isFixed<T>() ? 6000.0f : 4.0e6f;
    const float maxSpeed = isFixed<T>() ? 2000.0f : 100000.0f;
    const float span = static_cast<float>(map.tileSize()) * static_cast<float>(std::max(map.width(), map.height()));
    const auto& rope = twin.ropeOn(i);
    const RopeEnd e = rng.below(2) ? RopeEnd::A : RopeEnd::B;
    const Vec2<float> at = toFv(rope.end(e).position);
    const auto drive = [&](Vec2<float> t) {
        twin.both(i, [&](W& w, RopeId id) { return w.driveEnd(id, e, fromF<T>(t)); });
    };
    if (std::fabs(at.x) > farLimit || std::fabs(at.y) > farLimit) {
        Vec2<float> home{};
        if (randomFreeSpot<T>(rng, map, home)) drive(home);
        return;
    }
    if (rng.below(12) != 0) return;
    Vec2<T> pivot{}, before{};
    bool bend = false;
    pivotOf(rope, e, pivot, before, bend);
    switch (rng.below(7)) {
    case 0: { // a speed from 0.01 to 100000 px/frame
        const float sp = std::min(hardSpeed(rng), maxSpeed);
        const double ang = rng.uniform(0.0, 6.283185307179586);
        const Vec2<T> v =
            fromF<T>(Vec2<float>{sp * static_cast<float>(std::cos(ang)), sp * static_cast<float>(std::sin(ang))});
        twin.both(i, [&](W& w, RopeId id) { return w.setVelocity(id, e, v); });
        break;
    }
    case 1: { // a drive to a far target, on or off the map
        const float k = isFixed<T>() ? 3.0f : (rng.below(4) == 0 ? 1000.0f : 4.0f);
        const float x = static_cast<float>(rng.uniform(-k * span, (k + 1) * span));
        drive(Vec2<float>{x, static_cast<float>(rng.uniform(-k * span, (k + 1) * span))});
        break;
    }
    case 2: // a drive to a hard place: a vertex, a line through corners, the bend...
        drive(hardTarget(rng, map, corners, at, toFv(pivot)));
        break;
    case 3: { // lock or free an end
        const bool lock = rng.below(2) == 0;
        twin.both(i, [&](W& w, RopeId id) { return w.setEndKind(id, e, lock ? EndKind::Hooked : EndKind::Free); });
        break;
    }
    case 4: { // reel in or out
        const T d = fromF<T>(static_cast<float>(rng.uniform(-8.0, 8.0)));
        twin.both(i, [&](W& w, RopeId id) { return w.reel(id, d, fromF<T>(1.0f)); });
        break;
    }
    case 5: { // onto the unwrap line or the pivot's ray, a few ulps off
        if (!bend) break;
        const Vec2<float> p = toFv(pivot), q = toFv(before);
        const float u = static_cast<float>(rng.uniform(0.05, 2.0));
        drive(maybeNudge(rng, Vec2<float>{p.x + (p.x - q.x) * u, p.y + (p.y - q.y) * u}));
        break;
    }
    default: { // exactly onto the pivot, or through it
        const Vec2<float> p = toFv(pivot);
        const float u = rng.below(2) ? 1.0f : static_cast<float>(rng.uniform(1.0, 3.0));
        drive(Vec2<float>{at.x + (p.x - at.x) * u, at.y + (p.y - at.y) * u});
        break;
    }
    }
}

template <class T, class B>
std::string runCave(std::uint64_t seed, const CaveCase& cc) {
    using W = BasicWorld<T, B>;
    Random rng(seed);
    const CaveDef cd = caveOf(rng);
    auto made = randomCave(seed, cd);
    if (!made) return "randomCave refused: " + made.error().message;
    const TileMap map = std::move(made).value();
    const auto corners = convexCorners(map);
    WorldTwin<W> twin(caveWorldDef<T>(rng), map);
    for (int r = 0, tries = 0; r < cc.ropes && tries < 50 * cc.ropes; ++tries) {
        RopeDef<T> def;
        const CaveDraw drawn = caveRope<T>(rng, map, def);
        if (drawn == CaveDraw::noSpot) break;
        if (drawn == CaveDraw::rope && twin.add(def)) ++r;
    }
    if (twin.size() == 0) return "";
    std::string where = "seed " + std::to_string(seed) + " (" + std::to_string(map.width()) + "x" +
                        std::to_string(map.height()) + " tiles of " + std::to_string(map.tileSize()) + " px, " +
                        std::to_string(twin.size()) + " ropes)";
    for (int f = 0; f < cc.frames; ++f) {
        for (std::size_t i = 0; i < twin.size(); ++i) caveOperation<T>(rng, twin, i, map, corners);
        const std::string afterOps = twin.diff();
        if (!afterOps.empty()) return where + ", frame " + std::to_string(f) + ", after the operations: " + afterOps;
        twin.step();
        const std::string d = twin.diff();
        if (!d.empty()) return where + ", frame " + std::to_string(f) + ": on and off differ: " + d;
        if (twin.quietOff() != 0) return where + ": a certificate-off rope counted quiet moves";
        if (cc.exact) {
            const std::string x = exactWorld(*twin.on);
            if (!x.empty()) {
                const std::string y = exactWorld(*twin.off);
                return where + ", frame " + std::to_string(f) + ": exact checker (certificates on): " + x +
                       (y.empty() ? " [certificates off: no violation]" : " [certificates off too]");
            }
        }
        if (cc.copyWorld && f == cc.frames / 3) twin.copyNow();
    }
    return "";
}

template <class T, class B>
void caveSweep(std::uint64_t first, int count, const CaveCase& cc) {
    certificateSweep(first, count, "caves", [&](std::uint64_t seed) { return runCave<T, B>(seed, cc); });
}

// ---------------------------------------------------------------------------------------------
// Adversarial motions on hard maps

struct HardScene {
    bool pinchy = false;
    int motions = 24;
    int focus = -1; ///< the kind of motion to favour (see runHard), -1 none
};

// runHard's swing: both ends freed (or B alone) under gravity with a random velocity for 10 to
// 59 frames, then locked as the definition has them again.
template <class T, class B>
void hardSwing(Random& rng, RopeTwin<T, B>& tw, const RopeDef<T>& def, float speed, const std::string& mname) {
    const Vec2<T> gravity{fromF<T>(0.0f), fromF<T>(kUmiharaGravity)};
    const bool freeA = rng.below(2) == 0;
    tw.apply("free the ends", [&](BasicRope<T, B>& r) {
        (void)r.setKind(RopeEnd::B, EndKind::Free);
        (void)r.setKind(RopeEnd::A, !freeA ? EndKind::Hooked : EndKind::Free);
    });
    const float sp = std::min(speed, isFixed<T>() ? 200.0f : 100000.0f);
    const Vec2<T> v = fromF<T>(
        Vec2<float>{sp * static_cast<float>(rng.uniform(-1.0, 1.0)), sp * static_cast<float>(rng.uniform(-1.0, 1.0))});
    tw.apply("set a velocity", [&](BasicRope<T, B>& r) { (void)r.setVelocity(RopeEnd::B, v); });
    const int frames = 10 + static_cast<int>(rng.below(50));
    for (int f = 0; f < frames && tw.problem.empty(); ++f) {
        tw.step(gravity, mname + " frame " + std::to_string(f));
        // A rope far longer than its set length (a drive left it so) snaps and flies: Q16.16
        // saturates at 32768 px, so the flight stops well before (on and off alike).
        const Vec2<float> pa = toFv(tw.on->endA().position), pb = toFv(tw.on->endB().position);
        if (isFixed<T>() && std::max({std::fabs(pa.x), std::fabs(pa.y), std::fabs(pb.x), std::fabs(pb.y)}) > 8000.0f)
            break;
    }
    tw.apply("lock again", [&](BasicRope<T, B>& r) {
        (void)r.setKind(RopeEnd::A, def.kindA);
        (void)r.setKind(RopeEnd::B, def.kindB);
    });
}

template <class T, class B>
std::string runHard(std::uint64_t seed, const HardScene& hs) {
    Random rng(seed);
    TileMap map = hardMap(rng, 12, 12, hs.pinchy ? 0.10 : 0.22, hs.pinchy ? 10 : 1);
    const auto corners = convexCorners(map);
    if (corners.size() < 2) return "";
    const float ts = static_cast<float>(map.tileSize());
    Vec2<float> a{}, b{};
    bool placed = false;
    for (int tries = 0; tries < 200 && !placed; ++tries) {
        a = hardTarget(rng, map, corners, Vec2<float>{48, 48}, Vec2<float>{48, 48});
        b = hardTarget(rng, map, corners, a, a);
        a = toFv(fromF<T>(a));
        b = toFv(fromF<T>(b));
        placed = !(a == b) && freePoint(map, a) && freePoint(map, b) && freeSegment(map, a, b);
    }
    if (!placed) return "";
    RopeTwin<T, B> tw(map, "seed " + std::to_string(seed) + " map\n" + map.toAscii());
    RopeDef<T> def;
    def.endA = fromF<T>(a);
    def.endB = fromF<T>(b);
    def.length = fromF<T>(std::hypot(b.x - a.x, b.y - a.y) * static_cast<float>(rng.uniform(0.8, 1.1)) + 0.5f);
    def.kindA = rng.below(3) != 0 ? EndKind::Hooked : EndKind::Free;
    def.kindB = rng.below(4) == 0 ? EndKind::Hooked : EndKind::Free;
    def.metric = rng.below(2) ? Metric::Magnitude : Metric::Manhattan;
    def.mode = rng.below(2) ? RopeMode::Rod : RopeMode::Rope;
    if (!tw.make(def)) return tw.problem.empty() ? "" : tw.where + ": " + tw.problem;
    const int copyAt = static_cast<int>(rng.below(static_cast<std::uint64_t>(hs.motions)));
    for (int m = 0; m < hs.motions && tw.problem.empty(); ++m) {
        if (m == copyAt) tw.copyNow();
        const RopeEnd e = rng.below(3) == 0 ? RopeEnd::A : RopeEnd::B;
        const Vec2<float> at = toFv(tw.on->end(e).position);
        Vec2<T> pivotT{}, beforeT{};
        bool bend = false;
        pivotOf(*tw.on, e, pivotT, beforeT, bend);
        const Vec2<float> p = toFv(pivotT), q = toFv(beforeT);
        const float speed = hardSpeed(rng);
        const int kind = hs.focus >= 0 && rng.below(2) == 0 ? hs.focus : static_cast<int>(rng.below(8));
        const std::string mname = "motion " + std::to_string(m) + " kind " + std::to_string(kind) + " at " +
                                  std::to_string(speed) + " px/frame";
        switch (kind) {
        case 0: // the harness's hard places: vertices, grid lines, diagonals, corner lines...
        case 1: {
            const Vec2<float> t = hardTarget(rng, map, corners, at, p);
            tw.driveStepped(e, fromF<T>(t), speed, 48, mname);
            break;
        }
        case 2: { // along the unwrap line (the pivot bend's straight continuation), ulps off it
            if (!bend) break;
            const float u = static_cast<float>(rng.uniform(0.02, 2.0));
            Vec2<float> t{p.x + (p.x - q.x) * u, p.y + (p.y - q.y) * u};
            t = {nudge(t.x, static_cast<int>(rng.below(5)) - 2), nudge(t.y, static_cast<int>(rng.below(5)) - 2)};
            tw.driveStepped(e, fromF<T>(t), std::min(speed, 2.0f), 64, mname + " (unwrap line)");
            // Then sweep slowly across the line, an ulp at a time near it.
            for (int k = 0; k < 6; ++k) {
                const Vec2<T> now = tw.on->end(e).position;
                const Vec2<T> nx{nudge(now.x, k % 2 ? 1 : -1), nudge(now.y, k % 3 ? 1 : -1)};
                tw.drive(e, nx, mname + " (ulp across the unwrap line)");
            }
            break;
        }
        case 3: { // along the ray from the pivot through a convex corner, ulps off it
            const Vec2<float> c = corners[rng.below(corners.size())];
            const float u = static_cast<float>(rng.uniform(0.2, 2.5));
            const Vec2<float> t = maybeNudge(rng, Vec2<float>{p.x + (c.x - p.x) * u, p.y + (c.y - p.y) * u});
            tw.driveStepped(e, fromF<T>(t), speed, 48, mname + " (corner ray)");
            break;
        }
        case 4: { // exactly onto the pivot, or through it and on
            const float u = rng.below(2) ? 1.0f : static_cast<float>(rng.uniform(1.0, 3.0));
            const Vec2<float> t{at.x + (p.x - at.x) * u, at.y + (p.y - at.y) * u};
            tw.driveStepped(e, rng.below(2) ? pivotT : fromF<T>(t), speed, 48, mname + " (through the pivot)");
            break;
        }
        case 5: { // exactly through a grid vertex, then on along the diagonal or a grid line
            const Vec2<float> v{ts * static_cast<float>(rng.below(13)), ts * static_cast<float>(rng.below(13))};
            tw.driveStepped(e, fromF<T>(v), speed, 48, mname + " (onto a vertex)");
            const float r = ts * static_cast<float>(1 + rng.below(3)) * (rng.below(2) ? 1.0f : -1.0f);
            const Vec2<float> w = rng.below(2) ? Vec2<float>{v.x + r, v.y + r} : Vec2<float>{v.x + r, v.y};
            tw.driveStepped(e, fromF<T>(w), speed, 48, mname + " (on from the vertex)");
            break;
        }
        case 6: { // along the grid line the end is nearest, sliding on faces
            const Vec2<float> onLine = rng.below(2) ? Vec2<float>{std::round(at.x / ts) * ts, at.y}
                                                    : Vec2<float>{at.x, std::round(at.y / ts) * ts};
            tw.driveStepped(e, fromF<T>(onLine), speed, 8, mname + " (onto a grid line)");
            const Vec2<float> now = toFv(tw.on->end(e).position);
            const float r = static_cast<float>(rng.uniform(-3.0, 3.0)) * ts;
            const Vec2<float> t = onLine.x == at.x ? Vec2<float>{now.x + r, now.y} : Vec2<float>{now.x, now.y + r};
            tw.driveStepped(e, fromF<T>(t), std::min(speed, 4.0f), 64, mname + " (along the grid line)");
            break;
        }
        default: // free ends under gravity for a while (a swing, a rest on a floor)
            hardSwing(rng, tw, def, speed, mname);
            break;
        }
        // Keep Fixed ends within its range.
        for (RopeEnd k : {RopeEnd::A, RopeEnd::B}) {
            const Vec2<float> now = toFv(tw.on->end(k).position);
            if (std::fabs(now.x) > 8000.0f || std::fabs(now.y) > 8000.0f) tw.drive(k, fromF<T>(a), "back home");
        }
    }
    return tw.problem;
}

template <class T, class B>
void hardSweep(std::uint64_t first, int count, const HardScene& hs) {
    certificateSweep(first, count, "hard scenes", [&](std::uint64_t seed) { return runHard<T, B>(seed, hs); });
}

// ---------------------------------------------------------------------------------------------
// Resting and hanging: an end on a floor, a rope along a wall within a px of its face

/// A 40 x 30 map of 8 px tiles: a floor (rows 20..29), a wall (columns 25..39 below row 2), a
/// ceiling row 0 over columns 0..24.
TileMap restingMap() {
    TileMap map = TileMap::create(40, 30, 8).value();
    for (int x = 0; x < 40; ++x)
        for (int y = 20; y < 30; ++y) map.setSolid(x, y, true);
    for (int x = 25; x < 40; ++x)
        for (int y = 2; y < 20; ++y) map.setSolid(x, y, true);
    for (int x = 0; x < 25; ++x) map.setSolid(x, 0, true);
    return map;
}

template <class T, class B>
std::string runResting(std::uint64_t seed, int frames) {
    Random rng(seed);
    TileMap map = restingMap();
    RopeTwin<T, B> tw;
    tw.map = &map;
    // The wall's face is x = 200 px; the floor's y = 160 px; the ceiling's underside y = 8 px.
    static constexpr float kGaps[] = {0.0f, 1.0f, 0.5f, 0.25f, 0.0009765625f, 0.75f, 3.0f};
    const float gap = kGaps[rng.below(7)];
    const bool wall = rng.below(3) != 0;
    Vec2<float> a{}, b{};
    if (wall) { // hanging along the wall, both ends within `gap` px of its face line
        a = {std::nextafter(200.0f - gap, rng.below(2) ? 0.0f : 200.0f), 8.0f};
        if (gap == 0.0f) a.x = 200.0f - static_cast<float>(rng.below(2)) * 0.0000152587890625f;
        b = {a.x, 8.0f + static_cast<float>(rng.uniform(40.0, 160.0))};
    } else { // an end dropped onto the floor, resting there with slack
        a = {static_cast<float>(rng.uniform(20.0, 180.0)), 8.0f};
        b = {a.x + static_cast<float>(rng.uniform(-60.0, 60.0)), static_cast<float>(rng.uniform(100.0, 160.0))};
    }
    a = toFv(fromF<T>(a));
    b = toFv(fromF<T>(b));
    if (!freePoint(map, a) || !freePoint(map, b) || !freeSegment(map, a, b)) return "";
    tw.where = std::string("resting seed ") + std::to_string(seed) + (wall ? " (wall, gap " : " (floor, gap ") +
               num(gap) + ")";
    RopeDef<T> def;
    def.endA = fromF<T>(a);
    def.endB = fromF<T>(b);
    const float dist = std::hypot(b.x - a.x, b.y - a.y);
    def.length = fromF<T>(wall ? dist * static_cast<float>(rng.uniform(0.9, 1.3)) : 170.0f);
    def.kindA = EndKind::Hooked;
    def.mode = wall && rng.below(2) ? RopeMode::Rod : RopeMode::Rope;
    def.metric = rng.below(2) ? Metric::Magnitude : Metric::Manhattan;
    if (rng.below(2)) def.friction = fromF<T>(0.96f);
    if (!tw.make(def)) return tw.problem.empty() ? "" : tw.where + ": " + tw.problem;
    const Vec2<T> gravity{fromF<T>(0.0f), fromF<T>(kUmiharaGravity)};
    for (int f = 0; f < frames && tw.problem.empty(); ++f) {
        if (rng.below(40) == 0) { // a small nudge toward or away from the wall, along the floor
            const float s = static_cast<float>(std::exp(rng.uniform(std::log(0.01), std::log(3.0))));
            const Vec2<T> v = fromF<T>(Vec2<float>{rng.below(2) ? s : -s, wall ? 0.0f : -s * 0.1f});
            tw.apply("nudge", [&](BasicRope<T, B>& r) { (void)r.setVelocity(RopeEnd::B, v); });
        }
        if (f == frames / 2) tw.copyNow();
        tw.step(gravity, "frame " + std::to_string(f));
    }
    return tw.problem;
}

// ---------------------------------------------------------------------------------------------
// Pressed into faces: ends resting on floors, pushed into walls and ceilings, sliding to the
// faces' ends, next to slopes (the resting certificate, certificate.hpp faceStop)

/// 40 x 13 tiles of 8 px: a floor (top y = 88 px) with a pit (x 24..48 px, floor y = 96 px), a
/// two-tile step (x 152..168 px, top y = 72 px), a bump of two slopes, a ramp up to a ledge, a
/// block under the ceiling with sloped ends, walls at x = 8 and 312 px, the ceiling at y = 8 px.
TileMap facesMap() {
    static constexpr const char* kRows = "########################################\n"
                                         "#......................................#\n"
                                         "#......................................#\n"
                                         "#........#####..........r#####7........#\n"
                                         "#......................................#\n"
                                         "#......................................#\n"
                                         "#......................................#\n"
                                         "#......................................#\n"
                                         "#......................................#\n"
                                         "#..................##..................#\n"
                                         "#.........../\\.....##........../########\n"
                                         "####...#################################\n"
                                         "########################################\n";
    return TileMap::fromAscii(kRows, 8, "faces").value();
}

/// A point on the face below, above, left or right (side 0..3) of a random free point, moved by
/// a few ulps or a fraction of a px off the face (or onto a grid line along it), px.
template <class T>
bool pointOnFace(Random& rng, const TileMap& map, int side, Vec2<T>& out) {
    using S = ScalarTraits<T>;
    Vec2<float> p{};
    if (!randomFreeSpot<T>(rng, map, p)) return false;
    const int dx = side == 2 ? -1 : side == 3 ? 1 : 0, dy = side == 0 ? 1 : side == 1 ? -1 : 0;
    // Walk to the face: the first solid tile that way, the point on its near side.
    int cx = static_cast<int>(std::floor(p.x / 8.0f)), cy = static_cast<int>(std::floor(p.y / 8.0f));
    while (cx > 0 && cy > 0 && cx < map.width() - 1 && cy < map.height() - 1 && !map.solid(cx + dx, cy + dy)) {
        cx += dx;
        cy += dy;
    }
    if (dx != 0) p.x = static_cast<float>(dx > 0 ? (cx + 1) * 8 : cx * 8);
    if (dy != 0) p.y = static_cast<float>(dy > 0 ? (cy + 1) * 8 : cy * 8);
    out = fromF<T>(p);
    T& across = dx != 0 ? out.x : out.y;
    T& along = dx != 0 ? out.y : out.x;
    static constexpr float kOff[] = {0.0f, 0.0f, 0.0f, 0.25f, 2.0f}; // px off the face, away from it
    const int k = static_cast<int>(rng.below(7));
    if (k < 5) across = across - fromF<T>(kOff[k] * static_cast<float>(dx + dy));
    if (k == 5) across = S::stepUlp(across, -(dx + dy)); // an ulp off the face
    if (k == 6) across = S::stepUlp(across, dx + dy);    // an ulp into it (refused, or free by a crack)
    if (rng.below(4) == 0) along = fromF<T>(std::round(toF(along) / 8.0f) * 8.0f); // on a vertex
    if (rng.below(4) == 0) along = S::stepUlp(along, rng.below(2) ? 1 : -1);
    return freePoint(map, toFv(out));
}

template <class T, class B>
std::string runFaces(std::uint64_t seed, int frames) {
    using S = ScalarTraits<T>;
    Random rng(seed);
    TileMap map = facesMap();
    RopeTwin<T, B> tw;
    tw.map = &map;
    // Gravity into one face: mostly the floor, else a wall or the ceiling (one side each).
    const int side = rng.below(2) ? 0 : 1 + static_cast<int>(rng.below(3));
    const float g = kUmiharaGravity;
    const Vec2<float> gf = side == 0   ? Vec2<float>{0.0f, g}
                           : side == 1 ? Vec2<float>{static_cast<float>(rng.uniform(-0.1, 0.1)), -g}
                                       : Vec2<float>{side == 2 ? -g : g, static_cast<float>(rng.uniform(0.0, 0.2))};
    const Vec2<T> gravity = fromF<T>(gf);
    const bool bothFree = rng.below(2) == 0;
    RopeDef<T> def;
    if (!pointOnFace<T>(rng, map, side, def.endB)) return "";
    Vec2<float> hook{};
    if (bothFree ? !pointOnFace<T>(rng, map, side, def.endA) : !randomFreeSpot<T>(rng, map, hook)) return "";
    if (!bothFree) def.endA = fromF<T>(hook);
    const Vec2<float> a = toFv(def.endA), b = toFv(def.endB);
    if (!freeSegment(map, a, b)) return "";
    tw.where = "faces seed " + std::to_string(seed) + " (side " + std::to_string(side) +
               (bothFree ? ", both free)" : ", hooked)");
    const float dist = std::hypot(b.x - a.x, b.y - a.y);
    def.length = fromF<T>(std::max(4.0f, dist * static_cast<float>(rng.uniform(0.8, 1.5))));
    def.kindA = !bothFree ? EndKind::Hooked : EndKind::Free;
    def.mode = rng.below(3) ? RopeMode::Rope : RopeMode::Rod;
    def.metric = rng.below(2) ? Metric::Magnitude : Metric::Manhattan;
    def.divide = rng.below(2) ? Divide::Exact : Divide::Table;
    if (rng.below(2)) def.friction = fromF<T>(0.96f);
    if (!tw.make(def)) return tw.problem.empty() ? "" : tw.where + ": " + tw.problem;
    for (int f = 0; f < frames && tw.problem.empty(); ++f) {
        if (rng.below(25) == 0) { // a push along or off the face: slides to its ends, into pits
            const float s = static_cast<float>(std::exp(rng.uniform(std::log(0.01), std::log(12.0))));
            const float sg = rng.below(2) ? s : -s;
            const Vec2<float> v = side <= 1 ? Vec2<float>{sg, 0.0f} : Vec2<float>{0.0f, sg};
            const RopeEnd e = bothFree && rng.below(2) ? RopeEnd::A : RopeEnd::B;
            tw.apply("push", [&](BasicRope<T, B>& r) { (void)r.setVelocity(e, fromF<T>(v)); });
        }
        if (rng.below(60) == 0) { // a drive an ulp along the face
            const Vec2<T> at = tw.on->end(RopeEnd::B).position;
            const int dir = rng.below(2) ? 1 : -1;
            const Vec2<T> to = side <= 1 ? Vec2<T>{S::stepUlp(at.x, dir), at.y} : Vec2<T>{at.x, S::stepUlp(at.y, dir)};
            tw.drive(RopeEnd::B, to, "ulp drive");
        }
        if (f == frames / 2) tw.copyNow();
        tw.step(gravity, "frame " + std::to_string(f));
    }
    return tw.problem;
}

/// A rope lying on the faces map's floor (y = 88 px) between the step's wall (x = 168 px) and the
/// ramp (x = 248 px), both ends free and sliding along it into the wall, the corner and the
/// slope, from exact and ulp-perturbed spots.
template <class T, class B>
std::string runSliding(std::uint64_t seed, int frames) {
    using S = ScalarTraits<T>;
    Random rng(seed);
    TileMap map = facesMap();
    RopeTwin<T, B> tw(map, "sliding seed " + std::to_string(seed));
    RopeDef<T> def;
    const float xa = static_cast<float>(rng.uniform(170.0, 200.0)), xb = static_cast<float>(rng.uniform(205.0, 245.0));
    def.endA = fromF<T>(Vec2<float>{xa, 88.0f});
    def.endB = fromF<T>(Vec2<float>{xb, 88.0f});
    if (rng.below(3) == 0) def.endB.x = S::stepUlp(def.endB.x, rng.below(2) ? 1 : -1);
    if (rng.below(3) == 0) def.endA.y = S::stepUlp(def.endA.y, -1); // an ulp above the floor
    const float speed = static_cast<float>(rng.uniform(-1.5, 1.5));
    def.velocityA = fromF<T>(Vec2<float>{speed, 0.0f});
    def.velocityB = fromF<T>(Vec2<float>{rng.below(2) ? speed : -speed, 0.0f});
    def.length = fromF<T>((xb - xa) * static_cast<float>(rng.uniform(0.9, 1.3)));
    def.mode = rng.below(2) ? RopeMode::Rope : RopeMode::Rod;
    def.metric = rng.below(2) ? Metric::Magnitude : Metric::Manhattan;
    if (rng.below(2)) def.friction = fromF<T>(0.96f);
    if (!tw.make(def)) return tw.problem.empty() ? "" : tw.where + ": " + tw.problem;
    const Vec2<T> gravity = fromF<T>(Vec2<float>{0.0f, kUmiharaGravity});
    for (int f = 0; f < frames && tw.problem.empty(); ++f) tw.step(gravity, "frame " + std::to_string(f));
    return tw.problem;
}

// ---------------------------------------------------------------------------------------------
// Map edits mid-run: tiles set and cleared next to a quietly swinging end and under its sweep

struct EditCase {
    bool keepValid = true; ///< undo an edit that puts a tile under the rope (then check exactly)
    int frames = 400;
};

template <class T, class B>
std::string runEdits(std::uint64_t seed, const EditCase& ec) {
    Random rng(seed);
    TileMap map = TileMap::create(48, 36, 8).value();
    for (int x = 20; x <= 27; ++x) map.setSolid(x, 0, true); // the ceiling the hook is under
    RopeTwin<T, B> tw;
    tw.map = &map;
    tw.exact = ec.keepValid;
    tw.where = "edits seed " + std::to_string(seed) + (ec.keepValid ? "" : " (tiles may land on the rope)");
    const float len = static_cast<float>(rng.uniform(40.0, 180.0));
    RopeDef<T> def;
    def.endA = fromF<T>(Vec2<float>{192.0f, 8.0f});
    def.endB = fromF<T>(Vec2<float>{192.0f + len * (rng.below(2) ? 1.0f : -1.0f), 8.0f});
    def.length = fromF<T>(len);
    def.kindA = EndKind::Hooked;
    def.metric = rng.below(2) ? Metric::Magnitude : Metric::Manhattan;
    def.mode = rng.below(2) ? RopeMode::Rod : RopeMode::Rope;
    if (!tw.make(def)) return tw.problem.empty() ? "" : tw.where + ": " + tw.problem;
    const Vec2<T> gravity{fromF<T>(0.0f), fromF<T>(kUmiharaGravity)};
    const int copyAt = static_cast<int>(rng.below(static_cast<std::uint64_t>(ec.frames)));
    for (int f = 0; f < ec.frames && tw.problem.empty(); ++f) {
        if (f == copyAt) tw.copyNow();
        if (rng.below(4) == 0) {
            const Vec2<float> end = toFv(tw.on->endB().position);
            const Vec2<float> vel = toFv(tw.on->endB().velocity());
            Vec2<T> pivT{}, befT{};
            bool bend = false;
            pivotOf(*tw.on, RopeEnd::B, pivT, befT, bend);
            const Vec2<float> piv = toFv(pivT);
            Vec2<float> at{};
            switch (rng.below(4)) {
            case 0: // next to the end
                at = {end.x + 8.0f * static_cast<float>(static_cast<int>(rng.below(5)) - 2),
                      end.y + 8.0f * static_cast<float>(static_cast<int>(rng.below(5)) - 2)};
                break;
            case 1: { // where the end is going
                const float k = static_cast<float>(rng.uniform(0.5, 4.0));
                at = {end.x + vel.x * k, end.y + vel.y * k};
                break;
            }
            default: { // under the region its segment sweeps (between the pivot and the end, and ahead)
                const float u = static_cast<float>(rng.uniform(0.1, 1.3));
                const Vec2<float> ahead{end.x + vel.x * 2.0f, end.y + vel.y * 2.0f};
                const float w = static_cast<float>(rng.uniform(0.0, 1.0));
                at = {piv.x + ((1 - w) * end.x + w * ahead.x - piv.x) * u,
                      piv.y + ((1 - w) * end.y + w * ahead.y - piv.y) * u};
                break;
            }
            }
            const int cx = static_cast<int>(std::floor(at.x / 8.0f)), cy = static_cast<int>(std::floor(at.y / 8.0f));
            if (cx >= 0 && cy >= 1 && cx < map.width() && cy < map.height()) {
                const bool was = map.solid(cx, cy);
                map.setSolid(cx, cy, !was);
                if (ec.keepValid && !exact::checkRope(map, *tw.on).empty()) map.setSolid(cx, cy, was);
            }
        }
        if (rng.below(60) == 0) { // now and then a push, slow or fast
            const float s = hardSpeed(rng) * 0.01f;
            const Vec2<T> v =
                fromF<T>(Vec2<float>{static_cast<float>(rng.uniform(-s, s)), static_cast<float>(rng.uniform(-s, s))});
            tw.apply("push", [&](BasicRope<T, B>& r) { (void)r.setVelocity(RopeEnd::B, v); });
        }
        tw.step(gravity, "frame " + std::to_string(f));
    }
    return tw.problem;
}

using FloatRing = BendRing<Bend<float>, kRetroBends>;
using FixedRing = BendRing<Bend<Fixed>, kRetroBends>;
using FixedDeque = std::deque<Bend<Fixed>>;
using FloatDeque = std::deque<Bend<float>>;

} // namespace

// =============================================================================================
// 1. Lockstep, the shared scene

TEST(Certificate, SharedSceneMatchesExactSweepEveryFrameFloat) {
    for (Metric m : {Metric::Magnitude, Metric::Manhattan})
        for (Divide d : {Divide::Exact, Divide::Table}) {
            const SharedResult r = runShared<float, FloatDeque>(4, bench::kSharedFrames, m, d, true);
            EXPECT_EQ(r.problem, "") << "metric " << int(m) << " divide " << int(d);
            EXPECT_EQ(r.framesCompared, std::uint64_t(bench::kSharedFrames));
            EXPECT_GT(r.events, 0u) << "the scene no longer wraps: it tests nothing";
        }
}

TEST(Certificate, SharedSceneMatchesExactSweepEveryFrameFixed) {
    for (Metric m : {Metric::Magnitude, Metric::Manhattan})
        for (Divide d : {Divide::Exact, Divide::Table}) {
            const SharedResult deque = runShared<Fixed, FixedDeque>(4, bench::kSharedFrames, m, d, true);
            EXPECT_EQ(deque.problem, "") << "deque, metric " << int(m) << " divide " << int(d);
            EXPECT_GT(deque.events, 0u);
            const SharedResult ring = runShared<Fixed, FixedRing>(4, bench::kSharedFrames, m, d, true);
            EXPECT_EQ(ring.problem, "") << "ring, metric " << int(m) << " divide " << int(d);
            EXPECT_GT(ring.events, 0u);
        }
}

// =============================================================================================
// 2. The certificate is alive: in the shared scene most end moves skip the sweep

TEST(Certificate, SharedSceneAnswersMostMovesQuietly) {
    // End A is locked, end B moves twice a frame (integrate and solve).
    const std::uint64_t moves = 2u * bench::kSharedFrames;
    auto expectQuiet = [&](const SharedResult& r, const char* what) {
        ASSERT_EQ(r.problem, "") << what;
        for (std::size_t i = 0; i < r.quiet.size(); ++i)
            EXPECT_GE(r.quiet[i] * 10, moves * 9)
                << what << ": rope " << i << " had " << r.quiet[i] << " quiet moves of " << moves;
    };
    expectQuiet(runShared<float, FloatDeque>(4, bench::kSharedFrames, Metric::Magnitude, Divide::Exact, false),
                "float, Magnitude");
    expectQuiet(runShared<float, FloatDeque>(4, bench::kSharedFrames, Metric::Manhattan, Divide::Exact, false),
                "float, Manhattan");
    expectQuiet(runShared<Fixed, FixedRing>(4, bench::kSharedFrames, Metric::Manhattan, Divide::Table, false),
                "retro (Q16.16, ring, Manhattan, table)");
}

TEST(Certificate, OffCountsNoQuietMoves) {
    const bench::SharedLayout layout = bench::makeSharedLayout(1);
    RopeDef<float> def = sharedRope<float>(layout.hooks[0], Metric::Magnitude, Divide::Exact);
    def.certificates = false;
    Rope rope = Rope::create(def, &layout.map).value();
    for (int f = 0; f < 100; ++f) rope.step(StepContext<float>{{0.0f, bench::kGravity}, &layout.map});
    EXPECT_EQ(rope.quietMoves(), 0u);
}

// =============================================================================================
// 1. Lockstep, random caves (and 3: the exact checker on some of them)

TEST(Certificate, RandomCavesMatchExactSweepFloat) { caveSweep<float, FloatDeque>(1, 60, CaveCase{8, 90, false}); }

TEST(Certificate, RandomCavesMatchExactSweepFloatRing) {
    caveSweep<float, FloatRing>(1001, 20, CaveCase{8, 90, false});
}

TEST(Certificate, RandomCavesMatchExactSweepFixed) {
    caveSweep<Fixed, FixedDeque>(2001, 25, CaveCase{8, 90, false});
    caveSweep<Fixed, FixedRing>(3001, 25, CaveCase{8, 90, false});
}

TEST(Certificate, RandomCavesStayExactWithCertificates) {
    caveSweep<float, FloatDeque>(4001, 12, CaveCase{6, 80, true});
    caveSweep<Fixed, FixedRing>(5001, 12, CaveCase{6, 80, true});
}

// =============================================================================================
// 1 and 3. Adversarial motions, judged by lockstep and by the exact checker after each operation

TEST(Certificate, HardMotionsMatchExactSweepAndStayExactFloat) { hardSweep<float, FloatDeque>(10001, 50, HardScene{}); }

TEST(Certificate, HardMotionsOnUnwrapLinesAndCornerRaysMatchExactSweep) {
    hardSweep<float, FloatDeque>(11001, 25, HardScene{false, 24, 2});
    hardSweep<float, FloatDeque>(12001, 25, HardScene{false, 24, 3});
}

TEST(Certificate, HardMotionsThroughPivotsAndVerticesMatchExactSweep) {
    hardSweep<float, FloatDeque>(13001, 25, HardScene{false, 24, 4});
    hardSweep<float, FloatDeque>(14001, 25, HardScene{false, 24, 5});
    hardSweep<float, FloatDeque>(15001, 25, HardScene{false, 24, 6});
}

TEST(Certificate, HardMotionsAtPinchPointsMatchExactSweep) { hardSweep<float, FloatDeque>(16001, 40, HardScene{true}); }

TEST(Certificate, HardMotionsMatchExactSweepFixed) {
    hardSweep<Fixed, FixedDeque>(17001, 30, HardScene{});
    hardSweep<Fixed, FixedRing>(18001, 30, HardScene{true});
}

TEST(Certificate, EndsRestingOnFloorsAndHangingAlongWallsMatchExactSweep) {
    certificateSweep(20001, 40, "resting ropes", [](std::uint64_t s) { return runResting<float, FloatDeque>(s, 300); });
    certificateSweep(21001, 20, "resting ropes (Q16.16)",
                     [](std::uint64_t s) { return runResting<Fixed, FixedRing>(s, 300); });
}

TEST(Certificate, EndsPressedIntoFacesMatchExactSweep) {
    certificateSweep(25001, 60, "ends pressed into faces",
                     [](std::uint64_t s) { return runFaces<float, FloatDeque>(s, 240); });
    certificateSweep(26001, 30, "ends pressed into faces (Q16.16)",
                     [](std::uint64_t s) { return runFaces<Fixed, FixedRing>(s, 240); });
    certificateSweep(27001, 30, "ropes sliding on a floor",
                     [](std::uint64_t s) { return runSliding<float, FloatDeque>(s, 200); });
    certificateSweep(28001, 30, "ropes sliding on a floor (Q16.16)",
                     [](std::uint64_t s) { return runSliding<Fixed, FixedRing>(s, 200); });
}

TEST(Certificate, EndRestingOnAFloorMovesQuietly) {
    // A free rope lying on the faces map's floor (y = 88 px), both ends sliding slowly, off the
    // grid lines: each frame gravity presses both into the floor, and the resting certificate
    // (faceStop) answers those moves, not the exact code.
    TileMap map = facesMap();
    RopeDef<float> def{.endA = {201.5f, 88.0f},
                       .endB = {231.5f, 88.0f},
                       .velocityA = {0.05f, 0.0f},
                       .velocityB = {0.05f, 0.0f},
                       .length = 30.0f,
                       .mode = RopeMode::Rope};
    Rope rope = Rope::create(def, &map).value();
    const StepContext<float> ctx{{0.0f, kUmiharaGravity}, &map};
    for (int f = 0; f < 20; ++f) rope.step(ctx);
    const std::uint64_t quiet = rope.quietMoves(), blocks = rope.stats().endBlocks;
    const int frames = 100;
    for (int f = 0; f < frames; ++f) rope.step(ctx);
    EXPECT_EQ(rope.endA().position.y, 88.0f);
    EXPECT_EQ(rope.endB().position.y, 88.0f);
    EXPECT_EQ(rope.stats().endBlocks - blocks, std::uint64_t(2 * frames)) << "each end pressed into the floor";
    EXPECT_GE(rope.quietMoves() - quiet, std::uint64_t(2 * frames)) << "the presses went to the exact code";
}

// =============================================================================================
// 1. Map edits mid-run (TileMap::stamp must invalidate the certificates)

TEST(Certificate, TileEditsNextToASwingingEndMatchExactSweep) {
    certificateSweep(30001, 30, "edited maps",
                     [](std::uint64_t s) { return runEdits<float, FloatDeque>(s, EditCase{}); });
    certificateSweep(31001, 15, "edited maps (Q16.16)",
                     [](std::uint64_t s) { return runEdits<Fixed, FixedRing>(s, EditCase{}); });
}

TEST(Certificate, TilesSetOnTheRopeItselfMatchExactSweep) {
    certificateSweep(32001, 30, "edited maps", [](std::uint64_t s) {
        return runEdits<float, FloatDeque>(s, EditCase{false, 400});
    });
}

TEST(Certificate, TileSetWhereAQuietEndIsGoingStopsIt) {
    // A pendulum that has been swinging quietly for a while; a tile set right in its way must
    // stop it exactly as the certificate-off rope is stopped, on the very next move.
    TileMap map = TileMap::create(48, 36, 8).value();
    map.setSolid(24, 0, true);
    RopeTwin<float, FloatDeque> tw(map, "tile in the way");
    RopeDef<float> def{
        .endA = {196.0f, 8.0f}, .endB = {196.0f + 120.0f, 8.0f}, .length = 120.0f, .kindA = EndKind::Hooked};
    ASSERT_TRUE(tw.make(def));
    const Vec2<float> g{0.0f, kUmiharaGravity};
    for (int f = 0; f < 30; ++f) tw.step(g);
    const std::uint64_t quietBefore = tw.on->quietMoves();
    EXPECT_GT(quietBefore, 20u) << "the swing should be answered by certificates";
    for (int round = 0; round < 20 && tw.problem.empty(); ++round) {
        // Just ahead of the end, in the cell it moves into next.
        const Vec2<float> p = tw.on->endB().position, v = tw.on->endB().velocity();
        const int cx = static_cast<int>(std::floor((p.x + v.x * 1.5f) / 8.0f));
        const int cy = static_cast<int>(std::floor((p.y + v.y * 1.5f) / 8.0f));
        map.setSolid(cx, cy, true);
        if (!exact::checkRope(map, *tw.on).empty()) map.setSolid(cx, cy, false);
        for (int f = 0; f < 6; ++f) tw.step(g, "round " + std::to_string(round) + " frame " + std::to_string(f));
        // Cleared again unless the rope now bends on it (clearing would leave a bend in the air).
        map.setSolid(cx, cy, false);
        if (!exact::checkRope(map, *tw.on).empty()) map.setSolid(cx, cy, true);
        for (int f = 0; f < 6; ++f) tw.step(g, "round " + std::to_string(round) + " after, frame " + std::to_string(f));
    }
    EXPECT_EQ(tw.problem, "");
    EXPECT_GT(tw.on->stats().endBlocks + tw.on->stats().wraps, 0u) << "the tiles never got in the way";
}

TEST(Certificate, MapSwappedUnderARopeMatchesExactSweep) {
    // The same rope stepped with one map, then a copy of it (same stamp), then the copy edited,
    // then the first again, then no map at all, then the first map.
    TileMap first = TileMap::create(48, 36, 8).value();
    first.setSolid(24, 0, true);
    TileMap second = first;
    RopeTwin<float, FloatDeque> tw(first, "map swap");
    RopeDef<float> def{.endA = {196.0f, 8.0f}, .endB = {300.0f, 8.0f}, .length = 104.0f, .kindA = EndKind::Hooked};
    ASSERT_TRUE(tw.make(def));
    const Vec2<float> g{0.0f, kUmiharaGravity};
    for (int round = 0; round < 40 && tw.problem.empty(); ++round) {
        for (int f = 0; f < 5; ++f) tw.step(g);
        tw.map = &second;
        for (int f = 0; f < 5; ++f) tw.step(g);
        const Vec2<float> p = tw.on->endB().position;
        second.setSolid(static_cast<int>(p.x / 8.0f) + 1, static_cast<int>(p.y / 8.0f), round % 2 == 0);
        tw.exact = false; // the edited copy may hold a tile on the rope
        for (int f = 0; f < 5; ++f) tw.step(g);
        tw.map = &first;
        tw.apply("step without a map", [&](Rope& r) { r.step(StepContext<float>{g, nullptr}); });
        for (int f = 0; f < 5; ++f) tw.step(g);
        second = first;
    }
    EXPECT_EQ(tw.problem, "");
}

// =============================================================================================
// 1. A move to the point the end is at, with a zero of the other sign: the exact code leaves the
// end where it is (clipMotion stops at once when target == start), so the certificate must too

TEST(Certificate, StillEndKeepsItsNegativeZero) {
    // Zero gravity, end B at rest at x = -0: integrate's target is (+0, 40) (−0 + +0 is +0),
    // equal to the start as a value but not as bits.
    TileMap map = TileMap::create(20, 20, 8).value();
    map.setSolid(10, 10, true);
    WorldDef<float> wd;
    wd.gravity = {0.0f, 0.0f};
    WorldTwin<World> twin(wd, map);
    RopeDef<float> def{.endA = {40.0f, 40.0f}, .endB = {-0.0f, 40.0f}, .length = 40.0f, .kindA = EndKind::Hooked};
    ASSERT_TRUE(twin.add(def));
    for (int f = 0; f < 3; ++f) {
        twin.step();
        EXPECT_EQ(twin.diff(), "") << "frame " << f;
    }
}

TEST(Certificate, DriveOntoItsOwnPointWithTheOtherZeroKeepsTheBits) {
    TileMap map = TileMap::create(20, 20, 8).value();
    map.setSolid(10, 10, true);
    RopeTwin<float, FloatDeque> tw(map, "drive to -0");
    RopeDef<float> def{.endA = {40.0f, 40.0f}, .endB = {0.0f, 40.0f}, .length = 40.0f, .kindA = EndKind::Hooked};
    ASSERT_TRUE(tw.make(def));
    tw.drive(RopeEnd::B, {-0.0f, 40.0f}, "drive B from (+0, 40) to (-0, 40)");
    tw.drive(RopeEnd::B, {0.0f, 40.0f}, "and back to (+0, 40)");
    EXPECT_EQ(tw.problem, "");
}

// =============================================================================================
// The long sweeps (ctest label `slow`)

TEST(CertificateSlow, RandomCavesMatchExactSweep) {
    caveSweep<float, FloatDeque>(100001, 400, CaveCase{12, 300, false});
    caveSweep<float, FloatRing>(110001, 100, CaveCase{12, 300, false});
    caveSweep<Fixed, FixedDeque>(120001, 150, CaveCase{12, 300, false});
    caveSweep<Fixed, FixedRing>(130001, 150, CaveCase{12, 300, false});
    caveSweep<float, FloatDeque>(140001, 100, CaveCase{8, 200, true});
}

TEST(CertificateSlow, HardMotionsMatchExactSweepAndStayExact) {
    hardSweep<float, FloatDeque>(200001, 600, HardScene{false, 40});
    hardSweep<float, FloatDeque>(210001, 300, HardScene{true, 40});
    for (int focus = 2; focus <= 6; ++focus)
        hardSweep<float, FloatDeque>(220001 + 1000 * static_cast<std::uint64_t>(focus), 150,
                                     HardScene{false, 32, focus});
    hardSweep<Fixed, FixedRing>(230001, 300, HardScene{false, 40});
    hardSweep<Fixed, FixedDeque>(240001, 300, HardScene{true, 40});
}

TEST(CertificateSlow, RestingEditedAndSharedRunsMatchExactSweep) {
    certificateSweep(300001, 300, "resting ropes",
                     [](std::uint64_t s) { return runResting<float, FloatDeque>(s, 900); });
    certificateSweep(310001, 150, "resting ropes (Q16.16)",
                     [](std::uint64_t s) { return runResting<Fixed, FixedDeque>(s, 900); });
    certificateSweep(320001, 300, "edited maps", [](std::uint64_t s) {
        return runEdits<float, FloatDeque>(s, EditCase{true, 900});
    });
    certificateSweep(330001, 300, "edited maps (raw)", [](std::uint64_t s) {
        return runEdits<float, FloatRing>(s, EditCase{false, 900});
    });
    certificateSweep(340001, 150, "edited maps (Q16.16)", [](std::uint64_t s) {
        return runEdits<Fixed, FixedRing>(s, EditCase{true, 900});
    });
    certificateSweep(350001, 300, "ends pressed into faces",
                     [](std::uint64_t s) { return runFaces<float, FloatDeque>(s, 600); });
    certificateSweep(360001, 150, "ends pressed into faces (Q16.16)",
                     [](std::uint64_t s) { return runFaces<Fixed, FixedDeque>(s, 600); });
    const SharedResult many =
        runShared<float, FloatDeque>(64, 3 * bench::kSharedFrames, Metric::Magnitude, Divide::Exact, false);
    EXPECT_EQ(many.problem, "");
}

// A rope thrown free (both ends, no bend) falling through open space at 80 px a frame, ten tiles,
// more than a box grows: its moves must still be proven quiet (the pair certificate), and give
// the bits of the exact path.
template <class T>
void expectFallQuiet(const char* what) {
    TileMap map = TileMap::create(40, 1500, 8).value(); // 12 000 px of fall, under Q16.16's range
    for (int x = 0; x < 40; ++x) map.setSolid(x, 0, true);
    RopeTwin<T> tw(map, what);
    RopeDef<T> def{.endA = fromF<T>(Vec2<float>{100.0f, 40.0f}),
                   .endB = fromF<T>(Vec2<float>{180.0f, 50.0f}),
                   .velocityA = fromF<T>(Vec2<float>{0.5f, 0.0f}),
                   .length = fromF<T>(90.0f),
                   .metric = Metric::Manhattan,
                   .divide = Divide::Table};
    ASSERT_TRUE(tw.make(def)) << tw.problem;
    const Vec2<T> gravity{fromF<T>(0.0f), fromF<T>(kUmiharaGravity)};
    for (int f = 0; f < 200 && tw.problem.empty(); ++f) tw.step(gravity, "frame " + std::to_string(f));
    ASSERT_EQ(tw.problem, "");
    const std::uint64_t before = tw.on->quietMoves();
    for (int f = 200; f < 280 && tw.problem.empty(); ++f) tw.step(gravity, "frame " + std::to_string(f));
    ASSERT_EQ(tw.problem, "");
    const float speed = toF(tw.on->endB().position.y) - toF(tw.on->endB().previous.y);
    EXPECT_GT(speed, 40.0f) << what << ": the rope should be falling faster than a box grows";
    // Each end's fall (integrate) is quiet every frame; the solve moves the ends on some frames
    // only (float often finds no correction to make).
    EXPECT_GE(tw.on->quietMoves() - before, 80u * 2u) << what;
}

TEST(Certificate, AFreeRopeFallingFastMovesQuietly) {
    expectFallQuiet<float>("float");
    expectFallQuiet<Fixed>("Q16.16");
}

// v moved by −3 to +3 ulps, at random (v under 10^4 px in magnitude).
float ulpsOff(Random& rng, float v) {
    for (int k = static_cast<int>(rng.below(7)) - 3; k != 0; k += k > 0 ? -1 : 1)
        v = std::nextafter(v, k > 0 ? 1e4f : -1e4f);
    return v;
}

// Drives end e to (x, y), each a few ulps off (ulpsOff).
template <class T>
void driveOff(RopeTwin<T>& tw, Random& rng, RopeEnd e, float x, float y) {
    const Vec2<float> target{ulpsOff(rng, x), ulpsOff(rng, y)};
    tw.drive(e, {fromF<T>(target.x), fromF<T>(target.y)}, "drive to " + vecText(target));
}

// Adds a finished seed's quiet moves to quiet; false (and a failure) when it found a problem.
template <class T>
bool tallyQuiet(const RopeTwin<T>& tw, std::uint64_t& quiet) {
    EXPECT_EQ(tw.problem, "");
    if (!tw.problem.empty()) return false;
    quiet += tw.on->quietMoves();
    return true;
}

// A rod wound round a lone tile, its end pressed against the tile's right face, 1.6 px above the
// last bend (48, 64) and in line with it and the face's far corner (48, 56), as the cave
// benchmark's ropes come to rest: no open cone about the bend holds the end, but the cone with
// the face's line as a ray, short of the corner, does. Its moves must be quiet, with the bits of
// the exact path.
RopeDef<float> woundRod() {
    RopeDef<float> def{.endA = {60.0f, 40.0f},
                       .endB = {48.0f, 62.4f},
                       .bends = {{40.0f, 56.0f}, {40.0f, 64.0f}, {48.0f, 64.0f}},
                       .length = std::sqrt(20.0f * 20.0f + 16.0f * 16.0f) + 8.0f + 8.0f + 1.6f,
                       .kindA = EndKind::Hooked};
    return def;
}

TileMap loneTileMap() {
    TileMap map = TileMap::create(16, 16, 8).value();
    map.setSolid(5, 7, true); // px 40..48 × 56..64
    return map;
}

TEST(Certificate, AnEndOnAFaceInLineWithItsBendAndTheFacesFarCornerMovesQuietly) {
    TileMap map = loneTileMap();
    RopeTwin<float> tw(map, "end on a face");
    ASSERT_TRUE(tw.make(woundRod())) << tw.problem;
    const Vec2<float> gravity{0.0f, kUmiharaGravity};
    for (int f = 0; f < 20 && tw.problem.empty(); ++f) tw.step(gravity, "frame " + std::to_string(f));
    ASSERT_EQ(tw.problem, "");
    const std::uint64_t before = tw.on->quietMoves();
    const int frames = 100;
    for (int f = 20; f < 20 + frames && tw.problem.empty(); ++f) tw.step(gravity, "frame " + std::to_string(f));
    ASSERT_EQ(tw.problem, "");
    ASSERT_EQ(tw.on->bends().size(), 3u) << "the rod should stay wound";
    EXPECT_EQ(tw.on->endB().position.x, 48.0f) << "the end should stay on the face";
    EXPECT_GT(tw.on->endB().position.y, 56.0f);
    EXPECT_LT(tw.on->endB().position.y, 64.0f);
    EXPECT_GE(tw.on->quietMoves() - before, std::uint64_t(frames)) << "the end's moves went to the exact code";
}

// The same rod's end driven along the face's line and a few ulps either side of it, to the
// bend, to the far corner and past it, exactly and by a few ulps, with frames between: the cone
// whose ray the face's line is must answer only what the exact path finds quiet.
TEST(Certificate, MotionsAlongAFaceThroughItsFarCornerMatchExactSweep) {
    TileMap map = loneTileMap();
    std::uint64_t quiet = 0;
    for (std::uint64_t seed = 1; seed <= 300; ++seed) {
        Random rng(seed);
        RopeTwin<float> tw(map, "seed " + std::to_string(seed));
        RopeDef<float> def = woundRod();
        def.mode = rng.below(2) ? RopeMode::Rod : RopeMode::Rope;
        ASSERT_TRUE(tw.make(def)) << tw.problem;
        auto ulps = [&](float v) { return ulpsOff(rng, v); };
        for (int op = 0; op < 40 && tw.problem.empty(); ++op) {
            static constexpr float kYs[] = {56.0f, 64.0f, 60.0f, 62.4f};
            const float x = rng.below(3) ? ulps(48.0f) : static_cast<float>(rng.uniform(44.0, 60.0));
            const float y = rng.below(2) ? ulps(kYs[rng.below(4)]) : static_cast<float>(rng.uniform(46.0, 66.0));
            if (rng.below(4) == 0)
                tw.step({0.0f, kUmiharaGravity}, "frame");
            else
                tw.drive(RopeEnd::B, {x, y}, "drive to " + vecText(Vec2<float>{x, y}));
        }
        ASSERT_EQ(tw.problem, "");
        quiet += tw.on->quietMoves();
    }
    EXPECT_GT(quiet, 1000u) << "the drives should be answered by certificates often";
}

// Both ends free, hung over the top-left corner (80, 80) of the tile px 80..88 × 80..88: A below
// it to the left, B right of it a little higher, so that the straight line between them crosses
// the tile; taut.
template <class T>
RopeDef<T> ropeOverCorner(Random& rng) {
    RopeDef<T> def;
    def.endA = {fromF<T>(static_cast<float>(rng.uniform(30.0, 50.0))),
                fromF<T>(static_cast<float>(rng.uniform(98.0, 110.0)))};
    def.bends = {{fromF<T>(80.0f), fromF<T>(80.0f)}};
    def.endB = {fromF<T>(static_cast<float>(rng.uniform(115.0, 130.0))),
                fromF<T>(static_cast<float>(rng.uniform(72.0, 78.0)))};
    auto span = [](Vec2<T> a, Vec2<T> b) { return std::hypot(toF(a.x) - toF(b.x), toF(a.y) - toF(b.y)); };
    def.length = fromF<T>(span(def.endA, def.bends[0]) + span(def.bends[0], def.endB));
    return def;
}

TileMap oneTileMap() {
    TileMap map = TileMap::create(40, 30, 8).value();
    map.setSolid(10, 10, true); // px 80..88 × 80..88
    return map;
}

// A rod over one corner with both ends free, swinging with no gravity: each end's pivot is the
// bend, and the point before it the other end, which moves every move. The cones are built for
// a region of the other end (its box, or the px around its motion) and hold while it stays
// there: most moves are quiet, with the bits of the exact path, in float and Q16.16.
template <class T>
void expectOneBendFreeQuiet(const char* scalar) {
    TileMap map = oneTileMap();
    std::uint64_t quiet = 0, moves = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        Random rng(seed);
        RopeTwin<T> tw(map, std::string(scalar) + " seed " + std::to_string(seed));
        RopeDef<T> def = ropeOverCorner<T>(rng);
        def.mode = RopeMode::Rod;
        def.velocityA = {fromF<T>(static_cast<float>(rng.uniform(-1.5, 1.5))),
                         fromF<T>(static_cast<float>(rng.uniform(0.0, 1.5)))};
        def.velocityB = {fromF<T>(static_cast<float>(rng.uniform(-1.5, 0.0))),
                         fromF<T>(static_cast<float>(rng.uniform(-1.5, 1.5)))};
        ASSERT_TRUE(tw.make(def)) << tw.where << ": " << tw.problem;
        for (int f = 0; f < 60 && tw.problem.empty() && tw.on->bends().size() == 1; ++f) {
            const std::uint64_t q = tw.on->quietMoves();
            tw.step({fromF<T>(0.0f), fromF<T>(0.0f)}, "frame " + std::to_string(f));
            if (tw.on->bends().size() != 1) break;
            quiet += tw.on->quietMoves() - q;
            moves += 4;
        }
        ASSERT_EQ(tw.problem, "") << tw.where;
    }
    EXPECT_GT(moves, 1000u) << scalar << ": the rods should keep their bend";
    EXPECT_GT(quiet * 2, moves) << scalar << ": " << quiet << " of " << moves << " moves quiet";
}

TEST(Certificate, OneBendWithBothEndsFreeMovesQuietly) {
    expectOneBendFreeQuiet<float>("float");
    expectOneBendFreeQuiet<Fixed>("Q16.16");
}

// The same rods' ends driven onto the unwrap line the other end makes through the bend, onto the
// bend, onto where the other end stands, and a few ulps off each, with frames between (and
// with gravity, so that the other end leaves its region): every answer must be the exact path's.
template <class T>
void oneBendFreeSweep(std::uint64_t first, int count, std::uint64_t minQuiet) {
    TileMap map = oneTileMap();
    certificateSweep(first, count, "ropes driven onto unwrap lines", [&](std::uint64_t seed) {
        Random rng(seed);
        RopeTwin<T> tw(map, "seed " + std::to_string(seed));
        RopeDef<T> def = ropeOverCorner<T>(rng);
        def.mode = rng.below(2) ? RopeMode::Rod : RopeMode::Rope;
        if (!tw.make(def)) return tw.where + ": refused: " + tw.problem;
        for (int op = 0; op < 40 && tw.problem.empty(); ++op) {
            if (tw.on->bends().size() != 1 || rng.below(4) == 0) {
                tw.step({fromF<T>(0.0f), fromF<T>(rng.below(2) ? kUmiharaGravity : 0.0f)}, "frame");
                continue;
            }
            const RopeEnd e = rng.below(2) ? RopeEnd::A : RopeEnd::B;
            const Vec2<float> p = toFv(tw.on->bends()[0].point), o = toFv(tw.on->end(otherEnd(e)).position);
            const Vec2<float> at = toFv(tw.on->end(e).position);
            float x = at.x + static_cast<float>(rng.uniform(-6.0, 6.0)),
                  y = at.y + static_cast<float>(rng.uniform(-6.0, 6.0));
            const int kind = static_cast<int>(rng.below(4));
            const float l = kind == 0 ? static_cast<float>(rng.uniform(0.2, 3.0)) : 0.0f;
            if (kind == 0) x = p.x + l * (p.x - o.x), y = p.y + l * (p.y - o.y); // on the unwrap line
            if (kind == 1) x = p.x, y = p.y;                                     // onto the bend
            if (kind == 2) x = o.x, y = o.y;                                     // onto the other end
            driveOff(tw, rng, e, x, y);
        }
        return tw.problem;
    });
    EXPECT_GT(quietTally(), minQuiet / kSanitizerScale) << "the drives should be answered by certificates often";
}

TEST(Certificate, OneBendFreeDrivesOntoUnwrapLinesMatchExactSweep) {
    oneBendFreeSweep<float>(1, 300, 1000);
    oneBendFreeSweep<Fixed>(1001, 150, 500);
}

// ---------------------------------------------------------------------------------------------
// Bendless pairs beside corners

// A two-tile column and a lone ceiling tile, as in the benchmarks' shared scene: convex corners at
// (176, 8), (184, 8), (240, 40), (256, 40), (240, 80) and (256, 80).
TileMap columnMap() {
    TileMap map = TileMap::create(44, 24, 8).value();
    map.setSolid(22, 0, true);
    for (int y = 5; y < 10; ++y) {
        map.setSolid(30, y, true);
        map.setSolid(31, y, true);
    }
    return map;
}

constexpr Vec2<float> kColumnCorners[] = {{176, 8}, {184, 8}, {240, 40}, {256, 40}, {240, 80}, {256, 80}};

// A bendless rope with both ends free, pulled taut or a little slack, by a scene `kind`: 0 hangs
// under the ceiling tile's face, 1 runs from above the column's corner down past it, 2 at random.
template <class T>
RopeDef<T> pairBeside(Random& rng, int kind) {
    RopeDef<T> def;
    const float y = 8.0f + static_cast<float>(rng.uniform(0.01, 1.0));
    Vec2<float> a{static_cast<float>(rng.uniform(177.0, 183.0)), y},
        b{static_cast<float>(rng.uniform(300.0, 340.0)), y};
    if (kind == 1) {
        a = {static_cast<float>(rng.uniform(250.0, 262.0)), static_cast<float>(rng.uniform(30.0, 39.0))};
        b = {static_cast<float>(rng.uniform(300.0, 330.0)), static_cast<float>(rng.uniform(90.0, 130.0))};
    }
    if (kind == 2) {
        a = {static_cast<float>(rng.uniform(200.0, 300.0)), static_cast<float>(rng.uniform(10.0, 38.0))};
        b = {static_cast<float>(rng.uniform(260.0, 340.0)), static_cast<float>(rng.uniform(20.0, 150.0))};
    }
    def.endA = fromF<T>(a);
    def.endB = fromF<T>(b);
    def.length = fromF<T>(std::hypot(a.x - b.x, a.y - b.y) * static_cast<float>(rng.uniform(1.0, 1.05)));
    def.metric = Metric::Manhattan;
    def.divide = Divide::Table;
    return def;
}

// Both ends free and no bend: each end's pivot is the other end, anywhere in its region, and
// the certificate holds while no convex corner lies in the hull of the end's box and that
// region; corners on the hull's boundary only while both ends stay strictly inside. Drives onto
// the corners, onto the lines from the other end through them (short of and past the corner),
// onto grid lines and whole px, a few ulps off each, with frames between: every answer must be
// the exact path's, and the exact checker must find the rope clear of every tile.
template <class T>
std::uint64_t pairBesideSweep(std::uint64_t first, std::uint64_t seeds) {
    TileMap map = columnMap();
    std::uint64_t quiet = 0;
    for (std::uint64_t seed = first; seed < first + seeds; ++seed) {
        Random rng(seed);
        RopeTwin<T> tw(map, "seed " + std::to_string(seed));
        // A random rope may run through the column, and is refused: draw again.
        const int kind = static_cast<int>(rng.below(3));
        bool made = false;
        for (int draw = 0; draw < 20 && !made; ++draw) {
            RopeDef<T> def = pairBeside<T>(rng, kind);
            def.mode = rng.below(2) ? RopeMode::Rod : RopeMode::Rope;
            made = tw.make(def);
        }
        if (!made) {
            ADD_FAILURE() << tw.where << ": 20 ropes refused: " << tw.problem;
            break;
        }
        for (int op = 0; op < 40 && tw.problem.empty(); ++op) {
            if (!tw.on->bends().empty() || rng.below(3) == 0) {
                tw.step({fromF<T>(0.0f), fromF<T>(rng.below(2) ? kUmiharaGravity : 0.0f)}, "frame");
                continue;
            }
            const RopeEnd e = rng.below(2) ? RopeEnd::A : RopeEnd::B;
            const Vec2<T> o = tw.on->end(e == RopeEnd::A ? RopeEnd::B : RopeEnd::A).position;
            const Vec2<T> at = tw.on->end(e).position;
            const Vec2<float> k = kColumnCorners[rng.below(6)];
            float x = toF(at.x) + static_cast<float>(rng.uniform(-4.0, 4.0)),
                  y = toF(at.y) + static_cast<float>(rng.uniform(-4.0, 4.0));
            const int kind = static_cast<int>(rng.below(5));
            if (kind == 0) x = k.x, y = k.y; // onto a corner
            if (kind == 1) {                 // onto the line from the other end through a corner
                const float l = static_cast<float>(rng.uniform(-0.5, 0.5));
                x = k.x + l * (k.x - toF(o.x));
                y = k.y + l * (k.y - toF(o.y));
            }
            if (kind == 2) { // onto a grid line
                float& c = rng.below(2) ? x : y;
                c = 8.0f * std::round(c / 8.0f);
            }
            if (kind == 3) x = std::round(x), y = std::round(y); // whole px
            driveOff(tw, rng, e, x, y);
        }
        if (!tallyQuiet(tw, quiet)) break;
    }
    return quiet;
}

TEST(Certificate, BendlessPairsBesideCornersMatchExactSweep) {
    EXPECT_GT(pairBesideSweep<float>(1, 300), 1000u) << "the moves should be answered by certificates often";
    EXPECT_GT(pairBesideSweep<Fixed>(2001, 150), 500u) << "the moves should be answered by certificates often";
}

// The benchmarks' shared scene with both ends free, in lockstep with certificates off. It has
// two stretches where the rope is bendless by corners: frames 1-13 fall from just under the
// ceiling tile's face, its corners on the boundary of the ends' boxes; in frames 88-93 one end
// is past the column's corner and the other far below, the corner inside the boxes' bounding box
// but out of their hull. Most of those moves must be quiet.
template <class T>
void expectPairBesideQuiet(const char* scalar, std::uint64_t minFall, std::uint64_t minPast) {
    const bench::SharedLayout layout = bench::makeSharedLayout(1);
    TileMap map = layout.map;
    RopeTwin<T> tw(map, scalar);
    RopeDef<T> def = sharedRope<T>(layout.hooks[0], Metric::Manhattan, Divide::Table);
    def.kindA = EndKind::Free;
    ASSERT_TRUE(tw.make(def)) << tw.where << ": " << tw.problem;
    std::uint64_t fall = 0, past = 0, bendless[2] = {0, 0};
    for (int f = 0; f < 94 && tw.problem.empty(); ++f) {
        const std::uint64_t q = tw.on->quietMoves();
        tw.step({fromF<T>(0.0f), fromF<T>(bench::kGravity)}, "frame " + std::to_string(f));
        const bool inFall = f >= 1 && f <= 13, inPast = f >= 88;
        (inFall ? fall : past) += inFall || inPast ? tw.on->quietMoves() - q : 0;
        if ((inFall || inPast) && tw.on->bends().empty()) ++bendless[inFall ? 0 : 1];
    }
    ASSERT_EQ(tw.problem, "") << tw.where;
    EXPECT_EQ(bendless[0], 13u) << scalar << ": the rope should fall bendless in frames 1-13";
    EXPECT_EQ(bendless[1], 6u) << scalar << ": the rope should be bendless in frames 88-93";
    EXPECT_GE(fall, minFall) << scalar << ": quiet moves in frames 1-13";
    EXPECT_GE(past, minPast) << scalar << ": quiet moves in frames 88-93";
}

TEST(Certificate, BendlessPairsBesideCornersMoveQuietly) {
    expectPairBesideQuiet<float>("float", 20, 16);
    expectPairBesideQuiet<Fixed>("Q16.16", 20, 16);
}

// ---------------------------------------------------------------------------------------------
// Rekeyable cones (the scalars with costly signs): one bend and the free other end, the cone at
// the bend built from the corners alone and narrowed for a region of the other end
// (narrowForRegion, by the region's silhouette), the compass sector by comparisons
// (compassSector)

// The Q16.16 value raw / 65536 px, as T (Fixed, or the toolkit's Counted<Fixed>).
template <class T>
T fromRawAs(std::int64_t raw) {
    const Fixed f = Fixed::fromRaw(static_cast<Fixed::Raw>(raw));
    if constexpr (std::is_same_v<T, Fixed>)
        return f;
    else
        return T::of(f);
}

template <class T>
std::int64_t rawOfAs(T v) {
    if constexpr (std::is_same_v<T, Fixed>)
        return v.raw();
    else
        return v.v.raw();
}

template <class T>
Vec2<T> rawPoint(std::int64_t x, std::int64_t y) {
    return {fromRawAs<T>(x), fromRawAs<T>(y)};
}

// The compass ray k (k·45°, turning from +x through +y), as a direction of exact constants.
template <class T>
detail::Dir<T> compassRay(int k) {
    static constexpr int kCompass[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
    return detail::axisDir<T>(kCompass[(k % 8 + 8) % 8][0], kCompass[(k % 8 + 8) % 8][1]);
}

// The sector k that holds d by the definition, with exact signs: crossSign(ray k, d) ≥ 0 and
// crossSign(d, ray k + 1) > 0; −1 for a zero d. The sectors part the directions: a second one
// that holds d is a failure.
template <class T>
int exactSector(detail::Dir<T> d) {
    int found = -1;
    for (int k = 0; k < 8; ++k) {
        if (detail::crossSign(compassRay<T>(k), d) >= 0 && detail::crossSign(d, compassRay<T>(k + 1)) > 0) {
            EXPECT_EQ(found, -1) << "two sectors hold one direction";
            found = k;
        }
    }
    return found;
}

std::string rawText(std::int64_t raw) {
    return std::to_string(raw) + " (" + std::to_string(static_cast<double>(raw) / 65536.0) + " px)";
}

// compassSector against the definition, for directions between points given as Q16.16 raw
// values: on the eight rays, 1 to 3 ulps off them, at random, zero, and with points at and
// around ±kCertificatePx (where it must answer −1: a point on or beyond the limit is not its).
template <class T>
void expectCompassSectorsExact(const char* scalar) {
    const std::int64_t one = Fixed::kOneRaw, limit = detail::kCertificatePx * one;
    Random rng(77);
    int checked = 0, outOfRange = 0, onRays = 0, perSector[8] = {};
    auto check = [&](std::int64_t fx, std::int64_t fy, std::int64_t tx, std::int64_t ty, const char* what) {
        for (const std::int64_t c : {fx, fy, tx, ty})
            if (c < Fixed::kMinRaw || c > Fixed::kMaxRaw) return; // not a Q16.16 value
        const detail::Dir<T> d = detail::dirOf(rawPoint<T>(tx, ty), rawPoint<T>(fx, fy));
        const bool inRange = std::max({std::abs(fx), std::abs(fy), std::abs(tx), std::abs(ty)}) < limit;
        const int expected = inRange ? exactSector(d) : -1;
        const int got = detail::compassSector(d);
        ++checked;
        outOfRange += inRange ? 0 : 1;
        if (expected >= 0) ++perSector[expected];
        EXPECT_EQ(got, expected) << scalar << " " << what << ": from (" << rawText(fx) << ", " << rawText(fy)
                                 << ") to (" << rawText(tx) << ", " << rawText(ty) << ")";
    };
    static constexpr int kCompass[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
    // A start anywhere in range: whole px, random raw, next to the limit.
    auto start = [&](std::int64_t& v) {
        const int kind = static_cast<int>(rng.below(4));
        if (kind == 0) v = (static_cast<std::int64_t>(rng.below(2 * 2000 + 1)) - 2000) * one;
        if (kind == 1) v = static_cast<std::int64_t>(rng.below(2 * limit - 1)) - (limit - 1);
        if (kind == 2) v = (rng.below(2) ? 1 : -1) * (limit - 1 - static_cast<std::int64_t>(rng.below(4 * one)));
        if (kind == 3) v = static_cast<std::int64_t>(rng.below(2 * 64 * one + 1)) - 64 * one;
    };
    // A length along a ray: 1 ulp, a few, a whole px or a few, anything up to far.
    auto length = [&]() -> std::int64_t {
        const int kind = static_cast<int>(rng.below(4));
        if (kind == 0) return 1 + static_cast<std::int64_t>(rng.below(4));
        if (kind == 1) return one * (1 + static_cast<std::int64_t>(rng.below(8)));
        if (kind == 2) return 1 + static_cast<std::int64_t>(rng.below(16 * one));
        return 1 + static_cast<std::int64_t>(rng.below(limit / 2));
    };
    for (int i = 0; i < 4000; ++i) {
        std::int64_t fx = 0, fy = 0;
        start(fx);
        start(fy);
        for (int k = 0; k < 8; ++k) {
            const std::int64_t m = length();
            const std::int64_t tx = fx + m * kCompass[k][0], ty = fy + m * kCompass[k][1];
            check(fx, fy, tx, ty, "on a ray");
            ++onRays;
            // 1 to 3 ulps off the ray, on either side and along it, in the end or the start.
            const std::int64_t ox = static_cast<std::int64_t>(rng.below(7)) - 3,
                               oy = static_cast<std::int64_t>(rng.below(7)) - 3;
            check(fx, fy, tx + ox, ty + oy, "off a ray at its end");
            check(fx + ox, fy + oy, tx, ty, "off a ray at its start");
            check(fx, fy, tx + ox, ty, "off a ray in x");
            check(fx, fy, tx, ty + oy, "off a ray in y");
        }
        // At random, and zero.
        std::int64_t tx = 0, ty = 0;
        start(tx);
        start(ty);
        check(fx, fy, tx, ty, "at random");
        check(fx, fy, fx, fy, "zero");
        check(fx, fy, fx + static_cast<std::int64_t>(rng.below(7)) - 3,
              fy + static_cast<std::int64_t>(rng.below(7)) - 3, "a few ulps long");
    }
    // Points at and around the limit: one ulp inside it is in range, on it and beyond it not.
    for (const std::int64_t edge : {limit - 3, limit - 2, limit - 1, limit, limit + 1, limit + 3, limit + one}) {
        for (int k = 0; k < 8; ++k) {
            for (const std::int64_t sign : {1, -1}) {
                const std::int64_t e = sign * edge;
                // The end at the edge, the start a ray's length back; then the start at the edge.
                const std::int64_t m = length();
                check(e - m * kCompass[k][0], 0, e, m * kCompass[k][1], "an end at the limit in x");
                check(0, e - m * kCompass[k][1], m * kCompass[k][0], e, "an end at the limit in y");
                check(e, 0, e + m * kCompass[k][0], m * kCompass[k][1], "a start at the limit in x");
                check(e, e, e - m * kCompass[k][0] * sign, e - m * kCompass[k][1] * sign, "a start at the corner");
                // The longest differences in range: from one side of it to the other.
                check(-e, -e, e, e - static_cast<std::int64_t>(rng.below(4)), "across the whole range");
            }
        }
    }
    for (int k = 0; k < 8; ++k) EXPECT_GT(perSector[k], 1000) << scalar << ": sector " << k << " seldom seen";
    EXPECT_GT(outOfRange, 100) << scalar;
    EXPECT_GT(onRays, 10000) << scalar;
    EXPECT_GT(checked, 100000) << scalar;
}

TEST(Certificate, CompassSectorAgreesWithExactSignsForFixed) {
    expectCompassSectorsExact<Fixed>("Q16.16");
    expectCompassSectorsExact<Counted<Fixed>>("Counted<Q16.16>");
}

// w strictly inside the open cone from u to v (under 180°), by crossSign alone (not the
// certificate's own rayCrossSign).
template <class T>
bool strictlyInside(detail::Dir<T> u, detail::Dir<T> v, detail::Dir<T> w) {
    return detail::crossSign(u, w) > 0 && detail::crossSign(w, v) > 0;
}

// The point `length` px from `from` at `angle` radians (x right, y down), in double.
Vec2<double> pointAt(Vec2<double> from, double angle, double length) {
    return {from.x + length * std::cos(angle), from.y + length * std::sin(angle)};
}

// v rounded to Q16.16 (Fixed::fromFloat, half up).
Vec2<Fixed> fixedAt(Vec2<double> v) { return {Fixed::fromFloat(v.x), Fixed::fromFloat(v.y)}; }

// A direction from p at `angle` radians, `length` px long, rounded to Q16.16 (half away from 0).
template <class T>
detail::Dir<T> dirAt(Vec2<T> p, double angle, double length) {
    const Vec2<double> w = pointAt(detail::doublesOf(p), angle, length);
    return detail::dirOf(rawPoint<T>(std::llround(w.x * 65536.0), std::llround(w.y * 65536.0)), p);
}

// A side of expectNarrowedConesMissTheRegion's region, raw Q16.16: 0 (a point or a line), a few
// ulps, a px or a few, or up to tens of px.
std::int64_t regionSide(Random& rng) {
    const std::int64_t one = Fixed::kOneRaw;
    const int kind = static_cast<int>(rng.below(6));
    if (kind == 0) return 0;
    if (kind == 1) return 1 + static_cast<std::int64_t>(rng.below(3));
    if (kind == 2) return one * (1 + static_cast<std::int64_t>(rng.below(3)));
    if (kind == 3) return static_cast<std::int64_t>(rng.below(4 * one)) + 1;
    return static_cast<std::int64_t>(rng.below(40 * one)) + 1;
}

// P's coordinate on one axis, raw: below [l, h] (where −1), across it (0) or above it (1), by a
// gap of 0 (on the boundary or a side's line), a few ulps, under a px, or px to tens of px.
std::int64_t placeBy(Random& rng, int where, std::int64_t l, std::int64_t h) {
    const std::int64_t one = Fixed::kOneRaw;
    auto gap = [&]() -> std::int64_t {
        const int kind = static_cast<int>(rng.below(6));
        if (kind == 0) return 0;
        if (kind == 1) return 1 + static_cast<std::int64_t>(rng.below(3));
        if (kind == 2) return static_cast<std::int64_t>(rng.below(one)) + 1;
        if (kind == 3) return one * (1 + static_cast<std::int64_t>(rng.below(6)));
        return static_cast<std::int64_t>(rng.below(60 * one)) + 1;
    };
    if (where < 0) return l - gap();
    if (where > 0) return h + gap();
    const int kind = static_cast<int>(rng.below(4));
    return kind == 0 ? l : (kind == 1 ? h : l + static_cast<std::int64_t>(rng.below(h - l + 1)));
}

// The samples of the region (lx, ly) .. (hx, hy), raw: its corners, points on its edges (next to
// the corners too), inside it, and its centre.
template <class T>
std::vector<Vec2<T>> regionSamples(Random& rng, std::int64_t lx, std::int64_t ly, std::int64_t hx, std::int64_t hy) {
    std::vector<Vec2<T>> qs;
    auto clampedPoint = [&](std::int64_t x, std::int64_t y) {
        qs.push_back(rawPoint<T>(std::clamp(x, lx, hx), std::clamp(y, ly, hy)));
    };
    for (const std::int64_t x : {lx, hx})
        for (const std::int64_t y : {ly, hy}) {
            clampedPoint(x, y);
            for (std::int64_t k = 1; k <= 3; ++k) {
                clampedPoint(x == lx ? x + k : x - k, y);
                clampedPoint(x, y == ly ? y + k : y - k);
                clampedPoint(x == lx ? x + k : x - k, y == ly ? y + k : y - k);
            }
        }
    for (int k = 0; k < 8; ++k) {
        const std::int64_t rx = lx + static_cast<std::int64_t>(rng.below(hx - lx + 1)),
                           ry = ly + static_cast<std::int64_t>(rng.below(hy - ly + 1));
        clampedPoint(rx, ly);
        clampedPoint(rx, hy);
        clampedPoint(lx, ry);
        clampedPoint(hx, ry);
        clampedPoint(rx, ry);
    }
    clampedPoint((lx + hx) / 2, (ly + hy) / 2);
    return qs;
}

// narrowForRegion (with silhouette) against the continuations it must keep out: a rekeyable
// cone's corners' cone [cu, cv] around d, narrowed for the free other end anywhere in [lo, hi],
// must hold no continuation P − q of any q in the region (its corners, points on its edges, in
// it, a few Q16.16 ulps from its corners), for P in each of the nine places around the region
// (beyond each corner, beyond each side, inside), on its boundary and on its sides' lines, a few
// ulps away or far. It must refuse a P in the region, and leave d inside the narrowed cone.
template <class T>
void expectNarrowedConesMissTheRegion(const char* scalar) {
    const std::int64_t one = Fixed::kOneRaw;
    Random rng(4242);
    int narrowedWithin = 0, refused = 0, continuationsChecked = 0, onSideLines = 0;
    int perPlace[3][3] = {};
    for (int iter = 0; iter < 12000; ++iter) {
        // The region: a point, a line, a few ulps, a px or a few, tens of px.
        const std::int64_t lx = static_cast<std::int64_t>(rng.below(400 * one)) - 200 * one,
                           ly = static_cast<std::int64_t>(rng.below(400 * one)) - 200 * one;
        const std::int64_t hx = lx + regionSide(rng), hy = ly + regionSide(rng);
        const Vec2<T> lo = rawPoint<T>(lx, ly), hi = rawPoint<T>(hx, hy);
        // P: for each axis below the region (−1), across it (0) or above it (1); a gap of 0 puts
        // P on the region's boundary or on the line of one of its sides.
        const int ix = static_cast<int>(rng.below(3)) - 1, iy = static_cast<int>(rng.below(3)) - 1;
        const std::int64_t px = placeBy(rng, ix, lx, hx), py = placeBy(rng, iy, ly, hy);
        const Vec2<T> p = rawPoint<T>(px, py);
        const bool pInRegion = lx <= px && px <= hx && ly <= py && py <= hy;
        // d: the end's direction, mostly on the side away from the region (where the region's
        // continuations go), at random otherwise; a length of a few px to tens.
        const double cxr = 0.5 * static_cast<double>(lx + hx) / one, cyr = 0.5 * static_cast<double>(ly + hy) / one;
        const double away = std::atan2(static_cast<double>(py) / one - cyr, static_cast<double>(px) / one - cxr);
        const double dAngle =
            rng.below(4) ? away + rng.uniform(-1.8, 1.8) : rng.uniform(-std::numbers::pi, std::numbers::pi);
        const detail::Dir<T> d = dirAt(p, dAngle, rng.uniform(0.5, 40.0));
        if (d.to == d.from) continue;
        // The corners' cone: the compass cone around d, or rays on either side of it (as a
        // cone narrowed by corners), under 180° in all.
        detail::EndCertificate<T> c;
        c.pivot = p;
        c.around = d;
        c.rekeyable = true;
        if (rng.below(2)) {
            if (!detail::compassCone(d, c.cu, c.cv)) ADD_FAILURE() << scalar << ": no compass cone";
        } else {
            const double a = rng.uniform(0.01, 1.55), b = rng.uniform(0.01, 1.55);
            c.cu = dirAt(p, dAngle - a, rng.uniform(1.0, 30.0));
            c.cv = dirAt(p, dAngle + b, rng.uniform(1.0, 30.0));
        }
        if (!strictlyInside(c.cu, c.cv, d)) continue; // rounding put d on a ray
        // Stale rays and a stale region from an earlier narrowing, which must not matter.
        c.u = dirAt(p, dAngle - 0.1, 3.0);
        c.v = dirAt(p, dAngle + 0.1, 3.0);
        c.otherLo = c.otherHi = rawPoint<T>(lx - 5 * one, ly - 5 * one);
        const std::vector<Vec2<T>> qs = regionSamples<T>(rng, lx, ly, hx, hy);
        // Was the narrowing needed: did a continuation lie in the corners' cone?
        bool within = false;
        for (const Vec2<T>& q : qs) within = within || strictlyInside(c.cu, c.cv, detail::dirOf(p, q));
        const detail::Dir<T> cu = c.cu, cv = c.cv;
        const bool ok = detail::narrowForRegion(c, lo, hi);
        const std::string where = std::string(scalar) + " iteration " + std::to_string(iter) + ": P (" + rawText(px) +
                                  ", " + rawText(py) + "), region (" + rawText(lx) + ", " + rawText(ly) + ") .. (" +
                                  rawText(hx) + ", " + rawText(hy) + ")";
        if (pInRegion) {
            EXPECT_FALSE(ok) << where << ": P lies in the region";
            ++refused;
            continue;
        }
        if (!ok) {
            ++refused;
            continue;
        }
        narrowedWithin += within ? 1 : 0;
        onSideLines += px == lx || px == hx || py == ly || py == hy ? 1 : 0;
        ++perPlace[ix + 1][iy + 1];
        EXPECT_TRUE(c.otherLo == lo && c.otherHi == hi) << where << ": keyed to another region";
        EXPECT_TRUE(strictlyInside(c.u, c.v, d)) << where << ": d left the narrowed cone";
        // The narrowed cone lies in the corners' cone: its rays on or inside cu and cv.
        EXPECT_TRUE(detail::crossSign(cu, c.u) >= 0 && detail::crossSign(c.u, cv) > 0) << where << ": u out";
        EXPECT_TRUE(detail::crossSign(cu, c.v) > 0 && detail::crossSign(c.v, cv) >= 0) << where << ": v out";
        for (const Vec2<T>& q : qs) {
            ++continuationsChecked;
            const detail::Dir<T> w = detail::dirOf(p, q);
            EXPECT_FALSE(strictlyInside(c.u, c.v, w))
                << where << ": the continuation from q (" << rawText(rawOfAs(q.x)) << ", " << rawText(rawOfAs(q.y))
                << ") is inside the narrowed cone";
            EXPECT_FALSE(detail::insideCone(c.u, c.v, w)) << where << ": insideCone holds a continuation";
            if (::testing::Test::HasFailure()) return;
        }
    }
    for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y)
            if (x != 1 || y != 1) {
                EXPECT_GT(perPlace[x][y], 300) << scalar << ": P at " << x << ", " << y;
            }
    EXPECT_GT(narrowedWithin, 3000) << scalar << ": narrowings that had continuations to keep out";
    EXPECT_GT(refused, 500) << scalar;
    EXPECT_GT(continuationsChecked, 100000) << scalar;
    EXPECT_GT(onSideLines, 1000) << scalar << ": narrowings for a P on the line of a side";
}

TEST(Certificate, RegionNarrowedConesHoldNoContinuationOfTheRegion) {
    expectNarrowedConesMissTheRegion<Fixed>("Q16.16");
    expectNarrowedConesMissTheRegion<Counted<Fixed>>("Counted<Q16.16>");
}

// v moved by −3 to +3 Q16.16 ulps in each coordinate, at random (x first: a braced list).
Vec2<Fixed> rawUlpsOff(Random& rng, Vec2<Fixed> v) {
    return {nudge(v.x, static_cast<int>(rng.below(7)) - 3), nudge(v.y, static_cast<int>(rng.below(7)) - 3)};
}

// The point `dist` px beyond the bend p from the other end o, plus δ·n px, with n the unit normal
// of that line (turned + from p − o), rounded to Q16.16: on the unwrap line o makes through p
// when δ is 0 (within half an ulp), δ px to one side of it else.
Vec2<Fixed> onUnwrapLine(Vec2<Fixed> p, Vec2<Fixed> o, double dist, double delta) {
    const Vec2<double> pd = detail::doublesOf(p), od = detail::doublesOf(o);
    const double dx = pd.x - od.x, dy = pd.y - od.y;
    const double len = std::hypot(dx, dy);
    const double lambda = len > 0 ? dist / len : 0.0;
    const double nx = len > 0 ? -dy / len : 0.0, ny = len > 0 ? dx / len : 0.0;
    return fixedAt({pd.x + lambda * dx + delta * nx, pd.y + lambda * dy + delta * ny});
}

// A rope over the tile's top-left corner P (80, 80) (oneTileMap), end A a few px from P, below it
// to the left (down to on the tile's left face), B free 15 to 60 px away to the right, above P's
// row: one px of A turns the continuation B's cone must keep out by tens of degrees.
RopeDef<Fixed> nearBendRope(Random& rng) {
    const double kDeg = std::numbers::pi / 180.0;
    const double r = rng.uniform(0.6, 6.0), theta = rng.below(8) == 0 ? 90.0 * kDeg : rng.uniform(20.0, 89.5) * kDeg;
    const double big = rng.uniform(15.0, 60.0), phi = rng.uniform(2.0, theta / kDeg - 8.0) * kDeg;
    RopeDef<Fixed> def;
    def.endA = {Fixed::fromFloat(80.0 - r * std::cos(theta)), Fixed::fromFloat(80.0 + r * std::sin(theta))};
    if (theta == 90.0 * kDeg) def.endA.x = Fixed{80}; // on the tile's left face
    def.bends = {{Fixed{80}, Fixed{80}}};
    def.endB = {Fixed::fromFloat(80.0 + big * std::cos(phi)), Fixed::fromFloat(80.0 - big * std::sin(phi))};
    def.length = Fixed::fromFloat((r + big) * rng.uniform(1.0, 1.03));
    def.mode = rng.below(2) ? RopeMode::Rod : RopeMode::Rope;
    return def;
}

// The tile of oneTileMap, and with `ceiling` a ceiling over px 96..320 × 40..48 as well, under
// which B can be pressed (a move into a face fails its box, then a slide along it is quiet).
TileMap nearBendMap(bool ceiling) {
    TileMap map = oneTileMap();
    if (ceiling)
        for (int x = 12; x < 40; ++x) map.setSolid(x, 5, true);
    return map;
}

struct NearBendTally {
    std::uint64_t nearLine[2] = {0, 0};          ///< drives of end A (0) or B (1) near its unwrap line, one bend
    std::uint64_t afterLeaving[2] = {0, 0};      ///< of those, drives right after the other end left its place
    std::uint64_t quietAfterLeaving[2] = {0, 0}; ///< quiet moves of those (certificates on)
    std::uint64_t unwraps = 0;
};

// One end a few px from its bend, the free other end driven out of its region again and again
// (jumps of a px or more, onto the unwrap line the near end makes, a few ulps off it), and each
// end driven onto its unwrap line, a few Q16.16 ulps either side of it, up to a px either side,
// across it, onto the bend and along the tile's face, with frames between (and, with `ceiling`,
// B pressed into the ceiling): in Q16.16 each of those cones is the corners' cone narrowed for
// the other end's region, and re-narrowed when that end has left it. Every answer must be the
// exact path's, and the exact checker must find the rope's bends taut and clear of the tiles.
std::string nearBendSweep(std::uint64_t first, std::uint64_t seeds, bool ceiling, NearBendTally& tally) {
    TileMap map = nearBendMap(ceiling);
    const Vec2<Fixed> p{Fixed{80}, Fixed{80}};
    for (std::uint64_t seed = first; seed < first + seeds; ++seed) {
        Random rng(seed);
        // A rope that loses its bend (or gains one) is done with: the next starts afresh, until
        // the seed has made its operations.
        int op = 0;
        for (int rope = 0; op < 48; ++rope) {
            RopeTwin<Fixed> tw(map, "seed " + std::to_string(seed) + " rope " + std::to_string(rope));
            // Under the ceiling a rope may run through it, and is refused: draw again.
            bool made = false;
            for (int draw = 0; draw < 50 && !made; ++draw) made = tw.make(nearBendRope(rng));
            if (!made) return tw.where + ": 50 ropes refused: " + tw.problem;
            auto other = [](RopeEnd e) { return e == RopeEnd::A ? RopeEnd::B : RopeEnd::A; };
            auto at = [&](RopeEnd e) { return tw.on->end(e).position; };
            auto drive = [&](RopeEnd e, Vec2<Fixed> t, const char* what) {
                ++op;
                std::string text(what);
                text.append(" ");
                text.append(vecText(t));
                tw.drive(e, t, text);
            };
            // End e onto its unwrap line, A 0.5 to 6 px from P, B 10 to 60 px, δ px to a side: 0
            // and a few ulps, 2^-12 to 1 px, up to 1/4 px, or up to 1.5 px (across it, too).
            auto nearLine = [&](RopeEnd e) {
                const Vec2<Fixed> o = at(other(e));
                const double dist = e == RopeEnd::A ? rng.uniform(0.5, 6.0) : rng.uniform(10.0, 60.0);
                const int kind = static_cast<int>(rng.below(4));
                const double sign = rng.below(2) ? 1.0 : -1.0;
                const double delta = kind == 0   ? 0.0
                                     : kind == 1 ? sign * std::ldexp(1.0, -static_cast<int>(rng.below(13)))
                                                 : sign * rng.uniform(0.0, kind == 2 ? 0.25 : 1.5);
                Vec2<Fixed> t = onUnwrapLine(p, o, dist, delta);
                if (kind <= 1) t = rawUlpsOff(rng, t);
                drive(e, t, "near its unwrap line to");
            };
            // End e out of its place: A by 0.3 to 2.5 px, B by 1 to 10 px or onto its unwrap line.
            auto leave = [&](RopeEnd e) {
                if (e == RopeEnd::B && rng.below(3) == 0) return nearLine(RopeEnd::B);
                const Vec2<Fixed> from = at(e);
                const double jump = e == RopeEnd::A ? rng.uniform(0.3, 2.5) : rng.uniform(1.0, 10.0);
                const double angle = rng.uniform(-std::numbers::pi, std::numbers::pi);
                drive(e, fixedAt(pointAt(detail::doublesOf(from), angle, jump)), "jump to");
            };
            while (op < 48 && tw.problem.empty() && tw.on->bends().size() == 1) {
                if (op >= 24 && !tw.copy && seed % 4 == 0) tw.copyNow();
                const int kind = static_cast<int>(rng.below(10));
                if (kind == 0) {
                    ++op;
                    tw.step({Fixed{0}, rng.below(2) ? Fixed::fromFloat(kUmiharaGravity) : Fixed{0}}, "frame");
                    continue;
                }
                if (kind == 1 && ceiling && rng.below(2)) { // B up into the ceiling (where it is over B)
                    const Vec2<Fixed> b = at(RopeEnd::B);
                    drive(RopeEnd::B, {Fixed::fromFloat(b.x.toDouble() + rng.uniform(-3.0, 3.0)), Fixed{47}},
                          "up into the ceiling to");
                    continue;
                }
                if (kind == 1) { // onto the bend, or along the tile's left face, a few ulps off
                    const Vec2<Fixed> t{Fixed{80},
                                        rng.below(2) ? Fixed{80} : Fixed::fromFloat(rng.uniform(80.0, 88.0))};
                    drive(RopeEnd::A, rawUlpsOff(rng, t), "onto the bend or the face to");
                    continue;
                }
                // The end to drive near its line: mostly the near one, A. Mostly the other end
                // leaves its place first, so that the region its cone was narrowed for no longer
                // holds it.
                const RopeEnd e = kind <= 6 ? RopeEnd::A : RopeEnd::B;
                const bool left = rng.below(4) != 0;
                if (left) leave(other(e));
                if (!tw.problem.empty() || tw.on->bends().size() != 1) break;
                const std::uint64_t q = tw.on->quietMoves(), unwraps = tw.on->stats().unwraps;
                nearLine(e);
                tally.unwraps += tw.on->stats().unwraps - unwraps;
                if (!tw.problem.empty() || tw.on->bends().size() != 1) break;
                const int i = e == RopeEnd::A ? 0 : 1;
                ++tally.nearLine[i];
                if (left) {
                    ++tally.afterLeaving[i];
                    tally.quietAfterLeaving[i] += tw.on->quietMoves() - q;
                }
            }
            if (!tw.problem.empty()) return tw.problem;
        }
    }
    return "";
}

TEST(Certificate, NearEndAcrossItsUnwrapLineWhileTheOtherLeavesItsRegionMatchesExactSweepFixed) {
    for (const bool ceiling : {false, true}) {
        const SeedRange seeds = seedsToRun(1, 300);
        if (seeds.count == 0) return;
        const std::uint64_t first = seeds.first;
        const int count = seeds.count;
        NearBendTally tally;
        const std::string problem = nearBendSweep(first, static_cast<std::uint64_t>(count), ceiling, tally);
        EXPECT_EQ(problem, "") << (ceiling ? "under the ceiling" : "the lone tile");
        // One seed, a sanitizer's share or a sweep cut short: the counts below are a whole sweep's.
        if (!problem.empty() || count < 300) continue;
        // The drives must reach the lines often, and the re-narrowed cones answer some of those
        // that follow the other end leaving its region: else the path under test never ran.
        const char* scene = ceiling ? "under the ceiling" : "the lone tile";
        EXPECT_GT(tally.nearLine[0], 1000u) << scene;
        EXPECT_GT(tally.nearLine[1], 500u) << scene;
        EXPECT_GT(tally.unwraps, 1000u) << scene << ": the drives should cross the unwrap lines often";
        EXPECT_GT(tally.quietAfterLeaving[0], 100u) << scene << ": A's cone, re-narrowed for B's new region";
        // (Under the ceiling B's cones are narrower: its far corners bound them.)
        EXPECT_GT(tally.quietAfterLeaving[1], ceiling ? 8u : 40u)
            << scene << ": B's cone, re-narrowed for A's new region";
    }
}

// A rekey that fails while the end waits out a cooldown must not leave the box it had marked as
// inside the cone (boxInCone) for the narrower cone it leaves behind. B is pressed into the
// ceiling (its box fails to build: a cooldown), slides along it quietly (a box strictly inside
// its cone, narrowed for A's region), then A moves 1.5 px, so that its continuation turns
// about 15° and B lies outside every cone narrowed for A's new regions, though still on the
// wrapped side of its unwrap line. keyCone narrows the cone (and keys it to A's new region) on
// each try; its last try fails, the cooldown returns, and the cone still holds with the old
// box marked inside it: B's next move, within that box and across its unwrap line, is answered
// quiet, where the exact sweep unwraps. It failed on d05a06e to ffefa00, where quietMove's
// rekey branch did not refresh boxInCone when keyCone failed.
TEST(Certificate, AFailedRekeyInACooldownLeavesNoStaleBoxFixed) {
    TileMap map = nearBendMap(true);
    RopeTwin<Fixed> tw(map, "the ceiling");
    RopeDef<Fixed> def{.endA = {Fixed{77}, Fixed{85}},
                       .endB = {Fixed::fromFloat(113.5), Fixed{49}},
                       .bends = {{Fixed{80}, Fixed{80}}},
                       .length = Fixed{200},
                       .mode = RopeMode::Rope};
    ASSERT_TRUE(tw.make(def)) << tw.problem;
    tw.drive(RopeEnd::B, fixedAt({115, 47}), "B up into the ceiling (stops at (115, 48))");
    tw.drive(RopeEnd::B, fixedAt({116, 47.5}), "B along the ceiling (to (116, 48))");
    tw.drive(RopeEnd::A, rawPoint<Fixed>(4960024, 5516031), "A to 136 degrees, 6 px from the bend");
    tw.drive(RopeEnd::B, fixedAt({116.5, 48.5}), "B off the ceiling");
    tw.drive(RopeEnd::B, fixedAt({106, 53}), "B across its unwrap line");
    EXPECT_EQ(tw.problem, "");
    EXPECT_TRUE(tw.on->bends().empty()) << "B should have unwrapped";
    // The sweep under the ceiling finds the same at its seed 11029.
    NearBendTally tally;
    EXPECT_EQ(nearBendSweep(11029, 1, true, tally), "");
}

// =============================================================================================
// 6. Boxes: a still box is solid like a tile for the certificates, and a moving one takes back
// only the certificates whose region it meets (quiet_moves.hpp, box_grid.hpp). The judge is the
// same lockstep, rope by rope (saveSnapshot refuses worlds with boxes), and the cut lists.

namespace {

/// Boxes of the shared scene's twins: where each stands at frame f, px (float: converted).
using BoxPlace = Vec2<float> (*)(int frame, std::size_t box, Vec2<float> home);

struct BoxScene {
    std::vector<BoxDef<float>> boxes; ///< where each box starts (its home), px
    BoxPlace place = nullptr;         ///< null: the boxes stand still
};

struct BoxRun {
    std::string problem;
    std::uint64_t quiet = 0, moves = 0, events = 0;
    std::size_t cuts = 0;
};

template <class W>
std::string ropesDiff(const W& on, const W& off) {
    if (on.ropeCount() != off.ropeCount()) return "rope counts differ";
    if (on.cutRopes().size() != off.cutRopes().size()) return "cut lists differ";
    for (std::size_t i = 0; i < on.cutRopes().size(); ++i)
        if (on.cutRopes()[i].index != off.cutRopes()[i].index ||
            on.cutRopes()[i].generation != off.cutRopes()[i].generation)
            return "cut lists differ"; // (the ids' world tags differ: two worlds)
    auto a = on.ropes().begin();
    auto b = off.ropes().begin();
    for (std::size_t i = 0; a != on.ropes().end(); ++a, ++b, ++i)
        if (const std::string d = ropeDiff(*a, *b); !d.empty()) return "rope " + std::to_string(i) + d;
    return "";
}

template <class T, class B>
BoxRun runSharedWithBoxes(int ropes, int frames, const BoxScene& scene) {
    using W = BasicWorld<T, B>;
    using S = ScalarTraits<T>;
    auto conv = [](Vec2<float> v) { return Vec2<T>{S::fromFloat(v.x), S::fromFloat(v.y)}; };
    const bench::SharedLayout layout = bench::makeSharedLayout(ropes, bench::kRetroMaxCells);
    WorldDef<T> wd;
    wd.gravity = {S::fromInt(0), S::fromFloat(bench::kGravity)};
    WorldTwin<W> twin(wd, layout.map);
    BoxRun out;
    for (const auto& h : layout.hooks)
        if (!twin.add(sharedRope<T>(h, Metric::Magnitude, Divide::Exact))) return {"the shared rope was refused"};
    std::vector<BoxId> on, off;
    for (const BoxDef<float>& d : scene.boxes) {
        const BoxDef<T> def{conv(d.position), conv(d.size)};
        auto a = twin.on->createBox(def);
        auto b = twin.off->createBox(def);
        if (!a || !b) return {"a box was refused: " + (a ? b.error().message : a.error().message)};
        on.push_back(a.value());
        off.push_back(b.value());
    }
    for (int f = 0; f < frames; ++f) {
        for (std::size_t i = 0; scene.place && i < on.size(); ++i) {
            const Vec2<T> to = conv(scene.place(f, i, scene.boxes[i].position));
            if (!twin.on->moveBox(on[i], to) || !twin.off->moveBox(off[i], to)) return {"a box move was refused"};
        }
        twin.step();
        out.cuts += twin.on->cutRopes().size();
        if (const std::string d = ropesDiff(*twin.on, *twin.off); !d.empty()) {
            out.problem = "frame " + std::to_string(f) + ": on and off differ: " + d;
            return out;
        }
    }
    for (const auto& r : twin.on->ropes()) {
        out.quiet += r.quietMoves();
        out.events += r.stats().wraps + r.stats().unwraps;
    }
    out.moves = 2u * static_cast<std::uint64_t>(twin.on->ropeCount()) * static_cast<std::uint64_t>(frames);
    return out;
}

constexpr int kBoxRopes = 4; // the shared layout's cells: 2 × 2, each 352 × 192 px
constexpr float kCellW = float(bench::kCellW * bench::kTile), kCellH = float(bench::kCellH * bench::kTile);

// One box 400 px below the map (the benchmark's), never moved.
BoxScene stillFar() { return {{BoxDef<float>{{kCellW, 2 * kCellH + 400.0f}, {16.0f, 8.0f}}}, nullptr}; }

// Still boxes in every cell where the ropes swing: under the hook (the rope falls onto it),
// beside the column, and low on the left.
BoxScene stillNear() {
    BoxScene s;
    for (int cell = 0; cell < kBoxRopes; ++cell) {
        const float ox = float(cell % 2) * kCellW, oy = float(cell / 2) * kCellH;
        s.boxes.push_back({{ox + 228.0f, oy + 120.0f}, {10.0f, 6.0f}});
        s.boxes.push_back({{ox + 200.0f, oy + 150.0f}, {24.0f, 4.0f}});
        s.boxes.push_back({{ox + 60.0f, oy + 100.0f}, {6.0f, 6.0f}});
    }
    return s;
}

// Boxes moving through the swing, left and right at up to 3 px a frame (wraps, pushes, cuts).
BoxScene movingNear() {
    BoxScene s = stillNear();
    s.place = [](int frame, std::size_t box, Vec2<float> home) {
        const int speed = 1 + static_cast<int>(box % 3), span = 40;
        const int phase = (frame * speed) % (2 * span), along = phase < span ? phase : 2 * span - phase;
        return Vec2<float>{home.x + float(along - span / 2), home.y + (box % 2 == 0 ? 0.0f : float(along) * 0.25f)};
    };
    return s;
}

// Twenty boxes sliding back and forth 64 px below the map, out of every rope's reach.
BoxScene movingFar() {
    BoxScene s;
    for (int k = 0; k < 20; ++k) s.boxes.push_back({{float(k) * 34.0f, 2 * kCellH + 64.0f}, {4.0f, 4.0f}});
    s.place = [](int frame, std::size_t, Vec2<float> home) {
        const int phase = frame % 32, along = phase < 16 ? phase : 32 - phase;
        return Vec2<float>{home.x + float(along), home.y};
    };
    return s;
}

template <class T, class B>
void expectBoxLockstep(const BoxScene& scene, const char* what, bool mostQuiet) {
    const BoxRun r = runSharedWithBoxes<T, B>(kBoxRopes, bench::kSharedFrames, scene);
    EXPECT_EQ(r.problem, "") << what;
    EXPECT_GT(r.events, 0u) << what << ": the scene no longer wraps: it tests nothing";
    EXPECT_GT(r.quiet, 0u) << what << ": no certificate answered a move beside the boxes";
    if (mostQuiet) {
        EXPECT_GE(r.quiet * 10, r.moves * 9) << what << ": " << r.quiet << " quiet of " << r.moves;
    }
}

} // namespace

TEST(Certificate, StillBoxFarAwayLeavesMostMovesQuietAndMatchesExactSweep) {
    expectBoxLockstep<float, FloatDeque>(stillFar(), "float", true);
    expectBoxLockstep<Fixed, FixedRing>(stillFar(), "Q16.16", true);
}

TEST(Certificate, StillBoxesInTheSwingMatchExactSweep) {
    expectBoxLockstep<float, FloatDeque>(stillNear(), "float", false);
    expectBoxLockstep<Fixed, FixedRing>(stillNear(), "Q16.16", false);
    expectBoxLockstep<Fixed, FixedDeque>(stillNear(), "Q16.16 deque", false);
}

TEST(Certificate, BoxesMovingThroughTheSwingMatchExactSweep) {
    expectBoxLockstep<float, FloatDeque>(movingNear(), "float", false);
    expectBoxLockstep<Fixed, FixedRing>(movingNear(), "Q16.16", false);
}

TEST(Certificate, BoxesMovingFarAwayLeaveMostMovesQuietAndMatchExactSweep) {
    expectBoxLockstep<float, FloatDeque>(movingFar(), "float", true);
    expectBoxLockstep<Fixed, FixedRing>(movingFar(), "Q16.16", true);
}

namespace {

// The adversary: end B swings quietly beside a box standing far ahead of it; in frame f the box
// jumps back into the triangle the rope's segment sweeps in that very frame (a corner at the
// middle of the ray toward 60 % of the end's last motion), coming from ahead so that the box's own
// step leaves the rope alone. The exact twin wraps on the box's corner in that frame; a stale
// certificate would move the end quietly through it. Returns "" or the problem, and counts the
// trials where the exact twin wrapped in frame f and the certificate had answered frame f − 1.
template <class T, class B>
std::string boxJumpsIntoTheSweep(int frameOfJump, int& wrapped, int& armed) {
    using W = BasicWorld<T, B>;
    using S = ScalarTraits<T>;
    auto conv = [](Vec2<float> v) { return Vec2<T>{S::fromFloat(v.x), S::fromFloat(v.y)}; };
    const bench::SharedLayout layout = bench::makeSharedLayout(1);
    WorldDef<T> wd;
    wd.gravity = {S::fromInt(0), S::fromFloat(bench::kGravity)};
    WorldTwin<W> twin(wd, layout.map);
    if (!twin.add(sharedRope<T>(layout.hooks[0], Metric::Magnitude, Divide::Exact))) return "rope refused";
    for (int f = 0; f < frameOfJump - 1; ++f) twin.step();
    const auto& rOn = twin.on->rope(twin.idsOn[0]);
    const auto& rOff = twin.off->rope(twin.idsOff[0]);
    auto state = [&](Vec2<float>& p, Vec2<float>& v, Vec2<float>& pivot) {
        p = toFv(rOff.endB().position);
        v = p - toFv(rOff.endB().previous);
        std::vector<Vec2<T>> pts;
        rOff.points(pts);
        pivot = toFv(pts[pts.size() - 2]);
    };
    Vec2<float> p, v, pivot;
    state(p, v, pivot);
    const float speed = std::sqrt(v.x * v.x + v.y * v.y);
    if (speed < 1.0f) return ""; // near a turning point: no sweep to jump into
    const Vec2<float> ahead = v * (300.0f / speed);
    const float size = 0.1f * speed;
    const BoxDef<T> def{conv(p + ahead), conv(Vec2<float>{size, size})};
    auto a = twin.on->createBox(def);
    auto b = twin.off->createBox(def);
    if (!a || !b) return ""; // over a rope or out of range: no trial
    const std::uint64_t quietBefore = rOn.quietMoves();
    twin.step(); // frame f − 1, the box far ahead
    if (const std::string d = ropesDiff(*twin.on, *twin.off); !d.empty()) return "before the jump: " + d;
    const bool answered = rOn.quietMoves() > quietBefore;
    state(p, v, pivot);
    const Vec2<float> aim = p + v * 0.6f;
    const Vec2<float> corner = pivot + (aim - pivot) * 0.5f;
    // The box lies beyond its corner, away from the pivot, so that the sweep meets the corner.
    const Vec2<float> at{corner.x - (aim.x < pivot.x ? size : 0.0f), corner.y - (aim.y < pivot.y ? size : 0.0f)};
    if (!twin.on->moveBox(a.value(), conv(at)) || !twin.off->moveBox(b.value(), conv(at))) return "move refused";
    const std::uint64_t wrapsBefore = rOff.stats().wraps;
    twin.step(); // frame f: the box jumps in, the end sweeps past it
    if (const std::string d = ropesDiff(*twin.on, *twin.off); !d.empty()) return "in the frame of the jump: " + d;
    if (twin.off->ropeCount() == 1 && twin.off->rope(twin.idsOff[0]).stats().wraps > wrapsBefore) {
        ++wrapped;
        if (answered) ++armed;
    }
    return "";
}

template <class T, class B>
void expectJumpsCaught(const char* what) {
    int wrapped = 0, armed = 0, trials = 0;
    for (int f = 20; f < 300; f += 7, ++trials) {
        const std::string p = boxJumpsIntoTheSweep<T, B>(f, wrapped, armed);
        EXPECT_EQ(p, "") << what << ", jump in frame " << f;
    }
    // The adversary must have bitten: frames where the exact twin wrapped on the box the
    // certificate had just answered a move beside it.
    EXPECT_GE(armed, trials / 4) << what << ": " << wrapped << " wraps, " << armed << " after a quiet move, of "
                                 << trials;
}

} // namespace

TEST(Certificate, BoxJumpingIntoTheSweepOfAQuietEndMatchesExactSweep) {
    expectJumpsCaught<float, FloatDeque>("float");
    expectJumpsCaught<Fixed, FixedRing>("Q16.16");
}
