#include "touch_buttons.hpp"

namespace umirope::web {

namespace {

// JSON string contents: the labels and key names are ASCII, with '"' and '\' escaped.
std::string quoted(std::string_view s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

} // namespace

std::vector<TouchButton> touchButtons(int scene) {
    switch (scene) {
    case 1: // render/src/scene_compare.cpp
        return {{"R reset", "r"}, {"B rigid / bouncy", "b"}, {"M octagonal", "m"}};
    case 2: // render/src/scene_wrap.cpp (dragging is the pointer on the screen itself)
        return {{"\u25B2 reel in", "up", true}, {"\u25BC reel out", "down", true}, {"R reset", "r"}};
    case 3: // apps/demo/game_scene.cpp
        return {{"\u25C0", "left"},   {"\u25B2", "up"},     {"\u25BC", "down"},     {"\u25B6", "right"},
                {"Z jump", "z"},     {"X cast", "x"},     {"C let go", "c"},   {"R restart", "r"}};
    case 4: // render/src/scene_three.cpp
        return {{"R swing again", "r"}};
    default: return {};
    }
}

std::string touchButtonsJson(int scene) {
    std::string out = "[";
    for (const TouchButton& b : touchButtons(scene)) {
        if (out.size() > 1) out += ", ";
        out += "{\"label\": " + quoted(b.label) + ", \"key\": " + quoted(b.key) +
               ", \"repeat\": " + (b.repeat ? "true" : "false") + "}";
    }
    return out + "]";
}

} // namespace umirope::web
