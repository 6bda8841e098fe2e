#pragma once
// The rope's implementation, shared by every scalar type it is instantiated for (rope.cpp).
//
// Implementation, not API: include it (and world_impl.hpp for a world) only to instantiate the
// rope for a new scalar or bend store, in one .cpp: `template class BasicRope<T, MyStore>;`
// (docs/design.md, section 2). Everything here may change without notice.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

#include "umirope/detail/assert.hpp"
#include "umirope/detail/boxes.hpp"
#include "umirope/detail/clip.hpp"
#include "umirope/detail/collide.hpp"
#include "umirope/detail/inline.hpp"
#include "umirope/detail/quiet_moves.hpp"
#include "umirope/detail/stop_face.hpp"
#include "umirope/detail/wrap.hpp"
#include "umirope/drive.hpp"
#include "umirope/limits.hpp"
#include "umirope/rope.hpp"

namespace umirope {

namespace detail {
/// "16777216 px", the longest rope in T, for messages; a scalar with a shorter limit (Q16.16)
/// says why.
template <class T>
std::string maxLengthText() {
    using S = ScalarTraits<T>;
    std::string s = std::to_string(static_cast<long long>(S::maxLength)) + " px";
    if (S::maxLength < kCoordinateLimit)
        s += ", the most a " + std::string(S::name) + " rope may have (an end " +
             std::to_string(static_cast<long long>(S::largest) / 2 + 1) +
             " px from the origin carried twice that further must stay inside its range of " +
             std::to_string(static_cast<long long>(S::largest) + 1) + " px)";
    return s;
}

// Debug builds check after every move of an end: clipMotion stops it on the faces of the tiles,
// so an end that started outside the solid ends outside it (one a tile edit buried is not judged).
template <class T>
bool endStaysOutside(const TileMap* map, Vec2<T> from, Vec2<T> to) {
    return !map || insideSolid(*map, from) || !insideSolid(*map, to);
}

inline constexpr const char* kEndEnteredSolid = "a move took a rope end from outside the solid tiles into them";

} // namespace detail

template <class T, class B>
detail::BoxSet<T> BasicRope<T, B>::boxesOf(const StepContext<T>& ctx) {
    return detail::BoxSet<T>{ctx.boxes, detail::BoxSet<T>::kNoSkip, ctx.boxGrid};
}

template <class T, class B>
Status BasicRope<T, B>::validateValues(const RopeDef<T>& def) {
    using S = ScalarTraits<T>;
    const T zero = S::fromInt(0);
    const T one = S::fromInt(1);
    auto finite = [](Vec2<T> v) { return S::isFinite(v.x) && S::isFinite(v.y); };
    if (!finite(def.endA)) return Error{"rope end A position is not finite"};
    if (!finite(def.endB)) return Error{"rope end B position is not finite"};
    if (!finite(def.velocityA)) return Error{"rope end A velocity is not finite"};
    if (!finite(def.velocityB)) return Error{"rope end B velocity is not finite"};
    for (const auto& p : def.bends)
        if (!finite(p)) return Error{"rope bend position is not finite"};
    if (!S::isFinite(def.length) || !(zero < def.length))
        return Error{"rope length must be a finite number of px above 0"};
    if (!S::isFinite(def.stiffness) || def.stiffness < zero || one < def.stiffness)
        return Error{"rope stiffness must be in [0, 1] (1 rigid, 0.2 bouncy)"};
    if (!S::isFinite(def.friction) || def.friction < zero || one < def.friction)
        return Error{"rope friction must be in [0, 1] (share of velocity kept per frame)"};
    if (!S::isFinite(def.inverseMassA) || !(zero < def.inverseMassA) || !S::isFinite(def.inverseMassB) ||
        !(zero < def.inverseMassB))
        return Error{"rope inverse masses must be finite and above 0 (lock an end to pin it)"};
    const float limit = kCoordinateLimit;
    auto inRange = [&](Vec2<T> v) {
        const float x = S::toFloat(v.x), y = S::toFloat(v.y);
        return x > -limit && x < limit && y > -limit && y < limit;
    };
    if (!inRange(def.endA) || !inRange(def.endB))
        return Error{"rope end is over " + coordinateLimitText() + " px from the origin"};
    if (!inRange(def.velocityA) || !inRange(def.velocityB))
        return Error{"rope end velocity is over " + coordinateLimitText() + " px/frame"};
    for (const auto& p : def.bends)
        if (!inRange(p)) return Error{"rope bend is over " + coordinateLimitText() + " px from the origin"};
    if (!(def.length <= S::fromFloat(S::maxLength))) return Error{"rope length is over " + detail::maxLengthText<T>()};
    if (!(S::toFloat(def.inverseMassA) <= kMaxInverseMass) || !(S::toFloat(def.inverseMassB) <= kMaxInverseMass))
        return Error{"rope inverse masses must be at most 65536 (lock an end to pin it)"};
    if (def.metric != Metric::Magnitude && def.metric != Metric::Manhattan && def.metric != Metric::Octagonal)
        return Error{"rope metric is not one of magnitude, manhattan, octagonal"};
    if (def.mode != RopeMode::Rod && def.mode != RopeMode::Rope) return Error{"rope mode is not rod or rope"};
    if (!isEndKind(def.kindA) || !isEndKind(def.kindB)) return Error{"rope end kind is not free, hooked or driven"};
    if (def.divide != Divide::Exact && def.divide != Divide::Table) return Error{"rope divide is not exact or table"};
    const std::size_t room = B{}.max_size();
    if (def.bends.size() > room)
        return Error{"rope has " + std::to_string(def.bends.size()) + " bends but its bend store holds " +
                     std::to_string(room) + "; increase the store's capacity"};
    return {};
}

namespace detail {
// "(80, 8.5)": a point for messages, each coordinate with the digits a float round-trips.
template <class T>
std::string pointText(Vec2<T> p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.9g, %.9g)", double{ScalarTraits<T>::toFloat(p.x)},
                  double{ScalarTraits<T>::toFloat(p.y)});
    return buf;
}
} // namespace detail

