// How the cost of a rope-step grows (issues 2, 3 and 7): with the number of bends, with the
// map's size, and the memory a rope takes.
//
//   Pulley/bends/K   no map; K fixed pulleys; end B swings. A step reads only the cached length
//                    between the first and last bend, so K = 0, 2 and 200 should cost the same
//                    (issue 2's figure).
//   Wound/bends/K    a map; a rope wound K/4 times around a 2×2-tile post, so K bends; end B
//                    swings, unwrapping and rewrapping the last corner. The other K − 1 bends are
//                    asleep and should cost nothing.
//   Cave/map/S       an S×S-tile cave (one pillar per 5×5 tiles, over the whole map, see
//                    scene.hpp); 64 ropes hooked at spots spread evenly over the map, released
//                    horizontally and restarted every 100 frames; they wrap or unwrap a pillar
//                    every ~18 frames. The cost should not depend on S (issue 3).
//   Cave/map_one_spot/S  the same with all 64 ropes at one spot (same memory): the algorithm's
//                    cost without the cache misses of a big map.
//   Cave/slopes/S    Cave/map/S with every pillar a 45° slope of a hashed orientation.
//   Memory/umirope/bends/K, Memory/box2d_chain, Memory/b2rope: bytes per rope.
//
// Each steady-state benchmark builds its world once. Each iteration is one run: it makes the
// ropes afresh and steps them once (untimed), then times the run's remaining frames (kRestartFrames
// − 1, cave: kCaveRestartFrames − 1) as one block, with one read of the thread's CPU clock before
// and one after (manual time). Restarting keeps the swing from dying out. The clock used to be
// read around every frame, which added one read's cost (scene.hpp) ÷ 64 to every rope-step.

#include <benchmark/benchmark.h>

#include <optional>

#include "alloc_count.hpp"
#include "twins.hpp"
#include "umirope/world.hpp"

