#include "play_text.hpp"

#include <utility>

#include "umirope_game/input.hpp"
#include "umirope_game/level.hpp"
#include "umirope_game/play_text.hpp"

namespace umirope::web {

namespace {

/// The longest run, frames (as `umirope play --frames` allows).
constexpr long long kMaxFrames = 10'000'000;

} // namespace

Result<PlayText> play(const std::string& levelPath, const std::string& replayPath, long long frames,
                      long long traceEvery) {
    auto level = game::loadLevel(levelPath);
    if (!level) return level.error();
    game::Replay replay;
    if (!replayPath.empty()) {
        auto r = game::loadReplay(replayPath);
        if (!r) return r.error();
        replay = std::move(r).value();
    }
    if (frames > kMaxFrames) return Error{"frames: must be from 0 to 10000000"};
    if (traceEvery < 0) return Error{"trace: must be 0 (off) or a number of frames"};
    const long long replayLength = static_cast<long long>(replay.frames.size());
    const long long n = frames >= 0 ? frames : (replayPath.empty() ? 600 : replayLength);
    auto made = game::Game::create(std::move(level).value());
    if (!made) return made.error();
    game::Game g = std::move(made).value();
    PlayText out;
    game::LineTally line;
    for (long long f = 0; f < n; ++f) {
        const game::Input in = f < replayLength ? replay.frames[static_cast<std::size_t>(f)] : game::Input{};
        g.step(in);
        line.see(g);
        if (traceEvery > 0 && g.frame() % static_cast<unsigned long long>(traceEvery) == 0)
            out.trace += game::stateLine(g) + "\n";
    }
    out.summary = game::summaryText(g, line);
    return out;
}

} // namespace umirope::web
