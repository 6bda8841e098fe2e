// The `umirope` command on bad input: a missing file, a malformed number, an unknown option or
// an out-of-range value each give exit code 2 and exactly one line on stderr; `--help` works for
// every subcommand (found by reading `umirope --help`, so a new command is covered too).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"

#ifndef UMIROPE_SOURCE_DIR
#error "UMIROPE_SOURCE_DIR must name the source tree"
#endif

namespace {

using umirope::testing::CliRun;

CliRun umirope(const std::string& args) { return umirope::testing::runUmirope(args); }

int lines(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    if (!s.empty() && s.back() != '\n') ++n;
    return n;
}

// Exit code 2 and one line on stderr that starts with "umirope: ", nothing on stdout.
void expectBadInput(const std::string& args, const std::string& mention = "") {
    SCOPED_TRACE("umirope " + args);
    const CliRun r = umirope(args);
    EXPECT_EQ(r.code, 2) << "stderr: " << r.err;
    EXPECT_EQ(lines(r.err), 1) << "stderr: " << r.err;
    EXPECT_EQ(r.err.rfind("umirope: ", 0), 0u) << "stderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
    if (!mention.empty()) {
        EXPECT_NE(r.err.find(mention), std::string::npos) << "stderr: " << r.err;
    }
}

// The subcommands listed by `umirope --help`.
std::vector<std::string> subcommands() {
    const CliRun r = umirope("--help");
    std::vector<std::string> names;
    std::istringstream in(r.out);
    std::string line;
    bool inList = false;
    while (std::getline(in, line)) {
        if (line.rfind("SUBCOMMANDS", 0) == 0 || line.rfind("Subcommands", 0) == 0) {
            inList = true;
            continue;
        }
        if (!inList || line.empty()) continue;
        if (line[0] != ' ') break;
        std::istringstream words(line);
        std::string name;
        words >> name;
        if (!name.empty()) names.push_back(name);
    }
    return names;
}

const std::string kSrc = UMIROPE_SOURCE_DIR;

TEST(CliErrors, BinaryIsBuiltAndHelpExitsZero) {
    const CliRun r = umirope("--help");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("stress"), std::string::npos);
    EXPECT_NE(r.out.find("trace"), std::string::npos);
}

TEST(CliErrors, EverySubcommandHasHelpAndRefusesAnUnknownOption) {
    const std::vector<std::string> names = subcommands();
    ASSERT_GE(names.size(), 3u) << "could not read the subcommand list from umirope --help";
    for (const auto& name : names) {
        SCOPED_TRACE(name);
        const CliRun help = umirope(name + " --help");
        EXPECT_EQ(help.code, 0) << help.err;
        EXPECT_NE(help.out.find(name), std::string::npos) << help.out;
        EXPECT_NE(help.out.find("--help"), std::string::npos) << help.out;
        expectBadInput(name + " --no-such-option 3"); // a missing required option may be named first
    }
}

TEST(CliErrors, NoSubcommandOrAnUnknownOneIsBadInput) {
    expectBadInput("");
    expectBadInput("no-such-command");
}

TEST(CliErrors, MissingFileIsBadInput) {
    const std::string missing = "/nonexistent/umirope/missing";
    expectBadInput("trace --map " + missing + ".txt --anchor 20,20 --path-file '" + kSrc +
                       "/tests/data/cases/box_loop.path'",
                   missing);
    expectBadInput("trace --map '" + kSrc + "/tests/data/cases/box_loop.txt' --anchor 20,20 --path-file " + missing +
                       ".path",
                   missing);
    expectBadInput("play " + missing + ".tmj", missing);
    expectBadInput("play '" + kSrc + "/levels/level1.tmj' --replay " + missing + ".replay", missing);
}

