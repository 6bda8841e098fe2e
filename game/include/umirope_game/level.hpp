#pragma once
/// @file level.hpp
/// A level: the tile map plus the objects placed in it (player start, goal door, moving
/// platforms with their paths, stalks), loaded from Tiled JSON (.tmj) or an ASCII fallback (.txt).
///
/// Sections: Rect · PlatformDef · StalkDef · Level · loading.

#include <string>
#include <string_view>
#include <vector>

#include "umirope/result.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope::game {

/// An axis-aligned rectangle, px: [x, x + w) × [y, y + h).
struct Rect {
    float x = 0.0f; ///< px, left
    float y = 0.0f; ///< px, top
    float w = 0.0f; ///< px, width
    float h = 0.0f; ///< px, height
    float right() const { return x + w; }  ///< px
    float bottom() const { return y + h; } ///< px
    /// True when the open interiors overlap (touching edges do not count).
    bool overlaps(const Rect& o) const { return x < o.right() && o.x < right() && y < o.bottom() && o.y < bottom(); }
};

/// A solid box that travels along a path; the lure can hook it and the player can stand on it.
struct PlatformDef {
    Vec2<float> size{16.0f, 8.0f};   ///< px, width × height
    std::vector<Vec2<float>> path;   ///< px, top-left corner at each waypoint (at least one)
    float speed = 0.5f;              ///< px/frame along the path
    bool loop = false;               ///< true: after the last waypoint go back to the first;
                                     ///< false: travel back and forth (ping-pong)
};

/// A decorative stalk (grass blade, sign post): a chain of short Verlet springs standing up from
/// its base.
struct StalkDef {
    Vec2<float> base{};          ///< px, where it is anchored in the ground (the chain grows up)
    int segments = 4;            ///< links in the chain, 1 to 32
    float segmentLength = 4.0f;  ///< px per link
    float stiffness = 0.08f;     ///< share of the offset from the rest pose removed per frame, (0, 1]
};

/// Everything placed in a level.
struct Level {
    std::string name;                  ///< the file it came from, for messages
    TileMap map;                       ///< the scenery
    Vec2<float> start{};               ///< px, the player's feet (bottom centre of the box)
    Rect goal{};                       ///< px, the door: touching it finishes the level
    std::vector<PlatformDef> platforms; ///< moving platforms
    std::vector<StalkDef> stalks;      ///< decorative stalks
    std::vector<Vec2<int>> decorations; ///< cells (tile coordinates) holding a decoration tile: drawn,
                                        ///< never solid (ASCII '~', a Tiled tile whose `solid` is false)
};

/// Parses a Tiled JSON map (orthogonal, square tiles, CSV or uncompressed base64 tile data,
/// embedded tilesets). sourceName names the input in error messages.
///  * Tile layer: the first "tilelayer" (or the one named "solid" if there are several). Tiles
///    whose tileset tile has a bool property `solid` are solid when it is true; if no tile of any
///    tileset has that property, every non-zero tile is solid.
///  * Object layer(s): objects by type (or Tiled 1.9's class, or else their name):
///    `start` (point or box: the feet at its bottom centre), `goal` (a box),
///    `platform` (a box; int/object property `path` naming a polyline object whose points are
///    the box's top-left waypoints; float `speed` px/frame; bool `loop`),
///    `stalk` (a point: its base; int `segments`, float `segmentLength` px, float `stiffness`).
Result<Level> parseTiledLevel(std::string_view json, std::string_view sourceName = "<tiled>");

/// Parses the ASCII fallback. Map rows: '#' solid, '.' or ' ' empty, '~' decoration (not solid), 'S' player start (feet at
/// the bottom centre of the cell), 'G' goal door (the bounding box of all G cells), 'P' a moving
/// platform (each horizontal run of P is one platform, one tile tall, numbered in reading order
/// from 0), 'Y' a stalk rooted at the bottom of the cell. Lines starting with ';' are comments.
/// Lines starting with '@' follow the map:
///   `@path N x,y x,y ... [speed S] [loop]`  waypoints of platform N's top-left, in tiles.
///   `@tile T`                               tile size in px (default 8; before or after the map).
Result<Level> parseAsciiLevel(std::string_view text, std::string_view sourceName = "<ascii>");

/// Loads a level file: .tmj or .json as Tiled, anything else as ASCII.
Result<Level> loadLevel(const std::string& path);

} // namespace umirope::game
