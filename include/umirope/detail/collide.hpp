#pragma once
// Moving a point through a tile map without entering a solid tile, at any speed, exactly.
//
// The motion from s to e is traced through the grid cell by cell (Amanatides–Woo), so its length
// is not limited to a tile per frame. Which face the motion leaves a cell by is the sign of one
// cross product of stored coordinates (predicates.hpp), so a motion exactly through a grid vertex
// goes through it, and one that misses a corner by an ulp misses it. Only the interior of the solid
// region is solid: a point may rest on a face; the crack between two solid tiles is solid.
//
// A slope tile (tilemap.hpp) is a right triangle: its cell is entered freely, and the motion is
// stopped only where it enters the triangle's interior, through a straight face (as a full
// tile's), a vertex, or the diagonal face. The diagonal runs between two grid vertices, so which
// side of it a stored point lies on is one exact orientation; a stop rounded onto the diagonal is
// stepped by ulps to its free side (nudgeFree), and a slide along it keeps the motion's
// component along the face (projectOntoDiagonal).

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "umirope/detail/predicates.hpp"
#include "umirope/scalar.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope::detail {

template <class T>
T tileCoord(std::int64_t cell, int tileSize) {
    // The product in integers (a shift for a power of two), converted once: the same value as the
    // scalars' product, which is exact wherever grid coordinates are.
    constexpr std::int64_t kFar = std::int64_t{1} << 30; // beyond every scalar's range
    return ScalarTraits<T>::fromInt(static_cast<int>(std::clamp(cell * tileSize, -kFar, kFar)));
}

/// The cell index along one axis holding coordinate v, px: floor(v / tileSize), exactly. It is
/// floor(floor(v) / tileSize) (tileSize is a whole number), so no quotient of the scalar rounds:
/// the scalar's floor is exact, and the rest is integer arithmetic (a shift for a power of two).
template <class T>
std::int64_t cellOf(T v, int tileSize) {
    const std::int64_t i = ScalarTraits<T>::floorToInt(v);
    // Not std::has_single_bit: without -mpopcnt it is a libgcc call, on every cell lookup.
    if ((tileSize & (tileSize - 1)) == 0) return i >> std::countr_zero(static_cast<unsigned>(tileSize));
    return i >= 0 ? i / tileSize : -((-i + tileSize - 1) / tileSize);
}

inline bool solidAt(const TileMap& map, std::int64_t cx, std::int64_t cy) {
    if (cx < 0 || cy < 0 || cx >= map.width() || cy >= map.height()) return false;
    return map.solid(static_cast<int>(cx), static_cast<int>(cy));
}

inline TileShape shapeAt(const TileMap& map, std::int64_t cx, std::int64_t cy) {
    if (cx < 0 || cy < 0 || cx >= map.width() || cy >= map.height()) return TileShape::Empty;
    return map.shape(static_cast<int>(cx), static_cast<int>(cy));
}

/// The direction into a slope's solid across its diagonal, (±1, ±1): ◢ (1, 1), ◣ (−1, 1),
/// ◥ (1, −1), ◤ (−1, −1); (0, 0) for an empty or full tile. A slope's straight faces are the two
/// on the sides this points to (they meet at the triangle's right angle).
inline void slopeNormal(TileShape shape, int& nx, int& ny) {
    nx = shape == TileShape::SlopeBR || shape == TileShape::SlopeTR   ? 1
         : shape == TileShape::SlopeBL || shape == TileShape::SlopeTL ? -1
                                                                      : 0;
    ny = shape == TileShape::SlopeBR || shape == TileShape::SlopeBL   ? 1
         : shape == TileShape::SlopeTR || shape == TileShape::SlopeTL ? -1
                                                                      : 0;
}

/// True when the solid of tile (cx, cy) covers the whole of its face on side (dx, dy) (one of
/// (±1, 0), (0, ±1): (1, 0) is the right face, (0, 1) the bottom). A slope touches its two other
/// faces at one vertex only.
inline bool faceFull(const TileMap& map, std::int64_t cx, std::int64_t cy, int dx, int dy) {
    const TileShape shape = shapeAt(map, cx, cy);
    if (shape == TileShape::Empty) return false;
    if (shape == TileShape::Full) return true;
    int nx = 0, ny = 0;
    slopeNormal(shape, nx, ny);
    return dx != 0 ? nx == dx : ny == dy;
}