TEST(CliErrors, TraceJsonToAPathThatCannotBeWrittenIsBadInput) {
    // The file is opened before the run: a directory that does not exist, or a directory itself.
    const std::string level = "play '" + kSrc + "/levels/level2.tmj' --replay '" + kSrc + "/tests/data/level2.replay' ";
    expectBadInput(level + "--trace-json /nonexistent/umirope/trace.jsonl",
                   "play --trace-json: /nonexistent/umirope/trace.jsonl: cannot open for writing");
    expectBadInput(level + "--trace-json '" + kSrc + "/levels'", "cannot open for writing");
}

TEST(CliErrors, MalformedNumberIsBadInput) {
    expectBadInput("stress --frames abc", "--frames");
    expectBadInput("stress --ropes 1.5", "--ropes");
    expectBadInput("stress --seed -x", "--seed");
    expectBadInput("compare --frames 10x", "--frames");
    expectBadInput("compare --stiffness nan");
    expectBadInput("trace --map '" + kSrc + "/tests/data/cases/box_loop.txt' --anchor 20,zz --path-file '" + kSrc +
                       "/tests/data/cases/box_loop.path'",
                   "--anchor");
    expectBadInput("trace --map '" + kSrc + "/tests/data/cases/box_loop.txt' --anchor 20,20 --path-file '" + kSrc +
                       "/tests/data/cases/box_loop.path' --speed fast",
                   "--speed");
}

TEST(CliErrors, OutOfRangeValueIsBadInput) {
    expectBadInput("stress --ropes 0", "--ropes");
    expectBadInput("stress --frames -5", "--frames");
    expectBadInput("stress --speed-max 0", "--speed-max");
    expectBadInput("stress --boxes 65", "--boxes");
    expectBadInput("stress --box-speed 0", "--box-speed");
    expectBadInput("compare --stiffness 2", "stiffness");
    expectBadInput("compare --scale 9", "scale");
    expectBadInput("compare --frames -1", "frames");
    expectBadInput("trace --map '" + kSrc + "/tests/data/cases/box_loop.txt' --tile 0 --anchor 20,20 --path-file '" +
                       kSrc + "/tests/data/cases/box_loop.path'",
                   "--tile");
    expectBadInput("play '" + kSrc + "/levels/level1.tmj' --frames 99999999999", "frames");
    expectBadInput("play '" + kSrc + "/levels/level1.tmj' --preset heavy", "preset");
}

TEST(CliErrors, MalformedInputFileIsBadInputNamingTheFile) {
    const std::string base = umirope::testing::tempFilePath("umirope_cli_errors_");
    {
        std::ofstream(base + ".txt") << "####\n#..#\n#xy#\n####\n";
        std::ofstream(base + ".path") << "10 10\n20 twenty\n";
    }
    expectBadInput("trace --map '" + base + ".txt' --anchor 12,12 --path-file '" + kSrc +
                       "/tests/data/cases/box_loop.path'",
                   base + ".txt:3");
    expectBadInput("trace --map '" + kSrc + "/tests/data/cases/box_loop.txt' --anchor 20,20 --path-file '" + base +
                       ".path'",
                   base + ".path:2");
    std::remove((base + ".txt").c_str());
    std::remove((base + ".path").c_str());
}

} // namespace

// ---------------------------------------------------------------------------------------------
// What a new user trips on (issue 19): the version, typos, values out of range, the defaults,
// progress and JSON.

namespace {

// Every complaint about a value: "umirope: COMMAND OPTION: must be WHAT, got 'VALUE'", one line.
CliRun run(const std::string& args) { return umirope::testing::runUmirope(args); }

void expectValueRefused(const std::string& args, const std::string& message) {
    SCOPED_TRACE("umirope " + args);
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "umirope: " + message + "\n");
    EXPECT_TRUE(r.out.empty()) << r.out;
}

const std::string kBoxMap = "--map '" + kSrc + "/tests/data/cases/box_loop.txt'";
const std::string kBoxPath = "--path-file '" + kSrc + "/tests/data/cases/box_loop.path'";

} // namespace

