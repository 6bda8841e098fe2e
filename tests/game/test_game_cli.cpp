// `umirope play`: headless runs from recorded inputs, their printed state and exit codes.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "checkers/platform_check.hpp"
#include "support/cli_run.hpp"

#include "umirope_game/game.hpp"
#include "umirope_game/input.hpp"
#include "umirope_game/level.hpp"
#include "umirope_game/play_text.hpp"

namespace {

using PlayRun = umirope::testing::CliRun;

// Runs `umirope play <args>` from the source tree (so level paths are relative to it).
PlayRun play(const std::string& args) { return umirope::testing::runUmirope("play " + args, UMIROPE_SOURCE_DIR); }

std::string tempPath(const std::string& suffix) { return umirope::testing::tempFilePath("umirope_game_cli_", suffix); }

} // namespace

TEST(PlayCommand, ReplaysLevel1ToTheGoalAndPrintsTheFinalState) {
    const PlayRun r = play("levels/level1.tmj --replay tests/data/level1.replay --require-goal");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("frames   328\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("goal     reached at frame 260\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("player   x 464.000 y 144.000 px"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("rope     none"), std::string::npos) << r.out;
}

TEST(PlayCommand, FramesCutsTheRunShortAndShowsTheLiveRope) {
    // Frame 100 of the level1 run is mid-swing: hooked on the ceiling block's underside.
    const PlayRun r = play("levels/level1.tmj --replay tests/data/level1.replay --frames 100");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("frames   100\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("lure     hooked at 190.2"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("rope     length"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("goal     not reached"), std::string::npos) << r.out;
}

TEST(PlayCommand, RequireGoalFailsWithExitCode1) {
    const PlayRun r = play("levels/level1.txt --frames 60 --require-goal");
    EXPECT_EQ(r.code, 1);
}

TEST(PlayCommand, BadInputExitsWith2AndOneLine) {
    const std::string bad = tempPath(".replay");
    std::ofstream(bad) << "umirope-replay 1\n3 RZ\n";
    const PlayRun r = play("levels/level1.tmj --replay '" + bad + "'");
    std::remove(bad.c_str());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(":2: unknown key 'Z'"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
    const PlayRun missing = play("levels/no-such-level.tmj");
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("no-such-level.tmj: cannot open level file"), std::string::npos) << missing.err;
    EXPECT_EQ(play("levels/level1.tmj --preset heavy").code, 2);
}

TEST(PlayCommand, RecordWritesTheInputsThatWerePlayed) {
    const std::string rec = tempPath(".replay");
    const PlayRun r = play("levels/level1.tmj --replay tests/data/level1.replay --record '" + rec + "'");
    EXPECT_EQ(r.code, 0) << r.err;
    auto recorded = umirope::game::loadReplay(rec);
    auto original = umirope::game::loadReplay(std::string(UMIROPE_SOURCE_DIR) + "/tests/data/level1.replay");
    std::remove(rec.c_str());
    ASSERT_TRUE(recorded.ok()) << recorded.error().message;
    ASSERT_TRUE(original.ok());
    EXPECT_EQ(recorded.value().frames, original.value().frames);
}

TEST(PlayCommand, JsonIsOneObjectWithWhatTheTextSays) {
    const PlayRun r = play("levels/level1.tmj --replay tests/data/level1.replay --json");
    ASSERT_EQ(r.code, 0) << r.err;
    ASSERT_EQ(r.out.find('\n'), r.out.size() - 1) << "one line: " << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["level"]["file"], "levels/level1.tmj");
    EXPECT_EQ(j["level"]["width"], 60);
    EXPECT_EQ(j["level"]["height"], 30);
    EXPECT_EQ(j["level"]["tile_size"], 8);
    EXPECT_EQ(j["level"]["stalks"], 5);
    EXPECT_EQ(j["preset"], "umihara");
    EXPECT_EQ(j["frames"], 328);
    EXPECT_EQ(j["player"]["position"][0].get<double>(), 464.0);
    EXPECT_EQ(j["player"]["position"][1].get<double>(), 144.0);
    EXPECT_EQ(j["player"]["feet"][1].get<double>(), 160.0);
    EXPECT_TRUE(j["player"]["grounded"].get<bool>());
    EXPECT_EQ(j["lure"]["state"], "idle");
    EXPECT_TRUE(j["lure"]["position"].is_null());
    EXPECT_TRUE(j["rope"].is_null());
    EXPECT_TRUE(j["goal"]["reached"].get<bool>());
    EXPECT_EQ(j["goal"]["frame"], 260);
    EXPECT_EQ(j["stats"]["casts"], 1);
    EXPECT_EQ(j["stats"]["releases"], 1);
    EXPECT_EQ(j["line"]["max_bends"], 0); // this replay's line never bends
    EXPECT_FALSE(j.contains("trace"));
}

TEST(PlayCommand, JsonShowsTheLiveRopeAndTheTraceInTheSameObject) {
    const PlayRun r = play("levels/level1.tmj --replay tests/data/level1.replay --frames 100 --trace 50 --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["lure"]["state"], "hooked");
    EXPECT_EQ(j["lure"]["on"], "tile");
    ASSERT_TRUE(j["rope"].is_object());
    EXPECT_EQ(j["rope"]["bends"], 0);
    ASSERT_EQ(j["rope"]["points"].size(), 2u);
    EXPECT_EQ(j["rope"]["points"][0], j["lure"]["position"]); // the line starts at the lure
    ASSERT_EQ(j["trace"].size(), 2u);
    EXPECT_EQ(j["trace"][0]["frame"], 50);
    EXPECT_EQ(j["trace"][1]["frame"], 100);
    EXPECT_EQ(j["trace"][1]["position"], j["player"]["position"]);
    EXPECT_FALSE(j["goal"]["reached"].get<bool>());
    EXPECT_TRUE(j["goal"]["frame"].is_null());
}

TEST(PlayCommand, AReplayGivenAsTheLevelIsNamedAsOne) {
    const PlayRun r = play("tests/data/level1.replay");
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "umirope: tests/data/level1.replay is a replay, not a level; give it with --replay: umirope play "
                     "LEVEL --replay tests/data/level1.replay\n");
}

// The web page prints a run with umirope_game/play_text.hpp; the command must print the same
// text from `player` on, and its --trace lines, or the two would drift apart.
TEST(PlayText, IsWhatUmiropePlayPrintsFromThePlayerLineOn) {
    const std::string src = UMIROPE_SOURCE_DIR;
    auto level = umirope::game::loadLevel(src + "/levels/level1.tmj");
    ASSERT_TRUE(level.ok()) << level.error().message;
    auto replay = umirope::game::loadReplay(src + "/levels/level1.wrap.replay");
    ASSERT_TRUE(replay.ok()) << replay.error().message;
    auto made = umirope::game::Game::create(std::move(level).value());
    ASSERT_TRUE(made.ok()) << made.error().message;
    umirope::game::Game g = std::move(made).value();
    umirope::game::LineTally line;
    std::string trace;
    for (const umirope::game::Input in : replay.value().frames) {
        g.step(in);
        line.see(g);
        if (g.frame() % 40 == 0) trace += umirope::game::stateLine(g) + "\n";
    }
    ASSERT_GT(line.totalWraps(), 0u) << "the wrap replay wraps the line";
    const PlayRun r = play("levels/level1.tmj --replay levels/level1.wrap.replay --trace 40");
    ASSERT_EQ(r.code, 0) << r.err;
    const std::size_t player = r.out.find("player   x ");
    ASSERT_NE(player, std::string::npos) << r.out;
    EXPECT_EQ(r.out.substr(0, r.out.find("level    ")), trace);
    EXPECT_EQ(r.out.substr(player), umirope::game::summaryText(g, line));
}

TEST(PlayCommand, SlopeAndBeltLevelsReachTheGoalFromTheirReplays) {
    // The new levels on slopes and belts, from their plain and their wrap replays, Tiled and
    // ASCII: each reaches the door (--require-goal); the wrap replays bend the line.
    for (const char* level : {"level4", "level5"})
        for (const char* ext : {".tmj", ".txt"})
            for (const bool wrap : {false, true}) {
                const std::string path = wrap ? std::string("levels/") + level + ".wrap.replay"
                                              : std::string("tests/data/") + level + ".replay";
                const PlayRun r =
                    play(std::string("levels/") + level + ext + " --replay " + path + " --require-goal --json");
                ASSERT_EQ(r.code, 0) << level << ext << " " << path << ": " << r.err;
                const auto j = nlohmann::json::parse(r.out);
                EXPECT_TRUE(j["goal"]["reached"].get<bool>());
                EXPECT_EQ(j["stats"]["falls"], 0);
                if (wrap) {
                    EXPECT_GT(j["line"]["wraps"].get<int>(), 0) << level << ext;
                    EXPECT_EQ(j["line"]["max_bends"], 1) << level << ext;
                }
            }
}

TEST(PlayCommand, TraceJsonWritesEveryFramesLineAndPlatformsAndTheLinePassesTheChecker) {
    // level6's replay with --trace-json: one object a line per frame stepped, the rope's
    // polyline ([] without a rope) and the ferry's box; read back (9 digits give back the
    // floats), every frame's line passes the tiles' checker and the exact test against the boxes
    // as written (platform_check.hpp; x + w gives back the right face: the ferry's width
    // subtracts exactly), and the line bends on the ferry's corner.
    const std::string out = tempPath(".jsonl");
    const PlayRun r = play("levels/level6.tmj --replay levels/level6.wrap.replay --require-goal --trace-json " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    auto level = umirope::game::loadLevel(std::string(UMIROPE_SOURCE_DIR) + "/levels/level6.tmj");
    ASSERT_TRUE(level.ok()) << level.error().message;
    auto replay = umirope::game::loadReplay(std::string(UMIROPE_SOURCE_DIR) + "/levels/level6.wrap.replay");
    ASSERT_TRUE(replay.ok()) << replay.error().message;
    std::ifstream in(out);
    std::string line;
    long long frames = 0, bent = 0, withRope = 0;
    while (std::getline(in, line)) {
        ++frames;
        const auto j = nlohmann::json::parse(line);
        ASSERT_EQ(j["frame"].get<long long>(), frames);
        const auto f = [](const nlohmann::json& v) { return static_cast<double>(v.get<float>()); };
        std::vector<umirope::Box<float>> boxes;
        for (const auto& b : j["platforms"]) {
            const float x = b[0].get<float>(), y = b[1].get<float>();
            boxes.push_back({{x, y}, {x + b[2].get<float>(), y + b[3].get<float>()}});
        }
        ASSERT_EQ(boxes.size(), 1u);
        std::vector<umirope::Vec2<double>> pts;
        for (const auto& p : j["rope"]) pts.push_back({f(p[0]), f(p[1])});
        ASSERT_TRUE(pts.empty() || pts.size() >= 2) << line;
        if (pts.empty()) continue;
        ++withRope;
        const auto v = umirope::testing::checkLineWithBoxes(level.value().map, pts, boxes);
        ASSERT_TRUE(v.empty()) << "frame " << frames << ": " << v.front();
        bent += umirope::testing::bendsOnBoxCorners(pts, boxes) > 0 ? 1 : 0;
    }
    std::remove(out.c_str());
    EXPECT_EQ(frames, static_cast<long long>(replay.value().frames.size()));
    EXPECT_GT(withRope, 0);
    EXPECT_GE(bent, 60);
    std::printf("[ level6 trace-json ] %lld frames, %lld with a rope, %lld bent on the ferry's corner\n", frames,
                withRope, bent);
}
