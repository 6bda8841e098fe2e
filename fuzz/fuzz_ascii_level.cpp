// Fuzzes the game's ASCII level reader (parseAsciiLevel: map rows, S/G/P/Y markers, @path and
// @tile lines): any bytes must give a level or an error.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "level_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    checkLevel(umirope::game::parseAsciiLevel(text, "fuzz.txt"));
    return 0;
}
