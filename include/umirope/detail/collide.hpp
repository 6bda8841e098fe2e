#pragma once
// Moving a point through a tile map without entering a solid tile, at any speed, exactly.
//
// The motion from s to e is traced through the grid cell by cell (Amanatides–Woo), so its length
// is not limited to a tile per frame. Which face the motion leaves a cell by is the sign of one
// cross product of stored coordinates (predicates.hpp), so a motion exactly through a grid vertex
// goes through it, and one that misses a corner by an ulp misses it. Only the interior of the solid
// region is solid: a point may rest on a face; the crack between two solid tiles is solid.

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
    if (std::has_single_bit(static_cast<unsigned>(tileSize)))
        return i >> std::countr_zero(static_cast<unsigned>(tileSize));
    return i >= 0 ? i / tileSize : -((-i + tileSize - 1) / tileSize);
}

inline bool solidAt(const TileMap& map, std::int64_t cx, std::int64_t cy) {
    if (cx < 0 || cy < 0 || cx >= map.width() || cy >= map.height()) return false;
    return map.solid(static_cast<int>(cx), static_cast<int>(cy));
}

/// True when p lies in the interior of the solid region: the union of the closed solid tiles.
/// A point on a tile's face is outside unless the tile across the face is solid too (the
/// crack between two solid tiles is solid); a grid vertex is inside only with four solid tiles.
template <class T>
bool insideSolid(const TileMap& map, Vec2<T> p) {
    const int ts = map.tileSize();
    const std::int64_t cx = cellOf(p.x, ts);
    const std::int64_t cy = cellOf(p.y, ts);
    const bool onX = p.x == tileCoord<T>(cx, ts);
    const bool onY = p.y == tileCoord<T>(cy, ts);
    if (!solidAt(map, cx, cy)) return false;
    if (onX && !solidAt(map, cx - 1, cy)) return false;
    if (onY && !solidAt(map, cx, cy - 1)) return false;
    if (onX && onY && !solidAt(map, cx - 1, cy - 1)) return false;
    return true;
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
    Vec2<T> stop{};          ///< the last free point before the entry, px: on the entered face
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
        const bool both = alongX ? (solidAt(map, c, line - 1) && solidAt(map, c, line))
                                 : (solidAt(map, line - 1, c) && solidAt(map, line, c));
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
    if (solidAt(map, cx, cy)) {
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
        if (solidAt(map, cx, cy)) {
            Entry<T> hit = faceEntry(s, e, cx, cy, viaX, viaY, sx, sy, ts);
            hit.haveVertex = out.haveVertex;
            hit.vertex = out.vertex;
            return hit;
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

template <class T>
struct ClippedMotion {
    static constexpr int kMaxLegs = 4; // three slides, and one split at a grid vertex
    Vec2<T> legEnd[kMaxLegs]{};        // where each straight leg of the motion ends, px
    int legs = 0;
    bool blockedX = false; // the motion was stopped by a face of constant x
    bool blockedY = false;
};

// Moves from `from` toward `to`, stopping at solid faces and sliding along them (the component
// of the motion into a face is dropped, the rest kept). Every leg is free: a stop rounded onto its
// face is traced again, and when rounding would make the leg clip a corner the end stops at the
// last grid vertex it passed exactly through, or where it was.
template <class T>
ClippedMotion<T> clipMotion(const TileMap& map, Vec2<T> from, Vec2<T> to) {
    ClippedMotion<T> out;
    Vec2<T> p = from;
    Vec2<T> target = to;
    // Each pass adds a leg, or stops the end on a face (dropping a component of the target);
    // a start already inside the solid (a tile set under it) has neither, and the end stays.
    for (int pass = 0; pass < ClippedMotion<T>::kMaxLegs + 2 && out.legs < ClippedMotion<T>::kMaxLegs; ++pass) {
        if (p == target) break;
        const Entry<T> en = firstSolidEntry(map, p, target);
        if (!en.hit) {
            out.legEnd[out.legs++] = target;
            break;
        }
        Vec2<T> stop = en.stop;
        if (!en.exactStop && firstSolidEntry(map, p, stop).hit) {
            if (en.haveVertex && !(en.vertex == p)) {
                out.legEnd[out.legs++] = en.vertex; // go on from the vertex toward the same target
                p = en.vertex;
                continue;
            }
            out.blockedX = out.blockedY = true; // no free stop on the face: stay
            break;
        }
        if (!en.faceX && !en.faceY) break;
        out.blockedX = out.blockedX || en.faceX;
        out.blockedY = out.blockedY || en.faceY;
        if (!(stop == p)) out.legEnd[out.legs++] = stop;
        p = stop;
        if (en.faceX) target.x = stop.x;
        if (en.faceY) target.y = stop.y;
    }
    return out;
}

} // namespace umirope::detail
