// umirope play: runs a level headless from a recorded input file and prints the final state, as
// text or one JSON object; optionally draws the last frame (PNG) or the run (GIF), and writes the
// line and the platforms of every frame as JSON lines (--trace-json).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <SDL.h>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "command.hpp"
#include "umirope_game/game.hpp"
#include "umirope_game/input.hpp"
#include "umirope_game/level.hpp"
#include "umirope_game/play_text.hpp"
#include "umirope_game/preset.hpp"
#include "umirope_render/canvas.hpp"
#include "umirope_render/game_view.hpp"
#include "umirope_render/gif.hpp"
#include "umirope_render/png.hpp"
#include "umirope_render/scenes.hpp"

namespace umirope::cli {
namespace {

/// One line of --trace-json after a frame: {"frame":n,"rope":[[x,y],...],"platforms":[[x,y,w,h],...]}
// with the rope's polyline (end A, bends, end B; [] without a rope) and each platform's box
// (top-left and size, from the world's moving boxes), px, each float with 9 significant digits
// (%.9g reads back as the same float).
void writeTraceLine(std::FILE* f, const game::Game& g, std::vector<Vec2<float>>& pts) {
    const auto num = [f](float v) { std::fprintf(f, "%.9g", static_cast<double>(v)); };
    std::fprintf(f, "{\"frame\":%llu,\"rope\":[", static_cast<unsigned long long>(g.frame()));
    pts.clear();
    if (const Rope* r = g.rope()) r->points(pts);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        std::fputs(i == 0 ? "[" : ",[", f);
        num(pts[i].x);
        std::fputc(',', f);
        num(pts[i].y);
        std::fputc(']', f);
    }
    std::fputs("],\"platforms\":[", f);
    const auto boxes = g.world().boxes();
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const Box<float>& b = boxes[i];
        std::fputs(i == 0 ? "[" : ",[", f);
        num(b.lo.x);
        std::fputc(',', f);
        num(b.lo.y);
        std::fputc(',', f);
        num(b.hi.x - b.lo.x);
        std::fputc(',', f);
        num(b.hi.y - b.lo.y);
        std::fputc(']', f);
    }
    std::fputs("]}\n", f);
}

// The longest run, frames (as for a replay file).
constexpr long long kMaxFrames = 10'000'000;

struct PlayOptions {
    std::string level;
    std::string replay;
    std::string record;
    std::string preset = "umihara";
    long long frames = -1; // -1: the replay's length, or 600
    long long trace = 0;
    bool requireGoal = false;
    bool stopAtGoal = false;
    bool json = false;
    std::string png;
    std::string gif;
    std::string traceJson;
    long long from = 0;
    long long to = -1; // -1: the last frame
    int scale = 2;
    int gifStep = 2;
};

// A px value for JSON, rounded to 1/1000 px like the text.
double px(float v) { return std::round(static_cast<double>(v) * 1000.0) / 1000.0; }

nlohmann::ordered_json stateJson(const game::Game& g) {
    using Json = nlohmann::ordered_json;
    const auto& p = g.player();
    Json j;
    j["frame"] = g.frame();
    j["position"] = {px(p.position.x), px(p.position.y)};
    j["velocity"] = {px(p.velocity.x), px(p.velocity.y)};
    j["grounded"] = p.grounded;
    j["lure"] = game::lureName(g.lure().state);
    if (const Rope* r = g.rope())
        j["rope"] = {{"length", px(r->currentLength())}, {"rest", px(g.restLength())}, {"bends", r->bends().size()}};
    else
        j["rope"] = nullptr;
    return j;
}

