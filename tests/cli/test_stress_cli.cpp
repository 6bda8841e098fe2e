// `umirope stress` in ctest: 200 ropes x 2000 frames per seed, expecting exit 0 (no broken
// check). The default suite runs seeds 1-20 at 40 px/frame and 1-5 at --speed-max 1000, split
// into entries that ctest runs in parallel; the long sweep (issue 12: seeds 1-100 at the default
// speed, 1-20 at 1000 and at 100000 px/frame) is the StressCliSlow suite, ctest label `slow`.
// The same runs in caves with slopes (--slopes 0.5) follow, a few seeds by default.
#include <gtest/gtest.h>

#include <string>

#include "support/cli_run.hpp"
#include "support/sanitizer.hpp"

using namespace umirope::testing;

namespace {

// Runs seeds [first, last] at speedMax px/frame (with `extra` options: --slopes); fails naming
// each seed that broke.
void stressSeeds(int first, int last, const char* speedMax, const std::string& extra = "") {
    std::string broken;
    for (int seed = first; seed <= last; ++seed) {
        // 500 frames a seed under ASan/UBSan (sanitizer.hpp), where the command is built with them
        // too; the full 2000 in `make test`.
        const CliRun r = runUmirope("stress --seed " + std::to_string(seed) + " --ropes 200 --frames " +
                                    std::to_string(2000 / kSanitizerScale) + " --speed-max " + speedMax + extra);
        if (r.code == 0) continue;
        broken += "seed " + std::to_string(seed) + " (exit " + std::to_string(r.code) + "):\n" + r.out.substr(0, 600) +
                  r.err.substr(0, 300) + "\n";
    }
    EXPECT_EQ(broken, "") << "at --speed-max " << speedMax << extra;
}

} // namespace

TEST(StressCli, Seeds1To5At40PxPerFrameBreakNothing) { stressSeeds(1, 5, "40"); }
TEST(StressCli, Seeds6To10At40PxPerFrameBreakNothing) { stressSeeds(6, 10, "40"); }
TEST(StressCli, Seeds11To15At40PxPerFrameBreakNothing) { stressSeeds(11, 15, "40"); }
TEST(StressCli, Seeds16To20At40PxPerFrameBreakNothing) { stressSeeds(16, 20, "40"); }
TEST(StressCli, Seeds1To2At1000PxPerFrameBreakNothing) { stressSeeds(1, 2, "1000"); }
TEST(StressCli, Seeds3To5At1000PxPerFrameBreakNothing) { stressSeeds(3, 5, "1000"); }

TEST(StressCliSlow, Seeds1To25At40PxPerFrameBreakNothing) { stressSeeds(1, 25, "40"); }
TEST(StressCliSlow, Seeds26To50At40PxPerFrameBreakNothing) { stressSeeds(26, 50, "40"); }
TEST(StressCliSlow, Seeds51To75At40PxPerFrameBreakNothing) { stressSeeds(51, 75, "40"); }
TEST(StressCliSlow, Seeds76To100At40PxPerFrameBreakNothing) { stressSeeds(76, 100, "40"); }
TEST(StressCliSlow, Seeds1To10At1000PxPerFrameBreakNothing) { stressSeeds(1, 10, "1000"); }
TEST(StressCliSlow, Seeds11To20At1000PxPerFrameBreakNothing) { stressSeeds(11, 20, "1000"); }
TEST(StressCliSlow, Seeds1To10At100000PxPerFrameBreakNothing) { stressSeeds(1, 10, "100000"); }
TEST(StressCliSlow, Seeds11To20At100000PxPerFrameBreakNothing) { stressSeeds(11, 20, "100000"); }

// Caves with slopes (--slopes 0.5: half of the surface tiles that fit a slope become one).
TEST(StressCli, SlopesSeeds1To5At40PxPerFrameBreakNothing) { stressSeeds(1, 5, "40", " --slopes 0.5"); }
TEST(StressCli, SlopesSeeds1To3At1000PxPerFrameBreakNothing) { stressSeeds(1, 3, "1000", " --slopes 0.5"); }
TEST(StressCliSlow, SlopesSeeds1To50At40PxPerFrameBreakNothing) { stressSeeds(1, 50, "40", " --slopes 0.5"); }
TEST(StressCliSlow, SlopesSeeds51To100At40PxPerFrameBreakNothing) { stressSeeds(51, 100, "40", " --slopes 0.5"); }
TEST(StressCliSlow, SlopesSeeds1To20At1000PxPerFrameBreakNothing) { stressSeeds(1, 20, "1000", " --slopes 0.5"); }
TEST(StressCliSlow, SlopesSeeds1To20At100000PxPerFrameBreakNothing) { stressSeeds(1, 20, "100000", " --slopes 0.5"); }

// Moving boxes (issue 17): `--boxes N` adds N boxes a cave on random paths, every rope checked
// against them too; cut ropes are reported on their own line and do not fail the run. Without
// --boxes the output has no such line (the runs above are the runs before boxes).
TEST(StressCli, BoxesReportCutRopesApart) {
    const CliRun r = runUmirope("stress --seed 1 --ropes 16 --frames 300 --boxes 4");
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("4 moving boxes a cave at up to 100 px/frame"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("broken: 0 "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\ncut: "), std::string::npos) << r.out;
    const CliRun plain = runUmirope("stress --seed 1 --ropes 16 --frames 30");
    EXPECT_EQ(plain.code, 0) << plain.out << plain.err;
    EXPECT_EQ(plain.out.find("cut:"), std::string::npos) << plain.out;
    EXPECT_EQ(plain.out.find("boxes"), std::string::npos) << plain.out;
    const CliRun json = runUmirope("stress --seed 1 --ropes 8 --frames 30 --boxes 2 --box-speed 1000 --json");
    EXPECT_EQ(json.code, 0) << json.out << json.err;
    EXPECT_NE(json.out.find("\"box_speed\":1000.0"), std::string::npos) << json.out;
    EXPECT_NE(json.out.find("\"cut\":"), std::string::npos) << json.out;
}

// The fair box stress (issue 32): boxes in free lanes, the reference's cut rate and the spurious
// cuts on lines of their own; --fair without boxes is refused before the run.
TEST(StressCli, FairPrintsBothCutRatesAndTheSpuriousCuts) {
    const CliRun r = runUmirope("stress --seed 2 --ropes 16 --frames 200 --boxes 4 --fair --box-speed 10");
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("4 boxes a cave in free lanes at 10 px/frame"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("broken: 0 "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\ncut: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nreference (every box move in 64 sub-steps, "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nspurious: "), std::string::npos) << r.out;
    const CliRun json = runUmirope("stress --seed 2 --ropes 8 --frames 30 --boxes 2 --fair --json");
    EXPECT_EQ(json.code, 0) << json.out << json.err;
    for (const char* k : {"\"fair\":true", "\"reference_sub_steps\":64", "\"reference_cut\":", "\"spurious\":"})
        EXPECT_NE(json.out.find(k), std::string::npos) << k << " in " << json.out;
    const CliRun refused = runUmirope("stress --fair");
    EXPECT_EQ(refused.code, 2);
    EXPECT_NE(refused.err.find("--fair needs boxes"), std::string::npos) << refused.err;
    EXPECT_EQ(refused.out, "");
}
