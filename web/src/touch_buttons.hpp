#pragma once
/// @file touch_buttons.hpp
/// The on-screen buttons the page shows under the screen for touch screens: for each scene, the
/// desktop keys that scene reads, each with a label. A button holds its key down while it is
/// touched, as a finger on the keyboard would (umi_key), so the window and the page have one set
/// of keys.

#include <string>
#include <string_view>
#include <vector>

namespace umirope::web {

/// One on-screen button.
struct TouchButton {
    std::string label;   ///< what the button shows
    std::string key;     ///< the key it presses, named as the desktop demo names keys ("left", "r")
    bool repeat = false; ///< pressed again every 100 ms while touched (as a held key repeats)
};

/// The buttons of scene 1 to 4 (none for any other number).
std::vector<TouchButton> touchButtons(int scene);

/// The buttons as a JSON array of {"label", "key", "repeat"} objects.
std::string touchButtonsJson(int scene);

} // namespace umirope::web
