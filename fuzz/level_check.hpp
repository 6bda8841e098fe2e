#pragma once
// What both level readers promise, checked by fuzz_tiled and fuzz_ascii_level: a level or an
// error with a message; a level has a map of positive size and a finite player start.
#include <cmath>
#include <cstdlib>

#include "umirope_game/level.hpp"

inline void checkLevel(const umirope::Result<umirope::game::Level>& made) {
    if (!made) {
        if (made.error().message.empty()) std::abort();
        return;
    }
    const auto& level = made.value();
    if (level.map.width() <= 0 || level.map.height() <= 0 || level.map.tileSize() <= 0) std::abort();
    if (!std::isfinite(level.start.x) || !std::isfinite(level.start.y)) std::abort();
}
