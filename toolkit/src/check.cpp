#include "umirope_tools/check.hpp"

#include <algorithm>
#include <cmath>

namespace umirope {

namespace {

// Liang–Barsky: does a→b meet the open box (x0, x1) × (y0, y1)?
bool segmentMeetsOpenBox(Vec2<double> a, Vec2<double> b, double x0, double y0, double x1, double y1) {
    if (!(x0 < x1) || !(y0 < y1)) return false;
    double t0 = 0.0, t1 = 1.0;
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] <= 0.0) return false; // parallel and outside or on the boundary
            continue;
        }
        const double r = q[i] / p[i];
        if (p[i] < 0.0)
            t0 = std::max(t0, r);
        else
            t1 = std::min(t1, r);
        if (!(t0 < t1)) return false;
    }
    return t0 < t1;
}

double cross(Vec2<double> a, Vec2<double> b) { return a.x * b.y - a.y * b.x; }

// Points the checker can reason about: finite and within 2^40 px, so that every tile index it
// derives fits its integer type. A rope never leaves 2^24 px; a caller may pass anything.
constexpr double kSaneExtent = 1099511627776.0;
bool sane(Vec2<double> p) { return std::fabs(p.x) <= kSaneExtent && std::fabs(p.y) <= kSaneExtent; }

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
    for (long cy = cy0; cy <= cy1; ++cy)
        for (long cx = cx0; cx <= cx1; ++cx) {
            if (!map.solid(static_cast<int>(cx), static_cast<int>(cy))) continue;
            if (segmentMeetsOpenBox(a, b, cx * t + inset, cy * t + inset, (cx + 1) * t - inset, (cy + 1) * t - inset))
                return true;
        }
    // A segment lying along the edge shared by two solid tiles is inside the solid region too,
    // though it meets neither tile's interior.
    auto onLine = [&](double v) { return std::fabs(v / t - std::round(v / t)) * t <= 1e-9; };
    if (a.y == b.y && onLine(a.y)) {
        const int line = static_cast<int>(std::lround(a.y / t));
        for (long cx = cx0; cx <= cx1; ++cx) {
            const double overlap = std::min(maxx, (cx + 1) * t) - std::max(minx, cx * t);
            if (overlap > inset && map.solid(static_cast<int>(cx), line - 1) && map.solid(static_cast<int>(cx), line))
                return true;
        }
    }
    if (a.x == b.x && onLine(a.x)) {
        const int line = static_cast<int>(std::lround(a.x / t));
        for (long cy = cy0; cy <= cy1; ++cy) {
            const double overlap = std::min(maxy, (cy + 1) * t) - std::max(miny, cy * t);
            if (overlap > inset && map.solid(line - 1, static_cast<int>(cy)) && map.solid(line, static_cast<int>(cy)))
                return true;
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
    if (!map.solid(static_cast<int>(cx), static_cast<int>(cy))) return false;
    // On the edge between two solid tiles (the crack) is inside the solid region.
    if (p.x == cx * t && p.y > cy * t && p.y < (cy + 1) * t &&
        map.solid(static_cast<int>(cx) - 1, static_cast<int>(cy)))
        return true;
    if (p.y == cy * t && p.x > cx * t && p.x < (cx + 1) * t &&
        map.solid(static_cast<int>(cx), static_cast<int>(cy) - 1))
        return true;
    return p.x > cx * t + inset && p.x < (cx + 1) * t - inset && p.y > cy * t + inset && p.y < (cy + 1) * t - inset;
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
        const int ix = static_cast<int>(vx), iy = static_cast<int>(vy);
        const bool ul = map.solid(ix - 1, iy - 1), ur = map.solid(ix, iy - 1);
        const bool dl = map.solid(ix - 1, iy), dr = map.solid(ix, iy);
        const int count = ul + ur + dl + dr;
        const bool convex = count == 1 || (count == 2 && ((ul && dr) || (ur && dl)));
        if (!convex) {
            out.push_back({1, i - 1, "bend " + std::to_string(i - 1) + " is not on a convex corner"});
            continue;
        }
        // Invariant 3: a solid quadrant lies inside the turn.
        const Vec2<double> in{c.x - pts[i - 1].x, c.y - pts[i - 1].y};
        const Vec2<double> outv{pts[i + 1].x - c.x, pts[i + 1].y - c.y};
        const double lin = std::hypot(in.x, in.y), lout = std::hypot(outv.x, outv.y);
        if (lin == 0.0 || lout == 0.0) continue; // an end sitting on its bend: no turn to judge
        const double sine = cross(in, outv) / (lin * lout);
        if (std::fabs(sine) <= tol.straight && (in.x * outv.x + in.y * outv.y) > 0.0) continue; // straight
        // The inside of the turn is the cone from `outv` to `-in` (the smaller angle). A solid
        // quadrant's diagonal must lie inside it or on its edge.
        const Vec2<double> back{-in.x, -in.y};
        const double turnSign = cross(outv, back);
        bool inside = false;
        const double qx[4] = {-1, 1, -1, 1}, qy[4] = {-1, -1, 1, 1};
        const bool solid[4] = {ul, ur, dl, dr};
        for (int q = 0; q < 4 && !inside; ++q) {
            if (!solid[q]) continue;
            const Vec2<double> d{qx[q], qy[q]};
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
