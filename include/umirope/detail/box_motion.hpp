#pragma once
// A moving box's step, for one rope: the box goes from `from` to `to` (a translation) and the
// rope follows, exactly. docs/wrapping.md, "Moving boxes", says why each part keeps the rope out
// of the solid. In order:
//  1. what the box carries moves with it, as one rigid run per stretch: bends on its corners, a
//     hooked end on any face, a free end on its top face (each kept on its face exactly; a
//     driven end is the game's to move, never the box's);
//  2. the segments from each run's outer nodes to their fixed neighbours sweep about those
//     neighbours (wrap.hpp's sweep, the node playing the moving end); a run's outer bend is
//     released where the line leaves it during the motion (the sweep stops on its line), and
//     the side that lets go first sweeps first;
//  3. crush: the path of each carried node and the area each carried segment sweeps, while they
//     hold the line, meet no tile and no other box (else the line or end is crushed: a trap);
//  4. push: an end the box ran over, and did not carry, is pushed out through the face it met it
//     by (an end pinned against a wall stays in: trapped);
//  5. wrap: a corner whose path crosses a segment the rope holds becomes a bend, and the two new
//     segments sweep from the old one to the corner, about its ends (so they wrap what lies
//     between, the box itself included);
//  6. check: no segment enters the box or any solid or lies in the seam where a box's face meets
//     another solid, every bend on a convex corner turning round it with solid inside the turn.
//     A rope that fails is trapped: the caller cuts it, with the reason (box.hpp's CutReason).
// The rope is worked on as a small polyline (its ends and bends), copied out and back.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "umirope/detail/assert.hpp"
#include "umirope/detail/boxes.hpp"
#include "umirope/detail/certificate.hpp"
#include "umirope/detail/wrap.hpp"
#include "umirope/rope.hpp"

namespace umirope::detail {

// The polyline as the node at `at` sees its part toward index 0, the node playing end B of it
// (wrap.hpp's Chain). Pushes insert before `at`; pops remove the node before it.
template <class T>
struct TowardA {
    std::vector<PolyNode<T>>& n;
    std::size_t& at;
    int& budget; // wraps left for the box's whole step: a sweep that would need more fails
    std::size_t count() const { return at - 1; }
    Vec2<T> pivot() const { return n[at - 1].p; }
    Vec2<T> beforePivot() const { return n[at - 2].p; }
    int pivotSide() const { return n[at - 1].side; }
    bool push(Vec2<T> c, int side) {
        if (--budget < 0) return false;
        n.insert(n.begin() + static_cast<std::ptrdiff_t>(at), PolyNode<T>{c, side});
        ++at;
        return true;
    }
    void pop() {
        n.erase(n.begin() + static_cast<std::ptrdiff_t>(at - 1));
        --at;
    }
};

// The same toward the last index, the node playing end A.
template <class T>
struct TowardB {
    std::vector<PolyNode<T>>& n;
    std::size_t& at;
    int& budget;
    std::size_t count() const { return n.size() - at - 2; }
    Vec2<T> pivot() const { return n[at + 1].p; }
    Vec2<T> beforePivot() const { return n[at + 2].p; }
    int pivotSide() const { return -n[at + 1].side; }
    bool push(Vec2<T> c, int side) {
        if (--budget < 0) return false;
        n.insert(n.begin() + static_cast<std::ptrdiff_t>(at + 1), PolyNode<T>{c, -side});
        return true;
    }
    void pop() { n.erase(n.begin() + static_cast<std::ptrdiff_t>(at + 1)); }
};

/// Corner k of box b (cornersOf's order).
template <class T>
Vec2<T> cornerOf(const Box<T>& b, int k) {
    Vec2<T> c[4];
    cornersOf(b, c);
    return c[k];
}

/// Which corner of b p is, or −1.
template <class T>
int cornerIndex(const Box<T>& b, Vec2<T> p) {
    for (int k = 0; k < 4; ++k)
        if (cornerOf(b, k) == p) return k;
    return -1;
}

/// True when p lies on b's boundary (a face or a corner).
template <class T>
bool onBoundary(const Box<T>& b, Vec2<T> p) {
    const bool inX = !(p.x < b.lo.x) && !(b.hi.x < p.x), inY = !(p.y < b.lo.y) && !(b.hi.y < p.y);
    return inX && inY && (p.x == b.lo.x || p.x == b.hi.x || p.y == b.lo.y || p.y == b.hi.y);
}

/// True when p lies on b's top face (corners included): where a free end rests and rides.
template <class T>
bool onTop(const Box<T>& b, Vec2<T> p) {
    return p.y == b.lo.y && !(p.x < b.lo.x) && !(b.hi.x < p.x);
}

/// The finest split of one frame's box motion the world tries before it cuts a rope. A motion the
/// box step cannot carry in one piece (events it cannot order within the frame: two boxes closing
/// on the line, a box and a tile corner, a box and the rope's own end) is retried in 2, 4, … 64
/// equal parts, all boxes moving together, and a part of the finest split that still traps it is
/// split again into as many (World::carryPartFiner). 64 is the fair stress's reference
/// (stress.hpp): a trap the finest split still makes is one it makes too. A real trap costs that
/// rope at most 127 + 126 steps.
inline constexpr int kMaxBoxParts = 64;

/// A box of `size` whose top-left has gone k/parts of the way from `from` to `to`, px; or, where
/// that rounds to no size, the box at `from`. parts is a power of two: k/parts is exact in float
/// and Q16.16.
template <class T>
Box<T> partWay(Vec2<T> from, Vec2<T> to, Vec2<T> size, int k, int parts) {
    using S = ScalarTraits<T>;
    const Vec2<T> lo = from + (to - from) * (S::fromInt(k) / S::fromInt(parts));
    const Box<T> at{lo, lo + size}, stay{from, from + size};
    return at.lo.x < at.hi.x && at.lo.y < at.hi.y ? at : stay;
}

/// The cross product p × q in double, for the box step's timing decisions (never its safety).
inline double crossOf(Vec2<double> p, Vec2<double> q) { return p.x * q.y - p.y * q.x; }

template <class T, class B>
struct BoxMotion {
    using Rope = BasicRope<T, B>;
    using Nodes = std::vector<PolyNode<T>>;
    static constexpr int kWrapBudget = 256;

    /// Moves the rope with box `at` of `all` from `from` to where all[at] now stands. False when
    /// the box traps the rope (the caller cuts it; `trap` says why). `velocity` is the box's
    /// motion over the whole frame, px/frame (the motion may be part of it): what an end it pushes
    /// takes. `nodes` and `before` are scratch space.
    static bool apply(Rope& rope, const TileMap& map, std::span<const Box<T>> all, std::size_t at, const Box<T>& from,
                      Vec2<T> velocity, Nodes& nodes, Nodes& before, Trap<T>& trap) {
        const Box<T>& to = all[at];
        if (!near(rope, from, to)) return true;
        const BoxSet<T> others{all, at}, every{all};
        extract(rope, nodes);
        markCarried(rope, nodes, from);
        before = nodes;
        const bool carriedA = nodes.front().onBox, carriedB = nodes.back().onBox;
        const Vec2<T> wasA = rope.a_.position, wasB = rope.b_.position;
        // Wraps one box step may make, over all its sweeps: a real rope needs a handful; more is a
        // rope the box winds round and round in one step, or sides gone inconsistent: trapped.
        int budget = kWrapBudget;
        trap = {CutReason::Wound, to.lo};
        Cutoffs cutoffs;
        Pushes pushes;
        if (!carriedA) pushes.a = planPush(wasA, before[1].p, from, to);
        if (!carriedB) pushes.b = planPush(wasB, before[before.size() - 2].p, from, to);
        if (!moveRuns(nodes, map, from, to, others, budget, cutoffs, pushes)) return false;
        if (!pathsClear(before, map, from, to, others, cutoffs, trap)) return false;
        settleSides(nodes);
        if (!releaseLoose(nodes, map, every, budget)) return false;
        if (!store(rope, nodes)) return false;
        // A carried end rides: its own velocity is kept.
        if (carriedA) rope.a_.previous = rope.a_.previous + (rope.a_.position - wasA);
        if (carriedB) rope.b_.previous = rope.b_.previous + (rope.b_.position - wasB);
        trap = {CutReason::EndPinned, to.lo};
        if (!push(rope, map, to, velocity, others, pushes, trap)) return false;
        if (rope.log_) logEnds(rope, at, carriedA, carriedB, pushes);
        extract(rope, nodes);
        trap = {CutReason::Wound, to.lo};
        // A pushed end moves with the box's face: a bend beside it the line no longer turns
        // round (the end slid past the corner along the face) lets go.
        if (!releaseLoose(nodes, map, every, budget)) return false;
        if (!wrapCorners(nodes, before, map, from, to, others, budget, pushes)) return false;
        if (!sweepMissesStillSegments(nodes, before, map, from, to, others, trap)) return false;
        if (!holds(nodes, map, every, trap)) return false;
        if (!store(rope, nodes)) return false;
        tally(rope, before, nodes, from, to);
        return true;
    }