nlohmann::ordered_json resultJson(const PlayOptions& o, const game::Game& g, const game::LineTally& line,
                                  const nlohmann::ordered_json& trace) {
    using Json = nlohmann::ordered_json;
    const game::Level& level = g.level();
    const auto& p = g.player();
    const auto box = g.playerBox();
    Json j;
    j["level"] = {{"file", o.level},
                  {"width", level.map.width()},
                  {"height", level.map.height()},
                  {"tile_size", level.map.tileSize()},
                  {"platforms", level.platforms.size()},
                  {"stalks", level.stalks.size()}};
    j["preset"] = o.preset;
    j["frames"] = g.frame();
    j["player"] = {{"position", {px(p.position.x), px(p.position.y)}},
                   {"feet", {px(box.x + box.w * 0.5f), px(box.bottom())}},
                   {"velocity", {px(p.velocity.x), px(p.velocity.y)}},
                   {"grounded", p.grounded}};
    const auto& lure = g.lure();
    Json lj;
    lj["state"] = game::lureName(lure.state);
    lj["position"] =
        lure.state == game::LureState::Idle ? Json(nullptr) : Json({px(lure.position.x), px(lure.position.y)});
    lj["on"] = lure.state != game::LureState::Hooked ? Json(nullptr) : Json(lure.platform >= 0 ? "platform" : "tile");
    j["lure"] = std::move(lj);
    if (const Rope* r = g.rope()) {
        std::vector<Vec2<float>> pts;
        g.linePoints(pts);
        Json points = Json::array();
        for (auto q : pts) points.push_back({px(q.x), px(q.y)});
        j["rope"] = {{"length", px(r->currentLength())},
                     {"rest", px(g.restLength())},
                     {"stretch", px(g.stretch())},
                     {"bends", r->bends().size()},
                     {"points", std::move(points)}};
    } else {
        j["rope"] = nullptr;
    }
    j["line"] = {{"wraps", line.totalWraps()},
                 {"unwraps", line.totalUnwraps()},
                 {"max_bends", line.maxBends},
                 {"max_bends_frame", line.maxBendsFrame >= 0 ? Json(line.maxBendsFrame) : Json(nullptr)}};
    j["goal"] = {{"reached", g.goalReached()}, {"frame", g.goalReached() ? Json(g.goalFrame()) : Json(nullptr)}};
    const auto& st = g.stats();
    j["stats"] = {{"casts", st.casts},       {"hooks", st.hooks}, {"misses", st.misses},
                  {"releases", st.releases}, {"snaps", st.snaps}, {"falls", st.falls}};
    Json snaps = Json::array();
    for (const game::Snap& sn : g.snaps())
        snaps.push_back({{"frame", sn.frame},
                         {"reason", sn.reason},
                         {"point", {px(sn.point.x), px(sn.point.y)}},
                         {"platform", sn.platform >= 0 ? Json(sn.platform) : Json(nullptr)}});
    j["snaps"] = std::move(snaps);
    if (o.trace > 0) j["trace"] = trace;
    return j;
}

// The level, preset and frames, then the summary the web page prints too (play_text.hpp).
void printText(const PlayOptions& o, const game::Game& g, const game::LineTally& line) {
    const game::Level& level = g.level();
    std::printf("level    %s (%dx%d tiles of %d px, %zu platforms, %zu stalks)\n", o.level.c_str(), level.map.width(),
                level.map.height(), level.map.tileSize(), level.platforms.size(), level.stalks.size());
    std::printf("preset   %s\n", o.preset.c_str());
    std::printf("frames   %llu\n", static_cast<unsigned long long>(g.frame()));
    std::fputs(game::summaryText(g, line).c_str(), stdout);
}

// Frame f of the GIF is shown until 60 Hz frame f·step: delays in whole centiseconds that add
// up to the true time (1/60 s is not a whole number of centiseconds).
int delayFor(int recorded, int step) {
    const auto at = [&](int n) { return static_cast<int>((static_cast<long long>(n) * step * 100 + 30) / 60); };
    return at(recorded + 1) - at(recorded);
}

// What a run plays: the game made from the level and the preset, the inputs, the frames to run
// and the GIF's last frame.
struct PlaySetup {
    game::Game game;
    game::Replay replay;
    long long frames = 0;
    long long to = 0;
};

// Loads the preset, the level and the replay and checks the frame range, before anything is
// written; each error is the message the command fails with.
Result<PlaySetup> preparePlay(const PlayOptions& o) {
    auto preset = game::presetByName(o.preset);
    if (!preset) return Error{optionError("play", "--preset", "one of umihara or floaty", o.preset)};
    auto level = game::loadLevel(o.level);
    if (!level) {
        // A common slip: the replay where the level goes.
        if (game::loadReplay(o.level).ok())
            return Error{o.level + " is a replay, not a level; give it with --replay: umirope play LEVEL --replay " +
                         o.level};
        return level.error();
    }
    game::Replay replay;
    if (!o.replay.empty()) {
        auto r = game::loadReplay(o.replay);
        if (!r) return r.error();
        replay = std::move(r).value();
    }
    const long long frames =
        o.frames >= 0 ? o.frames : (o.replay.empty() ? 600 : static_cast<long long>(replay.frames.size()));
    const long long to = o.to >= 0 ? o.to : frames;
    if (to > frames)
        return Error{optionError("play", "--to", "a frame of the run, from 0 to " + std::to_string(frames),
                                 std::to_string(o.to))};
    if (o.from > to)
        return Error{optionError("play", "--from", "a frame from 0 to --to (" + std::to_string(to) + ")",
                                 std::to_string(o.from))};
    auto made = game::Game::create(std::move(level).value(), *preset);
    if (!made) return made.error();
    return PlaySetup{std::move(made).value(), std::move(replay), frames, to};
}

