#pragma once
/// @file input.hpp
/// One frame of input (a set of buttons), and a replay: the inputs of a run, frame by frame,
/// stored as text.
///
/// Replay format (text, one entry a line; blank lines and lines starting with '#' are comments):
///   umirope-replay 1          first non-comment line: the format and its version
///   level PATH                optional: the level the inputs were recorded on (informational)
///   N KEYS                    N frames (1 to 10^7) with the buttons KEYS held, KEYS being
///                             letters from L R U D J C X, or '.' for none (e.g. "30 R", "1 RJ")
/// A line with KEYS alone holds for one frame. Letters: L left, R right, U up (aim up, reel in),
/// D down (aim down, reel out), J jump, C cast the lure, X release the line.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "umirope/result.hpp"

namespace umirope::game {

/// The buttons, as bits of Input::bits.
enum Button : std::uint8_t {
    kLeft = 1u << 0,    ///< walk / swing / aim left
    kRight = 1u << 1,   ///< walk / swing / aim right
    kUp = 1u << 2,      ///< aim up; reel in while hooked
    kDown = 1u << 3,    ///< aim down; reel out while hooked
    kJump = 1u << 4,    ///< jump (on the press)
    kCast = 1u << 5,    ///< cast the lure (on the press)
    kRelease = 1u << 6, ///< let go of the line
};

/// One button of the game's controls: its letter in replay files, its key in the demo window and
/// what it does. kButtons is the one table of the controls: the replay reader, the window, its F1
/// help and the README's key table follow it (test `GameKeys.ReadmeTableIsTheKeyTable`).
struct ButtonInfo {
    Button button;             ///< the bit
    char letter;               ///< in replay files ("30 R")
    std::string_view key;      ///< the window's key, as a scene event names it ("left", "j")
    std::string_view keyLabel; ///< the same key as people write it ("Left", "J")
    std::string_view what;     ///< what the button does
};

/// The controls, in bit order (kButtons[i].button == 1 << i).
inline constexpr std::array<ButtonInfo, 7> kButtons{{
    {kLeft, 'L', "left", "Left", "walk, swing, aim left"},
    {kRight, 'R', "right", "Right", "walk, swing, aim right"},
    {kUp, 'U', "up", "Up", "aim up; reel in while hooked"},
    {kDown, 'D', "down", "Down", "aim down; reel out while hooked"},
    {kJump, 'J', "j", "J", "jump"},
    {kCast, 'C', "c", "C", "cast the lure"},
    {kRelease, 'X', "x", "X", "let go of the line"},
}};
static_assert(
    [] {
        for (std::size_t i = 0; i < kButtons.size(); ++i)
            if (kButtons[i].button != (1u << i)) return false;
        return true;
    }(),
    "kButtons must list the buttons in bit order");

/// The buttons held during one frame.
struct Input {
    std::uint8_t bits = 0; ///< Button bits
    bool has(Button b) const { return (bits & b) != 0; }
    friend bool operator==(Input a, Input b) { return a.bits == b.bits; }
};

/// Input from letters of "LRUDJCX" ('.' or empty: nothing held). Unknown letters are refused.
Result<Input> inputFromKeys(std::string_view keys);
/// The letters of an input, "." when nothing is held.
std::string keysOf(Input in);

/// The inputs of a run, one per frame.
struct Replay {
    std::string level;         ///< the level it was recorded on, or empty
    std::vector<Input> frames; ///< input of frame 0, 1, ...
};

/// Parses the replay format above; errors name source, line and what was expected.
Result<Replay> parseReplay(std::string_view text, std::string_view sourceName = "<replay>");
/// Reads and parses a replay file.
Result<Replay> loadReplay(const std::string& path);
/// The replay as text, runs of equal inputs merged ("30 R").
std::string formatReplay(const Replay& replay);
/// Writes formatReplay(replay) to path.
Status saveReplay(const std::string& path, const Replay& replay);

} // namespace umirope::game
