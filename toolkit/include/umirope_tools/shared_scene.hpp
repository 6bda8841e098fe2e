#pragma once
/// @file shared_scene.hpp
/// The shared scene of the benchmarks (bench/) and of `umirope budget`: N ropes, each hooked
/// under a one-tile ceiling, 20 tiles long, released horizontally to the right and swinging down
/// past a 2×5-tile column that they wrap around. Each rope has its own cell of a wide map, so
/// ropes never share tiles.

#include <algorithm>
#include <vector>

#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope::shared_scene {

inline constexpr int kTile = 8; // px per tile side

// Cells keep the Box2D chains from paying for each other in the broad phase even with collisions
// between them filtered.
inline constexpr int kRopeTiles = 20;                           // links in the Box2D chain
inline constexpr float kRopeLength = kRopeTiles * float(kTile); // px (160)
inline constexpr int kSharedFrames = 600;                       // 10 s at 60 Hz
inline constexpr int kCellW = 44;                               // tiles per cell, x
inline constexpr int kCellH = 24;                               // tiles per cell, y
inline constexpr int kHookTileX = 22;                           // ceiling tile in the cell
inline constexpr int kColumnX0 = 30, kColumnX1 = 31;            // column tiles (inclusive)
inline constexpr int kColumnY0 = 5, kColumnY1 = 9;

struct TileXY {
    int x = 0;
    int y = 0;
};

struct SharedLayout {
    umirope::TileMap map;
    std::vector<umirope::Vec2<float>> hooks; // px: the hook of each rope, on its ceiling's face
    std::vector<TileXY> solids;              // every solid tile (one static box each in Box2D)
};

inline int cellColumns(int n) {
    int c = 1;
    while (c * c < n) ++c;
    return c;
}

// At most maxCells cells: beyond that, ropes share cells (cell i % maxCells); they never touch.
// The retro configuration needs this: Fixed keeps every point within 16384 px of the origin.
inline constexpr int kRetroMaxCells = 40 * 40; // 14080 × 7680 px

inline SharedLayout makeSharedLayout(int n, int maxCells = 1 << 30) {
    const int cells = std::min(n, maxCells);
    const int cols = cellColumns(cells);
    const int rows = (cells + cols - 1) / cols;
    SharedLayout out{umirope::TileMap::create(cols * kCellW, rows * kCellH, kTile).value(), {}, {}};
    out.hooks.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const int cell = i % cells;
        const int ox = (cell % cols) * kCellW, oy = (cell / cols) * kCellH;
        if (i >= cells) {
            out.hooks.push_back(out.hooks[static_cast<std::size_t>(cell)]);
            continue;
        }
        auto solid = [&](int x, int y) {
            out.map.setSolid(ox + x, oy + y, true);
            out.solids.push_back({ox + x, oy + y});
        };
        solid(kHookTileX, 0);
        for (int y = kColumnY0; y <= kColumnY1; ++y)
            for (int x = kColumnX0; x <= kColumnX1; ++x) solid(x, y);
        out.hooks.push_back({float((ox + kHookTileX) * kTile + kTile / 2), float((oy + 1) * kTile)});
    }
    return out;
}

} // namespace umirope::shared_scene
