// The demo window under a virtual X server: for each scene, umirope-demo runs a scripted
// session and exits 0, and its screenshot (read back from the window) shows rope pixels where
// the simulation, recomputed here headless from the same script, says the ropes are, and no
// rope pixels anywhere else. And without any display: it says so and exits 1; a bad --level
// or value is bad input (exit 2) named on stderr.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <stb/stb_image.h>

#include "umirope_game/input.hpp"
#include "umirope_render/game_view.hpp"
#include "umirope_render/scene.hpp"
#include "umirope_render/scenes.hpp"

extern char** environ;

using namespace umirope;
using namespace umirope::render;

namespace {

std::string findOnPath(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::stringstream ss(path ? path : "/usr/bin:/bin");
    std::string dir;
    while (std::getline(ss, dir, ':')) {
        const std::string full = (dir.empty() ? "." : dir) + "/" + name;
        if (::access(full.c_str(), X_OK) == 0) return full;
    }
    return {};
}

// Spawns argv with extra environment entries; returns the pid or -1.
pid_t spawn(const std::vector<std::string>& args, const std::vector<std::string>& extraEnv,
            posix_spawn_file_actions_t* actions = nullptr) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::vector<std::string> envStore(extraEnv);
    for (char** e = environ; *e; ++e) {
        const std::string entry = *e;
        bool overridden = false;
        for (const auto& x : extraEnv)
            if (entry.compare(0, x.find('=') + 1, x, 0, x.find('=') + 1) == 0) overridden = true;
        if (!overridden) envStore.push_back(entry);
    }
    std::vector<char*> envp;
    for (auto& e : envStore) envp.push_back(e.data());
    envp.push_back(nullptr);
    pid_t pid = -1;
    if (posix_spawn(&pid, args[0].c_str(), actions, nullptr, argv.data(), envp.data()) != 0) return -1;
    return pid;
}

// Waits for pid up to timeout; kills it when it overruns. Returns the exit code, or −1 for a
// signal or a timeout.
int waitFor(pid_t pid, std::chrono::seconds timeout, bool* timedOut) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    *timedOut = false;
    for (;;) {
        int status = 0;
        const pid_t r = ::waitpid(pid, &status, WNOHANG);
        if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        if (r < 0) return -1;
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            *timedOut = true;
            return -1;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

// An Xvfb of our own on a display it picks itself (-displayfd), killed when this goes away.
class VirtualDisplay {
public:
    explicit VirtualDisplay(const std::string& xvfb) {
        int fds[2];
        if (::pipe(fds) != 0) return;
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addclose(&actions, fds[0]);
        pid_ = spawn({xvfb, "-displayfd", std::to_string(fds[1]), "-screen", "0", "1024x768x24", "-nolisten", "tcp"},
                     {}, &actions);
        posix_spawn_file_actions_destroy(&actions);
        ::close(fds[1]);
        // Xvfb writes its display number once it accepts connections.
        std::string got;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
        while (pid_ > 0 && got.find('\n') == std::string::npos && std::chrono::steady_clock::now() < deadline) {
            pollfd p{fds[0], POLLIN, 0};
            if (::poll(&p, 1, 200) > 0) {
                char buf[32];
                const ssize_t n = ::read(fds[0], buf, sizeof buf);
                if (n <= 0) break;
                got.append(buf, static_cast<std::size_t>(n));
            }
        }
        ::close(fds[0]);
        const std::size_t end = got.find('\n');
        if (end != std::string::npos) {
            display_ = got.substr(0, end);
            display_.insert(display_.begin(), ':');
        }
    }
    ~VirtualDisplay() {
        if (pid_ > 0) {
            ::kill(pid_, SIGTERM);
            bool timedOut = false;
            waitFor(pid_, std::chrono::seconds(10), &timedOut);
        }
    }
    const std::string& display() const { return display_; }

private:
    pid_t pid_ = -1;
    std::string display_;
};

struct Picture {
    int w = 0, h = 0;
    std::vector<std::uint8_t> rgba;
    Color at(int x, int y) const {
        if (x < 0 || y < 0 || x >= w || y >= h) return {0, 0, 0, 0};
        const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * w + x) * 4];
        return {p[0], p[1], p[2], p[3]};
    }
};

