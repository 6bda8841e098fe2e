#include "umirope_tools/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace umirope {

namespace {

// An open half-plane n·p > c, px.
struct HalfPlane {
    double nx, ny, c;
};

// Cyrus–Beck: does a→b meet the intersection of the open half-planes?
bool segmentMeetsOpenPolygon(Vec2<double> a, Vec2<double> b, const HalfPlane* planes, int count) {
    double t0 = 0.0, t1 = 1.0;
    const double dx = b.x - a.x, dy = b.y - a.y;
    for (int i = 0; i < count; ++i) {
        const HalfPlane& h = planes[i];
        const double rate = h.nx * dx + h.ny * dy;         // n·d
        const double room = h.nx * a.x + h.ny * a.y - h.c; // n·a − c: > 0 inside at t = 0
        if (rate == 0.0) {
            if (room <= 0.0) return false; // parallel and outside or on the boundary
            continue;
        }
        const double r = -room / rate;
        if (rate > 0.0)
            t0 = std::max(t0, r);
        else
            t1 = std::min(t1, r);
        if (!(t0 < t1)) return false;
    }
    return t0 < t1;
}

// The open polygon of tile (cx, cy) of this shape shrunk by inset px, as half-planes; returns how
// many (0: nothing solid). Squares of t px; a slope is the right triangle on the square's
// diagonal: ◢ u + v > 1, ◣ v > u, ◥ u > v, ◤ u + v < 1 (u, v across the tile, 0 to 1).
int tilePolygon(TileShape shape, long cx, long cy, double t, double inset, HalfPlane* out) {
    if (shape == TileShape::Empty) return 0;
    const double x0 = cx * t, y0 = cy * t, x1 = (cx + 1) * t, y1 = (cy + 1) * t;
    out[0] = {1.0, 0.0, x0 + inset};
    out[1] = {-1.0, 0.0, -(x1 - inset)};
    out[2] = {0.0, 1.0, y0 + inset};
    out[3] = {0.0, -1.0, -(y1 - inset)};
    const double diag = inset * std::sqrt(2.0);
    switch (shape) {
    case TileShape::SlopeBR:
        out[4] = {1.0, 1.0, x0 + y0 + t + diag};
        return 5;
    case TileShape::SlopeBL:
        out[4] = {-1.0, 1.0, y0 - x0 + diag};
        return 5;
    case TileShape::SlopeTR:
        out[4] = {1.0, -1.0, x0 - y0 + diag};
        return 5;
    case TileShape::SlopeTL:
        out[4] = {-1.0, -1.0, -(x0 + y0 + t) + diag};
        return 5;
    default:
        return 4;
    }
}

// Is side `side` (0 left, 1 right, 2 top, 3 bottom) of a tile of this shape wholly solid?
bool fullSide(TileShape shape, int side) {
    switch (shape) {
    case TileShape::Full:
        return true;
    case TileShape::SlopeBR:
        return side == 1 || side == 3; // ◢
    case TileShape::SlopeBL:
        return side == 0 || side == 3; // ◣
    case TileShape::SlopeTR:
        return side == 1 || side == 2; // ◥
    case TileShape::SlopeTL:
        return side == 0 || side == 2; // ◤
    default:
        return false;
    }
}

// Is the tile-local point (u, v) in [0, 1]² inside the closed polygon of a tile of this shape?
bool shapeContains(TileShape shape, double u, double v) {
    switch (shape) {
    case TileShape::Full:
        return true;
    case TileShape::SlopeBR:
        return u + v >= 1.0;
    case TileShape::SlopeBL:
        return v >= u;
    case TileShape::SlopeTR:
        return u >= v;
    case TileShape::SlopeTL:
        return u + v <= 1.0;
    default:
        return false;
    }
}

// The solid 45° sectors around grid vertex (vx, vy) (bit k: the open cone between directions
// k·45° and (k+1)·45°, y down), from the tiles' polygons: a point an eighth of a tile into each
// sector, tested against the tile it lies in.
unsigned vertexSectors(const TileMap& map, int vx, int vy) {
    static constexpr double kInX[8] = {2, 1, -1, -2, -2, -1, 1, 2};
    static constexpr double kInY[8] = {1, 2, 2, 1, -1, -2, -2, -1};
    unsigned mask = 0;
    for (int k = 0; k < 8; ++k) {
        const int cx = kInX[k] > 0 ? vx : vx - 1, cy = kInY[k] > 0 ? vy : vy - 1;
        const double u = kInX[k] > 0 ? kInX[k] / 8.0 : 1.0 + kInX[k] / 8.0;
        const double v = kInY[k] > 0 ? kInY[k] / 8.0 : 1.0 + kInY[k] / 8.0;
        if (shapeContains(map.shape(cx, cy), u, v)) mask |= 1u << k;
    }
    return mask;
}

// Convex: some maximal run of solid sectors spans under 180° (a tip, a corner, the top of a ramp).
bool convexSectors(unsigned mask) {
    if (mask == 0 || mask == 0xFFu) return false;
    for (int k = 0; k < 8; ++k) {
        if (!((mask >> k) & 1u) || ((mask >> ((k + 7) & 7)) & 1u)) continue;
        int run = 0;
        while ((mask >> ((k + run) & 7)) & 1u) ++run;
        if (run <= 3) return true;
    }
    return false;
}

double cross(Vec2<double> a, Vec2<double> b) { return a.x * b.y - a.y * b.x; }

// Points the checker can reason about: finite and within 2^40 px, so that every tile index it
// derives fits its integer type. A rope never leaves 2^24 px; a caller may pass anything.
constexpr double kSaneExtent = 1099511627776.0;
bool sane(Vec2<double> p) { return std::fabs(p.x) <= kSaneExtent && std::fabs(p.y) <= kSaneExtent; }

// --- Moving boxes --------------------------------------------------------------------------

// Directions strictly inside each 45° sector (as vertexSectors numbers them), px.
constexpr int kSectorInX[8] = {2, 1, -1, -2, -2, -1, 1, 2};
constexpr int kSectorInY[8] = {1, 2, 2, 1, -1, -2, -2, -1};

// The sectors around p that start inside the open box: exact comparisons (a face is free, a
// point on it sees the box on one side).
unsigned boxSectors(const Box<double>& box, Vec2<double> p) {
    auto along = [](double v, double lo, double hi, int d) {
        return (lo < v && v < hi) || (v == lo && d > 0) || (v == hi && d < 0);
    };
    unsigned mask = 0;
    for (int k = 0; k < 8; ++k)
        if (along(p.x, box.lo.x, box.hi.x, kSectorInX[k]) && along(p.y, box.lo.y, box.hi.y, kSectorInY[k]))
            mask |= 1u << k;
    return mask;
}

unsigned boxesSectors(std::span<const Box<double>> boxes, Vec2<double> p) {
    unsigned mask = 0;
    for (const Box<double>& b : boxes) mask |= boxSectors(b, p);
    return mask;
}

// The tiles' solid sectors around any point p (a grid vertex, a face, open space), from their
// polygons: the tile each sector starts in, and for a slope which side of its diagonal. A
// coordinate within 1e-9 tile of a grid line is on it, a form within 1e-9 of 0 is on the
// diagonal (then the sector's direction decides), as the tiles-only check rounds.
unsigned tileSectorsAt(const TileMap& map, Vec2<double> p) {
    const double t = map.tileSize();
    double u = p.x / t, v = p.y / t;
    const bool iu = std::fabs(u - std::round(u)) <= 1e-9, iv = std::fabs(v - std::round(v)) <= 1e-9;
    if (iu) u = std::round(u);
    if (iv) v = std::round(v);
    if (iu && iv) {
        if (u < -1.0 || v < -1.0 || u > map.width() + 1.0 || v > map.height() + 1.0) return 0;
        return vertexSectors(map, static_cast<int>(u), static_cast<int>(v));
    }
    if (u < -2.0 || v < -2.0 || u > map.width() + 2.0 || v > map.height() + 2.0) return 0;
    const long fu = static_cast<long>(std::floor(u)), fv = static_cast<long>(std::floor(v));
    auto side = [](double value, int slope) {
        if (std::fabs(value) > 1e-9) return value > 0.0 ? 1 : -1;
        return slope > 0 ? 1 : (slope < 0 ? -1 : 0);
    };
    unsigned mask = 0;
    for (int k = 0; k < 8; ++k) {
        const int dx = kSectorInX[k], dy = kSectorInY[k];
        const long cx = iu && dx < 0 ? fu - 1 : fu, cy = iv && dy < 0 ? fv - 1 : fv;
        const double lu = u - cx, lv = v - cy;
        bool in = false;
        switch (map.shape(static_cast<int>(cx), static_cast<int>(cy))) {
        case TileShape::Full:
            in = true;
            break;
        case TileShape::SlopeBR:
            in = side(lu + lv - 1.0, dx + dy) > 0;
            break;
        case TileShape::SlopeBL:
            in = side(lv - lu, dy - dx) > 0;
            break;
        case TileShape::SlopeTR:
            in = side(lu - lv, dx - dy) > 0;
            break;
        case TileShape::SlopeTL:
            in = side(1.0 - lu - lv, -dx - dy) > 0;
            break;
        default:
            break;
        }
        if (in) mask |= 1u << k;
    }
    return mask;
}

// An open interval of a line, px.
struct Span1 {
    double lo, hi;
};

// The seam test along one axis-aligned line: the segment runs along the line (coordinate `at`
// on the other axis) over [s0, s1]; `before` and `after` hold the stretches of the line where a
// solid face meets it from the lower and the higher side. A seam: some stretch of both, and of
// the segment, longer than inset.
bool seamOverlap(const std::vector<Span1>& before, const std::vector<Span1>& after, double s0, double s1,
                 double inset) {
    for (const Span1& b : before)
        for (const Span1& a : after) {
            const double lo = std::max({b.lo, a.lo, s0}), hi = std::min({b.hi, a.hi, s1});
            if (hi - lo > inset) return true;
        }
    return false;
}

// The faces meeting the line {axis coordinate == at} from each side, over the stretch [s0, s1] of
// the other axis (axis 1: the line y = at, stretches in x; axis 0: x = at, stretches in y).
// Boxes always; tiles' full sides only when the line is a grid line and some box lies on it
// (tile against tile is the tiles-only check's crack).
void facesOnLine(const TileMap& map, std::span<const Box<double>> boxes, int axis, double at, double s0, double s1,
                 std::vector<Span1>& before, std::vector<Span1>& after) {
    auto lo = [axis](const Box<double>& b) { return axis == 1 ? b.lo.y : b.lo.x; };
    auto hi = [axis](const Box<double>& b) { return axis == 1 ? b.hi.y : b.hi.x; };
    auto lo2 = [axis](const Box<double>& b) { return axis == 1 ? b.lo.x : b.lo.y; };
    auto hi2 = [axis](const Box<double>& b) { return axis == 1 ? b.hi.x : b.hi.y; };
    for (const Box<double>& b : boxes) {
        if (hi(b) == at) before.push_back({lo2(b), hi2(b)}); // the box lies on the lower side
        if (lo(b) == at) after.push_back({lo2(b), hi2(b)});
    }
    if (before.empty() && after.empty()) return;
    const double t = map.tileSize();
    if (std::fabs(at / t - std::round(at / t)) * t > 1e-9) return;
    const long line = std::lround(at / t);
    const long c0 = static_cast<long>(std::floor(s0 / t)) - 1, c1 = static_cast<long>(std::floor(s1 / t)) + 1;
    for (long c = std::max(0L, c0); c <= std::min(static_cast<long>(axis == 1 ? map.width() : map.height()) - 1, c1);
         ++c) {
        // The tile before the line (row line−1 or column line−1) shows its bottom/right side.
        const TileShape prev = axis == 1 ? map.shape(static_cast<int>(c), static_cast<int>(line - 1))
                                         : map.shape(static_cast<int>(line - 1), static_cast<int>(c));
        const TileShape next = axis == 1 ? map.shape(static_cast<int>(c), static_cast<int>(line))
                                         : map.shape(static_cast<int>(line), static_cast<int>(c));
        if (fullSide(prev, axis == 1 ? 3 : 1)) before.push_back({c * t, (c + 1) * t});
        if (fullSide(next, axis == 1 ? 2 : 0)) after.push_back({c * t, (c + 1) * t});
    }
}

// The pieces joined into one string (appending: no chains of temporaries, which GCC 12's
// -Wrestrict misreads).
template <class... Piece>
std::string cat(const Piece&... pieces) {
    std::string out;
    (out.append(pieces), ...);
    return out;
}

std::string pointText(Vec2<double> p) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "(%.9g, %.9g)", p.x, p.y);
    return buf;
}

} // namespace

