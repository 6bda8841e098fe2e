#pragma once
/// @file fixed.hpp
/// Fixed-point scalar for the retro (SNES-like) configuration of the rope.
///
/// Sections: overflow reporting · FixedWide (exact predicates) · Fixed · ScalarTraits<Fixed>.
///
/// Format: Q16.16 in a two's complement std::int32_t. A value v stands for v.raw() / 65536 px.
///   resolution 1/65536 px = 1.53e-5 px; range [−32768, 32768 − 1/65536] px.
/// The saturated extremes Fixed::lowest() and Fixed::highest() stand for "overflowed": every
/// operation whose exact result does not fit is clamped to them and counted in
/// fixedOverflowCount() (except ScalarTraits<Fixed>::divide, see there) (sticky until resetFixedOverflowCount()), and
/// ScalarTraits<Fixed>::isFinite calls them non-finite, so the rope's API edge refuses them like float infinities.
/// Rounding: + − are exact; × rounds to nearest (halves up); ÷ rounds toward −∞ (so cell indices
/// computed as floor(x / tile) are exact); sqrt rounds down. Nothing here is undefined behaviour:
/// products use 64-bit (and 128-bit for predicates) intermediates, and the only shifts of negative
/// values are right shifts, which C++20 defines as arithmetic (floor).
///
/// A rope in Fixed must keep every point within ±16384 px of the origin so that a difference of
/// two positions also fits (a map up to 16384 px a side).

#include <compare>
#include <cstdint>
#include <limits>

#include "umirope/scalar.hpp"

namespace umirope {

// ---------------------------------------------------------------------------------------------
// Overflow reporting

/// Operations on Fixed (on this thread) whose result did not fit and was saturated. Sticky.
std::uint64_t fixedOverflowCount();
/// Sets fixedOverflowCount() back to 0.
void resetFixedOverflowCount();

namespace detail {
/// Counts one saturated Fixed result. Not constexpr on purpose: an overflow inside a constant
/// expression is a compile error instead of a silent clamp.
void noteFixedOverflow();

__extension__ typedef __int128 Int128;
__extension__ typedef unsigned __int128 UInt128;
} // namespace detail

// ---------------------------------------------------------------------------------------------
// FixedWide

/// The wide type of Fixed for geometric predicates: a 128-bit integer counted in the unit of the
/// raw values it is made from (toWide(x) is x.raw()). A cross product of two differences of
/// Q16.16 positions needs 67 bits and is exact here. Arithmetic wraps modulo 2^128 (no UB);
/// within the rope's range it never wraps.
struct FixedWide {
    detail::Int128 v = 0; ///< the value, in the unit of whatever raw numbers it was built from

    constexpr FixedWide() = default;
    /// An integer value (used for signs and small constants).
    constexpr explicit FixedWide(int i) : v(i) {}
    static constexpr FixedWide of(detail::Int128 x) {
        FixedWide w;
        w.v = x;
        return w;
    }

    friend constexpr FixedWide operator+(FixedWide a, FixedWide b) {
        return of(static_cast<detail::Int128>(static_cast<detail::UInt128>(a.v) + static_cast<detail::UInt128>(b.v)));
    }
    friend constexpr FixedWide operator-(FixedWide a, FixedWide b) {
        return of(static_cast<detail::Int128>(static_cast<detail::UInt128>(a.v) - static_cast<detail::UInt128>(b.v)));
    }
    friend constexpr FixedWide operator-(FixedWide a) { return FixedWide{} - a; }
    friend constexpr FixedWide operator*(FixedWide a, FixedWide b) {
        return of(static_cast<detail::Int128>(static_cast<detail::UInt128>(a.v) * static_cast<detail::UInt128>(b.v)));
    }
    friend constexpr bool operator==(FixedWide a, FixedWide b) { return a.v == b.v; }
    friend constexpr bool operator!=(FixedWide a, FixedWide b) { return a.v != b.v; }
    friend constexpr bool operator<(FixedWide a, FixedWide b) { return a.v < b.v; }
    friend constexpr bool operator>(FixedWide a, FixedWide b) { return a.v > b.v; }
    friend constexpr bool operator<=(FixedWide a, FixedWide b) { return a.v <= b.v; }
    friend constexpr bool operator>=(FixedWide a, FixedWide b) { return a.v >= b.v; }
};

// ---------------------------------------------------------------------------------------------
// Fixed

/// A Q16.16 two's complement number of px (see the file comment for range, resolution and
/// overflow). Trivially copyable; Fixed{} is 0 and Fixed{n} is the integer n px.
class Fixed {
public:
    using Raw = std::int32_t;
    static constexpr int kFractionBits = 16;                ///< bits after the binary point
    static constexpr Raw kOneRaw = Raw{1} << kFractionBits; ///< raw value of 1 px
    static constexpr Raw kMaxRaw = std::numeric_limits<Raw>::max();
    static constexpr Raw kMinRaw = std::numeric_limits<Raw>::min();

