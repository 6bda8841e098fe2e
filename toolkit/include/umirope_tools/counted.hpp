#pragma once
/// @file counted.hpp
/// Counted arithmetic: a scalar wrapper that counts what the rope code does with it, so that the
/// cost of a solve is measured, not claimed (see `umirope budget`).
///
/// Counted<S> behaves like S and adds one to a thread-local counter per operation: add/subtract/
/// negate, multiply, divide, square root and reciprocal-table look-up. Its wide type counts the
/// predicate arithmetic (orientation tests of the wrap code) separately. Comparisons, copies,
/// conversions and power-of-two shifts are free (on a 65816 they are a CMP, a move or an ASL).

#include <cstdint>

#include "umirope/detail/predicates.hpp"
#include "umirope/reciprocal.hpp"
#include "umirope/scalar.hpp"

namespace umirope {

/// Operation counts (on this thread).
struct OpCounts {
    std::uint64_t add = 0;       ///< scalar additions, subtractions, negations
    std::uint64_t mul = 0;       ///< scalar multiplications
    std::uint64_t shortMul = 0;  ///< of mul, those with a factor under 1 in magnitude (a direction's
                                 ///< component, a table reciprocal, a friction): 16 × 32 bits in Q16.16
    std::uint64_t div = 0;       ///< scalar divisions by anything but a power of two
    std::uint64_t divPow2 = 0;   ///< divisions by a power of two (a tile size): shifts on a 65816
    std::uint64_t sqrt = 0;      ///< square roots
    std::uint64_t lookup = 0;    ///< reciprocal-table look-ups
    std::uint64_t wideAdd = 0;   ///< additions in the wide predicate type
    std::uint64_t wideMul = 0;   ///< multiplications in the wide predicate type (cross products)
    std::uint64_t wideDiv = 0;   ///< wide divisions (the event parameter of a wrap, ratio())
    std::uint64_t narrowAdd = 0; ///< predicate additions on whole px under 2^14: 16-bit on a 65816
    std::uint64_t narrowMul = 0; ///< predicate products of such differences: 16 × 16 bits
    std::uint64_t mixedMul = 0;  ///< predicate products of a narrow difference and a wide one

    friend constexpr OpCounts operator-(OpCounts a, OpCounts b) {
        return {a.add - b.add,          a.mul - b.mul,         a.shortMul - b.shortMul,   a.div - b.div,
                a.divPow2 - b.divPow2,  a.sqrt - b.sqrt,       a.lookup - b.lookup,       a.wideAdd - b.wideAdd,
                a.wideMul - b.wideMul,  a.wideDiv - b.wideDiv, a.narrowAdd - b.narrowAdd, a.narrowMul - b.narrowMul,
                a.mixedMul - b.mixedMul};
    }
    friend constexpr OpCounts operator+(OpCounts a, OpCounts b) {
        return {a.add + b.add,          a.mul + b.mul,         a.shortMul + b.shortMul,   a.div + b.div,
                a.divPow2 + b.divPow2,  a.sqrt + b.sqrt,       a.lookup + b.lookup,       a.wideAdd + b.wideAdd,
                a.wideMul + b.wideMul,  a.wideDiv + b.wideDiv, a.narrowAdd + b.narrowAdd, a.narrowMul + b.narrowMul,
                a.mixedMul + b.mixedMul};
    }
    friend constexpr bool operator==(const OpCounts&, const OpCounts&) = default;
};

/// The counts so far on this thread (take a copy before and subtract).
OpCounts& opCounts();

namespace detail {

/// The operators Counted and CountedWide share, on C's value `v`: +, − and negation count one
/// C::countAdd(), × one C::countMul(a, b), each before it computes; comparisons are free.
template <class C>
struct CountedOperators {
    friend C operator+(C a, C b) {
        C::countAdd();
        return C::of(a.v + b.v);
    }
    friend C operator-(C a, C b) {
        C::countAdd();
        return C::of(a.v - b.v);
    }
    friend C operator-(C a) {
        C::countAdd();
        return C::of(-a.v);
    }
    friend C operator*(C a, C b) {
        C::countMul(a, b);
        return C::of(a.v * b.v);
    }
    friend constexpr bool operator==(C a, C b) { return a.v == b.v; }
    friend constexpr bool operator!=(C a, C b) { return !(a.v == b.v); }
    friend constexpr bool operator<(C a, C b) { return a.v < b.v; }
    friend constexpr bool operator>(C a, C b) { return b.v < a.v; }
    friend constexpr bool operator<=(C a, C b) { return !(b.v < a.v); }
    friend constexpr bool operator>=(C a, C b) { return !(a.v < b.v); }
};

} // namespace detail

/// A wide predicate value that counts its arithmetic.
template <class W>
struct CountedWide : detail::CountedOperators<CountedWide<W>> {
    W v{};
    constexpr CountedWide() = default;
    constexpr explicit CountedWide(int i) : v(i) {}
    static constexpr CountedWide of(W w) {
        CountedWide c;
        c.v = w;
        return c;
    }
    static void countAdd() { ++opCounts().wideAdd; }
    static void countMul(CountedWide, CountedWide) { ++opCounts().wideMul; }
};

/// A scalar S whose arithmetic is counted in opCounts(). Counted<S>{n} is the integer n px.
template <class S>
struct Counted : detail::CountedOperators<Counted<S>> {
    S v{}; ///< the value

    constexpr Counted() = default;
    constexpr explicit Counted(int n) : v(ScalarTraits<S>::fromInt(n)) {}
    static constexpr Counted of(S s) {
        Counted c;
        c.v = s;
        return c;
    }

