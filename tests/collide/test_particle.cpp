// Particle: the seed's Verlet step (cParticle::Step()), checked value by value.

#include <gtest/gtest.h>

#include "umirope/particle.hpp"

using namespace umirope;

namespace {

Particle<float> movingParticle() {
    Particle<float> p;
    p.position = {10.0f, 20.0f};
    p.previous = {7.0f, 21.5f}; // velocity (3, -1.5) px/frame
    return p;
}

} // namespace

TEST(Particle, VelocityIsPositionMinusPrevious) {
    const Particle<float> p = movingParticle();
    EXPECT_EQ(p.velocity(), (Vec2<float>{3.0f, -1.5f}));
}

TEST(Particle, StepScalesVelocityByFrictionThenAddsGravity) {
    Particle<float> p = movingParticle();
    const float friction = 0.5f;
    const Vec2<float> gravity{0.0f, 0.25f};
    p.step(friction, gravity);
    // velocity (3, -1.5) × 0.5 = (1.5, -0.75), plus gravity (0, 0.25): moves by (1.5, -0.5).
    EXPECT_EQ(p.position, (Vec2<float>{11.5f, 19.5f}));
    EXPECT_EQ(p.previous, (Vec2<float>{10.0f, 20.0f}));
    EXPECT_EQ(p.velocity(), (Vec2<float>{1.5f, -0.5f}));
}

TEST(Particle, GravityIsNotScaledByFriction) {
    // From rest, one step moves by exactly gravity whatever the friction: friction only scales
    // the velocity carried over, gravity is added after it.
    for (float friction : {0.0f, 0.2f, 0.98f, 1.0f}) {
        Particle<float> p;
        p.position = p.previous = {5.0f, 5.0f};
        p.step(friction, Vec2<float>{0.5f, 0.25f});
        EXPECT_EQ(p.position, (Vec2<float>{5.5f, 5.25f})) << "friction " << friction;
    }
}

TEST(Particle, FreeFallMatchesVerletClosedForm) {
    // With friction 1 and gravity g from rest, Verlet gives y_n = y_0 + g·n(n+1)/2 exactly
    // (velocity after n steps n·g). Values are chosen so float arithmetic is exact.
    Particle<float> p;
    p.position = p.previous = {0.0f, 0.0f};
    const float g = 0.25f;
    for (int n = 1; n <= 100; ++n) {
        p.step(1.0f, Vec2<float>{0.0f, g});
        EXPECT_EQ(p.position.y, g * static_cast<float>(n * (n + 1) / 2)) << "step " << n;
        EXPECT_EQ(p.velocity().y, g * static_cast<float>(n)) << "step " << n;
    }
}

TEST(Particle, FrictionZeroKeepsNoVelocity) {
    Particle<float> p = movingParticle();
    p.step(0.0f, Vec2<float>{0.0f, 0.0f});
    EXPECT_EQ(p.position, (Vec2<float>{10.0f, 20.0f}));
    EXPECT_EQ(p.velocity(), (Vec2<float>{0.0f, 0.0f}));
}

TEST(Particle, LockedNeverMoves) {
    Particle<float> p = movingParticle();
    p.kind = EndKind::Hooked;
    const Vec2<float> start = p.position;
    EXPECT_EQ(p.predicted(1.0f, Vec2<float>{0.0f, 0.28125f}), start);
    for (int i = 0; i < 1000; ++i) p.step(1.0f, Vec2<float>{3.0f, 0.28125f});
    EXPECT_EQ(p.position, start);
    // The stored velocity of a locked point is spent: after one step it is at rest.
    EXPECT_EQ(p.velocity(), (Vec2<float>{0.0f, 0.0f}));
}

TEST(Particle, PredictedDoesNotChangeTheParticle) {
    const Particle<float> p = movingParticle();
    Particle<float> q = p;
    const Vec2<float> next = q.predicted(0.9f, Vec2<float>{0.0f, 0.25f});
    EXPECT_EQ(q.position, p.position);
    EXPECT_EQ(q.previous, p.previous);
    q.step(0.9f, Vec2<float>{0.0f, 0.25f});
    EXPECT_EQ(q.position, next);
}
