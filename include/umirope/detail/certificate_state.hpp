#pragma once
// What an end's quiet-move certificate holds (certificate.hpp builds and reads it): plain data,
// part of every rope, so rope.hpp needs it and nothing of the algorithms.

#include <cstdint>
#include <type_traits>

#include "umirope/detail/dir.hpp"
#include "umirope/detail/inline.hpp"
#include "umirope/vec2.hpp"

namespace umirope::detail {

/// A generation no grid ever has (box_grid.hpp): a certificate's cache holding it is empty.
inline constexpr std::uint64_t kNoBoxGeneration = 0;

/// True for the scalar whose exact signs are cheap (float: a double filter on precomputed rays,
/// insideConeOf). The others pay wide products per sign, so they build cones of narrow signs and
/// boxes that fit them (counted.hpp, docs/retro.md).
template <class T>
inline constexpr bool kCheapSigns = std::is_same_v<T, float>;

/// The cone of the corners alone that a rekeyable cone (EndCertificate::rekeyable) is narrowed
/// from. Only scalars with costly signs keep one: float builds its cones afresh, and its ropes
/// stay smaller and faster without the unused rays (docs/retro.md, "0.2.0 development notes").
template <class T, bool Kept = !kCheapSigns<T>>
struct CornersCone {
    Dir<T> cu{};     ///< rekeyable: the cone of the corners alone, from cu to cv
    Dir<T> cv{};     ///< (its last ray)
    Dir<T> around{}; ///< rekeyable: the direction d the cone was built around
};
template <class T>
struct CornersCone<T, false> {};

/// What one end knows about its quiet moves. Plain data: copying a rope copies it.
template <class T>
struct EndCertificate : CornersCone<T> {
    bool cone = false;         ///< the cone (conditions 2 and 3) holds for the key below
    std::uint64_t stamp = 0;   ///< the map's stamp it was built on
    std::uint64_t chain = 0;   ///< the rope's chain generation it was built for
    bool keyedToOther = false; ///< P or Q is the other end: valid only while it stays in the region
    Vec2<T> otherLo{};         ///< px, the region [otherLo, otherHi] (a point for a pivot or Q that
    Vec2<T> otherHi{};         ///< must stay put, the other end's box while it is free)
    bool pair = false;         ///< no bend, the other end free: no cone; the hull of S and the region
                               ///< must hold no convex corner (the swept triangle lies in it)
    bool strict = false;       ///< pair: corners lie on the hull's boundary, so the end must stay
                               ///< strictly inside S and the other end strictly inside the region
    Vec2<T> pivot{};           ///< P, px
    Dir<T> u{};                ///< the cone's first ray from P (it turns + toward v)
    Dir<T> v{};                ///< its last ray
    double ray[6]{};           ///< u's and v's differences and P, in double (float's filter, the disk)
    double reach2 = 0;         ///< float only: R², px², of the disk about P that must hold S when
                               ///< corners beyond it lie in the cone (0: any S in G)
    std::int64_t gx0 = 0;      ///< G, vertex indices: [gx0, gx1] × [gy0, gy1]
    std::int64_t gy0 = 0;
    std::int64_t gx1 = 0;
    std::int64_t gy1 = 0;
    bool box = false;       ///< S holds condition 1 and lies in G
    bool boxInCone = false; ///< S also lies strictly inside the cone and misses P
    bool proven = false;    ///< provenAt lies strictly inside the cone
    Vec2<T> provenAt{};     ///< px
    Vec2<T> lo{};           ///< S, px: grid vertices
    Vec2<T> hi{};
    std::uint8_t cooldown = 0; ///< moves to wait before building again after a failed build
    int limitedRay = 0;        ///< float only: 1 (u) or 2 (v) when the cone also holds the points on
                               ///< that ray nearer P than its nearest corner, at √limit2 px
    double limit2 = 0;         ///< px²: an end lying on a wall's face, in line with P and the
                               ///< face's far corner, is then inside its own cone
    bool built = false;        ///< a cone (not a pair) was built for the key below on map `stamp`
    bool bent = false;         ///< key: P is a bend (else the other end)
    Vec2<T> beforeLo{};        ///< key: the region [beforeLo, beforeHi], px, that holds Q, the point
    Vec2<T> beforeHi{};        ///< before the bend at P (one point, or the free other end's box)
    bool rekeyable = false;    ///< one bend, Q the free other end: u and v are the corners' cone (cu,
                               ///< cv; CornersCone) narrowed for Q's region [otherLo, otherHi]
                               ///< (narrowForRegion), so a new region costs a narrowing, not a build
    std::uint64_t boxGeneration = kNoBoxGeneration; ///< the boxes' generation (box_grid.hpp) boxClear
                                                    ///< was found for, with the region as it is now,
                                                    ///< or the grid's epoch when it missed the frame
    bool boxClear = false; ///< no box meets the region its moves sweep within (quiet_moves.hpp)

    UMIROPE_INLINE bool holdsFor(std::uint64_t mapStamp, std::uint64_t chainGen, Vec2<T> otherEnd) const {
        return cone && stamp == mapStamp && chain == chainGen && (!keyedToOther || inRegion(otherEnd));
    }
    /// The other end at q keeps the key: in the region, strictly inside it for a strict pair (a
    /// region that is one point must hold q exactly).
    UMIROPE_INLINE bool inRegion(Vec2<T> q) const {
        if (strict && !(otherLo == otherHi))
            return otherLo.x < q.x && q.x < otherHi.x && otherLo.y < q.y && q.y < otherHi.y;
        return !(q.x < otherLo.x) && !(otherHi.x < q.x) && !(q.y < otherLo.y) && !(otherHi.y < q.y);
    }
    bool inBox(Vec2<T> p) const { return !(p.x < lo.x) && !(hi.x < p.x) && !(p.y < lo.y) && !(hi.y < p.y); }
    bool inOpenBox(Vec2<T> p) const { return lo.x < p.x && p.x < hi.x && lo.y < p.y && p.y < hi.y; }
};

} // namespace umirope::detail
