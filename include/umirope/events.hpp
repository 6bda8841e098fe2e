#pragma once
/// @file events.hpp
/// What the world did to its ropes, as a game reads it after a step (World::events()): wraps
/// and unwraps with their corner, cuts with their reason, ends stopped by a face, and ends a box
/// carried or pushed, each with its cause.

#include <cstdint>
#include <vector>

#include "umirope/box.hpp"
#include "umirope/ids.hpp"
#include "umirope/particle.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope {

/// What the face that stopped an end belongs to.
enum class DriveHit : std::uint8_t {
    None, ///< nothing stopped it: it reached the target
    Tile, ///< a tile's face (tileX, tileY, shape)
    Box,  ///< a moving box's face (box)
};

/// What happened.
enum class EventKind : std::uint8_t {
    Wrapped,    ///< the line bent round a corner (point): a bend was pushed
    Unwrapped,  ///< the line let go of a corner (point): a bend was popped
    Cut,        ///< the rope was cut (reason, point, box) and destroyed: its id is refused now
    EndBlocked, ///< a face stopped or turned an end's motion (point: where the end stopped;
                ///< normal, and hit with its tile or box)
    EndCarried, ///< a box carried an end on its face (point: where the end is now; box)
    EndPushed,  ///< a box ran into an end and pushed it out (point: where the end is now; box)
};

/// What made it happen.
enum class EventCause : std::uint8_t {
    EndMove,  ///< an end's own motion: its step, the solver, driveEnd, a belt carrying it
    Box,      ///< a moving box's step (or destroyBox letting go of its corners)
    TileEdit, ///< a tile of the world's map changed (World::setTile)
};

/// One thing that happened to one rope. Fields a kind does not use keep their defaults.
template <class T>
struct RopeEvent {
    EventKind kind = EventKind::Wrapped;
    EventCause cause = EventCause::EndMove;
    RopeId rope{};
    RopeEnd end = RopeEnd::A;             ///< the end whose motion it was; for a box's or a tile edit's wrap
                                          ///< or unwrap, the end nearer the corner along the line
    Vec2<T> point{};                      ///< px: the corner, where the end is, or where the cut is
    Vec2<T> normal{};                     ///< EndBlocked: the face's outward unit normal (DriveReport's)
    DriveHit hit = DriveHit::None;        ///< EndBlocked: whose face it was
    int tileX = -1;                       ///< EndBlocked on a tile: its cell
    int tileY = -1;                       ///< EndBlocked on a tile: its cell
    TileShape shape = TileShape::Empty;   ///< EndBlocked on a tile: its shape
    BoxId box{};                          ///< the box (EndBlocked on one, EndCarried, EndPushed, a Cut by one)
    CutReason reason = CutReason::Unheld; ///< Cut: why
};

/// "wrapped", "unwrapped", "cut", "end blocked", "end carried", "end pushed".
constexpr const char* describe(EventKind k) {
    switch (k) {
    case EventKind::Wrapped:
        return "wrapped";
    case EventKind::Unwrapped:
        return "unwrapped";
    case EventKind::Cut:
        return "cut";
    case EventKind::EndBlocked:
        return "end blocked";
    case EventKind::EndCarried:
        return "end carried";
    case EventKind::EndPushed:
        return "end pushed";
    }
    return "unknown";
}

/// "end move", "box", "tile edit".
constexpr const char* describe(EventCause c) {
    switch (c) {
    case EventCause::EndMove:
        return "end move";
    case EventCause::Box:
        return "box";
    case EventCause::TileEdit:
        return "tile edit";
    }
    return "unknown";
}

namespace detail {
/// Where a rope writes its events while the world works on it (the world sets the rope, the cause
/// and itself as the rope's log, and takes the log away after). A box is named by its index in
/// the world's boxes until the world gives it its id (boxPending).
template <class T>
struct EventLog {
    std::vector<RopeEvent<T>> events;
    RopeId rope{};
    EventCause cause = EventCause::EndMove;
    std::size_t firstPending = 0; ///< events before this one name their boxes by id
    void add(RopeEvent<T> e) {
        e.rope = rope;
        e.cause = cause;
        events.push_back(e);
    }
    /// A box named by its index among the world's boxes: a world tag of 0 marks it.
    static BoxId boxAt(std::size_t index) { return BoxId{static_cast<std::uint32_t>(index), 0, 0}; }
};
} // namespace detail

} // namespace umirope
