#include "umirope_tools/experiment.hpp"

#include <cmath>
#include <utility>

namespace umirope {

float CompareScene::length() const {
    float sum = 0.0f;
    Vec2<float> prev = endA;
    for (const Vec2<float>& p : bends) {
        sum += umirope::length(p - prev, Metric::Magnitude);
        prev = p;
    }
    return sum + umirope::length(endB - prev, Metric::Magnitude);
}

Result<CompareExperiment> CompareExperiment::create(const CompareDef& def) {
    if (!std::isfinite(def.stiffness) || def.stiffness < 0.0f || def.stiffness > 1.0f)
        return Error{"stiffness must be in [0, 1] (1 rigid, 0.2 bouncy)"};
    const CompareScene& s = def.scene;
    if (s.bends.empty()) return Error{"the compare scene needs at least one pulley bend"};
    if (!std::isfinite(s.restThreshold) || !(s.restThreshold > 0.0f))
        return Error{"the rest threshold must be above 0 px²/frame²"};
    auto world = World::create(WorldDef<float>{.gravity = s.gravity});
    if (!world) return world.error();
    CompareExperiment ex(def, std::move(world).value());
    ex.metrics_ = {Metric::Magnitude, Metric::Manhattan};
    if (def.allMetrics) ex.metrics_.push_back(Metric::Octagonal);
    const float setLength = s.length();
    for (CompareEnds ends : {CompareEnds::Free, CompareEnds::Locked}) {
        for (Metric m : ex.metrics_) {
            RopeDef<float> rd;
            rd.endA = s.endA;
            rd.endB = s.endB;
            // A locked end does not move, so it starts with no velocity.
            rd.velocityA = ends == CompareEnds::Locked ? Vec2<float>{} : s.velocityA;
            rd.velocityB = s.velocityB;
            rd.bends = s.bends;
            rd.length = setLength;
            rd.stiffness = def.stiffness;
            rd.metric = m;
            rd.mode = RopeMode::Rod;
            rd.kindA = ends == CompareEnds::Locked ? EndKind::Hooked : EndKind::Free;
            rd.friction = s.friction;
            auto id = ex.world_.createRope(rd);
            if (!id) return id.error();
            ex.ids_.push_back(id.value());
            VariantStats st;
            st.metric = m;
            st.ends = ends;
            st.setLength = setLength;
            ex.stats_.push_back(st);
        }
    }
    ex.trails_.assign(2 * ex.stats_.size(), std::vector<Vec2<float>>(kTrailFrames));
    ex.measure();
    for (VariantStats& st : ex.stats_) {
        // The starting state is not a measured frame: no stretch seen and no rest yet.
        st.maxStretch = 0.0f;
        st.restFrame.reset();
    }
    return ex;
}

void CompareExperiment::measure() {
    for (std::size_t i = 0; i < stats_.size(); ++i) {
        VariantStats& st = stats_[i];
        const Rope& r = rope(i);
        st.trueLength = r.trueLength();
        const float stretch = st.trueLength / st.setLength - 1.0f;
        if (std::fabs(stretch) > std::fabs(st.maxStretch)) st.maxStretch = stretch;
        float energy = 0.0f;
        for (const Particle<float>* p : {&r.endA(), &r.endB()}) {
            if (p->held()) continue;
            const Vec2<float> v = p->velocity();
            energy += dot(v, v);
        }
        st.kineticEnergy = energy;
        if (energy < def_.scene.restThreshold) {
            if (!st.restFrame) st.restFrame = world_.frame();
        } else {
            st.restFrame.reset();
        }
        st.endA = r.endA().position;
        st.endB = r.endB().position;
        trails_[2 * i][trailHead_] = st.endA;
        trails_[2 * i + 1][trailHead_] = st.endB;
    }
    trailHead_ = (trailHead_ + 1) % kTrailFrames;
    if (trailCount_ < kTrailFrames) ++trailCount_;
}

void CompareExperiment::trail(std::size_t i, RopeEnd e, std::vector<Vec2<float>>& out) const {
    out.clear();
    if (i >= stats_.size()) return;
    const std::vector<Vec2<float>>& ring = trails_[2 * i + (e == RopeEnd::A ? 0 : 1)];
    const std::size_t first = (trailHead_ + kTrailFrames - trailCount_) % kTrailFrames;
    for (std::size_t n = 0; n < trailCount_; ++n) out.push_back(ring[(first + n) % kTrailFrames]);
}

void CompareExperiment::step() {
    world_.step();
    measure();
}

Result<CompareExperiment> runCompare(const CompareDef& def, int frames) {
    if (frames < 0) return Error{"frames must be 0 or more"};
    auto ex = CompareExperiment::create(def);
    if (!ex) return ex;
    ex.value().step(frames);
    return ex;
}

} // namespace umirope
