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

#include "cli_run.hpp"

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
