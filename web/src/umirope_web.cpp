// The C API that the page (web/site/page.js, play.js) calls: the demo's scenes (render/'s
// Session, with render/game's playable game as scene 3) stepped and drawn into render/'s RGBA
// canvas, and `umirope play` for play.html. Strings cross as UTF-8 C strings; a returned string
// stays valid until the next call that returns one.
//
// Sections: the session (umi_start, umi_key, umi_pointer, umi_step, umi_run, umi_draw, queries) ·
// levels (umi_use_level) · replays (umi_play).
#include <emscripten/emscripten.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "play_text.hpp"
#include "touch_buttons.hpp"
#include "umirope_render/canvas.hpp"
#include "umirope_render/game_view.hpp"
#include "umirope_render/scenes.hpp"

#include <SDL.h> // web/sdl_shim: the canvas's pixels

namespace {

using namespace umirope;
using namespace umirope::render;

struct App {
    Session session;
    Canvas canvas{kScreenWidth, kScreenHeight};
    explicit App(int scene) : session(scene) {}
};

std::unique_ptr<App> gApp;
std::string gText; // the last string returned

const char* keep(std::string s) {
    gText = std::move(s);
    return gText.c_str();
}

} // namespace

extern "C" {

/// Starts (or restarts) the demo on scene 1 to 4 (1 the 2×2 experiment, 2 the wrap
/// playground, 3 the game, 4 three ropes) with the help hidden. Returns the scene shown.
EMSCRIPTEN_KEEPALIVE int umi_start(int scene) {
    gApp = std::make_unique<App>(scene);
    return gApp->session.scene().number();
}

/// A key went down (down != 0) or up. name as the desktop demo names keys: "a".."z", "0".."9",
/// "f1", "escape", "space", "up", "down", "left", "right". 1-4 switch scene, F1 toggles the help.
EMSCRIPTEN_KEEPALIVE void umi_key(const char* name, int down) {
    if (!gApp || !name) return;
    SceneEvent e;
    e.type = down ? SceneEvent::Type::Key : SceneEvent::Type::KeyUp;
    e.key = name;
    gApp->session.handle(e);
}

/// The pointer (mouse, pen or finger): kind 0 down, 1 up, 2 move, at logical screen px (0..256,
/// 0..224; outside is allowed while dragging).
EMSCRIPTEN_KEEPALIVE void umi_pointer(int kind, float x, float y) {
    if (!gApp) return;
    SceneEvent e;
    e.type = kind == 0   ? SceneEvent::Type::MouseDown
             : kind == 1 ? SceneEvent::Type::MouseUp
                         : SceneEvent::Type::MouseMove;
    e.at = {x, y};
    gApp->session.handle(e);
}

/// Advances the scene by frames fixed 1/60 s steps.
EMSCRIPTEN_KEEPALIVE void umi_step(int frames) {
    if (!gApp) return;
    for (int i = 0; i < frames; ++i) gApp->session.step();
}

/// Runs frames steps of a scripted session (render::parseScript's format: "FRAME key NAME",
/// "FRAME mousedown X Y", ...), each event delivered just before its frame is stepped, as
/// `umirope render --input` does. Returns "" or the script's error (nothing is stepped then).
EMSCRIPTEN_KEEPALIVE const char* umi_run(const char* script, int frames) {
    if (!gApp) return keep("umi_start has not been called");
    auto events = parseScript(script ? script : "", "script");
    if (!events) return keep(events.error().message);
    const std::vector<ScriptEvent>& run = events.value();
    std::size_t next = 0;
    for (int f = 0; f < frames; ++f) {
        while (next < run.size() && run[next].frame <= f) gApp->session.handle(run[next++].event);
        gApp->session.step();
    }
    return keep("");
}

/// Draws the scene (and the help when shown) and returns its pixels: umi_width() × umi_height()
/// RGBA bytes, rows umi_width() × 4 bytes apart, red first; null before umi_start.
EMSCRIPTEN_KEEPALIVE const std::uint8_t* umi_draw() {
    if (!gApp || !gApp->canvas.valid()) return nullptr;
    gApp->session.draw(gApp->canvas);
    return static_cast<const std::uint8_t*>(gApp->canvas.surface()->pixels);
}

EMSCRIPTEN_KEEPALIVE int umi_width() { return kScreenWidth; }   ///< px
EMSCRIPTEN_KEEPALIVE int umi_height() { return kScreenHeight; } ///< px
/// The scene shown, 1 to 4 (0 before umi_start).
EMSCRIPTEN_KEEPALIVE int umi_scene() { return gApp ? gApp->session.scene().number() : 0; }
/// 1 while the key help is drawn over the scene.
EMSCRIPTEN_KEEPALIVE int umi_help_shown() { return gApp && gApp->session.helpShown() ? 1 : 0; }
/// Frames stepped since the scene was last reset.
EMSCRIPTEN_KEEPALIVE double umi_frame() { return gApp ? static_cast<double>(gApp->session.scene().frame()) : 0.0; }
/// The scene's title line.
EMSCRIPTEN_KEEPALIVE const char* umi_title() { return keep(gApp ? std::string(gApp->session.scene().title()) : ""); }
/// The scene's own keys, one "KEY  what it does" a line (what F1 shows below the shared keys).
EMSCRIPTEN_KEEPALIVE const char* umi_key_help() {
    return keep(gApp ? std::string(gApp->session.scene().keyHelp()) : "");
}
/// The on-screen buttons of the scene shown, as JSON: [{"label", "key", "repeat"}, ...].
EMSCRIPTEN_KEEPALIVE const char* umi_buttons() { return keep(web::touchButtonsJson(gApp ? umi_scene() : 0)); }
/// The file in levels/ that the desktop demo's game starts on.
EMSCRIPTEN_KEEPALIVE const char* umi_default_level() {
    const std::string path = defaultLevelPath();
    return keep(path.substr(path.find_last_of('/') + 1));
}
/// Where the scene's ropes are, as JSON (render::traceJson): for tests and the curious.
EMSCRIPTEN_KEEPALIVE const char* umi_trace() { return keep(gApp ? traceJson(gApp->session.scene()) : "{}"); }

/// Makes the game (scene 3) play the level at path in the page's file system (the page writes
/// the shipped levels under /levels). When scene 3 is shown it restarts on the new level.
EMSCRIPTEN_KEEPALIVE void umi_use_level(const char* path) {
    if (!path) return;
    useGameScene(path);
    if (gApp && gApp->session.scene().number() == 3) umi_key("3", 1);
}

/// Replays a level as `umirope play LEVEL --replay REPLAY --frames FRAMES --trace TRACE` does
/// (replay "" for none, frames < 0 for the replay's length, trace 0 for none), as fast as it
/// goes. Returns the trace lines, then a line "--", then the summary from `player` on; or
/// "error: MESSAGE".
EMSCRIPTEN_KEEPALIVE const char* umi_play(const char* level, const char* replay, double frames, double trace) {
    auto r = web::play(level ? level : "", replay ? replay : "", static_cast<long long>(frames),
                       static_cast<long long>(trace));
    if (!r) return keep("error: " + r.error().message);
    return keep(r.value().trace + "--\n" + r.value().summary);
}

} // extern "C"