bool segmentCrossesSolid(const TileMap& map, Vec2<double> a, Vec2<double> b, double inset) {
    if (!sane(a) || !sane(b)) return true; // nothing can be vouched for (NaN fails `sane` too)
    const double t = map.tileSize();
    const double minx = std::min(a.x, b.x), maxx = std::max(a.x, b.x);
    const double miny = std::min(a.y, b.y), maxy = std::max(a.y, b.y);
    const long cx0 = std::max(0L, static_cast<long>(std::floor(minx / t)) - 1);
    const long cy0 = std::max(0L, static_cast<long>(std::floor(miny / t)) - 1);
    const long cx1 = std::min(static_cast<long>(map.width()) - 1, static_cast<long>(std::floor(maxx / t)) + 1);
    const long cy1 = std::min(static_cast<long>(map.height()) - 1, static_cast<long>(std::floor(maxy / t)) + 1);
    HalfPlane poly[5];
    for (long cy = cy0; cy <= cy1; ++cy)
        for (long cx = cx0; cx <= cx1; ++cx) {
            const int n = tilePolygon(map.shape(static_cast<int>(cx), static_cast<int>(cy)), cx, cy, t, inset, poly);
            if (n > 0 && segmentMeetsOpenPolygon(a, b, poly, n)) return true;
        }
    // A segment lying along the edge shared by two solid tile sides is inside the solid region
    // too, though it meets neither tile's interior.
    auto onLine = [&](double v) { return std::fabs(v / t - std::round(v / t)) * t <= 1e-9; };
    auto shape = [&](long cx, long cy) { return map.shape(static_cast<int>(cx), static_cast<int>(cy)); };
    if (a.y == b.y && onLine(a.y)) {
        const long line = std::lround(a.y / t);
        for (long cx = cx0; cx <= cx1; ++cx) {
            const double overlap = std::min(maxx, (cx + 1) * t) - std::max(minx, cx * t);
            if (overlap > inset && fullSide(shape(cx, line - 1), 3) && fullSide(shape(cx, line), 2)) return true;
        }
    }
    if (a.x == b.x && onLine(a.x)) {
        const long line = std::lround(a.x / t);
        for (long cy = cy0; cy <= cy1; ++cy) {
            const double overlap = std::min(maxy, (cy + 1) * t) - std::max(miny, cy * t);
            if (overlap > inset && fullSide(shape(line - 1, cy), 1) && fullSide(shape(line, cy), 0)) return true;
        }
    }
    return false;
}

