#pragma once
/// @file drive.hpp
/// What World::driveEnd reports: where the end stopped, whether a face stopped it, that face's
/// normal, and what the face belongs to (a tile and its shape, or a moving box).

#include <cstdint>

#include "umirope/box.hpp"
#include "umirope/events.hpp"
#include "umirope/scalar.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope {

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

} // namespace umirope
