#include "umirope_tools/chain.hpp"

#include <cmath>
#include <string>

#include "umirope/detail/clip.hpp"
#include "umirope/limits.hpp"

namespace umirope {

namespace {

bool finite(Vec2<float> v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// kCoordinateLimit (umirope/limits.hpp): the same bound as the stiff rope's.

bool inRange(Vec2<float> v) { return std::fabs(v.x) < kCoordinateLimit && std::fabs(v.y) < kCoordinateLimit; }

float magnitude(Vec2<float> v) { return std::sqrt(v.x * v.x + v.y * v.y); }

} // namespace

Result<Chain> Chain::create(const ChainDef& def, const TileMap* map) {
    if (!finite(def.endA)) return Error{"chain end A position is not finite"};
    if (!finite(def.endB)) return Error{"chain end B position is not finite"};
    if (!finite(def.velocityB)) return Error{"chain end B velocity is not finite"};
    if (!inRange(def.endA) || !inRange(def.endB))
        return Error{"chain end is over " + coordinateLimitText() + " px from the origin"};
    if (!std::isfinite(def.length) || !(def.length > 0.0f))
        return Error{"chain length must be a finite number of px above 0"};
    if (def.segments < 1 || def.segments > 4096)
        return Error{"chain segments " + std::to_string(def.segments) + " is out of range (1 to 4096)"};
    if (def.iterations < 1 || def.iterations > 256)
        return Error{"chain iterations " + std::to_string(def.iterations) + " is out of range (1 to 256)"};
    if (!std::isfinite(def.stiffness) || !(def.stiffness > 0.0f) || def.stiffness > 1.0f)
        return Error{"chain stiffness must be in (0, 1]"};
    if (!std::isfinite(def.friction) || def.friction < 0.0f || def.friction > 1.0f)
        return Error{"chain friction must be in [0, 1] (share of velocity kept per frame)"};

    Chain c;
    c.link_ = def.length / static_cast<float>(def.segments);
    c.stiffness_ = def.stiffness;
    c.friction_ = def.friction;
    c.iterations_ = def.iterations;
    c.particles_.resize(static_cast<std::size_t>(def.segments) + 1);
    for (int i = 0; i <= def.segments; ++i) {
        const float t = static_cast<float>(i) / static_cast<float>(def.segments);
        Particle<float>& p = c.particles_[static_cast<std::size_t>(i)];
        p.position = i == def.segments ? def.endB : def.endA + (def.endB - def.endA) * t;
        p.previous = p.position - def.velocityB * t;
        if (map && detail::insideSolid(*map, p.position))
            return Error{"chain particle " + std::to_string(i) +
                         " starts inside a solid tile; start the chain in open space"};
    }
    c.particles_.front().kind = def.lockedA ? EndKind::Hooked : EndKind::Free;
    c.particles_.back().kind = def.lockedB ? EndKind::Hooked : EndKind::Free;
    if (def.lockedA) c.particles_.front().previous = c.particles_.front().position;
    if (def.lockedB) c.particles_.back().previous = c.particles_.back().position;
    return c;
}

detail::Blocks Chain::moveParticle(std::size_t i, Vec2<float> target, const TileMap* map) {
    Particle<float>& p = particles_[i];
    if (!map) {
        p.position = target;
        return {};
    }
    const detail::ClippedMotion<float> m = detail::clipMotion(*map, p.position, target);
    if (m.legs > 0) p.position = m.legEnd[m.legs - 1];
    if (m.blockedX || m.blockedY || m.blockedDiag) ++stats_.blocks;
    return m.blocks();
}

void Chain::step(Vec2<float> gravity, const TileMap* map) {
    // The frame is split into iterations_ substeps, each a Verlet step of 1/n frame and one
    // pass over the links. Small steps leave far less stretch than n passes after one big step
    // (the stretch gravity causes falls with the square of the step), for the same cost.
    // Within the frame each particle's substep velocity is kept as its own vector and updated
    // with the (small) moves made, rather than taken as a difference of two (large) positions:
    // scaling such a difference back up by n would amplify its rounding n times and keep the
    // chain trembling.
    const float n = static_cast<float>(iterations_);
    const Vec2<float> subGravity = gravity * (1.0f / (n * n));
    const float subFriction = std::pow(friction_, 1.0f / n);
    velocity_.resize(particles_.size());
    for (std::size_t i = 0; i < particles_.size(); ++i)
        velocity_[i] = particles_[i].held() ? Vec2<float>{} : particles_[i].velocity() * (1.0f / n);
    auto move = [&](std::size_t i, Vec2<float> delta, bool integrating) {
        Particle<float>& p = particles_[i];
        const Vec2<float> from = p.position;
        const detail::Blocks b = moveParticle(i, from + delta, map);
        Vec2<float>& v = velocity_[i];
        if (integrating) {
            // A face takes the velocity into it (an inelastic hit); the slide along it stays.
            v = detail::keptVelocity(b, delta);
        } else {
            // A blocked component counts what was moved; a slope's diagonal blocks both.
            const bool diag = b.diagX != 0;
            v.x += b.x || diag ? p.position.x - from.x : delta.x;
            v.y += b.y || diag ? p.position.y - from.y : delta.y;
        }
    };
    for (int sub = 0; sub < iterations_; ++sub) {
        // Verlet: each free particle keeps its velocity (times friction) and falls.
        for (std::size_t i = 0; i < particles_.size(); ++i)
            if (!particles_[i].held()) move(i, velocity_[i] * subFriction + subGravity, true);
        // Relax each link toward its rest length, sharing the correction by inverse mass.
        for (std::size_t i = 0; i + 1 < particles_.size(); ++i) {
            const Particle<float>& p = particles_[i];
            const Particle<float>& q = particles_[i + 1];
            const float wp = p.held() ? 0.0f : p.inverseMass;
            const float wq = q.held() ? 0.0f : q.inverseMass;
            const float wsum = wp + wq;
            if (!(wsum > 0.0f)) continue;
            const Vec2<float> d = q.position - p.position;
            const float len = magnitude(d);
            if (!(len > 0.0f)) continue;
            const float error = (len - link_) * stiffness_;
            const Vec2<float> dir = d * (1.0f / len);
            if (wp > 0.0f) move(i, dir * (error * wp / wsum), false);
            if (wq > 0.0f) move(i + 1, dir * (-error * wq / wsum), false);
        }
    }
    // Back to Verlet's previous positions, with velocities per whole frame.
    for (std::size_t i = 0; i < particles_.size(); ++i)
        particles_[i].previous = particles_[i].position - velocity_[i] * n;
}

Result<Vec2<float>> Chain::driveEnd(bool last, Vec2<float> target, const TileMap* map) {
    if (!finite(target)) return Error{"drive target is not finite"};
    if (!inRange(target)) return Error{"drive target is over " + coordinateLimitText() + " px from the origin"};
    const std::size_t i = last ? particles_.size() - 1 : 0;
    Particle<float>& p = particles_[i];
    const Vec2<float> velocity = p.velocity();
    (void)moveParticle(i, target, map);
    p.previous = p.position - velocity;
    return p.position;
}

Status Chain::setVelocity(Vec2<float> v) {
    if (!finite(v)) return Error{"velocity is not finite"};
    for (auto& p : particles_) p.previous = p.position - v;
    return {};
}

float Chain::currentLength() const {
    float sum = 0.0f;
    for (std::size_t i = 0; i + 1 < particles_.size(); ++i)
        sum += magnitude(particles_[i + 1].position - particles_[i].position);
    return sum;
}

float Chain::worstLinkError() const {
    float worst = 0.0f;
    for (std::size_t i = 0; i + 1 < particles_.size(); ++i) {
        const float e = std::fabs(magnitude(particles_[i + 1].position - particles_[i].position) / link_ - 1.0f);
        if (e > worst) worst = e;
    }
    return worst;
}

void Chain::points(std::vector<Vec2<float>>& out) const {
    out.clear();
    for (const auto& p : particles_) out.push_back(p.position);
}

} // namespace umirope
