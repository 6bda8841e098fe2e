#pragma once
/// @file reciprocal.hpp
/// Division through a table of reciprocals, as the seed proposes ("indexing in to a table of
/// reciprocals (1/1, 1/2, 1/3, 1/4, ...), and multiplying by this reciprocal in the place of the
/// division").
///
/// Sections: Divide · the table · TableOps<T> (float, Fixed) · tableReciprocal, normalizedOrZero.
///
/// The table holds 1/i for i = 512 … 1024 (kReciprocalEntries = 513 entries), each as the
/// 17-bit integer round(2^25 / i) (a 16-bit word on a SNES, plus the single entry 65536 at 512).
/// A length L > 0 is first brought into [1, 2) by a power of two, L = m·2^e (shifts only: on the
/// 65816 a count of ASL/LSR, here frexp or a bit scan). Then 1/m ≈ table[round(512·m)] / 2^16, and
/// the caller scales its numerator by 2^−e (shifts again) before multiplying: v / L = (v·2^−e)·(1/m).
/// So a division becomes one look-up and one multiplication per component.
///
/// Worst error of 1/m: the index rounding, |512·m − i| <= 1/2, gives a relative error below
/// 1/1024 = 0.0977 %, and the entry rounding adds at most 2^-16 relative: kReciprocalMaxError =
/// 0.0992 % bounds both (the tests sweep every mantissa of float's 23 bits' worth of steps).

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>

#include "umirope/fixed.hpp"
#include "umirope/metric.hpp"
#include "umirope/vec2.hpp"

