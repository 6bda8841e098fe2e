#pragma once
/// @file box.hpp
/// A moving solid: a kinematic axis-aligned box whose position the game sets each frame.
///
/// The box is solid like a tile: its interior (lo, hi), open, is what no rope segment and no end
/// may enter; its faces are free (a rope lies flush along them, an end rests on them). Its four
/// corners are convex corners the rope wraps around, unless scenery touches them.

#include <cstdint>
#include <span>

#include "umirope/vec2.hpp"

namespace umirope {

/// A box's extent, px: the open interior lo < p < hi on both axes (lo strictly below hi).
template <class T>
struct Box {
    Vec2<T> lo{}; ///< top-left corner, px
    Vec2<T> hi{}; ///< bottom-right corner, px
    friend bool operator==(const Box&, const Box&) = default;
};

/// What a game gives to make a moving box.
template <class T>
struct BoxDef {
    Vec2<T> position{}; ///< top-left corner, px
    Vec2<T> size{};     ///< width and height, px, each > 0 and at most kCoordinateLimit
};

/// Names a moving box of one world. The default id names no box.
struct BoxId {
    std::uint32_t index = 0;      ///< slot in the world
    std::uint32_t generation = 0; ///< the slot's use; 0 never names a box
    std::uint32_t world = 0;      ///< tag of the world that made it
    friend bool operator==(BoxId, BoxId) = default;
};

} // namespace umirope
