#pragma once
// The boxes' broad phase from the rope's side: whether a rope's bounding box (its ends and bends,
// as BoxMotion::bounds gives it) misses a box, tested one side at a time. The world asks it of
// every rope twice a frame beside boxes (the ropes a moving box sweeps, the ropes a box stands
// near after their step); far from every box the first side that separates answers, in a few
// comparisons instead of the whole bounding box.
//
// Only a filter: it answers "misses" only from the ends and a cached bends' box that is the
// chain's (box_motion.hpp keeps that cache); otherwise it says "not known", and the caller asks
// the exact bounds. Its "misses" is exactly !meets(box, bounds): the bounds' sides are the least
// and greatest coordinates of the same points, compared against the same stored values.

#include "umirope/box.hpp"
#include "umirope/scalar.hpp"
#include "umirope/vec2.hpp"

namespace umirope::detail {

template <class T, class B>
struct RopeBounds {
    /// True when the rope's closed bounding box, px, provably misses the closed box b: each of
    /// its points lies on the far side of one of b's sides. It reads the ends and the quick box
    /// of the bends (rope.hpp), which holds them all and may be larger: false then only means
    /// not known cheaply, and the caller asks BoxMotion::bounds.
    template <class Rope>
    static bool misses(const Rope& rope, const Box<T>& b) {
        return separated(rope.a_.position, rope.b_.position, rope.quickLo_, rope.quickHi_, b);
    }

private:
    // Whether the points a, e and the box [lo, hi] all lie past one side of b.
    static bool separated(Vec2<T> a, Vec2<T> e, Vec2<T> lo, Vec2<T> hi, const Box<T>& b) {
        return maxOf(maxOf(a.y, e.y), hi.y) < b.lo.y || b.hi.y < minOf(minOf(a.y, e.y), lo.y) ||
               maxOf(maxOf(a.x, e.x), hi.x) < b.lo.x || b.hi.x < minOf(minOf(a.x, e.x), lo.x);
    }
};

} // namespace umirope::detail