template <class T, class B>
Status BasicRope<T, B>::validateShape(const RopeDef<T>& def, const TileMap* map, std::span<const Box<T>> boxes,
                                      std::span<const std::int8_t> sides) {
    std::vector<Vec2<T>> pts;
    pts.push_back(def.endA);
    for (const auto& p : def.bends) pts.push_back(p);
    pts.push_back(def.endB);
    if (map) {
        if (detail::insideSolid(*map, def.endA)) return Error{"rope end A starts inside a solid tile"};
        if (detail::insideSolid(*map, def.endB)) return Error{"rope end B starts inside a solid tile"};
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
            if (detail::segmentEntersSolid(*map, pts[i], pts[i + 1]))
                return Error{"the starting rope passes through a solid tile (segment " + std::to_string(i) +
                             "); start it straight in open space or give its bends"};
        }
    }
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        const std::string box = "moving box " + std::to_string(k);
        if (detail::segmentMeetsOpenBox(def.endA, def.endA, boxes[k])) return Error{"rope end A starts inside " + box};
        if (detail::segmentMeetsOpenBox(def.endB, def.endB, boxes[k])) return Error{"rope end B starts inside " + box};
        for (std::size_t i = 0; i + 1 < pts.size(); ++i)
            if (detail::segmentMeetsOpenBox(pts[i], pts[i + 1], boxes[k]))
                return Error{"the starting rope runs through " + box + " (segment " + std::to_string(i) + ")"};
    }
    const detail::BoxSet<T> set{boxes};
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        const std::int8_t* stored = sides.empty() ? nullptr : &sides[i - 1];
        if (Status bend = validateBend(i - 1, pts[i - 1], pts[i], pts[i + 1], stored, map, set); !bend) return bend;
    }
    return {};
}

template <class T, class B>
Status BasicRope<T, B>::validateBend(std::size_t index, Vec2<T> a, Vec2<T> p, Vec2<T> b, const std::int8_t* stored,
                                     const TileMap* map, const detail::BoxSet<T>& boxes) {
    // Without scenery a bend is a pulley: nothing for it to lie on, but it must turn the line.
    const std::string bend = "rope bend " + std::to_string(index) + " at " + detail::pointText(p);
    if (map && !detail::convexInScene(*map, boxes, p))
        return Error{bend + " is not on a convex corner of the tiles" + (boxes.empty() ? "" : " and boxes")};
    const int turn = detail::orientSign(a, p, b);
    if (turn == 0) return Error{bend + " does not turn (its neighbours are in line with it)"};
    auto sign = [](int v) { return std::string(v > 0 ? "+1" : v < 0 ? "-1" : "0"); };
    if (stored && *stored != turn)
        return Error{bend + " stores side " + sign(*stored) + " but the rope turns " + sign(turn) + " there"};
    // Invariant 3's last part: the turn wraps solid. A convex corner the line turns away from
    // holds it on air (nothing would ever unwrap it by the corner's rules).
    if (map && !detail::solidInsideTurn(*map, boxes, a, p, b))
        return Error{bend + " turns away from the solid there: no solid lies inside its turn"};
    return {};
}

