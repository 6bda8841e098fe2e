// The exact reference checker (exact_check.hpp): GMP rationals, no tolerance, no product code.
#include "checkers/exact_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace umirope::exact {

namespace {

using detail::cat;

template <class N>
std::string num(N v) {
    return std::to_string(v);
}

// Where a point lies relative to the solid region.
enum class Place {
    Free,         // open space, or on the region's boundary (a face, a convex or concave corner)
    TileInterior, // inside the open square of a solid tile
    Crack,        // on the open edge shared by two solid tiles
    FullVertex,   // on a grid vertex with four solid tiles around it
    BoxSolid,     // solid all round only with the moving boxes: in a box, or on a seam of one
};

const char* placeName(Place p) {
    switch (p) {
    case Place::Free:
        return "free";
    case Place::TileInterior:
        return "the interior of solid tile";
    case Place::Crack:
        return "the crack between solid tiles";
    case Place::FullVertex:
        return "the vertex inside four solid tiles at";
    case Place::BoxSolid:
        return "a moving box's interior or a seam between a box and other scenery";
    }
    return "?";
}

// floor(q) clamped to [lo, hi] (values beyond are all outside the map alike).
long floorClamped(const mpq_class& q, long lo, long hi) {
    mpz_class f;
    mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
    if (f < lo) return lo;
    if (f > hi) return hi;
    return f.get_si();
}

bool isInteger(const mpq_class& q) { return q.get_den() == 1; }

int sgn(const mpq_class& q) { return ::sgn(q); }

// A place and the tile or vertex it names (for messages).
struct Located {
    Place place = Place::Free;
    long cx = 0, cy = 0;        // tile (interior), vertex (full vertex), or the crack's tile pair
    bool crackVertical = false; // the crack runs along x = const (tiles (cx-1, cy) and (cx, cy))
};

// The eight open 45° sectors around a point, as TileMap numbers them (sector k between
// directions k·45° and (k+1)·45°, y down), each named by a direction strictly inside it. Every
// face of the solid region lies on a line x = k·T, y = k·T or x ± y = k·T, all at multiples of
// 45°, so near any point each open sector lies in one tile and wholly inside or outside its
// polygon: the direction inside it decides for all of it.
constexpr int kSectorInX[8] = {2, 1, -1, -2, -2, -1, 1, 2};
constexpr int kSectorInY[8] = {1, 2, 2, 1, -1, -2, -2, -1};
// The edges of the sectors: direction k·45°.
constexpr int kEdgeX[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kEdgeY[8] = {0, 1, 1, 1, 0, -1, -1, -1};

// Is the tile-local point (fu, fv) (in tile units, [0, 1]²) moved an infinitesimal step along
// (dx, dy) inside the closed polygon of a tile of this shape? The polygons: the square, and the
// four right triangles cut on a diagonal (◢: u + v >= 1, ◣: v >= u, ◥: u >= v, ◤: u + v <= 1).
bool shapeHolds(TileShape shape, const mpq_class& fu, const mpq_class& fv, int dx, int dy) {
    // The sign of a linear form at the point, or of its derivative along the step when it is 0.
    auto side = [](const mpq_class& value, int slope) {
        const int s = sgn(value);
        return s != 0 ? s : (slope > 0 ? 1 : (slope < 0 ? -1 : 0));
    };
    switch (shape) {
    case TileShape::Empty:
        return false;
    case TileShape::Full:
        return true;
    case TileShape::SlopeBR:
        return side(fu + fv - 1, dx + dy) > 0;
    case TileShape::SlopeBL:
        return side(fv - fu, dy - dx) > 0;
    case TileShape::SlopeTR:
        return side(fu - fv, dx - dy) > 0;
    case TileShape::SlopeTL:
        return side(1 - fu - fv, -dx - dy) > 0;
    }
    return false;
}

class Grid {
public:
    Grid(const TileMap& map, const std::vector<QBox>& boxes)
        : map_(map), boxes_(boxes), ts_(map.tileSize()), loX_(-2), hiX_(static_cast<long>(map.width()) + 2), loY_(-2),
          hiY_(static_cast<long>(map.height()) + 2), slopes_(map.slopeCount() > 0) {}

    TileShape shape(long cx, long cy) const {
        if (cx < 0 || cy < 0 || cx >= map_.width() || cy >= map_.height()) return TileShape::Empty;
        return map_.shape(static_cast<int>(cx), static_cast<int>(cy));
    }

    // Which of the eight open sectors around the point (x, y) px are solid (bit k: sector k), read
    // from the tiles' polygons: the tile each sector starts in, and which side of the tile's
    // diagonal it leaves the point by.
    unsigned sectors(const mpq_class& x, const mpq_class& y) const { return tileSectors(x, y) | boxSectors(x, y); }

    // The sectors around (x, y) px that start inside some box's open interior: on a face the
    // sector's direction decides (every face is at 0° or 90°, never along a sector).
    unsigned boxSectors(const mpq_class& x, const mpq_class& y) const {
        auto along = [](const mpq_class& v, const mpq_class& lo, const mpq_class& hi, int d) {
            return (lo < v && v < hi) || (v == lo && d > 0) || (v == hi && d < 0);
        };
        unsigned mask = 0;
        for (const QBox& b : boxes_)
            for (int k = 0; k < 8; ++k)
                if (along(x, b.lo.x, b.hi.x, kSectorInX[k]) && along(y, b.lo.y, b.hi.y, kSectorInY[k])) mask |= 1u << k;
        return mask;
    }

    // Is (x, y) px a corner of some box?
    bool boxCorner(const mpq_class& x, const mpq_class& y) const {
        for (const QBox& b : boxes_)
            if ((x == b.lo.x || x == b.hi.x) && (y == b.lo.y || y == b.hi.y)) return true;
        return false;
    }

    bool hasBoxes() const { return !boxes_.empty(); }

    // The tiles' solid sectors alone.
    unsigned tileSectors(const mpq_class& x, const mpq_class& y) const {
        const mpq_class u = x / ts_, v = y / ts_;
        const bool iu = isInteger(u), iv = isInteger(v);
        const long fu = floorClamped(u, loX_, hiX_), fv = floorClamped(v, loY_, hiY_);
        unsigned mask = 0;
        for (int k = 0; k < 8; ++k) {
            const int dx = kSectorInX[k], dy = kSectorInY[k];
            // On a grid line the step leaves it into the tile on the side it points to.
            const long cx = iu && dx < 0 ? fu - 1 : fu;
            const long cy = iv && dy < 0 ? fv - 1 : fv;
            const TileShape sh = shape(cx, cy);
            if (sh == TileShape::Empty) continue;
            if (sh == TileShape::Full || shapeHolds(sh, u - cx, v - cy, dx, dy)) mask |= 1u << k;
        }
        return mask;
    }

    Located locate(const mpq_class& x, const mpq_class& y) const {
        const mpq_class u = x / ts_, v = y / ts_;
        const bool iu = isInteger(u), iv = isInteger(v);
        Located l;
        l.cx = floorClamped(u, loX_, hiX_);
        l.cy = floorClamped(v, loY_, hiY_);
        // Inside the region: every sector around the point solid (the polygons are closed, so
        // the rays between the sectors are then solid too).
        if (sectors(x, y) != 0xFFu) return l;
        if (!boxes_.empty() && tileSectors(x, y) != 0xFFu)
            l.place = Place::BoxSolid;
        else if (!iu && !iv)
            l.place = Place::TileInterior;
        else if (iu && iv)
            l.place = Place::FullVertex;
        else {
            l.place = Place::Crack;
            l.crackVertical = iu;
        }
        return l;
    }

    // Parameters t in (0, 1) where segment p + t·d crosses a line of the map's grid: x = k·ts
    // (axis 0), y = k·ts (axis 1), x + y = k·ts (axis 2) or x − y = k·ts (axis 3), k over the
    // lines that meet the map (beyond them all is empty). The diagonals only when the map has
    // slopes: they are where a slope's face lies.
    void crossings(const QPoint& p, const QPoint& d, int axis, std::vector<mpq_class>& ts) const {
        if (axis >= 2 && !slopes_) return;
        auto along = [axis](const QPoint& q) -> mpq_class {
            if (axis == 0) return q.x;
            if (axis == 1) return q.y;
            if (axis == 2) return q.x + q.y;
            return q.x - q.y;
        };
        const mpq_class p0 = along(p), d0 = along(d);
        if (sgn(d0) == 0) return;
        const long w = map_.width(), h = map_.height();
        const long first = axis == 3 ? -h : 0;
        const long last = axis == 0 ? w : (axis == 1 ? h : (axis == 2 ? w + h : w));
        const mpq_class q0 = p0 / ts_, q1 = (p0 + d0) / ts_;
        const mpq_class& lo = q0 < q1 ? q0 : q1;
        const mpq_class& hi = q0 < q1 ? q1 : q0;
        // ceil(lo) .. floor(hi), within [first, last].
        mpz_class c;
        mpz_cdiv_q(c.get_mpz_t(), lo.get_num_mpz_t(), lo.get_den_mpz_t());
        const long k0 = c < first ? first : (c > last ? last + 1 : c.get_si());
        const long k1 = floorClamped(hi, first - 1, last);
        for (long k = k0; k <= k1; ++k) {
            mpq_class t = (mpq_class(k * ts_) - p0) / d0;
            if (sgn(t) > 0 && t < 1) ts.push_back(std::move(t));
        }
    }

    // Parameters t in (0, 1) where segment p + t·d crosses a face line of a box (x = lo.x, hi.x;
    // y = lo.y, hi.y).
    void boxCrossings(const QPoint& p, const QPoint& d, std::vector<mpq_class>& ts) const {
        auto push = [&ts](const mpq_class& at, const mpq_class& from, const mpq_class& step) {
            if (sgn(step) == 0) return;
            mpq_class t = (at - from) / step;
            if (sgn(t) > 0 && t < 1) ts.push_back(std::move(t));
        };
        for (const QBox& b : boxes_) {
            push(b.lo.x, p.x, d.x);
            push(b.hi.x, p.x, d.x);
            push(b.lo.y, p.y, d.y);
            push(b.hi.y, p.y, d.y);
        }
    }

    int tileSize() const { return ts_; }

private:
    const TileMap& map_;
    const std::vector<QBox>& boxes_;
    int ts_;
    long loX_, hiX_, loY_, hiY_;
    bool slopes_;
};

// A convex vertex of the region: some maximal run of solid sectors around it spans under 180°
// (one to three sectors: a slope's tip 45°, a full tile's corner 90°, the top of a ramp on a
// flat top 135°). Four in a run is a flat face or a straight ramp, more a concave corner.
bool convexSectorRun(unsigned mask) {
    if (mask == 0 || mask == 0xFFu) return false;
    for (int k = 0; k < 8; ++k) {
        if (!((mask >> k) & 1u) || ((mask >> ((k + 7) & 7)) & 1u)) continue; // not a run's start
        int run = 0;
        while ((mask >> ((k + run) & 7)) & 1u) ++run;
        if (run <= 3) return true;
    }
    return false;
}

std::string numText(const mpq_class& q) {
    char buf[64];
    const double d = q.get_d();
    if (std::isfinite(d) && mpq_class(d) == q) {
        const float f = static_cast<float>(d);
        if (static_cast<double>(f) == d)
            std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(f));
        else
            std::snprintf(buf, sizeof buf, "%.17g", d);
        return buf;
    }
    std::snprintf(buf, sizeof buf, "~%.17g", d);
    return buf;
}

std::string where(const Located& l) {
    std::string s = placeName(l.place);
    if (l.place == Place::Crack)
        s += l.crackVertical ? cat(" (", num(l.cx - 1), ", ", num(l.cy), ") | (", num(l.cx), ", ", num(l.cy), ")")
                             : cat(" (", num(l.cx), ", ", num(l.cy - 1), ") / (", num(l.cx), ", ", num(l.cy), ")");
    else
        s += cat(" (", num(l.cx), ", ", num(l.cy), ")");
    return s;
}

std::string pointName(std::size_t i, std::size_t n) {
    if (i == 0) return "end A";
    if (i + 1 == n) return "end B";
    return cat("bend ", num(i - 1));
}

QPoint lerp(const QPoint& p, const QPoint& d, const mpq_class& t) { return {p.x + d.x * t, p.y + d.y * t}; }

mpq_class cross(const mpq_class& ax, const mpq_class& ay, const mpq_class& bx, const mpq_class& by) {
    return ax * by - ay * bx;
}

// Invariant 2 for one segment: the first point of it inside the solid region, if any.
bool segmentEnters(const Grid& g, const QPoint& p, const QPoint& q, QPoint& at, Located& loc) {
    const QPoint d{q.x - p.x, q.y - p.y};
    std::vector<mpq_class> ts{mpq_class(0), mpq_class(1)};
    g.crossings(p, d, 0, ts);
    g.crossings(p, d, 1, ts);
    g.crossings(p, d, 2, ts);
    g.crossings(p, d, 3, ts);
    g.boxCrossings(p, d, ts);
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    // Between two consecutive crossings the open piece lies in one face of the grid cut by its
    // diagonals (or along one line of it), where no polygon edge starts or ends: its midpoint
    // decides for all of it. The crossings themselves are tested too.
    for (std::size_t i = 0; i < ts.size(); ++i) {
        const QPoint c = lerp(p, d, ts[i]);
        const Located l = g.locate(c.x, c.y);
        if (l.place != Place::Free) {
            at = c;
            loc = l;
            return true;
        }
        if (i + 1 < ts.size()) {
            const QPoint m = lerp(p, d, (ts[i] + ts[i + 1]) / 2);
            const Located lm = g.locate(m.x, m.y);
            if (lm.place != Place::Free) {
                at = m;
                loc = lm;
                return true;
            }
        }
    }
    return false;
}

// The closed cone from u to v (less than 180°, orientation w = sign(cross(u, v)) != 0): does it
// hold direction r?
bool inClosedCone(const mpq_class& ux, const mpq_class& uy, const mpq_class& vx, const mpq_class& vy, int w, int rx,
                  int ry) {
    const mpq_class ur = cross(ux, uy, mpq_class(rx), mpq_class(ry));
    const mpq_class rv = cross(mpq_class(rx), mpq_class(ry), vx, vy);
    return w * sgn(ur) >= 0 && w * sgn(rv) >= 0;
}

} // namespace

