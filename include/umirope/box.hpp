#pragma once
/// @file box.hpp
/// A moving solid: a kinematic axis-aligned box whose position the game sets each frame, or
/// that moves by its own velocity each step (World::setBoxVelocity).
///
/// The box is solid like a tile: its interior (lo, hi), open, is what no rope segment and no end
/// may enter; its faces are free (a rope lies flush along them, an end rests on them). Its four
/// corners are convex corners the rope wraps around, unless scenery touches them.

#include <cstdint>
#include <span>

#include "umirope/ids.hpp"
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
    Vec2<T> position{};         ///< top-left corner, px
    Vec2<T> size{};             ///< width and height, px, each > 0 and at most kCoordinateLimit
    std::uint64_t userData = 0; ///< the game's own value (World::boxUserData): kept, saved in
                                ///< snapshots, never read by the library
    Vec2<T> velocity{};         ///< px/frame: step() moves the box by it (World::setBoxVelocity)
};

/// Why the world cut a rope: a trap, where the line or an end would have to pass through solid
/// to follow a moving box (docs/wrapping.md, "Traps"), or a tile placed on the line.
enum class CutReason : std::uint8_t {
    LineCrushed, ///< a segment the box carries (along its face) met a tile or another box
    EndCrushed,  ///< an end the box carries met a tile or another box on its way
    EndPinned,   ///< an end the box ran over could not be pushed out (a solid behind it)
    InSeam,      ///< the line or an end lies in the seam between the box and another solid
    Wound,       ///< more wraps in one box step than any real line makes (wound round and round)
    Unheld,      ///< the line would be left bent on a corner with no solid inside its turn
    TilePlaced,  ///< a tile was placed across the line or on an end (World::setTile)
};

/// A short name for a reason, for messages and JSON ("line crushed", ...).
constexpr const char* describe(CutReason r) {
    switch (r) {
    case CutReason::LineCrushed:
        return "line crushed";
    case CutReason::EndCrushed:
        return "end crushed";
    case CutReason::EndPinned:
        return "end pinned";
    case CutReason::InSeam:
        return "in a seam";
    case CutReason::Wound:
        return "wound";
    case CutReason::Unheld:
        return "unheld";
    case CutReason::TilePlaced:
        return "tile placed";
    }
    return "unknown";
}

} // namespace umirope