    /// The box `gone` was destroyed (all: the boxes left): each bend on one of its corners that is
    /// no convex corner of what is left lets go, and the line tightens onto whatever it meets, as
    /// a bend released by a box's motion. False when that wraps past the budget (cut the rope).
    static bool letGo(Rope& rope, const TileMap& map, std::span<const Box<T>> all, const Box<T>& gone, Nodes& nodes) {
        if (!near(rope, gone, gone)) return true;
        extract(rope, nodes);
        const BoxSet<T> every{all};
        bool any = false;
        for (std::size_t k = 1; k + 1 < nodes.size(); ++k)
            if (cornerIndex(gone, nodes[k].p) >= 0 && !convexInScene(map, every, nodes[k].p)) {
                nodes[k].side = 0; // turns no way it stores: releaseLoose takes it
                any = true;
            }
        if (!any) return true;
        int budget = kWrapBudget;
        const Nodes was = nodes;
        if (!releaseLoose(nodes, map, every, budget) || !store(rope, nodes)) return false;
        tally(rope, was, nodes, gone, gone);
        return true;
    }

    /// Tile `cell` (its closed extent, px) of the map changed. A segment or an end the new solid
    /// enters traps the rope (TilePlaced: the caller cuts it). Each bend that is no longer a
    /// convex corner of the scene turning round solid lets go, and the line tightens onto
    /// whatever it meets, as a bend a box releases; false when that fails to hold (trap says why).
    static bool afterTileEdit(Rope& rope, const TileMap& map, std::span<const Box<T>> all, const Box<T>& cell,
                              Nodes& nodes, Trap<T>& trap) {
        if (!near(rope, cell, cell)) return true;
        extract(rope, nodes);
        for (std::size_t u = 0; u + 1 < nodes.size(); ++u) {
            trap = {CutReason::TilePlaced, nodes[u].p};
            if (segmentEntersSolid(map, nodes[u].p, nodes[u + 1].p)) return false;
        }
        for (const std::size_t e : {std::size_t{0}, nodes.size() - 1}) {
            trap = {CutReason::TilePlaced, nodes[e].p};
            if (insideSolid(map, nodes[e].p)) return false;
        }
        const BoxSet<T> every{all};
        bool any = false;
        for (std::size_t k = 1; k + 1 < nodes.size(); ++k)
            if (!convexInScene(map, every, nodes[k].p) ||
                !solidInsideTurn(map, every, nodes[k - 1].p, nodes[k].p, nodes[k + 1].p)) {
                nodes[k].side = 0; // turns no way it stores: releaseLoose takes it
                any = true;
            }
        if (!any) return true;
        int budget = kWrapBudget;
        const Nodes was = nodes;
        trap = {CutReason::Wound, cell.lo};
        if (!releaseLoose(nodes, map, every, budget)) return false;
        if (!holds(nodes, map, every, trap)) return false;
        if (!store(rope, nodes)) return false;
        tally(rope, was, nodes, cell, cell);
        return true;
    }

    /// The closed bounding box of the rope's ends and bends, px: what a box's broad phase is
    /// asked about. The bends' part is cached in the rope for its chain, so most calls read the
    /// two ends and the cache alone.
    static void bounds(Rope& rope, Vec2<T>& lo, Vec2<T>& hi) {
        if (!rope.bends_.empty() && rope.boundsChain_ != rope.chainGen_) {
            Vec2<T> blo = rope.bends_.front().point, bhi = blo;
            for (std::size_t i = 1; i < rope.bends_.size(); ++i) grow(blo, bhi, rope.bends_[i].point);
            rope.bendsLo_ = blo;
            rope.bendsHi_ = bhi;
            rope.boundsChain_ = rope.chainGen_;
            rope.quickLo_ = blo; // the bends' own box: what pops left in it goes
            rope.quickHi_ = bhi;
        }
        boundsOf(rope, lo, hi);
    }

    /// After the ropes' own step among the boxes standing still: false when the rope now breaks
    /// the invariants near a box (an end slid into the seam between a box and a wall is the case
    /// the collision alone does not see): the caller cuts it. Ropes no box reaches cost a
    /// bounding-box test per box.
    static bool stillHolds(const Rope& rope, const TileMap& map, std::span<const Box<T>> all, Nodes& nodes,
                           Trap<T>& trap) {
        bool close = false;
        for (const Box<T>& b : all) close = close || near(rope, b, b);
        if (!close) return true;
        extract(rope, nodes);
        return holds(nodes, map, BoxSet<T>{all}, trap);
    }

private:
    // Whether any point of the rope lies in the closed box spanning both positions (a rope
    // farther off cannot be touched: its segments would have to cross the box, which they may
    // not, or pass it by, which a translation cannot change... except through the swept area,
    // which the spanning box covers).
    static bool near(const Rope& rope, const Box<T>& from, const Box<T>& to) {
        const Box<T> span = unite(from, to);
        Vec2<T> lo, hi;
        boundsOf(rope, lo, hi);
        return !(hi.x < span.lo.x || span.hi.x < lo.x || hi.y < span.lo.y || span.hi.y < lo.y);
    }

    static void grow(Vec2<T>& lo, Vec2<T>& hi, Vec2<T> p) {
        lo = {minOf(lo.x, p.x), minOf(lo.y, p.y)};
        hi = {maxOf(hi.x, p.x), maxOf(hi.y, p.y)};
    }
    // bounds() without refreshing the cache: the cached bends' box when it is the chain's.
    static void boundsOf(const Rope& rope, Vec2<T>& lo, Vec2<T>& hi) {
        lo = hi = rope.a_.position;
        grow(lo, hi, rope.b_.position);
        if (rope.bends_.empty()) return;
        if (rope.boundsChain_ == rope.chainGen_) {
            grow(lo, hi, rope.bendsLo_);
            grow(lo, hi, rope.bendsHi_);
            return;
        }
        for (std::size_t i = 0; i < rope.bends_.size(); ++i) grow(lo, hi, rope.bends_[i].point);
    }

    // The end a wrap or unwrap at node k of n is named for: the nearer one along the line.
    static RopeEnd nearerEnd(std::size_t k, std::size_t n) { return 2 * k <= n - 1 ? RopeEnd::A : RopeEnd::B; }

    // The box's wraps and unwraps in the rope's stats: the bends after the step that no bend
    // before it became (a carried bend counts where the box took it), and the bends before it
    // that became none after. Each count comes with its event, when the world listens: the
    // corners let go of first, then those caught (a line released onto the tile behind).
    static void tally(Rope& rope, const Nodes& before, const Nodes& after, const Box<T>& from, const Box<T>& to) {
        auto moved = [&](const PolyNode<T>& q) { return q.onBox ? targetOf(q.p, from, to) : q.p; };
        auto hasBend = [](const Nodes& n, Vec2<T> p) {
            for (std::size_t k = 1; k + 1 < n.size(); ++k)
                if (n[k].p == p) return true;
            return false;
        };
        for (std::size_t i = 1; i + 1 < before.size(); ++i) {
            if (hasBend(after, moved(before[i]))) continue;
            ++rope.stats_.unwraps;
            if (rope.log_) rope.logBend(EventKind::Unwrapped, nearerEnd(i, before.size()), before[i].p);
        }
        for (std::size_t k = 1; k + 1 < after.size(); ++k) {
            bool was = false;
            for (std::size_t i = 1; i + 1 < before.size() && !was; ++i) was = moved(before[i]) == after[k].p;
            if (was) continue;
            ++rope.stats_.wraps;
            if (rope.log_) rope.logBend(EventKind::Wrapped, nearerEnd(k, after.size()), after[k].p);
        }
    }

    static void extract(const Rope& rope, Nodes& nodes) {
        nodes.clear();
        nodes.push_back({rope.a_.position, 0});
        for (std::size_t i = 0; i < rope.bends_.size(); ++i)
            nodes.push_back({rope.bends_[i].point, rope.bends_[i].side});
        nodes.push_back({rope.b_.position, 0});
    }

