// Long runs at a test's size: the stress run keeps every invariant for 20,000 frames, and a world
// of busy ropes (swinging, reeling, driven faster than a tile a frame) does not grow its memory:
// every byte its bend stores hold is counted by an allocator, and the second half of the run
// never needs more than the first half's peak.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>

#include "umirope/world.hpp"
#include "umirope_tools/cave.hpp"
#include "umirope_tools/check.hpp"
#include "umirope_tools/stress.hpp"

// The rope and world templates, to instantiate them with a counting bend store.
#include "umirope/detail/rope_impl.hpp"
#include "umirope/detail/world_impl.hpp"

namespace umirope {
namespace {

// Bytes and blocks handed out by CountingAllocator and not yet given back.
struct HeapCount {
    std::int64_t liveBytes = 0;
    std::int64_t allocations = 0;
};
HeapCount gHeap;

template <class V>
struct CountingAllocator {
    using value_type = V;
    CountingAllocator() = default;
    template <class U>
    CountingAllocator(const CountingAllocator<U>&) {}
    V* allocate(std::size_t n) {
        gHeap.liveBytes += static_cast<std::int64_t>(n * sizeof(V));
        ++gHeap.allocations;
        return std::allocator<V>{}.allocate(n);
    }
    void deallocate(V* p, std::size_t n) {
        gHeap.liveBytes -= static_cast<std::int64_t>(n * sizeof(V));
        std::allocator<V>{}.deallocate(p, n);
    }
    template <class U>
    bool operator==(const CountingAllocator<U>&) const {
        return true;
    }
};

using CountedBends = std::deque<Bend<float>, CountingAllocator<Bend<float>>>;
using CountedWorld = BasicWorld<float, CountedBends>;

TEST(LongRun, StressKeepsEveryInvariantFor20000Frames) {
    StressDef d;
    d.seed = 2026;
    d.ropes = 8;
    d.ropesPerMap = 8;
    d.frames = 20000;
    auto r = runStress(d);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const StressReport& s = r.value();
    EXPECT_EQ(s.ropeFrames, 160000u);
    EXPECT_EQ(s.broken(), 0u) << (s.firstProblems.empty() ? std::string() : s.firstProblems.front());
    EXPECT_GT(s.wraps, 20u) << "the run should wrap and unwrap a lot to mean something";
    EXPECT_GT(s.unwraps, 20u);
    std::printf("long run: %llu rope-frames, %llu wraps, %llu unwraps, at most %llu bends, %llu broken\n",
                static_cast<unsigned long long>(s.ropeFrames), static_cast<unsigned long long>(s.wraps),
                static_cast<unsigned long long>(s.unwraps), static_cast<unsigned long long>(s.maxBends),
                static_cast<unsigned long long>(s.broken()));
}

TEST(LongRun, BusyRopesDoNotGrowMemory) {
    gHeap = {};
    constexpr int kFrames = 20000;
    constexpr int kRopes = 8;
    std::int64_t peakFirst = 0, peakSecond = 0;
    std::size_t bendsFirst = 0, bendsSecond = 0;
    std::uint64_t wraps = 0;
    std::uint64_t broken = 0;
    {
        CaveDef cd;
        cd.width = 48;
        cd.height = 36;
        cd.density = 0.38;
        cd.smoothing = 2;
        auto cave = randomCave(77, cd);
        ASSERT_TRUE(cave.ok());
        auto made = CountedWorld::create(WorldDef<float>{}, std::move(cave).value());
        ASSERT_TRUE(made.ok());
        CountedWorld world = std::move(made).value();
        const TileMap& map = *world.map();
        Random rng(99);
        auto freePoint = [&] {
            for (;;) {
                const Vec2<float> p{static_cast<float>(rng.uniform(9, map.width() * 8 - 9)),
                                    static_cast<float>(rng.uniform(9, map.height() * 8 - 9))};
                if (!pointInSolid(map, {p.x, p.y}, -0.5)) return p;
            }
        };
        std::vector<double> heading(kRopes);
        while (world.ropeCount() < kRopes) {
            RopeDef<float> rd;
            rd.endA = freePoint();
            rd.endB = freePoint();
            const float len = length(rd.endB - rd.endA, Metric::Magnitude);
            if (len < 8.0f || len > 120.0f ||
                segmentCrossesSolid(map, {rd.endA.x, rd.endA.y}, {rd.endB.x, rd.endB.y}, 0.0))
                continue;
            rd.length = len;
            rd.kindA = EndKind::Hooked;
            rd.stiffness = world.ropeCount() % 2 ? 1.0f : 0.2f;
            rd.mode = world.ropeCount() % 3 ? RopeMode::Rod : RopeMode::Rope;
            ASSERT_TRUE(world.createRope(rd).ok());
            heading[world.ropeCount() - 1] = rng.uniform(0, 6.28);
        }
        const auto ctx = world.context();
        const std::vector<RopeId> ids = world.ropeIds();
        for (int f = 0; f < kFrames; ++f) {
            for (std::size_t i = 0; i < ids.size(); ++i) {
                auto& rope = world.rope(ids[i]);
                if (i % 2 == 0) {
                    // Driven: end B carried along a random walk at up to 20 px/frame.
                    heading[i] += rng.uniform(-0.4, 0.4);
                    const float speed = static_cast<float>(2.0 + 18.0 * rng.uniform());
                    const Vec2<float> b = rope.endB().position;
                    const Vec2<float> target{b.x + speed * static_cast<float>(std::cos(heading[i])),
                                             b.y + speed * static_cast<float>(std::sin(heading[i]))};
                    auto moved = rope.driveEnd(RopeEnd::B, target, &map);
                    ASSERT_TRUE(moved.ok());
                    if (!(moved.value() == target)) heading[i] += 3.14159 * rng.uniform(0.5, 1.5);
                    rope.solve(ctx);
                } else {
                    // Swinging and reeling in and out.
                    ASSERT_TRUE(
                        rope.setLength(20.0f + 60.0f * (1.0f + std::sin(0.01f * static_cast<float>(f) + float(i))))
                            .ok());
                    rope.step(ctx);
                }
                broken += checkRope(map, rope).size();
                const std::size_t n = rope.bends().size();
                if (f < kFrames / 2)
                    bendsFirst = std::max(bendsFirst, n);
                else
                    bendsSecond = std::max(bendsSecond, n);
            }
            if (f < kFrames / 2)
                peakFirst = std::max(peakFirst, gHeap.liveBytes);
            else
                peakSecond = std::max(peakSecond, gHeap.liveBytes);
        }
        for (const auto& r : world.ropes()) wraps += r.stats().wraps;
    }
    std::printf("memory: bend stores peak %lld bytes in frames 0-%d (at most %zu bends), %lld bytes in frames %d-%d "
                "(at most %zu bends); %llu wraps; %lld bytes left after the world is gone\n",
                static_cast<long long>(peakFirst), kFrames / 2 - 1, bendsFirst, static_cast<long long>(peakSecond),
                kFrames / 2, kFrames - 1, bendsSecond, static_cast<unsigned long long>(wraps),
                static_cast<long long>(gHeap.liveBytes));
    EXPECT_EQ(broken, 0u);
    EXPECT_GT(wraps, 200u) << "the ropes should wrap a lot to mean something";
    EXPECT_GT(peakFirst, 0);
    // A leak grows with time; the bend stores may only need more when a rope holds more bends
    // than it ever did, and then by at most one deque block (512 bytes) a rope.
    const std::int64_t allowance = bendsSecond > bendsFirst ? kRopes * 512 : 0;
    EXPECT_LE(peakSecond, peakFirst + allowance);
    EXPECT_EQ(gHeap.liveBytes, 0) << "the bend stores gave back all they took";
}

} // namespace
} // namespace umirope
