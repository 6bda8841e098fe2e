#pragma once
/// @file pull.hpp
/// The line's pull at one end, for a game that moves that end with its own physics (a player on
/// the line): where the end's segment runs, how far the line is stretched, and the elastic
/// line's pull for a spring, as Box2D's GetReactionForce gives a joint's (docs/gameplay.md,
/// "Rope tension").

#include <type_traits>

#include "umirope/metric.hpp"
#include "umirope/result.hpp"
#include "umirope/rope.hpp"
#include "umirope/scalar.hpp"
#include "umirope/vec2.hpp"

namespace umirope {

/// What the line does at one end this frame.
template <class T>
struct RopePull {
    Vec2<T> pivot{};     ///< px: the point the end's segment runs to (its bend, else the other end)
    Vec2<T> direction{}; ///< from the end toward the pivot, of length 1 (Magnitude); zero when the
                         ///< end lies within pullMinDistance of the pivot (no direction to pull in)
    T stretch{};         ///< px: currentLength() − length(); over 0 stretched, at most 0 slack
    Vec2<T> pull{};      ///< px/frame²: spring · stretch along direction when stretched, else zero
};

/// The least distance from an end to its pivot, px, that has a direction: under it the segment's
/// own coordinates are mostly rounding (1e-6 px is the game's own bound, kept so that its line
/// pulls as before; in Q16.16, 1/1024 px is 64 of its steps).
template <class T>
constexpr T pullMinDistance() {
    if constexpr (std::is_floating_point_v<T>)
        return T(1.0e-6f);
    else
        return ScalarTraits<T>::fromFloat(1.0f / 1024.0f);
}

/// The pull at `end` of the rope, for an elastic line whose spring gives `spring` px/frame² of
/// pull per px of stretch. Refuses an end that is not A or B, and a spring that is not finite or
/// under 0. The direction is d / |d|, d the end's segment (each component divided: a Q16.16
/// reciprocal would lose its last bits).
template <class T, class B>
[[nodiscard]] Result<RopePull<T>> pullAt(const BasicRope<T, B>& rope, RopeEnd end, T spring) {
    using S = ScalarTraits<T>;
    if (!isRopeEnd(end)) return Error{"pull: the end is not A or B"};
    if (!S::isFinite(spring) || spring < S::fromInt(0)) return Error{"pull: the spring must be finite and at least 0"};
    const bool a = end == RopeEnd::A;
    const Vec2<T> from = rope.end(end).position;
    RopePull<T> p;
    if (rope.bends().empty())
        p.pivot = rope.end(a ? RopeEnd::B : RopeEnd::A).position;
    else
        p.pivot = a ? rope.bends().front().point : rope.bends().back().point;
    p.stretch = rope.currentLength() - rope.length();
    const Vec2<T> d = p.pivot - from;
    const T len = length(d, Metric::Magnitude);
    if (!(pullMinDistance<T>() < len)) return p;
    p.direction = {S::divide(d.x, len), S::divide(d.y, len)};
    if (S::fromInt(0) < p.stretch) p.pull = p.direction * (spring * p.stretch);
    return p;
}

} // namespace umirope
