#pragma once
// Moving boxes as solids, for the collision and the wrap: the sectors a box covers around a
// point, whether a segment enters a box, and where a motion first enters one. Every test is an
// exact comparison or an exact sign (predicates.hpp) of stored coordinates: a box's lo and hi are
// stored values, like a rope's points.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <type_traits>

#include "umirope/box.hpp"
#include "umirope/detail/box_grid.hpp"
#include "umirope/detail/box_state.hpp"
#include "umirope/detail/collide.hpp"
#include "umirope/detail/doubles.hpp"
#include "umirope/detail/predicates.hpp"
#include "umirope/limits.hpp"
#include "umirope/result.hpp"
#include "umirope/tilemap.hpp"

namespace umirope::detail {

/// The boxes an operation sees: all of them but `skip` (the box carrying or pushing an end, which
/// that end starts on or in).
template <class T>
struct BoxSet {
    static constexpr std::size_t kNoSkip = std::numeric_limits<std::size_t>::max();
    std::span<const Box<T>> all{};
    std::size_t skip = kNoSkip;
    const BoxGrid<T>* grid = nullptr; ///< `all` in the world's broad phase (World::step), or none
    bool empty() const { return all.empty() || (all.size() == 1 && skip == 0); }
    /// True when no box of the set meets the closed box [lo, hi], px, as the grid shows (a
    /// skipped box counts too); false without a grid, which only an empty set needs none for.
    bool clearOf(Vec2<T> lo, Vec2<T> hi) const { return empty() || (grid && grid->clearOf(lo, hi)); }
    template <class F>
    void forEach(F&& f) const {
        for (std::size_t i = 0; i < all.size(); ++i)
            if (i != skip) f(all[i]);
    }
};

/// A box velocity's check, px/frame: finite, each part at most kCoordinateLimit (a box moving
/// faster leaves the accepted range in one step).
template <class T>
Status checkBoxVelocity(Vec2<T> v, const char* what) {
    using S = ScalarTraits<T>;
    if (!S::isFinite(v.x) || !S::isFinite(v.y)) return Error{std::string(what) + ": the velocity is not finite"};
    const double limit = kCoordinateLimit;
    const Vec2<double> d = doublesOf(v);
    if (!(std::abs(d.x) <= limit) || !(std::abs(d.y) <= limit))
        return Error{std::string(what) + ": the velocity is over 2^24 px/frame (kCoordinateLimit)"};
    return {};
}

/// What is wrong with a box's values (checkBoxPlace), if anything.
enum class BoxPlaceFault : std::uint8_t { None, PositionNotFinite, SizeNotFinite, SizeNotPositive, PastLimit };

/// checkBoxPlace's test alone, building no text: moveBox runs every frame for every box.
template <class T>
BoxPlaceFault boxPlaceFault(Vec2<T> position, Vec2<T> size) {
    using S = ScalarTraits<T>;
    if (!S::isFinite(position.x) || !S::isFinite(position.y)) return BoxPlaceFault::PositionNotFinite;
    if (!S::isFinite(size.x) || !S::isFinite(size.y)) return BoxPlaceFault::SizeNotFinite;
    if (!(S::fromInt(0) < size.x) || !(S::fromInt(0) < size.y)) return BoxPlaceFault::SizeNotPositive;
    const double limit = kCoordinateLimit;
    const double x = S::toFloat(position.x), y = S::toFloat(position.y);
    const double x1 = x + S::toFloat(size.x), y1 = y + S::toFloat(size.y);
    if (!(std::abs(x) < limit) || !(std::abs(y) < limit) || !(std::abs(x1) < limit) || !(std::abs(y1) < limit))
        return BoxPlaceFault::PastLimit;
    return BoxPlaceFault::None;
}

/// boxPlaceFault(position, size) == None for a size known to have no fault (a live box's). A
/// float position that is not finite fails the limit test (NaN and ∞ compare false); Fixed's
/// non-finite values are in range, so they are tested apart.
template <class T>
bool boxMoveFits(Vec2<T> position, Vec2<T> size) {
    using S = ScalarTraits<T>;
    if constexpr (!std::is_floating_point_v<T>)
        if (!S::isFinite(position.x) || !S::isFinite(position.y)) return false;
    // The size is over 0 px (checked when the box was made) and rounding is monotone, so
    // x <= x1: |x| < limit and |x1| < limit is -limit < x and x1 < limit.
    const double limit = kCoordinateLimit;
    const double x = S::toFloat(position.x), y = S::toFloat(position.y);
    const double x1 = x + S::toFloat(size.x), y1 = y + S::toFloat(size.y);
    return -limit < x && -limit < y && x1 < limit && y1 < limit;
}

/// A box's values: finite, a size over 0 px, and all of it inside kCoordinateLimit. `what`
/// starts the message (the call or the field refused).
template <class T>
Status checkBoxPlace(Vec2<T> position, Vec2<T> size, const char* what) {
    switch (boxPlaceFault(position, size)) {
    case BoxPlaceFault::None:
        return {};
    case BoxPlaceFault::PositionNotFinite:
        return Error{std::string(what) + ": the position is not finite"};
    case BoxPlaceFault::SizeNotFinite:
        return Error{std::string(what) + ": the size is not finite"};
    case BoxPlaceFault::SizeNotPositive:
        return Error{std::string(what) + ": the size is not over 0 px"};
    case BoxPlaceFault::PastLimit:
        break;
    }
    return Error{std::string(what) + ": the box reaches past " + coordinateLimitText() + " px from the origin"};
}

/// The four corners of a box: top-left, top-right, bottom-right, bottom-left.
template <class T>
void cornersOf(const Box<T>& b, Vec2<T> (&c)[4]) {
    c[0] = b.lo;
    c[1] = {b.hi.x, b.lo.y};
    c[2] = b.hi;
    c[3] = {b.lo.x, b.hi.y};
}

/// The 45° sectors of solid box b around point p (TileMap::sectorMask's numbering: sector k lies
/// between the directions k·45° and (k+1)·45°, y down): all eight inside, the four of one side on
/// a face, two at a corner, none outside (the box is closed here: its faces are its boundary).
template <class T>
std::uint8_t boxSectors(const Box<T>& b, Vec2<T> p) {
    // Per axis: 0 outside, 1 on the lo face (the box on the + side), 2 inside, 3 on the hi face.
    auto axis = [](T v, T lo, T hi) { return (v < lo || hi < v) ? 0 : (v == lo ? 1 : (v == hi ? 3 : 2)); };
    const int ax = axis(p.x, b.lo.x, b.hi.x), ay = axis(p.y, b.lo.y, b.hi.y);
    if (ax == 0 || ay == 0) return 0;
    // Sectors 6, 7, 0, 1 point right (x > 0), 2..5 left; 0..3 point down (y > 0), 4..7 up.
    const std::uint8_t xs = ax == 1 ? 0b11000011u : (ax == 3 ? 0b00111100u : 0xffu);
    const std::uint8_t ys = ay == 1 ? 0b00001111u : (ay == 3 ? 0b11110000u : 0xffu);
    return static_cast<std::uint8_t>(xs & ys);
}

/// The union of the sectors every box of the set covers around p.
template <class T>
std::uint8_t boxSectorsAt(const BoxSet<T>& boxes, Vec2<T> p) {
    std::uint8_t s = 0;
    boxes.forEach([&](const Box<T>& b) { s = static_cast<std::uint8_t>(s | boxSectors(b, p)); });
    return s;
}

/// True when p lies in a closed solid tile (inside, on a face or at a corner of one): there the
/// tiles and a box's corner together are no convex corner a rope could bend on alone, so a box
/// corner counts only away from the tiles.
template <class T>
bool touchesTiles(const TileMap& map, Vec2<T> p) {
    const int ts = map.tileSize();
    const std::int64_t cx = cellOf(p.x, ts), cy = cellOf(p.y, ts);
    const bool onX = p.x == tileCoord<T>(cx, ts), onY = p.y == tileCoord<T>(cy, ts);
    for (int k = 0; k < 4; ++k) {
        const int dx = k & 1, dy = k >> 1;
        if ((dx && !onX) || (dy && !onY)) continue;
        const std::int64_t x = cx - dx, y = cy - dy;
        const TileShape sh = shapeAt(map, x, y);
        if (sh == TileShape::Empty) continue;
        if (sh == TileShape::Full) return true;
        const Diagonal<T> d = diagonalOf<T>(sh, x, y, ts);
        if (orientSign(d.a, d.b, p) >= 0) return true; // on the diagonal or its solid side
    }
    return false;
}

/// True when the segment a→b meets the open interior of box b (a point when a == b): the
/// separating-axis test on x, y and the segment's normal, with exact comparisons and signs, so
/// a segment along a face or through a corner only touches it.
template <class T>
bool segmentMeetsOpenBox(Vec2<T> a, Vec2<T> e, const Box<T>& b) {
    if (!(minOf(a.x, e.x) < b.hi.x && b.lo.x < maxOf(a.x, e.x))) return false;
    if (!(minOf(a.y, e.y) < b.hi.y && b.lo.y < maxOf(a.y, e.y))) return false;
    if (a == e) return true;
    Vec2<T> c[4];
    cornersOf(b, c);
    bool pos = false, neg = false;
    for (const Vec2<T>& q : c) {
        const int o = orientSign(a, e, q);
        pos = pos || o > 0;
        neg = neg || o < 0;
    }
    return pos && neg;
}

/// True when the segment a→b meets the open interior of any box of the set.
template <class T>
bool segmentMeetsBoxes(Vec2<T> a, Vec2<T> e, const BoxSet<T>& boxes) {
    bool hit = false;
    boxes.forEach([&](const Box<T>& b) { hit = hit || segmentMeetsOpenBox(a, e, b); });
    return hit;
}

/// Where the motion s→e first enters box b's interior, like a tile's faceEntry: through a face
/// (the stop on it, rounded along the face and clamped to its span) or exactly through a corner
/// (the corner). A start inside has no face: the end stays (World pushes it out first).
template <class T>
Entry<T> boxEntry(Vec2<T> s, Vec2<T> e, const Box<T>& b) {
    using S = ScalarTraits<T>;
    Entry<T> out;
    if (!segmentMeetsOpenBox(s, e, b)) return out;
    out.hit = true;
    out.stop = s;
    const int sx = compareOf(e.x, s.x), sy = compareOf(e.y, s.y);
    const bool canX = (sx > 0 && !(b.lo.x < s.x)) || (sx < 0 && !(s.x < b.hi.x));
    const bool canY = (sy > 0 && !(b.lo.y < s.y)) || (sy < 0 && !(s.y < b.hi.y));
    if (!canX && !canY) {
        out.exactStop = true;
        return out;
    }
    const T fx = sx > 0 ? b.lo.x : b.hi.x, fy = sy > 0 ? b.lo.y : b.hi.y;
    bool viaX = canX, viaY = canY;
    if (canX && canY) {
        // Through the slab entered later: the y faces when the corner lies on the side of the
        // motion that the ratio (fy − s.y)/dy > (fx − s.x)/dx puts it on.
        const int later = orientSign(s, e, Vec2<T>{fx, fy}) * sx * sy;
        if (later > 0) viaX = false;
        if (later < 0) viaY = false;
    }
    out.faceX = viaX;
    out.faceY = viaY;
    if (viaX && viaY) {
        out.stop = {fx, fy};
        out.exactStop = true;
        return out;
    }
    auto clampTo = [](T v, T lo, T hi) { return v < lo ? lo : (hi < v ? hi : v); };
    if (viaX) {
        const T t = S::divide(fx - s.x, e.x - s.x);
        out.stop = {fx, clampTo(s.y + (e.y - s.y) * t, b.lo.y, b.hi.y)};
    } else {
        const T t = S::divide(fy - s.y, e.y - s.y);
        out.stop = {clampTo(s.x + (e.x - s.x) * t, b.lo.x, b.hi.x), fy};
    }
    out.exactStop = out.stop == s;
    return out;
}

// How far along s→e a stop lies, for ordering entries (double: the choice is then checked
// exactly by firstEntry).
template <class T>
double alongMotion(Vec2<T> s, Vec2<T> e, Vec2<T> p) {
    using S = ScalarTraits<T>;
    const double mx = double{S::toFloat(e.x)} - S::toFloat(s.x), my = double{S::toFloat(e.y)} - S::toFloat(s.y);
    return mx * (double{S::toFloat(p.x)} - S::toFloat(s.x)) + my * (double{S::toFloat(p.y)} - S::toFloat(s.y));
}

/// First entry of the motion s→e into the tiles or a box of the set. The nearest entry is taken,
/// then checked exactly: if the leg to its stop enters another solid, that one comes first.
template <class T>
Entry<T> firstEntry(const TileMap& map, const BoxSet<T>& boxes, Vec2<T> s, Vec2<T> e) {
    Entry<T> tile = firstSolidEntry(map, s, e);
    // A box the motion enters meets its bounding box: when the grid shows none there, no box
    // is entered (and none is looked at, however many the world holds).
    if (boxes.empty() || boxes.clearOf({minOf(s.x, e.x), minOf(s.y, e.y)}, {maxOf(s.x, e.x), maxOf(s.y, e.y)}))
        return tile;
    Entry<T> box;
    double boxAt = 0.0;
    boxes.forEach([&](const Box<T>& b) {
        const Entry<T> en = boxEntry(s, e, b);
        if (!en.hit) return;
        const double at = alongMotion(s, e, en.stop);
        if (!box.hit || at < boxAt) {
            box = en;
            boxAt = at;
        }
    });
    if (!box.hit) return tile;
    if (!tile.hit) return box;
    const bool boxFirst = boxAt < alongMotion(s, e, tile.stop);
    if (boxFirst) return firstSolidEntry(map, s, box.stop).hit ? tile : box;
    return segmentMeetsBoxes(s, tile.stop, boxes) ? box : tile;
}

} // namespace umirope::detail
