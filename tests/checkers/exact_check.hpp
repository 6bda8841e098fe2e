#pragma once
/// @file exact_check.hpp
/// The exact reference checker of the rope's invariants, for the tests and the geometry fuzzer.
///
/// Sections: Violation · exact conversion · checkPolyline · checkRope · describe.
///
/// Moving boxes (box.hpp): the overloads that take boxes check against the union of the tiles
/// and the boxes. A box is solid in its open interior lo < p < hi, its faces free; its faces lie
/// at 0° and 90°, so the eight-sector reading below holds for the union at any point, on the grid
/// or off it: a box corner no scenery touches has one 90° run (convex), a box corner on a wall's
/// face or a tile corner under a box's face has a run of 180° or more (not convex), a box's
/// corner touching another corner diagonally is a pinch (convex, as for tiles); the seam where a
/// box's face meets another solid face is inside the region, as a crack is. Segments are also
/// split where they cross a box's face lines.
///
/// It shares no code with the product: it includes nothing from src/, does not use check.hpp or
/// collide.hpp, and reads only the TileMap's tile shapes and size and the points (and Bend::side
/// signs) the rope stores; it does not use TileMap's sectorMask, cornerMask or isConvexCorner.
/// Every coordinate is converted exactly to a GMP rational (a float is a double is a dyadic
/// rational; a Fixed is raw / 65536) and every test is exact: zero tolerance.
///
/// The solid region is the union of the tiles' closed polygons: full squares and the right
/// triangles of the slopes (half a square cut on a diagonal). A point is inside the region when
/// each of the eight open 45° sectors around it (sector k between directions k·45° and
/// (k+1)·45°, y down) starts inside some polygon; every polygon edge is at a multiple of 45°, so a
/// sector is wholly in or out near the point. A point on a face (straight or diagonal) is free;
/// the open edge shared by two solid sides (a crack) is inside; so is a vertex with every sector
/// solid. For the polyline end A, bends..., end B:
///  1. every bend lies exactly on a grid vertex that is a convex vertex of the region: some
///     maximal run of solid sectors around it spans under 180° (a slope's tip, a full tile's
///     corner, a pinch, the 135° top of a ramp on a flat top);
///  2. no segment meets the interior of the region (the open polygons, cracks, inner vertices;
///     split at every grid line and diagonal it crosses, each piece and crossing tested); no end
///     lies inside the region;
///  3. at every bend the turn is strict (cross(in, out) != 0, both segments of positive length),
///     its sign is the stored Bend::side (walking from A to B), and a solid sector at the corner
///     lies inside the turn: both its edges in the closed cone between the outgoing direction and
///     the reversed incoming direction.

#include <gmpxx.h>

#include <cstddef>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "umirope/box.hpp"
#include "umirope/fixed.hpp"
#include "umirope/rope.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope::exact {

namespace detail {
/// The pieces joined into one string (appending, so no temporary chains of operator+).
template <class... Piece>
std::string cat(const Piece&... pieces) {
    std::string out;
    (out.append(pieces), ...);
    return out;
}
} // namespace detail

// ---------------------------------------------------------------------------------------------
// Violation

/// One broken invariant, and where.
struct Violation {
    int invariant = 0;     ///< 1, 2 or 3 as listed in the file comment
    std::size_t index = 0; ///< polyline point index from A (bends and ends) or segment index (2)
    std::string what;      ///< one line for people, with the exact place
};

/// A point with rational coordinates, px.
struct QPoint {
    mpq_class x;
    mpq_class y;
};

/// A moving box with rational extent, px: the open interior lo < p < hi.
struct QBox {
    QPoint lo;
    QPoint hi;
};

// ---------------------------------------------------------------------------------------------
// Exact conversion

/// v as an exact rational; false (out untouched) when v is not finite.
bool toRational(float v, mpq_class& out);
/// v as the exact rational raw / 65536; false for the saturated extremes (overflowed values).
bool toRational(Fixed v, mpq_class& out);
/// The boxes as exact rationals; false (out partly filled) when a coordinate is not finite.
template <class T>
bool toRational(std::span<const Box<T>> boxes, std::vector<QBox>& out) {
    out.assign(boxes.size(), QBox{});
    for (std::size_t i = 0; i < boxes.size(); ++i)
        if (!toRational(boxes[i].lo.x, out[i].lo.x) || !toRational(boxes[i].lo.y, out[i].lo.y) ||
            !toRational(boxes[i].hi.x, out[i].hi.x) || !toRational(boxes[i].hi.y, out[i].hi.y))
            return false;
    return true;
}

// ---------------------------------------------------------------------------------------------
// checkPolyline

