#pragma once
// The quiet-move decision, in one place: a rope's two end certificates (certificate.hpp) and the
// one question the rope asks of them, tryMove: "is this move of an end proven to have no event,
// and where does it land?". BasicRope::moveEnd reads: try the quiet move, else the exact move.
//
// Boxes (docs/wrapping.md, "Quiet moves beside boxes"). A certificate's proof is about the tiles.
// The exact code sees a box only where the moving segment can reach it: the motion s→t (its
// clipping), the swept triangle (P, s, t) (its wraps on box corners, and box sectors added to tile
// corners there). Both lie in the certificate's region: the hull of P and S for a cone, of S and
// the other end's region for a bendless pair. So a quiet move is exact beside the boxes when no
// box's closed extent meets that region's bounding box: the world's grid (box_grid.hpp) answers,
// once per certificate and box generation.

#include <cstddef>
#include <cstdint>
#include <utility>

#include "umirope/detail/box_grid.hpp"
#include "umirope/detail/boxes.hpp"
#include "umirope/detail/certificate.hpp"
#include "umirope/detail/inline.hpp"
#include "umirope/detail/quiet_moves_state.hpp"
#include "umirope/particle.hpp"

namespace umirope::detail {

// The bounding box of the region a certificate's quiet moves sweep within (above), px.
template <class T>
void sweptRegion(const EndCertificate<T>& c, Vec2<T>& lo, Vec2<T>& hi) {
    const Vec2<T> a = c.pair ? c.otherLo : c.pivot, b = c.pair ? c.otherHi : c.pivot;
    lo = {minOf(c.lo.x, a.x), minOf(c.lo.y, a.y)};
    hi = {maxOf(c.hi.x, b.x), maxOf(c.hi.y, b.y)};
}

// True when no box of the set meets c's region (sweptRegion), cached in c for the grid's
// generation, or for its epoch when the region misses the frame the boxes stay in (box_grid.hpp):
// far from every box a quiet move costs a comparison more, even while boxes move elsewhere.
template <class T>
UMIROPE_NOINLINE bool boxesClearNow(EndCertificate<T>& c, const BoxSet<T>& boxes) {
    if (!boxes.grid) return false;
    Vec2<T> lo, hi;
    sweptRegion(c, lo, hi);
    if (boxes.grid->clearOfEpoch(lo, hi)) {
        c.boxClear = true;
        c.boxGeneration = boxes.grid->epoch();
        return true;
    }
    c.boxClear = boxes.grid->clearOf(lo, hi);
    c.boxGeneration = boxes.grid->generation();
    return c.boxClear;
}

template <class T>
UMIROPE_INLINE bool boxesClear(EndCertificate<T>& c, const BoxSet<T>& boxes) {
    if (boxes.empty()) return true;
    if (boxes.grid && (c.boxGeneration == boxes.grid->generation() || c.boxGeneration == boxes.grid->epoch()))
        return c.boxClear;
    return boxesClearNow(c, boxes);
}

template <class T>
template <class Key>
UMIROPE_INLINE bool QuietMoves<T>::tryMove(const Key& key, Vec2<T> s, Vec2<T>& t, const TileMap& map,
                                           const BoxSet<T>& boxes, Blocks& blocks) {
    // The common quiet move, inline: a certificate that holds, with s strictly inside its box
    // (no face to stop on) and t in it (nothing to build). The rest is tryHarder's.
    EndCertificate<T>& c = certs_[key.index()];
    if (c.box && c.inOpenBox(s) && c.inBox(t) && !(t == s) &&
        c.holdsFor(map.stamp(), key.chain(), key.other().position)) {
        if (quietWithin(c, s, t)) return boxesClear(c, boxes);
        // Out of the cone (tryHarder would find the same): it was built around another
        // direction; the next move rebuilds it, and this one takes the exact path. A
        // rekeyable cone may be narrowed afresh for it.
        if (!c.rekeyable) {
            c.cone = false;
            return false;
        }
    }
    // A move to its own start (as a value: −0 and +0 are one) stores nothing: the exact path's.
    if (t == s) return false;
    return tryHarder(key, s, t, map, boxes, blocks);
}

// Every move tryMove's inline check does not answer.
template <class T>
template <class Key>
bool QuietMoves<T>::tryHarder(const Key& key, Vec2<T> s, Vec2<T>& t, const TileMap& map, const BoxSet<T>& boxes,
                              Blocks& blocks) {
    EndCertificate<T>& c = certs_[key.index()];
    const Particle<T>& other = key.other();
    bool holds = c.holdsFor(map.stamp(), key.chain(), other.position);
    // A move into the face the end lies on is stopped on it (faceStop): only the slide along the
    // face is left to prove, and a stop where the end stands has nothing left but the boxes (one
    // holding s would be the solid it meets first). Strictly inside a box of empty tiles no tile
    // touches the end, so there is no face to look for.
    if (!(holds && c.box && c.inOpenBox(s)) && faceStop(map, s, t, t, blocks) && t == s) return boxes.clearOf(s, s);
    // A rekeyable cone's corners hold wherever the other end goes: when that end has only left
    // the region the cone was narrowed for, it is narrowed afresh for where the end is now.
    const bool rekey =
        c.rekeyable && c.cone && c.stamp == map.stamp() && c.chain == key.chain() && key.bends() == 1 && !other.held();
    if (!holds && rekey && keyCone(key, c, s)) {
        holds = true;
        if (c.box) c.boxInCone = boxFitsCone(c, c.lo, c.hi);
    }
    if (holds) {
        if (!(c.box && c.inBox(s) && c.inBox(t))) c.box = buildBox(c, map, s, t);
        if (c.box && quietWithin(c, s, t)) return boxesClear(c, boxes);
        // Out of the cone narrowed for the other end's region: a narrower region may leave it in.
        if (c.box && rekey && keyCone(key, c, t)) {
            c.boxInCone = boxFitsCone(c, c.lo, c.hi);
            if (quietWithin(c, s, t)) return boxesClear(c, boxes);
        }
        // Out of the cone: it was built around another direction; the next move rebuilds it.
        if (c.box) {
            c.cone = false;
            return false;
        }
    }
    // A move the certificate cannot answer: build it afresh for where the end is now (its cone
    // may have been built around another direction), unless a build failed a moment ago.
    if (c.cooldown > 0) {
        --c.cooldown;
        return false;
    }
    // The old box's tiles are still empty while the map is the same: the new cone may keep it.
    const bool hadBox = c.box && c.stamp == map.stamp();
    const Vec2<T> lo = c.lo, hi = c.hi;
    c.cone = c.box = false;
    // A pair's box comes with it (buildPairAfterFree).
    if (!makeCone(key, c, map, s, t) ||
        !(c.pair || (hadBox && keepBox(c, map, lo, hi, s, t)) || buildBox(c, map, s, t))) {
        c.cooldown = kCertificateCooldown;
        return false;
    }
    return quietWithin(c, s, t) && boxesClear(c, boxes);
}

// One bend, and the free other end before it: it moves every frame, so the cone is built for
// anywhere in a region around it and holds while it stays there. Its box, when that keeps its
// straight continuations off one side of the end (the box of a rope end sliding round the bend
// holds the bend), else the whole px around its motion.
template <class T>
template <class Key>
bool QuietMoves<T>::buildConeAfterFree(const Key& key, EndCertificate<T>& c, const TileMap& map, Vec2<T> s, Vec2<T> t) {
    const Vec2<T> p = key.pivot();
    // Scalars with costly signs build the corners' cone alone (rekeyable, certificate.hpp) and
    // narrow it for a region of the other end (keyCone): when that end leaves the region, a new
    // one costs a narrowing, not a scan of G.
    if constexpr (!kCheapSigns<T>) return buildCone(c, map, s, t, p, true, p, p, true);
    const Particle<T>& other = key.other();
    const EndCertificate<T>& theirs = certs_[1 - key.index()];
    if (theirs.box && theirs.inBox(other.position) && buildCone(c, map, s, t, p, true, theirs.lo, theirs.hi))
        return true;
    Vec2<T> lo, hi;
    motionRegion(other.previous, other.position, lo, hi);
    return buildCone(c, map, s, t, p, true, lo, hi);
}

// Both ends free, no bend: the pivot is the other end, anywhere in a region: its box when that
// holds it, else the px around its last move and two more like it. The box is built here, for
// each region in turn.
template <class T>
template <class Key>
bool QuietMoves<T>::buildPairAfterFree(const Key& key, EndCertificate<T>& c, const TileMap& map, Vec2<T> s, Vec2<T> t) {
    const Particle<T>& other = key.other();
    const EndCertificate<T>& theirs = certs_[1 - key.index()];
    auto within = [&](Vec2<T> lo, Vec2<T> hi) { return buildPair(c, map, s, lo, hi) && buildBox(c, map, s, t); };
    if (theirs.box && theirs.inBox(other.position) && within(theirs.lo, theirs.hi)) return true;
    Vec2<T> lo, hi;
    motionRegion(other.previous, other.position, lo, hi);
    return within(lo, hi);
}

// The regions of the free other end keyCone tries, widest first: its box when that holds it,
// else the px around its last move and kMovesAhead more like it, else one more. A wider region
// holds longer, a narrower one narrows the cone less: the first that leaves w inside serves.
// (Not the point the end is at: its continuation is a wide direction, and signs against it
// cost as much as the exact sweep.)
template <class T>
template <class Key>
bool QuietMoves<T>::keyCone(const Key& key, EndCertificate<T>& c, Vec2<T> w) {
    const Particle<T>& other = key.other();
    const EndCertificate<T>& theirs = certs_[1 - key.index()];
    // A narrowing changes the cone the box was fitted to: the caller fits it again.
    c.boxInCone = false;
    auto serves = [&](Vec2<T> lo, Vec2<T> hi) {
        return narrowForRegion(c, lo, hi) && insideCone(c.u, c.v, dirOf(w, c.pivot));
    };
    if (theirs.box && theirs.inBox(other.position) && serves(theirs.lo, theirs.hi)) return true;
    for (const int moves : {kMovesAhead, 1}) {
        Vec2<T> lo, hi;
        motionRegion(other.previous, other.position, lo, hi, moves);
        if (serves(lo, hi)) return true;
    }
    // The last narrowing may have keyed the cone to a region that holds the other end: nothing
    // holds now (its corners' cone serves again, cornersServe).
    c.cone = false;
    return false;
}

// Builds end key.index()'s cone for its pivot state now, for an end at s moving to t; false when
// it cannot or should not.
template <class T>
template <class Key>
bool QuietMoves<T>::makeCone(const Key& key, EndCertificate<T>& c, const TileMap& map, Vec2<T> s, Vec2<T> t) {
    const std::size_t n = key.bends();
    const Particle<T>& other = key.other();
    if (n == 0 && !other.held()) {
        if (!buildPairAfterFree(key, c, map, s, t)) return false;
    } else {
        // Q, the point before the bend: a bend, or the other end.
        const Vec2<T> q = key.beforePivot();
        // The cone last left serves again on a swing back to its pivot; the one left now waits
        // in its place for the swing after.
        EndCertificate<T>& spare = spares_[key.index()];
        if (n == 1 && cornersServe(c, map, s, key.pivot())) {
            // Its corners' cone holds for any Q: it serves again while it holds the end.
        } else if (coneServes(spare, map, s, key.pivot(), n > 0, q)) {
            std::swap(c, spare);
        } else {
            if (c.built) spare = c;
            if (!(n == 1 && !other.held() ? buildConeAfterFree(key, c, map, s, t)
                                          : buildCone(c, map, s, t, key.pivot(), n > 0, q, q)))
                return false;
        }
        if (c.rekeyable && n == 1 && !other.held()) {
            if (!keyCone(key, c, s)) return false;
        } else if (c.rekeyable) {
            if (!narrowForRegion(c, q, q)) return false;
        } else {
            c.otherLo = n == 1 ? c.beforeLo : other.position;
            c.otherHi = n == 1 ? c.beforeHi : other.position;
        }
    }
    c.stamp = map.stamp();
    c.chain = key.chain();
    c.keyedToOther = n <= 1;
    c.cone = true;
    c.boxGeneration = kNoBoxGeneration; // its region may have changed
    return true;
}

} // namespace umirope::detail
