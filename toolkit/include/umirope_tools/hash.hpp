#pragma once
/// @file hash.hpp
/// A state hash for determinism checks: 64-bit FNV-1a over the exact bit patterns of every
/// rope's ends, bends, lengths and settings (and the world's frame count and gravity).
/// Two runs are the same run exactly when their hashes agree (barring a 2^-64 collision).
/// The bytes and the FNV-1a itself are the core's (umirope/detail/encode.hpp, which the snapshot
/// format uses); this header adds what a rope and a world feed into it.

#include <cstddef>
#include <cstdint>

#include "umirope/detail/encode.hpp"
#include "umirope/rope.hpp"
#include "umirope/world.hpp"

namespace umirope {

/// Feeds one rope's whole observable state into h.
template <class T, class B>
void hashRope(StateHash& h, const BasicRope<T, B>& r) {
    for (const Particle<T>* p : {&r.endA(), &r.endB()}) {
        h.vec(p->position);
        h.vec(p->previous);
        h.scalar(p->inverseMass);
        h.byte(static_cast<std::uint8_t>(p->kind));
    }
    h.u32(static_cast<std::uint32_t>(r.bends().size()));
    for (std::size_t i = 0; i < r.bends().size(); ++i) {
        h.vec(r.bends()[i].point);
        h.byte(static_cast<std::uint8_t>(r.bends()[i].side));
    }
    h.scalar(r.length());
    h.scalar(r.innerLength());
    h.scalar(r.stiffness());
    h.scalar(r.friction());
    h.byte(static_cast<std::uint8_t>(r.metric()));
    h.byte(static_cast<std::uint8_t>(r.mode()));
    h.byte(static_cast<std::uint8_t>(r.divide()));
}

/// The hash of one rope.
template <class T, class B>
std::uint64_t stateHash(const BasicRope<T, B>& r) {
    StateHash h;
    hashRope(h, r);
    return h.value();
}

/// The hash of a world: frame count, gravity and every rope in order.
template <class T, class B>
std::uint64_t stateHash(const BasicWorld<T, B>& w) {
    StateHash h;
    h.u64(w.frame());
    h.vec(w.gravity());
    h.u32(static_cast<std::uint32_t>(w.ropeCount()));
    for (const auto& r : w.ropes()) hashRope(h, r);
    return h.value();
}

} // namespace umirope