template <class T, class B>
Status BasicRope<T, B>::validate(const RopeDef<T>& def, const TileMap* map, std::span<const Box<T>> boxes) {
    if (Status values = validateValues(def); !values) return values;
    return validateShape(def, map, boxes);
}

template <class T, class B>
Result<BasicRope<T, B>> BasicRope<T, B>::create(const RopeDef<T>& def, const TileMap* map,
                                                std::span<const Box<T>> boxes) {
    using S = ScalarTraits<T>;
    if (Status valid = validate(def, map, boxes); !valid) return valid.error();

    BasicRope r;
    eachDefField(def, r, [](const auto& from, auto& to) { to = from; });
    r.a_.previous = def.endA - def.velocityA;
    r.b_.previous = def.endB - def.velocityB;
    r.setMassShares(S::divide(def.inverseMassA, def.inverseMassA + def.inverseMassB),
                    S::divide(def.inverseMassB, def.inverseMassA + def.inverseMassB));

    std::vector<Vec2<T>> pts;
    pts.push_back(def.endA);
    for (const auto& p : def.bends) pts.push_back(p);
    pts.push_back(def.endB);
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        const int side = detail::orientSign(pts[i - 1], pts[i], pts[i + 1]);
        UMIROPE_ASSERT(side == 1 || side == -1, "a validated bend turns, so its side is +1 or -1");
        r.bends_.push_back(Bend<T>{pts[i], static_cast<std::int8_t>(side)});
    }
    r.resetQuick();
    T inner = S::fromInt(0);
    for (std::size_t i = 1; i + 2 < pts.size(); ++i) inner = inner + umirope::length(pts[i + 1] - pts[i], r.metric_);
    r.inner_ = inner;
    return r;
}

template <class T, class B>
Vec2<T> BasicRope<T, B>::neighbour(RopeEnd e) const {
    if (bends_.empty()) return e == RopeEnd::A ? b_.position : a_.position;
    return e == RopeEnd::A ? bends_.front().point : bends_.back().point;
}

template <class T, class B>
T BasicRope<T, B>::currentLength() const {
    if (bends_.empty()) return umirope::length(b_.position - a_.position, metric_);
    return umirope::length(bends_.front().point - a_.position, metric_) + inner_ +
           umirope::length(b_.position - bends_.back().point, metric_);
}

template <class T, class B>
T BasicRope<T, B>::trueLength() const {
    T sum = ScalarTraits<T>::fromInt(0);
    Vec2<T> prev = a_.position;
    for (std::size_t i = 0; i < bends_.size(); ++i) {
        sum = sum + umirope::length(bends_[i].point - prev, Metric::Magnitude);
        prev = bends_[i].point;
    }
    return sum + umirope::length(b_.position - prev, Metric::Magnitude);
}

template <class T, class B>
void BasicRope<T, B>::points(std::vector<Vec2<T>>& out) const {
    out.clear();
    out.push_back(a_.position);
    for (std::size_t i = 0; i < bends_.size(); ++i) out.push_back(bends_[i].point);
    out.push_back(b_.position);
}

template <class T, class B>
bool BasicRope<T, B>::pushBend(RopeEnd e, Vec2<T> corner, int side) {
    UMIROPE_ASSERT(side == 1 || side == -1, "a wrap stores a bend whose side is +1 or -1");
    if (bends_.size() >= bends_.max_size()) {
        ++stats_.bendOverflows;
        return false;
    }
    ++chainGen_;
    if (!bends_.empty()) inner_ = inner_ + umirope::length(corner - neighbour(e), metric_);
    const Bend<T> bend{corner, static_cast<std::int8_t>(e == RopeEnd::B ? side : -side)};
    if (e == RopeEnd::B)
        bends_.push_back(bend);
    else
        bends_.push_front(bend);
    growQuick(corner);
    ++stats_.wraps;
    if (log_) logBend(EventKind::Wrapped, e, corner);
    return true;
}