struct CloseFile {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

// What a run writes as it goes: the --trace-json file, and the picture and GIF encoder of --png
// and --gif (the whole level, one level px a scale × scale block).
struct PlayOutputs {
    std::unique_ptr<std::FILE, CloseFile> traceFile;
    std::vector<Vec2<float>> tracePoints;
    std::unique_ptr<render::Canvas> canvas;
    std::unique_ptr<render::GifEncoder> gif;
};

// Opens the outputs before the run, so that a bad path fails at once.
Status openOutputs(const PlayOptions& o, const game::Game& g, PlayOutputs& out) {
    if (!o.traceJson.empty()) {
        out.traceFile.reset(std::fopen(o.traceJson.c_str(), "wb"));
        if (!out.traceFile) return Error{"play --trace-json: " + o.traceJson + ": cannot open for writing"};
    }
    const Vec2<int> size = render::levelPixels(g.level());
    if (!o.png.empty() || !o.gif.empty()) {
        out.canvas = std::make_unique<render::Canvas>(size.x, size.y);
        if (!out.canvas->valid())
            return Error{"play: cannot make a " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                         " px picture"};
    }
    if (!o.gif.empty()) {
        auto enc = render::GifEncoder::create(size.x * o.scale, size.y * o.scale,
                                              render::standardPalette(render::gamePalette()));
        if (!enc) return Error{"play: " + enc.error().message};
        out.gif = std::make_unique<render::GifEncoder>(std::move(enc).value());
    }
    return {};
}

// Adds the game as it stands to the GIF.
void recordFrame(const PlayOptions& o, const game::Game& g, PlayOutputs& out) {
    render::drawGamePicture(*out.canvas, g);
    const render::Canvas big = render::scaledUp(*out.canvas, o.scale);
    const SDL_Surface* s = big.surface();
    out.gif->addFrame(static_cast<const std::uint8_t*>(s->pixels), s->pitch,
                      delayFor(out.gif->frameCount(), o.gifStep));
}

// What the run leaves for the summary: the line's tally, the --trace states (for --json) and
// the inputs played (for --record).
struct PlayRun {
    game::LineTally line;
    nlohmann::ordered_json trace = nlohmann::ordered_json::array();
    game::Replay played;
};

// Steps the game frame by frame, printing --trace, writing --trace-json and the GIF's frames.
PlayRun runFrames(const PlayOptions& o, PlaySetup& s, PlayOutputs& out) {
    game::Game& g = s.game;
    auto wanted = [&](long long f) { return out.gif && f >= o.from && f <= s.to && (f - o.from) % o.gifStep == 0; };
    PlayRun run;
    run.played.level = o.level;
    Progress progress("play", static_cast<std::uint64_t>(s.frames), "frames");
    if (wanted(0)) recordFrame(o, g, out);
    for (long long f = 0; f < s.frames; ++f) {
        const game::Input in = f < static_cast<long long>(s.replay.frames.size())
                                   ? s.replay.frames[static_cast<std::size_t>(f)]
                                   : game::Input{};
        g.step(in);
        run.line.see(g);
        run.played.frames.push_back(in);
        if (o.trace > 0 && g.frame() % static_cast<unsigned long long>(o.trace) == 0) {
            if (o.json)
                run.trace.push_back(stateJson(g));
            else
                std::printf("%s\n", game::stateLine(g).c_str());
        }
        if (out.traceFile) writeTraceLine(out.traceFile.get(), g, out.tracePoints);
        if (wanted(f + 1)) recordFrame(o, g, out);
        progress.update(static_cast<std::uint64_t>(f + 1));
        if (o.stopAtGoal && g.goalReached()) break;
    }
    progress.finish();
    return run;
}

// Closes the trace file, saves --record and writes the pictures; the text says what was written.
Result<std::string> finishOutputs(const PlayOptions& o, const game::Game& g, const PlayRun& run, PlayOutputs& out) {
    if (out.traceFile) {
        const bool ok = std::ferror(out.traceFile.get()) == 0;
        if (std::fclose(out.traceFile.release()) != 0 || !ok)
            return Error{"play --trace-json: " + o.traceJson + ": write failed"};
    }
    if (!o.record.empty())
        if (Status saved = game::saveReplay(o.record, run.played); !saved) return saved.error();
    std::string wrote;
    if (!o.png.empty()) {
        render::drawGamePicture(*out.canvas, g);
        const render::Canvas big = render::scaledUp(*out.canvas, o.scale);
        if (auto err = render::writePng(big.surface(), o.png); !err) return Error{"play: " + err.error().message};
        wrote += "wrote    " + o.png + " (" + std::to_string(big.width()) + "x" + std::to_string(big.height()) +
                 ", frame " + std::to_string(g.frame()) + ")\n";
    }
    if (out.gif) {
        if (out.gif->frameCount() == 0) recordFrame(o, g, out); // --stop-at-goal ended the run before --from
        if (auto err = out.gif->writeFile(o.gif); !err) return Error{"play: " + err.error().message};
        wrote += "wrote    " + o.gif + " (" + std::to_string(out.gif->width()) + "x" +
                 std::to_string(out.gif->height()) + ", " + std::to_string(out.gif->frameCount()) + " frames)\n";
    }
    return wrote;
}

int runPlay(const PlayOptions& o) {
    auto setup = preparePlay(o);
    if (!setup) return fail(setup.error().message);
    PlaySetup s = std::move(setup).value();
    PlayOutputs out;
    if (Status opened = openOutputs(o, s.game, out); !opened) return fail(opened.error().message);
    const PlayRun run = runFrames(o, s, out);
    auto wrote = finishOutputs(o, s.game, run, out);
    if (!wrote) return fail(wrote.error().message);
    if (o.json)
        std::printf("%s\n", resultJson(o, s.game, run.line, run.trace).dump().c_str());
    else {
        printText(o, s.game, run.line);
        std::fputs(wrote.value().c_str(), stdout);
    }
    if (o.requireGoal && !s.game.goalReached()) return 1;
    return 0;
}

const Registrar reg{
    "play", "play a level headless from recorded inputs and print the final state", [](CLI::App& sub) -> Runner {
        auto o = std::make_shared<PlayOptions>();
        sub.add_option("level", o->level, "level file: Tiled .tmj or ASCII .txt")->required();
        addText(sub, "--replay", o->replay, "input file to replay (umirope-replay 1 format)", "none: no buttons held");
        addWhole(sub, "--frames", o->frames, "frames to run", 0LL, kMaxFrames, "the replay's length, or 600");
        addChoice(sub, "--preset", o->preset, "the gameplay constants", {"umihara", "floaty"});
        addText(sub, "--record", o->record, "write the inputs that were played to this file");
        addWhole(sub, "--trace", o->trace, "print the state every N frames, 0 for never", 0LL, kMaxFrames);
        sub.add_flag("--require-goal", o->requireGoal, "exit with 1 unless the goal is reached");
        sub.add_flag("--stop-at-goal", o->stopAtGoal, "stop on the frame the goal is reached");
        sub.add_flag("--json", o->json, "print one JSON object instead of the text (schema: docs/cli.md)");
        addText(sub, "--png", o->png, "draw the last frame (the whole level) to this PNG file");
        addText(sub, "--gif", o->gif, "draw the run (frames --from to --to) as an animated GIF");
        addText(sub, "--trace-json", o->traceJson,
                "write each frame's rope polyline and platform boxes to this file, one JSON object a line "
                "(schema: docs/cli.md)");
        addWhole(sub, "--from", o->from, "first frame of the GIF (0: before the first step)", 0LL, kMaxFrames);
        addWhole(sub, "--to", o->to, "last frame of the GIF", 0LL, kMaxFrames, "the last frame");
        addWhole(sub, "--scale", o->scale, "picture px per level px", 1, 8);
        addWhole(sub, "--gif-step", o->gifStep, "record every Nth frame in the GIF", 1, 60);
        return [o] { return runPlay(*o); };
    }};

} // namespace
} // namespace umirope::cli