Picture loadPng(const std::string& path) {
    Picture img;
    int comp = 0;
    stbi_uc* px = stbi_load(path.c_str(), &img.w, &img.h, &comp, 4);
    if (!px) return img;
    img.rgba.assign(px, px + static_cast<std::size_t>(img.w) * img.h * 4);
    stbi_image_free(px);
    return img;
}

bool sameRgb(Color a, Color b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

// The ropes' colours: the scenes' rope style, and the game's fishing line.
bool isRopeColour(Color c) {
    const RopeStyle s;
    return sameRgb(c, s.rope) || sameRgb(c, s.asleep) || sameRgb(c, gameLook::kLine);
}

// Distance from p to the segment a–b, px.
float segmentDistance(Vec2<float> p, Vec2<float> a, Vec2<float> b) {
    const Vec2<float> d = b - a;
    const float len2 = dot(d, d);
    float t = len2 > 0.0f ? dot(p - a, d) / len2 : 0.0f;
    t = std::fmax(0.0f, std::fmin(1.0f, t));
    const Vec2<float> q = a + d * t - p;
    return std::sqrt(dot(q, q));
}

struct SceneRun {
    int scene;
    int frames;
    std::string script;
};

// Runs the demo on the virtual display for one scripted session, with a screenshot at `shot`.
void runDemoWindow(const std::string& demo, const VirtualDisplay& x, const SceneRun& run, const std::string& scriptPath,
                   const std::string& shot) {
    std::ofstream(scriptPath) << run.script;
    const pid_t pid = spawn({demo, "--scene", std::to_string(run.scene), "--frames", std::to_string(run.frames),
                             "--input", scriptPath, "--screenshot", shot, "--scale", "2"},
                            {"DISPLAY=" + x.display(), "SDL_VIDEODRIVER=x11", "SDL_AUDIODRIVER=dummy",
                             // Under `make sanitize`: ASan and UBSan stay on, but not the leak
                             // check, because libdbus and the X libraries SDL opens and unloads
                             // at exit leak a few blocks LSan can only show as "<unknown
                             // module>", so they cannot be suppressed by name. The drawing code
                             // is leak-checked in the headless render tests.
                             "LSAN_OPTIONS=detect_leaks=0"});
    ASSERT_GT(pid, 0);
    bool timedOut = false;
    const int code = waitFor(pid, std::chrono::seconds(120), &timedOut);
    ASSERT_FALSE(timedOut) << "umirope-demo did not finish in 120 s";
    ASSERT_EQ(code, 0);
}

// The same session recomputed here, headless, from the same script (scene 3 is the playable
// game, as in the window: both come from umirope_render_game); its session goes to `session`.
void replayHeadless(const SceneRun& run, std::optional<Session>& session) {
    auto script = parseScript(run.script);
    ASSERT_TRUE(script.ok()) << script.error().message;
    session.emplace(run.scene);
    std::size_t next = 0;
    for (int f = 0; f < run.frames; ++f) {
        while (next < script.value().size() && script.value()[next].frame <= f)
            session->handle(script.value()[next++].event);
        session->step();
    }
}

// The sidecar gives the ropes in world px and the view that put them on the screen: the same as
// the headless session's.
void expectSidecarTraces(const nlohmann::json& j, const SceneRun& run, const Session& session,
                         const std::vector<RopeTrace>& traces) {
    EXPECT_EQ(j["trace"]["scene"].get<int>(), run.scene);
    EXPECT_EQ(j["trace"]["frame"].get<std::uint64_t>(), session.scene().frame()); // since its last reset
    ASSERT_EQ(j["trace"]["ropes"].size(), traces.size());
    if (run.scene == 3) {
        EXPECT_EQ(traces.size(), 1u) << "the cast lure's line";
    }
    for (std::size_t r = 0; r < traces.size(); ++r) {
        const auto& rope = j["trace"]["ropes"][r];
        const auto& pts = rope["points"];
        ASSERT_EQ(pts.size(), traces[r].points.size()) << traces[r].name;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            EXPECT_NEAR(pts[i][0].get<float>(), traces[r].points[i].x, 1e-2f) << traces[r].name << " point " << i;
            EXPECT_NEAR(pts[i][1].get<float>(), traces[r].points[i].y, 1e-2f) << traces[r].name << " point " << i;
        }
        EXPECT_NEAR(rope["view"]["offset"][0].get<float>(), traces[r].view.offset.x, 1e-3f) << traces[r].name;
        EXPECT_NEAR(rope["view"]["offset"][1].get<float>(), traces[r].view.offset.y, 1e-3f) << traces[r].name;
        EXPECT_NEAR(rope["view"]["scale"].get<float>(), traces[r].view.scale, 1e-3f) << traces[r].name;
    }
}

