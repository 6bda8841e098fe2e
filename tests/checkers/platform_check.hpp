#pragma once
/// @file platform_check.hpp
/// A line's polyline checked against the tiles and the moving boxes (the game's platforms), for
/// the level tests and the `play --trace-json` test.
///
/// Independent of the wrap: the tiles are check.hpp's checkRopePolyline (double, tile by tile),
/// run on the pieces of the polyline between the bends that sit on a box's corner (such a bend is
/// an end of its pieces to that checker, which knows no boxes); the boxes are tested here,
/// exactly, in GMP rationals (a float is a dyadic rational), with zero tolerance:
///  1. a bend that is not on a convex tile corner (the tile checker's invariant 1) lies exactly
///     on a corner of a box;
///  2. no segment meets a box's open interior (the separating axes: x, y and the segment's
///     normal), and no point lies inside one;
///  3. at a bend on a box's corner the box lies inside the turn: the diagonal into the box from
///     that corner is strictly inside the cone between the way back and the way on (a turn in
///     line is let pass).

#include <gmpxx.h>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "umirope/box.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"
#include "umirope_tools/check.hpp"

namespace umirope::testing {

namespace platform_detail {
struct Q {
    mpq_class x, y;
};
inline Q exact(Vec2<double> v) { return {mpq_class(v.x), mpq_class(v.y)}; }
inline Q exact(Vec2<float> v) { return {mpq_class(static_cast<double>(v.x)), mpq_class(static_cast<double>(v.y))}; }
inline int sign(const mpq_class& v) { return sgn(v); }
inline mpq_class cross(const Q& a, const Q& b) { return a.x * b.y - a.y * b.x; }
inline Q sub(const Q& a, const Q& b) { return {a.x - b.x, a.y - b.y}; }
inline bool inside(const Q& p, const Q& lo, const Q& hi) {
    return lo.x < p.x && p.x < hi.x && lo.y < p.y && p.y < hi.y;
}
// True when the closed segment a-b meets the open box (lo, hi).
inline bool segmentMeetsBox(const Q& a, const Q& b, const Q& lo, const Q& hi) {
    if (a.x == b.x && a.y == b.y) return inside(a, lo, hi);
    const auto mn = [](const mpq_class& u, const mpq_class& v) { return u < v ? u : v; };
    const auto mx = [](const mpq_class& u, const mpq_class& v) { return u < v ? v : u; };
    if (!(mn(a.x, b.x) < hi.x && mx(a.x, b.x) > lo.x && mn(a.y, b.y) < hi.y && mx(a.y, b.y) > lo.y)) return false;
    const Q d = sub(b, a);
    bool below = false, above = false;
    for (const Q& c : {lo, Q{hi.x, lo.y}, hi, Q{lo.x, hi.y}}) {
        const int s = sign(cross(d, sub(c, a)));
        below = below || s < 0;
        above = above || s > 0;
    }
    return below && above;
}
} // namespace platform_detail

/// One line per broken invariant (empty: the line is good). boxes are the world's, as they stand.
inline std::vector<std::string> checkLineWithBoxes(const TileMap& map, const std::vector<Vec2<double>>& pts,
                                                   std::span<const Box<float>> boxes) {
    using namespace platform_detail;
    std::vector<std::string> out;
    const auto at = [](std::size_t i, Vec2<double> p) {
        return "point " + std::to_string(i) + " (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
    };
    std::vector<Q> q;
    for (const auto& p : pts) q.push_back(exact(p));
    // The bends on a box's corner, and the box's diagonal direction from that corner.
    std::vector<int> onBox(pts.size(), -1);
    std::vector<Q> into(pts.size());
    for (std::size_t i = 1; i + 1 < pts.size(); ++i)
        for (std::size_t k = 0; k < boxes.size() && onBox[i] < 0; ++k) {
            const Q lo = exact(boxes[k].lo), hi = exact(boxes[k].hi);
            for (const int cx : {0, 1})
                for (const int cy : {0, 1}) {
                    const Q c{cx ? hi.x : lo.x, cy ? hi.y : lo.y};
                    if (onBox[i] < 0 && c.x == q[i].x && c.y == q[i].y) {
                        onBox[i] = static_cast<int>(k);
                        into[i] = Q{mpq_class(cx ? -1 : 1), mpq_class(cy ? -1 : 1)};
                    }
                }
        }
    // Tiles: the pieces between the bends on boxes.
    std::size_t first = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) {
        if (i + 1 < pts.size() && onBox[i] < 0) continue;
        const std::vector<Vec2<double>> piece(pts.begin() + static_cast<std::ptrdiff_t>(first),
                                              pts.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        for (const auto& v : checkRopePolyline(map, piece))
            out.push_back("tiles, invariant " + std::to_string(v.invariant) + " (piece from point " +
                          std::to_string(first) + "): " + v.what);
        if (onBox[i] >= 0 && pointInSolid(map, pts[i])) out.push_back(at(i, pts[i]) + ": a box corner inside a tile");
        first = i;
    }
    // Boxes: segments and points, exactly.
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        const Q lo = exact(boxes[k].lo), hi = exact(boxes[k].hi);
        for (std::size_t i = 0; i < q.size(); ++i)
            if (inside(q[i], lo, hi)) out.push_back(at(i, pts[i]) + ": inside box " + std::to_string(k));
        for (std::size_t i = 0; i + 1 < q.size(); ++i)
            if (segmentMeetsBox(q[i], q[i + 1], lo, hi))
                out.push_back("segment " + std::to_string(i) + " from " + at(i, pts[i]) +
                              " meets the interior of box " + std::to_string(k));
    }
    // The turn round a box's corner holds the box inside.
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
        if (onBox[i] < 0) continue;
        const Q back = sub(q[i - 1], q[i]), on = sub(q[i + 1], q[i]);
        const int t = sign(cross(back, on));
        if (t == 0) continue;
        if (sign(cross(back, into[i])) != t || sign(cross(into[i], on)) != t)
            out.push_back(at(i, pts[i]) + ": bends on box " + std::to_string(onBox[i]) +
                          "'s corner with the box outside the turn");
    }
    return out;
}

/// How many bends of the polyline lie exactly on a box's corner.
inline int bendsOnBoxCorners(const std::vector<Vec2<double>>& pts, std::span<const Box<float>> boxes) {
    int n = 0;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i)
        for (const auto& b : boxes) {
            const double x0 = b.lo.x, y0 = b.lo.y, x1 = b.hi.x, y1 = b.hi.y;
            if ((pts[i].x == x0 || pts[i].x == x1) && (pts[i].y == y0 || pts[i].y == y1)) {
                ++n;
                break;
            }
        }
    return n;
}

} // namespace umirope::testing
