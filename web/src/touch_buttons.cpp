#include "touch_buttons.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "umirope_game/input.hpp"

namespace umirope::web {

namespace {

// An arrow for the arrow keys; else the key and what it does, up to the first comma, semicolon,
// " the " or " of ": "C cast" (cast the lure), "X let go" (let go of the line).
std::string buttonLabel(const game::ButtonInfo& b) {
    if (b.key == "left") return "\u25C0";
    if (b.key == "right") return "\u25B6";
    if (b.key == "up") return "\u25B2";
    if (b.key == "down") return "\u25BC";
    std::size_t cut = b.what.find_first_of(",;");
    for (std::string_view stop : {" the ", " of "}) cut = std::min(cut, b.what.find(stop));
    return std::string(b.keyLabel) + " " + std::string(b.what.substr(0, cut));
}

} // namespace

std::vector<TouchButton> touchButtons(int scene) {
    switch (scene) {
    case 1: // render/src/scene_compare.cpp
        return {{"R reset", "r"}, {"B rigid / bouncy", "b"}, {"M octagonal", "m"}};
    case 2: // render/src/scene_wrap.cpp (dragging is the pointer on the screen itself)
        return {{"\u25B2 reel in", "up", true}, {"\u25BC reel out", "down", true}, {"R reset", "r"}};
    case 3: { // render/game/scene_game.cpp: the keys of game::kButtons, then R to restart
        std::vector<TouchButton> out;
        for (const game::ButtonInfo& b : game::kButtons) out.push_back({buttonLabel(b), std::string(b.key)});
        out.push_back({"R restart", "r"});
        return out;
    }
    case 4: // render/src/scene_three.cpp
        return {{"R swing again", "r"}};
    default:
        return {};
    }
}

std::string touchButtonsJson(int scene) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const TouchButton& b : touchButtons(scene))
        out.push_back({{"label", b.label}, {"key", b.key}, {"repeat", b.repeat}});
    return out.dump();
}

} // namespace umirope::web