bool pointInSolid(const TileMap& map, Vec2<double> p, double inset) {
    if (!sane(p)) return false; // not in any tile of a map (checkRopePolyline reports such points)
    const double t = map.tileSize();
    const long cx = static_cast<long>(std::floor(p.x / t));
    const long cy = static_cast<long>(std::floor(p.y / t));
    if (cx < 0 || cy < 0 || cx >= map.width() || cy >= map.height()) return false;
    const TileShape here = map.shape(static_cast<int>(cx), static_cast<int>(cy));
    if (here == TileShape::Empty) return false;
    // On the edge between two solid tile sides (the crack) is inside the solid region.
    if (p.x == cx * t && p.y > cy * t && p.y < (cy + 1) * t && fullSide(here, 0) &&
        fullSide(map.shape(static_cast<int>(cx) - 1, static_cast<int>(cy)), 1))
        return true;
    if (p.y == cy * t && p.x > cx * t && p.x < (cx + 1) * t && fullSide(here, 2) &&
        fullSide(map.shape(static_cast<int>(cx), static_cast<int>(cy) - 1), 3))
        return true;
    HalfPlane poly[5];
    const int n = tilePolygon(here, cx, cy, t, inset, poly);
    for (int i = 0; i < n; ++i)
        if (!(poly[i].nx * p.x + poly[i].ny * p.y > poly[i].c)) return false;
    return true;
}

