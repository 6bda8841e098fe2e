// The shared scene of issue 7, four ways: Shared/umirope/N, Shared/umirope_retro/N (when the
// fixed-point type exists), Shared/box2d_chain/N, Shared/b2rope/N.
//
// Each benchmark first runs the whole scene once, untimed, checking every rope after every frame
// (accuracy counters). Then each timed iteration builds the scene afresh (below N = 100, 100 / N
// scenes), steps it once untimed, and times the remaining frames as one block (manual time:
// scene building is never timed). The Box2D chain at N >= 1000 (in one world: N >= 100) does both
// in one pass instead (timing each frame, checking between frames). The time is the thread's CPU
// time (the machine is shared; see scene.hpp), read once before and once after each block: a
// read costs 1.3 µs here, which the 100 × 599 rope-steps of a block make 0.02 ns each, and beside
// a frame of the one-pass chain (4 ms or more) it is nothing.
//
// Counters (paired by tools/bench-table):
//   ns_per_rope_step      timed CPU ns / (ropes × timed frames)
//   wall_ns_per_rope_step the same in wall-clock time
//   stretch               largest (true length / set length − 1) over every rope and frame
//   compression           largest (1 − true length / set length)
//   tile_crossing_frames  frames in which some rope passes through a solid tile's interior
//   invariant_frames      frames in which some umirope rope breaks any invariant of check.hpp
//   frames                frames per run (the first one untimed)
//   ropes                 N
//   allocs_per_rope_step  operator-new calls per timed rope-step (umirope; Box2D uses malloc)
//   wraps_unwraps_per_rope  bends pushed plus popped per umirope rope over the run
//   ropes_left            ropes a scene holds after its last frame (fewer than ropes: some cut)

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "alloc_count.hpp"
#include "twins.hpp"