    // What moves with the box: bends on its corners, a hooked end on any face, a free end on its
    // top face (it rests there; a free end on a side face only touches it). A driven end is never
    // carried: the game moves it, and the box pushes it when it runs into it.
    static bool carries(const Particle<T>& p, const Box<T>& from) {
        switch (p.kind) {
        case EndKind::Hooked:
            return onBoundary(from, p.position);
        case EndKind::Free:
            return onTop(from, p.position);
        case EndKind::Driven:
            return false;
        }
        return false;
    }
    static void markCarried(const Rope& rope, Nodes& n, const Box<T>& from) {
        for (std::size_t i = 1; i + 1 < n.size(); ++i) n[i].onBox = cornerIndex(from, n[i].p) >= 0;
        n.front().onBox = carries(rope.a_, from);
        n.back().onBox = carries(rope.b_, from);
    }

    // Where a carried point goes: a corner to the same corner, a point on a face to the same face
    // exactly (never a rounding inside it), the coordinate along the face moved and kept on it.
    static Vec2<T> targetOf(Vec2<T> p, const Box<T>& from, const Box<T>& to) {
        const int k = cornerIndex(from, p);
        if (k >= 0) return cornerOf(to, k);
        auto axis = [](T v, T flo, T fhi, T tlo, T thi) {
            if (v == flo) return tlo;
            if (v == fhi) return thi;
            return maxOf(tlo, minOf(thi, v + (tlo - flo)));
        };
        return {axis(p.x, from.lo.x, from.hi.x, to.lo.x, to.hi.x), axis(p.y, from.lo.y, from.hi.y, to.lo.y, to.hi.y)};
    }

    // Where a carried node let go of the line during the motion: the line then lay on the line
    // through `pivot` along `ray`, so only what lies strictly on the node's start side of that
    // line was swept while it held the line (the carried segments move parallel to themselves).
    struct Cutoff {
        Vec2<T> node{}; ///< the node's point before the step, px
        Vec2<T> pivot{};
        Dir<T> ray{};
    };
    struct Cutoffs {
        static constexpr int kMax = 16; // releases one box step records; more is a rope wound round
        Cutoff at[kMax];
        int count = 0;
        bool add(const Cutoff& c) {
            if (count == kMax) return false;
            at[count++] = c;
            return true;
        }
        // Was point c swept while the node at p (before the step) still held the line?
        bool before(Vec2<T> p, Vec2<T> c) const {
            for (int k = 0; k < count; ++k)
                if (at[k].node == p &&
                    crossSign(at[k].ray, dirOf(c, at[k].pivot)) != crossSign(at[k].ray, dirOf(p, at[k].pivot)))
                    return false;
            return true;
        }
    };

    // 1. What the box carries moves rigidly: the path of each carried point and the area each
    // carried segment (along a face) sweeps, while they hold the line, must meet no other solid,
    // or the line or the end is crushed between the box and it. `n` is the rope before the step.
    static bool pathsClear(const Nodes& n, const TileMap& map, const Box<T>& from, const Box<T>& to,
                           const BoxSet<T>& others, const Cutoffs& cut, Trap<T>& trap) {
        for (std::size_t u = 0; u < n.size(); ++u) {
            if (!n[u].onBox) continue;
            const bool end = u == 0 || u + 1 == n.size();
            trap = {end ? CutReason::EndCrushed : CutReason::LineCrushed, n[u].p};
            if (!pathClear(n[u].p, map, from, to, others, cut, trap)) return false;
            if (u + 1 < n.size() && n[u + 1].onBox && !sweptClear(n[u].p, n[u + 1].p, map, from, to, others, cut, trap))
                return false;
        }
        return true;
    }

    // Does point a's path, while it holds the line, enter a tile or another box?
    static bool pathClear(Vec2<T> a, const TileMap& map, const Box<T>& from, const Box<T>& to, const BoxSet<T>& others,
                          const Cutoffs& cut, Trap<T>& trap) {
        const Vec2<T> a1 = targetOf(a, from, to);
        if (segmentMeetsBoxes(a, a1, others)) {
            (void)crushPoint(a, a1, to, others, trap.point);
            return false;
        }
        const Entry<T> entry = firstSolidEntry(map, a, a1);
        if (!entry.hit || !cut.before(a, entry.stop)) return true;
        trap.point = entry.stop;
        return false;
    }

    // Does the quad a, b, b1, a1 (segment a–b carried to a1–b1) stay clear of the tiles and the
    // other boxes, up to where either end lets go? The paths are pathClear's; past them a solid
    // meeting the quad has a convex corner in it, off the edge a–b the rope lies on now.
    static bool sweptClear(Vec2<T> a, Vec2<T> b, const TileMap& map, const Box<T>& from, const Box<T>& to,
                           const BoxSet<T>& others, const Cutoffs& cut, Trap<T>& trap) {
        const Vec2<T> a1 = targetOf(a, from, to), b1 = targetOf(b, from, to);
        bool hit = false;
        auto test = [&](Vec2<T> c) {
            if (hit || orientSign(a, b, c) == 0 || !cut.before(a, c) || !cut.before(b, c)) return;
            if (inTriangle(a, b, b1, c) || inTriangle(a, b1, a1, c)) {
                hit = true;
                trap.point = c;
            }
        };
        const int ts = map.tileSize();
        auto tile = [&](int vx, int vy) { test(Vec2<T>{tileCoord<T>(vx, ts), tileCoord<T>(vy, ts)}); };
        forEachCornerNear(map, a, b, b1, tile);
        forEachCornerNear(map, a, b1, a1, tile);
        const bool onTile = hit;
        others.forEach([&](const Box<T>& o) {
            Vec2<T> cs[4];
            cornersOf(o, cs);
            for (const Vec2<T>& c : cs) test(c);
        });
        if (hit && !onTile) (void)crushPoint(a1, b1, to, others, trap.point);
        return !hit;
    }

    // Is c in the closed triangle p, q, r (either winding)?
    static bool inTriangle(Vec2<T> p, Vec2<T> q, Vec2<T> r, Vec2<T> c) {
        const int s0 = orientSign(p, q, c), s1 = orientSign(q, r, c), s2 = orientSign(r, p, c);
        const bool neg = s0 < 0 || s1 < 0 || s2<0, pos = s0> 0 || s1 > 0 || s2 > 0;
        return !(neg && pos) && orientSign(p, q, r) != 0;
    }

    // Writes the polyline back (false when the bends do not fit the rope's store).
    static bool store(Rope& rope, const Nodes& nodes) {
        if (nodes.size() - 2 > rope.bends_.max_size()) return false;
        rope.a_.position = nodes.front().p;
        rope.b_.position = nodes.back().p;
        bool same = nodes.size() - 2 == rope.bends_.size();
        for (std::size_t i = 1; same && i + 1 < nodes.size(); ++i)
            same = rope.bends_[i - 1].point == nodes[i].p && rope.bends_[i - 1].side == nodes[i].side;
        if (same) return true;
        rope.bends_.clear();
        T inner = ScalarTraits<T>::fromInt(0);
        for (std::size_t i = 1; i + 1 < nodes.size(); ++i) {
            UMIROPE_ASSERT(nodes[i].side == 1 || nodes[i].side == -1,
                           "the box step stores a bend whose side is +1 or -1");
            rope.bends_.push_back(Bend<T>{nodes[i].p, static_cast<std::int8_t>(nodes[i].side)});
            if (i >= 2) inner = inner + umirope::length(nodes[i].p - nodes[i - 1].p, rope.metric_);
        }
        rope.inner_ = inner;
        ++rope.chainGen_;
        rope.resetQuick();
        return true;
    }

    // Where push() will put each end the box reaches (step 3), for the sweeps of step 2 and the
    // corner paths of step 4 (planPush).
    struct Push {
        int axis = -1;    // 0 x, 1 y; −1: the box never reaches the end
        Vec2<T> target{}; // onto the leading face, along the axis
        double met = 0.0; // when the face meets it, in fractions of the motion (it stands till then)
        const Vec2<T>* to() const { return axis >= 0 ? &target : nullptr; }
    };
    struct Pushes {
        Push a, b;
    };

    // The ends box `at` carried or pushed, as events (the world keeps each end's last of a frame).
    static void logEnds(Rope& rope, std::size_t at, bool carriedA, bool carriedB, const Pushes& pushes) {
        for (const RopeEnd e : {RopeEnd::A, RopeEnd::B}) {
            const bool carried = e == RopeEnd::A ? carriedA : carriedB;
            const bool pushed = (e == RopeEnd::A ? pushes.a : pushes.b).axis >= 0;
            if (!carried && !pushed) continue;
            RopeEvent<T> ev;
            ev.kind = carried ? EventKind::EndCarried : EventKind::EndPushed;
            ev.end = e;
            ev.point = (e == RopeEnd::A ? rope.a_ : rope.b_).position;
            ev.box = EventLog<T>::boxAt(at);
            rope.log_->add(ev);
        }
    }