    constexpr Fixed() = default;
    /// The integer n px; saturates (and reports) outside [−32768, 32767].
    constexpr explicit Fixed(int n) : raw_(saturate(std::int64_t{n} * kOneRaw)) {}

    /// The value raw / 65536 px.
    static constexpr Fixed fromRaw(Raw raw) {
        Fixed f;
        f.raw_ = raw;
        return f;
    }
    /// v rounded to the nearest 1/65536 px; NaN becomes 0, out of range saturates (both reported).
    static constexpr Fixed fromFloat(double v) {
        if (!(v == v)) {
            detail::noteFixedOverflow();
            return Fixed{};
        }
        const double scaled = v * 65536.0 + 0.5;
        if (!(scaled < 2147483648.0)) return fromRaw(saturate(std::int64_t{kMaxRaw} + 1));
        if (!(scaled >= -2147483648.0)) return fromRaw(saturate(std::int64_t{kMinRaw} - 1));
        std::int64_t t = static_cast<std::int64_t>(scaled); // toward zero
        if (static_cast<double>(t) > scaled) --t;           // floor
        return fromRaw(static_cast<Raw>(t));
    }
    /// The largest value, 32768 − 1/65536 px; also what an overflow upward saturates to.
    static constexpr Fixed highest() { return fromRaw(kMaxRaw); }
    /// The smallest value, −32768 px; also what an overflow downward saturates to.
    static constexpr Fixed lowest() { return fromRaw(kMinRaw); }
    /// The resolution, 1/65536 px.
    static constexpr Fixed epsilon() { return fromRaw(1); }

    /// The two's complement bits: value × 65536.
    constexpr Raw raw() const { return raw_; }
    /// The value as a float (rounded to float's 24-bit mantissa).
    constexpr float toFloat() const { return static_cast<float>(raw_) * (1.0f / 65536.0f); }
    /// The value as a double (exact).
    constexpr double toDouble() const { return static_cast<double>(raw_) * (1.0 / 65536.0); }

    friend constexpr Fixed operator+(Fixed a, Fixed b) {
        return fromRaw(saturate(std::int64_t{a.raw_} + std::int64_t{b.raw_}));
    }
    friend constexpr Fixed operator-(Fixed a, Fixed b) {
        return fromRaw(saturate(std::int64_t{a.raw_} - std::int64_t{b.raw_}));
    }
    friend constexpr Fixed operator-(Fixed a) { return fromRaw(saturate(-std::int64_t{a.raw_})); }
    /// Product rounded to nearest (64-bit intermediate, then an arithmetic shift).
    friend constexpr Fixed operator*(Fixed a, Fixed b) {
        const std::int64_t p = std::int64_t{a.raw_} * std::int64_t{b.raw_}; // |p| <= 2^62
        return fromRaw(saturate((p + (std::int64_t{1} << (kFractionBits - 1))) >> kFractionBits));
    }
    /// Quotient rounded toward −∞; a zero divisor gives 0 (like ScalarTraits<float>::divide).
    friend constexpr Fixed operator/(Fixed a, Fixed b) {
        if (b.raw_ == 0) return Fixed{};
        const std::int64_t n = std::int64_t{a.raw_} * kOneRaw; // |n| <= 2^47
        const std::int64_t d = b.raw_;
        std::int64_t q = n / d;
        if ((n % d != 0) && ((n < 0) != (d < 0))) --q;
        return fromRaw(saturate(q));
    }
    Fixed& operator+=(Fixed o) { return *this = *this + o; }
    Fixed& operator-=(Fixed o) { return *this = *this - o; }
    Fixed& operator*=(Fixed o) { return *this = *this * o; }