namespace bench {
namespace {

// Frames per run. The Box2D chain at N = 10000 takes minutes for 600 frames on a small machine,
// so it runs the first 120 frames only (2 s of the 10 s scene); in one shared world (whose cost per
// rope grows with N) N = 1000 runs the first 30 frames. Everything else runs all 600.
/// Rope-steps a frame's timed block holds at least, ropes: the thread's CPU clock costs 1.3 µs a
/// read here (measured 2026-12-20), 2 ns on each of a single rope's 599 timed steps; so an N = 1
/// run times 100 scenes in one block (0.02 ns each).
constexpr int kBlockRopes = 100;

int framesFor(const std::string& kind, int n) {
    if (kind == "box2d_chain" && n >= 10000) return 120;
    if (kind == "box2d_chain_one_world" && n >= 1000) return 30;
    return kSharedFrames;
}

template <class Scene, class Make>
void runShared(benchmark::State& state, const std::string& kind, Make make) {
    const int n = static_cast<int>(state.range(0));
    const int frames = framesFor(kind, n);
    static std::map<std::string, SharedLayout> layouts;
    static std::map<std::string, Accuracy> accuracies;
    const std::string key = kind + "/" + std::to_string(n);
    const bool retro = kind == "umirope_retro";
    const std::string layoutKey = std::to_string(n) + (retro ? "/retro" : "");
    if (!layouts.count(layoutKey)) layouts.emplace(layoutKey, makeSharedLayout(n, retro ? kRetroMaxCells : 1 << 30));
    const SharedLayout& layout = layouts.at(layoutKey);

    // One pass (timed frame by frame, checked in between, untimed) where a frame of N ropes is
    // long enough that reading the clock each frame costs nothing: the Box2D chain at N >= 1000
    // (in one world, N >= 100), which would otherwise take minutes to run twice.
    const bool onePass = (kind == "box2d_chain" && n >= 1000) || (kind == "box2d_chain_one_world" && n >= 100);
    auto checkFrame = [](const Scene& scene, Accuracy& acc) {
        bool broken = false;
        if (scene.check(acc, &broken)) ++acc.crossingFrames;
        if (broken) ++acc.invariantFrames;
        ++acc.frames;
    };
    if (!onePass && !accuracies.count(key)) {
        Accuracy acc;
        Scene scene = make(layout);
        for (int f = 0; f < frames; ++f) {
            scene.step();
            checkFrame(scene, acc);
        }
        if constexpr (requires { scene.world; }) {
            std::uint64_t events = 0;
            for (const auto& r : scene.world->ropes()) events += r.stats().wraps + r.stats().unwraps;
            acc.wrapEvents = double(events) / double(scene.ropes());
        }
        accuracies.emplace(key, acc);
    }

    double timedNs = 0.0, wallNs = 0.0;
    std::int64_t ropeSteps = 0;
    std::uint64_t allocs = 0;
    double ropesLeft = 0.0;
    for (auto _ : state) {
        Scene scene = make(layout);
        std::int64_t scenes = 1; // timed in this iteration
        double ns = 0.0;
        if (onePass) {
            Accuracy acc;
            scene.step(); // the first step is not timed
            checkFrame(scene, acc);
            for (int f = 1; f < frames; ++f) {
                const auto t0 = Clock::now();
                const double c0 = threadCpuNs();
                const std::uint64_t a0 = allocationCount();
                scene.step();
                allocs += allocationCount() - a0;
                ns += threadCpuNs() - c0;
                wallNs += nsSince(t0);
                checkFrame(scene, acc);
            }
            accuracies.emplace(key, acc);
        } else {
            // Fewer than kBlockRopes ropes: more scenes of the same N, each stepped through its
            // frames in turn, in one timed block, so the clock's own cost is spread thin.
            std::vector<std::unique_ptr<Scene>> more;
            for (int k = 1; k < std::max(1, kBlockRopes / n); ++k) more.emplace_back(new Scene(make(layout)));
            scene.step(); // the first step is not timed
            for (auto& m : more) m->step();
            const std::uint64_t a0 = allocationCount();
            const auto t0 = Clock::now();
            const double c0 = threadCpuNs();
            for (int f = 1; f < frames; ++f) scene.step();
            for (auto& m : more)
                for (int f = 1; f < frames; ++f) m->step();
            ns = threadCpuNs() - c0;
            wallNs += nsSince(t0);
            allocs += allocationCount() - a0;
            scenes += static_cast<std::int64_t>(more.size());
        }
        state.SetIterationTime(ns * 1e-9);
        timedNs += ns;
        ropeSteps += scenes * static_cast<std::int64_t>(scene.ropes()) * (frames - 1);
        ropesLeft = double(scene.ropes());
        benchmark::DoNotOptimize(scene);
    }
    const Accuracy& acc = accuracies.at(key);
    state.counters["ns_per_rope_step"] = timedNs / double(ropeSteps);
    state.counters["wall_ns_per_rope_step"] = wallNs / double(ropeSteps);
    state.counters["stretch"] = acc.maxStretch;
    state.counters["compression"] = acc.maxCompression;
    state.counters["tile_crossing_frames"] = double(acc.crossingFrames);
    state.counters["invariant_frames"] = double(acc.invariantFrames);
    state.counters["frames"] = frames;
    if (acc.wrapEvents >= 0.0) state.counters["wraps_unwraps_per_rope"] = acc.wrapEvents;
    state.counters["ropes"] = n;
    state.counters["ropes_left"] = ropesLeft;
    state.counters["allocs_per_rope_step"] = double(allocs) / double(ropeSteps);
}

void SharedUmirope(benchmark::State& state) {
    runShared<UmiropeScene<float>>(
        state, "umirope", [](const SharedLayout& l) { return UmiropeScene<float>(l, umirope::Metric::Magnitude); });
}

// The shared scene beside boxes (issue 32: a box costs only the ropes near it).
//   Shared/umirope_box_still/N    one 16 × 8 px box 400 px below the map, never moved;
//   Shared/umirope_boxes_moving/N 100 boxes of 4 × 4 px in four rows under the map (from 64 px
//                                 below it, spread over its width), each sliding 1 px a frame
//                                 back and forth over 16 px: out of every rope's reach. Moved as
//                                 a game moves kinematic platforms: a velocity, set where the
//                                 path turns (setBoxVelocity);
//   Shared/umirope_boxes_moved/N  the same boxes moved by moveBox to each frame's place.
// Each is the umirope scene of the same N with the boxes added; the ratio to Shared/umirope/N is
// what the boxes cost.
constexpr int kMovingBoxes = 100;
constexpr int kMovingBoxRows = 4;
constexpr float kBoxBelowStill = 400.0f; // px below the map
constexpr float kBoxBelowMoving = 64.0f; // px below the map
constexpr int kBoxSwing = 16;            // px, the moving boxes' travel

struct BoxedScene : UmiropeScene<float> {
    std::vector<umirope::BoxId> boxes;
    std::vector<umirope::Vec2<float>> homes; // px: each box's left end of travel
    int frame = 0;

    bool byVelocity = false; // setBoxVelocity where the path turns, else moveBox every frame

