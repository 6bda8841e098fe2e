// Twins for lockstep tests: the same rope or world made twice, with RopeDef::certificates on and
// off, driven by the same operations and compared as raw bits after each one (never with a
// tolerance); the certificate-on twin is also judged by the exact checker (exact_check.hpp).
//
// 1. The state, as bits: ropeState, ropeDiff (both states as text when they differ), worldDiff.
// 2. WorldTwin: two worlds built alike, optionally a copy of the first made mid-run.
// 3. RopeTwin: two ropes on a map the test owns (so that it can edit it), optionally a copy and a
//    copy-assigned rope made mid-run; the first problem is kept with the operation that showed it.
// 4. quietTally(): the quiet moves the certificate-on twins made, so that a sweep whose
//    certificates never answered (and so tested nothing) fails: certificateSweep.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "support/exact_harness.hpp"
#include "support/seeds.hpp"
#include "umirope/snapshot.hpp"
#include "umirope/world.hpp"

namespace umirope::testing {

// ---------------------------------------------------------------------------------------------
// 1. The state, as bits

/// A scalar's raw bits, for comparing states exactly.
inline std::uint64_t bitsOf(float v) { return std::bit_cast<std::uint32_t>(v); }
inline std::uint64_t bitsOf(Fixed v) { return static_cast<std::uint32_t>(v.raw()); }

/// A scalar as text: its value and its exact bits (hex float, or the Q16.16 raw value).
inline std::string num(float v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g (%a)", static_cast<double>(v), static_cast<double>(v));
    return buf;
}
inline std::string num(Fixed v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g (raw %d)", static_cast<double>(v.raw()) / 65536.0, v.raw());
    return buf;
}
/// A point as text, both coordinates as num() gives them.
template <class T>
std::string vecText(Vec2<T> v) {
    return "(" + num(v.x) + ", " + num(v.y) + ")";
}

/// Everything a rope's motion depends on, as raw bits (the certificate flag and quietMoves()
/// aside: those are what differs on purpose).
template <class T, class B>
std::vector<std::uint64_t> ropeState(const BasicRope<T, B>& r) {
    std::vector<std::uint64_t> s;
    for (const Particle<T>* p : {&r.endA(), &r.endB()}) {
        s.push_back(bitsOf(p->position.x));
        s.push_back(bitsOf(p->position.y));
        s.push_back(bitsOf(p->previous.x));
        s.push_back(bitsOf(p->previous.y));
        s.push_back(p->held() ? 1 : 0);
    }
    s.push_back(bitsOf(r.length()));
    s.push_back(bitsOf(r.innerLength()));
    s.push_back(bitsOf(r.stiffness()));
    s.push_back(r.stats().wraps);
    s.push_back(r.stats().unwraps);
    s.push_back(r.stats().endBlocks);
    s.push_back(r.stats().bendOverflows);
    s.push_back(r.bends().size());
    for (std::size_t i = 0; i < r.bends().size(); ++i) {
        s.push_back(bitsOf(r.bends()[i].point.x));
        s.push_back(bitsOf(r.bends()[i].point.y));
        s.push_back(static_cast<std::uint64_t>(r.bends()[i].side + 1));
    }
    return s;
}

/// The state ropeState() compares, as text for a failure message.
template <class T, class B>
std::string stateText(const BasicRope<T, B>& r) {
    // Appended piece by piece (GCC 12 warns, wrongly, on some chains of operator+).
    std::string out;
    for (const RopeEnd e : {RopeEnd::A, RopeEnd::B}) {
        out.append(e == RopeEnd::A ? "A " : "; B ");
        out.append(vecText(r.end(e).position));
        out.append(" prev ");
        out.append(vecText(r.end(e).previous));
        if (r.end(e).held()) out.append(" locked");
    }
    out.append("; bends");
    for (std::size_t i = 0; i < r.bends().size(); ++i) {
        out.append(" ");
        out.append(vecText(r.bends()[i].point));
        out.append(r.bends()[i].side > 0 ? "+" : "-");
    }
    for (const auto& [name, n] : {std::pair<const char*, std::uint64_t>{"; wraps ", r.stats().wraps},
                                  {" unwraps ", r.stats().unwraps},
                                  {" blocks ", r.stats().endBlocks},
                                  {" overflows ", r.stats().bendOverflows},
                                  {"; quiet moves ", r.quietMoves()}}) {
        out.append(name);
        out.append(std::to_string(n));
    }
    return out;
}

/// "" when the two ropes are in the same state, bit for bit; else both states.
template <class T, class B>
std::string ropeDiff(const BasicRope<T, B>& on, const BasicRope<T, B>& off) {
    if (ropeState(on) == ropeState(off)) return "";
    return "\n  on:  " + stateText(on) + "\n  off: " + stateText(off);
}

/// The rope's other end.
constexpr RopeEnd otherEnd(RopeEnd e) { return e == RopeEnd::A ? RopeEnd::B : RopeEnd::A; }

/// A point of either scalar as float, px.
template <class T>
Vec2<float> toFv(Vec2<T> v) {
    return {toF(v.x), toF(v.y)};
}

/// Quiet moves made by the certificate-on twins of the sweep running now (the twins add theirs
/// when destroyed): a sweep whose certificates never answered would test nothing.
inline std::uint64_t& quietTally() {
    static std::uint64_t n = 0;
    return n;
}

// ---------------------------------------------------------------------------------------------
// 2. Worlds in lockstep: two worlds built alike, one with certificates on and one off

/// A world's snapshot less what names the world rather than its state: its tag (the payload's
/// first 4 bytes, snapshot.hpp; twins built apart have their own) and the checksum over it.
template <class W>
std::vector<std::uint8_t> stateBytes(const W& w) {
    std::vector<std::uint8_t> b = saveSnapshot(w).value();
    std::fill(b.begin() + 25, b.begin() + 29, std::uint8_t{0});
    b.resize(b.size() - 8);
    return b;
}

/// "" when the worlds' snapshots are the same bytes but for the tag; else the first rope that
/// differs.
template <class W>
std::string worldDiff(const W& on, const W& off) {
    if (stateBytes(on) == stateBytes(off)) return "";
    auto a = on.ropes().begin();
    auto b = off.ropes().begin();
    std::size_t i = 0;
    for (; a != on.ropes().end() && b != off.ropes().end(); ++a, ++b, ++i) {
        const std::string d = ropeDiff(*a, *b);
        if (!d.empty()) return "rope " + std::to_string(i) + d;
    }
    return "snapshots differ, but no rope does (frame " + std::to_string(on.frame()) + " vs " +
           std::to_string(off.frame()) + ")";
}

/// Two worlds built alike, certificates on and off; every operation is applied to both (and to
/// the copy of the first, once copyNow() made one).
template <class W>
struct WorldTwin {
    using T = typename W::RopeType::Scalar;
    std::optional<W> on, off, copy;
    std::vector<RopeId> idsOn, idsOff;