TEST(CliErrors, VersionPrintsTheProjectVersionAndExitsZero) {
    const CliRun r = run("--version");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    ASSERT_EQ(r.out.rfind("umirope ", 0), 0u) << r.out;
    const std::string v = r.out.substr(8);
    // "0.1.0\n": the CMake project's version.
    std::size_t dots = 0, digits = 0;
    for (char c : v) {
        if (c == '.')
            ++dots;
        else if (c >= '0' && c <= '9')
            ++digits;
        else
            EXPECT_EQ(c, '\n') << r.out;
    }
    EXPECT_EQ(dots, 2u) << r.out;
    EXPECT_GE(digits, 3u) << r.out;
}

TEST(CliErrors, AnUnknownCommandGetsTheNearestOneSuggested) {
    const std::string list = " (commands: budget, compare, play, render, stress, trace)\n";
    EXPECT_EQ(run("comapre").err, "umirope: unknown command 'comapre'; did you mean 'compare'?" + list);
    EXPECT_EQ(run("strss --ropes 3").err, "umirope: unknown command 'strss'; did you mean 'stress'?" + list);
    EXPECT_EQ(run("rendr 3").err, "umirope: unknown command 'rendr'; did you mean 'render'?" + list);
    EXPECT_EQ(run("version").err, "umirope: unknown command 'version'; did you mean '--version'?" + list);
    EXPECT_EQ(run("xyzzy").err, "umirope: unknown command 'xyzzy'" + list);
    EXPECT_EQ(run("--verison").err,
              "umirope: unknown option '--verison'; did you mean '--version'? (give a command first: budget, compare, "
              "play, render, stress, trace)\n");
    EXPECT_EQ(run("").err, "umirope: a command is required: budget, compare, play, render, stress, trace (see "
                           "'umirope --help')\n");
    for (const char* args : {"comapre", "xyzzy", "--verison", ""}) EXPECT_EQ(run(args).code, 2) << args;
}

TEST(CliErrors, AnUnknownOptionGetsTheNearestOneSuggested) {
    const CliRun r = run("stress --frmaes 3");
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err,
              "umirope: stress: unknown option '--frmaes'; did you mean '--frames'? (see 'umirope stress --help')\n");
    EXPECT_EQ(run("play '" + kSrc + "/levels/level1.tmj' --jsno").err,
              "umirope: play: unknown option '--jsno'; did you mean '--json'? (see 'umirope play --help')\n");
}

TEST(CliErrors, EveryValueOutOfRangeIsRefusedInOneShape) {
    const std::string level = "play '" + kSrc + "/levels/level1.tmj' ";
    const std::string trace = "trace " + kBoxMap + " --anchor 4,4 " + kBoxPath + " ";
    expectValueRefused("stress --seed -1",
                       "stress --seed: must be a whole number from 0 to 18446744073709551615, got '-1'");
    expectValueRefused("stress --ropes 1.5", "stress --ropes: must be a whole number from 1 to 1000000, got '1.5'");
    expectValueRefused("stress --frames -5", "stress --frames: must be a whole number from 0 to 100000000, got '-5'");
    expectValueRefused("stress --speed-max 0",
                       "stress --speed-max: must be a number above 0 and at most 100000 px/frame, got '0'");
    expectValueRefused(level + "--frames -1", "play --frames: must be a whole number from 0 to 10000000, got '-1'");
    expectValueRefused(level + "--frames 99999999999",
                       "play --frames: must be a whole number from 0 to 10000000, got '99999999999'");
    expectValueRefused(level + "--trace -3", "play --trace: must be a whole number from 0 to 10000000, got '-3'");
    expectValueRefused(level + "--preset heavy", "play --preset: must be one of umihara or floaty, got 'heavy'");
    expectValueRefused(level + "--scale 0", "play --scale: must be a whole number from 1 to 8, got '0'");
    expectValueRefused(level + "--frames 10 --to 11", "play --to: must be a frame of the run, from 0 to 10, got '11'");
    expectValueRefused(level + "--frames 10 --from 6 --to 5",
                       "play --from: must be a frame from 0 to --to (5), got '6'");
    for (const char* speed : {"0", "-1", "inf", "nan", "1e400"})
        expectValueRefused(trace + "--speed " + speed,
                           std::string("trace --speed: must be a number above 0 and at most 100000 px/frame, got '") +
                               speed + "'");
    expectValueRefused(trace + "--tile 0", "trace --tile: must be a whole number from 1 to 4096, got '0'");
    expectValueRefused("trace " + kBoxMap + " --anchor 1e30,1 " + kBoxPath,
                       "trace --anchor: must be X,Y in px, each under 16777216 from the origin, got '1e30,1'");
    expectValueRefused("compare --frames -5", "compare --frames: must be a whole number from 0 to 10000000, got '-5'");
    expectValueRefused("compare --stiffness nan", "compare --stiffness: must be a number from 0 to 1, got 'nan'");
    expectValueRefused("render 1 --scale 9", "render --scale: must be a whole number from 1 to 8, got '9'");
    expectValueRefused("render 5", "render SCENE: must be one of 1, 2, 3, 4, compare, wrap, game or three, got '5'");
}

