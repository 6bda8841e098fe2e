#pragma once
/// @file preset.hpp
/// The gameplay constants, in px and frames at a fixed 60 Hz.
///
/// The "umihara" preset takes its numbers from the public RAM analysis of the SNES game
/// (TASVideos, "Umihara Kawase Physics"), where speeds are stored in 1/64 px per frame: gravity
/// 18, speed cap 384, jump 256, walking cap 96 ... all divided by 64 here. Where the page gives
/// no number (the rope's spring, the swing push, the player's box) the value is ours and says so.

#include <string_view>
#include <optional>

#include "umirope/limits.hpp"
#include "umirope/vec2.hpp"

namespace umirope::game {

/// Every tunable of the gameplay layer. Plain data; umiharaPreset() fills it.
struct Preset {
    // The player's body.
    Vec2<float> playerSize{8.0f, 16.0f}; ///< px, width × height of the player's box (ours: one
                                         ///< tile wide, two tall)
    // Gravity and speed limits.
    float gravity = kUmiharaGravity; ///< px/frame², added to the vertical speed every frame
    float maxSpeed = 384.0f / 64.0f; ///< px/frame, cap on |vx| and on |vy| separately (6)
    // Walking and jumping.
    float walkSpeed = 96.0f / 64.0f;          ///< px/frame, walking control never pushes past this (1.5)
    float walkAccelFromRest = 16.0f / 64.0f;  ///< px/frame², ground push when standing still (0.25)
    float walkAccel = 8.0f / 64.0f;           ///< px/frame², ground push when already moving (0.125)
    float airAccel = 4.0f / 64.0f;            ///< px/frame², air push, capped at walkSpeed (0.0625)
    float groundFriction = 8.0f / 64.0f;      ///< px/frame², slows a walker who lets go or is too fast
    float crouchFriction = 16.0f / 64.0f;     ///< px/frame², the same while crouching (Down, no line)
    float airFriction = 1.0f / 64.0f;         ///< px/frame, taken off |vx| once every airFrictionPeriod frames
    int airFrictionPeriod = 4;                ///< frames between two air-friction steps
    float jumpSpeed = 256.0f / 64.0f;         ///< px/frame, upward speed set by a jump (4)
    float walkOffSpeed = 80.0f / 64.0f;       ///< px/frame, downward speed set when walking off a ledge (1.25)
    // The lure and its line.
    float castSpeed = 4.0f;    ///< px/frame, lure speed on the way out
    float returnSpeed = 8.0f;  ///< px/frame, lure speed coming back after a miss
    float maxLine = 104.0f;    ///< px, line paid out when the lure turns back; also the longest rest length
    float minLine = 8.0f;      ///< px, shortest rest length reeling in can reach (ours)
    float reelSpeed = 2.0f;    ///< px/frame, rest length change while reeling in (Up) or out (Down)
    // The elastic rope (ours: the RAM page lists a stretch byte but not its force law).
    float ropeSpring = 1.0f / 32.0f;  ///< 1/frame², acceleration per px of stretch (px/frame² per px):
                                      ///< hanging still stretches the rope by gravity/ropeSpring = 9 px
    float ropeDamping = 1.0f / 16.0f; ///< 1/frame, share of the outward speed along the rope removed
                                      ///< each frame while stretched
    float ropeBreakStretch = 80.0f;   ///< px, stretch at which the line snaps
    float swingAccel = 6.0f / 64.0f;  ///< px/frame², left/right push while hanging (ours; capped by maxSpeed)
};

/// The constants of Umihara Kawase (SNES) in px and frames at 60 Hz.
constexpr Preset umiharaPreset() { return Preset{}; }

/// A floatier preset for people new to the rope: lower gravity, a longer and softer line.
constexpr Preset floatyPreset() {
    Preset p{};
    p.gravity = 12.0f / 64.0f;
    p.maxLine = 136.0f;
    p.ropeSpring = 1.0f / 48.0f;
    p.swingAccel = 8.0f / 64.0f;
    return p;
}

/// The preset called name ("umihara", "floaty"); empty when unknown.
inline std::optional<Preset> presetByName(std::string_view name) {
    if (name == "umihara") return umiharaPreset();
    if (name == "floaty") return floatyPreset();
    return std::nullopt;
}

} // namespace umirope::game
