// umirope-demo: the scenes in a window. 60 Hz fixed step (an accumulator of real time, so the
// simulation runs at the same speed whatever the display's refresh rate), the 256 × 224 screen
// scaled by whole pixels to fit the window. With --frames N it runs a scripted session instead
// (one step per frame, no clock), for tests under Xvfb; --screenshot saves the last frame.
#include <SDL.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "umirope_render/canvas.hpp"
#include "umirope_render/png.hpp"
#include "umirope_render/scenes.hpp"
#if UMIROPE_DEMO_GAME
#include "umirope_game/game.hpp"
#include "umirope_game/level.hpp"
#include "umirope_render/game_view.hpp"
#endif

namespace {

using namespace umirope;
using namespace umirope::render;

std::string defaultLevel() {
#if UMIROPE_DEMO_GAME
    return defaultLevelPath();
#else
    return "none (this build has no game scene)";
#endif
}

struct Options {
    int scene = 1;
    int frames = -1;        // -1: interactive
    std::string input;      // script file
    std::string screenshot; // PNG of the last frame (and .json beside it)
    int scale = 3;          // initial window scale
    std::string level;      // the game scene's level
};

int usage(const char* why) {
    if (why) std::fprintf(stderr, "umirope-demo: %s\n", why);
    std::fprintf(
        stderr,
        "usage: umirope-demo [--scene N] [--scale K] [--level FILE] [--frames N --input FILE] [--screenshot FILE]\n"
        "  --scene N        start on scene N: 1 compare, 2 wrap, 3 game, 4 three ropes (default 1)\n"
        "  --scale K        initial window size: K x (256x224), a whole number from 1 to 8 (default 3)\n"
        "  --level FILE     the game scene's level, Tiled .tmj or ASCII .txt (default %s)\n"
        "  --frames N       run N frames of a scripted session and exit (no clock), 0 to 10000000\n"
        "                   (default: play until the window is closed)\n"
        "  --input FILE     the script, one event a line (default none):\n"
        "                     FRAME key NAME        press key NAME (r, 1, f1, left, j, ...)\n"
        "                     FRAME keyup NAME      release it (the game's buttons are held until then)\n"
        "                     FRAME mousedown X Y   (also mouseup, mousemove) at screen px X, Y\n"
        "  --screenshot F   save the last frame shown to F (PNG) and its ropes to F.json, in world px\n"
        "                   with the view that maps them to the screen (default none)\n"
        "keys: 1-4 scenes, F1 help, ESC quit, and each scene's own (F1 lists them; the game's are the\n"
        "README's key table)\n",
        defaultLevel().c_str());
    return 2;
}

// "--scale: must be a whole number from 1 to 8, got '9'": the shape of the umirope command's
// complaints about a value.
int badValue(const std::string& option, const std::string& what, const char* got) {
    std::fprintf(stderr, "umirope-demo: %s: must be %s, got '%s'\n", option.c_str(), what.c_str(), got ? got : "");
    return 2;
}

bool parseInt(const char* s, int lo, int hi, int& out) {
    char* end = nullptr;
    const long v = std::strtol(s, &end, 10);
    if (!end || *end != '\0' || end == s || v < lo || v > hi) return false;
    out = static_cast<int>(v);
    return true;
}

// Where the screen lands in the window: the largest whole scale that fits, centred.
struct Viewport {
    int x = 0, y = 0, scale = 1;
};

Viewport fit(int w, int h) {
    Viewport v;
    v.scale = std::max(1, std::min(w / kScreenWidth, h / kScreenHeight));
    v.x = (w - kScreenWidth * v.scale) / 2;
    v.y = (h - kScreenHeight * v.scale) / 2;
    return v;
}

std::string keyName(SDL_Keycode k) {
    std::string n = SDL_GetKeyName(k);
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (n == "keypad 1" || n == "keypad 2" || n == "keypad 3" || n == "keypad 4") n = n.substr(7);
    return n;
}

bool hasEnv(const char* name) {
    const char* v = std::getenv(name);
    return v && *v;
}

bool noDisplay(const std::string& why) {
    std::fprintf(stderr,
                 "umirope-demo: no display to open a window on (%s). "
                 "Without a display, 'make demo' draws every scene as pictures in out/, and 'umirope render' "
                 "and 'umirope play --gif' draw them one at a time.\n",
                 why.c_str());
    return false;
}

class Window {
public:
    bool open(int scale) {
        // With no display SDL falls back to its "offscreen" driver and the demo would run
        // unseen until killed (and probing Wayland prints "XDG_RUNTIME_DIR is invalid"). So
        // without DISPLAY or WAYLAND_DISPLAY only the console (KMSDRM) is tried, and a window
        // nobody can see is refused. SDL_VIDEODRIVER, when set, is obeyed as it is.
        const bool forced = hasEnv("SDL_VIDEODRIVER");
        const bool display = hasEnv("DISPLAY") || hasEnv("WAYLAND_DISPLAY");
        if (!forced && !display) SDL_SetHint(SDL_HINT_VIDEODRIVER, "KMSDRM");
        if (SDL_Init(SDL_INIT_VIDEO) != 0) {
            if (!forced && !display)
                return noDisplay(std::string("DISPLAY and WAYLAND_DISPLAY are not set, and no console display: ") +
                                 SDL_GetError());
            std::fprintf(stderr, "umirope-demo: cannot start SDL video: %s\n", SDL_GetError());
            return false;
        }
        const std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
        if (!forced && (driver == "offscreen" || driver == "dummy"))
            return noDisplay(std::string(display ? "the display named in DISPLAY or WAYLAND_DISPLAY did not open"
                                                 : "DISPLAY and WAYLAND_DISPLAY are not set") +
                             "; SDL found only its '" + driver + "' driver");
        window_ = SDL_CreateWindow("umirope-demo", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, kScreenWidth * scale,
                                   kScreenHeight * scale, SDL_WINDOW_RESIZABLE);
        if (!window_) {
            std::fprintf(stderr, "umirope-demo: cannot open a window: %s\n", SDL_GetError());
            return false;
        }
        renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_PRESENTVSYNC);
        if (!renderer_) renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_SOFTWARE);
        if (!renderer_) {
            std::fprintf(stderr, "umirope-demo: cannot make a renderer: %s\n", SDL_GetError());
            return false;
        }
        texture_ = SDL_CreateTexture(renderer_, SDL_PIXELFORMAT_RGBA32, SDL_TEXTUREACCESS_STREAMING, kScreenWidth,
                                     kScreenHeight);
        if (!texture_) {
            std::fprintf(stderr, "umirope-demo: cannot make a texture: %s\n", SDL_GetError());
            return false;
        }
        return true;
    }
    ~Window() {
        if (texture_) SDL_DestroyTexture(texture_);
        if (renderer_) SDL_DestroyRenderer(renderer_);
        if (window_) SDL_DestroyWindow(window_);
        SDL_Quit();
    }

    Viewport viewport() const {
        int w = 0, h = 0;
        SDL_GetRendererOutputSize(renderer_, &w, &h);
        return fit(w, h);
    }

    // Window coordinates of the pointer to logical screen px.
    Vec2<float> toScreen(int x, int y) const {
        int ww = 0, wh = 0, ow = 0, oh = 0;
        SDL_GetWindowSize(window_, &ww, &wh);
        SDL_GetRendererOutputSize(renderer_, &ow, &oh);
        const float sx = ww > 0 ? static_cast<float>(ow) / static_cast<float>(ww) : 1.0f;
        const float sy = wh > 0 ? static_cast<float>(oh) / static_cast<float>(wh) : 1.0f;
        const Viewport v = viewport();
        return {(static_cast<float>(x) * sx - static_cast<float>(v.x)) / static_cast<float>(v.scale),
                (static_cast<float>(y) * sy - static_cast<float>(v.y)) / static_cast<float>(v.scale)};
    }

    void present(const Canvas& canvas) {
        const SDL_Surface* s = canvas.surface();
        SDL_UpdateTexture(texture_, nullptr, s->pixels, s->pitch);
        SDL_SetRenderDrawColor(renderer_, 0, 0, 0, 255);
        SDL_RenderClear(renderer_);
        const Viewport v = viewport();
        const SDL_Rect dst{v.x, v.y, kScreenWidth * v.scale, kScreenHeight * v.scale};
        SDL_RenderCopy(renderer_, texture_, nullptr, &dst);
    }

    void flip() { SDL_RenderPresent(renderer_); }

    // Reads the whole window back (what was drawn, before flip()) and writes it as a PNG, with
    // the ropes and the viewport in a JSON file beside it.
    bool screenshot(const std::string& path, const Scene& scene) {
        int w = 0, h = 0;
        SDL_GetRendererOutputSize(renderer_, &w, &h);
        SDL_Surface* shot = SDL_CreateRGBSurfaceWithFormat(0, w, h, 32, SDL_PIXELFORMAT_RGBA32);
        if (!shot) return false;
        bool ok = SDL_RenderReadPixels(renderer_, nullptr, SDL_PIXELFORMAT_RGBA32, shot->pixels, shot->pitch) == 0;
        if (!ok) std::fprintf(stderr, "umirope-demo: cannot read the window back: %s\n", SDL_GetError());
        if (ok) {
            if (auto err = writePng(shot, path); !err) {
                std::fprintf(stderr, "umirope-demo: %s\n", err.error().message.c_str());
                ok = false;
            }
        }
        SDL_FreeSurface(shot);
        if (!ok) return false;
        const Viewport v = viewport();
        // traceJson gives text (render's headers do not need nlohmann); read back, its numbers
        // are the same doubles, so they print the same.
        const nlohmann::ordered_json sidecar{{"window", {{"width", w}, {"height", h}}},
                                             {"viewport", {{"x", v.x}, {"y", v.y}, {"scale", v.scale}}},
                                             {"trace", nlohmann::ordered_json::parse(traceJson(scene))}};
        const std::string json = sidecar.dump() + "\n";
        const std::string jsonPath = path + ".json";
        std::FILE* f = std::fopen(jsonPath.c_str(), "wb");
        if (!f) {
            std::fprintf(stderr, "umirope-demo: %s: cannot open for writing\n", jsonPath.c_str());
            return false;
        }
        const bool written = std::fwrite(json.data(), 1, json.size(), f) == json.size();
        if (std::fclose(f) != 0 || !written) {
            std::fprintf(stderr, "umirope-demo: %s: write failed\n", jsonPath.c_str());
            return false;
        }
        std::printf("wrote %s (%dx%d, scale %d) and %s\n", path.c_str(), w, h, v.scale, jsonPath.c_str());
        return true;
    }

