// umirope stress: random caves, dynamic ropes, every rope checked every frame.
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "command.hpp"
#include "umirope_tools/stress.hpp"

namespace umirope::cli {
namespace {

struct StressOptions {
    StressDef def;
    bool json = false;
};

nlohmann::ordered_json toJson(const StressDef& d, const StressReport& s) {
    nlohmann::ordered_json j;
    j["seed"] = d.seed;
    j["ropes"] = d.ropes;
    j["caves"] = s.maps;
    j["frames"] = d.frames;
    j["speed_max"] = d.speedMax;
    j["slopes"] = d.slopes;
    j["rope_frames"] = s.ropeFrames;
    j["wraps"] = s.wraps;
    j["unwraps"] = s.unwraps;
    j["end_stops"] = s.endBlocks;
    j["max_bends"] = s.maxBends;
    j["broken"] = {{"total", s.broken()},
                   {"bend_off_convex_corner", s.violations[1]},
                   {"segment_through_tile", s.violations[2]},
                   {"bend_not_taut", s.violations[3]},
                   {"end_inside_tile", s.endsInSolid},
                   {"non_finite", s.violations[0]}};
    if (d.tileEdits > 0) {
        j["tile_edits"] = s.tileEdits;
        j["tile_cuts"] = s.tileCuts;
    }
    if (d.boxes > 0 || d.fixedPoint || d.tileEdits > 0) {
        j["boxes"] = d.boxes;
        j["box_speed"] = d.boxSpeed;
        j["scalar"] = d.fixedPoint ? "fixed" : "float";
        j["boxes_placed"] = s.boxes;
        j["cut"] = s.cut;
    }
    if (d.fairBoxes) {
        j["fair"] = true;
        j["reference_sub_steps"] = kReferenceSubSteps;
        j["reference_rope_frames"] = s.referenceRopeFrames;
        j["reference_cut"] = s.referenceCut;
        j["spurious"] = s.spurious;
        j["first_spurious"] = s.firstSpurious;
    }
    j["first_problems"] = s.firstProblems;
    return j;
}

// The fair run's cuts: its rate, the reference's, and the cuts the reference does not make.
void printFairCuts(const StressDef& d, const StressReport& s) {
    const double ropes = d.ropes;
    std::printf("cut: %llu of %d ropes (%.1f %%), by the trap rule, not broken; %llu boxes placed in free lanes\n",
                static_cast<unsigned long long>(s.cut), d.ropes, 100.0 * double(s.cut) / ropes,
                static_cast<unsigned long long>(s.boxes));
    std::printf("reference (every box move in %d sub-steps, %llu rope-frames checked, in broken above): cut %llu of "
                "%d ropes (%.1f %%)\n",
                kReferenceSubSteps, static_cast<unsigned long long>(s.referenceRopeFrames),
                static_cast<unsigned long long>(s.referenceCut), d.ropes, 100.0 * double(s.referenceCut) / ropes);
    std::printf("spurious: %llu (cuts the reference does not make on the same frame or earlier)\n",
                static_cast<unsigned long long>(s.spurious));
    for (const auto& p : s.firstSpurious) std::printf("  %s\n", p.c_str());
}

int runStressCommand(const StressOptions& o) {
    const StressDef& d = o.def;
    const int caves = (d.ropes + d.ropesPerMap - 1) / d.ropesPerMap;
    if (auto ok = checkStressDef(d); !ok) return fail(ok.error().message);
    if (!o.json) {
        // The header first, flushed, so a long run redirected to a file says what it is doing.
        char slopes[48] = "";
        if (d.slopes > 0.0) std::snprintf(slopes, sizeof slopes, ", slopes %g", d.slopes);
        char boxes[96] = "";
        if (d.fairBoxes)
            std::snprintf(boxes, sizeof boxes, ", %d boxes a cave in free lanes at %g px/frame%s", d.boxes,
                          double(d.boxSpeed), d.fixedPoint ? ", Q16.16" : "");
        else if (d.boxes > 0 || d.fixedPoint)
            std::snprintf(boxes, sizeof boxes, ", %d moving boxes a cave at up to %g px/frame%s", d.boxes,
                          double(d.boxSpeed), d.fixedPoint ? ", Q16.16" : "");
        if (d.tileEdits > 0)
            std::snprintf(boxes + std::strlen(boxes), sizeof boxes - std::strlen(boxes),
                          ", up to %d tile edits a frame", d.tileEdits);
        std::printf("stress: seed %llu, %d ropes in %d caves, %d frames, speed up to %g px/frame%s%s\n",
                    static_cast<unsigned long long>(d.seed), d.ropes, caves, d.frames, double(d.speedMax), slopes,
                    boxes);
        std::fflush(stdout);
    }
    const std::string work =
        std::to_string(static_cast<unsigned long long>(d.ropes) * static_cast<unsigned>(d.frames)) +
        " rope-frames to check";
    auto r = withTicker("stress", work, [&] { return runStress(d); });
    if (!r) return fail(r.error().message);
    const StressReport& s = r.value();
    if (o.json) {
        std::printf("%s\n", toJson(d, s).dump().c_str());
        return s.broken() == 0 ? 0 : 1;
    }
    std::printf("checked %llu rope-frames: %llu wraps, %llu unwraps, %llu end stops, at most %llu bends\n",
                static_cast<unsigned long long>(s.ropeFrames), static_cast<unsigned long long>(s.wraps),
                static_cast<unsigned long long>(s.unwraps), static_cast<unsigned long long>(s.endBlocks),
                static_cast<unsigned long long>(s.maxBends));
    std::printf("broken: %llu (bend off a convex corner %llu, segment through a tile %llu, bend not taut %llu, "
                "end inside a tile %llu, non-finite %llu)\n",
                static_cast<unsigned long long>(s.broken()), static_cast<unsigned long long>(s.violations[1]),
                static_cast<unsigned long long>(s.violations[2]), static_cast<unsigned long long>(s.violations[3]),
                static_cast<unsigned long long>(s.endsInSolid), static_cast<unsigned long long>(s.violations[0]));
    if (d.fairBoxes)
        printFairCuts(d, s);
    else if (d.boxes > 0 || d.fixedPoint || d.tileEdits > 0)
        std::printf("cut: %llu (ropes a moving box trapped, cut by the trap rule; not broken; %llu boxes placed)\n",
                    static_cast<unsigned long long>(s.cut - s.tileCuts), static_cast<unsigned long long>(s.boxes));
    if (d.tileEdits > 0)
        std::printf("tile edits: %llu tiles changed next to ropes; %llu ropes cut by a tile placed across them\n",
                    static_cast<unsigned long long>(s.tileEdits), static_cast<unsigned long long>(s.tileCuts));
    for (const auto& p : s.firstProblems) std::printf("  %s\n", p.c_str());
    return s.broken() == 0 ? 0 : 1;
}

const Registrar reg{
    "stress", "Random caves and dynamic ropes, every rope checked every frame; exits 1 if an invariant breaks",
    [](CLI::App& sub) -> Runner {
        auto o = std::make_shared<StressOptions>();
        StressDef& d = o->def;
        addWhole(sub, "--seed", d.seed, "random seed", std::uint64_t{0}, std::numeric_limits<std::uint64_t>::max());
        addWhole(sub, "--ropes", d.ropes, "number of ropes", 1, 1000000);
        addWhole(sub, "--frames", d.frames, "frames per rope (60 a second)", 0, 100000000);
        addNumber(sub, "--speed-max", d.speedMax, "fastest drive or throw",
                  NumberRange{0.0, 100000.0, true, "px/frame"});
        addNumber(sub, "--slopes", d.slopes, "chance a cave's surface tile becomes a 45° slope",
                  NumberRange{0.0, 1.0, false, ""});
        addWhole(sub, "--boxes", d.boxes,
                 "moving boxes per cave on random paths (8-48 px, through tiles too), moved every frame; 0: none", 0,
                 64);
        addNumber(sub, "--box-speed", d.boxSpeed, "fastest a moving box goes (--fair: the speed of every box)",
                  NumberRange{0.0, 100000.0, true, "px/frame"});
        addWhole(sub, "--tile-edits", d.tileEdits,
                 "tile edits tried a frame per cave next to the ropes, each with chance 1/8 (docs/cli.md); 0: none", 0,
                 64);
        sub.add_flag("--fixed", d.fixedPoint, "run the world in Q16.16 (BasicWorld<Fixed>); goes the moving-box way");
        sub.add_flag("--fair", d.fairBoxes,
                     "with --boxes: boxes in free lanes at --box-speed; counts the cuts a run with 64 sub-steps "
                     "a box move does not make (docs/cli.md)");
        sub.add_flag("--json", o->json, "print one JSON object instead of the text (schema: docs/cli.md)");
        return [o] { return runStressCommand(*o); };
    }};

} // namespace
} // namespace umirope::cli