    BoxedScene(const SharedLayout& l, bool moving, bool velocity = false)
        : UmiropeScene<float>(l, umirope::Metric::Magnitude), byVelocity(velocity) {
        const float w = float(l.map.width() * l.map.tileSize()), h = float(l.map.height() * l.map.tileSize());
        if (!moving) {
            add({w / 2, h + kBoxBelowStill}, {16.0f, 8.0f});
            return;
        }
        const int perRow = kMovingBoxes / kMovingBoxRows;
        for (int k = 0; k < kMovingBoxes; ++k)
            add({w * float(k % perRow) / float(perRow), h + kBoxBelowMoving + 16.0f * float(k / perRow)}, {4.0f, 4.0f});
    }
    void add(umirope::Vec2<float> at, umirope::Vec2<float> size) {
        auto made = world->createBox(umirope::BoxDef<float>{at, size});
        if (!made) throw std::runtime_error("boxed scene: " + made.error().message);
        boxes.push_back(made.value());
        homes.push_back(at);
    }
    void step() {
        // A triangle wave of kBoxSwing px, 1 px a frame.
        const int phase = frame % (2 * kBoxSwing), along = phase < kBoxSwing ? phase : 2 * kBoxSwing - phase;
        if (homes.size() > 1 && !byVelocity)
            for (std::size_t i = 0; i < boxes.size(); ++i)
                (void)world->moveBox(boxes[i], {homes[i].x + float(along), homes[i].y});
        if (homes.size() > 1 && byVelocity && phase % kBoxSwing == 0) {
            // Where the path turns: this step goes (along + 1) - along px.
            const float v = phase < kBoxSwing ? 1.0f : -1.0f;
            for (std::size_t i = 0; i < boxes.size(); ++i) (void)world->setBoxVelocity(boxes[i], {v, 0.0f});
        }
        world->step();
        ++frame;
    }
};

void SharedUmiropeBoxStill(benchmark::State& state) {
    runShared<BoxedScene>(state, "umirope_box_still", [](const SharedLayout& l) { return BoxedScene(l, false); });
}

void SharedUmiropeBoxesMoving(benchmark::State& state) {
    runShared<BoxedScene>(state, "umirope_boxes_moving",
                          [](const SharedLayout& l) { return BoxedScene(l, true, true); });
}

void SharedUmiropeBoxesMoved(benchmark::State& state) {
    runShared<BoxedScene>(state, "umirope_boxes_moved", [](const SharedLayout& l) { return BoxedScene(l, true); });
}

// A rope wrapped over a moving box (level 6's ferry): Ferry/umirope/moving and /still. A 32 × 8
// px platform in open space; the rope's end A hooked on its top face, 22 px from its left corner,
// end B free, 80 px of rope laid along the top and off the corner, falling and wrapping round the
// corner, then swinging under it. The moving ferry travels 64 px to the right and back at 1 px a
// frame (carrying A and the bend); the still one stays. One rope (N = 1); kBlockRopes scenes per
// block. The counter ropes_left says how many ropes a scene still has at its end (cut: fewer).
struct FerryScene {
    std::optional<umirope::World> world;
    umirope::BoxId ferry{};
    bool moving = false;
    int frame = 0;
    static constexpr float kX = 128.0f, kY = 160.0f; // px: the ferry's top-left corner at home
    static constexpr int kTravel = 64;               // px

