#pragma once
// The box step's working values the world keeps between calls (its scratch polylines and the
// trap a failed step reports): plain data; boxes.hpp and box_motion.hpp hold the algorithms.

#include "umirope/box.hpp"
#include "umirope/vec2.hpp"

namespace umirope::detail {

/// A point of the working polyline: an end (index 0 or last) or a bend with the turn it stores
/// (orientSign(previous, point, next), as Bend::side).
template <class T>
struct PolyNode {
    Vec2<T> p{};
    int side = 0;
    bool onBox = false; ///< moves with the box being stepped (a bend on its corner, an end it carries)
};

/// Why a box step failed, for the cut it makes.
template <class T>
struct Trap {
    CutReason reason = CutReason::Unheld;
    Vec2<T> point{}; ///< where, px
};

} // namespace umirope::detail
