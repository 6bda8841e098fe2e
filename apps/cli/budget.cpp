// umirope budget: the SNES budget of one rope, measured with counted arithmetic (counted.hpp).
//
// For each metric × scalar (float, fixed) × divide (exact, table) × ends (free, locked) it counts
// the operations of one length solve, per free end, per wrap test and per frame, and estimates
// the cycles a 65816 at 3.58 MHz would spend on them, as a share of the 1/60 s frame.
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "umirope/fixed.hpp"
#include "umirope/limits.hpp"
#include "umirope/rope.hpp"
#include "umirope/tilemap.hpp"
#include "umirope_tools/counted.hpp"
#include "umirope_tools/shared_scene.hpp"

namespace umirope::cli {
namespace {

/// 65816 cycles per counted operation, by scalar. Estimates, stated in docs/retro.md.
struct CycleCosts {
    double add, mul, div, divPow2, sqrt, lookup, wideAdd, wideMul, wideDiv, narrowAdd, narrowMul, mixedMul, shortMul;
};

// Q16.16 in 32 bits on the 5A22. A 32-bit add is two 16-bit ADCs with loads and stores (~16).
// A Q16.16 product needs 16 products of the 8×8 hardware multiplier (WRMPYA/WRMPYB, result
// after 8 cycles), each ~24 cycles with its writes, read and accumulation, plus sign fix-up:
// ~420. A 32/32 division is a 32-step software loop (~1000; the 16/8 hardware divider helps
// only for small divisors); a division by a power of two (the tile size) is 3 shifts of a 32-bit
// value (~24). An integer square root 16 steps (~1000). A table look-up is the
// normalising shifts (~8 × 8) plus an indexed long load (~16): ~80. The wide predicate type is
// 64-bit-plus: an add ~40, a 33×33-bit product ~25 hardware multiplies (~700), the wrap
// parameter's wide division ~1500. A narrow predicate (whole px under 2^14, counted.hpp: tile
// vertices, bends, the certificates' rays) works on 16-bit integers: an add ~12, a 16×16-bit
// product 4 hardware multiplies with their sums (~120); a product of a narrow difference and a
// wide one (a ray of whole px times an end's Q16.16 offset) is 16 × 32 bits: twice that (~240).
// So is a Q16.16 product with a factor under 1 in magnitude (a direction's component, a table
// reciprocal's mantissa, a friction), whose 16 fraction bits are its whole magnitude (~240).
constexpr CycleCosts kFixedCosts{16, 420, 1000, 24, 1000, 80, 40, 700, 1500, 12, 120, 240, 240};
// IEEE single in software on the same CPU (no FPU): typical soft-float routines. A narrow
// predicate gets no discount here: the values are floats, and their products need the wide type.
// A soft-float product costs the same whatever its factors.
constexpr CycleCosts kFloatCosts{250, 450, 1100, 40, 1400, 80, 400, 1200, 2500, 400, 1200, 1200, 450};
// (float divides by a power of two by subtracting from the exponent: ~40)

/// CPU cycles per frame at 3.58 MHz (3 579 545 Hz / 60).
constexpr double kCyclesPerFrame = 3579545.0 / 60.0;

struct Averages {
    double add = 0, mul = 0, div = 0, divPow2 = 0, sqrt = 0, lookup = 0, wideAdd = 0, wideMul = 0, wideDiv = 0;
    double narrowAdd = 0, narrowMul = 0, mixedMul = 0;
    double shortMul = 0; ///< of mul
};

Averages average(const OpCounts& c, double n) {
    if (n <= 0) return {};
    return {c.add / n,       c.mul / n,      c.div / n,     c.divPow2 / n, c.sqrt / n,
            c.lookup / n,    c.wideAdd / n,  c.wideMul / n, c.wideDiv / n, c.narrowAdd / n,
            c.narrowMul / n, c.mixedMul / n, c.shortMul / n};
}

double cycles(const Averages& a, const CycleCosts& k) {
    return a.add * k.add + (a.mul - a.shortMul) * k.mul + a.shortMul * k.shortMul + a.div * k.div +
           a.divPow2 * k.divPow2 + a.sqrt * k.sqrt + a.lookup * k.lookup + a.wideAdd * k.wideAdd +
           a.wideMul * k.wideMul + a.wideDiv * k.wideDiv + a.narrowAdd * k.narrowAdd + a.narrowMul * k.narrowMul +
           a.mixedMul * k.mixedMul;
}

struct Config {
    Metric metric;
    bool fixed;
    Divide divide;
    bool locked;
};

struct Measured {
    Config config;
    Averages perEnd;
    Averages perSolve;
    Averages perWrapTest;
    Averages perFrame;
    double snesCycles = 0;
    Averages perShared; ///< one step of the benchmarks' shared scene (mean of sharedFrames)
    double sharedCycles = 0;
    double sharedCyclesNoShort = 0; ///< the same with every product priced as a full one (no short_mul price)
    int sharedFrames = 0;           ///< 600 with end A locked; free, the frames until the rope leaves its cell
    std::uint64_t wraps = 0;        ///< wraps made in the wrap-test and frame scenes (they must wrap)
    std::uint64_t overflows = 0;    ///< saturated Fixed results during the measurement
};

// The scenery of the per-frame and wrap-test measurements: a 40×30 map of 8 px tiles with a
// 4×2-tile block (px 144..176 × 80..96), a pillar (px 96..104 × 120..152), a floor (y 232) and a
// wall down each side (x < 8, x >= 312), so that nothing leaves the screen: a rope that slid off
// the floor's end fell for ever, out of the certificates' range (|px| < 16384 for Q16.16).
TileMap budgetMap() {
    TileMap m = TileMap::create(40, 30, 8).value();
    for (int x = 18; x < 22; ++x)
        for (int y = 10; y < 12; ++y) m.setSolid(x, y, true);
    for (int y = 15; y < 19; ++y) m.setSolid(12, y, true);
    for (int x = 0; x < 40; ++x) m.setSolid(x, 29, true);
    for (int y = 0; y < 30; ++y) {
        m.setSolid(0, y, true);
        m.setSolid(39, y, true);
    }
    return m;
}

// The scenes are fixed; a refusal here is a bug in this file, reported with its reason.
template <class V>
V made(Result<V> r, const char* scene) {
    if (!r) throw std::runtime_error(std::string(scene) + ": " + r.error().message);
    return std::move(r).value();
}

// The scalar the budget counts in, and a px value or point of it.
template <class S>
struct Counting {
    using T = Counted<S>;
    static T px(float v) { return ScalarTraits<T>::fromFloat(v); }
    static Vec2<T> at(float x, float y) { return Vec2<T>{px(x), px(y)}; }
};

// 1. One solve of a straight stretched rope, no scenery: the seed's "to solve the rope".
template <class S>
void measureSolve(const Config& c, Measured& out) {
    using K = Counting<S>;
    using T = typename K::T;
    RopeDef<T> def;
    def.endA = K::at(100, 40);
    def.endB = K::at(148, 76); // 60 px away under Magnitude, 84 under Manhattan
    def.length = K::px(50);
    def.metric = c.metric;
    def.divide = c.divide;
    def.kindA = c.locked ? EndKind::Hooked : EndKind::Free;
    auto rope = made(BasicRope<T>::create(def), "solve scene");
    const StepContext<T> ctx{};
    const OpCounts before = opCounts();
    (void)rope.currentLength();
    const OpCounts lengthOps = opCounts() - before;
    const OpCounts start = opCounts();
    rope.solve(ctx);
    const OpCounts solveOps = opCounts() - start;
    out.perSolve = average(solveOps, 1.0);
    out.perEnd = average(solveOps - lengthOps, c.locked ? 1 : 2);
}

// 2. Wrap tests: end B driven round the pillar (radius 24 px, 1° a frame, two turns) on a rope
//    from a locked A; each drive is one swept wrap/unwrap test with collision.
template <class S>
void measureWrapTests(const Config& c, const TileMap& map, Measured& out) {
    using K = Counting<S>;
    using T = typename K::T;
    RopeDef<T> def;
    def.endA = K::at(100, 60);
    def.endB = K::at(124, 136);
    def.length = K::px(80);
    def.metric = c.metric;
    def.divide = c.divide;
    def.kindA = EndKind::Hooked;
    def.kindB = EndKind::Hooked;
    auto rope = made(BasicRope<T>::create(def, &map), "wrap-test scene");
    const int steps = 720;
    const OpCounts start = opCounts();
    for (int i = 1; i <= steps; ++i) {
        const double a = i * (3.14159265358979323846 / 180.0);
        (void)rope.driveEnd(
            RopeEnd::B,
            K::at(100.0f + 24.0f * static_cast<float>(std::cos(a)), 136.0f + 24.0f * static_cast<float>(std::sin(a))),
            &map);
    }
    out.perWrapTest = average(opCounts() - start, steps);
    out.wraps = rope.stats().wraps;
}

// 3. Frames: 600 steps (10 s) of a rope in the map. Free: over the block (two bends), both ends
//    swinging. Locked: hung from a hook, released sideways, swinging round the pillar.
template <class S>
void measureFrames(const Config& c, const TileMap& map, Measured& out) {
    using K = Counting<S>;
    using T = typename K::T;
    RopeDef<T> def;
    def.metric = c.metric;
    def.divide = c.divide;
    if (c.locked) {
        def.endA = K::at(100, 100);
        def.endB = K::at(40, 100);
        def.length = K::px(60);
        def.kindA = EndKind::Hooked;
    } else {
        def.endA = K::at(130, 130);
        def.endB = K::at(190, 120);
        def.bends = {K::at(144, 80), K::at(176, 80)};
        def.velocityA = K::at(1.5f, 0);
        def.length = K::px(120);
    }
    auto rope = made(BasicRope<T>::create(def, &map), "frame scene");
    const StepContext<T> ctx{Vec2<T>{K::px(0), K::px(kUmiharaGravity)}, &map};
    const int frames = 600;
    const OpCounts start = opCounts();
    for (int f = 0; f < frames; ++f) rope.step(ctx);
    out.perFrame = average(opCounts() - start, frames);
    out.wraps += rope.stats().wraps;
}

// 4. The benchmarks' shared scene (shared_scene.hpp): a rope hooked under the ceiling tile,
//    released horizontally, swinging past the column; 600 frames. With both ends free the rope
//    drapes over the column, slides off it and falls out of its cell (and, in a few hundred
//    frames, out of Q16.16's range): those frames are measured until it leaves.
template <class S>
void measureShared(const Config& c, const CycleCosts& costs, Measured& out) {
    using K = Counting<S>;
    using T = typename K::T;
    const shared_scene::SharedLayout layout = shared_scene::makeSharedLayout(1);
    const Vec2<float> hook = layout.hooks[0];
    RopeDef<T> def;
    def.metric = c.metric;
    def.divide = c.divide;
    def.endA = K::at(hook.x, hook.y);
    def.endB = K::at(hook.x + shared_scene::kRopeLength, hook.y);
    def.length = K::px(shared_scene::kRopeLength);
    def.kindA = c.locked ? EndKind::Hooked : EndKind::Free;
    auto rope = made(BasicRope<T>::create(def, &layout.map), "shared scene");
    const StepContext<T> ctx{Vec2<T>{K::px(0), K::px(kUmiharaGravity)}, &layout.map};
    const T bottom = K::px(static_cast<float>(layout.map.height() * layout.map.tileSize()));
    auto inCell = [&] { return rope.endA().position.y < bottom && rope.endB().position.y < bottom; };
    const OpCounts start = opCounts();
    int f = 0;
    for (; f < shared_scene::kSharedFrames && inCell(); ++f) rope.step(ctx);
    out.sharedFrames = f;
    out.perShared = average(opCounts() - start, f);
    out.sharedCycles = cycles(out.perShared, costs);
    CycleCosts full = costs;
    full.shortMul = full.mul;
    out.sharedCyclesNoShort = cycles(out.perShared, full);
}

// The four measurements of one configuration; each counts from its own start.
template <class S>
Measured measure(const Config& c, const TileMap& map) {
    Measured out;
    out.config = c;
    const std::uint64_t overflowsBefore = fixedOverflowCount();
    const CycleCosts& costs = c.fixed ? kFixedCosts : kFloatCosts;
    measureSolve<S>(c, out);
    measureWrapTests<S>(c, map, out);
    measureFrames<S>(c, map, out);
    measureShared<S>(c, costs, out);
    out.snesCycles = cycles(out.perFrame, costs);
    out.overflows = fixedOverflowCount() - overflowsBefore;
    return out;
}

std::string fmt(double v) {
    char buf[32];
    if (v == std::floor(v))
        std::snprintf(buf, sizeof buf, "%.0f", v);
    else
        std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

// A count for --json: the number the table prints (fmt: to 1/100, or whole), read back, so the
// two outputs agree; the averages over 600 and 720 frames often end in an exact 5 in the third
// decimal, which %.2f and std::round settle differently. A count the table prints whole stays
// an integer ("7", not "7.0").
nlohmann::ordered_json jsonCount(double v) {
    const std::string text = fmt(v);
    if (text.find('.') == std::string::npos) return std::stoll(text);
    return std::stod(text);
}

nlohmann::ordered_json jsonOps(const Averages& a) {
    return {{"mul", jsonCount(a.mul)},
            {"div", jsonCount(a.div)},
            {"div_pow2", jsonCount(a.divPow2)},
            {"sqrt", jsonCount(a.sqrt)},
            {"lookup", jsonCount(a.lookup)},
            {"add", jsonCount(a.add)},
            {"wide_add", jsonCount(a.wideAdd)},
            {"wide_mul", jsonCount(a.wideMul)},
            {"wide_div", jsonCount(a.wideDiv)},
            {"narrow_add", jsonCount(a.narrowAdd)},
            {"narrow_mul", jsonCount(a.narrowMul)},
            {"mixed_mul", jsonCount(a.mixedMul)},
            {"short_mul", jsonCount(a.shortMul)}};
}

nlohmann::ordered_json budgetJson(const std::vector<Measured>& rows, std::uint64_t overflows) {
    nlohmann::ordered_json configs = nlohmann::ordered_json::array();
    for (const Measured& r : rows)
        configs.push_back({{"metric", metricName(r.config.metric)},
                           {"scalar", r.config.fixed ? "fixed" : "float"},
                           {"divide", divideName(r.config.divide)},
                           {"ends", r.config.locked ? "locked" : "free"},
                           {"per_end", jsonOps(r.perEnd)},
                           {"per_solve", jsonOps(r.perSolve)},
                           {"per_wrap_test", jsonOps(r.perWrapTest)},
                           {"per_frame", jsonOps(r.perFrame)},
                           {"wraps", r.wraps},
                           {"fixed_overflows", r.overflows},
                           {"snes_cycles", jsonCount(std::round(r.snesCycles))},
                           {"frame_share", jsonCount(r.snesCycles / kCyclesPerFrame)},
                           {"per_shared_frame", jsonOps(r.perShared)},
                           {"shared_frames", r.sharedFrames},
                           {"shared_snes_cycles", jsonCount(std::round(r.sharedCycles))},
                           {"shared_frame_share", jsonCount(r.sharedCycles / kCyclesPerFrame)},
                           {"shared_snes_cycles_no_short", jsonCount(std::round(r.sharedCyclesNoShort))},
                           {"shared_frame_share_no_short", jsonCount(r.sharedCyclesNoShort / kCyclesPerFrame)}});
    return {{"cycles_per_frame", jsonCount(std::round(kCyclesPerFrame))},
            {"fixed_overflows", overflows},
            {"configs", std::move(configs)}};
}

std::string textOps(const Averages& a) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%6s %5s %5s %4s %3s %6s", fmt(a.mul).c_str(), fmt(a.div).c_str(),
                  fmt(a.divPow2).c_str(), fmt(a.sqrt).c_str(), fmt(a.lookup).c_str(), fmt(a.add).c_str());
    return buf;
}

std::string textWide(const Averages& a) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "%6s %6s %5s", fmt(a.wideAdd).c_str(), fmt(a.wideMul).c_str(),
                  fmt(a.wideDiv).c_str());
    return buf;
}

