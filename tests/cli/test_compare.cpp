// The seed's experiment (CompareExperiment) and the `umirope compare` command built on it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <sys/wait.h>

#include "umirope_tools/experiment.hpp"

using namespace umirope;

namespace {

// How much longer Manhattan measures the fixed segment p → q than it really is, px.
float manhattanExcess(Vec2<float> p, Vec2<float> q) {
    return length(q - p, Metric::Manhattan) - length(q - p, Metric::Magnitude);
}

CompareExperiment run(float stiffness, int frames, bool allMetrics = false, CompareScene scene = {}) {
    CompareDef def;
    def.scene = std::move(scene);
    def.stiffness = stiffness;
    def.allMetrics = allMetrics;
    auto ex = runCompare(def, frames);
    EXPECT_TRUE(ex.ok()) << (ex.ok() ? "" : ex.error().message);
    return std::move(ex).value();
}

const VariantStats& find(const CompareExperiment& ex, Metric m, CompareEnds e) {
    for (const VariantStats& st : ex.stats())
        if (st.metric == m && st.ends == e) return st;
    ADD_FAILURE() << "no variant " << metricName(m) << "/" << compareEndsName(e);
    return ex.stats(0);
}

// Runs a shell command and returns its standard output and exit code.
std::string capture(const std::string& cmd, int* exitCode) {
    std::string out;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) {
        *exitCode = -1;
        return out;
    }
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
    const int status = pclose(pipe);
    *exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

std::string cli() { return std::string(UMIROPE_BIN_DIR) + "/umirope"; }

} // namespace

TEST(CompareExperiment, VariantsAreTheGridRowByRowFedTheSameData) {
    const CompareExperiment ex = run(1.0f, 0, true);
    ASSERT_EQ(ex.variantCount(), 6u);
    const CompareScene scene;
    const Metric metrics[3] = {Metric::Magnitude, Metric::Manhattan, Metric::Octagonal};
    for (std::size_t i = 0; i < 6; ++i) {
        const VariantStats& st = ex.stats(i);
        EXPECT_EQ(st.metric, metrics[i % 3]);
        EXPECT_EQ(st.ends, i < 3 ? CompareEnds::Free : CompareEnds::Locked);
        const Rope& r = ex.rope(i);
        EXPECT_EQ(r.endA().position, scene.endA);
        EXPECT_EQ(r.endB().position, scene.endB);
        EXPECT_EQ(r.endA().held(), i >= 3);
        EXPECT_FALSE(r.endB().held());
        EXPECT_EQ(r.length(), scene.length());
        EXPECT_EQ(r.stiffness(), 1.0f);
        EXPECT_EQ(r.friction(), scene.friction);
        ASSERT_EQ(r.bends().size(), scene.bends.size());
        for (std::size_t b = 0; b < scene.bends.size(); ++b) EXPECT_EQ(r.bends()[b].point, scene.bends[b]);
    }
    // The set length is the starting polyline's true length: 4 segments of the default scene.
    EXPECT_NEAR(scene.length(), std::hypot(40.0f, 70.0f) + 100.0f + 100.0f + std::hypot(60.0f, 110.0f), 1e-3f);
}

TEST(CompareExperiment, ManhattanRestsShorterThanItsSetLengthWhileMagnitudeRestsAtIt) {
    const CompareScene scene;
    const CompareExperiment ex = run(1.0f, 600);
    for (CompareEnds ends : {CompareEnds::Free, CompareEnds::Locked}) {
        const VariantStats& mag = find(ex, Metric::Magnitude, ends);
        const VariantStats& man = find(ex, Metric::Manhattan, ends);
        ASSERT_TRUE(mag.restFrame.has_value()) << compareEndsName(ends);
        ASSERT_TRUE(man.restFrame.has_value()) << compareEndsName(ends);
        // Rigid Magnitude: the solver's length is the true length, fixed every frame.
        EXPECT_NEAR(mag.trueLength, mag.setLength, 1e-3f) << compareEndsName(ends);
        EXPECT_NEAR(mag.maxStretch, 0.0f, 1e-5f) << compareEndsName(ends);
        // Manhattan at rest: the hanging ends are vertical (Manhattan is exact there), so the true
        // length falls short by exactly Manhattan's excess on the diagonal segments that stay:
        // the two inner pulley segments, and with end A locked also A's segment.
        float excess =
            manhattanExcess(scene.bends[0], scene.bends[1]) + manhattanExcess(scene.bends[1], scene.bends[2]);
        if (ends == CompareEnds::Locked) excess += manhattanExcess(scene.endA, scene.bends[0]);
        EXPECT_NEAR(man.trueLength, man.setLength - excess, 0.5f) << compareEndsName(ends);
        EXPECT_LT(man.trueLength, 0.85f * man.setLength) << compareEndsName(ends);
        EXPECT_LT(man.maxStretch, -0.15f) << compareEndsName(ends);
    }
}