    static void countAdd() { ++opCounts().add; }
    static void countMul(Counted a, Counted b) {
        OpCounts& k = opCounts();
        ++k.mul;
        if (fraction(a.v) || fraction(b.v)) ++k.shortMul;
    }
    /// |v| < 1: a Q16.16 value whose magnitude fits the 16 fraction bits, so that a 65816
    /// multiplies it by another in 8 of its 8 × 8-bit products, not 16 (docs/retro.md).
    static bool fraction(S v) { return ScalarTraits<S>::fromInt(-1) < v && v < ScalarTraits<S>::fromInt(1); }
};

template <class S>
struct ScalarTraits<Counted<S>> {
    using Base = ScalarTraits<S>;
    using Wide = CountedWide<typename Base::Wide>;
    using C = Counted<S>;
    static constexpr const char* name = "counted";
    static constexpr float largest = Base::largest;
    static constexpr float maxLength = Base::maxLength;
    static C highest() { return C::of(Base::highest()); }
    static C fromFloat(float v) { return C::of(Base::fromFloat(v)); }
    static C fromInt(int v) { return C::of(Base::fromInt(v)); }
    static float toFloat(C v) { return Base::toFloat(v.v); }
    static double toDouble(C v) { return Base::toDouble(v.v); }
    static Wide toWide(C v) { return Wide::of(Base::toWide(v.v)); }
    static C sqrt(C v) {
        ++opCounts().sqrt;
        return C::of(Base::sqrt(v.v));
    }
    /// Counted as the sum of squares it is: two products, an add and a root.
    static C hypot(C x, C y) {
        OpCounts& k = opCounts();
        k.mul += 2;
        k.shortMul += std::uint64_t{C::fraction(x.v)} + std::uint64_t{C::fraction(y.v)};
        ++k.add;
        ++k.sqrt;
        return C::of(Base::hypot(x.v, y.v));
    }
    /// Counted as the product and the division it is (divide's count for the division).
    static C mulDiv(C a, C b, C c) {
        OpCounts& k = opCounts();
        ++k.mul;
        if (C::fraction(a.v) || C::fraction(b.v)) ++k.shortMul;
        countDivision(c.v);
        return C::of(Base::mulDiv(a.v, b.v, c.v));
    }
    static C floor(C v) { return C::of(Base::floor(v.v)); }
    static C stepUlp(C v, int dir) { return C::of(Base::stepUlp(v.v, dir)); }
    static std::int64_t floorToInt(C v) { return Base::floorToInt(v.v); }
    static C ratio(Wide num, Wide den) {
        ++opCounts().wideDiv;
        return C::of(Base::ratio(num.v, den.v));
    }
    static bool isFinite(C v) { return Base::isFinite(v.v); }
    static C divide(C num, C den) {
        countDivision(den.v);
        return C::of(Base::divide(num.v, den.v));
    }
    /// One division by den: a shift (divPow2) when den is a power of two, else a division.
    static void countDivision(S den) {
        const S one = Base::fromInt(1);
        const bool pow2 = S{} < den && TableOps<S>::scale(den, -TableOps<S>::exponent(den)) == one;
        ++(pow2 ? opCounts().divPow2 : opCounts().div);
    }
    /// True for a whole px under 2^14 in magnitude: differences of such values fit 16 bits and
    /// their products 32, so a 65816 computes a predicate on them with 16 × 16-bit products
    /// (docs/retro.md). Grid vertices, bends and the certificates' rays are such values.
    static bool narrow(C x) {
        return Base::floor(x.v) == x.v && Base::fromInt(-16384) < x.v && x.v < Base::fromInt(16384);
    }
    /// The exact sign of (a − b)(c − d) − (e − f)(g − h), counted as the filter's work: four
    /// differences, two products, one subtraction. A difference of two narrow() values is a
    /// narrow add, else a wide one; a product of two narrow differences is narrow, of one narrow
    /// and one wide "mixed" (16 × 32 bits on a 65816), else wide; the subtraction is narrow when
    /// both products are. The sign is the base's exactSign when it has one (float), else the
    /// expression in the base's wide type (Fixed, where it cannot round).
    static int exactSign(C a, C b, C c, C d, C e, C f, C g, C h) {
        const bool n1 = narrow(a) && narrow(b), n2 = narrow(c) && narrow(d);
        const bool n3 = narrow(e) && narrow(f), n4 = narrow(g) && narrow(h);
        OpCounts& k = opCounts();
        for (bool n : {n1, n2, n3, n4}) ++(n ? k.narrowAdd : k.wideAdd);
        for (int both : {int{n1} + int{n2}, int{n3} + int{n4}})
            ++(both == 2 ? k.narrowMul : (both == 1 ? k.mixedMul : k.wideMul));
        ++(n1 && n2 && n3 && n4 ? k.narrowAdd : k.wideAdd);
        return detail::ExactSign<S>::of(a.v, b.v, c.v, d.v, e.v, f.v, g.v, h.v);
    }
};

/// The table's shifts are free; its look-up is counted.
template <class S>
struct TableOps<Counted<S>> {
    static int exponent(Counted<S> len) { return TableOps<S>::exponent(len.v); }
    static Counted<S> scale(Counted<S> v, int e) { return Counted<S>::of(TableOps<S>::scale(v.v, e)); }
    static Counted<S> lookup(Counted<S> m) {
        ++opCounts().lookup;
        return Counted<S>::of(TableOps<S>::lookup(m.v));
    }
};

} // namespace umirope