std::vector<InvariantViolation> checkRopePolyline(const TileMap& map, const std::vector<Vec2<double>>& pts,
                                                  CheckTolerance tol) {
    std::vector<InvariantViolation> out;
    const double t = map.tileSize();
    for (std::size_t i = 0; i < pts.size(); ++i)
        if (!sane(pts[i])) {
            out.push_back({2, i, "point " + std::to_string(i) + " is not finite or is over 2^40 px from the origin"});
            return out;
        }
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        if (segmentCrossesSolid(map, pts[i], pts[i + 1], tol.penetration))
            out.push_back({2, i, "segment " + std::to_string(i) + " passes through a solid tile"});
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        const Vec2<double> c = pts[i];
        const double fx = c.x / t, fy = c.y / t;
        const double vx = std::round(fx), vy = std::round(fy);
        if (std::fabs(fx - vx) > 1e-9 || std::fabs(fy - vy) > 1e-9) {
            out.push_back({1, i - 1, "bend " + std::to_string(i - 1) + " is not on a grid vertex"});
            continue;
        }
        if (vx < -1.0 || vy < -1.0 || vx > map.width() + 1.0 || vy > map.height() + 1.0) {
            out.push_back({1, i - 1, "bend " + std::to_string(i - 1) + " is off the map"});
            continue;
        }
        const unsigned sectors = vertexSectors(map, static_cast<int>(vx), static_cast<int>(vy));
        if (!convexSectors(sectors)) {
            out.push_back({1, i - 1, "bend " + std::to_string(i - 1) + " is not on a convex corner"});
            continue;
        }
        // Invariant 3: a solid sector of the corner lies inside the turn.
        const Vec2<double> in{c.x - pts[i - 1].x, c.y - pts[i - 1].y};
        const Vec2<double> outv{pts[i + 1].x - c.x, pts[i + 1].y - c.y};
        const double lin = std::hypot(in.x, in.y), lout = std::hypot(outv.x, outv.y);
        if (lin == 0.0 || lout == 0.0) continue; // an end sitting on its bend: no turn to judge
        const double sine = cross(in, outv) / (lin * lout);
        if (std::fabs(sine) <= tol.straight && (in.x * outv.x + in.y * outv.y) > 0.0) continue; // straight
        // The inside of the turn is the cone from `outv` to `-in` (the smaller angle). A solid
        // sector's middle direction must lie inside it or on its edge.
        const Vec2<double> back{-in.x, -in.y};
        const double turnSign = cross(outv, back);
        static constexpr double kMidX[8] = {2, 1, -1, -2, -2, -1, 1, 2};
        static constexpr double kMidY[8] = {1, 2, 2, 1, -1, -2, -2, -1};
        bool inside = false;
        for (int k = 0; k < 8 && !inside; ++k) {
            if (!((sectors >> k) & 1u)) continue;
            const Vec2<double> d{kMidX[k], kMidY[k]};
            const double a = cross(outv, d) / lout, b = cross(d, back) / lin;
            if (turnSign > 0 ? (a >= -1e-9 && b >= -1e-9) : (turnSign < 0 ? (a <= 1e-9 && b <= 1e-9) : false))
                inside = true;
        }
        if (!inside)
            out.push_back({3, i - 1, "bend " + std::to_string(i - 1) + " does not turn around its solid corner"});
    }
    return out;
}

} // namespace umirope