TEST(CliErrors, EveryOptionThatTakesAValueShowsItsDefaultInHelp) {
    const std::vector<std::string> names = subcommands();
    ASSERT_GE(names.size(), 6u);
    int checked = 0;
    for (const auto& name : names) {
        SCOPED_TRACE(name);
        const CliRun help = run(name + " --help");
        ASSERT_EQ(help.code, 0);
        // Options start with "  -"; a description may go on over the next lines.
        std::istringstream in(help.out);
        std::string line, entry;
        std::vector<std::string> entries;
        bool inOptions = false;
        while (std::getline(in, line)) {
            if (line.rfind("Options:", 0) == 0 || line.rfind("OPTIONS", 0) == 0) {
                inOptions = true;
                continue;
            }
            if (!inOptions) continue;
            if (line.rfind("  -", 0) == 0) {
                if (!entry.empty()) entries.push_back(entry);
                entry = line;
            } else if (!line.empty() && line[0] == ' ') {
                entry += " " + line;
            }
            EXPECT_LT(line.size(), 200u) << "a help line this long holds a number printed in full: " << line;
        }
        if (!entry.empty()) entries.push_back(entry);
        for (const auto& e : entries) {
            const bool takesValue = e.find(" INT") != std::string::npos || e.find(" UINT") != std::string::npos ||
                                    e.find(" FLOAT") != std::string::npos || e.find(" TEXT") != std::string::npos;
            if (!takesValue || e.find("REQUIRED") != std::string::npos) continue;
            ++checked;
            EXPECT_NE(e.find("(default: "), std::string::npos) << e;
        }
    }
    EXPECT_GE(checked, 25);
}