private:
    SDL_Window* window_ = nullptr;
    SDL_Renderer* renderer_ = nullptr;
    SDL_Texture* texture_ = nullptr;
};

// Turns SDL's events into scene events; returns false when the window was closed.
bool pump(const Window& window, Session& session, bool scripted) {
    SDL_Event e;
    bool open = true;
    while (SDL_PollEvent(&e)) {
        if (e.type == SDL_QUIT) open = false;
        if (scripted) continue; // a scripted session takes input only from its script
        SceneEvent se;
        switch (e.type) {
        case SDL_KEYDOWN:
            if (e.key.repeat && keyName(e.key.keysym.sym) != "up" && keyName(e.key.keysym.sym) != "down") break;
            se.type = SceneEvent::Type::Key;
            se.key = keyName(e.key.keysym.sym);
            session.handle(se);
            break;
        case SDL_KEYUP:
            se.type = SceneEvent::Type::KeyUp;
            se.key = keyName(e.key.keysym.sym);
            session.handle(se);
            break;
        case SDL_MOUSEBUTTONDOWN:
        case SDL_MOUSEBUTTONUP:
            if (e.button.button != SDL_BUTTON_LEFT) break;
            se.type = e.type == SDL_MOUSEBUTTONDOWN ? SceneEvent::Type::MouseDown : SceneEvent::Type::MouseUp;
            se.at = window.toScreen(e.button.x, e.button.y);
            session.handle(se);
            break;
        case SDL_MOUSEMOTION:
            se.type = SceneEvent::Type::MouseMove;
            se.at = window.toScreen(e.motion.x, e.motion.y);
            session.handle(se);
            break;
        default:
            break;
        }
    }
    return open;
}

