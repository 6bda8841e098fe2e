#pragma once
// A moving box's step, for one rope: the box goes from `from` to `to` (a translation) and the
// rope follows, exactly. docs/wrapping.md, "Moving boxes", says why each part keeps the rope out
// of the solid. In order:
//  1. bends on the box's corners move with it; the segments on either side of a run of them
//     sweep about their fixed neighbours (wrap.hpp's sweep, the bend playing the moving end),
//     and a bend the rope no longer turns round is released, its two segments swept straight;
//  2. carry: a locked end on the box's boundary, a free end on its top face, move with it;
//  3. push: an end the box ran over is pushed out through the face it met it by (an end pinned
//     against a wall stays in: trapped);
//  4. wrap: a corner whose path crosses a segment the rope holds becomes a bend, and the two new
//     segments sweep from the old one to the corner, about its ends (so they wrap what lies
//     between, the box itself included);
//  5. check: no segment enters the box or any solid or lies in the seam where a box's face meets
//     another solid, every bend on a convex corner turning round it with solid inside the turn.
//     A rope that fails is trapped: the caller cuts it.
// The rope is worked on as a small polyline (its ends and bends), copied out and back.

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "umirope/detail/boxes.hpp"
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

template <class T, class B>
struct BoxMotion {
    using Rope = BasicRope<T, B>;
    using Nodes = std::vector<PolyNode<T>>;
    static constexpr int kWrapBudget = 256;

    /// Moves the rope with box `at` of `all` from `from` to where all[at] now stands. False when
    /// the box traps the rope (the caller cuts it). `nodes` and `before` are scratch space.
    static bool apply(Rope& rope, const TileMap& map, std::span<const Box<T>> all, std::size_t at, const Box<T>& from,
                      Nodes& nodes, Nodes& before) {
        const Box<T>& to = all[at];
        if (!near(rope, from, to)) return true;
        const BoxSet<T> others{all, at}, every{all};
        extract(rope, nodes);
        before = nodes;
        // Wraps one box step may make, over all its sweeps: a real rope needs a handful; more is a
        // rope the box winds round and round in one step, or sides gone inconsistent: trapped.
        int budget = kWrapBudget;
        if (!moveBends(nodes, map, from, to, others, every, budget)) return false;
        if (!store(rope, nodes)) return false;
        // After the bends: an end carried past a bend that stayed behind would pop it.
        carry(rope, map, from, to, others);
        if (!push(rope, map, from, to, others)) return false;
        extract(rope, nodes);
        if (!wrapCorners(nodes, before, map, from, to, others, budget)) return false;
        if (!holds(nodes, map, to, every)) return false;
        return store(rope, nodes);
    }

    /// After the ropes' own step among the boxes standing still: false when the rope now breaks
    /// the invariants near a box (an end slid into the seam between a box and a wall is the case
    /// the collision alone does not see): the caller cuts it. Ropes no box reaches cost a
    /// bounding-box test per box.
    static bool stillHolds(const Rope& rope, const TileMap& map, std::span<const Box<T>> all, Nodes& nodes) {
        bool close = false;
        for (const Box<T>& b : all) close = close || near(rope, b, b);
        if (!close) return true;
        extract(rope, nodes);
        return holds(nodes, map, all.front(), BoxSet<T>{all});
    }

private:
    // Whether any point of the rope lies in the closed box spanning both positions (a rope
    // farther off cannot be touched: its segments would have to cross the box, which they may
    // not, or pass it by, which a translation cannot change... except through the swept area,
    // which the spanning box covers).
    static bool near(const Rope& rope, const Box<T>& from, const Box<T>& to) {
        Box<T> span{{minOf(from.lo.x, to.lo.x), minOf(from.lo.y, to.lo.y)},
                    {maxOf(from.hi.x, to.hi.x), maxOf(from.hi.y, to.hi.y)}};
        Vec2<T> lo = rope.a_.position, hi = rope.a_.position;
        auto grow = [&](Vec2<T> p) {
            lo = {minOf(lo.x, p.x), minOf(lo.y, p.y)};
            hi = {maxOf(hi.x, p.x), maxOf(hi.y, p.y)};
        };
        grow(rope.b_.position);
        for (std::size_t i = 0; i < rope.bends_.size(); ++i) grow(rope.bends_[i].point);
        return !(hi.x < span.lo.x || span.hi.x < lo.x || hi.y < span.lo.y || span.hi.y < lo.y);
    }

