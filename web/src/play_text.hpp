#pragma once
/// @file play_text.hpp
/// A level replayed as `umirope play` replays it, for the page that does so in the browser
/// (play.html). The text itself is umirope_game/play_text.hpp's, which the native command prints
/// too; `make web-test` checks, for every shipped level and replay, that the browser's text and
/// the native command's are identical (web/test/web_test.py).

#include <string>

#include "umirope/result.hpp"

namespace umirope::web {

/// What a run printed: the trace lines (empty without a trace) and the summary.
struct PlayText {
    std::string trace;   ///< one game::stateLine a line, every traceEvery frames
    std::string summary; ///< game::summaryText after the last frame
};

/// Runs the level at levelPath (Tiled .tmj or ASCII .txt) with the umihara preset from the
/// replay at replayPath (empty: no input), as `umirope play LEVEL --replay REPLAY --frames N
/// --trace T` does. frames < 0 runs the replay's length (600 without a replay); traceEvery 0
/// traces nothing. Errors are the loaders' messages (file:line: what was expected).
Result<PlayText> play(const std::string& levelPath, const std::string& replayPath, long long frames,
                      long long traceEvery);

} // namespace umirope::web
