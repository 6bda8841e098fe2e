#pragma once
/// @file play_text.hpp
/// What `umirope play` prints about a run, for the page that replays a level in the browser
/// (play.html). The text is the native command's, line for line: apps/cli/play.cpp prints the
/// same from `player` on, and `make web-test` checks, for every shipped level and replay, that
/// the browser's text and the native command's are identical (web/test/web_test.py).

#include <cstddef>
#include <cstdint>
#include <string>

#include "umirope/result.hpp"
#include "umirope_game/game.hpp"

namespace umirope::web {

/// One `--trace` line: "frame F player X,Y v VX,VY grounded|air lure STATE [length L rest R bends N]".
std::string stateLine(const game::Game& g);

/// What the line did over a run, as `umirope play` counts it: its wraps and unwraps summed over
/// every cast, and the most bends it had at once. see() it after every frame.
struct LineTally {
    std::uint64_t wraps = 0;       ///< wraps of the ropes of earlier casts
    std::uint64_t unwraps = 0;     ///< unwraps of the ropes of earlier casts
    std::size_t maxBends = 0;      ///< the most bends at once
    long long maxBendsFrame = -1;  ///< the first frame (counted from 1) with maxBends bends, or -1
    std::uint64_t castWraps = 0;   ///< wraps of the current cast's rope, as last seen
    std::uint64_t castUnwraps = 0; ///< unwraps of the current cast's rope, as last seen
    std::uint64_t casts = 0;       ///< casts seen so far

    void see(const game::Game& g);
    std::uint64_t totalWraps() const { return wraps + castWraps; }
    std::uint64_t totalUnwraps() const { return unwraps + castUnwraps; }
};

/// The summary after the run, from `player` on (player, lure, rope, line, goal, stats), each
/// line ending in '\n'.
std::string summaryText(const game::Game& g, const LineTally& line);

/// What a run printed: the trace lines (empty without a trace) and the summary.
struct PlayText {
    std::string trace;   ///< one stateLine a line, every traceEvery frames
    std::string summary; ///< summaryText after the last frame
};

/// Runs the level at levelPath (Tiled .tmj or ASCII .txt) with the umihara preset from the
/// replay at replayPath (empty: no input), as `umirope play LEVEL --replay REPLAY --frames N
/// --trace T` does. frames < 0 runs the replay's length (600 without a replay); traceEvery 0
/// traces nothing. Errors are the loaders' messages (file:line: what was expected).
Result<PlayText> play(const std::string& levelPath, const std::string& replayPath, long long frames,
                      long long traceEvery);

} // namespace umirope::web