namespace umirope {

// ---------------------------------------------------------------------------------------------
// Divide

/// How a normalizing division is done.
enum class Divide : std::uint8_t {
    Exact, ///< a true division (ScalarTraits<T>::divide)
    Table, ///< a look-up in the reciprocal table and a multiplication (no division at all)
};

/// Lower-case name, as used by the CLI and JSON ("exact", "table").
constexpr std::string_view divideName(Divide d) { return d == Divide::Table ? "table" : "exact"; }

/// Parses a name made by divideName; empty when unknown.
constexpr std::optional<Divide> parseDivide(std::string_view s) {
    if (s == "exact") return Divide::Exact;
    if (s == "table") return Divide::Table;
    return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// The table

/// The first index of the table (the table covers 1/i for i in [kReciprocalFirst, 2·kReciprocalFirst]).
inline constexpr int kReciprocalFirst = 512;
/// Number of entries.
inline constexpr int kReciprocalEntries = kReciprocalFirst + 1;
/// Largest relative error of a table reciprocal, |table(m)·m − 1|, for any m in [1, 2).
inline constexpr float kReciprocalMaxError = 0.000992f;

/// The table: entry k is round(2^25 / (512 + k)), the reciprocal of (512 + k)/512 in Q16.16.
inline constexpr std::array<std::uint32_t, kReciprocalEntries> kReciprocalTable = [] {
    std::array<std::uint32_t, kReciprocalEntries> t{};
    for (int k = 0; k < kReciprocalEntries; ++k) {
        const std::uint64_t i = static_cast<std::uint64_t>(kReciprocalFirst + k);
        t[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(((std::uint64_t{1} << 26) / i + 1) / 2);
    }
    return t;
}();

/// The table entry for a mantissa given as an index in [512, 1024], Q16.16 raw. An index
/// outside is clamped to the nearest end, so a bad length costs accuracy, never a stray read.
constexpr std::uint32_t reciprocalEntry(int index) {
    const int last = kReciprocalFirst + kReciprocalEntries - 1;
    const int k = index < kReciprocalFirst ? kReciprocalFirst : index > last ? last : index;
    return kReciprocalTable[static_cast<std::size_t>(k - kReciprocalFirst)];
}

// ---------------------------------------------------------------------------------------------
// TableOps<T>

/// The shifts and the look-up, per scalar. A new scalar specialises TableOps.
template <class T>
struct TableOps;

template <>
struct TableOps<float> {
    /// e such that len·2^−e is in [1, 2); len > 0.
    static int exponent(float len) {
        int e = 0;
        std::frexp(len, &e); // len = f·2^e, f in [0.5, 1)
        return e - 1;
    }
    /// v·2^e, exact (a shift of the exponent).
    static float scale(float v, int e) { return std::ldexp(v, e); }
    /// 1/m from the table for m in [1, 2].
    static float lookup(float m) {
        // m is in [1, 2) for every finite len > 0; the guard keeps an inf or NaN (which the
        // rope never makes) out of the int conversion, where it would be undefined.
        if (!(m >= 1.0f)) m = 1.0f;
        if (!(m <= 2.0f)) m = 2.0f;
        const int index = static_cast<int>(m * 512.0f + 0.5f);
        return static_cast<float>(reciprocalEntry(index)) * (1.0f / 65536.0f);
    }
};

template <>
struct TableOps<Fixed> {
    static int exponent(Fixed len) {
        std::uint32_t r = static_cast<std::uint32_t>(len.raw());
        int top = -1;
        while (r != 0) {
            r >>= 1;
            ++top;
        }
        return top - Fixed::kFractionBits;
    }
    /// v·2^e: a saturating left shift for e > 0, a rounded arithmetic right shift for e < 0.
    static Fixed scale(Fixed v, int e) {
        const std::int64_t raw = v.raw();
        if (e < 0) {
            if (e < -40) return Fixed{};
            const int k = -e;
            return Fixed::fromRaw(static_cast<Fixed::Raw>((raw + (std::int64_t{1} << (k - 1))) >> k));
        }
        if (e > 31) e = 31;
        return Fixed::fromRaw(Fixed::saturate(raw * (std::int64_t{1} << e)));
    }
    static Fixed lookup(Fixed m) {
        const int index = static_cast<int>((m.raw() + 64) >> 7); // round(512·m)
        return Fixed::fromRaw(static_cast<Fixed::Raw>(reciprocalEntry(index)));
    }
};

// ---------------------------------------------------------------------------------------------
// Using the table

/// 1/len from the table for len > 0 (one look-up; shifts only otherwise). Relative error below
/// kReciprocalMaxError plus T's rounding of the result.
template <class T>
T tableReciprocal(T len) {
    const int e = TableOps<T>::exponent(len);
    return TableOps<T>::scale(TableOps<T>::lookup(TableOps<T>::scale(len, -e)), -e);
}

/// The exponent e of a share that is exactly 2^e (e <= 0: 1, 1/2, 1/4 ...), or kNotAPowerOfTwo.
/// Equal masses give 1/2: the solver then halves by a shift, as a 65816 would, and the result is
/// the multiplication's to the bit (Q16.16 rounds both half up; a float product by 2^e is exact).
inline constexpr int kNotAPowerOfTwo = 1;
template <class T>
int shareExponent(T share) {
    if (!(T{} < share) || ScalarTraits<T>::fromInt(1) < share) return kNotAPowerOfTwo;
    const int e = TableOps<T>::exponent(share);
    return TableOps<T>::scale(share, -e) == ScalarTraits<T>::fromInt(1) ? e : kNotAPowerOfTwo;
}

/// v times a share whose shareExponent is e: a shift when there is one, else a multiplication.
template <class T>
T timesShare(T v, T share, int e) {
    return e == kNotAPowerOfTwo ? v * share : TableOps<T>::scale(v, e);
}

/// v / len, or zero when len <= 0 or is not finite, dividing as d says: with Divide::Exact two divisions (as
/// normalizedOrZero(v, m) does), with Divide::Table one look-up and two multiplications. For a
/// len already known (the solver has the end segments' lengths).
template <class T>
UMIROPE_INLINE Vec2<T> normalizedByLength(Vec2<T> v, T len, Divide d) {
    if (!(T{} < len) || !ScalarTraits<T>::isFinite(len)) return Vec2<T>{};
    if (d == Divide::Exact) return {ScalarTraits<T>::divide(v.x, len), ScalarTraits<T>::divide(v.y, len)};
    const int e = TableOps<T>::exponent(len);
    const T inv = TableOps<T>::lookup(TableOps<T>::scale(len, -e));
    return {TableOps<T>::scale(v.x, -e) * inv, TableOps<T>::scale(v.y, -e) * inv};
}

/// v scaled so that length(result, m) ≈ 1, or zero for a zero v, dividing as d says. With
/// Divide::Table: one look-up and two multiplications, v·2^−e times 1/m, with no division.
template <class T>
Vec2<T> normalizedOrZero(Vec2<T> v, Metric m, Divide d) {
    if (d == Divide::Exact) return normalizedOrZero(v, m);
    return normalizedByLength(v, length(v, m), d);
}

} // namespace umirope
