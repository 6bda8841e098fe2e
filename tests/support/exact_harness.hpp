#pragma once
// Shared by the exact wrap tests (test_wrap_exact*.cpp) and the geometry fuzzer: maps from the
// repro files, kinematic drives checked after every motion by the exact checker, and targets
// snapped onto the hard places (grid lines, vertices, 45° diagonals, a few ulps off them).
// Everything goes through the public API; the only judge is exact_check.hpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "checkers/exact_check.hpp"
#include "umirope/fixed.hpp"
#include "umirope/path.hpp"
#include "umirope/rope.hpp"
#include "umirope/tilemap.hpp"
#include "umirope_tools/cave.hpp"

namespace umirope::testing {

/// A scalar made from a float: float itself, or Fixed rounded to 1/65536 px.
template <class T>
T fromF(float v) {
    return ScalarTraits<T>::fromFloat(v);
}
template <class T>
Vec2<T> fromF(Vec2<float> v) {
    return {fromF<T>(v.x), fromF<T>(v.y)};
}
template <class T>
float toF(T v) {
    return ScalarTraits<T>::toFloat(v);
}

/// v moved by n steps of the scalar's resolution (ulps for float, 1/65536 px for Fixed).
inline float nudge(float v, int n) {
    for (; n > 0; --n) v = std::nextafter(v, INFINITY);
    for (; n < 0; ++n) v = std::nextafter(v, -INFINITY);
    return v;
}
inline Fixed nudge(Fixed v, int n) { return Fixed::fromRaw(v.raw() + n); }

/// The first exact violation after an operation, with what was done, or "" when none.
template <class T, class B>
std::string exactProblem(const TileMap& map, const BasicRope<T, B>& rope, const std::string& what) {
    const auto v = exact::checkRope(map, rope);
    if (v.empty()) return "";
    return what + ": " + exact::describe(v) + " rope " + exact::ropeText(rope);
}

/// A locked-both-ends rope from a to b, straight; the test fails when create() refuses it.
template <class T>
Result<BasicRope<T>> straightRope(const TileMap& map, Vec2<T> a, Vec2<T> b) {
    RopeDef<T> def;
    def.endA = a;
    def.endB = b;
    def.kindA = def.kindB = EndKind::Hooked;
    def.length = ScalarTraits<T>::fromInt(1000);
    return BasicRope<T>::create(def, &map);
}

/// Drives `end` to target in steps of at most `speed` px (a straight line, the last step lands
/// on target exactly), checking the rope after every step. Returns the first problem or "".
template <class T, class B>
std::string driveChecked(BasicRope<T, B>& rope, const TileMap& map, RopeEnd end, Vec2<T> target, float speed,
                         int maxSteps = 200000) {
    for (int i = 0; i < maxSteps; ++i) {
        const Vec2<T> at = rope.end(end).position;
        const float dx = toF(target.x) - toF(at.x), dy = toF(target.y) - toF(at.y);
        const float len = std::sqrt(dx * dx + dy * dy);
        const Vec2<T> next =
            len <= speed ? target : Vec2<T>{at.x + fromF<T>(dx * (speed / len)), at.y + fromF<T>(dy * (speed / len))};
        const auto moved = rope.driveEnd(end, next, &map);
        if (!moved) return "driveEnd refused: " + moved.error().message;
        const std::string p = exactProblem(
            map, rope,
            std::string("drive ") + (end == RopeEnd::A ? "A" : "B") + " step " + std::to_string(i) + " to " +
                exact::detail::cat("(", std::to_string(toF(next.x)), ", ", std::to_string(toF(next.y)), ")"));
        if (!p.empty()) return p;
        if (next == target || moved.value() == at) return "";
    }
    return "";
}

/// What `umirope trace` does, in process: end A locked at anchor, end B from the path's first
/// point along the resampled path, the length following the motion; checked after every
/// driveEnd. Returns the first problem ("" when none); blocked (when set) tells whether end B
/// was stopped short of a target, as trace would report.
inline std::string traceChecked(const TileMap& map, Vec2<float> anchor, const std::vector<Vec2<float>>& path,
                                float speed, bool* blocked = nullptr) {
    if (blocked) *blocked = false;
    RopeDef<float> def;
    def.endA = anchor;
    def.endB = path.front();
    def.kindA = def.kindB = EndKind::Hooked;
    const float start = length(def.endB - def.endA, Metric::Magnitude);
    def.length = start > 0.0f ? start : 1.0f;
    auto made = Rope::create(def, &map);
    if (!made) return "create refused the start: " + made.error().message;
    Rope rope = std::move(made).value();
    auto frames = resamplePath(path, speed);
    if (!frames) return "resamplePath refused: " + frames.error().message;
    for (std::size_t f = 0; f < frames.value().size(); ++f) {
        for (const auto& target : frames.value()[f]) {
            const auto moved = rope.driveEnd(RopeEnd::B, target, &map);
            if (!moved) return "driveEnd refused: " + moved.error().message;
            if (blocked && !(moved.value() == target)) *blocked = true;
            const std::string p = exactProblem(map, rope, "frame " + std::to_string(f));
            if (!p.empty()) return p;
        }
        const float len = rope.currentLength();
        if (len > 0.0f) (void)rope.setLength(len);
    }
    return "";
}

// ---------------------------------------------------------------------------------------------
// Hard places: a source of choices (umirope::Random, or the fuzzer's bytes) picks maps, points
// and motions where rounding decides: grid lines, vertices, 45° diagonals through vertices, lines
// through two convex corners, the rope's own bends, and a few ulps off each.
// A Source has below(n) (an integer in [0, n)) and uniform(lo, hi) (a double in [lo, hi)).

/// A w x h map with tiles set at `density`, and `pinches` diagonal pairs (pinch points) stamped in;
/// then, with chance `slopes` (0: nothing more is drawn from src), each solid tile becomes a 45°
/// slope of a random shape, and `ramps` straight ramps of slope tiles over full ones are stamped
/// in (rising left or right, 2 to 4 tiles long).
template <class Source>
TileMap hardMap(Source& src, int w, int h, double density, int pinches, int tileSize = 8, double slopes = 0.0,
                int ramps = 0) {
    TileMap map = TileMap::create(w, h, tileSize).value();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (src.uniform(0.0, 1.0) < density) map.setSolid(x, y, true);
    for (int i = 0; i < pinches; ++i) {
        const int x = static_cast<int>(src.below(static_cast<std::uint64_t>(w > 1 ? w - 1 : 1)));
        const int y = static_cast<int>(src.below(static_cast<std::uint64_t>(h > 1 ? h - 1 : 1)));
        const bool main = src.below(2) == 0;
        map.setSolid(x, y, main);
        map.setSolid(x + 1, y + 1, main);
        map.setSolid(x + 1, y, !main);
        map.setSolid(x, y + 1, !main);
    }
    if (slopes > 0.0)
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (map.solid(x, y) && src.uniform(0.0, 1.0) < slopes)
                    map.setShape(x, y, static_cast<TileShape>(2 + src.below(4)));
    for (int i = 0; i < ramps; ++i) {
        const int n = 2 + static_cast<int>(src.below(3));
        const bool rising = src.below(2) == 0; // up to the right (◢ or ◤), else up to the left (◣, ◥)
        const bool below = src.below(2) == 0;  // a floor (◢ ◣, body below) or a ceiling (◤ ◥, above)
        const int x0 = static_cast<int>(src.below(static_cast<std::uint64_t>(w)));
        const int y0 = static_cast<int>(src.below(static_cast<std::uint64_t>(h)));
        for (int k = 0; k < n; ++k) {
            const int x = rising ? x0 + k : x0 - k, y = y0 - k;
            const TileShape face = below ? (rising ? TileShape::SlopeBR : TileShape::SlopeBL)
                                         : (rising ? TileShape::SlopeTL : TileShape::SlopeTR);
            map.setShape(x, y, face);
            map.setShape(x, below ? y + 1 : y - 1, TileShape::Full); // the ramp's body under (over) it
        }
    }
    return map;
}

/// The convex corners of the map, px (TileMap's own, slopes' tips included: these pick targets,
/// they judge nothing).
inline std::vector<Vec2<float>> convexCorners(const TileMap& map) {
    std::vector<Vec2<float>> out;
    const float ts = static_cast<float>(map.tileSize());
    for (int vy = 0; vy <= map.height(); ++vy)
        for (int vx = 0; vx <= map.width(); ++vx)
            if (map.isConvexCorner(vx, vy)) out.push_back({static_cast<float>(vx) * ts, static_cast<float>(vy) * ts});
    return out;
}

/// True when the closed point p is free (exact): not inside the solid region.
inline bool freePoint(const TileMap& map, Vec2<float> p) { return exact::checkPolylineF(map, {p, p}, {}).empty(); }
/// True when the segment a-b stays out of the solid region (exact).
inline bool freeSegment(const TileMap& map, Vec2<float> a, Vec2<float> b) {
    return exact::checkPolylineF(map, {a, b}, {}).empty();
}

/// Moves each coordinate by -3..3 ulps, half of the time.
template <class Source>
Vec2<float> maybeNudge(Source& src, Vec2<float> p) {
    if (src.below(2) == 0) return p;
    return {nudge(p.x, static_cast<int>(src.below(7)) - 3), nudge(p.y, static_cast<int>(src.below(7)) - 3)};
}

/// A hard target for an end now at `at` whose neighbouring point is `pivot` (px). With focus in
/// [0, 7], half of the targets are of that kind (the cases below).
template <class Source>
Vec2<float> hardTarget(Source& src, const TileMap& map, const std::vector<Vec2<float>>& corners, Vec2<float> at,
                       Vec2<float> pivot, int focus = -1) {
    const float ts = static_cast<float>(map.tileSize());
    const float span = ts * static_cast<float>(std::max(map.width(), map.height()));
    auto vertex = [&]() -> Vec2<float> {
        if (!corners.empty() && src.below(4) != 0) return corners[src.below(corners.size())];
        return {ts * static_cast<float>(src.below(static_cast<std::uint64_t>(map.width() + 1))),
                ts * static_cast<float>(src.below(static_cast<std::uint64_t>(map.height() + 1)))};
    };
    const float reach = static_cast<float>(src.uniform(-1.5, 1.5)) * ts * static_cast<float>(1 + src.below(4));
    Vec2<float> t{};
    const int kind = focus >= 0 && src.below(2) == 0 ? focus : static_cast<int>(src.below(8));
    switch (kind) {
    case 0:
        t = vertex();
        break; // onto a vertex
    case 1: {  // along a grid line through a vertex (sliding along faces)
        const Vec2<float> v = vertex();
        t = src.below(2) ? Vec2<float>{v.x + reach, v.y} : Vec2<float>{v.x, v.y + reach};
        break;
    }
    case 2: { // along a 45° diagonal through a vertex
        const Vec2<float> v = vertex();
        t = {v.x + reach, v.y + (src.below(2) ? reach : -reach)};
        break;
    }
    case 3: { // on the line through two convex corners, or through the pivot and a corner
        const Vec2<float> c1 = src.below(3) == 0 ? pivot : vertex(), c2 = vertex();
        const float u = static_cast<float>(src.uniform(-1.0, 2.0));
        t = {c1.x + (c2.x - c1.x) * u, c1.y + (c2.y - c1.y) * u};
        break;
    }
    case 4: { // through the neighbouring point (a bend) and past it
        const float u = src.below(3) == 0 ? 1.0f : static_cast<float>(src.uniform(0.5, 3.0));
        t = {at.x + (pivot.x - at.x) * u, at.y + (pivot.y - at.y) * u};
        break;
    }
    case 5: { // along the axis the end is on (sliding on its own face or line)
        t = src.below(2) ? Vec2<float>{at.x + reach, at.y} : Vec2<float>{at.x, at.y + reach};
        break;
    }
    case 6: { // along the 45° diagonal through the end
        t = {at.x + reach, at.y + (src.below(2) ? reach : -reach)};
        break;
    }
    default: // anywhere on (or just off) the map
        t = {static_cast<float>(src.uniform(-ts, span + ts)), static_cast<float>(src.uniform(-ts, span + ts))};
        break;
    }
    return maybeNudge(src, t);
}

/// A speed in [0.01, 100000] px/frame, spread evenly in log scale.
template <class Source>
float hardSpeed(Source& src) {
    return static_cast<float>(std::exp(src.uniform(std::log(0.01), std::log(100000.0))));
}

#ifdef UMIROPE_SOURCE_DIR
/// The map in file `name` of tests/data/repro (8 px tiles).
inline TileMap reproMap(const std::string& name) {
    auto m = TileMap::loadAscii(std::string(UMIROPE_SOURCE_DIR) + "/tests/data/repro/" + name, 8);
    if (!m) return TileMap::create(1, 1).value();
    return std::move(m).value();
}
inline std::vector<Vec2<float>> reproPath(const std::string& name) {
    auto p = loadPath(std::string(UMIROPE_SOURCE_DIR) + "/tests/data/repro/" + name);
    if (!p) return {};
    return std::move(p).value();
}
#endif

} // namespace umirope::testing
