#include "umirope_game/stalk.hpp"

#include <cmath>

namespace umirope::game {

Stalk::Stalk(const StalkDef& def) : def_(def) {
    const auto n = static_cast<std::size_t>(def.segments) + 1;
    rest_.resize(n);
    for (std::size_t i = 0; i < n; ++i) rest_[i] = {def.base.x, def.base.y - static_cast<float>(i) * def.segmentLength};
    points_ = rest_;
    previous_ = rest_;
}

void Stalk::step(const Rect& body, const std::vector<Vec2<float>>& rope) {
    const std::size_t n = points_.size();
    for (std::size_t i = 1; i < n; ++i) {
        Vec2<float>& p = points_[i];
        const Vec2<float> v = (p - previous_[i]) * kDamping;
        previous_[i] = p;
        p = p + v;
        p = p + (rest_[i] - p) * def_.stiffness;
        // The player's box pushes the point out sideways, toward the nearer side.
        if (p.x > body.x && p.x < body.right() && p.y > body.y && p.y < body.bottom()) {
            const float centre = body.x + body.w * 0.5f;
            p.x = p.x < centre ? body.x : body.right();
        }
        // The rope pushes it out of a thin tube around each segment.
        for (std::size_t s = 0; s + 1 < rope.size(); ++s) {
            const Vec2<float> a = rope[s], b = rope[s + 1];
            const Vec2<float> ab = b - a;
            const float len2 = dot(ab, ab);
            float t = len2 > 0.0f ? dot(p - a, ab) / len2 : 0.0f;
            t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
            const Vec2<float> q = a + ab * t;
            const Vec2<float> d = p - q;
            const float dist = std::sqrt(dot(d, d));
            if (dist < kRopeRadius) {
                // Away from the segment; a point right on it goes along the segment's normal.
                Vec2<float> away = dist > 1.0e-4f ? d * (1.0f / dist) : Vec2<float>{-ab.y, ab.x};
                const float al = std::sqrt(dot(away, away));
                if (al > 0.0f) p = q + away * (kRopeRadius / al);
            }
        }
    }
    // Links: follow the leader from the anchored base, so the base never moves.
    for (std::size_t i = 1; i < n; ++i) {
        const Vec2<float> d = points_[i] - points_[i - 1];
        const float len = std::sqrt(dot(d, d));
        if (len > 1.0e-6f)
            points_[i] = points_[i - 1] + d * (def_.segmentLength / len);
        else
            points_[i] = points_[i - 1] + Vec2<float>{0.0f, -def_.segmentLength};
    }
}

float Stalk::tipOffset() const {
    const Vec2<float> d = points_.back() - rest_.back();
    return std::sqrt(dot(d, d));
}

} // namespace umirope::game
