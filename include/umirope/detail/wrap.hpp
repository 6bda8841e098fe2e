#pragma once
// The wrap: how the rope's bends change while one end moves along a straight, free leg.
//
// The rule, in one place. The end moves from s to e; its segment turns about the pivot P (the
// bend next to it, or the other end) and sweeps the triangle P, s, e. The sweep is tracked by
// the segment's current direction, always the difference of two stored points (s − P at first,
// then C − P after a wrap at C, then L − Q after the bend L is dropped in favour of Q), never by
// a rounded position of the end. Events come in the order the turning segment meets them:
//  - unwrap: the segment reaches the straight continuation L − Q of its pivot bend L: L is
//    dropped and the sweep goes on about Q;
//  - wrap: the segment reaches a convex corner C no farther than the end, and would enter the
//    solid there: C becomes the pivot;
//  - a leg along the line through its pivot (no turn) that reaches or passes the pivot bend drops
//    it, like a rope pulled straight through its corner.
// Every test is an exact sign (predicates.hpp) on stored coordinates, so a corner an ulp off a
// line is on the side it is, and an end through its bend takes the rule above, not a special case.
// docs/wrapping.md explains why this keeps the rope out of the walls.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "umirope/detail/assert.hpp"
#include "umirope/detail/boxes.hpp"
#include "umirope/detail/collide.hpp"
#include "umirope/detail/predicates.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope::detail {

/// A leg of the end's motion and the state of its sweep.
template <class T>
struct Sweep {
    Vec2<T> start{}; ///< where the end starts the leg, px
    Vec2<T> end{};   ///< where it ends the leg, px
    Dir<T> ray{};    ///< the direction of the end's segment now, from the pivot toward the end
    int side = 0;    ///< +1 or −1: the way the segment turns (sign of cross(ray, end − pivot))
};

/// A corner the sweep meets first.
template <class T>
struct WrapCorner {
    bool found = false;
    Vec2<T> point{};
    bool onPath = false; ///< the end itself passes over the corner
};

// The direction k·45° of TileMap's sectors (k in 0..8; 8 is 0 again): (1, 0), (1, 1), (0, 1), …
template <class T>
Dir<T> sectorEdge(int k) {
    static constexpr int kX[8] = {1, 1, 0, -1, -1, -1, 0, 1};
    static constexpr int kY[8] = {0, 1, 1, 1, 0, -1, -1, -1};
    return axisDir<T>(kX[k & 7], kY[k & 7]);
}

// Does the segment entering corner c (direction d from the pivot) while turning toward `side`
// move into one of the corner's solid sectors (TileMap::sectorMask)? Near c the segment moves
// along its normal on both sides of c: it sweeps the open half-plane on that side, which an open
// sector (under 180°) meets unless both its edges point away (dot with the normal = side times
// cross(d, edge)). When the end itself passes over c, only the part behind the end exists; it
// sweeps the open cone between back (toward the pivot) and the end's motion m.
template <class T>
bool blocksAt(std::uint8_t sectors, Dir<T> d, int side, bool onPath, Dir<T> back, Dir<T> m) {
    int edgeSide[8];
    bool known[8] = {};
    auto toward = [&](int k) {
        k &= 7;
        if (!known[k]) {
            edgeSide[k] = crossSign(d, sectorEdge<T>(k)) * side;
            known[k] = true;
        }
        return edgeSide[k];
    };
    for (int k = 0; k < 8; ++k) {
        if (!(sectors & (1u << k))) continue;
        if (!onPath) {
            if (toward(k) > 0 || toward(k + 1) > 0) return true;
            continue;
        }
        if (openConesMeet(back, m, sectorEdge<T>(k), sectorEdge<T>(k + 1))) return true;
    }
    return false;
}

