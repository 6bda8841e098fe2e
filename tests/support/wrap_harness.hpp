#pragma once
// Shared by the wrap tests: random free points, kinematic drives, and the invariant checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "umirope/rope.hpp"
#include "umirope_tools/cave.hpp"
#include "umirope_tools/check.hpp"

namespace umirope::testing {

inline Vec2<double> toD(Vec2<float> v) { return {v.x, v.y}; }

// A random point in open space (no solid tile within `clearance` px).
inline Vec2<float> randomFreePoint(const TileMap& map, Random& rng, double clearance = 0.5) {
    for (int tries = 0; tries < 100000; ++tries) {
        const Vec2<float> p{static_cast<float>(rng.uniform(0, map.width() * map.tileSize())),
                            static_cast<float>(rng.uniform(0, map.height() * map.tileSize()))};
        bool ok = true;
        for (double dx : {-clearance, 0.0, clearance})
            for (double dy : {-clearance, 0.0, clearance})
                if (pointInSolid(map, {p.x + dx, p.y + dy}, 0.0)) ok = false;
        if (ok) return p;
    }
    return {0, 0};
}

// Violations of the checker, as one string for a test failure message ("" when none).
template <class R>
std::string violations(const TileMap& map, const R& rope) {
    std::string out;
    for (const auto& v : checkRope(map, rope)) {
        out += '[';
        out += std::to_string(v.invariant);
        out += "] ";
        out += v.what;
        out += "; ";
    }
    return out;
}

template <class R>
std::vector<Vec2<float>> bendPoints(const R& rope) {
    std::vector<Vec2<float>> out;
    for (std::size_t i = 0; i < rope.bends().size(); ++i) out.push_back(rope.bends()[i].point);
    return out;
}

// Prints a rope and its neighbourhood for a failing test.
template <class R>
void dumpRope(const TileMap& map, const R& rope) {
    std::vector<Vec2<float>> pts;
    rope.points(pts);
    std::fprintf(stderr, "rope:");
    for (auto p : pts) std::fprintf(stderr, " (%.9g, %.9g)", p.x, p.y);
    std::fprintf(stderr, "\nsides:");
    for (std::size_t i = 0; i < rope.bends().size(); ++i) std::fprintf(stderr, " %d", rope.bends()[i].side);
    std::fprintf(stderr, "\n");
    float minx = 1e9f, miny = 1e9f, maxx = -1e9f, maxy = -1e9f;
    for (auto p : pts) {
        minx = std::min(minx, p.x);
        miny = std::min(miny, p.y);
        maxx = std::max(maxx, p.x);
        maxy = std::max(maxy, p.y);
    }
    const int ts = map.tileSize();
    for (int y = static_cast<int>(miny) / ts - 1; y <= static_cast<int>(maxy) / ts + 1; ++y) {
        std::fprintf(stderr, "%3d ", y);
        for (int x = static_cast<int>(minx) / ts - 1; x <= static_cast<int>(maxx) / ts + 1; ++x)
            std::fputc(map.solid(x, y) ? '#' : '.', stderr);
        std::fputc('\n', stderr);
    }
    std::fprintf(stderr, "(x from tile %d)\n", static_cast<int>(minx) / ts - 1);
}

} // namespace umirope::testing
