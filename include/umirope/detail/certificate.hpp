#pragma once
// Quiet moves: a certificate per rope end that proves, with comparisons only, that a move has no
// event (no wrap, no unwrap, no face hit), so that the exact sweep and the grid test can be
// skipped. It only ever answers "nothing happens", or "nothing but a stop on the face the end
// lies on" (faceStop, below); anything it cannot prove runs the exact code.
//
// The proof. The end moves from s to t, both in the box S, about the pivot P (the bend next to
// it, or the other end), with Q the point before P (a bend, or the other end). The exact code
// (collide.hpp, wrap.hpp) changes nothing when:
//  1. every tile under S is empty and S has area: the segment s→t lies in S, so it enters no solid
//     interior and clipMotion returns the whole motion as one free leg;
//  2. S lies strictly inside an open cone at P (from ray u to ray v, under 180°) and inside a grid
//     box G that holds P (float: and inside a disk about P), and no convex corner but P lies in
//     the cone ∩ G (∩ the disk): the swept triangle (P, s, t) lies in that region, so the sweep
//     meets no corner;
//  3. P is not in S and, with a bend at P, the bend's straight continuation P − Q is not inside
//     the cone (for every Q in the region the cone was built for, when Q is the free other end):
//     the segment never reaches its unwrap line, and the end never reaches P (a leg along the
//     line through P stays on one side of P, since S is convex and misses P).
// The cone is built with exact predicates (predicates.hpp) and holds for one pivot state: the
// map's stamp, the rope's chain generation, and, while P or Q is the other end, that end's
// position (or region). The box is rebuilt, with a few more exact signs, when the end leaves it.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <type_traits>

#include "umirope/detail/box_grid.hpp"
#include "umirope/detail/certificate_state.hpp"
#include "umirope/detail/collide.hpp"
#include "umirope/detail/doubles.hpp"
#include "umirope/detail/inline.hpp"
#include "umirope/detail/predicates.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope::detail {

/// How far around its pivot a cone looks for corners, tiles: G reaches this much past the end's
/// distance from P (at most kConeReachMax), so a pendulum keeps one cone for its whole swing.
inline constexpr std::int64_t kConeReachMin = 2;
inline constexpr std::int64_t kConeReachMax = 64;
/// Moves to skip building after a build fails (near a corner or a wall, where events come). One:
/// most failures pass with the move that caused them (a rope released along a face, through the
/// corner at its hook's side), and an end where no cone holds tries only every other move.
/// Measured against 4 in docs/wrapping.md, "Quiet moves".
inline constexpr std::uint8_t kCertificateCooldown = 1;
/// float also bounds a cone by a disk about P, of radius the end's distance plus this many tiles:
/// S must lie in it, so corners beyond it are out of every swept triangle and need not narrow
/// the cone (G's square reaches √2 times as far along its diagonals).
inline constexpr double kDiskReachTiles = 1.5;
/// The slack of the disk's two tests in double (a corner counts as outside only beyond R²·(1 +
/// slack), a box as inside only under R²·(1 − slack)): squared distances of floats carry relative
/// errors of a few 2^-53, under 10^-15.
inline constexpr double kDiskSlack = 1.0e-12;

// The largest whole px a certificate uses: narrow values (counted.hpp) and Q16.16 both hold it,
// and Q16.16 holds the difference of two points within it exactly.
inline constexpr std::int64_t kCertificatePx = (std::int64_t{1} << 14) - 1;

// Squared distance, px², from the point (px, py) to v, in double.
template <class T>
double distance2(double px, double py, Vec2<T> v) {
    const Vec2<double> w = doublesOf(v);
    const double dx = w.x - px, dy = w.y - py;
    return dx * dx + dy * dy;
}

// True when grid vertex index i (tiles of ts px) has a coordinate the scalar holds exactly, with
// room to spare; certificates use no vertex beyond it (so Q16.16 never saturates building one).
template <class T>
bool vertexFits(std::int64_t i, int ts) {
    const double px = static_cast<double>(i) * ts;
    return px > -0.5 * ScalarTraits<T>::largest && px < 0.5 * ScalarTraits<T>::largest;
}

template <class T>
bool boxFits(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1, int ts) {
    return vertexFits<T>(x0, ts) && vertexFits<T>(y0, ts) && vertexFits<T>(x1, ts) && vertexFits<T>(y1, ts);
}

/// How far a box grows past the move it is built for, tiles a side, and so how long it lasts: a
/// box 9 tiles across holds a pendulum at 10 px/frame about seven frames, one 13 across ten. float
/// tests a move against the cone in a few operations, so its smaller boxes, cheaper to build,
/// cost less in all; the other scalars pay wide products per test and keep a box longer (the
/// measurements: docs/retro.md, "0.2.0 development notes").
template <class T>
inline constexpr std::int64_t kBoxGrow = kCheapSigns<T> ? 4 : 6;

// sign(u × w) for a cone's ray u, by comparisons alone when u lies on an axis (the compass's rays,
// a face's line): u × w = ux·wy when uy = 0, and −uy·wx when ux = 0.
template <class T>
int rayCrossSign(Dir<T> u, Dir<T> w) {
    if (u.to.y == u.from.y) return compareOf(u.to.x, u.from.x) * compareOf(w.to.y, w.from.y);
    if (u.to.x == u.from.x) return -compareOf(u.to.y, u.from.y) * compareOf(w.to.x, w.from.x);
    return crossSign(u, w);
}

/// True when w lies strictly inside the open cone from u to v (turning +).
template <class T>
bool insideCone(Dir<T> u, Dir<T> v, Dir<T> w) {
    return rayCrossSign(u, w) > 0 && rayCrossSign(v, w) < 0;
}

// A direction's differences as doubles: for float they round as exactSignFloat's do, so a double
// filter decides the same signs; for Q16.16 they are exact.
template <class T>
Vec2<double> dirDoubles(Dir<T> d) {
    return doublesOf(d.to) - doublesOf(d.from);
}

// The cone rays u and v as doubles, into ray[0..3] (u's differences, v's); ray[4..5] hold P's
// doubles, which stay while the cone narrows.
template <class T>
void coneRays(Dir<T> u, Dir<T> v, double* ray) {
    const Vec2<double> du = dirDoubles(u), dv = dirDoubles(v);
    const double r[4] = {du.x, du.y, dv.x, dv.y};
    std::copy(r, r + 4, ray);
}

// True when direction b lies on the cone's limited ray (1: u, 2: v; 0: none), not behind P: the
// cone is under 180°, so a point on u's line on v's inner side is on u's ray (and the same for v).
template <class T>
bool onLimitedRay(int limited, Dir<T> u, Dir<T> v, Dir<T> b) {
    if (limited == 1) return crossSign(u, b) == 0 && crossSign(b, v) > 0;
    if (limited == 2) return crossSign(b, v) == 0 && crossSign(u, b) > 0;
    return false;
}