/// The solid 45° sectors around p of the union of the tiles and the boxes: the map's sectors at a
/// grid vertex with the boxes'. False when p lies on a tile's face or inside one away from a
/// vertex (no corner there, whatever the boxes).
template <class T>
bool sceneSectors(const TileMap& map, const BoxSet<T>& boxes, Vec2<T> p, std::uint8_t& sectors) {
    const int ts = map.tileSize();
    const std::int64_t vx = cellOf(p.x, ts), vy = cellOf(p.y, ts);
    sectors = boxSectorsAt(boxes, p);
    if (p.x == tileCoord<T>(vx, ts) && p.y == tileCoord<T>(vy, ts) && vx >= 0 && vy >= 0 && vx <= map.width() &&
        vy <= map.height()) {
        sectors = static_cast<std::uint8_t>(sectors | map.sectorMask(static_cast<int>(vx), static_cast<int>(vy)));
        return true;
    }
    return !touchesTiles(map, p);
}

/// True when p is a convex corner of the union of the tiles and the boxes: a grid vertex whose
/// sectors (tiles' and boxes') span under 180° in each run, or a box corner no tile touches.
template <class T>
bool convexInScene(const TileMap& map, const BoxSet<T>& boxes, Vec2<T> p) {
    std::uint8_t sectors = 0;
    return sceneSectors(map, boxes, p, sectors) && TileMap::convexSectors(sectors);
}

/// Does some solid sector at bend p (the union's, as convexInScene) lie inside the turn
/// a → p → b, the open cone between the directions to a and to b? Invariant 3: a bend with
/// nothing inside its turn holds the rope on air.
template <class T>
bool solidInsideTurn(const TileMap& map, const BoxSet<T>& boxes, Vec2<T> a, Vec2<T> p, Vec2<T> b) {
    std::uint8_t sectors = 0;
    if (!sceneSectors(map, boxes, p, sectors)) return false;
    for (int k = 0; k < 8; ++k)
        if ((sectors >> k) & 1u)
            if (openConesMeet(dirOf(a, p), dirOf(b, p), sectorEdge<T>(k), sectorEdge<T>(k + 1))) return true;
    return false;
}

// Is corner c inside the part of the sweep still to come, about pivot p? From the current ray
// (included, in front of p) to the end's last direction (excluded), and on p's side of the
// end's path or on the path itself.
template <class T>
bool ahead(Vec2<T> p, const Sweep<T>& sw, Vec2<T> c, int pathSideOfPivot, bool& onPath) {
    const Dir<T> pc = dirOf(c, p);
    const int fromRay = crossSign(sw.ray, pc);
    if (fromRay != sw.side && !(fromRay == 0 && dotSign(sw.ray, pc) > 0)) return false;
    const Dir<T> pe = dirOf(sw.end, p);
    // Met exactly as the segment reaches its last direction: the corner lies on the final
    // segment, flush; the next leg wraps it if it turns into the solid.
    if (crossSign(pc, pe) != sw.side) return false;
    const int path = orientSign(sw.start, sw.end, c);
    if (path != 0 && path != pathSideOfPivot) return false;
    onPath = path == 0;
    return true;
}

