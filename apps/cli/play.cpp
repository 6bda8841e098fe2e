// umirope play: runs a level headless from a recorded input file and prints the final state.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "command.hpp"
#include "umirope_game/game.hpp"
#include "umirope_game/input.hpp"
#include "umirope_game/level.hpp"
#include "umirope_game/preset.hpp"

namespace umirope::cli {
namespace {

struct PlayOptions {
    std::string level;
    std::string replay;
    std::string record;
    std::string preset = "umihara";
    long long frames = -1;
    long long trace = 0;
    bool requireGoal = false;
    bool stopAtGoal = false;
};

std::string fmt(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(v));
    return buf;
}

const char* lureName(game::LureState s) {
    switch (s) {
    case game::LureState::Idle: return "idle";
    case game::LureState::Flying: return "flying";
    case game::LureState::Returning: return "returning";
    case game::LureState::Hooked: return "hooked";
    }
    return "?";
}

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

int runPlay(const PlayOptions& o) {
    auto preset = game::presetByName(o.preset);
    if (!preset) return fail("--preset: unknown preset '" + o.preset + "' (expected umihara or floaty)");
    auto level = game::loadLevel(o.level);
    if (!level) return fail(level.error().message);
    game::Replay replay;
    if (!o.replay.empty()) {
        auto r = game::loadReplay(o.replay);
        if (!r) return fail(r.error().message);
        replay = std::move(r).value();
    }
    if (o.frames < -1 || o.frames > 10'000'000) return fail("--frames: must be from 0 to 10000000");
    if (o.trace < 0) return fail("--trace: must be 0 (off) or a number of frames");
    const long long frames = o.frames >= 0 ? o.frames : (o.replay.empty() ? 600 : static_cast<long long>(replay.frames.size()));
    const std::string levelInfo = o.level + " (" + std::to_string(level.value().map.width()) + "x" +
                                  std::to_string(level.value().map.height()) + " tiles of " +
                                  std::to_string(level.value().map.tileSize()) + " px, " +
                                  std::to_string(level.value().platforms.size()) + " platforms, " +
                                  std::to_string(level.value().stalks.size()) + " stalks)";
    auto made = game::Game::create(std::move(level).value(), *preset);
    if (!made) return fail(made.error().message);
    game::Game g = std::move(made).value();

    game::Replay played;
    played.level = o.level;
    for (long long f = 0; f < frames; ++f) {
        const game::Input in = f < static_cast<long long>(replay.frames.size()) ? replay.frames[static_cast<std::size_t>(f)]
                                                                               : game::Input{};
        g.step(in);
        played.frames.push_back(in);
        if (o.trace > 0 && g.frame() % static_cast<unsigned long long>(o.trace) == 0) std::printf("%s\n", stateLine(g).c_str());
        if (o.stopAtGoal && g.goalReached()) break;
    }
    if (!o.record.empty())
        if (Status saved = game::saveReplay(o.record, played); !saved) return fail(saved.error().message);

    const auto& p = g.player();
    const auto box = g.playerBox();
    std::printf("level    %s\n", levelInfo.c_str());
    std::printf("preset   %s\n", o.preset.c_str());
    std::printf("frames   %llu\n", static_cast<unsigned long long>(g.frame()));
    std::printf("player   x %s y %s px (feet %s,%s) v %s,%s px/frame %s\n", fmt(p.position.x).c_str(),
                fmt(p.position.y).c_str(), fmt(box.x + box.w * 0.5f).c_str(), fmt(box.bottom()).c_str(),
                fmt(p.velocity.x).c_str(), fmt(p.velocity.y).c_str(), p.grounded ? "grounded" : "in the air");
    const auto& lure = g.lure();
    std::printf("lure     %s", lureName(lure.state));
    if (lure.state != game::LureState::Idle)
        std::printf(" at %s,%s px%s", fmt(lure.position.x).c_str(), fmt(lure.position.y).c_str(),
                    lure.state == game::LureState::Hooked ? (lure.platform >= 0 ? " on a platform" : " on a tile") : "");
    std::printf("\n");
    if (const Rope* r = g.rope())
        std::printf("rope     length %s rest %s stretch %s px, bends %zu\n", fmt(r->currentLength()).c_str(),
                    fmt(g.restLength()).c_str(), fmt(g.stretch()).c_str(), r->bends().size());
    else
        std::printf("rope     none\n");
    if (g.goalReached()) std::printf("goal     reached at frame %lld\n", g.goalFrame());
    else std::printf("goal     not reached\n");
    const auto& st = g.stats();
    std::printf("stats    casts %llu hooks %llu misses %llu releases %llu snaps %llu falls %llu\n",
                static_cast<unsigned long long>(st.casts), static_cast<unsigned long long>(st.hooks),
                static_cast<unsigned long long>(st.misses), static_cast<unsigned long long>(st.releases),
                static_cast<unsigned long long>(st.snaps), static_cast<unsigned long long>(st.falls));
    if (o.requireGoal && !g.goalReached()) return 1;
    return 0;
}

const Registrar reg{"play", "play a level headless from recorded inputs and print the final state",
                    [](CLI::App& sub) -> Runner {
                        auto o = std::make_shared<PlayOptions>();
                        sub.add_option("level", o->level, "level file: Tiled .tmj or ASCII .txt")->required();
                        sub.add_option("--replay", o->replay, "input file to replay (umirope-replay 1 format)");
                        sub.add_option("--frames", o->frames, "frames to run (default: the replay's length, or 600)");
                        sub.add_option("--preset", o->preset, "constants: umihara (default) or floaty");
                        sub.add_option("--record", o->record, "write the inputs that were played to this file");
                        sub.add_option("--trace", o->trace, "print the state every N frames");
                        sub.add_flag("--require-goal", o->requireGoal, "exit with 1 unless the goal is reached");
                        sub.add_flag("--stop-at-goal", o->stopAtGoal, "stop on the frame the goal is reached");
                        return [o] { return runPlay(*o); };
                    }};

} // namespace
} // namespace umirope::cli