// Where a cone (coneRays' doubles) crosses the rows of vertices: a search bound for a cone
// build, never a sign. A point w = p + (ξ, dy) is inside when u × w = ux·dy − uy·ξ > 0 and
// w × v = ξ·vy − dy·vx > 0: each a bound ξ ≶ k·dy with k = ux / uy (or vx / vy), or, for a
// horizontal ray, a condition on dy's sign. The doubles carry relative errors of a few 2^-53 on
// spans of a few thousand px, far under the tile of margin kept on each side.
struct ConeRows {
    double px = 0, py = 0; // P, px
    double ku = 0, kv = 0; // the rays' slopes dx / dy
    int su = 0, sv = 0;    // the signs of uy and vy
    double ux = 0, vx = 0; // the rays' dx, for a horizontal ray
    double perTile = 1;    // 1 / tile size
    std::int64_t lo = 0;   // the vertex columns [lo, hi] a row is scanned over
    std::int64_t hi = 0;
    double x0px = 0; // px from P: a column of margin past lo, and past hi
    double x1px = 0;

    ConeRows() = default;
    ConeRows(const double* r, int ts) : px(r[4]), py(r[5]), perTile(1.0 / ts) { aim(r); }
    // Sets the columns [columnLo, columnHi] that every row is scanned over.
    void columns(std::int64_t columnLo, std::int64_t columnHi, int ts) {
        lo = columnLo;
        hi = columnHi;
        x0px = static_cast<double>(columnLo - 1) * ts - px;
        x1px = static_cast<double>(columnHi + 1) * ts - px;
    }
    // Takes the rays of a narrowed cone (ray[0..3]); P and the columns stay.
    void aim(const double* r) {
        su = (r[1] > 0) - (r[1] < 0);
        sv = (r[3] > 0) - (r[3] < 0);
        ux = r[0];
        vx = r[2];
        ku = su != 0 ? r[0] / r[1] : 0.0;
        kv = sv != 0 ? r[2] / r[3] : 0.0;
    }

    // The vertex columns [a, b] of row y (px) that can hold a point strictly inside the cone,
    // within [lo, hi]; false when there are none.
    bool span(double y, std::int64_t& a, std::int64_t& b) const {
        const double dy = y - py;
        if ((su == 0 && !(ux * dy > 0)) || (sv == 0 && !(vx * dy < 0))) return false;
        // Both rays on one side of P's row (the signs of their exact differences): so is the
        // whole cone, under 180°, rays included, and a row through P or beyond it holds none of
        // its points. The bounds below would leave it a few columns of margin.
        if (su == sv && su != 0 && !(su * dy > 0)) return false;
        double xlo = x0px, xhi = x1px;
        if (su > 0) xhi = std::min(xhi, ku * dy);
        if (su < 0) xlo = std::max(xlo, ku * dy);
        if (sv > 0) xlo = std::max(xlo, kv * dy);
        if (sv < 0) xhi = std::min(xhi, kv * dy);
        // Back inside the row before rounding (a bound may be huge, or cross the other by a
        // rounding error: the margin covers that).
        a = std::max(lo, floorOf((px + std::clamp(xlo, x0px, x1px)) * perTile) - 1);
        b = std::min(hi, floorOf((px + std::clamp(xhi, x0px, x1px)) * perTile) + 2);
        return a <= b;
    }
    // floor(v) for |v| well inside the int64 range, with no libm call.
    static std::int64_t floorOf(double v) {
        const auto i = static_cast<std::int64_t>(v);
        return static_cast<double>(i) > v ? i - 1 : i;
    }
};

// Whether float point w lies strictly inside the cone of rays `ray` (coneRays), by the double
// filter alone: +1 inside, −1 outside, 0 when a sign is undecided (then ask the exact signs).
UMIROPE_INLINE int coneSideFiltered(const double* r, Vec2<float> w) {
    const double wx = double{w.x} - r[4], wy = double{w.y} - r[5];
    const int first = filteredSign(r[0] * wy, r[1] * wx);
    const int second = filteredSign(wx * r[3], wy * r[2]);
    if (first < 0 || second < 0) return -1;
    return first > 0 && second > 0 ? 1 : 0;
}

// insideConeOf by exact signs alone: the rare point its filter leaves undecided, kept out of
// line so that the filter inlines.
template <class T>
UMIROPE_NOINLINE bool insideConeExactly(const EndCertificate<T>& c, Vec2<T> w) {
    // insideCone, then onLimitedRay, with each sign taken once: an undecided one is a zero that
    // only the expansion proves (a point on a ray), and both tests would ask for it.
    // (crossSign(b, v) > 0 is crossSign(v, b) < 0.)
    const Dir<T> d = dirOf(w, c.pivot);
    const int fromU = rayCrossSign(c.u, d);
    if (fromU < 0 || (fromU == 0 && c.limitedRay != 1)) return false;
    const int fromV = rayCrossSign(c.v, d);
    if (fromU > 0 && fromV < 0) return true;
    // On the limited ray, short of its corner.
    const bool onRay = (c.limitedRay == 1 && fromU == 0 && fromV < 0) || (c.limitedRay == 2 && fromU > 0 && fromV == 0);
    return onRay && distance2(c.ray[4], c.ray[5], w) < c.limit2 * (1.0 - kDiskSlack);
}

/// True when point w lies strictly inside c's cone. For float the rays' differences are taken
/// once, when the cone is built: they round exactly as exactSignFloat's would, so its filter
/// decides the same signs; an undecided sign goes to the exact predicate.
template <class T>
UMIROPE_INLINE bool insideConeOf(const EndCertificate<T>& c, Vec2<T> w) {
    if constexpr (kCheapSigns<T>) {
        const int side = coneSideFiltered(c.ray, w);
        return side > 0 || (side == 0 && insideConeExactly(c, w));
    } else {
        return insideCone(c.u, c.v, dirOf(w, c.pivot));
    }
}

// The compass sector k of d, [ray k, ray k + 1) (rays at k·45°, turning from +x through +y), by
// comparisons of its differences: exact in T when both of d's points lie within kCertificatePx
// of the origin (Q16.16 holds the difference of two such points). −1 when they do not, or d is 0.
template <class T>
int compassSector(Dir<T> d) {
    using S = ScalarTraits<T>;
    const T limit = S::fromInt(static_cast<int>(kCertificatePx)), least = S::fromInt(-static_cast<int>(kCertificatePx));
    for (const T c : {d.to.x, d.to.y, d.from.x, d.from.y})
        if (!(least < c && c < limit)) return -1;
    const T zero = S::fromInt(0), dx = d.to.x - d.from.x, dy = d.to.y - d.from.y;
    if (dx == zero && dy == zero) return -1;
    // Sectors 0..3 hold dy > 0, and dy = 0 with dx > 0; the others are theirs negated. There
    // ray k × d ≥ 0 and d × ray k + 1 > 0 read: 0: x > y; 1: y ≥ x > 0; 2: x ≤ 0 < x + y; 3: the rest.
    const bool upper = zero < dy || (dy == zero && zero < dx);
    const T x = upper ? dx : -dx, y = upper ? dy : -dy;
    const int k = y < x ? 0 : (zero < x ? 1 : (-x < y ? 2 : 3));
    return upper ? k : k + 4;
}

