#include "umirope/raycast.hpp"

#include <cmath>

#include "umirope/detail/collide.hpp"
#include "umirope/detail/predicates.hpp"

namespace umirope {

MapHit firstSolidHit(const TileMap& map, Vec2<float> from, Vec2<float> to) {
    const detail::Entry<float> e = detail::firstSolidEntry(map, from, to);
    if (!e.hit) return {};
    return MapHit{true, static_cast<int>(e.cx), static_cast<int>(e.cy), e.stop};
}

std::vector<Vec2<float>> gridVerticesOn(const TileMap& map, Vec2<float> a, Vec2<float> b) {
    std::vector<Vec2<float>> out;
    if (a == b) return out;
    // Walk the grid lines across the segment's longer extent; on each, the one vertex that can
    // lie on the segment is the nearest to the crossing, then tested exactly.
    const double ts = map.tileSize();
    const bool alongX = std::fabs(double{b.x} - a.x) >= std::fabs(double{b.y} - a.y);
    const double u0 = alongX ? a.x : a.y, u1 = alongX ? b.x : b.y;
    const double v0 = alongX ? a.y : a.x, v1 = alongX ? b.y : b.x;
    const double step = u1 > u0 ? 1.0 : -1.0;
    const double first = step > 0 ? std::floor(u0 / ts) + 1.0 : std::ceil(u0 / ts) - 1.0;
    for (double k = first; step > 0 ? k * ts < u1 : k * ts > u1; k += step) {
        const double u = k * ts;
        const double v = std::round((v0 + (v1 - v0) * (u - u0) / (u1 - u0)) / ts) * ts;
        const Vec2<float> c = alongX ? Vec2<float>{float(u), float(v)} : Vec2<float>{float(v), float(u)};
        if (detail::orientSign(a, b, c) == 0 && !(c == a) && !(c == b)) out.push_back(c);
    }
    return out;
}

} // namespace umirope
