// The dynamic property test: `umirope stress` in-process over many caves and seeds. Ropes swing,
// reel, fly with both ends free, and are driven at up to 40 px/frame; the independent checker
// must find nothing on any rope-frame.
#include <gtest/gtest.h>

#include "support/seeds.hpp"
#include "umirope_tools/stress.hpp"

using namespace umirope;

TEST(WrapStress, DynamicRopesInRandomCavesKeepEveryInvariant) {
    std::uint64_t frames = 0, wraps = 0, unwraps = 0;
    // 4 of the 16 seeds under ASan/UBSan, all of them in `make test` (support/seeds.hpp).
    const umirope::testing::SeedRange run = umirope::testing::seedsToRun(100, 16);
    if (run.count == 0) return; // UMIROPE_SEED names a seed of another sweep
    const std::uint64_t seeds = static_cast<std::uint64_t>(run.count);
    for (std::uint64_t seed = run.first; seed < run.first + seeds; ++seed) {
        StressDef def;
        def.seed = seed;
        def.ropes = 24;
        def.frames = 600;
        def.speedMax = seed % 2 ? 40.0f : 0.5f + static_cast<float>(seed % 7) * 5.0f;
        auto r = runStress(def);
        ASSERT_TRUE(r.ok()) << r.error().message;
        const StressReport& s = r.value();
        std::string first;
        for (const auto& p : s.firstProblems) first += p + "\n";
        ASSERT_EQ(s.broken(), 0u) << "seed " << seed << "\n" << first;
        frames += s.ropeFrames;
        wraps += s.wraps;
        unwraps += s.unwraps;
    }
    EXPECT_EQ(frames, seeds * 24u * 600u);
    EXPECT_GT(wraps, 1000u / (16u / seeds)); // the run really wraps
    EXPECT_GT(unwraps, 1000u / (16u / seeds));
    std::printf("%llu rope-frames, %llu wraps, %llu unwraps, 0 broken\n", static_cast<unsigned long long>(frames),
                static_cast<unsigned long long>(wraps), static_cast<unsigned long long>(unwraps));
}

TEST(WrapStress, RefusesOutOfRangeSettings) {
    StressDef def;
    def.ropes = 0;
    EXPECT_FALSE(runStress(def).ok());
    def = {};
    def.speedMax = -1.0f;
    EXPECT_FALSE(runStress(def).ok());
    def = {};
    def.frames = -5;
    EXPECT_FALSE(runStress(def).ok());
}