template <class T, class B>
UMIROPE_NOINLINE void BasicRope<T, B>::logBend(EventKind kind, RopeEnd e, Vec2<T> corner) {
    RopeEvent<T> ev;
    ev.kind = kind;
    ev.end = e;
    ev.point = corner;
    log_->add(ev);
}

template <class T, class B>
UMIROPE_NOINLINE void BasicRope<T, B>::logBlock(RopeEnd e, Vec2<T> stopped, Vec2<T> target,
                                                const detail::Blocks& blocks, const TileMap* map,
                                                const detail::BoxSet<T>& boxes) {
    const detail::StopFace<T> face = detail::stopFace<T>(map, boxes.all, boxes.skip, stopped, target, blocks);
    RopeEvent<T> ev;
    ev.kind = EventKind::EndBlocked;
    ev.end = e;
    ev.point = stopped;
    ev.normal = face.normal;
    ev.hit = face.hit;
    ev.tileX = face.tileX;
    ev.tileY = face.tileY;
    ev.shape = face.shape;
    if (face.hit == DriveHit::Box) ev.box = detail::EventLog<T>::boxAt(face.box);
    log_->add(ev);
}

template <class T, class B>
void BasicRope<T, B>::popBend(RopeEnd e) {
    if (log_) logBend(EventKind::Unwrapped, e, e == RopeEnd::B ? bends_.back().point : bends_.front().point);
    ++chainGen_;
    const std::size_t n = bends_.size();
    if (n >= 2) {
        const Vec2<T> l = e == RopeEnd::B ? bends_[n - 1].point : bends_[0].point;
        const Vec2<T> q = e == RopeEnd::B ? bends_[n - 2].point : bends_[1].point;
        inner_ = inner_ - umirope::length(l - q, metric_);
    }
    if (e == RopeEnd::B)
        bends_.pop_back();
    else
        bends_.pop_front();
    if (bends_.size() <= 1 || inner_ < ScalarTraits<T>::fromInt(0)) inner_ = ScalarTraits<T>::fromInt(0);
    ++stats_.unwraps;
}

// The rope's chain as its moving end sees it, for the wrap (wrap.hpp).
template <class T, class B>
struct BasicRope<T, B>::EndChain {
    BasicRope& rope;
    RopeEnd e;
    std::size_t count() const { return rope.bends_.size(); }
    Vec2<T> pivot() const { return rope.neighbour(e); }
    Vec2<T> beforePivot() const {
        const std::size_t n = rope.bends_.size();
        if (n >= 2) return e == RopeEnd::B ? rope.bends_[n - 2].point : rope.bends_[1].point;
        return e == RopeEnd::B ? rope.a_.position : rope.b_.position;
    }
    int pivotSide() const { return e == RopeEnd::B ? rope.bends_.back().side : -rope.bends_.front().side; }
    bool push(Vec2<T> corner, int side) { return rope.pushBend(e, corner, side); }
    void pop() { rope.popBend(e); }
};

// The rope's chain as its moving end's certificate sees it, for the quiet moves (quiet_moves.hpp).
template <class T, class B>
struct BasicRope<T, B>::EndKey {
    const BasicRope& rope;
    RopeEnd e;
    int index() const { return e == RopeEnd::A ? 0 : 1; }
    std::uint64_t chain() const { return rope.chainGen_; }
    std::size_t bends() const { return rope.bends_.size(); }
    Vec2<T> pivot() const { return rope.neighbour(e); }
    Vec2<T> beforePivot() const { return EndChain{const_cast<BasicRope&>(rope), e}.beforePivot(); }
    const Particle<T>& other() const { return e == RopeEnd::A ? rope.b_ : rope.a_; }
};

