#pragma once
/// @file particle.hpp
/// A rope end: a Verlet particle, as in the seed's cParticle::Step().

#include <cstdint>

#include "umirope/vec2.hpp"

namespace umirope {

/// Names one end of a rope. A is the front of the bend deque, B the back.
enum class RopeEnd : std::uint8_t { A, B };

/// True for A and B: a RopeEnd made from any other number names no end, and every call taking an
/// end refuses it.
constexpr bool isRopeEnd(RopeEnd e) { return e == RopeEnd::A || e == RopeEnd::B; }

/// What moves a rope end. The solver moves Free ends only; the other two are held.
enum class EndKind : std::uint8_t {
    Free,   ///< moves under gravity and the rope, colliding; a moving box carries it only while
            ///< it rests on the box's top face, and pushes it out when it runs into it
    Hooked, ///< fixed to the scenery (a lure in a wall): never moves by itself or by the rope; the
            ///< box whose face it is on carries it (any face), and a belt under it carries it
    Driven, ///< moved only by the game (World::driveEnd: a player's hand). Neither boxes nor belts
            ///< carry it; a box that runs into it pushes it out of its way
};

/// True for the three kinds: an EndKind made from any other number is refused where it is given.
constexpr bool isEndKind(EndKind k) { return k == EndKind::Free || k == EndKind::Hooked || k == EndKind::Driven; }

/// A Verlet point. Its velocity is implicit: position − previous, px/frame.
template <class T>
struct Particle {
    Vec2<T> position{};           ///< px, now
    Vec2<T> previous{};           ///< px, one frame ago
    T inverseMass{1};             ///< 1/mass; shares the rope's correction between two free ends
    EndKind kind = EndKind::Free; ///< what moves it (a Free particle alone moves in step())

    /// Hooked or driven: step() and the rope's length constraint leave it where it is.
    bool held() const { return kind != EndKind::Free; }

    /// Velocity carried into the next frame, px/frame.
    Vec2<T> velocity() const { return position - previous; }

    /// Where one Verlet step would take the particle, px: position + (position − previous) ×
    /// friction + gravity. friction is per frame (1 keeps all velocity, the seed's hack uses
    /// a little less); gravity in px/frame². A held particle stays where it is.
    Vec2<T> predicted(T friction, Vec2<T> gravity) const {
        if (held()) return position;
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