bool toRational(float v, mpq_class& out) {
    if (!std::isfinite(v)) return false;
    out = mpq_class(static_cast<double>(v)); // exact: mpq_set_d converts without rounding
    return true;
}

bool toRational(Fixed v, mpq_class& out) {
    if (v.raw() == Fixed::kMaxRaw || v.raw() == Fixed::kMinRaw) return false;
    out = mpq_class(mpz_class(static_cast<long>(v.raw())), mpz_class(65536));
    out.canonicalize();
    return true;
}

std::string pointText(const QPoint& p) { return cat("(", numText(p.x), ", ", numText(p.y), ")"); }

std::vector<Violation> checkPolyline(const TileMap& map, const std::vector<QPoint>& points,
                                     const std::vector<int>& sides) {
    return checkPolyline(map, std::vector<QBox>{}, points, sides);
}

std::vector<Violation> checkPolyline(const TileMap& map, const std::vector<QBox>& boxes,
                                     const std::vector<QPoint>& points, const std::vector<int>& sides) {
    std::vector<Violation> bad;
    const std::size_t n = points.size();
    if (n < 2) {
        bad.push_back({2, 0, cat("a rope has at least two points, got ", num(n))});
        return bad;
    }
    if (sides.size() != n - 2) bad.push_back({3, 0, cat(num(sides.size()), " sides for ", num(n - 2), " bends")});
    const Grid g(map, boxes);
    const int ts = g.tileSize();

    // Ends: not inside the solid region.
    for (std::size_t i : {std::size_t{0}, n - 1}) {
        const Located l = g.locate(points[i].x, points[i].y);
        if (l.place != Place::Free)
            bad.push_back({2, i, cat(pointName(i, n), " at ", pointText(points[i]), " lies in ", where(l))});
    }
    // Invariant 1 and 3, bend by bend.
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const QPoint& c = points[i];
        const std::string name = cat(pointName(i, n), " at ", pointText(c));
        const mpq_class u = c.x / ts, v = c.y / ts;
        const bool onVertex = isInteger(u) && isInteger(v);
        const bool onBoxCorner = g.boxCorner(c.x, c.y);
        unsigned mask = 0; // the solid sectors around the vertex (bit k: sector k)
        if (!onVertex && !onBoxCorner) {
            bad.push_back(
                {1, i,
                 cat(name, g.hasBoxes() ? " is not on a grid vertex or a box corner" : " is not on a grid vertex")});
        } else if (!onVertex || g.boxSectors(c.x, c.y) != 0) {
            // A box's corner, or a vertex a box touches: the union's sectors decide.
            mask = g.sectors(c.x, c.y);
            if (!convexSectorRun(mask))
                bad.push_back({1, i,
                               cat(name, onBoxCorner ? " (a box corner)" : " (a grid vertex a box touches)",
                                   " is not a convex corner of the tiles and boxes (", num(__builtin_popcount(mask)),
                                   " of 8 sectors solid, no run under 180°)")});
        } else {
            const long vx = floorClamped(u, -2, static_cast<long>(map.width()) + 2);
            const long vy = floorClamped(v, -2, static_cast<long>(map.height()) + 2);
            mask = g.sectors(c.x, c.y);
            if (!convexSectorRun(mask)) {
                const bool ul = g.shape(vx - 1, vy - 1) != TileShape::Empty,
                           ur = g.shape(vx, vy - 1) != TileShape::Empty;
                const bool dl = g.shape(vx - 1, vy) != TileShape::Empty, dr = g.shape(vx, vy) != TileShape::Empty;
                const int count = ul + ur + dl + dr;
                const bool sideBySide = count == 2 && !((ul && dr) || (ur && dl));
                bad.push_back({1, i,
                               cat(name, " (vertex ", num(vx), ", ", num(vy), ") is not a convex corner: ", num(count),
                                   " solid tiles around it", sideBySide ? " side by side" : "", " (",
                                   num(__builtin_popcount(mask)), " of 8 sectors solid, no run under 180°)")});
            }
        }
        const QPoint& p = points[i - 1];
        const QPoint& q = points[i + 1];
        const mpq_class inx = c.x - p.x, iny = c.y - p.y, outx = q.x - c.x, outy = q.y - c.y;
        const bool inZero = sgn(inx) == 0 && sgn(iny) == 0, outZero = sgn(outx) == 0 && sgn(outy) == 0;
        if (inZero || outZero) {
            bad.push_back(
                {3, i,
                 cat(name, ": zero-length segment (", pointName(inZero ? i - 1 : i + 1, n), " lies exactly on it)")});
            continue;
        }
        const int turn = sgn(cross(inx, iny, outx, outy));
        if (turn == 0) {
            const bool folds = sgn(inx * outx + iny * outy) < 0;
            bad.push_back(
                {3, i, cat(name, folds ? " folds the rope back on itself (180°)" : " does not turn (straight)")});
            continue;
        }
        const int side = i - 1 < sides.size() ? sides[i - 1] : 0;
        if (side != turn)
            bad.push_back({3, i, cat(name, " turns ", turn > 0 ? "+1" : "-1", " but stores side ", num(side))});
        if (onVertex || onBoxCorner) {
            // The turn's cone, from the reversed incoming direction to the outgoing one.
            const mpq_class ux = -inx, uy = -iny;
            const int w = sgn(cross(ux, uy, outx, outy));
            // A solid sector of the corner, both its edges in the closed cone.
            bool inside = false;
            for (int k = 0; k < 8 && !inside; ++k)
                if (((mask >> k) & 1u) && inClosedCone(ux, uy, outx, outy, w, kEdgeX[k], kEdgeY[k]) &&
                    inClosedCone(ux, uy, outx, outy, w, kEdgeX[(k + 1) & 7], kEdgeY[(k + 1) & 7]))
                    inside = true;
            if (!inside)
                bad.push_back(
                    {3, i,
                     cat(name,
                         ": no solid tile of the corner lies inside the turn (no solid sector between its edges)")});
        }
    }
    // Invariant 2, segment by segment.
    for (std::size_t i = 0; i + 1 < n; ++i) {
        QPoint at;
        Located loc;
        if (segmentEnters(g, points[i], points[i + 1], at, loc))
            bad.push_back({2, i,
                           cat("segment ", num(i), " ", pointText(points[i]), " -> ", pointText(points[i + 1]),
                               " meets ", where(loc), " at ", pointText(at))});
    }
    return bad;
}

std::vector<Violation> checkPolylineF(const TileMap& map, std::span<const Box<float>> boxes,
                                      const std::vector<Vec2<float>>& points, const std::vector<int>& sides) {
    std::vector<QBox> qb;
    if (!toRational(boxes, qb)) return {{2, 0, "a box is not finite"}};
    std::vector<QPoint> q(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        if (!toRational(points[i].x, q[i].x) || !toRational(points[i].y, q[i].y))
            return {{2, i, cat("point ", num(i), " is not finite")}};
    return checkPolyline(map, qb, q, sides);
}

std::vector<Violation> checkPolylineF(const TileMap& map, const std::vector<Vec2<float>>& points,
                                      const std::vector<int>& sides) {
    std::vector<QPoint> q(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        if (!toRational(points[i].x, q[i].x) || !toRational(points[i].y, q[i].y))
            return {{2, i, cat("point ", num(i), " is not finite")}};
    return checkPolyline(map, q, sides);
}

std::string describe(const std::vector<Violation>& violations) {
    std::string out;
    for (const auto& v : violations) out += cat("[", num(v.invariant), "] ", v.what, "; ");
    return out;
}

} // namespace umirope::exact
