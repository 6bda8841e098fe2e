// Fuzzes the game's Tiled JSON level reader (parseTiledLevel): any bytes must give a level or an
// error, and a level must have a positive map size and a finite start (level_check.hpp).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "level_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    checkLevel(umirope::game::parseTiledLevel(text, "fuzz.tmj"));
    return 0;
}