    // 2. Each run of carried nodes moves rigidly; the segments from its first and last nodes to
    // their fixed neighbours sweep about those neighbours, through everything but the box itself
    // (its other corners catch the rope in step 4, by their own paths, and in boxFrameWraps).
    static bool moveRuns(Nodes& n, const TileMap& map, const Box<T>& from, const Box<T>& to, const BoxSet<T>& others,
                         int& budget, Cutoffs& cut, const Pushes& pushes) {
        for (std::size_t i = 0; i < n.size(); ++i) {
            if (!n[i].onBox) continue;
            std::size_t first = i, last = i;
            while (last + 1 < n.size() && n[last + 1].onBox) ++last;
            Released released;
            if (!sweepRun(n, first, last, map, from, to, others, budget, released, cut)) return false;
            if (last < first) { // every bend of the run was released
                i = first == 0 ? 0 : first - 1;
                continue;
            }
            const Vec2<T> firstFrom = n[first].p, lastFrom = n[last].p;
            for (std::size_t k = first; k <= last; ++k) n[k].p = targetOf(n[k].p, from, to);
            // Seen from the box, an outer segment turns from where it started, or from where it
            // released the run's bend next to it (then it ran along that bend's line).
            if (last + 1 < n.size() &&
                !boxFrameWraps(n, last, true, released.hasB ? released.b : dirOf(n[last + 1].p, lastFrom), lastFrom,
                               from, to, map, others, budget, last + 2 == n.size() ? pushes.b.to() : nullptr))
                return false;
            // Toward B the wraps and unwraps lie past the run; toward A, before it: they move it.
            const std::size_t size = n.size();
            if (first >= 1 &&
                !boxFrameWraps(n, first, false, released.hasA ? released.a : dirOf(n[first - 1].p, firstFrom),
                               firstFrom, from, to, map, others, budget, first == 1 ? pushes.a.to() : nullptr))
                return false;
            // On past the run: its nodes stand where the box put them.
            i = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(last + n.size()) -
                                         static_cast<std::ptrdiff_t>(size));
        }
        return true;
    }

    // The sweeps of run first..last's two outer segments. A run's outer bend is released where the
    // line leaves it during the motion, not where the box ends up: when its segment reaches the
    // run's next node's direction (both move with the box), or, for a lone bend, when the two
    // sweeps each reach the line between its two fixed neighbours. On return first..last is what is
    // left of the run (last < first: none).
    // The direction, seen from the box, from a run's outer node toward the bend it last released
    // on each side (the line ran there at the release).
    struct Released {
        Dir<T> a{}, b{};
        bool hasA = false, hasB = false;
    };

    static bool sweepRun(Nodes& n, std::size_t& first, std::size_t& last, const TileMap& map, const Box<T>& from,
                         const Box<T>& to, const BoxSet<T>& others, int& budget, Released& released, Cutoffs& cut) {
        Dir<T> rayB{}, rayA{};
        bool lonelyB = false, lonelyA = false;
        // The side whose outer bend lets go first sweeps first: the other then sees the run as it
        // is after that release (two sides' releases can leave one lone bend between them).
        const bool bFirst =
            releaseTime(n, last, true, to.lo - from.lo) <= releaseTime(n, first, false, to.lo - from.lo);
        for (const bool towardB : {bFirst, !bFirst}) {
            if (towardB && last + 1 < n.size() &&
                !sweepOut(n, first, last, true, map, from, to, others, budget, rayB, lonelyB, released.b, released.hasB,
                          cut))
                return false;
            if (!towardB && first >= 1 &&
                !sweepOut(n, first, last, false, map, from, to, others, budget, rayA, lonelyA, released.a,
                          released.hasA, cut))
                return false;
        }
        if (lonelyA && lonelyB) { // a lone bend both sweeps let go of
            if (!cut.add(Cutoff{n[first].p, n[first - 1].p, rayA})) return false;
            n.erase(n.begin() + static_cast<std::ptrdiff_t>(first));
            last = first - 1;
            return true;
        }
        // Only one sweep reached the line (the other's pivot moved meanwhile): that sweep goes on.
        if (lonelyB) {
            TowardB<T> right{n, last, budget};
            if (!sweepLeg(right, map, n[last].p, targetOf(n[last].p, from, to), others, &rayB)) return false;
        }
        if (lonelyA) {
            const std::size_t size = n.size();
            TowardA<T> left{n, first, budget};
            if (!sweepLeg(left, map, n[first].p, targetOf(n[first].p, from, to), others, &rayA)) return false;
            last = last + n.size() - size;
        }
        return true;
    }

    // When, in [0, 1] of the step, the outer bend at `at` (toward B: the run's last) would let go
    // about its fixed neighbour as the run moves by d, if no other event came first (infinity:
    // never). Only orders the two sides' sweeps, so double suffices: each sweep is exact.
    static double releaseTime(const Nodes& n, std::size_t at, bool towardB, Vec2<T> d) {
        const double never = std::numeric_limits<double>::infinity();
        if (at == 0 || at + 1 >= n.size()) return never;
        const std::size_t in = towardB ? at - 1 : at + 1, out = towardB ? at + 1 : at - 1;
        if (!n[in].onBox || n[out].onBox) return never;
        const auto v = [](Vec2<T> p) {
            return Vec2<double>{ScalarTraits<T>::toFloat(p.x), ScalarTraits<T>::toFloat(p.y)};
        };
        const Vec2<double> m = v(n[at].p), r = v(n[in].p) - m, w = v(n[out].p) - m, dd = v(d);
        const double den = r.x * dd.y - r.y * dd.x;
        if (den == 0.0) return never;
        const double t = (r.x * w.y - r.y * w.x) / den;
        return t >= 0.0 && t <= 1.0 ? t : never;
    }

    // Seen from the box, the run's outer corner k (n[at]) holds its segment to the fixed
    // neighbour F, which moves by −d. When F's path crosses the line of a face at k beyond the
    // face's other corner j, the segment lies along that face and j catches it: the earliest such
    // time t in [0, 1], and the segment's direction from F then (from j toward k). In double: it
    // orders the catch against the sweep's own events (the result is judged exactly).
    static bool faceCatch(const Nodes& n, std::size_t at, bool towardB, const Box<T>& from, const Box<T>& to,
                          Dir<T>& ray, double& t) {
        const int k = cornerIndex(from, n[at].p);
        if (k < 0 || (towardB ? at + 1 >= n.size() : at == 0)) return false;
        const Vec2<T> f = n[towardB ? at + 1 : at - 1].p;
        if (cornerIndex(from, f) >= 0) return false;
        const Vec2<double> d = doublesOf(to.lo) - doublesOf(from.lo), fd = doublesOf(f),
                           k0 = doublesOf(cornerOf(from, k)), in = doublesOf(cornerOf(from, (k + 2) & 3));
        bool found = false;
        for (const int j : {(k + 1) & 3, (k + 3) & 3}) {
            const Vec2<double> j0 = doublesOf(cornerOf(from, j));
            const int o = j0.y == k0.y ? 1 : 0, a = 1 - o; // the face's line is coordinate o = k0's
            auto c = [](Vec2<double> p, int i) { return i == 0 ? p.x : p.y; };
            const double inward = c(in, o) > c(k0, o) ? 1.0 : -1.0, dO = c(d, o);
            if (!((c(fd, o) - c(k0, o)) * inward <= 0.0 && -dO * inward > 0.0)) continue;
            const double tc = (c(fd, o) - c(k0, o)) / dO;
            const double beyond = (c(fd, a) - c(d, a) * tc - c(j0, a)) * (c(j0, a) - c(k0, a));
            if (!(tc >= 0.0 && tc <= 1.0 && beyond > 0.0) || (found && !(tc < t))) continue;
            found = true;
            t = tc;
            ray = dirOf(cornerOf(from, k), cornerOf(from, j));
        }
        return found;
    }

