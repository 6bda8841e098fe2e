#pragma once
/// @file read_file.hpp
/// Reading a whole input file (maps, paths, levels, replays, snapshots) with one size limit and
/// one set of messages, so no reader takes a 10 GB file into memory before refusing it.

#include <cstddef>
#include <string>

#include "umirope/result.hpp"

namespace umirope {

/// Largest input file any umirope reader accepts, bytes (256 MiB).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{1} << 28;

/// The whole file at path, at most maxBytes (read in chunks, so a larger file or an endless pipe
/// costs at most maxBytes of memory). `what` names the kind of file in the errors:
/// "<path>: cannot open <what> file", "<path>: is a directory, not a <what> file",
/// "<path>: <what> file is over 256 MiB", "<path>: read error".
Result<std::string> readWholeFile(const std::string& path, const char* what, std::size_t maxBytes = kMaxInputFileBytes);

} // namespace umirope
