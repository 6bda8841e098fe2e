#include "umirope/detail/read_file.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

namespace umirope {

Result<std::string> readWholeFile(const std::string& path, const char* what, std::size_t maxBytes) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return Error{path + ": is a directory, not a " + what + " file"};
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{path + ": cannot open " + what + " file"};
    std::string text;
    std::vector<char> chunk(std::size_t{1} << 16);
    while (in) {
        in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
        const auto got = static_cast<std::size_t>(in.gcount());
        if (got > maxBytes - text.size()) {
            const std::string limit = maxBytes % (std::size_t{1} << 20) == 0 ? std::to_string(maxBytes >> 20) + " MiB"
                                                                             : std::to_string(maxBytes) + " bytes";
            return Error{path + ": " + what + " file is over " + limit};
        }
        text.append(chunk.data(), got);
    }
    if (in.bad() || !in.eof()) return Error{path + ": read error"};
    return text;
}

} // namespace umirope