    friend constexpr bool operator==(Fixed a, Fixed b) = default;
    friend constexpr std::strong_ordering operator<=>(Fixed a, Fixed b) = default;

    /// Clamps a wide raw value into Raw, reporting when it had to.
    static constexpr Raw saturate(std::int64_t v) {
        if (v > kMaxRaw) {
            detail::noteFixedOverflow();
            return kMaxRaw;
        }
        if (v < kMinRaw) {
            detail::noteFixedOverflow();
            return kMinRaw;
        }
        return static_cast<Raw>(v);
    }

private:
    Raw raw_ = 0;
};

namespace detail {
/// floor(sqrt(x)) for any 64-bit x, bit by bit (the 65816's way: shifts, adds, compares).
constexpr std::uint64_t isqrt64(std::uint64_t x) {
    std::uint64_t result = 0;
    std::uint64_t bit = std::uint64_t{1} << 62;
    while (bit > x) bit >>= 2;
    while (bit != 0) {
        if (x >= result + bit) {
            x -= result + bit;
            result = (result >> 1) + bit;
        } else {
            result >>= 1;
        }
        bit >>= 2;
    }
    return result;
}
} // namespace detail

/// floor(sqrt(v)) in Q16.16 (an integer square root of raw·2^16, bit by bit); 0 for v <= 0.
constexpr Fixed fixedSqrt(Fixed v) {
    if (v.raw() <= 0) return Fixed{};
    const std::uint64_t x = static_cast<std::uint64_t>(v.raw()) << Fixed::kFractionBits; // < 2^47
    return Fixed::fromRaw(static_cast<Fixed::Raw>(detail::isqrt64(x)));                  // < 2^24
}

/// sqrt(x² + y²), px: what fixedSqrt(x·x + y·y) gives, to the bit, while the sum fits; past
/// 181 px, where a Q16.16 square saturates, the squares and their sum stay in 64 bits, so only
/// a length of 32768 px or more saturates (and is reported).
constexpr Fixed fixedHypot(Fixed x, Fixed y) {
    // Each square rounded to nearest as Fixed's × rounds it: raw² / 2^16, at most 2^46.
    auto square = [](Fixed v) {
        const std::int64_t r = v.raw();
        return static_cast<std::uint64_t>((r * r + (std::int64_t{1} << (Fixed::kFractionBits - 1))) >>
                                          Fixed::kFractionBits);
    };
    const std::uint64_t sum = square(x) + square(y);                         // < 2^47 raw px²
    const std::uint64_t root = detail::isqrt64(sum << Fixed::kFractionBits); // < 2^32
    return Fixed::fromRaw(Fixed::saturate(static_cast<std::int64_t>(root)));
}

// ---------------------------------------------------------------------------------------------
// ScalarTraits<Fixed>

template <>
struct ScalarTraits<Fixed> {
    /// Exact: orient() of Q16.16 positions is computed without rounding.
    using Wide = FixedWide;
    static constexpr const char* name = "fixed";
    /// The largest whole px a Q16.16 holds, px: grid coordinates up to it are exact.
    static constexpr float largest = 32767.0f;
    /// The longest set length a rope may have, px (limits.hpp's kFixedMaxLength).
    static constexpr float maxLength = kFixedMaxLength;
    /// The largest value: min(v, highest()) is v for every value.
    static constexpr Fixed highest() { return Fixed::highest(); }
    static constexpr Fixed fromFloat(float v) { return Fixed::fromFloat(static_cast<double>(v)); }
    static constexpr Fixed fromInt(int v) { return Fixed{v}; }
    static constexpr float toFloat(Fixed v) { return v.toFloat(); }
    /// v as a double, exactly (host arithmetic that bounds a search, never a result).
    static constexpr double toDouble(Fixed v) { return v.toDouble(); }
    static constexpr FixedWide toWide(Fixed v) { return FixedWide{v.raw()}; }
    static constexpr Fixed sqrt(Fixed v) { return fixedSqrt(v); }
    /// sqrt(x² + y²), px, without the overflow of a Q16.16 square past 181 px (fixedHypot).
    static constexpr Fixed hypot(Fixed x, Fixed y) { return fixedHypot(x, y); }
    /// a·b / c, px: divide(a·b, c) to the bit, with the product kept in 64 bits rather than
    /// saturated, so only a quotient out of range clamps (reported, as Fixed's × would).
    static constexpr Fixed mulDiv(Fixed a, Fixed b, Fixed c) {
        if (c.raw() == 0) return Fixed{};
        const std::int64_t half = std::int64_t{1} << (Fixed::kFractionBits - 1);
        const std::int64_t p = (std::int64_t{a.raw()} * b.raw() + half) >> Fixed::kFractionBits; // < 2^47
        const detail::Int128 n = static_cast<detail::Int128>(p) * Fixed::kOneRaw;
        const detail::Int128 d = c.raw();
        detail::Int128 q = n / d;
        if ((n % d != 0) && ((n < 0) != (d < 0))) --q;
        if (q > Fixed::kMaxRaw) return Fixed::fromRaw(Fixed::saturate(std::int64_t{Fixed::kMaxRaw} + 1));
        if (q < Fixed::kMinRaw) return Fixed::fromRaw(Fixed::saturate(std::int64_t{Fixed::kMinRaw} - 1));
        return Fixed::fromRaw(static_cast<Fixed::Raw>(q));
    }
    static constexpr Fixed floor(Fixed v) { return Fixed::fromRaw(v.raw() & ~(Fixed::kOneRaw - 1)); }
    /// floor(v) as an integer (an arithmetic shift).
    static constexpr std::int64_t floorToInt(Fixed v) { return std::int64_t{v.raw()} >> Fixed::kFractionBits; }
    /// num / den as a Fixed in [0, 1] (truncated; 0 for den == 0 or a negative quotient).
    static constexpr Fixed ratio(FixedWide num, FixedWide den) {
        if (den.v == 0) return Fixed{};
        detail::Int128 n = num.v, d = den.v;
        if (d < 0) {
            n = -n;
            d = -d;
        }
        if (n <= 0) return Fixed{};
        if (n >= d) return Fixed{1};
        return Fixed::fromRaw(static_cast<Fixed::Raw>((n * Fixed::kOneRaw) / d)); // n < 2^70
    }
    /// False for the saturated extremes, which stand for overflowed (infinite) values.
    static constexpr bool isFinite(Fixed v) { return v.raw() != Fixed::kMaxRaw && v.raw() != Fixed::kMinRaw; }
    /// v moved by one raw unit (2^-16 px) toward +∞ (dir > 0) or −∞ (dir < 0), saturating.
    static constexpr Fixed stepUlp(Fixed v, int dir) {
        if (dir > 0) return v.raw() == Fixed::kMaxRaw ? v : Fixed::fromRaw(v.raw() + 1);
        return v.raw() == Fixed::kMinRaw ? v : Fixed::fromRaw(v.raw() - 1);
    }
    /// num / den rounded toward −∞; 0 for a zero divisor. Unlike Fixed's operator/, a quotient
    /// beyond the range is clamped without being reported: the rope code divides to get ray
    /// parameters t = distance / step (collide.hpp), where a tiny step gives a huge t that only
    /// needs to compare as "beyond the motion", as a huge float would. Its other quotients
    /// (v / length, mass shares) are at most 1 in size.
    static constexpr Fixed divide(Fixed num, Fixed den) {
        if (den.raw() == 0) return Fixed{};
        const std::int64_t n = std::int64_t{num.raw()} * Fixed::kOneRaw;
        const std::int64_t d = den.raw();
        std::int64_t q = n / d;
        if ((n % d != 0) && ((n < 0) != (d < 0))) --q;
        if (q > Fixed::kMaxRaw) q = Fixed::kMaxRaw;
        if (q < Fixed::kMinRaw) q = Fixed::kMinRaw;
        return Fixed::fromRaw(static_cast<Fixed::Raw>(q));
    }
};

} // namespace umirope