/// A slope tile's triangle: its diagonal from a to b (grid vertices), ordered so that the solid
/// side is where orientSign(a, b, p) > 0 (clockwise from a → b on screen, y down), its
/// right-angle corner, and the direction into the solid across the diagonal (slopeNormal).
template <class T>
struct Diagonal {
    Vec2<T> a{};
    Vec2<T> b{};
    Vec2<T> right{};
    int nx = 0;
    int ny = 0;
};

template <class T>
Diagonal<T> diagonalOf(TileShape shape, std::int64_t cx, std::int64_t cy, int ts) {
    const T x0 = tileCoord<T>(cx, ts), x1 = tileCoord<T>(cx + 1, ts);
    const T y0 = tileCoord<T>(cy, ts), y1 = tileCoord<T>(cy + 1, ts);
    Diagonal<T> d;
    slopeNormal(shape, d.nx, d.ny);
    switch (shape) {
    case TileShape::SlopeBR:
        d.a = {x0, y1}, d.b = {x1, y0}, d.right = {x1, y1};
        break;
    case TileShape::SlopeTL:
        d.a = {x1, y0}, d.b = {x0, y1}, d.right = {x0, y0};
        break;
    case TileShape::SlopeBL:
        d.a = {x0, y0}, d.b = {x1, y1}, d.right = {x0, y1};
        break;
    case TileShape::SlopeTR:
        d.a = {x1, y1}, d.b = {x0, y0}, d.right = {x1, y0};
        break;
    default:
        break;
    }
    return d;
}

/// v moved by one unit in the last place toward +∞ (dir > 0) or −∞ (ScalarTraits::stepUlp:
/// the next float, or one raw unit of Q16.16).
template <class T>
T stepUlp(T v, int dir) {
    return ScalarTraits<T>::stepUlp(v, dir);
}

/// Most ulp steps nudgeFree takes. A point computed onto a diagonal is a few ulps off it, so
/// a handful suffice; a point still inside after these is left to the caller's exact re-trace.
inline constexpr int kMaxNudges = 64;

/// Steps p by ulps out of the slope's solid (against the normal, one coordinate at a time)
/// until it lies on the diagonal's line or on its free side. True when it does.
template <class T>
bool nudgeFree(Vec2<T>& p, const Diagonal<T>& d) {
    for (int i = 0; i < kMaxNudges; ++i) {
        if (orientSign(d.a, d.b, p) <= 0) return true;
        if (i % 2 == 0)
            p.x = stepUlp(p.x, -d.nx);
        else
            p.y = stepUlp(p.y, -d.ny);
    }
    return orientSign(d.a, d.b, p) <= 0;
}

/// The point of the diagonal's line nearest to p (p less its component along the normal),
/// rounded, then nudged to the line or its free side: where a slide along the face aims. One
/// coordinate is the projection's, the other is computed from it on the line (so the point is
/// an ulp or two off the line at most, whatever the size of the component dropped).
template <class T>
Vec2<T> projectOntoDiagonal(Vec2<T> p, const Diagonal<T>& d) {
    using S = ScalarTraits<T>;
    // f = n·(p − a), the normal's component doubled (|n|² = 2): p − (f/2)·n lies on the line.
    const T fx = d.nx > 0 ? p.x - d.a.x : d.a.x - p.x;
    const T fy = d.ny > 0 ? p.y - d.a.y : d.a.y - p.y;
    const T h = S::divide(fx + fy, S::fromInt(2));
    const T x = d.nx > 0 ? p.x - h : p.x + h;
    // On the line n·(q − a) = 0: q.y − a.y = −nx·ny·(q.x − a.x).
    Vec2<T> out{x, d.nx == d.ny ? d.a.y - (x - d.a.x) : d.a.y + (x - d.a.x)};
    nudgeFree(out, d);
    return out;
}

