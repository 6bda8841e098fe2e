#pragma once
/// @file spring.hpp
/// The seed author's first rope: one big spring from end A to end B, with no wrapping. The ends
/// are Verlet particles that collide with tiles, but the spring itself is a straight line that
/// passes through scenery. It is here to be compared with the stiff wrapping rope.

#include "umirope/particle.hpp"
#include "umirope/result.hpp"
#include "umirope/rope.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope {

/// Everything needed to make a spring. Plain data with defaults; validated by Spring::create.
struct SpringDef {
    Vec2<float> endA{};      ///< px, start of end A
    Vec2<float> endB{};      ///< px, start of end B
    Vec2<float> velocityA{}; ///< px/frame, initial velocity of end A
    Vec2<float> velocityB{}; ///< px/frame, initial velocity of end B
    float restLength = 0.0f; ///< px, length at which the spring pulls with no force; > 0
    float stiffness = 0.08f; ///< px/frame² of acceleration per px of stretch (Hooke's k/m), in
                             ///< (0, 1]; above 1 the explicit Verlet step would blow up
    float damping = 0.05f;   ///< share of the ends' relative speed along the spring removed
                             ///< per frame, in [0, 1]
    float friction = 1.0f;   ///< velocity kept per frame, in [0, 1]
    bool pushes = false;     ///< false: slack when shorter than restLength (a rope);
                             ///< true: pushes back when compressed (a spring both ways)
    bool lockedA = true;     ///< end A never moves unless driven (the hook)
    bool lockedB = false;    ///< end B never moves unless driven
};

/// Two Verlet ends joined by a Hooke spring (float, px, frames at 60 Hz).
class Spring {
public:
    /// Makes a spring from def. Refuses non-finite values, restLength <= 0, stiffness, damping or
    /// friction out of range, and (with a map) an end inside a solid tile.
    static Result<Spring> create(const SpringDef& def, const TileMap* map = nullptr);

    /// One frame: each free end gets gravity (px/frame²) plus the spring's pull, then moves by a
    /// Verlet step swept through map (stopping at solid faces) when map is set.
    void step(Vec2<float> gravity, const TileMap* map);

    /// Moves an end to target as a continuous motion through map, ignoring its lock; its Verlet
    /// velocity is kept. Returns where it stopped, px. Refuses a non-finite target.
    Result<Vec2<float>> driveEnd(RopeEnd end, Vec2<float> target, const TileMap* map);

    const Particle<float>& end(RopeEnd e) const { return e == RopeEnd::A ? a_ : b_; }
    const Particle<float>& endA() const { return a_; }
    const Particle<float>& endB() const { return b_; }
    float restLength() const { return rest_; } ///< px
    float stiffness() const { return stiffness_; }
    /// Distance between the ends now, px.
    float currentLength() const;
    /// The spring's acceleration on end B now, px/frame² (end A gets the opposite when both are
    /// free and of equal mass).
    Vec2<float> pullOnB() const;

private:
    Spring() = default;
    Particle<float> a_{};
    Particle<float> b_{};
    float rest_ = 0.0f;
    float stiffness_ = 0.08f;
    float damping_ = 0.05f;
    float friction_ = 1.0f;
    bool pushes_ = false;
};

} // namespace umirope