namespace bench {
namespace {

using umirope::Vec2;
using umirope::World;

inline constexpr int kRestartFrames = 600;

// The machine is shared: each steady-state figure is the median of three runs. Manual time: only
// the block of frames in runSteady is timed, never the rope-making between blocks.
void steady(benchmark::internal::Benchmark* b) {
    b->UseManualTime()->Unit(benchmark::kMicrosecond)->Repetitions(3)->ReportAggregatesOnly(true);
}

// One run per iteration: reset() empties its world of ropes and makes them afresh, returning the
// world; the world is stepped once, untimed, then restartFrames − 1 frames are timed as one block.
template <class Reset>
void runSteady(benchmark::State& state, int restartFrames, Reset reset) {
    const int timedFrames = restartFrames - 1;
    double cpuNs = 0.0, wallNs = 0.0;
    std::int64_t ropeSteps = 0;
    std::uint64_t wraps = 0, unwraps = 0, allocs = 0, swinging = 0, runs = 0, ropes = 0;
    for (auto _ : state) {
        World& world = reset();
        world.step(); // the first step is not timed
        const std::uint64_t a0 = allocationCount();
        const auto t0 = Clock::now();
        const double c0 = threadCpuNs();
        for (int f = 0; f < timedFrames; ++f) world.step();
        const double ns = threadCpuNs() - c0;
        wallNs += nsSince(t0);
        allocs += allocationCount() - a0;
        state.SetIterationTime(ns * 1e-9);
        cpuNs += ns;
        ropes = world.ropeCount();
        ropeSteps += static_cast<std::int64_t>(ropes) * timedFrames;
        // The run's events (its untimed first step included, as they always were) and the ends
        // still moving (> 0.1 px/frame) when it stops.
        for (const auto& r : world.ropes()) {
            wraps += r.stats().wraps;
            unwraps += r.stats().unwraps;
            const Vec2<float> v = r.endB().velocity();
            if (v.x * v.x + v.y * v.y > 0.01f) ++swinging;
            ++runs;
        }
    }
    state.counters["ns_per_rope_step"] = cpuNs / double(ropeSteps);
    state.counters["wall_ns_per_rope_step"] = wallNs / double(ropeSteps);
    state.counters["wraps_per_rope_step"] = double(wraps) / double(ropeSteps);
    state.counters["unwraps_per_rope_step"] = double(unwraps) / double(ropeSteps);
    state.counters["allocs_per_rope_step"] = double(allocs) / double(ropeSteps);
    state.counters["swinging_share"] = double(swinging) / double(runs);
    state.counters["frames"] = restartFrames; // per run, the first one untimed
    state.counters["ropes"] = double(ropes);
}

umirope::WorldDef<float> worldDef() {
    umirope::WorldDef<float> wd;
    wd.gravity = {0.0f, kGravity};
    return wd;
}

umirope::RopeDef<float> ropeDefFrom(const PulleyRope& p) {
    umirope::RopeDef<float> def;
    def.endA = p.endA;
    def.endB = p.endB;
    def.bends = p.bends;
    def.length = p.length;
    def.kindA = umirope::EndKind::Hooked;
    return def;
}

// ---------------------------------------------------------------------------------------------
inline constexpr int kPulleyRopes = 64;

void PulleyBends(benchmark::State& state) {
    const int bends = static_cast<int>(state.range(0));
    World w = World::create(worldDef()).value();
    runSteady(state, kRestartFrames, [&]() -> World& {
        w.destroyAllRopes();
        for (int i = 0; i < kPulleyRopes; ++i)
            if (!w.createRope(ropeDefFrom(makePulleyRope(bends, 4096.0f * float(i)))))
                state.SkipWithError("pulley rope refused");
        return w;
    });
    state.counters["bends"] = bends;
}
BENCHMARK(PulleyBends)
    ->Name("Pulley/bends")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(16)
    ->Arg(64)
    ->Arg(200)
    ->Arg(256)
    ->Apply(steady);

// ---------------------------------------------------------------------------------------------
void WoundBends(benchmark::State& state) {
    const int bends = woundBendsFor(static_cast<int>(state.range(0)));
    World w = World::create(worldDef(), makePostMap()).value();
    runSteady(state, kRestartFrames, [&]() -> World& {
        w.destroyAllRopes();
        for (int i = 0; i < kPulleyRopes; ++i) {
            auto made = w.createRope(ropeDefFrom(makeWoundRope(bends)));
            if (!made) state.SkipWithError(("wound rope refused: " + made.error().message).c_str());
        }
        return w;
    });
    state.counters["bends"] = bends;
}
BENCHMARK(WoundBends)->Name("Wound/bends")->Arg(0)->Arg(4)->Arg(16)->Arg(64)->Arg(256)->Apply(steady);

// ---------------------------------------------------------------------------------------------
inline constexpr int kCaveRopes = 64;

// spread: ropes at spots spread over the map (each touches its own part of the map's memory);
// otherwise all 64 at the centre-most spot (the same memory), which isolates the algorithm's
// cost from the cache's.
void caveMap(benchmark::State& state, bool spread, bool slopes = false) {
    const int side = static_cast<int>(state.range(0));
    std::vector<Vec2<float>> hooks = placeCaveHooks(makeCaveMap(side), kCaveRopes);
    if (!spread) hooks.assign(hooks.size(), hooks[hooks.size() / 2]);
    std::optional<World> base;
    base.emplace(World::create(worldDef(), makeCaveMap(side, slopes)).value());
    runSteady(state, kCaveRestartFrames, [&]() -> World& {
        World& w = *base;
        w.destroyAllRopes(); // the same world, map and all, with fresh ropes
        for (std::size_t i = 0; i < hooks.size(); ++i) {
            umirope::RopeDef<float> def;
            def.endA = hooks[i];
            caveRope(int(i), hooks[i], def.endB, def.velocityB);
            def.length = kRopeLength;
            def.kindA = umirope::EndKind::Hooked;
            auto made = w.createRope(def);
            if (!made) state.SkipWithError(("cave rope refused: " + made.error().message).c_str());
        }
        return w;
    });
    state.counters["map_tiles"] = side;
}
void CaveMap(benchmark::State& state) { caveMap(state, true); }
void CaveMapOneSpot(benchmark::State& state) { caveMap(state, false); }
BENCHMARK(CaveMap)->Name("Cave/map")->Arg(64)->Arg(256)->Arg(1024)->Arg(4096)->Apply(steady);
BENCHMARK(CaveMapOneSpot)->Name("Cave/map_one_spot")->Arg(64)->Arg(256)->Arg(1024)->Arg(4096)->Apply(steady);
// The same caves with every pillar a 45° slope (scene.hpp's makeCaveMap): Cave/slopes/S against
// Cave/map/S is what the slopes cost the wrap.
void CaveSlopes(benchmark::State& state) { caveMap(state, true, true); }
BENCHMARK(CaveSlopes)->Name("Cave/slopes")->Arg(64)->Arg(256)->Apply(steady);

// ---------------------------------------------------------------------------------------------
// Memory per rope: heap bytes live after making N ropes (glibc's count, so Box2D's own block
// allocator is seen too), divided by N; plus sizeof for umirope. The timed part is making the
// ropes.
inline constexpr int kMemoryRopes = 1000;

void MemoryUmirope(benchmark::State& state) {
    const int bends = woundBendsFor(static_cast<int>(state.range(0)));
    double heapPerRope = 0.0, allocsPerRope = 0.0;
    const umirope::RopeDef<float> def = ropeDefFrom(makeWoundRope(bends));
    for (auto _ : state) {
        std::optional<World> w;
        w.emplace(World::create(worldDef(), makePostMap()).value());
        // Ropes live in the world's blocks of slots: made here, before the count, so each rope
        // adds its sizeof (below) and its heap.
        w->reserveRopes(kMemoryRopes);
        const std::uint64_t h0 = liveHeapBytes();
        const std::uint64_t a0 = allocationCount();
        for (int i = 0; i < kMemoryRopes; ++i) benchmark::DoNotOptimize(w->createRope(def));
        const std::uint64_t a1 = allocationCount();
        state.PauseTiming();
        heapPerRope = (double(liveHeapBytes()) - double(h0)) / kMemoryRopes;
        allocsPerRope = double(a1 - a0) / kMemoryRopes;
        state.ResumeTiming();
    }
    state.counters["bytes_per_rope"] = double(sizeof(umirope::Rope)) + heapPerRope;
    state.counters["sizeof_rope"] = double(sizeof(umirope::Rope));
    state.counters["heap_bytes_per_rope"] = heapPerRope;
    state.counters["allocs_per_rope"] = allocsPerRope;
    state.counters["bends"] = bends;
}
BENCHMARK(MemoryUmirope)
    ->Name("Memory/umirope/bends")
    ->Arg(0)
    ->Arg(4)
    ->Arg(64)
    ->Arg(256)
    ->Unit(benchmark::kMillisecond);

// For the Box2D chain (all ropes in one b2World), the static tile boxes are measured apart (a
// world with the tiles and no ropes) and left out of the rope's share.
template <class Scene>
void MemoryTwin(benchmark::State& state, auto... mode) {
    static const SharedLayout layout = makeSharedLayout(kMemoryRopes);
    double perRope = 0.0, scenery = 0.0;
    for (auto _ : state) {
        state.PauseTiming();
        const std::uint64_t s0 = liveHeapBytes();
        std::optional<Scene> tilesOnly;
        tilesOnly.emplace(layout, mode..., false);
        scenery = double(liveHeapBytes()) - double(s0);
        tilesOnly.reset();
        state.ResumeTiming();
        const std::uint64_t h0 = liveHeapBytes();
        std::optional<Scene> scene;
        scene.emplace(layout, mode..., true);
        state.PauseTiming();
        perRope = (double(liveHeapBytes()) - double(h0) - scenery) / kMemoryRopes;
        scene.reset();
        state.ResumeTiming();
    }
    state.counters["bytes_per_rope"] = perRope;
    state.counters["scenery_bytes"] = scenery;
}
void MemoryBox2DChain(benchmark::State& state) { MemoryTwin<Box2DChainScene>(state, ChainWorlds::SharedWorld); }
void MemoryB2Rope(benchmark::State& state) { MemoryTwin<B2RopeScene>(state); }
BENCHMARK(MemoryBox2DChain)->Name("Memory/box2d_chain")->Unit(benchmark::kMillisecond);
BENCHMARK(MemoryB2Rope)->Name("Memory/b2rope")->Unit(benchmark::kMillisecond);

} // namespace
} // namespace bench