    // When the node at `at` would let go of the line (releaseTime for a run's outer bend; for a
    // lone bend, when it crosses the line between its two neighbours; never for an end).
    static double releaseAt(const Nodes& n, std::size_t at, bool towardB, bool inRun, Vec2<T> d) {
        if (at == 0 || at + 1 >= n.size()) return std::numeric_limits<double>::infinity();
        if (inRun) return releaseTime(n, at, towardB, d);
        const Vec2<double> m = doublesOf(n[at].p), b = doublesOf(n[at - 1].p), l = doublesOf(n[at + 1].p) - b;
        const double den = crossOf(doublesOf(d), l), t = den == 0.0 ? -1.0 : -crossOf(m - b, l) / den;
        return t >= 0.0 && t <= 1.0 ? t : std::numeric_limits<double>::infinity();
    }

    // One outer segment's sweep (toward B: the run's last node moving about the node after it; else
    // its first node about the node before), releasing the run's outer bends on the way. `lonely`:
    // the sweep stopped where a lone bend's line runs straight (sweepRun decides); `ray` is there.
    static bool sweepOut(Nodes& n, std::size_t& first, std::size_t& last, bool towardB, const TileMap& map,
                         const Box<T>& from, const Box<T>& to, const BoxSet<T>& others, int& budget, Dir<T>& ray,
                         bool& lonely, Dir<T>& frameRay, bool& hasFrameRay, Cutoffs& cut) {
        bool resumed = false;
        for (;;) {
            std::size_t& at = towardB ? last : first;
            const bool bend = at > 0 && at + 1 < n.size();
            SweepStop<T> stop;
            Vec2<T> across{};
            if (bend && first < last) {
                stop.ray = towardB ? dirOf(n[at - 1].p, n[at].p) : dirOf(n[at + 1].p, n[at].p);
            } else if (bend) {
                across = towardB ? n[at - 1].p : n[at + 1].p;
                stop.point = &across;
            }
            // Seen from the box, the segment may lie onto a face and catch its next corner before
            // the line lets go of this node: the sweep stops there (a tie goes to the catch: the
            // line along a tile's face meets the box's face on the same line) and boxFrameWraps
            // takes the rest of the motion from that corner.
            double catchAt = 2.0;
            Dir<T> catchRay{};
            const bool catches = !resumed && faceCatch(n, at, towardB, from, to, catchRay, catchAt) &&
                                 catchAt <= releaseAt(n, at, towardB, first < last, to.lo - from.lo);
            if (catches) stop = SweepStop<T>{nullptr, catchRay};
            const Vec2<T> s = n[at].p, e = targetOf(s, from, to);
            const Dir<T>* start = resumed ? &ray : nullptr;
            SweepStop<T>* stopAt = bend || catches ? &stop : nullptr;
            const std::size_t size = n.size();
            if (towardB) {
                TowardB<T> right{n, last, budget};
                if (!sweepLeg(right, map, s, e, others, start, stopAt)) return false;
            } else {
                TowardA<T> left{n, first, budget};
                if (!sweepLeg(left, map, s, e, others, start, stopAt)) return false;
                last = last + n.size() - size;
            }
            if (!stop.reached || catches) return true;
            ray = stop.at;
            if (stop.point) {
                lonely = true;
                return true;
            }
            if (!cut.add(Cutoff{n[at].p, towardB ? n[at + 1].p : n[at - 1].p, stop.ray})) return false;
            frameRay = towardB ? dirOf(n[at].p, n[at - 1].p) : dirOf(n[at].p, n[at + 1].p);
            hasFrameRay = true;
            n.erase(n.begin() + static_cast<std::ptrdiff_t>(at));
            --last; // toward B, `at` is `last` itself; toward A, `first` now names the next node
            resumed = true;
        }
    }

    // A bend the rope no longer turns round, the way it stores, is released: the rope runs
    // straight from the point before to the point after, and the sweep of that segment from the
    // released corner to the point after wraps what lies between (the corner itself again, when
    // the straight line would cross its solid). The point after may then be loose in turn.
    static bool releaseLoose(Nodes& n, const TileMap& map, const BoxSet<T>& every, int& budget) {
        for (int guard = 0; guard < 256; ++guard) {
            std::size_t at = 0;
            for (std::size_t k = 1; k + 1 < n.size() && at == 0; ++k)
                if (orientSign(n[k - 1].p, n[k].p, n[k + 1].p) != n[k].side) at = k;
            if (at == 0) return true;
            const Vec2<T> from = n[at].p, to = n[at + 1].p;
            TowardA<T> left{n, at, budget};
            if (!sweepLeg(left, map, from, to, every)) return false;
            // The moving point reached the point after: it is that point now.
            n.erase(n.begin() + static_cast<std::ptrdiff_t>(at));
        }
        return false;
    }

    // 3. Ends the box ran over (inside the area it swept, not merely where it now stands: a
    // fast box passes over an end in one step): pushed to its leading face along the axis they
    // met it by, moving with the box on that axis (at its velocity d for the frame), as `pushes`
    // planned them from the rope the step found. An end pinned against a wall stays in: trapped.
    // Ends the box carried are not pushed (none planned): they rode on its face.
    static bool push(Rope& rope, const TileMap& map, const Box<T>& to, Vec2<T> d, const BoxSet<T>& others,
                     const Pushes& pushes, Trap<T>& trap) {
        for (const RopeEnd e : {RopeEnd::A, RopeEnd::B}) {
            const Push& plan = e == RopeEnd::A ? pushes.a : pushes.b;
            if (plan.axis < 0) continue;
            Particle<T>& p = e == RopeEnd::A ? rope.a_ : rope.b_;
            rope.moveEnd(e, plan.target, &map, nullptr, others);
            trap.point = p.position;
            if (segmentMeetsOpenBox(p.position, p.position, to)) return false; // pinned: trapped
            const Vec2<T> v = p.velocity();
            p.previous = p.position - (plan.axis == 0 ? Vec2<T>{d.x, v.y} : Vec2<T>{v.x, d.y});
        }
        return true;
    }

    // How the box's motion pushes an end at q (its segment running to `next`): onto its leading
    // face along the axis it met it by, or not at all (axis −1) when the box never reaches q.
    static Push planPush(Vec2<T> q, Vec2<T> next, const Box<T>& from, const Box<T>& to) {
        const Vec2<T> d = to.lo - from.lo;
        Push plan;
        double enter = 0.0;
        plan.axis = entryAxis(q, next, d, from, segmentMeetsOpenBox(q, q, to), enter);
        plan.met = std::clamp(enter, 0.0, 1.0);
        if (plan.axis >= 0)
            plan.target = plan.axis == 0 ? Vec2<T>{d.x > T{} ? to.hi.x : to.lo.x, q.y}
                                         : Vec2<T>{q.x, d.y > T{} ? to.hi.y : to.lo.y};
        return plan;
    }

    // Seen from the box, a point q moves by −d. The axis (0 x, 1 y) of the face through which that
    // motion enters the open box `from` (the slab entered last), or −1 when it never does. In
    // double: whether a box grazing an end pushes it is physics, not safety (the check at the end
    // judges the rope exactly). `inside`: q ends inside the box, so it surely met it. Both slabs
    // entered at once (q at a corner, or the motion through one): the face its segment to `next`
    // leaves outward pushes it, so the segment stays out of the box.
    static int entryAxis(Vec2<T> q, Vec2<T> next, Vec2<T> d, const Box<T>& from, bool inside, double& entry) {
        using S = ScalarTraits<T>;
        auto f = [](T v) { return S::toDouble(v); };
        double enter = -1e300, leave = 1e300, entered[2] = {-1e300, -1e300};
        int axis = -1;
        for (int k = 0; k < 2; ++k) {
            const double qk = f(k == 0 ? q.x : q.y), dk = -f(k == 0 ? d.x : d.y);
            const double lo = f(k == 0 ? from.lo.x : from.lo.y), hi = f(k == 0 ? from.hi.x : from.hi.y);
            if (dk == 0.0) {
                if (!(lo < qk && qk < hi)) return -1;
                continue;
            }
            double t0 = (lo - qk) / dk, t1 = (hi - qk) / dk;
            if (t0 > t1) std::swap(t0, t1);
            entered[k] = t0;
            if (t0 > enter) {
                enter = t0;
                axis = k;
            }
            leave = std::min(leave, t1);
        }
        if (axis < 0) return -1;
        if (entered[0] == entered[1]) {
            auto outward = [&](int k) {
                const double dk = k == 0 ? f(d.x) : f(d.y), away = k == 0 ? f(next.x) - f(q.x) : f(next.y) - f(q.y);
                return dk * away > 0.0;
            };
            if (outward(0) != outward(1)) axis = outward(0) ? 0 : 1;
        }
        entry = enter;
        if (inside) return axis;
        return (enter < leave && enter < 1.0 && leave > 0.0) ? axis : -1;
    }