// The window's view of the screen: its top-left at (vx, vy), k window px a screen px.
struct WindowView {
    int vx = 0, vy = 0, k = 1;
};

// Along every rope: sample the middle of its segments (away from the ends' and bends' discs);
// the window must show a rope colour within one screen px of each sample.
void expectRopesShown(const Picture& img, WindowView v, const std::vector<std::vector<Vec2<float>>>& onScreen) {
    auto windowPixel = [&](float sx, float sy, int dx, int dy) {
        return img.at(v.vx + (static_cast<int>(std::floor(sx)) + dx) * v.k + v.k / 2,
                      v.vy + (static_cast<int>(std::floor(sy)) + dy) * v.k + v.k / 2);
    };
    int samples = 0, hits = 0;
    for (const auto& t : onScreen) {
        for (std::size_t i = 0; i + 1 < t.size(); ++i) {
            const Vec2<float> a = t[i], b = t[i + 1];
            const float len = std::sqrt(dot(b - a, b - a));
            for (float s = 5.0f; s < len - 5.0f; s += 3.0f) {
                const Vec2<float> p = a + (b - a) * (s / len);
                if (p.y < 10.0f || p.y > static_cast<float>(kScreenHeight) - 12.0f) continue; // title, HUD
                ++samples;
                bool hit = false;
                for (int dy = -1; dy <= 1 && !hit; ++dy)
                    for (int dx = -1; dx <= 1 && !hit; ++dx) hit = isRopeColour(windowPixel(p.x, p.y, dx, dy));
                hits += hit ? 1 : 0;
            }
        }
    }
    if (!onScreen.empty()) {
        EXPECT_GT(samples, 10);
        // Labels drawn over a rope may hide a few samples; nearly all must show it.
        EXPECT_GE(hits, samples * 9 / 10) << hits << " of " << samples << " samples on a rope";
    }
}

// And no rope colour anywhere the simulation has no rope.
void expectNoStrayRope(const Picture& img, WindowView v, const std::vector<std::vector<Vec2<float>>>& onScreen) {
    int stray = 0;
    for (int y = 0; y < img.h; ++y)
        for (int x = 0; x < img.w; ++x) {
            if (!isRopeColour(img.at(x, y))) continue;
            const Vec2<float> p{(static_cast<float>(x - v.vx) + 0.5f) / static_cast<float>(v.k),
                                (static_cast<float>(y - v.vy) + 0.5f) / static_cast<float>(v.k)};
            float best = 1e9f;
            for (const auto& t : onScreen)
                for (std::size_t i = 0; i + 1 < t.size(); ++i)
                    best = std::fmin(best, segmentDistance(p, t[i], t[i + 1]));
            if (best > 2.0f) ++stray;
        }
    EXPECT_EQ(stray, 0) << "rope-coloured window pixels away from every simulated rope";
}

} // namespace