    explicit FerryScene(bool move) : moving(move) {
        umirope::WorldDef<float> wd;
        wd.gravity = {0.0f, kGravity};
        world.emplace(umirope::World::create(wd, umirope::TileMap::create(60, 40, 8).value()).value());
        ferry = world->createBox(umirope::BoxDef<float>{{kX, kY}, {32.0f, 8.0f}}).value();
        umirope::RopeDef<float> def;
        def.endA = {kX + 22.0f, kY};
        def.endB = {kX + 22.0f - 80.0f, kY};
        def.length = 80.0f;
        def.stiffness = 1.0f;
        def.kindA = umirope::EndKind::Hooked;
        auto made = world->createRope(def);
        if (!made) throw std::runtime_error("ferry scene: " + made.error().message);
    }
    std::size_t ropes() const { return world->ropeCount(); }
    void step() {
        if (moving) {
            const int phase = frame % (2 * kTravel), along = phase < kTravel ? phase : 2 * kTravel - phase;
            (void)world->moveBox(ferry, {kX + float(along), kY});
        }
        world->step();
        ++frame;
    }
    bool check(Accuracy& acc, bool* invariantBroken) const {
        return UmiropeScene<float>::checkWorld(*world, acc, invariantBroken);
    }
};

void FerryUmiropeMoving(benchmark::State& state) {
    runShared<FerryScene>(state, "ferry_moving", [](const SharedLayout&) { return FerryScene(true); });
}

void FerryUmiropeStill(benchmark::State& state) {
    runShared<FerryScene>(state, "ferry_still", [](const SharedLayout&) { return FerryScene(false); });
}

// Shared/box2d_chain: each rope in its own b2World (Box2D's cost per rope independent of N; the
// twin of the bar). Shared/box2d_chain_one_world: all in one b2World (see twins.hpp).

// The retro configuration: Q16.16 fixed point, Manhattan lengths, the reciprocal table instead of
// division, bends in a 16-slot ring (RetroWorld). Beyond 1600 ropes they share cells (scene.hpp).
void SharedUmiropeRetro(benchmark::State& state) {
    using Retro = UmiropeScene<umirope::Fixed, umirope::BendRing<umirope::Bend<umirope::Fixed>, umirope::kRetroBends>>;
    runShared<Retro>(state, "umirope_retro", [](const SharedLayout& l) {
        return Retro(l, umirope::Metric::Manhattan, umirope::Divide::Table);
    });
}

void SharedBox2DChain(benchmark::State& state) {
    runShared<Box2DChainScene>(state, "box2d_chain",
                               [](const SharedLayout& l) { return Box2DChainScene(l, ChainWorlds::OneWorldPerRope); });
}

void SharedBox2DChainOneWorld(benchmark::State& state) {
    runShared<Box2DChainScene>(state, "box2d_chain_one_world",
                               [](const SharedLayout& l) { return Box2DChainScene(l, ChainWorlds::SharedWorld); });
}

void SharedB2Rope(benchmark::State& state) {
    runShared<B2RopeScene>(state, "b2rope", [](const SharedLayout& l) { return B2RopeScene(l); });
}

// This machine is shared: a run's mean per rope-step moves by 10-30 % between runs seconds apart
// (Shared/umirope/1 gave 50 to 69 ns in six repetitions). So every run that takes a few seconds
// at most is repeated 3 times and reported by its median (tools/bench-table); the Box2D chain at
// N >= 1000 (tens of seconds a run) runs once.
constexpr int kSharedRepeats = 3;

void sharedArgs(benchmark::internal::Benchmark* b) {
    b->Arg(1)->Arg(100)->Arg(1000)->Arg(10000)->UseManualTime()->Unit(benchmark::kMillisecond);
    b->Repetitions(kSharedRepeats);
}

BENCHMARK(SharedUmirope)->Name("Shared/umirope")->Apply(sharedArgs);
BENCHMARK(SharedUmiropeRetro)->Name("Shared/umirope_retro")->Apply(sharedArgs);
BENCHMARK(SharedBox2DChain)
    ->Name("Shared/box2d_chain")
    ->Arg(1)
    ->Arg(100)
    ->Repetitions(kSharedRepeats)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(SharedBox2DChain)
    ->Name("Shared/box2d_chain")
    ->Arg(1000)
    ->Arg(10000)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(SharedBox2DChainOneWorld)
    ->Name("Shared/box2d_chain_one_world")
    ->Arg(1)
    ->Arg(100)
    ->Repetitions(kSharedRepeats)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(SharedBox2DChainOneWorld)
    ->Name("Shared/box2d_chain_one_world")
    ->Arg(1000)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(SharedB2Rope)->Name("Shared/b2rope")->Apply(sharedArgs);

// N = 1000 as well: there the 100 moving boxes' own cost (100 moveBox calls and the box step,
// the same each frame whatever N) is spread over ten times the ropes, and the ratio shows what a
// rope pays beside them.
void boxedArgs(benchmark::internal::Benchmark* b) {
    b->Arg(1)->Arg(100)->Arg(1000)->UseManualTime()->Unit(benchmark::kMillisecond)->Repetitions(kSharedRepeats);
}
BENCHMARK(SharedUmiropeBoxStill)->Name("Shared/umirope_box_still")->Apply(boxedArgs);
BENCHMARK(SharedUmiropeBoxesMoving)->Name("Shared/umirope_boxes_moving")->Apply(boxedArgs);
BENCHMARK(SharedUmiropeBoxesMoved)->Name("Shared/umirope_boxes_moved")->Apply(boxedArgs);
void ferryArgs(benchmark::internal::Benchmark* b) {
    b->Arg(1)->UseManualTime()->Unit(benchmark::kMillisecond)->Repetitions(kSharedRepeats);
}
BENCHMARK(FerryUmiropeMoving)->Name("Ferry/umirope_moving")->Apply(ferryArgs);
BENCHMARK(FerryUmiropeStill)->Name("Ferry/umirope_still")->Apply(ferryArgs);

} // namespace
} // namespace bench