/// True when p lies in the interior of the solid region: the union of the closed solid tiles
/// (squares and triangles). A point on a face is outside unless the tile across the face covers
/// it too (the crack between two solid tiles is solid); a grid vertex is inside only when all
/// eight sectors around it are solid; a point on a slope's diagonal is outside.
template <class T>
bool insideSolid(const TileMap& map, Vec2<T> p) {
    const int ts = map.tileSize();
    const std::int64_t cx = cellOf(p.x, ts);
    const std::int64_t cy = cellOf(p.y, ts);
    if (!solidAt(map, cx, cy)) return false;
    const bool onX = p.x == tileCoord<T>(cx, ts);
    const bool onY = p.y == tileCoord<T>(cy, ts);
    if (onX && onY) {
        // A grid vertex of the map (cx and cy are in it): inside when surrounded.
        return map.sectorMask(static_cast<int>(cx), static_cast<int>(cy)) == 0xFF;
    }
    if (onX) return faceFull(map, cx - 1, cy, 1, 0) && faceFull(map, cx, cy, -1, 0);
    if (onY) return faceFull(map, cx, cy - 1, 0, 1) && faceFull(map, cx, cy, 0, -1);
    const TileShape shape = shapeAt(map, cx, cy);
    if (shape == TileShape::Full) return true;
    const Diagonal<T> d = diagonalOf<T>(shape, cx, cy, ts);
    return orientSign(d.a, d.b, p) > 0;
}

template <class T>
int compareOf(T a, T b) {
    return b < a ? 1 : (a < b ? -1 : 0);
}

/// Where a motion first enters the solid region's interior.
template <class T>
struct Entry {
    bool hit = false;
    bool faceX = false;      ///< entered through a face of constant x (both: through a vertex)
    bool faceY = false;      ///< entered through a face of constant y
    bool faceDiag = false;   ///< entered through a slope's diagonal face (tile cx, cy)
    Vec2<T> stop{};          ///< the last free point before the entry, px: on the entered face
                             ///< (a diagonal one: on its line, or nudged ulps to its free side)
    bool exactStop = false;  ///< stop lies exactly on the motion (else it is rounded onto the face)
    bool haveVertex = false; ///< the motion passed exactly through a grid vertex before the entry
    Vec2<T> vertex{};        ///< the last such vertex, px: a free point exactly on the motion
    std::int64_t cx = 0;     ///< the solid tile entered (for a crack: the one below or right of it)
    std::int64_t cy = 0;
};

// The motion runs along the grid line it starts on (one coordinate constant and a multiple of
// the tile size): it touches tiles on both sides but enters no interior, except the crack where
// both sides are solid. First such entry: a stop at the crack's end.
template <class T>
Entry<T> firstCrackEntry(const TileMap& map, Vec2<T> s, Vec2<T> e, bool alongX) {
    const int ts = map.tileSize();
    const T fixedCoord = alongX ? s.y : s.x;
    const std::int64_t line = cellOf(fixedCoord, ts);
    const T pv = alongX ? s.x : s.y;
    const T ev = alongX ? e.x : e.y;
    const int step = pv < ev ? 1 : -1;
    std::int64_t c = cellOf(pv, ts);
    if (step < 0 && pv == tileCoord<T>(c, ts)) --c;
    const std::int64_t limit = alongX ? map.width() : map.height();
    if (c < -1) c = -1;
    if (c > limit) c = limit;
    for (; (step > 0 ? c < limit : c >= 0); c += step) {
        const T entryCoord = tileCoord<T>(step > 0 ? c : c + 1, ts);
        // The cell starts at or beyond the motion's end: nothing more is entered.
        if (step > 0 ? !(entryCoord < ev) : !(ev < entryCoord)) break;
        // A crack: the tiles on both sides cover the whole face between them (a slope touches
        // its two open faces at one vertex only).
        const bool both = alongX ? (faceFull(map, c, line - 1, 0, 1) && faceFull(map, c, line, 0, -1))
                                 : (faceFull(map, line - 1, c, 1, 0) && faceFull(map, line, c, -1, 0));
        if (!both) continue;
        Entry<T> out;
        out.hit = true;
        out.faceX = alongX;
        out.faceY = !alongX;
        const bool started = step > 0 ? !(pv < entryCoord) : !(entryCoord < pv);
        const T at = started ? pv : entryCoord;
        out.stop = alongX ? Vec2<T>{at, fixedCoord} : Vec2<T>{fixedCoord, at};
        out.exactStop = true;
        out.cx = alongX ? c : line;
        out.cy = alongX ? line : c;
        return out;
    }
    return {};
}