// Calls f(vx, vy) for each convex corner that may lie in the closed triangle (p, a, b): the vertex
// lines the triangle covers, found in double with a margin far above its rounding (exact tests
// follow), scanned along the triangle's shorter side through the map's corner bits.
template <class T, class F>
void forEachCornerNear(const TileMap& map, Vec2<T> p, Vec2<T> a, Vec2<T> b, F&& f) {
    using S = ScalarTraits<T>;
    const double px = S::toFloat(p.x), py = S::toFloat(p.y);
    const double ax = S::toFloat(a.x), ay = S::toFloat(a.y);
    const double bx = S::toFloat(b.x), by = S::toFloat(b.y);
    const double ts = map.tileSize();
    // Pairwise, not std::min({...}): the list forms run as loops, on every sweep.
    auto min3 = [](double l, double m, double r) { return std::min(std::min(l, m), r); };
    auto max3 = [](double l, double m, double r) { return std::max(std::max(l, m), r); };
    const double pad = 1.0e-6 * (1.0 + std::max(max3(std::fabs(px), std::fabs(py), std::fabs(ax)),
                                                max3(std::fabs(ay), std::fabs(bx), std::fabs(by))));
    const double minx = min3(px, ax, bx), maxx = max3(px, ax, bx);
    const double miny = min3(py, ay, by), maxy = max3(py, ay, by);
    const bool byColumn = (maxx - minx) <= (maxy - miny);
    // In the scan frame: u indexes the scanned vertex lines, v runs along them.
    const double u[3] = {byColumn ? px : py, byColumn ? ax : ay, byColumn ? bx : by};
    const double v[3] = {byColumn ? py : px, byColumn ? ay : ax, byColumn ? by : bx};
    const std::int64_t uMax = byColumn ? map.width() : map.height();
    const std::int64_t vMax = byColumn ? map.height() : map.width();
    const std::int64_t u0 =
        std::max<std::int64_t>(0, static_cast<std::int64_t>(std::ceil(((byColumn ? minx : miny) - pad) / ts)));
    const std::int64_t u1 =
        std::min<std::int64_t>(uMax, static_cast<std::int64_t>(std::floor(((byColumn ? maxx : maxy) + pad) / ts)));
    for (std::int64_t lu = u0; lu <= u1; ++lu) {
        const double at = static_cast<double>(lu) * ts;
        double lo = 1e300, hi = -1e300;
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3;
            const double ua = std::min(u[i], u[j]), ub = std::max(u[i], u[j]);
            if (at < ua - pad || at > ub + pad) continue;
            if (ub - ua <= pad) {
                lo = min3(lo, v[i], v[j]);
                hi = max3(hi, v[i], v[j]);
                continue;
            }
            const double t = (std::clamp(at, ua, ub) - u[i]) / (u[j] - u[i]);
            const double vv = v[i] + (v[j] - v[i]) * t;
            lo = std::min(lo, vv);
            hi = std::max(hi, vv);
        }
        if (lo > hi) continue;
        const std::int64_t v0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::ceil((lo - pad) / ts)));
        const std::int64_t v1 = std::min<std::int64_t>(vMax, static_cast<std::int64_t>(std::floor((hi + pad) / ts)));
        if (v1 < v0) continue;
        if (byColumn)
            map.forEachConvexCornerInColumn(static_cast<int>(lu), static_cast<int>(v0), static_cast<int>(v1), f);
        else
            map.forEachConvexCornerInRow(static_cast<int>(lu), static_cast<int>(v0), static_cast<int>(v1), f);
    }
}

// The first corner the sweep about p meets that the segment would enter the solid at. Corners
// met at once (on one ray from p) are one event at the farthest of them: the rope bends there,
// lying flush along the nearer ones. The candidates are the map's convex corners and the boxes'
// corners; where boxes touch a point, its solid sectors are the union of the tiles' and theirs
// (the crossing of a box's face with a tile's is concave, so no other point can be a corner).
// pathSideOfPivot is orientSign(sw.start, sw.end, p): the caller has it already.
template <class T>
WrapCorner<T> firstWrapCorner(const TileMap& map, Vec2<T> p, const Sweep<T>& sw, const BoxSet<T>& boxes,
                              int pathSideOfPivot) {
    const int ts = map.tileSize();
    const Dir<T> m = dirOf(sw.end, sw.start);
    WrapCorner<T> best;
    // sectorsAt() gives the corner's solid sectors, or 0 when it is no convex corner: looked up
    // only for a corner ahead of the sweep (the tests are pure, so their order is free), since
    // most corners near the sweep are not.
    auto consider = [&](Vec2<T> c, auto&& sectorsAt) {
        if (c == p) return;
        bool onPath = false;
        if (!ahead(p, sw, c, pathSideOfPivot, onPath)) return;
        const std::uint8_t sectors = sectorsAt();
        if (sectors == 0 || !blocksAt(sectors, dirOf(c, p), sw.side, onPath, dirOf(p, c), m)) return;
        if (best.found) {
            const int order = crossSign(dirOf(best.point, p), dirOf(c, p));
            if (order == sw.side) return; // c comes later in the sweep
            if (order == 0 && dotSign(dirOf(c, best.point), dirOf(best.point, p)) <= 0) return; // nearer
        }
        best = WrapCorner<T>{true, c, onPath};
    };
    const bool withBoxes = !boxes.empty();
    forEachCornerNear(map, p, sw.start, sw.end, [&](int vx, int vy) {
        const Vec2<T> c{tileCoord<T>(vx, ts), tileCoord<T>(vy, ts)};
        consider(c, [&]() -> std::uint8_t {
            const std::uint8_t sectors = map.sectorMask(vx, vy);
            if (!withBoxes) return sectors;
            const auto both = static_cast<std::uint8_t>(sectors | boxSectorsAt(boxes, c));
            return TileMap::convexSectors(both) ? both : 0;
        });
    });
    // A handful of boxes in a game: each corner is tested (ahead() rejects those off the sweep).
    boxes.forEach([&](const Box<T>& b) {
        Vec2<T> cs[4];
        cornersOf(b, cs);
        for (const Vec2<T>& c : cs) {
            if (c == p || touchesTiles(map, c)) continue;
            const std::uint8_t sectors = boxSectorsAt(boxes, c);
            if (TileMap::convexSectors(sectors)) consider(c, [&] { return sectors; });
        }
    });
    return best;
}

