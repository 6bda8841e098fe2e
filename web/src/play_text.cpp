#include "play_text.hpp"

#include <cstdio>
#include <utility>

#include "umirope_game/input.hpp"
#include "umirope_game/level.hpp"

namespace umirope::web {

namespace {

/// The longest run, frames (as `umirope play --frames` allows).
constexpr long long kMaxFrames = 10'000'000;

std::string fmt(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(v));
    return buf;
}

const char* lureName(game::LureState s) {
    switch (s) {
    case game::LureState::Idle:
        return "idle";
    case game::LureState::Flying:
        return "flying";
    case game::LureState::Returning:
        return "returning";
    case game::LureState::Hooked:
        return "hooked";
    }
    return "?";
}

template <class... A>
std::string format(const char* f, A... args) {
    char buf[256];
    std::snprintf(buf, sizeof buf, f, args...);
    return buf;
}

} // namespace

std::string stateLine(const game::Game& g) {
    const auto& p = g.player();
    std::string s = "frame " + std::to_string(g.frame()) + " player " + fmt(p.position.x) + "," + fmt(p.position.y) +
                    " v " + fmt(p.velocity.x) + "," + fmt(p.velocity.y) + (p.grounded ? " grounded" : " air") +
                    " lure " + lureName(g.lure().state);
    if (const Rope* r = g.rope())
        s += " length " + fmt(r->currentLength()) + " rest " + fmt(g.restLength()) + " bends " +
             std::to_string(r->bends().size());
    return s;
}

void LineTally::see(const game::Game& g) {
    if (g.stats().casts != casts) { // a new cast is a new rope
        wraps += castWraps;
        unwraps += castUnwraps;
        castWraps = castUnwraps = 0;
        casts = g.stats().casts;
    }
    if (const Rope* r = g.rope()) {
        castWraps = r->stats().wraps;
        castUnwraps = r->stats().unwraps;
        if (r->bends().size() > maxBends) {
            maxBends = r->bends().size();
            maxBendsFrame = static_cast<long long>(g.frame());
        }
    }
}

std::string summaryText(const game::Game& g, const LineTally& line) {
    const auto& p = g.player();
    const auto box = g.playerBox();
    std::string out;
    out += "player   x " + fmt(p.position.x) + " y " + fmt(p.position.y) + " px (feet " + fmt(box.x + box.w * 0.5f) +
           "," + fmt(box.bottom()) + ") v " + fmt(p.velocity.x) + "," + fmt(p.velocity.y) + " px/frame " +
           (p.grounded ? "grounded" : "in the air") + "\n";
    const auto& lure = g.lure();
    out += std::string("lure     ") + lureName(lure.state);
    if (lure.state != game::LureState::Idle)
        out += " at " + fmt(lure.position.x) + "," + fmt(lure.position.y) + " px" +
               (lure.state == game::LureState::Hooked ? (lure.platform >= 0 ? " on a platform" : " on a tile") : "");
    out += "\n";
    if (const Rope* r = g.rope())
        out += "rope     length " + fmt(r->currentLength()) + " rest " + fmt(g.restLength()) + " stretch " +
               fmt(g.stretch()) + " px, bends " + std::to_string(r->bends().size()) + "\n";
    else
        out += "rope     none\n";
    out += format("line     %llu wraps, %llu unwraps, at most %zu bends",
                  static_cast<unsigned long long>(line.totalWraps()),
                  static_cast<unsigned long long>(line.totalUnwraps()), line.maxBends);
    if (line.maxBendsFrame >= 0) out += format(" (first on frame %lld)", line.maxBendsFrame);
    out += "\n";
    if (g.goalReached())
        out += format("goal     reached at frame %lld\n", g.goalFrame());
    else
        out += "goal     not reached\n";
    const auto& st = g.stats();
    out += format("stats    casts %llu hooks %llu misses %llu releases %llu snaps %llu falls %llu\n",
                  static_cast<unsigned long long>(st.casts), static_cast<unsigned long long>(st.hooks),
                  static_cast<unsigned long long>(st.misses), static_cast<unsigned long long>(st.releases),
                  static_cast<unsigned long long>(st.snaps), static_cast<unsigned long long>(st.falls));
    return out;
}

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
    LineTally line;
    for (long long f = 0; f < n; ++f) {
        const game::Input in = f < replayLength ? replay.frames[static_cast<std::size_t>(f)] : game::Input{};
        g.step(in);
        line.see(g);
        if (traceEvery > 0 && g.frame() % static_cast<unsigned long long>(traceEvery) == 0)
            out.trace += stateLine(g) + "\n";
    }
    out.summary = summaryText(g, line);
    return out;
}

} // namespace umirope::web
