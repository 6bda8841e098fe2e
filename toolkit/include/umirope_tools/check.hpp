#pragma once
/// @file check.hpp
/// An independent checker of the rope's invariants, for tests, `umirope stress` and benchmarks.
///
/// It shares no code with the wrapping logic: it reads only the TileMap's tile shapes (never its
/// sectorMask or isConvexCorner) and works on the rope's polyline in double precision, tile by
/// tile (no grid traversal, no sweeps). The solid region is the union of the tiles' polygons:
/// squares, and for a slope the right triangle on the square's diagonal.
/// Invariants (every rope, every frame):
///  1. every bend lies on a convex corner of the solid region: around the grid vertex, some run
///     of solid 45° sectors spans under 180° (a tile's corner, a pinch, a slope's tip, the 135°
///     top of a ramp);
///  2. no segment passes through the interior of a solid polygon (or along a crack between two
///     solid tile sides);
///  3. at every bend the rope turns around the corner with a solid sector on the inside of the
///     turn (a bend it has straightened past is gone).
///
/// Moving boxes (box.hpp): the overloads that take boxes check against the union of the tiles
/// and the boxes, given in double precision (Box<double>; checkRope converts a world's boxes
/// exactly). A box is solid in its open interior lo < p < hi; its faces are free. Around any
/// point the union's faces lie at multiples of 45°, so the eight 45° sectors describe it there as
/// they do at a grid vertex, and the rules above read on the union:
///  1. a bend lies where some maximal run of the union's solid sectors spans under 180°: a tile
///     corner no box covers or touches so as to span 180° or more, a box corner (off the grid
///     too) that no tile or box touches in the same way, or a pinch (two corners touching
///     diagonally, as for tiles; the product may be stricter and never bend there);
///  2. no segment meets a box's interior shrunk by `penetration` px, nor runs along a seam where
///     a box's face meets another solid face from the other side (a box flush on a wall, two
///     boxes face to face) for more than `penetration` px;
///  3. as above, with the union's solid sectors;
///  4. no end lies inside the union: in a tile or a box shrunk by `penetration` px, on a crack,
///     or on a seam of a box (every sector around it solid).
/// Box corners and faces are compared exactly (a product that puts a bend on a box corner puts it
/// there exactly); grid vertices with the tolerance of the tiles-only check.

#include <cstdint>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "umirope/box.hpp"
#include "umirope/rope.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope {

/// Which invariant a rope broke, and where.
struct InvariantViolation {
    int invariant = 0;     ///< 1, 2 or 3 as listed above (4: an end inside, with boxes only)
    std::size_t index = 0; ///< bend index (1, 3) or segment index (2), from end A
    std::string what;      ///< one line for people
};

/// Tolerances of the checker, px.
struct CheckTolerance {
    double penetration = 1.0e-3; ///< how deep a segment may graze into a tile, px
    double straight = 1.0e-6;    ///< |sin| of a turn below which a bend counts as straight
};

/// True when the segment a→b passes through the interior of a solid tile's polygon shrunk by
/// `inset` px (a slope's diagonal face moved in by `inset` too), or along a crack.
bool segmentCrossesSolid(const TileMap& map, Vec2<double> a, Vec2<double> b, double inset = 1.0e-3);

/// True when point p is inside a solid tile's polygon shrunk by `inset` px, or on a crack.
bool pointInSolid(const TileMap& map, Vec2<double> p, double inset = 1.0e-3);

/// Checks a polyline (end A, bends..., end B) against the invariants. Empty: all hold. A point
/// that is not finite or is over 2^40 px from the origin is reported as breaking invariant 2
/// (nothing about that rope can be vouched for), never read as a tile index.
std::vector<InvariantViolation> checkRopePolyline(const TileMap& map, const std::vector<Vec2<double>>& points,
                                                  CheckTolerance tol = {});

/// True when the segment a→b meets the interior of a box shrunk by `inset` px, or runs for more
/// than `inset` px along a seam where a box's face meets a solid face (a tile's or another box's)
/// from the other side. Tiles alone are segmentCrossesSolid's.
bool segmentCrossesBoxes(const TileMap& map, std::span<const Box<double>> boxes, Vec2<double> a, Vec2<double> b,
                         double inset = 1.0e-3);

/// True when point p is inside the union of the tiles and the boxes: pointInSolid, inside a box
/// shrunk by `inset` px, or on a box's face with every sector around it solid (a seam).
bool pointInScenery(const TileMap& map, std::span<const Box<double>> boxes, Vec2<double> p, double inset = 1.0e-3);

/// Checks a polyline (end A, bends..., end B) against the invariants of the union of the tiles
/// and the boxes (rules 1 to 4 with boxes, above). With no boxes it reports what the tiles-only
/// overload does, and ends inside a tile (rule 4) besides.
std::vector<InvariantViolation> checkRopePolyline(const TileMap& map, std::span<const Box<double>> boxes,
                                                  const std::vector<Vec2<double>>& points, CheckTolerance tol = {});

namespace detail {
/// v in double precision, exactly: a float is a double, a Q16.16 is raw / 65536.
template <class T>
double exactDouble(T v) {
    if constexpr (requires { v.raw(); })
        return static_cast<double>(v.raw()) / 65536.0;
    else
        return static_cast<double>(v);
}
template <class T>
Vec2<double> exactDouble(Vec2<T> v) {
    return {exactDouble(v.x), exactDouble(v.y)};
}
} // namespace detail

/// Checks a rope against the invariants.
template <class T, class B>
std::vector<InvariantViolation> checkRope(const TileMap& map, const BasicRope<T, B>& rope, CheckTolerance tol = {}) {
    std::vector<Vec2<double>> pts;
    pts.reserve(rope.bends().size() + 2);
    auto conv = [](Vec2<T> v) {
        return Vec2<double>{static_cast<double>(ScalarTraits<T>::toFloat(v.x)),
                            static_cast<double>(ScalarTraits<T>::toFloat(v.y))};
    };
    pts.push_back(conv(rope.endA().position));
    for (std::size_t i = 0; i < rope.bends().size(); ++i) pts.push_back(conv(rope.bends()[i].point));
    pts.push_back(conv(rope.endB().position));
    return checkRopePolyline(map, pts, tol);
}

/// Checks a rope against the invariants of the tiles and the moving boxes (a world's boxes()).
/// Points and boxes are converted exactly (a float is a double, a Q16.16 raw / 65536), unlike the
/// tiles-only overload, which goes through float.
template <class T, class B>
std::vector<InvariantViolation> checkRope(const TileMap& map, std::span<const Box<std::type_identity_t<T>>> boxes,
                                          const BasicRope<T, B>& rope, CheckTolerance tol = {}) {
    std::vector<Box<double>> db;
    db.reserve(boxes.size());
    for (const Box<T>& b : boxes) db.push_back({detail::exactDouble(b.lo), detail::exactDouble(b.hi)});
    std::vector<Vec2<double>> pts;
    pts.reserve(rope.bends().size() + 2);
    pts.push_back(detail::exactDouble(rope.endA().position));
    for (std::size_t i = 0; i < rope.bends().size(); ++i) pts.push_back(detail::exactDouble(rope.bends()[i].point));
    pts.push_back(detail::exactDouble(rope.endB().position));
    return checkRopePolyline(map, db, pts, tol);
}

} // namespace umirope
