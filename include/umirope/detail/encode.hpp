#pragma once
/// @file encode.hpp
/// The exact bytes of a state: scalars as their bit patterns (scalarBits), integers, scalars and
/// vectors as little-endian bytes (LittleEndianEncoder), and the 64-bit FNV-1a over such bytes
/// (StateHash). The snapshot format (snapshot.hpp) is written and checksummed with them, and the
/// tools' state hash (umirope_tools/hash.hpp) feeds the same bytes.

#include <bit>
#include <cstddef>
#include <cstdint>

#include "umirope/fixed.hpp"
#include "umirope/vec2.hpp"

namespace umirope {

/// The 32 bits that represent a scalar exactly: float's IEEE bits, Fixed's raw value.
inline std::uint32_t scalarBits(float v) { return std::bit_cast<std::uint32_t>(v); }
inline std::uint32_t scalarBits(Fixed v) { return static_cast<std::uint32_t>(v.raw()); }

/// The inverse of scalarBits.
template <class T>
T scalarFromBits(std::uint32_t bits);
template <>
inline float scalarFromBits<float>(std::uint32_t bits) {
    return std::bit_cast<float>(bits);
}
template <>
inline Fixed scalarFromBits<Fixed>(std::uint32_t bits) {
    return Fixed::fromRaw(static_cast<Fixed::Raw>(bits));
}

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

} // namespace umirope