    // 4. Corners whose paths cross a segment: the earliest crossing is wrapped, then the next.
    static bool wrapCorners(Nodes& n, const Nodes& before, const TileMap& map, const Box<T>& from, const Box<T>& to,
                            const BoxSet<T>& others, int& budget, const Pushes& pushes) {
        for (int guard = 0; guard < 64; ++guard) {
            int corner = -1;
            std::size_t seg = 0;
            double best = 2.0;
            for (int k = 0; k < 4; ++k) {
                const Vec2<T> c0 = cornerOf(from, k), c1 = cornerOf(to, k);
                if (c0 == c1 || trails(from, to, k)) continue;
                for (std::size_t u = 0; u + 1 < n.size(); ++u) {
                    if (!standsStill(n, before, u, to)) continue;
                    double t = 0.0;
                    if (!pushesInto(from, k, c0, c1, n[u].p, n[u + 1].p, u == 0, u + 2 == n.size(), t)) continue;
                    const EndPath a{u == 0 ? before.front().p : n[u].p, n[u].p, u == 0 ? pushes.a.met : 0.0};
                    const EndPath b{u + 2 == n.size() ? before.back().p : n[u + 1].p, n[u + 1].p,
                                    u + 2 == n.size() ? pushes.b.met : 0.0};
                    if ((!(a.p0 == a.p1) || !(b.p0 == b.p1)) && !crossesMoving(c0, c1, a, b, t)) continue;
                    if (!(t < best)) continue;
                    best = t;
                    corner = k;
                    seg = u;
                }
            }
            if (corner < 0) return true;
            if (!wrapOne(n, map, from, to, corner, seg, others, budget)) return false;
        }
        return false;
    }

    // No segment the step found in place, between two nodes it did not carry, may lie across the
    // area the box swept: a corner path exactly through a bend wraps nothing, and the face behind
    // it would pass through the line (two boxes closing on it). The line is crushed there.
    static bool sweepMissesStillSegments(const Nodes& n, const Nodes& before, const TileMap& map, const Box<T>& from,
                                         const Box<T>& to, const BoxSet<T>& others, Trap<T>& trap) {
        Vec2<T> hull[8], cf[4], ct[4];
        cornersOf(from, cf);
        cornersOf(to, ct);
        std::copy(cf, cf + 4, hull);
        std::copy(ct, ct + 4, hull + 4);
        const Box<T> swept = unite(from, to);
        for (std::size_t u = 0; u + 1 < n.size(); ++u) {
            bool still = false;
            for (std::size_t i = 0; i + 1 < before.size() && !still; ++i)
                still =
                    !before[i].onBox && !before[i + 1].onBox && before[i].p == n[u].p && before[i + 1].p == n[u + 1].p;
            if (still && meetsOpenHull(n[u].p, n[u + 1].p, hull)) {
                trap = {CutReason::LineCrushed, n[u].p};
                (void)crushPoint(n[u].p, n[u + 1].p, to, others, trap.point);
                return false;
            }
            // A box sliding along its own face's line, flush on a wall, passes over a line lying
            // in that seam however far it goes in one step.
            if (still && (from.lo.x == to.lo.x || from.lo.y == to.lo.y) &&
                inSeam(n[u].p, n[u + 1].p, map, BoxSet<T>{std::span<const Box<T>>(&swept, 1)})) {
                trap = {CutReason::InSeam, n[u].p};
                return false;
            }
        }
        return true;
    }

    // Where segment a–b is crushed, for the cut's report: a point of it in `to` and in another
    // box both (closed), where the two met (true); else, if any, a point of it in `to` (false;
    // `at` as it was when neither). In double: a place, no decision.
    static bool crushPoint(Vec2<T> a, Vec2<T> b, const Box<T>& to, const BoxSet<T>& others, Vec2<T>& at) {
        bool met = false;
        auto clipInto = [&](const Box<T>& x, const Box<T>& y) {
            const Box<T> both{{maxOf(x.lo.x, y.lo.x), maxOf(x.lo.y, y.lo.y)},
                              {minOf(x.hi.x, y.hi.x), minOf(x.hi.y, y.hi.y)}};
            if (both.hi.x < both.lo.x || both.hi.y < both.lo.y) return false;
            double t0 = 0.0, t1 = 1.0;
            if (!clipSegment(a, b, both, t0, t1)) return false;
            const double t = 0.5 * (t0 + t1);
            using S = ScalarTraits<T>;
            auto lerp = [&](T u, T v) {
                return S::fromFloat(static_cast<float>(S::toDouble(u) + t * (S::toDouble(v) - S::toDouble(u))));
            };
            const Vec2<T> p{lerp(a.x, b.x), lerp(a.y, b.y)};
            at = {minOf(maxOf(p.x, both.lo.x), both.hi.x), minOf(maxOf(p.y, both.lo.y), both.hi.y)};
            return true;
        };
        others.forEach([&](const Box<T>& o) { met = met || clipInto(to, o); });
        if (!met) (void)clipInto(to, to);
        return met;
    }

    // The part t0..t1 (fractions of a–b) of segment a–b inside the closed box, in double; false
    // when it misses.
    static bool clipSegment(Vec2<T> a, Vec2<T> b, const Box<T>& box, double& t0, double& t1) {
        using S = ScalarTraits<T>;
        const double p[2] = {S::toDouble(a.x), S::toDouble(a.y)}, q[2] = {S::toDouble(b.x), S::toDouble(b.y)};
        const double lo[2] = {S::toDouble(box.lo.x), S::toDouble(box.lo.y)};
        const double hi[2] = {S::toDouble(box.hi.x), S::toDouble(box.hi.y)};
        for (int k = 0; k < 2; ++k) {
            const double d = q[k] - p[k];
            if (d == 0.0) {
                if (p[k] < lo[k] || hi[k] < p[k]) return false;
                continue;
            }
            double u = (lo[k] - p[k]) / d, v = (hi[k] - p[k]) / d;
            if (u > v) std::swap(u, v);
            t0 = std::max(t0, u);
            t1 = std::min(t1, v);
        }
        return t0 <= t1;
    }

    // Does the closed segment a–b meet the open convex hull of the 8 points? Separating lines of a
    // segment and a convex polygon: the segment's own line, or a line through two hull points.
    static bool meetsOpenHull(Vec2<T> a, Vec2<T> b, const Vec2<T> (&h)[8]) {
        auto oneSide = [&](Vec2<T> p, Vec2<T> q, int& side) {
            side = 0;
            for (const Vec2<T>& c : h) {
                const int o = orientSign(p, q, c);
                if (o != 0 && side != 0 && o != side) return false;
                if (o != 0) side = o;
            }
            return true;
        };
        int side = 0;
        if (oneSide(a, b, side)) return false;
        for (int i = 0; i < 8; ++i)
            for (int j = i + 1; j < 8; ++j) {
                if (h[i] == h[j] || !oneSide(h[i], h[j], side) || side == 0) continue;
                if (orientSign(h[i], h[j], a) != side && orientSign(h[i], h[j], b) != side) return false;
            }
        return true;
    }

    // Is segment u one the box's step found in place: there before it (not made by releasing a
    // bend on the box, which happened behind the box), or ending at an end it carried or pushed?
    // A segment with an end on the box turns with it: boxFrameWraps judges those.
    static bool standsStill(const Nodes& n, const Nodes& before, std::size_t u, const Box<T>& to) {
        const Vec2<T> a = n[u].p, b = n[u + 1].p;
        // A bend on a corner of `to` rode there; an end the box did not carry only stands there.
        const bool endA = u == 0, endB = u + 2 == n.size();
        if ((!endA && cornerIndex(to, a) >= 0) || (!endB && cornerIndex(to, b) >= 0)) return false;
        // A carried end's segment turns with the box (boxFrameWraps); a pushed end's stands in place.
        if ((u == 0 && before.front().onBox) || (u + 2 == n.size() && before.back().onBox)) return false;
        if ((u == 0 && !(a == before.front().p)) || (u + 2 == n.size() && !(b == before.back().p))) return true;
        for (std::size_t i = 0; i + 1 < before.size(); ++i)
            if (before[i].p == a && before[i + 1].p == b) return true;
        return false;
    }

    // Does corner k trail the motion (the motion points into the box's quadrant at it)? Its path
    // then lies in the area the box sweeps, so a segment it crosses either met the box first
    // (the leading corners catch it) or passed through the corner itself, as a bend just
    // released there does: no push either way.
    static bool trails(const Box<T>& from, const Box<T>& to, int k) {
        const int dx = compareOf(to.lo.x, from.lo.x), dy = compareOf(to.lo.y, from.lo.y);
        const int qx = (k == 0 || k == 3) ? 1 : -1, qy = k < 2 ? 1 : -1; // the quadrant's signs
        return dx * qx >= 0 && dy * qy >= 0;
    }