// Does the sweep about bend p reach the bend's straight continuation (p − q) before or as the
// leg ends? Reaching the straight line unwraps, so a rope never stores a straight bend. toEnd
// gets sign(straight × (end − p)) when it is taken.
template <class T>
bool reachesStraight(const Sweep<T>& sw, Vec2<T> p, Dir<T> straight, int& toEnd) {
    const int fromRay = crossSign(sw.ray, straight);
    if (fromRay != sw.side && !(fromRay == 0 && dotSign(sw.ray, straight) > 0)) return false;
    const Dir<T> pe = dirOf(sw.end, p);
    toEnd = crossSign(straight, pe);
    return toEnd == sw.side || (toEnd == 0 && dotSign(straight, pe) > 0);
}

/// A sign the sweep already knows for its next step, or none.
inline constexpr int kSignUnknown = 2;

/// Where a sweep about a moving box's bend stops early: when the end's segment reaches the
/// direction of `point` from the pivot (a neighbour that stays put), or else `ray` (a direction
/// that moves with the box). Reaching it, the bend the end plays is released (box_motion.hpp).
template <class T>
struct SweepStop {
    const Vec2<T>* point = nullptr; ///< stop on the line from the pivot through *point, px
    Dir<T> ray{};                   ///< else on this direction from the pivot
    bool reached = false;           ///< out: the sweep stopped there, before the leg's end
    Dir<T> at{};                    ///< out: the segment's direction where the sweep stopped
};

// Does the sweep stop on `stop` before the next event (ev: the event's direction from p, when
// there is one) and no later than the leg's end? Ties go to the stop: a released bend's
// straight line then meets the event itself.
template <class T>
bool stopsFirst(const Sweep<T>& sw, Vec2<T> p, const SweepStop<T>& stop, const Dir<T>* ev) {
    const Dir<T> r = stop.point ? dirOf(*stop.point, p) : stop.ray;
    const int fromRay = crossSign(sw.ray, r);
    if (fromRay != sw.side && !(fromRay == 0 && dotSign(sw.ray, r) > 0)) return false;
    const int toEnd = crossSign(r, dirOf(sw.end, p));
    if (toEnd != sw.side && !(toEnd == 0 && dotSign(r, dirOf(sw.end, p)) > 0)) return false;
    return !ev || crossSign(r, *ev) != -sw.side;
}