TEST(CompareExperiment, BouncyComesToRestLaterThanRigid) {
    // The ends dropped straight down under their pulleys: no swing, so the only motion left is
    // the rope's stretch, which rigid removes at once and bouncy (0.2) rings out over frames.
    CompareScene drop;
    drop.endA = {drop.bends.front().x, 180.0f};
    drop.endB = {drop.bends.back().x, 220.0f};
    drop.velocityA = {0.0f, 2.0f};
    drop.velocityB = {0.0f, 2.0f};
    const CompareExperiment rigid = run(1.0f, 600, true, drop);
    const CompareExperiment bouncy = run(0.2f, 600, true, drop);
    for (std::size_t i = 0; i < rigid.variantCount(); ++i) {
        ASSERT_TRUE(rigid.stats(i).restFrame.has_value()) << i;
        ASSERT_TRUE(bouncy.stats(i).restFrame.has_value()) << i;
        EXPECT_GE(*bouncy.stats(i).restFrame, *rigid.stats(i).restFrame + 20) << i;
    }
    // The experiment `umirope compare` shows: every bouncy rope rests later, or never in 600 frames.
    const CompareExperiment rigidDefault = run(1.0f, 600);
    const CompareExperiment bouncyDefault = run(0.2f, 600);
    for (std::size_t i = 0; i < rigidDefault.variantCount(); ++i) {
        ASSERT_TRUE(rigidDefault.stats(i).restFrame.has_value()) << i;
        if (bouncyDefault.stats(i).restFrame) {
            EXPECT_GT(*bouncyDefault.stats(i).restFrame, *rigidDefault.stats(i).restFrame) << i;
        }
    }
}

TEST(CompareExperiment, LockedVariantsKeepEndAExactlyWhereItStarted) {
    const CompareScene scene;
    for (float k : {1.0f, 0.2f}) {
        CompareDef def;
        def.stiffness = k;
        def.allMetrics = true;
        auto made = CompareExperiment::create(def);
        ASSERT_TRUE(made.ok());
        CompareExperiment& ex = made.value();
        bool freeEndAMoved = false;
        for (int f = 0; f < 600; ++f) {
            ex.step();
            for (const VariantStats& st : ex.stats()) {
                if (st.ends == CompareEnds::Locked) {
                    ASSERT_EQ(st.endA, scene.endA) << "frame " << f;
                } else {
                    freeEndAMoved = freeEndAMoved || !(st.endA == scene.endA);
                }
            }
        }
        EXPECT_TRUE(freeEndAMoved); // the check above is not vacuous: free ends do move
    }
}

TEST(CompareExperiment, RestFrameIsWhenTheEnergyStayedBelowTheThreshold) {
    CompareDef def;
    auto made = CompareExperiment::create(def);
    ASSERT_TRUE(made.ok());
    CompareExperiment& ex = made.value();
    std::vector<float> energy(ex.variantCount());
    std::vector<std::uint64_t> lastLoud(ex.variantCount(), 0);
    for (int f = 1; f <= 600; ++f) {
        ex.step();
        for (std::size_t i = 0; i < ex.variantCount(); ++i) {
            // An independent sum of the free ends' |velocity|².
            float e = 0.0f;
            for (const Particle<float>* p : {&ex.rope(i).endA(), &ex.rope(i).endB()}) {
                if (p->held()) continue;
                e += dot(p->velocity(), p->velocity());
            }
            EXPECT_FLOAT_EQ(ex.stats(i).kineticEnergy, e);
            if (!(e < def.scene.restThreshold)) lastLoud[i] = static_cast<std::uint64_t>(f);
        }
    }
    for (std::size_t i = 0; i < ex.variantCount(); ++i) {
        ASSERT_TRUE(ex.stats(i).restFrame.has_value()) << i;
        EXPECT_EQ(*ex.stats(i).restFrame, lastLoud[i] + 1) << i;
        EXPECT_GT(*ex.stats(i).restFrame, 100u) << i; // the scene really moves first
    }
}

TEST(CompareExperiment, TrailHoldsTheEndsPathOldestFirst) {
    CompareDef def;
    auto made = CompareExperiment::create(def);
    ASSERT_TRUE(made.ok());
    CompareExperiment& ex = made.value();
    std::vector<Vec2<float>> trail;
    ex.trail(0, RopeEnd::B, trail);
    ASSERT_EQ(trail.size(), 1u);
    EXPECT_EQ(trail[0], def.scene.endB);
    ex.step(10);
    ex.trail(0, RopeEnd::B, trail);
    ASSERT_EQ(trail.size(), 11u);
    EXPECT_EQ(trail[0], def.scene.endB);
    EXPECT_EQ(trail.back(), ex.rope(0).endB().position);
    ex.step(static_cast<int>(CompareExperiment::kTrailFrames) + 5);
    ex.trail(0, RopeEnd::B, trail);
    ASSERT_EQ(trail.size(), CompareExperiment::kTrailFrames);
    EXPECT_EQ(trail.back(), ex.rope(0).endB().position);
}