    static void extract(const Rope& rope, Nodes& nodes) {
        nodes.clear();
        nodes.push_back({rope.a_.position, 0});
        for (std::size_t i = 0; i < rope.bends_.size(); ++i)
            nodes.push_back({rope.bends_[i].point, rope.bends_[i].side});
        nodes.push_back({rope.b_.position, 0});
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
            rope.bends_.push_back(Bend<T>{nodes[i].p, static_cast<std::int8_t>(nodes[i].side)});
            if (i >= 2) inner = inner + umirope::length(nodes[i].p - nodes[i - 1].p, rope.metric_);
        }
        rope.inner_ = inner;
        ++rope.chainGen_;
        return true;
    }

    // 2. Ends the box carries: moved by its displacement through everything but the box itself.
    static void carry(Rope& rope, const TileMap& map, const Box<T>& from, const Box<T>& to, const BoxSet<T>& others) {
        for (const RopeEnd e : {RopeEnd::A, RopeEnd::B}) {
            Particle<T>& p = e == RopeEnd::A ? rope.a_ : rope.b_;
            if (!(p.locked ? onBoundary(from, p.position) : onTop(from, p.position))) continue;
            const Vec2<T> was = p.position;
            rope.moveEnd(e, p.position + (to.lo - from.lo), &map, nullptr, others);
            p.previous = p.previous + (p.position - was); // it rides: its own velocity is kept
        }
    }

    // 1. Bends on the box's corners. A run of them moves rigidly; its first and last bends sweep
    // the segments to their fixed neighbours, through everything but the box itself (its other
    // corners catch the rope in step 4, by their own paths). Then loose bends are released.
    static bool moveBends(Nodes& n, const TileMap& map, const Box<T>& from, const Box<T>& to, const BoxSet<T>& others,
                          const BoxSet<T>& every, int& budget) {
        constexpr std::size_t kRun = 64; // a run longer than this (a rope wound round the box) is trapped
        Vec2<T> target[kRun];
        for (std::size_t i = 1; i + 1 < n.size(); ++i) {
            if (cornerIndex(from, n[i].p) < 0) continue;
            std::size_t j = i;
            while (j + 2 < n.size() && cornerIndex(from, n[j + 1].p) >= 0) ++j;
            if (j - i + 1 > kRun) return false;
            for (std::size_t k = i; k <= j; ++k) target[k - i] = cornerOf(to, cornerIndex(from, n[k].p));
            const Vec2<T> firstFrom = n[i].p, lastFrom = n[j].p;
            // Toward B first: its pushes go after the run, so the run keeps its indices.
            std::size_t last = j;
            TowardB<T> right{n, last, budget};
            if (!sweepLeg(right, map, lastFrom, target[j - i], others)) return false;
            std::size_t first = i;
            TowardA<T> left{n, first, budget};
            if (!sweepLeg(left, map, firstFrom, target[0], others)) return false;
            for (std::size_t k = 0; k <= j - i; ++k) n[first + k].p = target[k];
            last = first + (j - i);
            const std::size_t before = n.size();
            if (last + 1 < n.size()) boxFrameWraps(n, last, true, dirOf(n[last + 1].p, lastFrom), from, to);
            if (first >= 1) boxFrameWraps(n, first, false, dirOf(n[first - 1].p, firstFrom), from, to);
            i = last + (n.size() - before); // on past the run: its bends stand on `to`'s corners now
        }
        settleSides(n);
        return releaseLoose(n, map, every, budget);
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
    // met it by, moving with the box on that axis. An end pinned against a wall stays in: trapped.
    static bool push(Rope& rope, const TileMap& map, const Box<T>& from, const Box<T>& to, const BoxSet<T>& others) {
        const Vec2<T> d = to.lo - from.lo;
        for (const RopeEnd e : {RopeEnd::A, RopeEnd::B}) {
            Particle<T>& p = e == RopeEnd::A ? rope.a_ : rope.b_;
            int axis = -1;
            if (segmentMeetsOpenBox(p.position, p.position, to))
                axis = entryAxis(p.position, d, from, true);
            else
                axis = entryAxis(p.position, d, from, false);
            if (axis < 0) continue;
            const Vec2<T> target = axis == 0 ? Vec2<T>{d.x > T{} ? to.hi.x : to.lo.x, p.position.y}
                                             : Vec2<T>{p.position.x, d.y > T{} ? to.hi.y : to.lo.y};
            const Vec2<T> was = p.position;
            rope.moveEnd(e, target, &map, nullptr, others);
            if (segmentMeetsOpenBox(p.position, p.position, to)) return false; // pinned: trapped
            const Vec2<T> v = p.velocity();
            p.previous = p.position - (axis == 0 ? Vec2<T>{d.x, v.y} : Vec2<T>{v.x, d.y});
            (void)was;
        }
        return true;
    }

    // Seen from the box, a point q moves by −d. The axis (0 x, 1 y) of the face through which that
    // motion enters the open box `from` (the slab entered last), or −1 when it never does. In
    // double: whether a box grazing an end pushes it is physics, not safety (the check at the end
    // judges the rope exactly). `inside`: q ends inside the box, so it surely met it.
    static int entryAxis(Vec2<T> q, Vec2<T> d, const Box<T>& from, bool inside) {
        using S = ScalarTraits<T>;
        auto f = [](T v) { return double{S::toFloat(v)}; };
        double enter = -1e300, leave = 1e300;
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
            if (t0 > enter) {
                enter = t0;
                axis = k;
            }
            leave = std::min(leave, t1);
        }
        if (axis < 0) return -1;
        if (inside) return axis;
        return (enter < leave && enter < 1.0 && leave > 0.0) ? axis : -1;
    }

    // 4. Corners whose paths cross a segment: the earliest crossing is wrapped, then the next.
    static bool wrapCorners(Nodes& n, const Nodes& before, const TileMap& map, const Box<T>& from, const Box<T>& to,
                            const BoxSet<T>& others, int& budget) {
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
                    if (!pushesInto(from, k, c0, c1, n[u].p, n[u + 1].p, t) || !(t < best)) continue;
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

    // Is segment u one the box's step found in place: there before it (not made by releasing a
    // bend on the box, which happened behind the box), or ending at an end it carried or pushed?
    // A segment with an end on the box turns with it: boxFrameWraps judges those.
    static bool standsStill(const Nodes& n, const Nodes& before, std::size_t u, const Box<T>& to) {
        const Vec2<T> a = n[u].p, b = n[u + 1].p;
        if (cornerIndex(to, a) >= 0 || cornerIndex(to, b) >= 0) return false;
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
    static bool pushesInto(const Box<T>& from, int k, Vec2<T> c0, Vec2<T> c1, Vec2<T> a, Vec2<T> b, double& t) {
        const int o0 = orientSign(a, b, c0), o1 = orientSign(a, b, c1);
        if (o1 == 0 || o0 == o1) return false;
        if (orientSign(c0, c1, a) * orientSign(c0, c1, b) >= 0) return false;
        if (o0 == 0 && orientSign(a, b, cornerOf(from, (k + 2) & 3)) != -o1) return false;
        using S = ScalarTraits<T>;
        auto f = [](T v) { return double{S::toFloat(v)}; };
        const double ux = f(b.x) - f(a.x), uy = f(b.y) - f(a.y);
        const double d0 = ux * (f(c0.y) - f(a.y)) - uy * (f(c0.x) - f(a.x));
        const double d1 = ux * (f(c1.y) - f(a.y)) - uy * (f(c1.x) - f(a.x));
        t = d0 == d1 ? 0.0 : d0 / (d0 - d1);
        return true;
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
        boxFrameWraps(n, r, true, towardB, from, to);
        boxFrameWraps(n, at, false, towardA, from, to);
        settleSides(n);
        return true;
    }

    // Seen from the box, a segment from its corner at n[at] to the neighbour F (toward B or A)
    // turns as F moves by −d: from `ray` (the segment's direction before, from the corner) to
    // F − n[at]. A neighbouring corner of the box inside that turn, on the corner's side of F's
    // path, catches it: the rope lies along the face between them and bends there, and the turn
    // goes on about the new corner; so does a corner on the ray (the rope lying along the face)
    // when the turn is into the box.
    static void boxFrameWraps(Nodes& n, std::size_t at, bool towardB, Dir<T> ray, const Box<T>& from,
                              const Box<T>& to) {
        const Dir<T> back = dirOf(from.lo, to.lo); // −d: F's path seen from the box
        for (int guard = 0; guard < 4; ++guard) {
            const int kk = cornerIndex(to, n[at].p);
            if (kk < 0 || (towardB ? at + 1 >= n.size() : at == 0)) return;
            const Vec2<T> f = n[towardB ? at + 1 : at - 1].p;
            if (cornerIndex(to, f) >= 0) return; // rigid along the box
            const Vec2<T> k0 = cornerOf(from, kk);
            const Dir<T> last = dirOf(f, n[at].p);
            const int side = crossSign(ray, last);
            if (side == 0) return;
            const int pivotSide = crossSign(back, dirOf(k0, f));
            int best = -1;
            const bool intoBox = crossSign(ray, dirOf(cornerOf(from, (kk + 2) & 3), k0)) == side;
            for (const int j : {(kk + 1) & 3, (kk + 3) & 3}) {
                const Dir<T> kc = dirOf(cornerOf(from, j), k0);
                const int fromRay = crossSign(ray, kc);
                // Ahead in the turn, or on the ray (the rope along the face) turning into the box.
                if (!(fromRay == side || (fromRay == 0 && dotSign(ray, kc) > 0 && intoBox))) continue;
                if (crossSign(kc, last) != side) continue;
                if (pivotSide != 0 && crossSign(back, dirOf(cornerOf(from, j), f)) != pivotSide) continue;
                if (best >= 0 && crossSign(dirOf(cornerOf(from, best), k0), kc) == side) continue; // later
                best = j;
            }
            if (best < 0) return;
            const std::size_t ins = towardB ? at + 1 : at;
            n.insert(n.begin() + static_cast<std::ptrdiff_t>(ins), PolyNode<T>{cornerOf(to, best), 0});
            ray = dirOf(cornerOf(from, best), k0);
            at = ins;
        }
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
    static bool holds(const Nodes& n, const TileMap& map, const Box<T>& to, const BoxSet<T>& every) {
        for (std::size_t u = 0; u + 1 < n.size(); ++u) {
            if (n[u].p == n[u + 1].p) return false;
            if (segmentMeetsBoxes(n[u].p, n[u + 1].p, every) || segmentEntersSolid(map, n[u].p, n[u + 1].p))
                return false;
            if (inSeam(n[u].p, n[u + 1].p, map, every)) return false;
        }
        for (const std::size_t e : {std::size_t{0}, n.size() - 1})
            if (segmentMeetsBoxes(n[e].p, n[e].p, every) || insideSolid(map, n[e].p) ||
                inSeam(n[e].p, n[e].p, map, every))
                return false;
        for (std::size_t k = 1; k + 1 < n.size(); ++k) {
            const int turn = orientSign(n[k - 1].p, n[k].p, n[k + 1].p);
            if (turn == 0 || turn != n[k].side || !convexInScene(map, every, n[k].p)) return false;
            if (!solidInsideTurn(map, every, n[k - 1].p, n[k].p, n[k + 1].p)) return false;
        }
        (void)to;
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