/// The sweep of one free leg s→e of an end's motion, over the rope's chain as seen from that end:
///   count(), pivot(), beforePivot(), pivotSide() (the turn at the pivot walking toward the end),
///   push(corner, side) -> bool (false when the bend store is full), pop().
/// Returns false when a wrap found the store full; the chain is then part way through the leg.
/// The boxes of the set are solid and wrapped around too. A sweep that starts from a segment
/// other than s − pivot (a moving box's corner pushed into the segment pivot → q: the sweep about
/// the pivot starts along that segment) passes it as startRay.
/// With `stop`, the sweep ends early where the segment reaches it (SweepStop::reached).
template <class T, class Chain>
bool sweepLeg(Chain& chain, const TileMap& map, Vec2<T> s, Vec2<T> e, const BoxSet<T>& boxes = {},
              const Dir<T>* startRay = nullptr, SweepStop<T>* stop = nullptr) {
    if (s == e) return true;
    // An end sitting on its bend has no turn to judge: the sweep from the bend before decides.
    if (!startRay)
        while (chain.count() > 0 && chain.pivot() == s) chain.pop();
    Sweep<T> sw{s, e, startRay ? *startRay : dirOf(s, chain.pivot()), 0};
    // While the ray is still s − p, its turn toward e is the leg's orientation about p (the same
    // determinant, cyclically permuted): computed once.
    bool rayFromStart = !startRay;
    // An event hands the next step signs it has taken: ray × (e − p) is the same determinant
    // about the old pivot and the new one when the ray runs from one to the other (c × (e − c) =
    // c × e), and a wrap's corner, ahead and off the path, lies on the leg's side of it.
    int knownLeg = kSignUnknown, knownSide = kSignUnknown;
    // Each event moves the sweep on along the leg or changes the pivot, so the loop ends; the
    // bound is a guard only (release builds return where it stops, debug builds abort).
    constexpr int kEventBound = 65536;
    int events = 0;
    for (; events < kEventBound; ++events) {
        const Vec2<T> p = chain.pivot();
        const bool bend = chain.count() > 0;
        const int legSide = knownLeg != kSignUnknown ? knownLeg : orientSign(s, e, p);
        const int nextSide = knownSide;
        knownLeg = knownSide = kSignUnknown;
        if (legSide == 0) {
            // The leg runs along the line through the pivot: no turn. Reaching or passing the
            // pivot bend drops it; the rest of the leg is swept about the point before.
            if (!bend || dotSign(sw.ray, dirOf(e, p)) > 0) return true;
            sw.ray = dirOf(p, chain.beforePivot());
            rayFromStart = false;
            chain.pop();
            continue;
        }
        sw.side = rayFromStart ? legSide : (nextSide != kSignUnknown ? nextSide : crossSign(sw.ray, dirOf(e, p)));
        rayFromStart = false;
        if (sw.side == 0) return true; // the last event happened where the leg ends
        const WrapCorner<T> corner = firstWrapCorner(map, p, sw, boxes, legSide);
        const Dir<T> straight = bend ? dirOf(p, chain.beforePivot()) : Dir<T>{};
        int toEnd = kSignUnknown;
        bool unwrap = bend && chain.pivotSide() == -sw.side && reachesStraight(sw, p, straight, toEnd);
        // On one ray the unwrap goes first: the sweep about the point before meets the corner.
        if (unwrap && corner.found && crossSign(dirOf(corner.point, p), straight) == sw.side) unwrap = false;
        if (stop) {
            const Dir<T> ev = unwrap ? straight : (corner.found ? dirOf(corner.point, p) : Dir<T>{});
            if (stopsFirst(sw, p, *stop, unwrap || corner.found ? &ev : nullptr)) {
                stop->reached = true;
                stop->at = stop->point ? dirOf(*stop->point, p) : stop->ray;
                return true;
            }
        }
        if (unwrap) {
            sw.ray = straight;
            chain.pop();
            knownSide = toEnd; // straight × (e − p), about the point before as about p
            continue;
        }
        if (!corner.found) return true;
        if (!chain.push(corner.point, sw.side)) return false;
        // Wrapped where the end itself is: the rest of the leg runs straight out of the corner.
        if (corner.onPath) return true;
        sw.ray = dirOf(corner.point, p);
        // ahead() took both for the corner: it lies on the leg's side, and (c − p) × (e − p)
        // turns as the sweep does.
        knownLeg = legSide;
        knownSide = sw.side;
    }
    UMIROPE_ASSERT(events < kEventBound, "sweepLeg met 65536 events without reaching the leg's end");
    return true;
}

} // namespace umirope::detail
