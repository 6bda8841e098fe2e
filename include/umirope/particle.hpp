#pragma once
/// @file particle.hpp
/// A rope end: a Verlet particle, as in the seed's cParticle::Step().

#include "umirope/vec2.hpp"

namespace umirope {

/// A Verlet point. Its velocity is implicit: position − previous, px/frame.
template <class T>
struct Particle {
    Vec2<T> position{};  ///< px, now
    Vec2<T> previous{};  ///< px, one frame ago
    T inverseMass{1};    ///< 1/mass; shares the rope's correction between two free ends
    bool locked = false; ///< a locked particle never moves: not by step(), not by the rope

    /// Velocity carried into the next frame, px/frame.
    Vec2<T> velocity() const { return position - previous; }

    /// Where one Verlet step would take the particle, px: position + (position − previous) ×
    /// friction + gravity. friction is per frame (1 keeps all velocity, the seed's hack uses
    /// a little less); gravity in px/frame². A locked particle stays where it is.
    Vec2<T> predicted(T friction, Vec2<T> gravity) const {
        if (locked) return position;
        // x·1 == x in every scalar: a frictionless end skips the two multiplications.
        if (friction == T{1}) return position + velocity() + gravity;
        return position + velocity() * friction + gravity;
    }

    /// One Verlet step with no collision (the seed's cParticle::Step()).
    void step(T friction, Vec2<T> gravity) {
        const Vec2<T> next = predicted(friction, gravity);
        previous = position;
        position = next;
    }
};

} // namespace umirope