template <class T, class B>
UMIROPE_INLINE void BasicRope<T, B>::moveEnd(RopeEnd e, Vec2<T> target, const TileMap* map, detail::Blocks* blocked,
                                             const detail::BoxSet<T>& boxes) {
    Particle<T>& end = e == RopeEnd::A ? a_ : b_;
    if (map && certify_) {
        Vec2<T> landed = target;
        detail::Blocks faced{};
        if (quiet_.tryMove(EndKey{*this, e}, end.position, landed, *map, boxes, faced)) {
            // The same counts and blocks as the exact path's (a stop on a face: faceStop).
            ++quietMoves_;
            if (faced.x || faced.y) {
                ++stats_.endBlocks;
                if (log_) logBlock(e, landed, target, faced, map, boxes);
            }
            if (blocked) *blocked = faced;
            end.position = landed;
            return;
        }
    }
    moveExactly(e, target, map, blocked, boxes);
}

// The boxes the sweep of a motion start → legEnd[0..legs) must see. Every pivot it turns about is
// a point of the rope or a corner it meets inside a swept triangle, so the sweep stays in the hull
// of the rope's points and the legs' ends: when no box meets that hull's bounding box (the grid
// tells), the sweep runs as among no boxes, and pays nothing per box.
template <class T, class B>
detail::BoxSet<T> BasicRope<T, B>::boxesNearSweep(const detail::ClippedMotion<T>& motion,
                                                  const detail::BoxSet<T>& boxes) const {
    if (boxes.empty() || !boxes.grid) return boxes;
    Vec2<T> lo = a_.position, hi = a_.position;
    auto grow = [&](Vec2<T> p) {
        lo = {minOf(lo.x, p.x), minOf(lo.y, p.y)};
        hi = {maxOf(hi.x, p.x), maxOf(hi.y, p.y)};
    };
    grow(b_.position);
    for (std::size_t i = 0; i < bends_.size(); ++i) grow(bends_[i].point);
    for (int leg = 0; leg < motion.legs; ++leg) grow(motion.legEnd[leg]);
    return boxes.grid->clearOf(lo, hi) ? detail::BoxSet<T>{} : boxes;
}

template <class T, class B>
UMIROPE_NOINLINE void BasicRope<T, B>::moveExactly(RopeEnd e, Vec2<T> target, const TileMap* map,
                                                   detail::Blocks* blocked, const detail::BoxSet<T>& boxes) {
    Particle<T>& end = e == RopeEnd::A ? a_ : b_;
    const Vec2<T> start = end.position;
    if (blocked) *blocked = {};
    if (!map) {
        end.position = target;
        return;
    }
    // A move to its own start (as a value: −0 and +0 are one) does nothing, and stores nothing.
    if (target == start) return;
    const detail::ClippedMotion<T> motion = detail::clipMotion(*map, start, target, boxes);
    detail::Blocks blocks = motion.blocks();
    const bool faced = motion.blockedX || motion.blockedY || motion.blockedDiag;
    if (faced) ++stats_.endBlocks;
    const detail::BoxSet<T> near = boxesNearSweep(motion, boxes);
    // A store that can fill up is copied before each leg, so that a leg whose wrap finds it full
    // is undone whole and the end held where the leg began (bend_ring.hpp).
    const bool canFill = bends_.max_size() - bends_.size() <= kUndoableStore;
    EndChain chain{*this, e};
    for (int leg = 0; leg < motion.legs; ++leg) {
        if (!canFill) {
            detail::sweepLeg(chain, *map, end.position, motion.legEnd[leg], near);
            end.position = motion.legEnd[leg];
            continue;
        }
        const B savedBends = bends_;
        const T savedInner = inner_;
        const RopeStats savedStats = stats_;
        const std::size_t savedEvents = log_ ? log_->events.size() : 0;
        if (!detail::sweepLeg(chain, *map, end.position, motion.legEnd[leg], near)) {
            bends_ = savedBends;
            resetQuick();
            inner_ = savedInner;
            stats_ = savedStats;
            if (log_) log_->events.resize(savedEvents);
            ++stats_.bendOverflows;
            blocks.x = blocks.y = true;
            break;
        }
        end.position = motion.legEnd[leg];
    }
    if (faced && log_) logBlock(e, end.position, target, motion.blocks(), map, boxes);
    if (blocked) *blocked = blocks;
}