    WorldTwin(const WorldDef<T>& wd, const TileMap& map) {
        on.emplace(W::create(wd, map).value());
        off.emplace(W::create(wd, map).value());
    }
    WorldTwin(const WorldTwin&) = delete;
    WorldTwin& operator=(const WorldTwin&) = delete;
    ~WorldTwin() {
        for (const auto& r : on->ropes()) quietTally() += r.quietMoves();
    }
    /// Adds the rope to both; false (nothing added) when create() refuses it.
    bool add(RopeDef<T> def) {
        def.certificates = true;
        auto a = on->createRope(def);
        if (!a) return false;
        def.certificates = false;
        auto b = off->createRope(def);
        EXPECT_TRUE(b) << "the certificate-off twin was refused: " << b.error().message;
        if (!b) return false;
        idsOn.push_back(a.value());
        idsOff.push_back(b.value());
        return true;
    }
    std::size_t size() const { return idsOn.size(); }
    typename W::RopeType& ropeOn(std::size_t i) { return on->rope(idsOn[i]); }
    /// Applies op(world, id) to both worlds; both must give the same success.
    template <class Op>
    void both(std::size_t i, Op op) {
        const bool a = static_cast<bool>(op(*on, idsOn[i]));
        const bool b = static_cast<bool>(op(*off, idsOff[i]));
        EXPECT_EQ(a, b) << "an operation succeeded in one twin only";
        if (copy) (void)op(*copy, idsOn[i]); // a world's copy keeps its tag: the same ids name its ropes
    }
    void step() {
        on->step();
        off->step();
        if (copy) copy->step();
    }
    /// Copies the certificate-on world now (certificates and all); it goes on like the original.
    void copyNow() { copy.emplace(*on); }
    std::string diff() const {
        std::string d = worldDiff(*on, *off);
        if (d.empty() && copy) {
            d = worldDiff(*copy, *off);
            if (!d.empty()) d = "(the world copied mid-run) " + d;
        }
        return d;
    }
    std::uint64_t quietOff() const {
        std::uint64_t q = 0;
        for (const auto& r : off->ropes()) q += r.quietMoves();
        return q;
    }
};

/// The exact checker on every rope of the world; "" when all hold.
template <class W>
std::string exactWorld(const W& w) {
    std::size_t i = 0;
    for (const auto& r : w.ropes()) {
        const auto v = exact::checkRope(*w.map(), r);
        if (!v.empty()) return "rope " + std::to_string(i) + ": " + exact::describe(v) + " rope " + exact::ropeText(r);
        ++i;
    }
    return "";
}
// ---------------------------------------------------------------------------------------------
// 3. Ropes on a map the test owns (so that it can edit the map): a certificate-on rope, its
// certificate-off twin, and optionally a copy of the first made mid-run

/// A certificate-on rope and its certificate-off twin on a map the test owns; after every
/// operation they are compared (and the first judged by the exact checker), and the first
/// problem is kept in `problem`, naming `where` and the operation.
template <class T, class B = std::deque<Bend<T>>>
struct RopeTwin {
    using Rope = BasicRope<T, B>;
    TileMap* map = nullptr;
    std::optional<Rope> on, off, copy, assigned;
    bool exact = true;   ///< run the exact checker on the certificate-on rope after each operation
    std::string problem; ///< the first problem, with the operation that showed it
    std::string where;   ///< the scene, for messages
    int ops = 0;

