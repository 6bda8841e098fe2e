#pragma once
/// @file limits.hpp
/// The library's limits and Umihara Kawase's constants, each written once with its reason.

#include <cstdint>
#include <string>

namespace umirope {

/// The largest coordinate, length or speed the library accepts, px (or px/frame): 2^24. Up to
/// it a float holds every whole pixel exactly, so tile coordinates, corners and the exact wrap
/// predicates (detail/predicates.hpp) stay exact; beyond it a float cannot tell neighbouring
/// pixels apart. Positions must lie strictly inside (-limit, limit), lengths at most limit.
inline constexpr float kCoordinateLimit = 16777216.0f;

/// The longest set length of a Q16.16 rope, px: a quarter of its range of 32768 px. An end
/// within ±16384 px of the origin (fixed.hpp) carried twice the set length further (a rod
/// released from zero length turns its whole correction into velocity) stays inside the range,
/// where the solve can measure it and pull it back; a saturated length has no direction.
inline constexpr float kFixedMaxLength = 8192.0f;
/// kCoordinateLimit as the error messages write it, "16777216": formatted from the constant, so
/// that the number stands in one place. For error paths only (it allocates).
inline std::string coordinateLimitText() { return std::to_string(static_cast<std::int64_t>(kCoordinateLimit)); }

/// The largest inverse mass an end may have (a mass of 1/65536). Larger ones make the mass
/// shares so uneven that a correction rounds to nothing; lock the end to pin it instead.
inline constexpr float kMaxInverseMass = 65536.0f;

/// The largest gravity a world accepts, px/frame² per component: far past any game (Umihara
/// Kawase's is 0.28), low enough that a frame's velocity stays well inside kCoordinateLimit.
inline constexpr float kMaxGravity = 4096.0f;

/// Umihara Kawase's gravity, px/frame² (y down): 18/64 = 0.28125, the value the seed, the game
/// preset and every demo scene use (exact in float and in 16.16 fixed point).
inline constexpr float kUmiharaGravity = 18.0f / 64.0f;

} // namespace umirope
