#pragma once
/// @file scenes.hpp
/// The demo's scenes, shared by the window (`umirope-demo`) and the headless output
/// (`umirope render`): each scene steps its simulation at a fixed 60 Hz, takes key and mouse
/// events, and draws itself on a 256 × 224 px canvas (the SNES screen).
///
/// Sections: screen size and theme · SceneEvent and scripts · RopeTrace · Scene · Session ·
/// helpers for output.
///
/// Scenes: 1 the seed's experiment (`umirope compare` in a grid), 2 the wrap playground (drag
/// end B with the mouse), 3 the game scene (or a note where the game library is not built),
/// 4 the seed author's three ropes (spring, segmented chain, stiff wrapping rope) on one swing.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "umirope/result.hpp"
#include "umirope/vec2.hpp"
#include "umirope_render/canvas.hpp"
#include "umirope_render/gif.hpp"

namespace umirope::render {

/// The logical screen every scene draws on, px.
inline constexpr int kScreenWidth = 256;
inline constexpr int kScreenHeight = 224;

/// The scenes' colours.
namespace theme {
inline constexpr Color kBackground{18, 22, 36}; ///< open space
inline constexpr Color kTile{70, 86, 120};      ///< solid tiles
inline constexpr Color kPanel{28, 34, 52};      ///< the box of a grid cell or panel
inline constexpr Color kText{230, 230, 235};    ///< labels
inline constexpr Color kDimText{150, 160, 180}; ///< secondary numbers
inline constexpr Color kLabelBox{10, 12, 20};   ///< behind labels
inline constexpr Color kWarn{255, 120, 90};     ///< numbers that are off
} // namespace theme

/// An input event in the scenes' terms (not SDL's), so scripts and the window feed the same.
struct SceneEvent {
    enum class Type : std::uint8_t {
        Key,       ///< a key went down; key holds its lower-case name ("r", "1", "f1", "up")
        KeyUp,     ///< a key went up (for keys held down, as in the game scene)
        MouseDown, ///< the left button went down at `at`
        MouseUp,   ///< the left button went up at `at`
        MouseMove, ///< the pointer moved to `at`
    };
    Type type = Type::Key;
    std::string key;  ///< for Key: "a".."z", "0".."9", "f1", "escape", "space", "up", "down",
                      ///< "left", "right"
    Vec2<float> at{}; ///< for mouse events: logical screen px (0..256, 0..224)
};

/// An event of a scripted session: delivered just before frame `frame` is stepped (frame 0 is
/// the first step).
struct ScriptEvent {
    int frame = 0;
    SceneEvent event;
};

/// Parses a script: one event a line, "FRAME key NAME", "FRAME keyup NAME" or "FRAME
/// mousedown|mouseup|mousemove X Y" (X, Y logical screen px), blank lines and lines starting with '#' ignored, frames
/// non-decreasing. sourceName names the input in errors ("in.txt:3: expected ...").
Result<std::vector<ScriptEvent>> parseScript(std::string_view text, std::string_view sourceName = "<script>");
/// Reads and parses a script file.
Result<std::vector<ScriptEvent>> loadScript(const std::string& path);

/// Where a scene's rope is, for tests and for the demo's screenshot sidecar.
struct RopeTrace {
    std::string name;                ///< e.g. "magnitude free", "wrap", "chain", "line"
    std::vector<Vec2<float>> points; ///< the polyline in world px: its simulation's own px (the
                                     ///< level's, the cell's scene), not moved by any camera
    View view;                       ///< world px to logical screen px, as the scene drew it
    /// points through view: logical screen px.
    std::vector<Vec2<float>> screenPoints() const {
        std::vector<Vec2<float>> out;
        out.reserve(points.size());
        for (auto p : points) out.push_back(view.toCanvas(p));
        return out;
    }
};

/// A demo scene: a simulation stepped at 60 Hz and drawn on the 256 × 224 screen.
class Scene {
public:
    virtual ~Scene() = default;
    /// The scene's number key, 1 to 4.
    virtual int number() const = 0;
    /// One line for the title bar and the help.
    virtual std::string_view title() const = 0;
    /// The scene's own keys, one "KEY  what it does" a line.
    virtual std::string_view keyHelp() const = 0;
    /// Back to the starting state.
    virtual void reset() = 0;
    /// Reacts to a key or mouse event (keys the session handles never arrive here).
    virtual void handle(const SceneEvent& event) = 0;
    /// Advances by one frame (1/60 s).
    virtual void step() = 0;
    /// Draws the scene on a kScreenWidth × kScreenHeight canvas.
    virtual void draw(Canvas& canvas) const = 0;
    /// Where its ropes are now (world px) and how they are drawn on the screen.
    virtual std::vector<RopeTrace> ropeTraces() const = 0;
    /// Frames stepped since the last reset.
    std::uint64_t frame() const { return frame_; }

protected:
    std::uint64_t frame_ = 0;
};

/// Makes scene n (1 to 4); empty for any other number.
std::unique_ptr<Scene> makeScene(int n);
/// Makes a scene; see setSceneMaker.
using SceneMaker = std::unique_ptr<Scene> (*)();
/// Replaces the maker of scene n (1 to 4) for the rest of the program (null restores the
/// built-in one). The demo window plugs its playable game scene in as scene 3 this way: the
/// render library does not depend on the game library.
void setSceneMaker(int n, SceneMaker maker);
/// Reads a scene given by number ("1".."4") or name ("compare", "wrap", "game", "three").
std::optional<int> parseSceneName(std::string_view s);

/// The scene being shown plus what every scene shares: number keys switch scenes, F1 toggles
/// the key help, ESC asks to quit.
class Session {
public:
    /// Starts on scene first (1 to 4; anything else starts on 1).
    explicit Session(int first = 1);
    /// Handles an event: a number key 1..4 switches scene, "f1" toggles help, "escape" sets
    /// quitRequested(); every other event goes to the scene.
    void handle(const SceneEvent& event);
    /// Advances the scene by one frame.
    void step() { scene_->step(); }
    /// Draws the scene, then the help box when it is on.
    void draw(Canvas& canvas) const;
    Scene& scene() { return *scene_; }
    const Scene& scene() const { return *scene_; }
    bool helpShown() const { return help_; }
    bool quitRequested() const { return quit_; }

private:
    std::unique_ptr<Scene> scene_;
    bool help_ = false;
    bool quit_ = false;
};

/// The title strip at the top of the screen ("N title", "F1 keys"), 9 px tall.
void drawTitle(Canvas& canvas, const Scene& scene);

/// The key help box drawn over a scene (also what F1 shows).
void drawHelp(Canvas& canvas, const Scene& scene);

/// The scenes' own colours (theme and rope style), to list in a GIF palette so they map exactly.
std::vector<Rgb> scenePalette();

/// A copy of canvas with each pixel a k × k block (k >= 1): whole-pixel scaling.
Canvas scaledUp(const Canvas& canvas, int k);

/// The rope traces as JSON, one line written by nlohmann::json: {"frame": F, "scene": N, "ropes":
/// [{"name": ..., "points": [[x, y], ...], "view": {"offset": [x, y], "scale": s}}, ...]}. Points
/// are world px (the simulation's), to 1/1000; screen px = view.offset + point × view.scale.
std::string traceJson(const Scene& scene);

} // namespace umirope::render
