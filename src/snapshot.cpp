#include "umirope/snapshot.hpp"
#include "umirope/detail/read_file.hpp"

#include <fstream>
#include <iterator>

namespace umirope {

std::uint64_t detail::snapshotChecksum(const std::uint8_t* p, std::size_t n) {
    StateHash h;
    h.bytes(p, n);
    return h.value();
}

Status writeSnapshotFile(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return Error{path + ": cannot open for writing"};
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) return Error{path + ": write error"};
    return {};
}

Result<std::vector<std::uint8_t>> readSnapshotFile(const std::string& path) {
    auto text = readWholeFile(path, "snapshot");
    if (!text) return text.error();
    return std::vector<std::uint8_t>(text.value().begin(), text.value().end());
}

} // namespace umirope