TEST(CompareExperiment, RefusesBadStiffnessAndFrames) {
    for (float k : {-0.1f, 1.5f, NAN}) {
        CompareDef def;
        def.stiffness = k;
        auto ex = CompareExperiment::create(def);
        ASSERT_FALSE(ex.ok()) << k;
        EXPECT_NE(ex.error().message.find("stiffness"), std::string::npos);
    }
    auto ex = runCompare(CompareDef{}, -1);
    ASSERT_FALSE(ex.ok());
    EXPECT_NE(ex.error().message.find("frames"), std::string::npos);
    CompareDef noBends;
    noBends.scene.bends.clear();
    EXPECT_FALSE(CompareExperiment::create(noBends).ok());
}

TEST(CompareCli, JsonHasTheFourVariantsWithTheSimulatedNumbers) {
    int code = 0;
    const std::string out = capture(cli() + " compare --json --frames 300", &code);
    ASSERT_EQ(code, 0) << out;
    const nlohmann::json j = nlohmann::json::parse(out); // exactly one object: parse refuses trailing text
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j.at("stiffness").get<double>(), 1.0);
    EXPECT_EQ(j.at("frames").get<int>(), 300);
    const auto& vs = j.at("variants");
    ASSERT_EQ(vs.size(), 4u);
    const CompareExperiment ex = run(1.0f, 300);
    std::set<std::string> seen;
    for (std::size_t i = 0; i < vs.size(); ++i) {
        const auto& v = vs[i];
        for (const char* key :
             {"metric", "ends", "set_length", "rest_length", "max_stretch", "rest_frame", "end_a", "end_b"})
            EXPECT_TRUE(v.contains(key)) << key;
        EXPECT_EQ(v.size(), 8u);
        seen.insert(v.at("metric").get<std::string>() + "/" + v.at("ends").get<std::string>());
        // The same numbers the library computes (JSON keeps every float's shortest exact form).
        const VariantStats& st = ex.stats(i);
        EXPECT_EQ(v.at("metric").get<std::string>(), metricName(st.metric));
        EXPECT_EQ(v.at("set_length").get<float>(), st.setLength);
        EXPECT_EQ(v.at("rest_length").get<float>(), st.trueLength);
        EXPECT_EQ(v.at("max_stretch").get<float>(), st.maxStretch);
        EXPECT_EQ(v.at("end_a").size(), 2u);
        EXPECT_EQ(v.at("end_a")[0].get<float>(), st.endA.x);
        EXPECT_EQ(v.at("end_b")[1].get<float>(), st.endB.y);
        if (st.restFrame) {
            EXPECT_EQ(v.at("rest_frame").get<std::uint64_t>(), *st.restFrame);
        } else {
            EXPECT_TRUE(v.at("rest_frame").is_null());
        }
    }
    EXPECT_EQ(seen,
              (std::set<std::string>{"magnitude/free", "manhattan/free", "magnitude/locked", "manhattan/locked"}));
    // 300 frames is too short for the rigid ropes to rest: rest_frame must be null.
    EXPECT_TRUE(vs[0].at("rest_frame").is_null());
}

TEST(CompareCli, AllMetricsAndBouncyChangeTheRun) {
    int code = 0;
    const nlohmann::json j = nlohmann::json::parse(capture(cli() + " compare --json --all-metrics --bouncy", &code));
    ASSERT_EQ(code, 0);
    EXPECT_EQ(j.at("stiffness").get<double>(), 0.2);
    EXPECT_EQ(j.at("frames").get<int>(), 600);
    ASSERT_EQ(j.at("variants").size(), 6u);
    EXPECT_EQ(j.at("variants")[2].at("metric").get<std::string>(), "octagonal");
}

TEST(CompareCli, TablePrintsOneRowPerVariant) {
    int code = 0;
    const std::string out = capture(cli() + " compare", &code);
    ASSERT_EQ(code, 0);
    for (const char* row : {"magnitude  free", "manhattan  free", "magnitude  locked", "manhattan  locked"})
        EXPECT_NE(out.find(row), std::string::npos) << row << "\n" << out;
}

TEST(CompareCli, BadInputIsOneLineAndExitCode2) {
    for (const char* args : {"--frames -5", "--stiffness 1.5", "--stiffness -0.1", "--stiffness 0.5 --bouncy",
                             "--png /nonexistent-umirope-dir/x.png", "--frames many"}) {
        int code = 0;
        const std::string out = capture(cli() + " compare " + args + " 2>&1", &code);
        EXPECT_EQ(code, 2) << args << ": " << out;
        EXPECT_EQ(out.rfind("umirope: ", 0), 0u) << args << ": " << out;
    }
}