// parseArgs' and loadInputs' "no exit yet": every other value is the exit code.
constexpr int kGoOn = -1;

// Reads the command line into o: kGoOn, or 0 after --help, 2 for a bad argument (said on stderr).
int parseArgs(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (a == "--help" || a == "-h") {
            usage(nullptr);
            return 0;
        } else if (a == "--scene") {
            const char* v = value();
            const auto n = v ? parseSceneName(v) : std::nullopt;
            if (!n) return badValue(a, "one of 1, 2, 3, 4, compare, wrap, game or three", v);
            o.scene = *n;
        } else if (a == "--frames") {
            const char* v = value();
            if (!v || !parseInt(v, 0, 10000000, o.frames)) return badValue(a, "a whole number from 0 to 10000000", v);
        } else if (a == "--scale") {
            const char* v = value();
            if (!v || !parseInt(v, 1, 8, o.scale)) return badValue(a, "a whole number from 1 to 8", v);
        } else if (a == "--input") {
            const char* v = value();
            if (!v) return usage("--input needs a file");
            o.input = v;
        } else if (a == "--level") {
            const char* v = value();
            if (!v) return usage("--level needs a file");
            o.level = v;
        } else if (a == "--screenshot") {
            const char* v = value();
            if (!v) return usage("--screenshot needs a file");
            o.screenshot = v;
        } else {
            return usage(("unknown argument '" + a + "'").c_str());
        }
    }
    if (!o.input.empty() && o.frames < 0) return usage("--input needs --frames N (the length of the session)");
    return kGoOn;
}