// The compass cone around d: the 135° open cone between the compass rays on either side of the
// 45° sector that holds d. False for a zero d.
template <class T>
bool compassCone(Dir<T> d, Dir<T>& u, Dir<T>& v) {
    static constexpr int kCompass[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
    auto ray = [](int i) { return axisDir<T>(kCompass[(i + 8) % 8][0], kCompass[(i + 8) % 8][1]); };
    // Scalars with costly signs take the sector by comparisons (compassSector) where they can.
    if constexpr (!kCheapSigns<T>) {
        if (const int k = compassSector(d); k >= 0) {
            u = ray(k - 1);
            v = ray(k + 2);
            return true;
        }
    }
    // The sectors [ray k, ray k + 1) part the directions, so the sector the doubles point to,
    // once the exact signs confirm it, is the one the scan below would find.
    const Vec2<double> dd = dirDoubles(d);
    const int half = dd.y > 0 || (dd.y == 0 && dd.x > 0) ? 0 : 4; // sectors 0..3 turn from +x through +y
    const double along = half == 0 ? dd.x : -dd.x, across = half == 0 ? dd.y : -dd.y, ax = std::fabs(dd.x);
    const int guess = half + (along > 0 ? (across < ax ? 0 : 1) : (across > ax ? 2 : 3));
    for (int i = 0; i < 9; ++i) {
        const int k = i == 0 ? guess : i - 1;
        if (i > 0 && k == guess) continue;
        if (crossSign(ray(k), d) >= 0 && crossSign(d, ray(k + 1)) > 0) {
            u = ray(k - 1);
            v = ray(k + 2);
            return true;
        }
    }
    return false;
}

/// Builds one cone (buildCone, below), in its phases: aim (the compass cone around the end's
/// direction), excludeBefore (the straight continuations), reachAround (G, and float's disk),
/// scanCorners (the corners in G, row by row outward from P), store. Each exclusion narrows the
/// cone; the rays' doubles stay in step with it for the filter and the rows' bounds.
template <class T>
class ConeBuilder {
public:
    ConeBuilder(const TileMap& map, Vec2<T> s, Vec2<T> t, Vec2<T> p) : map_(map), s_(s), t_(t), p_(p) {}

    /// The compass cone around the end's direction from P. The cone need not hold s: every move
    /// it answers is tested against the cone anyway (by its box or its own points). float builds
    /// it around s, where its signs are cheap; the other scalars around the centre of s's cell, a
    /// whole px like the grid corners and most pivots, so that its signs are narrow (counted.hpp).
    bool aim() {
        if (s_ == p_) return false;
        const std::int64_t scx = cellOf(s_.x, ts_), scy = cellOf(s_.y, ts_);
        if (!boxFits<T>(scx, scy, scx + 1, scy + 1, ts_)) return false;
        const Vec2<T> centre{ScalarTraits<T>::fromInt(static_cast<int>(scx * ts_ + ts_ / 2)),
                             ScalarTraits<T>::fromInt(static_cast<int>(scy * ts_ + ts_ / 2))};
        d_ = kCheapSigns<T> || centre == p_ ? dirOf(s_, p_) : dirOf(centre, p_);
        if (!compassCone(d_, u_, v_)) return false;
        // The rays' doubles bound the corners each row scans (ConeRows); float also tests each
        // corner by the double filter first (a corner is a float point).
        coneRays(u_, v_, ray_);
        pd_ = doublesOf(p_);
        ray_[4] = pd_.x;
        ray_[5] = pd_.y;
        rows_ = ConeRows(ray_, ts_);
        return true;
    }

    /// Excludes the continuations p − q of a region's points: they fill the cone W spanned by
    /// its corners'. With all four strictly on one side of d's line, W misses the cone's other
    /// half, and excluding them leaves the cone from u to the ray of W nearest d.
    bool excludeBefore(Vec2<T> qlo, Vec2<T> qhi) {
        if (qlo == qhi) return exclude(dirOf(p_, qlo), nullptr);
        const Vec2<T> k[4] = {qlo, qhi, Vec2<T>{qlo.x, qhi.y}, Vec2<T>{qhi.x, qlo.y}};
        const int side = crossSign(d_, dirOf(p_, k[0]));
        for (const Vec2<T>& q : k)
            if (side == 0 || crossSign(d_, dirOf(p_, q)) != side || !exclude(dirOf(p_, q), nullptr)) return false;
        return true;
    }

    /// G, into c: the circle the end swings on about P, and a little more (corners beyond it are
    /// out of the end's reach while the rope keeps its length); float's disk radius too. From the
    /// points' exact doubles: through float a Q16.16 point loses up to 2^-10 px at 16 384 px, and
    /// G a tile on each side when the distance lies that near a whole tile.
    bool reachAround(EndCertificate<T>& c) {
        const std::int64_t pcx = cellOf(p_.x, ts_), pcy = cellOf(p_.y, ts_);
        const double reachPx = std::sqrt(distance2(pd_.x, pd_.y, s_));
        const double tiles = reachPx / ts_;
        reach2_ = (reachPx + kDiskReachTiles * ts_) * (reachPx + kDiskReachTiles * ts_);
        const std::int64_t reach = tiles < static_cast<double>(kConeReachMax)
                                       ? static_cast<std::int64_t>(tiles) + kConeReachMin
                                       : kConeReachMax;
        c.gx0 = pcx - reach;
        c.gy0 = pcy - reach;
        c.gx1 = pcx + 1 + reach;
        c.gy1 = pcy + 1 + reach;
        if (!boxFits<T>(c.gx0, c.gy0, c.gx1, c.gy1, ts_)) return false;
        x0_ = std::max<std::int64_t>(0, c.gx0);
        x1_ = std::min<std::int64_t>(map_.width(), c.gx1);
        y0_ = std::max<std::int64_t>(0, c.gy0);
        y1_ = std::min<std::int64_t>(map_.height(), c.gy1);
        return true;
    }

    /// Excludes the corners of G, rows outward from P: the near corners narrow the cone first,
    /// and each row scans only the columns the cone still crosses. The cone it ends with does not
    /// depend on the order: it is bounded by the corners nearest d's direction on either side.
    /// Then a limited ray short of the end holds no point of the end's: the corner is in the way.
    bool scanCorners() {
        bool ok = true;
        rows_.columns(x0_, x1_, ts_);
        const std::int64_t pcy = cellOf(p_.y, ts_);
        for (std::int64_t below = std::min(pcy, y1_), above = std::max(pcy + 1, y0_);
             ok && x0_ <= x1_ && (below >= y0_ || above <= y1_); --below, ++above) {
            if (below >= y0_) ok = scanRow(below);
            if (ok && above <= y1_) ok = scanRow(above);
        }
        if (!ok) return false;
        return limited_ == 0 || distance2(ray_[4], ray_[5], s_) < limit2_ * (1.0 - kDiskSlack);
    }

    /// Writes the cone into c, for its key (a bend at P or not, Q's region, rekeyable).
    void store(EndCertificate<T>& c, bool bend, Vec2<T> qlo, Vec2<T> qhi, bool rekeyable) const {
        c.limitedRay = limited_;
        c.limit2 = limited_ != 0 ? limit2_ : 0.0;
        c.pair = c.strict = false;
        c.pivot = p_;
        c.u = u_;
        c.v = v_;
        std::copy(ray_, ray_ + 6, c.ray);
        c.reach2 = kCheapSigns<T> && beyond_ ? reach2_ : 0.0;
        c.proven = false;
        c.built = true;
        c.bent = bend;
        c.beforeLo = qlo;
        c.beforeHi = qhi;
        c.rekeyable = rekeyable;
        c.boxGeneration = kNoBoxGeneration;
        if constexpr (!kCheapSigns<T>) {
            c.cu = u_;
            c.cv = v_;
            c.around = d_;
        }
    }

private:
    // float: a corner on the end's own direction, farther than the end, becomes a ray of the cone
    // (on the side the move goes to), which holds its points short of the corner. An end lying on
    // a face in line with P and the face's far corner has no open cone around it.
    void limitRay(Vec2<T> corner) {
        if (limited_ == 0) limited_ = crossSign(d_, dirOf(t_, p_)) >= 0 ? 1 : 2;
        limit2_ = std::min(limit2_, distance2(ray_[4], ray_[5], corner));
    }

    // Narrows the cone to exclude direction b; false when b is the end's own direction (unless
    // it is a corner's and the ray can be limited, above).
    bool exclude(Dir<T> b, const Vec2<T>* corner, bool inside = false) {
        if (!inside && !insideCone(u_, v_, b)) return true;
        const int side = crossSign(d_, b);
        if (side > 0) v_ = b;
        if (side < 0) u_ = b;
        if (side == 0) {
            if (!kCheapSigns<T> || !corner || limited_ != 0) return false;
            limitRay(*corner);
            (limited_ == 1 ? u_ : v_) = b;
        }
        coneRays(u_, v_, ray_);
        rows_.aim(ray_);
        return true;
    }

    // float leaves out the corners beyond a disk about P (kDiskReachTiles past the end's
    // distance), and notes whether any of them lies in the cone: then S must lie in the disk.
    bool excludeCorner(Vec2<T> corner) {
        const Dir<T> b = dirOf(corner, p_);
        bool inside = false; // decided strictly inside by the filter, whose signs are exact ones
        if constexpr (kCheapSigns<T>) {
            const int side = coneSideFiltered(ray_, corner);
            if (side < 0) return true;
            // Another corner on the limited ray (on the cone's boundary, so undecided).
            if (side == 0 && onLimitedRay(limited_, u_, v_, b)) return limitRay(corner), true;
            if (distance2(ray_[4], ray_[5], corner) > reach2_ * (1.0 + kDiskSlack)) {
                // The cone only narrows: a corner outside it now is outside it at the end.
                beyond_ = beyond_ || side > 0 || insideCone(u_, v_, b);
                return true;
            }
            inside = side > 0;
        }
        return exclude(b, &corner, inside);
    }

    // The bound first, then the corner bits of its columns alone: most rows of G hold a corner
    // somewhere, so a look along the whole row first would cost more than it saves (docs/retro.md,
    // "0.2.0 development notes").
    bool scanRow(std::int64_t vy) {
        std::int64_t a = 0, b = 0;
        if (!rows_.span(static_cast<double>(vy) * ts_, a, b)) return true;
        bool ok = true;
        map_.forEachConvexCornerInRow(static_cast<int>(vy), static_cast<int>(a), static_cast<int>(b),
                                      [&](int vx, int cy) {
                                          const Vec2<T> corner{tileCoord<T>(vx, ts_), tileCoord<T>(cy, ts_)};
                                          if (ok && !(corner == p_)) ok = excludeCorner(corner);
                                      });
        return ok;
    }

    const TileMap& map_;
    const Vec2<T> s_, t_, p_; // the end, its target and the pivot, px
    const int ts_ = map_.tileSize();
    Dir<T> d_{};                                              // the direction the cone is built around
    Dir<T> u_{}, v_{};                                        // the cone, from u to v
    double ray_[6]{};                                         // coneRays' doubles of u and v, and P's
    Vec2<double> pd_{};                                       // P's doubles
    ConeRows rows_{};                                         // the columns a row of corners is scanned over
    int limited_ = 0;                                         // float: the limited ray (1 u, 2 v), or 0
    double limit2_ = std::numeric_limits<double>::infinity(); // px²: how far the limited ray holds
    double reach2_ = 0;                                       // px²: float's disk about P
    bool beyond_ = false;                                     // a corner beyond the disk lies in the cone
    std::int64_t x0_ = 0, x1_ = 0, y0_ = 0, y1_ = 0;          // G's vertices on the map
};

/// Builds the cone of an end at s about pivot p (with q anywhere in [qlo, qhi] the point before a
/// bend at p): the widest open cone around the direction of s's cell that no corner within G and
/// no straight continuation p − q enters. False when none exists (a corner on that direction, the
/// region around P or across that direction's line, out of range). A rekeyable one leaves them
/// out, for narrowForRegion to exclude: its corners' cone holds for any Q.
template <class T>
bool buildCone(EndCertificate<T>& c, const TileMap& map, Vec2<T> s, Vec2<T> t, Vec2<T> p, bool bend, Vec2<T> qlo,
               Vec2<T> qhi, bool rekeyable = false) {
    c.built = false;
    ConeBuilder<T> cone(map, s, t, p);
    if (!cone.aim()) return false;
    if (bend && !rekeyable && !cone.excludeBefore(qlo, qhi)) return false;
    if (!cone.reachAround(c) || !cone.scanCorners()) return false;
    cone.store(c, bend, qlo, qhi, rekeyable);
    return true;
}

// True when the box [lo, hi] (px) lies in c's G.
template <class T>
bool inGrid(const EndCertificate<T>& c, Vec2<T> lo, Vec2<T> hi, int ts) {
    return !(lo.x < tileCoord<T>(c.gx0, ts)) && !(lo.y < tileCoord<T>(c.gy0, ts)) &&
           !(tileCoord<T>(c.gx1, ts) < hi.x) && !(tileCoord<T>(c.gy1, ts) < hi.y);
}

/// True when c, a cone built on the map as it is now for pivot p (a bend when `bend`, after a Q
/// region that holds q), serves an end at s: it holds s strictly inside, in G and in its disk. A
/// cone holds for its key whatever direction it was built around, so one left for another pivot
/// serves again when the end swings back to that pivot.
template <class T>
bool coneServes(const EndCertificate<T>& c, const TileMap& map, Vec2<T> s, Vec2<T> p, bool bend, Vec2<T> q) {
    const int ts = map.tileSize();
    const bool inRegion =
        !(q.x < c.beforeLo.x) && !(c.beforeHi.x < q.x) && !(q.y < c.beforeLo.y) && !(c.beforeHi.y < q.y);
    if (!c.built || c.stamp != map.stamp() || !(c.pivot == p) || c.bent != bend || (bend && !c.rekeyable && !inRegion))
        return false;
    if (!inGrid(c, s, s, ts)) return false;
    if (c.reach2 > 0 && !(distance2(c.ray[4], c.ray[5], s) < c.reach2 * (1.0 - kDiskSlack))) return false;
    return insideConeOf(c, s);
}

/// True when c's rekeyable cone, built on the map as it is now for the bend p, holds an end at s
/// in its corners' cone and in G: narrowed afresh (narrowForRegion), it serves again.
template <class T>
bool cornersServe(const EndCertificate<T>& c, const TileMap& map, Vec2<T> s, Vec2<T> p) {
    if constexpr (kCheapSigns<T>)
        return false; // (no corners' cone kept)
    else
        return c.built && c.rekeyable && c.stamp == map.stamp() && c.pivot == p && inGrid(c, s, s, map.tileSize()) &&
               insideCone(c.cu, c.cv, dirOf(s, p));
}

/// Prepares a pair certificate for an end at s whose pivot is the free other end, somewhere in
/// [rlo, rhi] px: G is the box of both, grown by kBoxGrow<T> tiles. Boxes built under it must
/// leave the convex corners out of their hull with the region (pairFit).
template <class T>
bool buildPair(EndCertificate<T>& c, const TileMap& map, Vec2<T> s, Vec2<T> rlo, Vec2<T> rhi) {
    c.built = false;
    c.boxGeneration = kNoBoxGeneration; // a new region
    const int ts = map.tileSize();
    c.gx0 = std::min(cellOf(rlo.x, ts), cellOf(s.x, ts)) - kBoxGrow<T>;
    c.gy0 = std::min(cellOf(rlo.y, ts), cellOf(s.y, ts)) - kBoxGrow<T>;
    c.gx1 = std::max(cellOf(rhi.x, ts), cellOf(s.x, ts)) + 1 + kBoxGrow<T>;
    c.gy1 = std::max(cellOf(rhi.y, ts), cellOf(s.y, ts)) + 1 + kBoxGrow<T>;
    // As wide as a cone's G at most: farther apart, the scans would cost more than the sweeps.
    const std::int64_t widest = 2 * kConeReachMax + 2 + 2 * kBoxGrow<T>;
    if (c.gx1 - c.gx0 > widest || c.gy1 - c.gy0 > widest) return false;
    if (!boxFits<T>(c.gx0, c.gy0, c.gx1, c.gy1, ts)) return false;
    c.pair = true;
    c.strict = false;
    c.rekeyable = false;
    c.otherLo = rlo;
    c.otherHi = rhi;
    c.reach2 = 0;
    c.proven = false;
    return true;
}

/// Where the convex corners lie against the hull H of a pair's box [lo, hi] and its region
/// [c.otherLo, c.otherHi] (px), which holds every swept triangle with its corners in the two.
enum class PairFit {
    None,   ///< a corner lies inside H
    Closed, ///< every corner lies out of H
    Open,   ///< some lie on H's boundary: out of every triangle whose corners lie strictly inside
            ///< the box and the region (or at the region's one point), which is then required
};

// The hull of two boxes is their bounding box X less a triangle at each corner κ of X that
// neither box reaches: cut off by the bridge from the box that reaches κ's row to the one that
// reaches κ's column. +1 when k (in X) lies strictly beyond a bridge, so out of H; 0 when on
// one; −1 when inside them all.
template <class T>
int bridgeSide(Vec2<T> lo, Vec2<T> hi, Vec2<T> rlo, Vec2<T> rhi, Vec2<T> xlo, Vec2<T> xhi, Vec2<T> k) {
    int side = -1;
    for (const int sx : {-1, 1}) {
        for (const int sy : {-1, 1}) {
            const Vec2<T> kappa{sx < 0 ? xlo.x : xhi.x, sy < 0 ? xlo.y : xhi.y};
            const Vec2<T> b{sx < 0 ? lo.x : hi.x, sy < 0 ? lo.y : hi.y};     // the box's corner toward κ
            const Vec2<T> r{sx < 0 ? rlo.x : rhi.x, sy < 0 ? rlo.y : rhi.y}; // the region's
            if (b == kappa || r == kappa) continue;
            // One reaches κ's row, the other its column (one that reached both would reach κ).
            const bool boxRow = b.y == kappa.y;
            const Vec2<T> from{boxRow ? b.x : r.x, kappa.y}, to{kappa.x, boxRow ? r.y : b.y};
            // κ itself lies on the side of sign sx·sy: cross(to − from, κ − from) =
            // −(to.y − κy)(κx − from.x), and κ is X's extreme in both.
            const int o = orientSign(from, to, k) * sx * sy;
            if (o > 0) return 1;
            if (o == 0) side = 0;
        }
    }
    return side;
}

template <class T>
PairFit pairFit(const EndCertificate<T>& c, const TileMap& map, Vec2<T> lo, Vec2<T> hi) {
    const int ts = map.tileSize();
    const Vec2<T> rlo = c.otherLo, rhi = c.otherHi;
    const Vec2<T> xlo{minOf(lo.x, rlo.x), minOf(lo.y, rlo.y)}, xhi{maxOf(hi.x, rhi.x), maxOf(hi.y, rhi.y)};
    // The vertex lines inside X: from the first at or after its low side to the last at or
    // before its high side.
    auto first = [&](T v) { return cellOf(v, ts) + (v == tileCoord<T>(cellOf(v, ts), ts) ? 0 : 1); };
    const std::int64_t x0 = std::max<std::int64_t>(0, first(xlo.x));
    const std::int64_t y0 = std::max<std::int64_t>(0, first(xlo.y));
    const std::int64_t x1 = std::min<std::int64_t>(map.width(), cellOf(xhi.x, ts));
    const std::int64_t y1 = std::min<std::int64_t>(map.height(), cellOf(xhi.y, ts));
    PairFit fit = PairFit::Closed;
    for (std::int64_t vy = y0; vy <= y1 && fit != PairFit::None && x0 <= x1; ++vy)
        map.forEachConvexCornerInRow(static_cast<int>(vy), static_cast<int>(x0), static_cast<int>(x1),
                                     [&](int vx, int) {
                                         const Vec2<T> k{tileCoord<T>(vx, ts), tileCoord<T>(vy, ts)};
                                         if (fit == PairFit::None) return;
                                         // On X's boundary a corner is out of H or on its boundary: no sign tells which
                                         // is needed (as a box's corner, it is out of the open box anyway).
                                         const bool edge = k.x == xlo.x || k.x == xhi.x || k.y == xlo.y || k.y == xhi.y;
                                         const int side = edge ? 0 : bridgeSide(lo, hi, rlo, rhi, xlo, xhi, k);
                                         if (side > 0) return;
                                         fit = side == 0 && !(rlo == rhi && k == rlo) ? PairFit::Open : PairFit::None;
                                     });
    return fit;
}

// The vertex interval [lo, hi] of the cells holding coordinate x, px: one grid line when x is on
// it, else the cell around it.
template <class T>
void vertexSpan(T x, int ts, std::int64_t& lo, std::int64_t& hi) {
    lo = cellOf(x, ts);
    hi = x == tileCoord<T>(lo, ts) ? lo : lo + 1;
}

/// A box of empty tiles, in vertex indices [x0, x1] × [y0, y1], that can grow a strip at a time.
struct GridBox {
    std::int64_t x0, y0, x1, y1;
    // Grows side `side` (0 −x, 1 +x, 2 −y, 3 +y) by one strip if its tiles are empty and it stays
    // within bound: {x0, x1, y0, y1}, vertex indices.
    template <class Accept>
    bool grow(const TileMap& map, int side, const std::int64_t bound[4], Accept&& accept) {
        GridBox n = *this;
        if (side == 0) n.x0 = x0 - 1;
        if (side == 1) n.x1 = x1 + 1;
        if (side == 2) n.y0 = y0 - 1;
        if (side == 3) n.y1 = y1 + 1;
        if (n.x0 < bound[0] || n.x1 > bound[1] || n.y0 < bound[2] || n.y1 > bound[3] || !accept(n)) return false;
        const bool empty = side == 0   ? map.emptyColumn(n.x0, y0, y1)
                           : side == 1 ? map.emptyColumn(x1, y0, y1)
                           : side == 2 ? map.emptyRow(n.y0, x0, x1)
                                       : map.emptyRow(y1, x0, x1);
        if (empty) *this = n;
        return empty;
    }
};

// The region's two corners that every continuation P − q of its points lies between, seen from
// P outside it (positive combinations of the two): the far corners of the side P faces, or of
// the two sides at the corner it faces. False when P lies in the region.
template <class T>
bool silhouette(Vec2<T> p, Vec2<T> lo, Vec2<T> hi, Vec2<T>& q1, Vec2<T>& q2) {
    const int cx = p.x < lo.x ? -1 : (hi.x < p.x ? 1 : 0);
    const int cy = p.y < lo.y ? -1 : (hi.y < p.y ? 1 : 0);
    if (cx == 0 && cy == 0) return false;
    if (cx == 0) { // P above or below: the near side's ends
        const T y = cy < 0 ? lo.y : hi.y;
        q1 = {lo.x, y};
        q2 = {hi.x, y};
    } else if (cy == 0) {
        const T x = cx < 0 ? lo.x : hi.x;
        q1 = {x, lo.y};
        q2 = {x, hi.y};
    } else { // P beyond a corner: the two corners beside it
        q1 = {cx * cy < 0 ? lo.x : hi.x, lo.y};
        q2 = {cx * cy < 0 ? hi.x : lo.x, hi.y};
    }
    return true;
}

/// Narrows a rekeyable cone's corners' cone for the free other end anywhere in [lo, hi] (px):
/// as buildCone excludes a region's continuations, by the silhouette's two alone (the nearest
/// continuation to d is one of them). False when P lies in the region or its continuations reach
/// d's line. A new region costs two signs and the narrowing, where a build costs a scan of G.
template <class T>
bool narrowForRegion(EndCertificate<T>& c, Vec2<T> lo, Vec2<T> hi) {
    if constexpr (kCheapSigns<T>) {
        return false; // (no corners' cone kept)
    } else {
        Vec2<T> q1, q2;
        if (!silhouette(c.pivot, lo, hi, q1, q2)) return false;
        const Dir<T> b1 = dirOf(c.pivot, q1), b2 = dirOf(c.pivot, q2);
        const int side = crossSign(c.around, b1);
        if (side == 0 || (!(q1 == q2) && crossSign(c.around, b2) != side)) return false;
        Dir<T> u = c.cu, v = c.cv;
        for (const Dir<T>& b : {b1, b2})
            if (insideCone(u, v, b)) (side > 0 ? v : u) = b;
        c.u = u;
        c.v = v;
        c.otherLo = lo; // (a rekeyable cone's key is P alone: coneServes reads no beforeLo for it)
        c.otherHi = hi;
        c.proven = false;
        return true;
    }
}

// Does the box [lo, hi] (px, inside G) satisfy conditions 2 and 3 under c's cone: strictly
// inside the cone, and missing P?
template <class T>
bool boxFitsCone(const EndCertificate<T>& c, Vec2<T> lo, Vec2<T> hi) {
    const Vec2<T> p = c.pivot;
    if (!(p.x < lo.x) && !(hi.x < p.x) && !(p.y < lo.y) && !(hi.y < p.y)) return false;
    if constexpr (!kCheapSigns<T>) {
        // The cone, under 180°, is the two open half-planes left of u and right of v; the box
        // lies in a half-plane when its corner deepest on the other side does. u × (k − P) =
        // ux·(ky − Py) − uy·(kx − Px) is least at ky low when ux > 0 and kx high when uy > 0; v's
        // cross is greatest at the opposite corner. Two signs, where four corners take eight.
        const Vec2<T> ku{c.u.from.y < c.u.to.y ? hi.x : lo.x, c.u.from.x < c.u.to.x ? lo.y : hi.y};
        const Vec2<T> kv{c.v.from.y < c.v.to.y ? lo.x : hi.x, c.v.from.x < c.v.to.x ? hi.y : lo.y};
        return rayCrossSign(c.u, dirOf(ku, p)) > 0 && rayCrossSign(c.v, dirOf(kv, p)) < 0;
    }
    for (const Vec2<T> k : {lo, hi, Vec2<T>{lo.x, hi.y}, Vec2<T>{hi.x, lo.y}})
        if (!insideConeOf(c, k)) return false;
    return true;
}

template <class T>
Vec2<T> boxLo(const GridBox& b, int ts) {
    return {tileCoord<T>(b.x0, ts), tileCoord<T>(b.y0, ts)};
}
template <class T>
Vec2<T> boxHi(const GridBox& b, int ts) {
    return {tileCoord<T>(b.x1, ts), tileCoord<T>(b.y1, ts)};
}

/// Moves like an end's last one that the boxes and regions built around it reach ahead: a
/// frame's integrate and solve (two moves).
inline constexpr int kMovesAhead = 2;

// The least and the greatest coordinate of a move a→b and `moves` more like it ahead.
template <class T>
void aheadExtent(T a, T b, T& least, T& most, int moves = kMovesAhead) {
    const T step = b - a;
    T ahead = b;
    for (int i = 0; i < moves; ++i) ahead = ahead + step;
    least = minOf(a, minOf(b, ahead));
    most = maxOf(a, maxOf(b, ahead));
}

// The whole-px interval around the coordinates of a move a→b and `moves` more like it ahead,
// clipped to [lo, hi] px (whole, lo < hi), with length at least 1 px.
template <class T>
void pxSpan(T a, T b, std::int64_t lo, std::int64_t hi, std::int64_t& x0, std::int64_t& x1, int moves = kMovesAhead) {
    using S = ScalarTraits<T>;
    T least, most;
    aheadExtent(a, b, least, most, moves);
    x0 = std::max(lo, S::floorToInt(least));
    x1 = std::min(hi, -S::floorToInt(-most));
    if (x1 <= x0) x1 = x0 + 1;
    if (x1 > hi) x0 = (x1 = hi) - 1;
}

// The same move's whole px with its coordinates strictly inside (one on a whole px is not an
// end), clipped to [lo, hi] px (whole, lo < hi; a and b in it): for a pair's open box.
template <class T>
void pxAround(T a, T b, std::int64_t lo, std::int64_t hi, std::int64_t& x0, std::int64_t& x1) {
    using S = ScalarTraits<T>;
    T least, most;
    aheadExtent(a, b, least, most);
    x0 = std::max(lo, -S::floorToInt(-least) - 1);
    x1 = std::min(hi, S::floorToInt(most) + 1);
}

/// A region for an end last moved from a to b: the whole px around that move and two more like
/// it (a frame's integrate and solve). A cone keyed to it holds while the end stays inside.
/// Longer regions cost more: their continuations spread too wide to miss the end's cone.
template <class T>
void motionRegion(Vec2<T> a, Vec2<T> b, Vec2<T>& lo, Vec2<T>& hi, int moves = kMovesAhead) {
    using S = ScalarTraits<T>;
    std::int64_t x0, x1, y0, y1;
    pxSpan(a.x, b.x, -kCertificatePx, kCertificatePx, x0, x1, moves);
    pxSpan(a.y, b.y, -kCertificatePx, kCertificatePx, y0, y1, moves);
    lo = {S::fromInt(static_cast<int>(x0)), S::fromInt(static_cast<int>(y0))};
    hi = {S::fromInt(static_cast<int>(x1)), S::fromInt(static_cast<int>(y1))};
}

// The least box of empty tiles that holds the move from a to b: the cells around both points,
// with area, inside bound ({x0, x1, y0, y1}, vertex indices). False when there is none.
template <class T>
bool leastBox(const TileMap& map, Vec2<T> a, Vec2<T> b, const std::int64_t bound[4], GridBox& box) {
    const int ts = map.tileSize();
    std::int64_t lo, hi;
    vertexSpan(a.x, ts, box.x0, box.x1);
    vertexSpan(b.x, ts, lo, hi);
    box.x0 = std::min(box.x0, lo);
    box.x1 = std::max(box.x1, hi);
    vertexSpan(a.y, ts, box.y0, box.y1);
    vertexSpan(b.y, ts, lo, hi);
    box.y0 = std::min(box.y0, lo);
    box.y1 = std::max(box.y1, hi);
    // Testing the bound first also bounds the tiles looked at.
    if (box.x0 < bound[0] || box.x1 > bound[1] || box.y0 < bound[2] || box.y1 > bound[3]) return false;
    if (!map.emptyRect(box.x0, box.y0, box.x1, box.y1)) return false;
    // A box on one grid line has no area (a crack could lie along it): give it one strip.
    auto any = [](const GridBox&) { return true; };
    if (box.x0 == box.x1 && !box.grow(map, 1, bound, any) && !box.grow(map, 0, bound, any)) return false;
    if (box.y0 == box.y1 && !box.grow(map, 3, bound, any) && !box.grow(map, 2, bound, any)) return false;
    return true;
}

// A cone with a disk (reach2) holds only there: the box [lo, hi] (px) must have its corners in
// it. The disk is about P, whose doubles the cone keeps (ray[4], ray[5]).
template <class T>
bool boxInDisk(const EndCertificate<T>& c, Vec2<T> lo, Vec2<T> hi) {
    const double r2 = c.reach2 * (1.0 - kDiskSlack);
    for (const Vec2<T> k : {lo, hi, Vec2<T>{lo.x, hi.y}, Vec2<T>{hi.x, lo.y}})
        if (!(distance2(c.ray[4], c.ray[5], k) < r2)) return false;
    return true;
}

// A pair has no cone to check by signs: its box must leave the corners out of its hull with
// the region (pairFit). The least box, else the whole px around the move and two more like it
// (within the grown box), which passes beside a corner the tiles' box would hull. A grown box
// is tried first no more: its hull holds more corners, whose signs cost more than it saves
// (docs/retro.md, "0.2.0 development notes").
template <class T>
bool pairBox(EndCertificate<T>& c, const TileMap& map, Vec2<T> a, Vec2<T> b, const GridBox& box, const GridBox& least) {
    using S = ScalarTraits<T>;
    const int ts = map.tileSize();
    std::int64_t x0, x1, y0, y1;
    pxAround(a.x, b.x, box.x0 * ts, box.x1 * ts, x0, x1);
    pxAround(a.y, b.y, box.y0 * ts, box.y1 * ts, y0, y1);
    const Vec2<T> pxLo{S::fromInt(static_cast<int>(x0)), S::fromInt(static_cast<int>(y0))};
    const Vec2<T> pxHi{S::fromInt(static_cast<int>(x1)), S::fromInt(static_cast<int>(y1))};
    const Vec2<T> candidates[2][2] = {{boxLo<T>(least, ts), boxHi<T>(least, ts)}, {pxLo, pxHi}};
    for (const auto& [lo, hi] : candidates) {
        const PairFit fit = pairFit(c, map, lo, hi);
        if (fit == PairFit::None) continue;
        c.lo = lo;
        c.hi = hi;
        if (fit == PairFit::Open && !(c.inOpenBox(a) && c.inOpenBox(b))) continue;
        c.strict = fit == PairFit::Open;
        c.box = c.boxInCone = true;
        return true;
    }
    return false;
}

/// Builds the box for a move from a to b under c's cone (which must hold): the move's least box
/// of empty tiles, grown while its tiles stay empty and it stays within G, so that later moves
/// stay inside it. Notes whether it lies strictly inside the cone: then a move within it is
/// proven quiet by comparisons alone, else by two exact signs per point.
template <class T>
bool buildBox(EndCertificate<T>& c, const TileMap& map, Vec2<T> a, Vec2<T> b) {
    const int ts = map.tileSize();
    const std::int64_t bound[4] = {c.gx0, c.gx1, c.gy0, c.gy1};
    c.boxGeneration = kNoBoxGeneration; // a new box: what the boxes meet is asked again
    GridBox least{};
    if (!leastBox(map, a, b, bound, least)) return false;
    auto inDisk = [&](const GridBox& g) { return boxInDisk(c, boxLo<T>(g, ts), boxHi<T>(g, ts)); };
    auto grown = [&](std::int64_t tiles, bool disk) {
        auto accept = [&](const GridBox& g) { return !disk || inDisk(g); };
        // Open space first: the box grown by `tiles` on every side (up to the bound), in one read
        // of the map, is what the strips below would reach when all their tiles are empty.
        GridBox box{std::max(least.x0 - tiles, bound[0]), std::max(least.y0 - tiles, bound[2]),
                    std::min(least.x1 + tiles, bound[1]), std::min(least.y1 + tiles, bound[3])};
        if (accept(box) && map.emptyRect(box.x0, box.y0, box.x1, box.y1)) return box;
        box = least;
        // A side that fails to grow fails again later: its strip only lengthens as the other
        // sides grow (keeping the solid tile it met), and a box past the bound, or with a
        // corner out of the disk, only grows farther out (the rounded distances grow with the
        // exact ones). So it is not tried again.
        bool open[4] = {true, true, true, true};
        for (std::int64_t i = 0; i < tiles; ++i) {
            bool grew = false;
            for (int side = 0; side < 4; ++side)
                if (open[side]) grew = (open[side] = box.grow(map, side, bound, accept)) || grew;
            if (!grew) break;
        }
        return box;
    };
    // float: a cone that left out corners beyond its disk holds only for a box in the disk. A
    // box grown in open space that stays in the disk is the one grown within it, so one growth
    // serves both.
    if (c.reach2 > 0 && !inDisk(least)) return false;
    GridBox box = grown(kBoxGrow<T>, c.reach2 > 0);
    if (c.pair) return pairBox(c, map, a, b, box, least);
    c.strict = false;
    c.lo = boxLo<T>(box, ts);
    c.hi = boxHi<T>(box, ts);
    c.box = true;
    c.boxInCone = boxFitsCone(c, c.lo, c.hi);
    // float decides a sign in a few operations of double (insideConeOf): a big box, checked by
    // signs, lasts longest. Other scalars pay wide products per sign, so they take the biggest
    // box that fits the cone, checked by comparisons alone: a smaller box of tiles, else a box
    // of whole px around the move and two more like it (which fits beside a cone's ray, as a
    // rope hanging along the line of a wall's face).
    if constexpr (!kCheapSigns<T>) {
        for (std::int64_t tiles = kBoxGrow<T> / 2; !c.boxInCone && tiles >= 0;
             tiles = tiles > 1 ? tiles / 2 : tiles - 1) {
            const GridBox smaller = grown(tiles, false);
            if (boxFitsCone(c, boxLo<T>(smaller, ts), boxHi<T>(smaller, ts))) {
                c.lo = boxLo<T>(smaller, ts);
                c.hi = boxHi<T>(smaller, ts);
                c.boxInCone = true;
            }
        }
        std::int64_t x0, x1, y0, y1;
        pxSpan(a.x, b.x, box.x0 * ts, box.x1 * ts, x0, x1);
        pxSpan(a.y, b.y, box.y0 * ts, box.y1 * ts, y0, y1);
        using S = ScalarTraits<T>;
        const Vec2<T> lo{S::fromInt(static_cast<int>(x0)), S::fromInt(static_cast<int>(y0))};
        const Vec2<T> hi{S::fromInt(static_cast<int>(x1)), S::fromInt(static_cast<int>(y1))};
        if (!c.boxInCone && boxFitsCone(c, lo, hi)) {
            c.lo = lo;
            c.hi = hi;
            c.boxInCone = true;
        }
    }
    return true;
}

/// Keeps the box [lo, hi] (px, grid vertices, its tiles empty on the map the new cone c was
/// built on) for c when it still serves: it holds the move s→t, lies in c's G and, for a cone with
/// a disk, in the disk. Then the new cone costs no box build. Scalars with costly signs keep it
/// only when it fits the cone, where buildBox would look for a box that does.
template <class T>
bool keepBox(EndCertificate<T>& c, const TileMap& map, Vec2<T> lo, Vec2<T> hi, Vec2<T> s, Vec2<T> t) {
    const int ts = map.tileSize();
    c.lo = lo;
    c.hi = hi;
    c.boxGeneration = kNoBoxGeneration;
    if (c.pair || !c.inBox(s) || !c.inBox(t)) return false;
    if (!inGrid(c, lo, hi, ts)) return false;
    if (c.reach2 > 0 && !boxInDisk(c, lo, hi)) return false;
    c.boxInCone = boxFitsCone(c, lo, hi);
    if (!kCheapSigns<T> && !c.boxInCone) return false;
    c.box = true;
    return true;
}

/// True when the move a→b, within c's box, is quiet under c's cone. The point last proven inside
/// the cone is remembered: the next move usually starts there, and needs only its end tested.
template <class T>
UMIROPE_INLINE bool quietWithin(EndCertificate<T>& c, Vec2<T> a, Vec2<T> b) {
    if (c.boxInCone) return !c.strict || (c.inOpenBox(a) && c.inOpenBox(b));
    if (!(c.proven && c.provenAt == a) && !insideConeOf(c, a)) return false;
    if (!insideConeOf(c, b)) return false;
    c.proven = true;
    c.provenAt = b;
    return true;
}

// An end at s, the grid vertex (vx, vy) (vertex indices), moving off both its grid lines into a
// full tile: the exact code stops it where it stands with both axes blocked (on full tiles an
// end at a vertex stays), unless a slope among the four tiles around the vertex lets it slide
// out along a face (vertexSlide), which goes to the exact code. A motion along a grid line walks
// cracks instead.
template <class T>
bool cornerStop(const TileMap& map, Vec2<T> s, Vec2<T> t, std::int64_t vx, std::int64_t vy, Vec2<T>& landed,
                Blocks& blocks) {
    const int sx = compareOf(t.x, s.x), sy = compareOf(t.y, s.y);
    if (sx == 0 || sy == 0) return false;
    if (shapeAt(map, sx > 0 ? vx : vx - 1, sy > 0 ? vy : vy - 1) != TileShape::Full) return false;
    for (int k = 0; k < 4; ++k) {
        const TileShape around = shapeAt(map, vx - 1 + (k & 1), vy - 1 + (k >> 1));
        if (around != TileShape::Empty && around != TileShape::Full) return false;
    }
    landed = s;
    blocks = Blocks{};
    blocks.x = blocks.y = true;
    return true;
}

/// A move of an end lying on a full tile's face (a floor, a wall, a ceiling) into that face: the
/// exact code (clipMotion) stops it where it is, keeps the component along the face, and slides
/// there along the face's grid line (at a grid vertex: cornerStop). True, with the point the end
/// lands on and the faces blocked, when the move is such a one; proven with comparisons and a
/// tile read or five. The slide enters no crack only if the tiles on the free side of the line
/// are empty along it: the caller's box shows that (a box of empty tiles with area that holds s
/// and `landed`, with the full tile beside s, lies wholly on the free side).
template <class T>
bool faceStop(const TileMap& map, Vec2<T> s, Vec2<T> t, Vec2<T>& landed, Blocks& blocks) {
    const int ts = map.tileSize();
    const std::int64_t cx = cellOf(s.x, ts), cy = cellOf(s.y, ts);
    const bool onX = s.x == tileCoord<T>(cx, ts), onY = s.y == tileCoord<T>(cy, ts);
    if (!onX && !onY) return false; // inside a cell: no face
    if (onX && onY) return cornerStop(map, s, t, cx, cy, landed, blocks);
    // The motion's sign across the face's line; along it (0) it is no face stop.
    const int across = onY ? compareOf(t.y, s.y) : compareOf(t.x, s.x);
    if (across == 0) return false;
    // The tile the motion enters at once (firstTileEntry's start cell): a full one stops it on
    // its face; a slope's has its own entry (slopeStartEntry).
    const std::int64_t tx = onX && across < 0 ? cx - 1 : cx, ty = onY && across < 0 ? cy - 1 : cy;
    if (shapeAt(map, tx, ty) != TileShape::Full) return false;
    landed = onY ? Vec2<T>{t.x, s.y} : Vec2<T>{s.x, t.y};
    // A stop where it stands keeps s's own bits (the exact code never moves the end then).
    if (landed == s) landed = s;
    blocks = Blocks{};
    blocks.x = onX;
    blocks.y = onY;
    return true;
}

} // namespace umirope::detail
