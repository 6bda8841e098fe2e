#pragma once
/// @file drive.hpp
/// What World::driveEnd reports: where the end stopped, whether a face stopped it, that face's
/// normal, and what the face belongs to (a tile and its shape, or a moving box).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "umirope/box.hpp"
#include "umirope/scalar.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope {

/// What the face that stopped a driven end belongs to.
enum class DriveHit : std::uint8_t {
    None, ///< nothing stopped it: it reached the target
    Tile, ///< a tile's face (tileX, tileY, shape)
    Box,  ///< a moving box's face (box)
};

/// A driven end's motion, as World::driveEnd made it.
template <class T>
struct DriveReport {
    Vec2<T> stopped{};             ///< px: where the end is now (the target when not blocked)
    bool blocked = false;          ///< a face took part of the motion: the end stopped or slid on it
    Vec2<T> normal{};              ///< the face's outward unit normal (zero when not blocked); a
                                   ///< slope's is (±1, ±1)·√½, and a stop in a corner of two faces
                                   ///< has both components (±1, ±1)·√½ too
    DriveHit hit = DriveHit::None; ///< what the face the end rests on belongs to; None also when
                                   ///< a face turned the motion but the end slid off its end
    int tileX = -1;                ///< the tile, when hit is Tile
    int tileY = -1;
    TileShape shape = TileShape::Empty; ///< its shape, when hit is Tile
    BoxId box{};                        ///< the box, when hit is Box
};

namespace detail {
/// Which sides of a tile's shape are whole (left, top, right, bottom): a square's four, a slope's
/// two legs. A slope's other two sides are only a corner.
struct WholeSidesOf {
    bool left, top, right, bottom;
};
constexpr WholeSidesOf wholeSidesOf(TileShape s) {
    switch (s) {
    case TileShape::Full:
        return {true, true, true, true};
    case TileShape::SlopeBR:
        return {false, false, true, true};
    case TileShape::SlopeBL:
        return {true, false, false, true};
    case TileShape::SlopeTR:
        return {false, true, true, false};
    case TileShape::SlopeTL:
        return {true, true, false, false};
    case TileShape::Empty:
        break;
    }
    return {false, false, false, false};
}

/// The outward normal of the faces that stopped a motion toward `target` at `stopped`: x (y) a
/// face of constant x (y), (diagX, diagY) a slope's diagonal pointing into its solid.
template <class T>
Vec2<T> driveNormal(bool x, bool y, int diagX, int diagY, Vec2<T> stopped, Vec2<T> target) {
    using S = ScalarTraits<T>;
    const T zero = S::fromInt(0), one = S::fromInt(1), half = S::fromFloat(0.70710678f);
    auto away = [&](T to, T at) { return at < to ? -one : one; }; // against the motion's rest
    if (diagX != 0) return {diagX > 0 ? -half : half, diagY > 0 ? -half : half};
    const T nx = x ? away(target.x, stopped.x) : zero, ny = y ? away(target.y, stopped.y) : zero;
    if (x && y) return {nx < zero ? -half : half, ny < zero ? -half : half};
    return {nx, ny};
}

/// The index of a box whose face through `stopped` faces `normal` (the end rests on it), or
/// SIZE_MAX: compared exactly, as the collision left the end on the face.
template <class T>
std::size_t boxUnderStop(std::span<const Box<T>> boxes, Vec2<T> stopped, Vec2<T> normal) {
    const T zero = ScalarTraits<T>::fromInt(0);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const Box<T>& b = boxes[i];
        const bool inX = !(stopped.x < b.lo.x) && !(b.hi.x < stopped.x);
        const bool inY = !(stopped.y < b.lo.y) && !(b.hi.y < stopped.y);
        const bool onX = (normal.x < zero && stopped.x == b.lo.x) || (zero < normal.x && stopped.x == b.hi.x);
        const bool onY = (normal.y < zero && stopped.y == b.lo.y) || (zero < normal.y && stopped.y == b.hi.y);
        if ((onX && inY) || (onY && inX)) return i;
    }
    return static_cast<std::size_t>(-1);
}

/// A solid tile with a face through `stopped` that looks along `normal` (within 1/16 of a tile,
/// the rounding a stop on a slope may leave): among the nine cells round the point, the first
/// in row order. False when there is none (the face was a box's). `diagonal`: the normal is a
/// slope's; otherwise a corner normal (both components) matches a face of either.
template <class T>
bool tileUnderStop(const TileMap& map, Vec2<T> stopped, Vec2<T> normal, bool diagonal, int& cx, int& cy) {
    using S = ScalarTraits<T>;
    const double ts = map.tileSize(), tol = ts / 16;
    const double px = S::toDouble(stopped.x), py = S::toDouble(stopped.y);
    const int sx = S::toDouble(normal.x) < 0 ? -1 : (S::toDouble(normal.x) > 0 ? 1 : 0);
    const int sy = S::toDouble(normal.y) < 0 ? -1 : (S::toDouble(normal.y) > 0 ? 1 : 0);
    const auto near = [&](double v, double line) { return std::abs(v - line) <= tol; };
    const auto within = [&](double v, double lo) { return v >= lo - tol && v <= lo + ts + tol; };
    const int x0 = static_cast<int>(std::floor(px / ts)), y0 = static_cast<int>(std::floor(py / ts));
    for (int y = y0 - 1; y <= y0 + 1; ++y)
        for (int x = x0 - 1; x <= x0 + 1; ++x) {
            const TileShape shape = map.shape(x, y);
            if (shape == TileShape::Empty) continue;
            const double l = x * ts, t = y * ts, r = l + ts, b = t + ts;
            bool face = false;
            if (diagonal) {
                // ◢ and ◤ run from bottom-left to top-right (x + y constant), ◣ and ◥ the other way.
                const bool rising = shape == TileShape::SlopeBR || shape == TileShape::SlopeTL;
                const int fx = shape == TileShape::SlopeBR || shape == TileShape::SlopeTR ? -1 : 1;
                const int fy = shape == TileShape::SlopeBR || shape == TileShape::SlopeBL ? -1 : 1;
                const bool onLine = rising ? near(px + py, l + b) : near(px - py, l - t);
                face = shape != TileShape::Full && fx == sx && fy == sy && onLine && within(px, l) && within(py, t);
            } else {
                const WholeSidesOf w = wholeSidesOf(shape);
                face = (sx < 0 && w.left && near(px, l) && within(py, t)) ||
                       (sx > 0 && w.right && near(px, r) && within(py, t)) ||
                       (sy < 0 && w.top && near(py, t) && within(px, l)) ||
                       (sy > 0 && w.bottom && near(py, b) && within(px, l));
            }
            if (!face) continue;
            cx = x;
            cy = y;
            return true;
        }
    cx = cy = -1;
    return false;
}
} // namespace detail

} // namespace umirope