template <class T, class B>
void BasicRope<T, B>::integrate(const StepContext<T>& ctx) {
    for (RopeEnd e : {RopeEnd::A, RopeEnd::B}) {
        Particle<T>& p = e == RopeEnd::A ? a_ : b_;
        if (p.held()) {
            p.previous = p.position;
            continue;
        }
        const Vec2<T> velocity = p.predicted(friction_, ctx.gravity) - p.position;
        const Vec2<T> from = p.position;
        detail::Blocks blocked;
        moveEnd(e, from + velocity, ctx.map, &blocked, boxesOf(ctx));
        UMIROPE_ASSERT(detail::endStaysOutside(ctx.map, from, p.position), detail::kEndEnteredSolid);
        // A straight face stops its axis; a diagonal one takes only the part into it.
        p.previous = p.position - detail::keptVelocity(blocked, velocity);
    }
}

template <class T, class B>
void BasicRope<T, B>::solve(const StepContext<T>& ctx) {
    using S = ScalarTraits<T>;
    const T zero = S::fromInt(0);
    const T wa = a_.held() ? zero : a_.inverseMass;
    const T wb = b_.held() ? zero : b_.inverseMass;
    const T wsum = wa + wb;
    if (!(zero < wsum)) return;
    // The end segments' lengths (the seed's CalcRopeLength); the inner part is cached. Each end's
    // segment is taken once, for its length and direction; with no bend B's is A's negated, always
    // (deferring it until B moves was slower: docs/retro.md, "0.2.0 development notes").
    const Vec2<T> toA = neighbour(RopeEnd::A) - a_.position;
    const Vec2<T> toB = bends_.empty() ? Vec2<T>{} - toA : neighbour(RopeEnd::B) - b_.position;
    const T lenA = umirope::length(toA, metric_);
    const T lenB = bends_.empty() ? lenA : umirope::length(toB, metric_);
    const T total = bends_.empty() ? lenA : lenA + inner_ + lenB;
    const T error = total - length_;
    if (mode_ == RopeMode::Rope && !(zero < error)) return;
    // A rigid rope (stiffness 1) skips the multiplication; x·1 == x, so the result is the same.
    const T correction = stiffness_ == S::fromInt(1) ? error : error * stiffness_;
    if (correction == zero) return;
    // Direction from each end toward its neighbouring point (the seed's normalisation), by a
    // division or by the reciprocal table (reciprocal.hpp).
    // A held end does not move, so it needs no direction. The end segments' lengths are
    // already known: normalising divides by them (or multiplies by their table reciprocals).
    const Vec2<T> dirA = a_.held() ? Vec2<T>{} : normalizedByLength(toA, lenA, divide_);
    const Vec2<T> dirB = b_.held() ? Vec2<T>{} : normalizedByLength(toB, lenB, divide_);
    // With the table the mass shares come from create(), so a free end needs no division, and
    // equal masses' 1/2 no multiplication (timesShare).
    const bool table = divide_ == Divide::Table;
    const T shareA =
        a_.held()
            ? zero
            : (b_.held() ? correction
                         : (table ? timesShare(correction, massShareA_, shareExpA_) : S::mulDiv(correction, wa, wsum)));
    const T shareB =
        b_.held()
            ? zero
            : (a_.held() ? correction
                         : (table ? timesShare(correction, massShareB_, shareExpB_) : S::mulDiv(correction, wb, wsum)));
    // An end pulled toward its neighbour stops on it rather than passing through the bend:
    // the rest of the correction is left for the next frame (so a fast reel-in never swings an
    // end through its corner).
    const Vec2<T> moveA = a_.held() ? Vec2<T>{} : dirA * (lenA < shareA ? lenA : shareA);
    const Vec2<T> moveB = b_.held() ? Vec2<T>{} : dirB * (lenB < shareB ? lenB : shareB);
    const detail::BoxSet<T> boxes = boxesOf(ctx);
    const Vec2<T> fromA = a_.position, fromB = b_.position;
    if (!a_.held()) moveEnd(RopeEnd::A, a_.position + moveA, ctx.map, nullptr, boxes);
    if (!b_.held()) moveEnd(RopeEnd::B, b_.position + moveB, ctx.map, nullptr, boxes);
    UMIROPE_ASSERT(detail::endStaysOutside(ctx.map, fromA, a_.position), detail::kEndEnteredSolid);
    UMIROPE_ASSERT(detail::endStaysOutside(ctx.map, fromB, b_.position), detail::kEndEnteredSolid);
}

