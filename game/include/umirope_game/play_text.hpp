#pragma once
/// @file play_text.hpp
/// The text `umirope play` prints about a run, for every program that prints it: the command
/// (apps/cli/play.cpp) and the page that replays a level in the browser (web/), whose texts must
/// agree byte for byte (`make web-test` compares them for every shipped level and replay).
///
/// Sections: names · LineTally · the text.

#include <cstddef>
#include <cstdint>
#include <string>

#include "umirope_game/game.hpp"

namespace umirope::game {

// ---------------------------------------------------------------------------------------------
// Names

/// "idle", "flying", "returning" or "hooked", as the text and the JSON of `umirope play` say it.
const char* lureName(LureState s);

// ---------------------------------------------------------------------------------------------
// LineTally

/// What the line did over a run: its wraps and unwraps summed over every cast (each cast is a new
/// rope, whose own counts start at 0), and the most bends it had at once. see() it after every
/// frame.
struct LineTally {
    std::uint64_t wraps = 0;       ///< wraps of the ropes of earlier casts
    std::uint64_t unwraps = 0;     ///< unwraps of the ropes of earlier casts
    std::size_t maxBends = 0;      ///< the most bends at once
    long long maxBendsFrame = -1;  ///< the first frame (counted from 1) with maxBends bends, or -1
    std::uint64_t castWraps = 0;   ///< wraps of the current cast's rope, as last seen
    std::uint64_t castUnwraps = 0; ///< unwraps of the current cast's rope, as last seen
    std::uint64_t casts = 0;       ///< casts seen so far

    void see(const Game& g);
    std::uint64_t totalWraps() const { return wraps + castWraps; }
    std::uint64_t totalUnwraps() const { return unwraps + castUnwraps; }
};

// ---------------------------------------------------------------------------------------------
// The text (px and px/frame to 1/1000, "%.3f")

/// One `--trace` line, without its '\n': "frame F player X,Y v VX,VY grounded|air lure STATE
/// [length L rest R bends N]".
std::string stateLine(const Game& g);

/// The summary after a run, from `player` on (player, lure, rope, line, goal, stats), each line
/// ending in '\n'. (`umirope play` prints the level, preset and frames lines before it.)
std::string summaryText(const Game& g, const LineTally& line);

} // namespace umirope::game