// The entry into solid cell (cx, cy) reached through a face (or the vertex) of the cell before:
// the stop point on that face, rounded onto it and clamped to the face's span.
template <class T>
Entry<T> faceEntry(Vec2<T> s, Vec2<T> e, std::int64_t cx, std::int64_t cy, bool viaX, bool viaY, int sx, int sy,
                   int ts) {
    using S = ScalarTraits<T>;
    Entry<T> out;
    out.hit = true;
    out.faceX = viaX;
    out.faceY = viaY;
    out.cx = cx;
    out.cy = cy;
    const T fx = tileCoord<T>(sx > 0 ? cx : cx + 1, ts); // the entered face of constant x
    const T fy = tileCoord<T>(sy > 0 ? cy : cy + 1, ts);
    if (viaX && viaY) {
        out.stop = {fx, fy}; // the grid vertex: exactly on the motion
        out.exactStop = true;
        return out;
    }
    auto clampTo = [&](T v, std::int64_t cell) {
        const T lo = tileCoord<T>(cell, ts), hi = tileCoord<T>(cell + 1, ts);
        return v < lo ? lo : (hi < v ? hi : v);
    };
    if (viaX) {
        const T t = S::divide(fx - s.x, e.x - s.x);
        out.stop = {fx, clampTo(s.y + (e.y - s.y) * t, cy)};
    } else {
        const T t = S::divide(fy - s.y, e.y - s.y);
        out.stop = {clampTo(s.x + (e.x - s.x) * t, cx), fy};
    }
    out.exactStop = out.stop == s;
    return out;
}

// The cell the motion is in just after s (a start on a grid line belongs to the cell it moves into).
template <class T>
std::int64_t startCell(T v, int sign, int ts) {
    std::int64_t c = cellOf(v, ts);
    if (sign < 0 && v == tileCoord<T>(c, ts)) --c;
    return c;
}

/// True when the segment s→e meets the open interior of cell (cx, cy): the separating-axis test
/// on x, y and the segment's normal, with exact signs.
template <class T>
bool segmentMeetsOpenCell(Vec2<T> s, Vec2<T> e, std::int64_t cx, std::int64_t cy, int ts) {
    const T x0 = tileCoord<T>(cx, ts), x1 = tileCoord<T>(cx + 1, ts);
    const T y0 = tileCoord<T>(cy, ts), y1 = tileCoord<T>(cy + 1, ts);
    if (!(x0 < maxOf(s.x, e.x)) || !(minOf(s.x, e.x) < x1)) return false;
    if (!(y0 < maxOf(s.y, e.y)) || !(minOf(s.y, e.y) < y1)) return false;
    const Dir<T> motion = dirOf(e, s);
    bool above = false, below = false;
    for (const Vec2<T> c : {Vec2<T>{x0, y0}, Vec2<T>{x1, y0}, Vec2<T>{x0, y1}, Vec2<T>{x1, y1}}) {
        const int o = crossSign(motion, dirOf(c, s));
        above = above || o > 0;
        below = below || o < 0;
    }
    return above && below;
}

/// True when the segment s→e meets the open interior of the slope's triangle d in cell
/// (cx, cy): the separating-axis test on x, y, the diagonal's normal and the segment's normal,
/// with exact signs. The triangle lies in the cell, so this is also whether the part of the
/// motion inside the cell enters it.
template <class T>
bool segmentMeetsOpenTriangle(Vec2<T> s, Vec2<T> e, const Diagonal<T>& d, std::int64_t cx, std::int64_t cy, int ts) {
    const T x0 = tileCoord<T>(cx, ts), x1 = tileCoord<T>(cx + 1, ts);
    const T y0 = tileCoord<T>(cy, ts), y1 = tileCoord<T>(cy + 1, ts);
    if (!(x0 < maxOf(s.x, e.x)) || !(minOf(s.x, e.x) < x1)) return false;
    if (!(y0 < maxOf(s.y, e.y)) || !(minOf(s.y, e.y) < y1)) return false;
    if (orientSign(d.a, d.b, s) <= 0 && orientSign(d.a, d.b, e) <= 0) return false;
    const Dir<T> motion = dirOf(e, s);
    bool above = false, below = false;
    for (const Vec2<T> c : {d.a, d.b, d.right}) {
        const int o = crossSign(motion, dirOf(c, s));
        above = above || o > 0;
        below = below || o < 0;
    }
    return above && below;
}