    // Does corner k's path c0 → c1 push into the segment a–b: cross it strictly inside, or start
    // on it and move off it away from the box? t is where along the path, for ordering.
    static bool pushesInto(const Box<T>& from, int k, Vec2<T> c0, Vec2<T> c1, Vec2<T> a, Vec2<T> b, bool endA,
                           bool endB, double& t) {
        const int o0 = orientSign(a, b, c0), o1 = orientSign(a, b, c1);
        if (o1 == 0 || o0 == o1) return false;
        // A path through a rope's end meets the segment there when the segment leaves the end on
        // the box's side of the path: the line wraps the corner past the end. Through a bend it
        // wraps nothing (sweepMissesStillSegments judges that).
        const int sa = orientSign(c0, c1, a), sb = orientSign(c0, c1, b);
        const int boxSide = orientSign(c0, c1, cornerOf(from, (k + 2) & 3));
        // (A path that starts on the end, the end left at the corner, meets it there too.)
        auto through = [&](Vec2<T> p) { return p == c0 || dotSign(dirOf(p, c0), dirOf(c1, p)) > 0; };
        const bool atEnd = boxSide != 0 && ((sa == 0 && endA && sb == boxSide && through(a)) ||
                                            (sb == 0 && endB && sa == boxSide && through(b)));
        if (sa * sb >= 0 && !atEnd) return false;
        if (o0 == 0 && orientSign(a, b, cornerOf(from, (k + 2) & 3)) != -o1) return false;
        using S = ScalarTraits<T>;
        auto f = [](T v) { return S::toDouble(v); };
        const double ux = f(b.x) - f(a.x), uy = f(b.y) - f(a.y);
        const double d0 = ux * (f(c0.y) - f(a.y)) - uy * (f(c0.x) - f(a.x));
        const double d1 = ux * (f(c1.y) - f(a.y)) - uy * (f(c1.x) - f(a.x));
        t = d0 == d1 ? 0.0 : d0 / (d0 - d1);
        return true;
    }

    // A segment end's path over the motion: at p0 until `start` (when the box's face meets it),
    // then straight to p1 at the motion's end (an end the box pushed; one it did not: p0 == p1).
    struct EndPath {
        Vec2<T> p0{}, p1{};
        double start = 0.0;
        Vec2<double> at(double t) const {
            const Vec2<double> a = doublesOf(p0), b = doublesOf(p1);
            if (!(t > start)) return a;
            return start < 1.0 ? a + (b - a) * ((t - start) / (1.0 - start)) : b;
        }
    };

    // A segment with an end the box pushed moved with it, while the corner went c0 → c1. Does
    // the corner cross it strictly inside, at a time t in [0, 1]? A corner that passes the pushed
    // end as its face slides by only touches the end: the end stands until the face meets it,
    // then rides it. Each piece of the motion (split where each end starts to move) is linear in
    // every point, so the corner's side of the segment is a quadratic there. In double: a
    // physics decision (the check at the end is exact).
    static bool crossesMoving(Vec2<T> c0, Vec2<T> c1, const EndPath& a, const EndPath& b, double& t) {
        const Vec2<double> k0 = doublesOf(c0), k1 = doublesOf(c1);
        double knots[4] = {0.0, a.start, b.start, 1.0};
        std::sort(knots, knots + 4);
        for (int i = 0; i + 1 < 4; ++i) {
            const double t0 = knots[i], t1 = knots[i + 1];
            if (!(t1 > t0) || t0 < 0.0 || t1 > 1.0) continue;
            const Vec2<double> a0 = a.at(t0), b0 = b.at(t0), c = k0 + (k1 - k0) * t0;
            const double span = t1 - t0;
            const Vec2<double> va = (a.at(t1) - a0) * (1.0 / span), vb = (b.at(t1) - b0) * (1.0 / span);
            if (crossesInPiece(b0 - a0, vb - va, c - a0, (k1 - k0) - va, span, t)) {
                t += t0;
                return true;
            }
        }
        return false;
    }

    // u(τ) = u0 + du τ (the segment), w(τ) = w0 + dw τ (the corner from its start): the first τ in
    // [0, span] where the corner lies on the segment strictly inside.
    static bool crossesInPiece(Vec2<double> u0, Vec2<double> du, Vec2<double> w0, Vec2<double> dw, double span,
                               double& t) {
        const double f0 = crossOf(u0, w0), f1 = crossOf(u0, dw) + crossOf(du, w0), f2 = crossOf(du, dw);
        double roots[2];
        int count = 0;
        if (f2 == 0.0) {
            if (f1 != 0.0) roots[count++] = -f0 / f1;
        } else if (const double disc = f1 * f1 - 4.0 * f2 * f0; disc > 0.0) {
            const double q = -0.5 * (f1 + std::copysign(std::sqrt(disc), f1));
            roots[count++] = q / f2;
            if (q != 0.0) roots[count++] = f0 / q;
            if (count == 2 && roots[1] < roots[0]) std::swap(roots[0], roots[1]);
        }
        constexpr double kInside = 1e-9; // of the segment's length: a touch at an end is no crossing
        for (int r = 0; r < count; ++r) {
            const double at = roots[r];
            if (!(at >= 0.0 && at <= span)) continue;
            const Vec2<double> u = u0 + du * at, w = w0 + dw * at;
            const double uu = u.x * u.x + u.y * u.y, s = (u.x * w.x + u.y * w.y) / uu;
            if (uu > 0.0 && s > kInside && s < 1.0 - kInside) {
                t = at;
                return true;
            }
        }
        return false;
    }

    // The corner moving c0 → c1 caught segment seg (a → b): it becomes a bend between them, and
    // each new segment sweeps from the old segment's line to the corner about its fixed end,
    // through everything but the box; then, seen from the box, the new segments turn from the
    // old segment's direction and may lie onto its faces (boxFrameWraps).
    static bool wrapOne(Nodes& n, const TileMap& map, const Box<T>& from, const Box<T>& to, int k, std::size_t seg,
                        const BoxSet<T>& others, int& budget) {
        const Vec2<T> c0 = cornerOf(from, k), c1 = cornerOf(to, k);
        const Vec2<T> a = n[seg].p, b = n[seg + 1].p;
        std::size_t at = seg + 1;
        n.insert(n.begin() + static_cast<std::ptrdiff_t>(at), PolyNode<T>{c0, 0});
        const Dir<T> towardB = dirOf(b, a), towardA = dirOf(a, b);
        TowardA<T> left{n, at, budget};
        if (!sweepLeg(left, map, c0, c1, others, &towardB)) return false;
        TowardB<T> right{n, at, budget};
        if (!sweepLeg(right, map, c0, c1, others, &towardA)) return false;
        n[at].p = c1;
        std::size_t r = at;
        if (!boxFrameWraps(n, r, true, towardB, c0, from, to, map, others, budget)) return false;
        if (!boxFrameWraps(n, at, false, towardA, c0, from, to, map, others, budget)) return false;
        settleSides(n);
        return true;
    }

