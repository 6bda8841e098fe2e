#include "umirope_tools/spring.hpp"

#include <cmath>

#include "umirope/detail/clip.hpp"
#include "umirope/limits.hpp"

namespace umirope {

namespace {

bool finite(Vec2<float> v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// kCoordinateLimit (umirope/limits.hpp): the same bound as the stiff rope's.

bool inRange(Vec2<float> v) { return std::fabs(v.x) < kCoordinateLimit && std::fabs(v.y) < kCoordinateLimit; }

// Moves p to target through map (sliding on faces); returns the velocity to keep, the blocked
// components removed (a diagonal face takes only the part into it).
Vec2<float> sweep(Particle<float>& p, Vec2<float> target, const TileMap* map) {
    const Vec2<float> velocity = target - p.position;
    if (!map) {
        p.position = target;
        return velocity;
    }
    const detail::ClippedMotion<float> m = detail::clipMotion(*map, p.position, target);
    if (m.legs > 0) p.position = m.legEnd[m.legs - 1];
    return detail::keptVelocity(m.blocks(), velocity);
}

} // namespace

Result<Spring> Spring::create(const SpringDef& def, const TileMap* map) {
    if (!finite(def.endA)) return Error{"spring end A position is not finite"};
    if (!finite(def.endB)) return Error{"spring end B position is not finite"};
    if (!finite(def.velocityA)) return Error{"spring end A velocity is not finite"};
    if (!finite(def.velocityB)) return Error{"spring end B velocity is not finite"};
    if (!inRange(def.endA) || !inRange(def.endB))
        return Error{"spring end is over " + coordinateLimitText() + " px from the origin"};
    if (!std::isfinite(def.restLength) || !(def.restLength > 0.0f))
        return Error{"spring rest length must be a finite number of px above 0"};
    if (!std::isfinite(def.stiffness) || !(def.stiffness > 0.0f) || def.stiffness > 1.0f)
        return Error{"spring stiffness must be in (0, 1] px/frame² per px (above 1 the step blows up)"};
    if (!std::isfinite(def.damping) || def.damping < 0.0f || def.damping > 1.0f)
        return Error{"spring damping must be in [0, 1]"};
    if (!std::isfinite(def.friction) || def.friction < 0.0f || def.friction > 1.0f)
        return Error{"spring friction must be in [0, 1] (share of velocity kept per frame)"};
    if (map && detail::insideSolid(*map, def.endA)) return Error{"spring end A starts inside a solid tile"};
    if (map && detail::insideSolid(*map, def.endB)) return Error{"spring end B starts inside a solid tile"};
    Spring s;
    s.a_.position = def.endA;
    s.a_.previous = def.lockedA ? def.endA : def.endA - def.velocityA;
    s.a_.kind = def.lockedA ? EndKind::Hooked : EndKind::Free;
    s.b_.position = def.endB;
    s.b_.previous = def.lockedB ? def.endB : def.endB - def.velocityB;
    s.b_.kind = def.lockedB ? EndKind::Hooked : EndKind::Free;
    s.rest_ = def.restLength;
    s.stiffness_ = def.stiffness;
    s.damping_ = def.damping;
    s.friction_ = def.friction;
    s.pushes_ = def.pushes;
    return s;
}

float Spring::currentLength() const {
    const Vec2<float> d = b_.position - a_.position;
    return std::sqrt(d.x * d.x + d.y * d.y);
}

Vec2<float> Spring::pullOnB() const {
    const Vec2<float> d = b_.position - a_.position;
    const float len = std::sqrt(d.x * d.x + d.y * d.y);
    if (!(len > 0.0f)) return {};
    const float stretch = len - rest_;
    if (!pushes_ && !(stretch > 0.0f)) return {};
    const Vec2<float> dir = d * (1.0f / len);
    // Damping acts on the speed of stretching, so it slows the bounce and not the swing.
    const float stretchSpeed = dot(b_.velocity() - a_.velocity(), dir);
    const float accel = stiffness_ * stretch + damping_ * stretchSpeed;
    return dir * -accel;
}

void Spring::step(Vec2<float> gravity, const TileMap* map) {
    const Vec2<float> pull = pullOnB();
    const bool bothFree = !a_.held() && !b_.held();
    // Two free ends of equal mass share the pull; a single free end takes all of it.
    const Vec2<float> onB = bothFree ? pull * 0.5f : pull;
    const Vec2<float> onA = bothFree ? pull * -0.5f : pull * -1.0f;
    for (Particle<float>* p : {&a_, &b_}) {
        if (p->held()) {
            p->previous = p->position;
            continue;
        }
        const Vec2<float> force = p == &a_ ? onA : onB;
        const Vec2<float> target = p->predicted(friction_, gravity + force);
        const Vec2<float> kept = sweep(*p, target, map);
        p->previous = p->position - kept;
    }
}

Result<Vec2<float>> Spring::driveEnd(RopeEnd end, Vec2<float> target, const TileMap* map) {
    if (!finite(target)) return Error{"drive target is not finite"};
    if (!inRange(target)) return Error{"drive target is over " + coordinateLimitText() + " px from the origin"};
    Particle<float>& p = end == RopeEnd::A ? a_ : b_;
    const Vec2<float> velocity = p.velocity();
    sweep(p, target, map);
    p.previous = p.position - velocity;
    return p.position;
}

} // namespace umirope
