// umirope compare: the seed's experiment. Four ropes (six with --all-metrics) fed exactly the
// same data, Magnitude against Manhattan (and Octagonal), both ends free against end A locked;
// prints what each did and optionally draws the grid as a PNG.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "command.hpp"
#include "umirope_tools/experiment.hpp"
#include "umirope_render/canvas.hpp"
#include "umirope_render/compare_view.hpp"
#include "umirope_render/png.hpp"

namespace umirope::cli {

namespace {

struct CompareOptions {
    double stiffness = 1.0;
    bool bouncy = false;
    long long frames = 600;
    std::string png;
    int scale = 2;
    bool json = false;
    bool allMetrics = false;
    CLI::Option* stiffnessOpt = nullptr;
};

constexpr long long kMaxFrames = 10'000'000;
constexpr float kBouncyStiffness = 0.2f;

std::string name(std::string_view s) { return std::string(s); }

// The shortest decimal that reads back as the same float (0.2f prints as 0.2, not
// 0.20000000298023224), as a double for the JSON writer.
double shortest(float v) {
    if (!std::isfinite(v)) return static_cast<double>(v);
    char buf[32];
    for (int digits = 1; digits <= 9; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
        const double back = std::strtod(buf, nullptr);
        if (static_cast<float>(back) == v) return back;
    }
    return static_cast<double>(v);
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

nlohmann::ordered_json toJson(const CompareExperiment& ex, long long frames) {
    using Json = nlohmann::ordered_json;
    Json out;
    out["stiffness"] = shortest(ex.def().stiffness);
    out["frames"] = frames;
    Json variants = Json::array();
    for (const VariantStats& st : ex.stats()) {
        Json v;
        v["metric"] = name(metricName(st.metric));
        v["ends"] = name(compareEndsName(st.ends));
        v["set_length"] = shortest(st.setLength);
        v["rest_length"] = shortest(st.trueLength);
        v["max_stretch"] = shortest(st.maxStretch);
        v["rest_frame"] = st.restFrame ? Json(*st.restFrame) : Json(nullptr);
        v["end_a"] = Json::array({shortest(st.endA.x), shortest(st.endA.y)});
        v["end_b"] = Json::array({shortest(st.endB.x), shortest(st.endB.y)});
        variants.push_back(std::move(v));
    }
    out["variants"] = std::move(variants);
    return out;
}

void printTable(const CompareExperiment& ex, long long frames) {
    const CompareScene& s = ex.def().scene;
    const float k = ex.def().stiffness;
    std::printf("umirope compare: %lld frames at 60 Hz, stiffness %.2f%s, gravity %.4f px/frame^2, friction %.2f\n",
                frames, static_cast<double>(k), k == 1.0f ? " (rigid)" : (k == kBouncyStiffness ? " (bouncy)" : ""),
                static_cast<double>(s.gravity.y), static_cast<double>(s.friction));
    std::printf("same data for every rope: end A (%.0f, %.0f), end B (%.0f, %.0f), %zu pulleys, set length %.3f px\n",
                static_cast<double>(s.endA.x), static_cast<double>(s.endA.y), static_cast<double>(s.endB.x),
                static_cast<double>(s.endB.y), s.bends.size(), static_cast<double>(s.length()));
    std::printf("rest_length: Euclidean length at the last frame; max_stretch: true/set - 1 of largest size over\n"
                "all frames, sign kept; rest_frame: first frame from which the free ends' kinetic energy\n"
                "sum |v|^2 stayed below %.0e px^2/frame^2 to the end ('-': still moving)\n\n",
                static_cast<double>(s.restThreshold));
    std::printf("%-10s %-7s %11s %12s %12s %11s  %-18s %s\n", "metric", "ends", "set_length", "rest_length",
                "max_stretch", "rest_frame", "end_a", "end_b");
    for (const VariantStats& st : ex.stats()) {
        char rest[32];
        if (st.restFrame) std::snprintf(rest, sizeof rest, "%llu", static_cast<unsigned long long>(*st.restFrame));
        else std::snprintf(rest, sizeof rest, "-");
        char a[48], b[48];
        std::snprintf(a, sizeof a, "(%.2f, %.2f)", static_cast<double>(st.endA.x), static_cast<double>(st.endA.y));
        std::snprintf(b, sizeof b, "(%.2f, %.2f)", static_cast<double>(st.endB.x), static_cast<double>(st.endB.y));
        std::printf("%-10s %-7s %11.3f %12.3f %+11.3f%% %11s  %-18s %s\n", name(metricName(st.metric)).c_str(),
                    name(compareEndsName(st.ends)).c_str(), static_cast<double>(st.setLength),
                    static_cast<double>(st.trueLength), static_cast<double>(st.maxStretch) * 100.0, rest, a, b);
    }
}

int run(const CompareOptions& o) {
    if (o.bouncy && o.stiffnessOpt->count() > 0)
        return fail(optionError("compare", "--stiffness", "left out when --bouncy is given (they exclude each other)",
                                number(o.stiffness)));

    CompareDef def;
    def.stiffness = o.bouncy ? kBouncyStiffness : static_cast<float>(o.stiffness);
    def.allMetrics = o.allMetrics;
    auto made = withTicker("compare", std::to_string(o.frames) + " frames of " + (def.allMetrics ? "6" : "4") + " ropes",
                           [&] { return runCompare(def, static_cast<int>(o.frames)); });
    if (!made) return fail("compare: " + made.error().message);
    const CompareExperiment& ex = made.value();

    if (!o.png.empty()) {
        const Vec2<int> size = render::compareGridSize(ex, o.scale);
        render::Canvas canvas(size.x, size.y);
        if (!canvas.valid()) return fail("compare: cannot allocate a " + std::to_string(size.x) + "x" +
                                         std::to_string(size.y) + " px picture");
        render::drawCompareGrid(canvas, ex, o.scale);
        if (auto err = render::writePng(canvas.surface(), o.png); !err) return fail("compare: " + err.error().message);
    }

    if (o.json) {
        std::printf("%s\n", toJson(ex, o.frames).dump().c_str());
    } else {
        printTable(ex, o.frames);
        if (!o.png.empty()) std::printf("\nwrote %s\n", o.png.c_str());
    }
    return 0;
}

const Registrar reg{
    "compare", "the seed's 2x2 experiment: Magnitude vs Manhattan, free vs locked, same data",
    [](CLI::App& sub) -> Runner {
        auto o = std::make_shared<CompareOptions>();
        o->stiffnessOpt = addNumber(sub, "--stiffness", o->stiffness,
                                    "share of the length error fixed per frame (1 rigid, 0.2 bouncy)",
                                    NumberRange{0.0, 1.0, false, ""});
        sub.add_flag("--bouncy", o->bouncy, "stiffness 0.2, the seed's bouncy variant");
        addWhole(sub, "--frames", o->frames, "frames to simulate at 60 Hz (600 = 10 s)", 0LL, kMaxFrames);
        addText(sub, "--png", o->png, "write the grid picture to this PNG file");
        addWhole(sub, "--scale", o->scale, "pixels per scene px in the PNG", 1, 8);
        sub.add_flag("--json", o->json, "print one JSON object instead of the table (schema: docs/cli.md)");
        sub.add_flag("--all-metrics", o->allMetrics, "add the Octagonal column");
        return [o] { return run(*o); };
    }};

} // namespace

} // namespace umirope::cli