/// Checks the polyline points (A, bends..., B) with sides[i] the stored side of bend i
/// (points[i + 1]); sides.size() must be points.size() - 2 (a mismatch is reported). Empty: every
/// invariant holds.
std::vector<Violation> checkPolyline(const TileMap& map, const std::vector<QPoint>& points,
                                     const std::vector<int>& sides);

/// The same on float points; a non-finite point is reported (invariant 2) and nothing else.
std::vector<Violation> checkPolylineF(const TileMap& map, const std::vector<Vec2<float>>& points,
                                      const std::vector<int>& sides);

/// Checks the polyline against the union of the tiles and the boxes (see the file comment).
/// With no boxes, the same as the overload without them.
std::vector<Violation> checkPolyline(const TileMap& map, const std::vector<QBox>& boxes,
                                     const std::vector<QPoint>& points, const std::vector<int>& sides);

/// The same on float points and float boxes; a non-finite point or box is reported
/// (invariant 2) and nothing else.
std::vector<Violation> checkPolylineF(const TileMap& map, std::span<const Box<float>> boxes,
                                      const std::vector<Vec2<float>>& points, const std::vector<int>& sides);

// ---------------------------------------------------------------------------------------------
// checkRope

/// Checks what a rope stores: points() and each bend's side.
// A rope's points as rationals and its bends' sides; the points that are not finite go to bad.
template <class T, class B>
std::vector<Violation> ropeRational(const BasicRope<T, B>& rope, std::vector<QPoint>& q, std::vector<int>& sides) {
    std::vector<Vec2<T>> pts;
    rope.points(pts);
    q.assign(pts.size(), QPoint{});
    std::vector<Violation> bad;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (!toRational(pts[i].x, q[i].x) || !toRational(pts[i].y, q[i].y)) {
            bad.push_back({2, i, detail::cat("point ", std::to_string(i), " is not finite (or overflowed)")});
        }
    }
    sides.clear();
    for (std::size_t i = 0; i < rope.bends().size(); ++i) sides.push_back(rope.bends()[i].side);
    return bad;
}

template <class T, class B>
std::vector<Violation> checkRope(const TileMap& map, const BasicRope<T, B>& rope) {
    std::vector<QPoint> q;
    std::vector<int> sides;
    if (std::vector<Violation> bad = ropeRational(rope, q, sides); !bad.empty()) return bad;
    return checkPolyline(map, q, sides);
}

/// Checks what a rope stores against the tiles and the moving boxes (a world's boxes()).
template <class T, class B>
std::vector<Violation> checkRope(const TileMap& map, std::span<const Box<std::type_identity_t<T>>> boxes,
                                 const BasicRope<T, B>& rope) {
    std::vector<QBox> qb;
    if (!toRational(boxes, qb)) return {{2, 0, "a box is not finite (or overflowed)"}};
    std::vector<QPoint> q;
    std::vector<int> sides;
    if (std::vector<Violation> bad = ropeRational(rope, q, sides); !bad.empty()) return bad;
    return checkPolyline(map, qb, q, sides);
}

/// The boxes as text, for failure messages ("[(x, y) (x, y)] ..." lo and hi each).
template <class T>
std::string boxesText(std::span<const Box<T>> boxes);

// ---------------------------------------------------------------------------------------------
// describe

/// The violations as one string ("" when none): "[inv] what; " each.
std::string describe(const std::vector<Violation>& violations);

/// The rope's points and sides as text, for failure messages ("(x, y) (x, y)... sides +1 -1").
template <class T, class B>
std::string ropeText(const BasicRope<T, B>& rope);

std::string pointText(const QPoint& p);

template <class T>
std::string boxesText(std::span<const Box<T>> boxes) {
    std::string out;
    for (const Box<T>& b : boxes) {
        QPoint lo, hi;
        if (toRational(b.lo.x, lo.x) && toRational(b.lo.y, lo.y) && toRational(b.hi.x, hi.x) &&
            toRational(b.hi.y, hi.y))
            out += detail::cat("[", pointText(lo), " ", pointText(hi), "] ");
        else
            out += "[non-finite] ";
    }
    return out;
}

template <class T, class B>
std::string ropeText(const BasicRope<T, B>& rope) {
    std::vector<Vec2<T>> pts;
    rope.points(pts);
    std::string out;
    for (const auto& p : pts) {
        QPoint q;
        if (toRational(p.x, q.x) && toRational(p.y, q.y))
            out += detail::cat(pointText(q), " ");
        else
            out += "(non-finite) ";
    }
    out += "sides";
    for (std::size_t i = 0; i < rope.bends().size(); ++i) out += detail::cat(" ", std::to_string(rope.bends()[i].side));
    return out;
}

} // namespace umirope::exact