TEST(CliProgress, ALongRunShowsProgressOnATerminalWithTheHeaderAlreadyWritten) {
    // About 5 million rope-frames: a few seconds.
    std::string early;
    const CliRun r = umirope::testing::runUmiropeOnTerminal("stress --ropes 256 --frames 20000", &early,
                                                            std::chrono::milliseconds(700));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(early.rfind("stress: seed 1, 256 ropes in 32 caves, 20000 frames", 0), 0u)
        << "the header was not written (flushed) before the run: '" << early << "'";
    EXPECT_NE(r.err.find("\rstress: running, 1 s (5120000 rope-frames to check)"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("broken: 0 "), std::string::npos) << r.out;

    const CliRun play =
        umirope::testing::runUmiropeOnTerminal("play '" + kSrc + "/levels/level1.txt' --frames 10000000");
    EXPECT_EQ(play.code, 0) << play.err;
    EXPECT_NE(play.err.find("\rplay: "), std::string::npos) << play.err;
    EXPECT_NE(play.err.find(" of 10000000 frames), 1 s"), std::string::npos) << play.err;
    EXPECT_NE(play.out.find("frames   10000000\n"), std::string::npos) << play.out;
}

TEST(CliProgress, NothingOnStderrWhenItIsNotATerminalOrTheRunIsShort) {
    const CliRun redirected = run("stress --ropes 256 --frames 20000");
    EXPECT_EQ(redirected.code, 0);
    EXPECT_TRUE(redirected.err.empty()) << redirected.err;
    const CliRun shortRun = umirope::testing::runUmiropeOnTerminal("stress --ropes 8 --frames 100");
    EXPECT_EQ(shortRun.code, 0);
    EXPECT_TRUE(shortRun.err.empty()) << shortRun.err;
}

TEST(StressCli, JsonIsOneObjectWithTheReport) {
    const CliRun r = run("stress --ropes 16 --frames 300 --seed 7 --json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(lines(r.out), 1);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["seed"].get<std::uint64_t>(), 7u);
    EXPECT_EQ(j["ropes"].get<int>(), 16);
    EXPECT_EQ(j["caves"].get<int>(), 2);
    EXPECT_EQ(j["frames"].get<int>(), 300);
    EXPECT_EQ(j["rope_frames"].get<std::uint64_t>(), 16u * 300u);
    EXPECT_EQ(j["broken"]["total"].get<std::uint64_t>(), 0u);
    for (const char* k : {"speed_max", "wraps", "unwraps", "end_stops", "max_bends", "first_problems"})
        EXPECT_TRUE(j.contains(k)) << k;
    for (const char* k :
         {"bend_off_convex_corner", "segment_through_tile", "bend_not_taut", "end_inside_tile", "non_finite"})
        EXPECT_TRUE(j["broken"].contains(k)) << k;
    // The same numbers as the text.
    const CliRun text = run("stress --ropes 16 --frames 300 --seed 7");
    EXPECT_NE(text.out.find("checked 4800 rope-frames: " + std::to_string(j["wraps"].get<std::uint64_t>()) + " wraps"),
              std::string::npos)
        << text.out;
}

namespace {

TEST(CliErrors, FixedPointStressRefusesSpeedsPastQ16Range) {
    // Every value given is finite: the refusal must name Q16.16's range, not a non-finite
    // velocity deep in the run.
    expectBadInput("stress --fixed --speed-max 40000 --ropes 2 --frames 2", "Q16.16");
    expectBadInput("stress --fixed --speed-max 40000 --ropes 2 --frames 2", "16384 px/frame");
    expectBadInput("stress --fixed --boxes 2 --box-speed 20000 --ropes 2 --frames 2", "--box-speed");
    const CliRun ok = umirope("stress --fixed --speed-max 16384 --seed 1 --ropes 4 --frames 30");
    EXPECT_EQ(ok.code, 0) << ok.err;
}

TEST(CliErrors, TraceTakesAnAnchorOutsideTheMapAsFreeSpace) {
    // The library treats outside the map as free space, and trace's path points may lie there:
    // so may its anchor. The box_loop map is 112 x 80 px; the anchor is 30 px left of it.
    const CliRun r = umirope("trace " + kBoxMap + " --anchor -30,4 " + kBoxPath);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("frame"), std::string::npos) << r.out.substr(0, 200);
}

} // namespace

namespace {

TEST(StressCli, TileEditsNextToTheRopesBreakNothingAndSayWhatTheyCut) {
    const CliRun r = run("stress --ropes 32 --frames 200 --seed 3 --tile-edits 8 --slopes 0.3 --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["broken"]["total"].get<std::uint64_t>(), 0u) << r.out;
    EXPECT_GT(j["tile_edits"].get<std::uint64_t>(), 50u);
    EXPECT_GT(j["unwraps"].get<std::uint64_t>(), 0u);
    EXPECT_LE(j["tile_cuts"].get<std::uint64_t>(), j["cut"].get<std::uint64_t>());
    expectBadInput("stress --tile-edits 65", "--tile-edits");
    expectBadInput("stress --tile-edits -1", "--tile-edits");
    expectBadInput("stress --boxes 2 --fair --tile-edits 1 --ropes 2 --frames 2", "--tile-edits");
}

} // namespace