// The entry through the diagonal of slope d in cell (cx, cy), for a motion s→e that meets the
// open triangle and reaches the diagonal from its free side: the crossing, one coordinate
// computed along the motion (the one it moves most in) and the other on the diagonal's line,
// both clamped to the cell, then nudged to the line or its free side.
template <class T>
Entry<T> diagonalEntry(Vec2<T> s, Vec2<T> e, const Diagonal<T>& d, std::int64_t cx, std::int64_t cy, int ts) {
    using S = ScalarTraits<T>;
    Entry<T> out;
    out.hit = true;
    out.faceDiag = true;
    out.cx = cx;
    out.cy = cy;
    auto clampTo = [&](T v, std::int64_t cell) {
        const T lo = tileCoord<T>(cell, ts), hi = tileCoord<T>(cell + 1, ts);
        return v < lo ? lo : (hi < v ? hi : v);
    };
    // n·(s − a) < 0 on the free side; n·(e − s) > 0 moving into the solid: t = −n·(s − a) / n·(e − s).
    const T dx = e.x - s.x, dy = e.y - s.y;
    const T num = (d.nx > 0 ? d.a.x - s.x : s.x - d.a.x) + (d.ny > 0 ? d.a.y - s.y : s.y - d.a.y);
    const T den = (d.nx > 0 ? dx : -dx) + (d.ny > 0 ? dy : -dy);
    const T t = S::divide(num, den);
    // On the line n·(p − a) = 0: p.y − a.y = −nx·ny·(p.x − a.x).
    const bool sameSign = d.nx == d.ny;
    if (!(absOf(dx) < absOf(dy))) {
        const T x = clampTo(s.x + dx * t, cx);
        const T y = sameSign ? d.a.y - (x - d.a.x) : d.a.y + (x - d.a.x);
        out.stop = {x, clampTo(y, cy)};
    } else {
        const T y = clampTo(s.y + dy * t, cy);
        const T x = sameSign ? d.a.x - (y - d.a.y) : d.a.x + (y - d.a.y);
        out.stop = {clampTo(x, cx), y};
    }
    nudgeFree(out.stop, d);
    out.exactStop = out.stop == s;
    return out;
}

// The motion s→e enters slope cell (cx, cy) through a face (viaX or viaY) or a vertex (both):
// a hit where it enters the triangle's interior, none when it passes through the empty half.
// Through a straight face of the triangle it stops on that face as at a full tile; through a
// vertex of the triangle, at that vertex; else it crosses the diagonal first.
template <class T>
Entry<T> slopeEntry(const TileMap& map, Vec2<T> s, Vec2<T> e, std::int64_t cx, std::int64_t cy, bool viaX, bool viaY,
                    int sx, int sy) {
    const int ts = map.tileSize();
    const Diagonal<T> d = diagonalOf<T>(shapeAt(map, cx, cy), cx, cy, ts);
    const bool fullX = viaX && d.nx == -sx; // the entered face of constant x is the triangle's
    const bool fullY = viaY && d.ny == -sy;
    if (viaX != viaY && (fullX || fullY)) return faceEntry(s, e, cx, cy, viaX, viaY, sx, sy, ts);
    if (!segmentMeetsOpenTriangle(s, e, d, cx, cy, ts)) return {};
    if (fullX || fullY) return faceEntry(s, e, cx, cy, viaX, viaY, sx, sy, ts); // a vertex of the triangle
    return diagonalEntry(s, e, d, cx, cy, ts);
}

// The motion starts in slope cell (cx, cy) (or on its boundary, moving into it): a hit where it
// enters the triangle's interior. At s when s is in the closed triangle: on the diagonal a
// diagonal stop, at a vertex a stop on both axes, on a straight face a stop on that face, and
// strictly inside no face at all (the end stays).
template <class T>
Entry<T> slopeStartEntry(const TileMap& map, Vec2<T> s, Vec2<T> e, std::int64_t cx, std::int64_t cy, int sx, int sy) {
    const int ts = map.tileSize();
    const Diagonal<T> d = diagonalOf<T>(shapeAt(map, cx, cy), cx, cy, ts);
    if (!segmentMeetsOpenTriangle(s, e, d, cx, cy, ts)) return {};
    const int side = orientSign(d.a, d.b, s);
    if (side < 0) return diagonalEntry(s, e, d, cx, cy, ts);
    Entry<T> out;
    out.hit = true;
    out.stop = s;
    out.exactStop = true;
    out.cx = cx;
    out.cy = cy;
    if (side == 0 && !(s == d.a) && !(s == d.b)) {
        out.faceDiag = true;
        return out;
    }
    out.faceX = side == 0 || (sx != 0 && s.x == tileCoord<T>(sx > 0 ? cx : cx + 1, ts));
    out.faceY = side == 0 || (sy != 0 && s.y == tileCoord<T>(sy > 0 ? cy : cy + 1, ts));
    return out;
}