template <class T, class B>
void BasicRope<T, B>::step(const StepContext<T>& ctx) {
    integrate(ctx);
    solve(ctx);
}

template <class T, class B>
Result<Vec2<T>> BasicRope<T, B>::driveEnd(RopeEnd e, Vec2<T> target, const TileMap* map,
                                          std::span<const Box<T>> boxes) {
    detail::Blocks blocked{};
    return driveEnd(e, target, map, boxes, blocked);
}

template <class T, class B>
Result<Vec2<T>> BasicRope<T, B>::driveEnd(RopeEnd e, Vec2<T> target, const TileMap* map, std::span<const Box<T>> boxes,
                                          detail::Blocks& blocked) {
    using S = ScalarTraits<T>;
    if (!isRopeEnd(e)) return Error{"drive: the end is not A or B"};
    if (!S::isFinite(target.x) || !S::isFinite(target.y)) return Error{"drive target is not finite"};
    const float limit = kCoordinateLimit;
    if (!(std::abs(S::toFloat(target.x)) < limit) || !(std::abs(S::toFloat(target.y)) < limit))
        return Error{"drive target is over " + coordinateLimitText() + " px from the origin"};
    Particle<T>& p = e == RopeEnd::A ? a_ : b_;
    const Vec2<T> velocity = p.velocity();
    const Vec2<T> from = p.position;
    blocked = {};
    moveEnd(e, target, map, &blocked, detail::BoxSet<T>{boxes});
    UMIROPE_ASSERT(detail::endStaysOutside(map, from, p.position), detail::kEndEnteredSolid);
    p.previous = p.position - velocity;
    return p.position;
}

template <class T, class B>
Status BasicRope<T, B>::setLength(T len) {
    using S = ScalarTraits<T>;
    if (!S::isFinite(len) || !(S::fromInt(0) < len)) return Error{"rope length must be a finite number of px above 0"};
    if (!(len <= S::fromFloat(S::maxLength))) return Error{"rope length is over " + detail::maxLengthText<T>()};
    length_ = len;
    return {};
}

template <class T, class B>
Status BasicRope<T, B>::reel(T delta, T minLength) {
    using S = ScalarTraits<T>;
    if (!S::isFinite(delta)) return Error{"reel amount is not finite"};
    if (!S::isFinite(minLength) || !(S::fromInt(0) < minLength)) return Error{"reel minimum length must be above 0 px"};
    if (!(minLength <= S::fromFloat(S::maxLength)))
        return Error{"reel minimum length is over " + detail::maxLengthText<T>()};
    T next = length_ - delta;
    if (next < minLength) next = minLength;
    if (!S::isFinite(next) || !(next <= S::fromFloat(S::maxLength)))
        return Error{"reeling out would make the rope longer than " + detail::maxLengthText<T>()};
    length_ = next;
    return {};
}

template <class T, class B>
Status BasicRope<T, B>::setStiffness(T k) {
    using S = ScalarTraits<T>;
    if (!S::isFinite(k) || k < S::fromInt(0) || S::fromInt(1) < k) return Error{"rope stiffness must be in [0, 1]"};
    stiffness_ = k;
    return {};
}

template <class T, class B>
Status BasicRope<T, B>::setKind(RopeEnd e, EndKind kind) {
    if (!isRopeEnd(e)) return Error{"end kind: the end is not A or B"};
    if (!isEndKind(kind)) return Error{"end kind is not free, hooked or driven"};
    Particle<T>& p = e == RopeEnd::A ? a_ : b_;
    p.kind = kind;
    p.previous = p.position; // at rest: a held end has no velocity to keep
    return {};
}

template <class T, class B>
Status BasicRope<T, B>::setVelocity(RopeEnd e, Vec2<T> v) {
    using S = ScalarTraits<T>;
    if (!isRopeEnd(e)) return Error{"velocity: the end is not A or B"};
    if (!S::isFinite(v.x) || !S::isFinite(v.y)) return Error{"velocity is not finite"};
    if (!(std::abs(S::toFloat(v.x)) < kCoordinateLimit) || !(std::abs(S::toFloat(v.y)) < kCoordinateLimit))
        return Error{"velocity is over " + coordinateLimitText() + " px/frame"};
    Particle<T>& p = e == RopeEnd::A ? a_ : b_;
    p.previous = p.position - v;
    return {};
}

} // namespace umirope