TEST(DemoWindow, ScriptedSessionsUnderXvfbShowTheRopesWhereTheSimulationHasThem) {
    const std::string xvfb = findOnPath("Xvfb");
    if (xvfb.empty()) GTEST_SKIP() << "Xvfb is not installed (Debian package xvfb); the window test needs it";
    const std::string demo = std::string(UMIROPE_BIN_DIR) + "/umirope-demo";
    ASSERT_EQ(::access(demo.c_str(), X_OK), 0) << demo << " was not built";

    useGameScene(defaultLevelPath()); // scene 3 as the window has it
    VirtualDisplay x(xvfb);
    ASSERT_FALSE(x.display().empty()) << "Xvfb did not report a display within 30 s";

    char dirTemplate[] = "/tmp/umirope-xvfb-XXXXXX";
    ASSERT_NE(::mkdtemp(dirTemplate), nullptr);
    const std::string dir = dirTemplate;

    const std::vector<SceneRun> runs = {
        {1, 90, "20 key b\n40 key m\n"}, // bouncy, then the Octagonal column
        {2, 150,
         "5 mousedown 160 60\n20 mousemove 120 120\n45 mousemove 40 140\n"
         "70 mousemove 30 60\n95 mousemove 60 40\n110 mouseup 60 40\n"}, // drag B round the cave
        {3, 30, "2 key f1\n4 key f1\n5 key up\n6 key c\n"},              // help on and off; cast the lure up
        {4, 100, "60 key space\n"},                                      // swing again
    };
    for (const SceneRun& run : runs) {
        SCOPED_TRACE("scene " + std::to_string(run.scene));
        const std::string scriptPath = dir + "/scene" + std::to_string(run.scene) + ".txt";
        const std::string shot = dir + "/scene" + std::to_string(run.scene) + ".png";
        runDemoWindow(demo, x, run, scriptPath, shot);
        if (HasFatalFailure()) return;

        // The window's pixels and what the demo says about them.
        const Picture img = loadPng(shot);
        ASSERT_GT(img.w, 0) << "no readable screenshot at " << shot;
        std::ifstream jf(shot + ".json");
        ASSERT_TRUE(jf.good()) << "no sidecar " << shot << ".json";
        const nlohmann::json j = nlohmann::json::parse(jf);
        const WindowView view{j["viewport"]["x"], j["viewport"]["y"], j["viewport"]["scale"]};
        EXPECT_EQ(img.w, j["window"]["width"].get<int>());
        EXPECT_EQ(view.k, 2);

        std::optional<Session> session;
        replayHeadless(run, session);
        if (HasFatalFailure()) return;
        const std::vector<RopeTrace> traces = session->scene().ropeTraces();
        expectSidecarTraces(j, run, *session, traces);
        if (HasFatalFailure()) return;
        std::vector<std::vector<Vec2<float>>> onScreen;
        for (const auto& t : traces) onScreen.push_back(t.screenPoints());
        expectRopesShown(img, view, onScreen);
        expectNoStrayRope(img, view, onScreen);
        std::remove(scriptPath.c_str());
        std::remove(shot.c_str());
        std::remove((shot + ".json").c_str());
    }
    ::rmdir(dir.c_str());
}