    RopeTwin() = default;
    RopeTwin(TileMap& m, std::string scene) : map(&m), where(std::move(scene)) {}
    RopeTwin(const RopeTwin&) = delete;
    RopeTwin& operator=(const RopeTwin&) = delete;
    ~RopeTwin() {
        if (on) quietTally() += on->quietMoves();
    }

    bool make(const RopeDef<T>& def0) {
        RopeDef<T> def = def0;
        def.certificates = true;
        auto a = Rope::create(def, map);
        if (!a) return false;
        def.certificates = false;
        auto b = Rope::create(def, map);
        if (!b) {
            problem = "the certificate-off twin was refused: " + b.error().message;
            return false;
        }
        on.emplace(std::move(a).value());
        off.emplace(std::move(b).value());
        return true;
    }
    /// Copy-constructs the certificate-on rope now, and copy-assigns it over a rope that had a
    /// history (and certificates) of its own; both must go on like the original.
    void copyNow() {
        copy.emplace(*on);
        assigned.emplace(*off);
        for (int i = 0; i < 3; ++i) assigned->step(StepContext<T>{{fromF<T>(0.5f), fromF<T>(0.25f)}, map});
        *assigned = *on;
    }
    template <class Op>
    void apply(const std::string& what, Op op) {
        if (!problem.empty()) return;
        ++ops;
        op(*on);
        op(*off);
        if (copy) op(*copy);
        if (assigned) op(*assigned);
        check(what);
    }
    void check(const std::string& what) {
        if (!problem.empty()) return;
        if (verboseRun()) std::fprintf(stderr, "%d %s: %s\n", ops, what.c_str(), stateText(*on).c_str());
        std::string d = ropeDiff(*on, *off);
        if (d.empty() && copy) {
            d = ropeDiff(*copy, *off);
            if (!d.empty()) d = " (the rope copied mid-run)" + d;
        }
        if (d.empty() && assigned) {
            d = ropeDiff(*assigned, *off);
            if (!d.empty()) d = " (the rope copy-assigned mid-run)" + d;
        }
        if (!d.empty()) {
            problem = where + ", operation " + std::to_string(ops) + " (" + what + "): on and off differ:" + d;
            return;
        }
        if (off->quietMoves() != 0) {
            problem = where + ": a certificate-off rope counted quiet moves";
            return;
        }
        if (exact) {
            const auto v = exact::checkRope(*map, *on);
            if (!v.empty())
                problem = where + ", operation " + std::to_string(ops) + " (" + what +
                          "): exact checker (certificates on): " + exact::describe(v) + " rope " +
                          exact::ropeText(*on) +
                          (exact::checkRope(*map, *off).empty() ? "" : " [certificates off too]");
        }
    }
    void step(Vec2<T> g, const std::string& what = "step") {
        apply(what, [&](Rope& r) { r.step(StepContext<T>{g, map}); });
    }
    void drive(RopeEnd e, Vec2<T> t, const std::string& what) {
        apply(what, [&](Rope& r) { (void)r.driveEnd(e, t, map); });
    }
    /// Drives end e toward target in steps of at most speed px, the last one onto it exactly.
    void driveStepped(RopeEnd e, Vec2<T> target, float speed, int maxSteps, const std::string& what) {
        for (int i = 0; i < maxSteps && problem.empty(); ++i) {
            const Vec2<T> at = on->end(e).position;
            const float dx = toF(target.x) - toF(at.x), dy = toF(target.y) - toF(at.y);
            const float len = std::sqrt(dx * dx + dy * dy);
            const Vec2<T> next =
                len <= speed ? target
                             : Vec2<T>{at.x + fromF<T>(dx * (speed / len)), at.y + fromF<T>(dy * (speed / len))};
            drive(e, next, what + " to " + vecText(next));
            if (next == target || on->end(e).position == at) return;
        }
    }
};

/// A seed sweep (seeds.hpp) whose certificate-on twins must also have answered some
/// moves by certificate: else the sweep tested nothing.
template <class Run>
void certificateSweep(std::uint64_t first, int count, const std::string& what, Run run) {
    quietTally() = 0;
    const SweepTally t = sweepSeeds(first, count, what + " failed", run);
    if (t.ran.count > 0) {
        EXPECT_GT(quietTally(), 0u) << "no certificate answered a move: the sweep tested nothing";
    }
}

} // namespace umirope::testing
