#pragma once
// Which face stopped an end, and whose it is: the normal and owner a DriveReport and an
// EndBlocked event give (drive.hpp, events.hpp), found from the clip's blocks.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "umirope/box.hpp"
#include "umirope/detail/collide.hpp"
#include "umirope/detail/doubles.hpp"
#include "umirope/events.hpp"
#include "umirope/scalar.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope {

namespace detail {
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
    const T zero = S::fromInt(0);
    const int sx = normal.x < zero ? -1 : (zero < normal.x ? 1 : 0),
              sy = normal.y < zero ? -1 : (zero < normal.y ? 1 : 0);
    const int ts = map.tileSize();
    const double tol = ts / 16.0;
    const Vec2<double> at = doublesOf(stopped);
    const double px = at.x, py = at.y;
    const auto near = [&](double v, double line) { return std::abs(v - line) <= tol; };
    const auto within = [&](double v, std::int64_t cell) { return v >= cell * ts - tol && v <= (cell + 1) * ts + tol; };
    const std::int64_t x0 = static_cast<std::int64_t>(std::floor(px / ts));
    const std::int64_t y0 = static_cast<std::int64_t>(std::floor(py / ts));
    for (std::int64_t y = y0 - 1; y <= y0 + 1; ++y)
        for (std::int64_t x = x0 - 1; x <= x0 + 1; ++x) {
            bool face = false;
            if (diagonal) {
                // A slope whose face looks along the normal (against the direction into its
                // solid), with the point on the face's line.
                const Diagonal<T> d = diagonalOf<T>(shapeAt(map, x, y), x, y, ts);
                const Vec2<double> a = doublesOf(d.a);
                const double ax = a.x, ay = a.y;
                const bool rising = (d.b.x < d.a.x) != (d.b.y < d.a.y); // x + y constant along it
                const bool onLine = rising ? near(px + py, ax + ay) : near(px - py, ax - ay);
                face = d.nx == -sx && d.ny == -sy && onLine && within(px, x) && within(py, y);
            } else {
                face = (sx != 0 && faceFull(map, x, y, sx, 0) && near(px, double(sx < 0 ? x : x + 1) * ts) &&
                        within(py, y)) ||
                       (sy != 0 && faceFull(map, x, y, 0, sy) && near(py, double(sy < 0 ? y : y + 1) * ts) &&
                        within(px, x));
            }
            if (!face) continue;
            cx = static_cast<int>(x);
            cy = static_cast<int>(y);
            return true;
        }
    cx = cy = -1;
    return false;
}
/// The face a motion toward `target` stopped on at `stopped` (with `blocks` from the clip): its
/// normal, and whose it is. A box's face first (one may stand over tiles; box `skip` of `boxes`
/// is not asked), the tile behind the face otherwise. `box` is the box's index in `boxes`.
template <class T>
struct StopFace {
    Vec2<T> normal{};
    DriveHit hit = DriveHit::None;
    int tileX = -1;
    int tileY = -1;
    TileShape shape = TileShape::Empty;
    std::size_t box = static_cast<std::size_t>(-1);
};
template <class T>
StopFace<T> stopFace(const TileMap* map, std::span<const Box<T>> boxes, std::size_t skip, Vec2<T> stopped,
                     Vec2<T> target, const Blocks& blocks) {
    StopFace<T> f;
    f.normal = driveNormal(blocks.x, blocks.y, blocks.diagX, blocks.diagY, stopped, target);
    const std::size_t i = boxUnderStop<T>(boxes, stopped, f.normal);
    if (i < boxes.size() && i != skip) {
        f.hit = DriveHit::Box;
        f.box = i;
    } else if (map && tileUnderStop(*map, stopped, f.normal, blocks.diagX != 0, f.tileX, f.tileY)) {
        f.hit = DriveHit::Tile;
        f.shape = map->shape(f.tileX, f.tileY);
    }
    return f;
}
} // namespace detail

} // namespace umirope