// Loads the script and the game's level before any window opens, so that bad input is said on
// stderr: kGoOn, or 2.
int loadInputs(const Options& o, std::vector<ScriptEvent>& script) {
    if (!o.input.empty()) {
        auto loaded = loadScript(o.input);
        if (!loaded) {
            std::fprintf(stderr, "umirope-demo: %s\n", loaded.error().message.c_str());
            return 2;
        }
        script = std::move(loaded).value();
    }
#if UMIROPE_DEMO_GAME
    const std::string level = o.level.empty() ? defaultLevelPath() : o.level;
    auto loaded = game::loadLevel(level);
    if (!loaded) {
        std::fprintf(stderr, "umirope-demo: %s\n", loaded.error().message.c_str());
        return 2;
    }
    if (auto made = game::Game::create(std::move(loaded).value()); !made) {
        std::fprintf(stderr, "umirope-demo: %s: %s\n", level.c_str(), made.error().message.c_str());
        return 2;
    }
    useGameScene(level);
#else
    if (!o.level.empty()) return usage("--level: this build has no game scene (no umirope_game)");
#endif
    return kGoOn;
}

// Scripted: exactly one step per frame, as fast as it goes; the result does not depend on the
// clock.
int runScripted(const Options& o, const std::vector<ScriptEvent>& script, Window& window, Session& session,
                Canvas& canvas) {
    std::size_t next = 0;
    for (int f = 0; f < o.frames; ++f) {
        if (!pump(window, session, true)) break;
        while (next < script.size() && script[next].frame <= f) session.handle(script[next++].event);
        if (session.quitRequested()) break;
        session.step();
        session.draw(canvas);
        window.present(canvas);
        if (f + 1 < o.frames) window.flip();
    }
    session.draw(canvas);
    window.present(canvas);
    if (!o.screenshot.empty() && !window.screenshot(o.screenshot, session.scene())) return 1;
    window.flip();
    return 0;
}

// Interactive: real time is cut into fixed 1/60 s steps.
int runInteractive(const Options& o, Window& window, Session& session, Canvas& canvas) {
    const double frequency = static_cast<double>(SDL_GetPerformanceFrequency());
    const double step = 1.0 / 60.0;
    double accumulator = 0.0;
    Uint64 last = SDL_GetPerformanceCounter();
    while (!session.quitRequested()) {
        if (!pump(window, session, false)) break;
        const Uint64 now = SDL_GetPerformanceCounter();
        accumulator += static_cast<double>(now - last) / frequency;
        last = now;
        // After a stall (a dragged window, a breakpoint) drop the backlog rather than race.
        if (accumulator > 0.25) accumulator = 0.25;
        while (accumulator >= step) {
            session.step();
            accumulator -= step;
        }
        session.draw(canvas);
        window.present(canvas);
        window.flip();
        SDL_Delay(1); // without vsync, do not spin a core
    }
    if (!o.screenshot.empty()) {
        session.draw(canvas);
        window.present(canvas);
        if (!window.screenshot(o.screenshot, session.scene())) return 1;
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    Options o;
    if (const int code = parseArgs(argc, argv, o); code != kGoOn) return code;
    std::vector<ScriptEvent> script;
    if (const int code = loadInputs(o, script); code != kGoOn) return code;

    Window window;
    if (!window.open(o.scale)) return 1;
    Session session(o.scene);
    Canvas canvas(kScreenWidth, kScreenHeight);
    if (!canvas.valid()) {
        std::fprintf(stderr, "umirope-demo: cannot make the canvas: %s\n", SDL_GetError());
        return 1;
    }
    return o.frames >= 0 ? runScripted(o, script, window, session, canvas) : runInteractive(o, window, session, canvas);
}
