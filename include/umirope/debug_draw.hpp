#pragma once
/// @file debug_draw.hpp
/// Debug drawing without a renderer, as Box2D's b2Draw: the world calls a game's drawer with
/// segments and points in px, tagged with what they are, and the game draws them with whatever
/// it has (SDL, a GPU, a log). Nothing here allocates per call except the rope's points, which
/// drawWorld gathers in one vector it reuses.

#include <cstdint>
#include <span>
#include <vector>

#include "umirope/box.hpp"
#include "umirope/detail/collide.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"
#include "umirope/world.hpp"

namespace umirope {

/// What a drawn segment or point is.
enum class DebugKind : std::uint8_t {
    Face,         ///< a tile's face that borders free space (a square's side, a slope's leg)
    Slope,        ///< a slope's diagonal face
    Belt,         ///< the top face of a conveyor belt tile
    BoxFace,      ///< a side of a moving box
    Segment,      ///< a straight piece of a rope from an end to its neighbouring point (they move)
    InnerSegment, ///< a piece between two bends: the inner part, whose length the rope caches
    Bend,         ///< a bend point
    FreeEnd,      ///< a free end
    HeldEnd,      ///< a hooked or driven end
};

/// The game's drawer: override both calls. Coordinates are px, y down.
template <class T>
class BasicDebugDraw {
public:
    virtual ~BasicDebugDraw() = default;
    /// A straight line from a to b.
    virtual void segment(Vec2<T> a, Vec2<T> b, DebugKind kind) = 0;
    /// A point (draw it as a dot or a small cross).
    virtual void point(Vec2<T> p, DebugKind kind) = 0;
};

/// The float drawer most games want.
using DebugDraw = BasicDebugDraw<float>;

/// The map's faces that border free space: each whole side of a tile whose neighbour across it
/// has no whole side there (outside the map is free), and each slope's diagonal. A belt tile's
/// top is drawn as Belt. Costs one visit per tile: for debugging, not for every frame of a big map.
template <class T>
void drawScenery(const TileMap& map, BasicDebugDraw<T>& draw) {
    using detail::faceFull;
    const int ts = map.tileSize();
    auto at = [&](int x, int y) { return Vec2<T>{detail::tileCoord<T>(x, ts), detail::tileCoord<T>(y, ts)}; };
    for (int y = 0; y < map.height(); ++y)
        for (int x = 0; x < map.width(); ++x) {
            const TileShape shape = map.shape(x, y);
            if (shape == TileShape::Empty) continue;
            const Vec2<T> tl = at(x, y), tr = at(x + 1, y), bl = at(x, y + 1), br = at(x + 1, y + 1);
            const bool belt = map.beltSpeed(x, y) != 0.0f;
            if (faceFull(map, x, y, -1, 0) && !faceFull(map, x - 1, y, 1, 0)) draw.segment(tl, bl, DebugKind::Face);
            if (faceFull(map, x, y, 1, 0) && !faceFull(map, x + 1, y, -1, 0)) draw.segment(tr, br, DebugKind::Face);
            if (faceFull(map, x, y, 0, -1) && !faceFull(map, x, y - 1, 0, 1))
                draw.segment(tl, tr, belt ? DebugKind::Belt : DebugKind::Face);
            if (faceFull(map, x, y, 0, 1) && !faceFull(map, x, y + 1, 0, -1)) draw.segment(bl, br, DebugKind::Face);
            if (shape != TileShape::Full) {
                const detail::Diagonal<T> d = detail::diagonalOf<T>(shape, x, y, ts);
                draw.segment(d.a, d.b, DebugKind::Slope);
            }
        }
}

/// A rope's polyline `pts` (A, bends..., B; at least two points): its segments (the inner ones
/// apart), then its bends, then its ends, each end held (`heldA`, `heldB`) or free.
template <class T>
void drawRopePolyline(std::span<const Vec2<T>> pts, bool heldA, bool heldB, BasicDebugDraw<T>& draw) {
    const std::size_t n = pts.size();
    if (n < 2) return;
    for (std::size_t k = 0; k + 1 < n; ++k)
        draw.segment(pts[k], pts[k + 1], k > 0 && k + 2 < n ? DebugKind::InnerSegment : DebugKind::Segment);
    for (std::size_t k = 1; k + 1 < n; ++k) draw.point(pts[k], DebugKind::Bend);
    draw.point(pts[0], heldA ? DebugKind::HeldEnd : DebugKind::FreeEnd);
    draw.point(pts[n - 1], heldB ? DebugKind::HeldEnd : DebugKind::FreeEnd);
}

/// One rope as drawWorld draws it; `pts` is scratch space for its points.
template <class T, class B>
void drawRopePoints(const BasicRope<T, B>& rope, std::vector<Vec2<T>>& pts, BasicDebugDraw<T>& draw) {
    rope.points(pts);
    drawRopePolyline<T>(pts, rope.endA().held(), rope.endB().held(), draw);
}

/// The world as it stands: its map's faces (drawScenery), each box's four sides, and each rope's
/// segments, bends and ends, in slot order.
template <class T, class B>
void drawWorld(const BasicWorld<T, B>& world, BasicDebugDraw<T>& draw) {
    if (world.map()) drawScenery(*world.map(), draw);
    for (const Box<T>& b : world.boxes()) {
        const Vec2<T> tr{b.hi.x, b.lo.y}, bl{b.lo.x, b.hi.y};
        draw.segment(b.lo, tr, DebugKind::BoxFace);
        draw.segment(tr, b.hi, DebugKind::BoxFace);
        draw.segment(b.hi, bl, DebugKind::BoxFace);
        draw.segment(bl, b.lo, DebugKind::BoxFace);
    }
    std::vector<Vec2<T>> pts;
    for (const auto& rope : world.ropes()) drawRopePoints(rope, pts, draw);
}

} // namespace umirope