std::string textNarrow(const Averages& a) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "%6s %6s %6s %6s", fmt(a.narrowAdd).c_str(), fmt(a.narrowMul).c_str(),
                  fmt(a.mixedMul).c_str(), fmt(a.shortMul).c_str());
    return buf;
}

int runBudget(bool json) {
    const TileMap map = budgetMap();
    resetFixedOverflowCount();
    std::vector<Measured> rows;
    for (Metric m : {Metric::Magnitude, Metric::Manhattan, Metric::Octagonal})
        for (bool fixed : {false, true})
            for (Divide d : {Divide::Exact, Divide::Table})
                for (bool locked : {false, true}) {
                    const Config c{m, fixed, d, locked};
                    rows.push_back(fixed ? measure<Fixed>(c, map) : measure<float>(c, map));
                }
    const std::uint64_t overflows = fixedOverflowCount();
    if (json) {
        std::printf("%s\n", budgetJson(rows, overflows).dump().c_str());
        return 0;
    }
    std::printf("SNES budget of one rope (counted operations; cycle estimates at 3.58 MHz, %.0f cycles a frame)\n",
                kCyclesPerFrame);
    std::printf("per end = (one solve − its length sum) / free ends; per solve = one solve of a straight\n"
                "stretched rope; wrap test = one swept end move with collision (mean of 720); frame = one\n"
                "step in a map with wraps (mean of 600). Columns: mul div div/2^k sqrt lookup add;\n"
                "wide: the wrap predicates' 128-bit (fixed) or double (float) add mul div; narrow: predicates\n"
                "on whole px under 2^14 (16-bit on a 65816) add mul, and mixed (16 x 32-bit) mul; short: of\n"
                "the muls, those with a factor under 1 in magnitude (16 x 32-bit in Q16.16).\n\n");
    std::printf("%-9s %-5s %-5s %-6s | %-35s | %-35s | %-35s %-19s | %-35s %-19s %-20s | %8s %6s\n", "metric", "scal",
                "div", "ends", "per end", "per solve", "per wrap test", "(wide add mul div)", "per frame",
                "(wide add mul div)", "(narrow, short)", "cycles", "frame");
    // (wraps and overflows follow each row)
    for (const Measured& r : rows) {
        std::printf("%-9s %-5s %-5s %-6s | %s | %s | %s %s | %s %s %s | %8.0f %5.1f%% | %llu wraps, %llu overflows\n",
                    std::string(metricName(r.config.metric)).c_str(), r.config.fixed ? "fixed" : "float",
                    std::string(divideName(r.config.divide)).c_str(), r.config.locked ? "locked" : "free",
                    textOps(r.perEnd).c_str(), textOps(r.perSolve).c_str(), textOps(r.perWrapTest).c_str(),
                    textWide(r.perWrapTest).c_str(), textOps(r.perFrame).c_str(), textWide(r.perFrame).c_str(),
                    textNarrow(r.perFrame).c_str(), r.snesCycles, 100.0 * r.snesCycles / kCyclesPerFrame,
                    static_cast<unsigned long long>(r.wraps), static_cast<unsigned long long>(r.overflows));
    }
    std::printf("\nthe benchmarks' shared scene (a rope hooked under the ceiling tile, swinging past the column, "
                "600 frames; both ends free, the frames until it falls out of its cell), per frame; then the\n"
                "cycles with every product priced as a full one (no short price):\n");
    for (const Measured& r : rows)
        std::printf("%-9s %-5s %-5s %-6s | %s %s %s | %8.0f %5.1f%% | %d frames | no short: %.0f %.1f%%\n",
                    std::string(metricName(r.config.metric)).c_str(), r.config.fixed ? "fixed" : "float",
                    std::string(divideName(r.config.divide)).c_str(), r.config.locked ? "locked" : "free",
                    textOps(r.perShared).c_str(), textWide(r.perShared).c_str(), textNarrow(r.perShared).c_str(),
                    r.sharedCycles, 100.0 * r.sharedCycles / kCyclesPerFrame, r.sharedFrames, r.sharedCyclesNoShort,
                    100.0 * r.sharedCyclesNoShort / kCyclesPerFrame);
    for (const Measured& r : rows)
        if (r.config.metric == Metric::Manhattan && r.config.fixed && r.config.divide == Divide::Table &&
            !r.config.locked)
            std::printf("\nseed's claim, Manhattan + table, per free end: 5 mul, 0 div. measured: %s mul, %s div, "
                        "%s lookup\n",
                        fmt(r.perEnd.mul).c_str(), fmt(r.perEnd.div).c_str(), fmt(r.perEnd.lookup).c_str());
    std::printf("fixed-point overflows during the measurements: %llu\n", static_cast<unsigned long long>(overflows));
    return 0;
}

const Registrar reg{"budget", "the SNES budget: counted operations per solve, end and wrap test, and cycles a frame",
                    [](CLI::App& sub) -> Runner {
                        auto json = std::make_shared<bool>(false);
                        sub.add_flag("--json", *json,
                                     "print one JSON object instead of the table (schema: docs/cli.md)");
                        return [json] { return runBudget(*json); };
                    }};

} // namespace
} // namespace umirope::cli