namespace umirope {

bool segmentCrossesBoxes(const TileMap& map, std::span<const Box<double>> boxes, Vec2<double> a, Vec2<double> b,
                         double inset) {
    if (boxes.empty()) return false;
    if (!sane(a) || !sane(b)) return true; // nothing can be vouched for (NaN fails `sane` too)
    for (const Box<double>& box : boxes) {
        const HalfPlane poly[4] = {{1.0, 0.0, box.lo.x + inset},
                                   {-1.0, 0.0, -(box.hi.x - inset)},
                                   {0.0, 1.0, box.lo.y + inset},
                                   {0.0, -1.0, -(box.hi.y - inset)}};
        if (segmentMeetsOpenPolygon(a, b, poly, 4)) return true;
    }
    // Seams: a box's face against another solid face, the segment along the line between them.
    std::vector<Span1> before, after;
    if (a.y == b.y) {
        facesOnLine(map, boxes, 1, a.y, std::min(a.x, b.x), std::max(a.x, b.x), before, after);
        if (seamOverlap(before, after, std::min(a.x, b.x), std::max(a.x, b.x), inset)) return true;
    }
    before.clear();
    after.clear();
    if (a.x == b.x) {
        facesOnLine(map, boxes, 0, a.x, std::min(a.y, b.y), std::max(a.y, b.y), before, after);
        if (seamOverlap(before, after, std::min(a.y, b.y), std::max(a.y, b.y), inset)) return true;
    }
    return false;
}

bool pointInScenery(const TileMap& map, std::span<const Box<double>> boxes, Vec2<double> p, double inset) {
    if (pointInSolid(map, p, inset)) return true;
    if (!sane(p)) return false;
    bool onFace = false;
    for (const Box<double>& b : boxes) {
        if (b.lo.x + inset < p.x && p.x < b.hi.x - inset && b.lo.y + inset < p.y && p.y < b.hi.y - inset) return true;
        const bool inX = b.lo.x <= p.x && p.x <= b.hi.x, inY = b.lo.y <= p.y && p.y <= b.hi.y;
        if ((inX && (p.y == b.lo.y || p.y == b.hi.y)) || (inY && (p.x == b.lo.x || p.x == b.hi.x))) onFace = true;
    }
    // On a box's face with solid all round: a seam, a box's corner in a wall's, a box on a box.
    return onFace && (tileSectorsAt(map, p) | boxesSectors(boxes, p)) == 0xFFu;
}

std::vector<InvariantViolation> checkRopePolyline(const TileMap& map, std::span<const Box<double>> boxes,
                                                  const std::vector<Vec2<double>>& pts, CheckTolerance tol) {
    if (boxes.empty()) {
        std::vector<InvariantViolation> out = checkRopePolyline(map, pts, tol);
        if (!out.empty() && out.back().what.find("not finite or is over") != std::string::npos) return out;
        for (std::size_t i : {std::size_t{0}, pts.size() - 1})
            if (!pts.empty() && pointInSolid(map, pts[i], tol.penetration))
                out.push_back(
                    {4, i, cat(i == 0 ? "end A" : "end B", " at ", pointText(pts[i]), " lies inside a solid tile")});
        return out;
    }
    std::vector<InvariantViolation> out;
    for (std::size_t i = 0; i < pts.size(); ++i)
        if (!sane(pts[i])) {
            out.push_back({2, i, "point " + std::to_string(i) + " is not finite or is over 2^40 px from the origin"});
            return out;
        }
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        if (segmentCrossesSolid(map, pts[i], pts[i + 1], tol.penetration))
            out.push_back({2, i, "segment " + std::to_string(i) + " passes through a solid tile"});
        else if (segmentCrossesBoxes(map, boxes, pts[i], pts[i + 1], tol.penetration))
            out.push_back({2, i,
                           cat("segment ", std::to_string(i), " ", pointText(pts[i]), " -> ", pointText(pts[i + 1]),
                               " passes through a moving box (or along a seam of one)")});
    }
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        const Vec2<double> c = pts[i];
        const unsigned tiles = tileSectorsAt(map, c), sectors = tiles | boxesSectors(boxes, c);
        if (!convexSectors(sectors)) {
            const double fx = c.x / map.tileSize(), fy = c.y / map.tileSize();
            const bool onVertex = std::fabs(fx - std::round(fx)) <= 1e-9 && std::fabs(fy - std::round(fy)) <= 1e-9;
            out.push_back({1, i - 1,
                           cat("bend ", std::to_string(i - 1), " at ", pointText(c),
                               onVertex || sectors != tiles ? " is not on a convex corner of the tiles and boxes"
                                                            : " is not on a grid vertex or a box corner")});
            continue;
        }
        // Invariant 3, as the tiles-only check judges it, on the union's sectors.
        const Vec2<double> in{c.x - pts[i - 1].x, c.y - pts[i - 1].y};
        const Vec2<double> outv{pts[i + 1].x - c.x, pts[i + 1].y - c.y};
        const double lin = std::hypot(in.x, in.y), lout = std::hypot(outv.x, outv.y);
        if (lin == 0.0 || lout == 0.0) continue;
        const double sine = cross(in, outv) / (lin * lout);
        if (std::fabs(sine) <= tol.straight && (in.x * outv.x + in.y * outv.y) > 0.0) continue;
        const Vec2<double> back{-in.x, -in.y};
        const double turnSign = cross(outv, back);
        bool inside = false;
        for (int k = 0; k < 8 && !inside; ++k) {
            if (!((sectors >> k) & 1u)) continue;
            const Vec2<double> d{static_cast<double>(kSectorInX[k]), static_cast<double>(kSectorInY[k])};
            const double a = cross(outv, d) / lout, b = cross(d, back) / lin;
            if (turnSign > 0 ? (a >= -1e-9 && b >= -1e-9) : (turnSign < 0 ? (a <= 1e-9 && b <= 1e-9) : false))
                inside = true;
        }
        if (!inside)
            out.push_back(
                {3, i - 1,
                 cat("bend ", std::to_string(i - 1), " at ", pointText(c), " does not turn around its solid corner")});
    }
    for (std::size_t i : {std::size_t{0}, pts.size() - 1})
        if (!pts.empty() && pointInScenery(map, boxes, pts[i], tol.penetration))
            out.push_back(
                {4, i,
                 cat(i == 0 ? "end A" : "end B", " at ", pointText(pts[i]), " lies inside the tiles or a moving box")});
    return out;
}

} // namespace umirope