    // Seen from the box, a segment from its corner at n[at] to the neighbour F (toward B or A)
    // turns as F moves by −d: from `ray` (the segment's direction before, from the corner) to
    // F − n[at]. A neighbouring corner of the box inside that turn, on the corner's side of F's
    // path, catches it: the rope lies along the face between them and bends there, and the turn
    // goes on about the new corner; so does a corner on the ray (the rope lying along the face)
    // when the turn is into the box.
    // The new corner's segment to F then sweeps about F, in the world, from the line it was caught
    // on (F, the new corner and the old one in a row) to where the box leaves it: false when that
    // wraps past the budget.
    static bool boxFrameWraps(Nodes& n, std::size_t at, bool towardB, Dir<T> ray, Vec2<T> was, const Box<T>& from,
                              const Box<T>& to, const TileMap& map, const BoxSet<T>& others, int& budget,
                              const Vec2<T>* pushedTo = nullptr) {
        for (int guard = 0; guard < 4; ++guard) {
            if (towardB ? at + 1 >= n.size() : at == 0) return true;
            // The node's corner, or the face a carried end lies on: its point before the step,
            // the two corners that may catch its segment, and one across the box.
            Vec2<T> k0{};
            int near[2] = {-1, -1}, across = -1;
            if (!frameOf(n[at].p, towardB ? at == 0 : at + 1 == n.size(), was, from, to, k0, near, across)) return true;
            const Vec2<T> f = n[towardB ? at + 1 : at - 1].p;
            if (cornerIndex(to, f) >= 0) return true; // rigid along the box
            // F's path seen from the box: −d; for an end the box pushes, on to its push target
            // (the chord of that path, which sweeps past the same corners).
            const bool pushed = pushedTo != nullptr && (towardB ? at + 2 == n.size() : at == 1);
            const Dir<T> back = pushed ? dirOf(*pushedTo - (to.lo - from.lo), f) : dirOf(from.lo, to.lo);
            const Dir<T> last = dirOf(pushed ? *pushedTo : f, n[at].p);
            const Vec2<T> fEnd = (pushed ? *pushedTo : f) - (to.lo - from.lo); // F's end, seen from `from`
            const int side = crossSign(ray, last);
            if (side == 0) return true;
            const int pivotSide = crossSign(back, dirOf(k0, f));
            int best = -1;
            const bool intoBox = crossSign(ray, dirOf(cornerOf(from, across), k0)) == side;
            for (const int j : near) {
                const Dir<T> kc = dirOf(cornerOf(from, j), k0);
                const int fromRay = crossSign(ray, kc);
                // Ahead in the turn, or on the ray (the rope along the face) turning into the box.
                if (!(fromRay == side || (fromRay == 0 && dotSign(ray, kc) > 0 && intoBox))) continue;
                if (crossSign(kc, last) != side) continue;
                // A corner on F's path (f stands on it, or passes it sliding along the face's line)
                // is where the line, flush along the face, starts to turn in.
                const Vec2<T> cj = cornerOf(from, j);
                const int onPath = crossSign(back, dirOf(cj, f));
                if (pivotSide != 0 && onPath != pivotSide && !(onPath == 0 && onPathOf(f, cj, fEnd))) continue;
                if (best >= 0 && crossSign(dirOf(cornerOf(from, best), k0), kc) == side) continue; // later
                best = j;
            }
            if (best < 0) return true;
            std::size_t ins = towardB ? at + 1 : at;
            const Vec2<T> j0 = cornerOf(from, best);
            n.insert(n.begin() + static_cast<std::ptrdiff_t>(ins), PolyNode<T>{j0, 0});
            const Dir<T> caught = dirOf(k0, j0);
            if (towardB) {
                TowardB<T> right{n, ins, budget};
                if (!sweepLeg(right, map, j0, cornerOf(to, best), others, &caught)) return false;
            } else {
                TowardA<T> left{n, ins, budget};
                if (!sweepLeg(left, map, j0, cornerOf(to, best), others, &caught)) return false;
            }
            n[ins].p = cornerOf(to, best);
            ray = dirOf(j0, k0);
            at = ins;
        }
        return true;
    }

    // Does c, on the line of F's path f → e, lie on the path (f included, e included)?
    static bool onPathOf(Vec2<T> f, Vec2<T> c, Vec2<T> e) {
        return c == f || c == e || (dotSign(dirOf(c, f), dirOf(e, c)) > 0);
    }

    // What boxFrameWraps needs of node p on `to`: a corner k (its point before, its two neighbours
    // and the corner across), or, for an end, the face it lies on (the end's point before, the
    // face's two corners, a corner of the face across). False for neither.
    static bool frameOf(Vec2<T> p, bool end, Vec2<T> was, const Box<T>& from, const Box<T>& to, Vec2<T>& k0,
                        int (&near)[2], int& across) {
        const int k = cornerIndex(to, p);
        if (k >= 0) {
            k0 = cornerOf(from, k);
            near[0] = (k + 1) & 3;
            near[1] = (k + 3) & 3;
            across = (k + 2) & 3;
            return true;
        }
        if (!end || !onBoundary(to, p)) return false;
        // Faces by their corners (cornersOf's order): left 0-3, right 1-2, top 0-1, bottom 3-2.
        const int face = p.x == to.lo.x ? 0 : p.x == to.hi.x ? 1 : p.y == to.lo.y ? 2 : 3;
        static constexpr int kNear[4][2] = {{0, 3}, {1, 2}, {0, 1}, {3, 2}};
        static constexpr int kAcross[4] = {1, 0, 3, 0};
        near[0] = kNear[face][0];
        near[1] = kNear[face][1];
        across = kAcross[face];
        k0 = was; // where the end stood, on the same face of `from`
        return true;
    }

    // Bends made with side 0 take the turn the rope makes there; one with none lies flush and goes.
    static void settleSides(Nodes& n) {
        for (std::size_t k = 1; k + 1 < n.size();) {
            if (n[k].side == 0) n[k].side = orientSign(n[k - 1].p, n[k].p, n[k + 1].p);
            if (n[k].side == 0) {
                n.erase(n.begin() + static_cast<std::ptrdiff_t>(k));
                continue;
            }
            ++k;
        }
    }

    // 5. The rope after the box's step: no segment enters the box or any solid (the exact tile
    // test and every box), no end inside, each bend a convex corner of the scene that the rope
    // turns round strictly the way it stores, with the solid inside the turn.
    static bool holds(const Nodes& n, const TileMap& map, const BoxSet<T>& every, Trap<T>& trap) {
        for (std::size_t u = 0; u + 1 < n.size(); ++u) {
            trap = {CutReason::LineCrushed, n[u].p};
            // Two nodes at one point fold the line onto nothing, unless they are its two ends
            // (a box brought them together: the line is a point, as when an end falls on the
            // other, and the ends' own tests below judge it).
            if (n[u].p == n[u + 1].p) {
                if (n.size() > 2) return false;
                continue;
            }
            if (segmentMeetsBoxes(n[u].p, n[u + 1].p, every) || segmentEntersSolid(map, n[u].p, n[u + 1].p))
                return false;
            trap.reason = CutReason::InSeam;
            if (inSeam(n[u].p, n[u + 1].p, map, every)) return false;
        }
        for (const std::size_t e : {std::size_t{0}, n.size() - 1}) {
            trap = {CutReason::EndPinned, n[e].p};
            if (segmentMeetsBoxes(n[e].p, n[e].p, every) || insideSolid(map, n[e].p)) return false;
            trap.reason = CutReason::InSeam;
            if (inSeam(n[e].p, n[e].p, map, every)) return false;
        }
        for (std::size_t k = 1; k + 1 < n.size(); ++k) {
            trap = {CutReason::Unheld, n[k].p};
            const int turn = orientSign(n[k - 1].p, n[k].p, n[k + 1].p);
            if (turn == 0 || turn != n[k].side || !convexInScene(map, every, n[k].p)) return false;
            if (!solidInsideTurn(map, every, n[k - 1].p, n[k].p, n[k + 1].p)) return false;
        }
        return true;
    }

    // Does the segment a–b lie along a box's face with solid right across it (a tile or another
    // box): in the seam between two solids, which is inside their union, like a crack between
    // tiles? Judged on the overlap moved an ulp across the face.
    static bool inSeam(Vec2<T> a, Vec2<T> b, const TileMap& map, const BoxSet<T>& boxes) {
        bool seam = false;
        boxes.forEach([&](const Box<T>& box) {
            for (int axis = 0; axis < 2 && !seam; ++axis)
                for (int hiFace = 0; hiFace < 2 && !seam; ++hiFace) {
                    auto c = [&](Vec2<T> v, int k) { return k == 0 ? v.x : v.y; };
                    const T face = c(hiFace ? box.hi : box.lo, axis);
                    if (!(c(a, axis) == face) || !(c(b, axis) == face)) continue;
                    const int other = 1 - axis;
                    const T lo = maxOf(minOf(c(a, other), c(b, other)), c(box.lo, other));
                    const T hi = minOf(maxOf(c(a, other), c(b, other)), c(box.hi, other));
                    // A segment overlaps the face's span; a point (an end) lies on the face.
                    if (a == b ? (hi < lo) : !(lo < hi)) continue;
                    // The overlap moved one ulp across the face: does it enter a solid there?
                    const T across = stepUlp(face, hiFace ? 1 : -1);
                    const Vec2<T> q0 = axis == 0 ? Vec2<T>{across, lo} : Vec2<T>{lo, across};
                    const Vec2<T> q1 = axis == 0 ? Vec2<T>{across, hi} : Vec2<T>{hi, across};
                    seam = firstSolidEntry(map, q0, q1).hit || insideSolid(map, q0) || segmentMeetsBoxes(q0, q1, boxes);
                }
        });
        return seam;
    }
};

} // namespace umirope::detail