// A motion that starts far off the map skips the empty cells before it: the traversal resumes
// from a cell about two tiles before the map (found in double), once an exact test confirms the
// motion passes through that cell's interior. False when the motion misses the map altogether.
template <class T>
bool skipToMap(const TileMap& map, Vec2<T> s, Vec2<T> e, std::int64_t& cx, std::int64_t& cy) {
    const std::int64_t w = map.width(), h = map.height();
    if (cx >= -2 && cy >= -2 && cx <= w + 1 && cy <= h + 1) return true;
    using S = ScalarTraits<T>;
    const double ts = map.tileSize();
    const double ax = S::toFloat(s.x), ay = S::toFloat(s.y);
    const double dx = double{S::toFloat(e.x)} - ax, dy = double{S::toFloat(e.y)} - ay;
    // Liang–Barsky against the map grown by a tile: rounding here is far below a tile.
    double t0 = 0.0, t1 = 1.0;
    const double lo[2] = {-ts, -ts}, hi[2] = {(w + 1) * ts, (h + 1) * ts};
    const double p0[2] = {ax, ay}, d[2] = {dx, dy};
    for (int i = 0; i < 2; ++i) {
        if (d[i] == 0.0) {
            if (p0[i] < lo[i] || p0[i] > hi[i]) return false;
            continue;
        }
        double a = (lo[i] - p0[i]) / d[i], b = (hi[i] - p0[i]) / d[i];
        if (b < a) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    if (t0 > t1) return false;
    const double len = std::sqrt(dx * dx + dy * dy);
    for (double back : {2.0, 3.5}) {
        const double t = std::max(0.0, t0 - back * ts / len);
        const std::int64_t jx = static_cast<std::int64_t>(std::floor((ax + dx * t) / ts));
        const std::int64_t jy = static_cast<std::int64_t>(std::floor((ay + dy * t) / ts));
        if (segmentMeetsOpenCell(s, e, jx, jy, map.tileSize())) {
            cx = jx;
            cy = jy;
            return true;
        }
    }
    return true; // no verified cell: walk from the start
}

// First entry of the motion s→e (not along a grid line) into a solid tile's interior.
template <class T>
Entry<T> firstTileEntry(const TileMap& map, Vec2<T> s, Vec2<T> e) {
    const int ts = map.tileSize();
    const int sx = compareOf(e.x, s.x), sy = compareOf(e.y, s.y);
    std::int64_t cx = startCell(s.x, sx, ts), cy = startCell(s.y, sy, ts);
    if (!skipToMap(map, s, e, cx, cy)) return {};
    {
        // Most motions span a few cells: when none of the cells under the motion's bounding box
        // is solid there is nothing to enter.
        const std::int64_t ex = cellOf(e.x, ts), ey = cellOf(e.y, ts);
        const std::int64_t x0 = cx < ex ? cx : ex, x1 = cx < ex ? ex : cx;
        const std::int64_t y0 = cy < ey ? cy : ey, y1 = cy < ey ? ey : cy;
        if ((x1 - x0 + 1) * (y1 - y0 + 1) <= 16) {
            bool any = false;
            for (std::int64_t y = y0; y <= y1 && !any; ++y)
                for (std::int64_t x = x0; x <= x1 && !any; ++x) any = solidAt(map, x, y);
            if (!any) return {};
        }
    }
    const TileShape startShape = shapeAt(map, cx, cy);
    if (startShape == TileShape::Full) {
        // The motion enters a solid tile at once: s lies on its face (or vertex).
        Entry<T> out;
        out.hit = true;
        out.faceX = sx != 0 && s.x == tileCoord<T>(sx > 0 ? cx : cx + 1, ts);
        out.faceY = sy != 0 && s.y == tileCoord<T>(sy > 0 ? cy : cy + 1, ts);
        out.stop = s;
        out.exactStop = true;
        out.cx = cx;
        out.cy = cy;
        return out;
    }
    if (startShape != TileShape::Empty) {
        // A slope cell: the motion may pass through its empty half.
        if (Entry<T> hit = slopeStartEntry(map, s, e, cx, cy, sx, sy); hit.hit) return hit;
    }
    const Dir<T> motion = dirOf(e, s);
    Entry<T> out;
    const std::int64_t w = map.width(), h = map.height();
    for (;;) {
        const T x0 = tileCoord<T>(cx, ts), x1 = tileCoord<T>(cx + 1, ts);
        const T y0 = tileCoord<T>(cy, ts), y1 = tileCoord<T>(cy + 1, ts);
        if (!(e.x < x0) && !(x1 < e.x) && !(e.y < y0) && !(y1 < e.y)) return {}; // ends in this cell
        // Outside the map and moving away from it: nothing solid lies ahead.
        if ((cx < 0 && sx <= 0) || (cx >= w && sx >= 0) || (cy < 0 && sy <= 0) || (cy >= h && sy >= 0)) return {};
        bool viaX = sx != 0, viaY = sy != 0;
        if (viaX && viaY) {
            const Vec2<T> corner{sx > 0 ? x1 : x0, sy > 0 ? y1 : y0};
            const int k = crossSign(motion, dirOf(corner, s)) * sx * sy;
            viaX = k >= 0;
            viaY = k <= 0;
            if (k == 0) {
                out.haveVertex = true;
                out.vertex = corner;
            }
        }
        if (viaX) cx += sx;
        if (viaY) cy += sy;
        if (const TileShape shape = shapeAt(map, cx, cy); shape != TileShape::Empty) {
            // The shape is read only for a solid cell: a full tile stops the motion on the
            // entered face, a slope only if the motion enters its triangle.
            Entry<T> hit = shape == TileShape::Full ? faceEntry(s, e, cx, cy, viaX, viaY, sx, sy, ts)
                                                    : slopeEntry(map, s, e, cx, cy, viaX, viaY, sx, sy);
            if (hit.hit) {
                hit.haveVertex = out.haveVertex;
                hit.vertex = out.vertex;
                return hit;
            }
        }
    }
}

/// First entry of the motion s→e into the solid region's interior; no hit when it stays free
/// (touching faces, corners and pinch points is free). Costs a cell per tile crossed, at most
/// the map's width plus height once the motion is over the map.
template <class T>
Entry<T> firstSolidEntry(const TileMap& map, Vec2<T> s, Vec2<T> e) {
    if (s == e) return {};
    const int ts = map.tileSize();
    if (s.y == e.y && s.y == tileCoord<T>(cellOf(s.y, ts), ts)) return firstCrackEntry(map, s, e, true);
    if (s.x == e.x && s.x == tileCoord<T>(cellOf(s.x, ts), ts)) return firstCrackEntry(map, s, e, false);
    return firstTileEntry(map, s, e);
}

/// True when the segment a→b passes through the interior of the solid region.
template <class T>
bool segmentEntersSolid(const TileMap& map, Vec2<T> a, Vec2<T> b) {
    return firstSolidEntry(map, a, b).hit;
}

/// The faces that stopped a motion, for the velocity it keeps (keptVelocity).
struct Blocks {
    bool x = false; ///< a face of constant x
    bool y = false; ///< a face of constant y
    int diagX = 0;  ///< a slope's diagonal face: the direction into its solid, (±1, ±1);
    int diagY = 0;  ///< (0, 0) when none
};

/// v less what the blocks take: the component into a diagonal face (when v points into it),
/// then the whole x (y) component for a blocked x (y) face, as a stop on a full tile always did.
template <class T>
Vec2<T> keptVelocity(const Blocks& b, Vec2<T> v) {
    using S = ScalarTraits<T>;
    if (b.diagX != 0) {
        // n·v with n = (diagX, diagY); v − (n·v / 2)·n is v's part along the face (|n|² = 2).
        const T f = (b.diagX > 0 ? v.x : -v.x) + (b.diagY > 0 ? v.y : -v.y);
        if (S::fromInt(0) < f) {
            const T h = S::divide(f, S::fromInt(2));
            v = {b.diagX > 0 ? v.x - h : v.x + h, b.diagY > 0 ? v.y - h : v.y + h};
        }
    }
    if (b.x) v.x = S::fromInt(0);
    if (b.y) v.y = S::fromInt(0);
    return v;
}

template <class T>
struct ClippedMotion {
    /// Most legs a motion is cut into: on full tiles three slides and one split at a grid vertex;
    /// a slope's diagonal adds a slide (the target projected onto the face) each time it stops
    /// the end, and a leg along a ramp that then meets a wall or floor another. Passes that add
    /// no leg (a stop where the end is) are bounded by kMaxLegs + 2.
    static constexpr int kMaxLegs = 8;
    Vec2<T> legEnd[kMaxLegs]{}; // where each straight leg of the motion ends, px
    int legs = 0;
    bool blockedX = false; // the motion was stopped by a face of constant x
    bool blockedY = false;
    bool blockedDiag = false; // the motion was stopped by a slope's diagonal face
    int diagX = 0;            // the last such face: the direction into its solid, (±1, ±1)
    int diagY = 0;
    /// The blocks as keptVelocity takes them.
    Blocks blocks() const { return Blocks{blockedX, blockedY, diagX, diagY}; }
};

/// How an end stopped at a grid vertex goes on: along the free region's boundary ray at the
/// vertex that best keeps the motion's direction.
template <class T>
struct VertexSlide {
    bool found = false;
    Vec2<T> target{}; // px: the vertex plus the motion's component along the ray
    int rx = 0;       // the ray's direction, each −1, 0 or 1
    int ry = 0;
    int nx = 0; // along a diagonal: the slope's direction into its solid (slopeNormal)
    int ny = 0;
};

// An end at grid vertex v, whose motion toward target enters the solid at once, and with a
// slope among the four tiles around v (on full tiles an end at a vertex stays, as it always
// has): the boundary rays of the free sectors at v (tilemap.hpp's sectorMask) are the faces it
// may slide along. The ray with the largest component of the motion is taken (chosen in
// double: any choice is safe, since the slide is traced exactly like every leg), and the target
// projected onto it; along a diagonal, nudged to the slope's free side.
template <class T>
VertexSlide<T> vertexSlide(const TileMap& map, Vec2<T> v, Vec2<T> target) {
    using S = ScalarTraits<T>;
    VertexSlide<T> out;
    const int ts = map.tileSize();
    const std::int64_t vx = cellOf(v.x, ts), vy = cellOf(v.y, ts);
    if (!(v.x == tileCoord<T>(vx, ts)) || !(v.y == tileCoord<T>(vy, ts))) return out;
    if (vx < 0 || vy < 0 || vx > map.width() || vy > map.height()) return out;
    bool slope = false;
    for (int k = 0; k < 4; ++k) {
        const TileShape sh = shapeAt(map, vx - 1 + (k & 1), vy - 1 + (k >> 1));
        slope = slope || (sh != TileShape::Empty && sh != TileShape::Full);
    }
    if (!slope) return out;
    const std::uint8_t sectors = map.sectorMask(static_cast<int>(vx), static_cast<int>(vy));
    static constexpr int kRay[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
    const double dx = double{S::toFloat(target.x)} - S::toFloat(v.x);
    const double dy = double{S::toFloat(target.y)} - S::toFloat(v.y);
    double best = 0.0;
    int bestK = -1;
    for (int k = 0; k < 8; ++k) {
        // Ray k lies between sectors k − 1 and k: a face when exactly one of them is solid.
        const bool before = (sectors >> ((k + 7) & 7)) & 1u, after = (sectors >> k) & 1u;
        if (before == after) continue;
        const double along = (kRay[k][0] * dx + kRay[k][1] * dy) / ((k & 1) ? std::sqrt(2.0) : 1.0);
        if (along > best) {
            best = along;
            bestK = k;
        }
    }
    if (bestK < 0) return out;
    out.rx = kRay[bestK][0];
    out.ry = kRay[bestK][1];
    if (out.rx == 0 || out.ry == 0) {
        // Along an axis: the motion's component on it, the other coordinate exactly v's.
        out.target = out.rx != 0 ? Vec2<T>{target.x, v.y} : Vec2<T>{v.x, target.y};
    } else {
        // Along a slope's diagonal (the tile the ray runs into): r·(target − v) / 2 along r.
        const T f = (out.rx > 0 ? target.x - v.x : v.x - target.x) + (out.ry > 0 ? target.y - v.y : v.y - target.y);
        const T h = S::divide(f, S::fromInt(2));
        out.target = {out.rx > 0 ? v.x + h : v.x - h, out.ry > 0 ? v.y + h : v.y - h};
        const std::int64_t cx = out.rx > 0 ? vx : vx - 1, cy = out.ry > 0 ? vy : vy - 1;
        const TileShape sh = shapeAt(map, cx, cy);
        if (sh == TileShape::Empty || sh == TileShape::Full) return out; // not a face: no slide
        const Diagonal<T> d = diagonalOf<T>(sh, cx, cy, ts);
        nudgeFree(out.target, d);
        out.nx = d.nx;
        out.ny = d.ny;
    }
    out.found = !(out.target == v);
    return out;
}

} // namespace umirope::detail
