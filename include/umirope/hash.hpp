#pragma once
/// @file hash.hpp
/// A state hash for determinism checks: 64-bit FNV-1a over the exact bit patterns of every
/// rope's ends, bends, lengths and settings (and the world's frame count and gravity).
/// Two runs are the same run exactly when their hashes agree (barring a 2^-64 collision).

#include <bit>
#include <cstddef>
#include <cstdint>

#include "umirope/fixed.hpp"
#include "umirope/rope.hpp"
#include "umirope/world.hpp"

namespace umirope {

/// The 32 bits that represent a scalar exactly: float's IEEE bits, Fixed's raw value.
inline std::uint32_t scalarBits(float v) { return std::bit_cast<std::uint32_t>(v); }
inline std::uint32_t scalarBits(Fixed v) { return static_cast<std::uint32_t>(v.raw()); }

/// The inverse of scalarBits.
template <class T>
T scalarFromBits(std::uint32_t bits);
template <>
inline float scalarFromBits<float>(std::uint32_t bits) { return std::bit_cast<float>(bits); }
template <>
inline Fixed scalarFromBits<Fixed>(std::uint32_t bits) { return Fixed::fromRaw(static_cast<Fixed::Raw>(bits)); }

/// Writes integers, scalars (their exact bits) and vectors as little-endian bytes into
/// Self::byte. The state hash and the snapshot writer share it, so both see the same bytes.
template <class Self>
struct LittleEndianEncoder {
    void u8(std::uint8_t v) { self().byte(v); }
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) self().byte(static_cast<std::uint8_t>(v >> (8 * i)));
    }
    void u64(std::uint64_t v) {
        for (int i = 0; i < 8; ++i) self().byte(static_cast<std::uint8_t>(v >> (8 * i)));
    }
    void bytes(const std::uint8_t* p, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) self().byte(p[i]);
    }
    template <class T>
    void scalar(T v) {
        u32(scalarBits(v));
    }
    template <class T>
    void vec(Vec2<T> v) {
        scalar(v.x);
        scalar(v.y);
    }

private:
    Self& self() { return static_cast<Self&>(*this); }
};

/// 64-bit FNV-1a, fed little-endian integers.
class StateHash : public LittleEndianEncoder<StateHash> {
public:
    static constexpr std::uint64_t kOffset = 14695981039346656037ull;
    static constexpr std::uint64_t kPrime = 1099511628211ull;

    void byte(std::uint8_t b) {
        h_ ^= b;
        h_ *= kPrime;
    }
    std::uint64_t value() const { return h_; }

private:
    std::uint64_t h_ = kOffset;
};

/// Feeds one rope's whole observable state into h.
template <class T, class B>
void hashRope(StateHash& h, const BasicRope<T, B>& r) {
    for (const Particle<T>* p : {&r.endA(), &r.endB()}) {
        h.vec(p->position);
        h.vec(p->previous);
        h.scalar(p->inverseMass);
        h.byte(p->locked ? 1 : 0);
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