namespace {

// Runs umirope-demo with args and the environment changed as given ("NAME=value" sets, "-NAME"
// unsets); returns its exit code and stderr, killing it after timeout.
struct DemoRun {
    int code = -1;
    bool timedOut = false;
    double seconds = 0;
    std::string err;
};

DemoRun runDemo(const std::vector<std::string>& args, const std::vector<std::string>& env,
                std::chrono::seconds timeout = std::chrono::seconds(20)) {
    DemoRun r;
    const std::string demo = std::string(UMIROPE_BIN_DIR) + "/umirope-demo";
    char errTemplate[] = "/tmp/umirope-demo-err-XXXXXX";
    const int errFd = ::mkstemp(errTemplate);
    if (errFd < 0) return r;
    std::vector<std::string> argv{demo};
    argv.insert(argv.end(), args.begin(), args.end());
    // The environment: ours, less the unset names, plus the set ones.
    std::vector<std::string> store;
    for (char** e = environ; *e; ++e) {
        const std::string entry = *e;
        bool drop = false;
        for (const auto& x : env) {
            const std::string name = x[0] == '-' ? x.substr(1) : x.substr(0, x.find('='));
            if (entry.compare(0, name.size() + 1, name + "=") == 0) drop = true;
        }
        if (!drop) store.push_back(entry);
    }
    for (const auto& x : env)
        if (x[0] != '-') store.push_back(x);
    std::vector<char*> envp, av;
    for (auto& e : store) envp.push_back(e.data());
    envp.push_back(nullptr);
    for (auto& a : argv) av.push_back(a.data());
    av.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, errFd, 2);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    pid_t pid = -1;
    const auto start = std::chrono::steady_clock::now();
    const int spawned = posix_spawn(&pid, demo.c_str(), &actions, nullptr, av.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    ::close(errFd);
    if (spawned == 0) {
        r.code = waitFor(pid, timeout, &r.timedOut);
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    std::ifstream in(errTemplate);
    std::stringstream ss;
    ss << in.rdbuf();
    r.err = ss.str();
    std::remove(errTemplate);
    return r;
}

} // namespace

TEST(DemoWindow, WithNoDisplayItSaysSoOnStderrAndExits1) {
    if (::access("/dev/dri", F_OK) == 0)
        GTEST_SKIP() << "this machine has a console display (/dev/dri): the demo may rightly open there";
    const DemoRun r = runDemo({}, {"-DISPLAY", "-WAYLAND_DISPLAY", "-SDL_VIDEODRIVER", "LSAN_OPTIONS=detect_leaks=0"},
                              std::chrono::seconds(10));
    ASSERT_FALSE(r.timedOut) << "umirope-demo ran on for 10 s with no display";
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_LT(r.seconds, 10.0);
    EXPECT_EQ(r.err.rfind("umirope-demo: no display to open a window on (DISPLAY and WAYLAND_DISPLAY are not set", 0),
              0u)
        << r.err;
    EXPECT_NE(r.err.find("make demo"), std::string::npos) << "it says what to do instead: " << r.err;
    EXPECT_EQ(r.err.find("XDG_RUNTIME_DIR"), std::string::npos) << r.err;
    std::printf("[ no display ] exit %d after %.2f s\n", r.code, r.seconds);
}

TEST(DemoWindow, ABadLevelIsNamedOnStderrWithExitCode2BeforeAnyWindow) {
    // No display is needed: the level is loaded before the window is opened.
    const DemoRun missing = runDemo({"--level", "/nonexistent/umirope/level.tmj"}, {"-DISPLAY", "-WAYLAND_DISPLAY"});
    EXPECT_EQ(missing.code, 2);
    EXPECT_EQ(missing.err.rfind("umirope-demo: /nonexistent/umirope/level.tmj", 0), 0u) << missing.err;
    EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;

    char path[] = "/tmp/umirope-demo-level-XXXXXX";
    const int fd = ::mkstemp(path);
    ASSERT_GE(fd, 0);
    const std::string bad = "####\n#S?#\n####\n";
    ASSERT_EQ(::write(fd, bad.data(), bad.size()), static_cast<ssize_t>(bad.size()));
    ::close(fd);
    const DemoRun malformed = runDemo({"--level", path}, {"-DISPLAY", "-WAYLAND_DISPLAY"});
    std::remove(path);
    EXPECT_EQ(malformed.code, 2);
    EXPECT_EQ(malformed.err.rfind("umirope-demo: " + std::string(path) + ":2:3: ", 0), 0u) << malformed.err;
}

TEST(DemoWindow, HelpDocumentsEveryScriptEventAndBadValuesHaveOneShape) {
    const DemoRun help = runDemo({"--help"}, {});
    EXPECT_EQ(help.code, 0);
    for (const char* word : {"FRAME key NAME", "FRAME keyup NAME", "mousedown", "mouseup", "mousemove", "(default 3)",
                             "(default 1)", "world px"})
        EXPECT_NE(help.err.find(word), std::string::npos) << word << " in\n" << help.err;
    const DemoRun scale = runDemo({"--scale", "9"}, {});
    EXPECT_EQ(scale.code, 2);
    EXPECT_EQ(scale.err.substr(0, scale.err.find('\n') + 1),
              "umirope-demo: --scale: must be a whole number from 1 to 8, got '9'\n");
    const DemoRun frames = runDemo({"--frames", "-1"}, {});
    EXPECT_EQ(frames.code, 2);
    EXPECT_EQ(frames.err.substr(0, frames.err.find('\n') + 1),
              "umirope-demo: --frames: must be a whole number from 0 to 10000000, got '-1'\n");
}

TEST(DemoWindow, TheGameScenesKeyHelpIsTheKeyTable) {
    const std::string help = gameKeyHelp();
    for (const auto& b : game::kButtons) {
        EXPECT_NE(help.find(std::string(b.keyLabel) + " "), std::string::npos) << b.keyLabel;
        EXPECT_NE(help.find(std::string(b.what)), std::string::npos) << b.what;
    }
    // And the scene takes those keys: J jumps, C casts, X lets go (as in replay files).
    useGameScene(defaultLevelPath());
    Session s(3);
    for (int f = 0; f < 20; ++f) s.step(); // land on the floor
    SceneEvent c;
    c.key = "c";
    s.handle(c);
    s.step();
    const auto traces = s.scene().ropeTraces();
    ASSERT_EQ(traces.size(), 1u) << "C cast the lure";
}
