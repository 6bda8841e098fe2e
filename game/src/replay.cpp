// Replays: per-frame input bits as text (see input.hpp for the format).
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "umirope/detail/lines.hpp"
#include "umirope/detail/read_file.hpp"
#include "umirope_game/input.hpp"

namespace umirope::game {

namespace {
// The letters of kButtons, in bit order.
constexpr std::array<char, kButtons.size() + 1> kLetters = [] {
    std::array<char, kButtons.size() + 1> out{};
    for (std::size_t i = 0; i < kButtons.size(); ++i) out[i] = kButtons[i].letter;
    return out;
}();
constexpr long long kMaxFrames = 10'000'000;
} // namespace

Result<Input> inputFromKeys(std::string_view keys) {
    Input in;
    if (keys == ".") return in;
    for (char c : keys) {
        bool found = false;
        for (int i = 0; kLetters[i]; ++i)
            if (c == kLetters[i]) {
                in.bits = static_cast<std::uint8_t>(in.bits | (1u << i));
                found = true;
            }
        if (!found) {
            const std::string shown =
                (c >= 32 && c < 127) ? std::string(1, c) : "byte " + std::to_string(static_cast<unsigned char>(c));
            return Error{"unknown key '" + shown + "' (expected letters from LRUDJCX, or '.')"};
        }
    }
    return in;
}

std::string keysOf(Input in) {
    std::string s;
    for (int i = 0; kLetters[i]; ++i)
        if (in.bits & (1u << i)) s.push_back(kLetters[i]);
    return s.empty() ? "." : s;
}

Result<Replay> parseReplay(std::string_view text, std::string_view sourceName) {
    const std::string src(sourceName);
    Replay replay;
    bool haveHeader = false;
    LineReader lines(text);
    while (const auto next = lines.next()) {
        const std::string line(next->text);
        const int lineNo = next->number;
        std::istringstream in(line);
        std::string first;
        if (!(in >> first) || first[0] == '#') continue;
        const std::string where = src + ":" + std::to_string(lineNo);
        if (!haveHeader) {
            std::string version;
            if (first != "umirope-replay" || !(in >> version) || version != "1")
                return Error{where + ": expected the header \"umirope-replay 1\""};
            haveHeader = true;
        } else if (first == "level") {
            std::string rest;
            std::getline(in >> std::ws, rest);
            replay.level = rest;
        } else {
            long long count = 1;
            std::string keys = first;
            if (first[0] >= '0' && first[0] <= '9') {
                char* endp = nullptr;
                count = std::strtoll(first.c_str(), &endp, 10);
                if (*endp != '\0' || count < 1 || count > kMaxFrames)
                    return Error{where + ": frame count \"" + first + "\" must be a whole number from 1 to 10000000"};
                if (!(in >> keys))
                    return Error{where + ": expected keys after the frame count (e.g. \"30 R\", \"4 .\")"};
            }
            std::string extra;
            if (in >> extra) return Error{where + ": unexpected \"" + extra + "\" after the keys"};
            auto input = inputFromKeys(keys);
            if (!input) return Error{where + ": " + input.error().message};
            if (static_cast<long long>(replay.frames.size()) + count > kMaxFrames)
                return Error{where + ": the replay is longer than 10000000 frames"};
            replay.frames.insert(replay.frames.end(), static_cast<std::size_t>(count), input.value());
        }
    }
    if (!haveHeader) return Error{src + ": empty replay (expected the header \"umirope-replay 1\")"};
    return replay;
}

Result<Replay> loadReplay(const std::string& path) {
    auto text = readWholeFile(path, "replay");
    if (!text) return text.error();
    return parseReplay(text.value(), path);
}

std::string formatReplay(const Replay& replay) {
    std::string out = "umirope-replay 1\n";
    if (!replay.level.empty()) out += "level " + replay.level + "\n";
    std::size_t i = 0;
    while (i < replay.frames.size()) {
        std::size_t j = i;
        while (j < replay.frames.size() && replay.frames[j] == replay.frames[i]) ++j;
        out += std::to_string(j - i) + " " + keysOf(replay.frames[i]) + "\n";
        i = j;
    }
    return out;
}

Status saveReplay(const std::string& path, const Replay& replay) {
    std::ofstream out(path, std::ios::binary);
    if (!out) return Error{path + ": cannot write replay file"};
    out << formatReplay(replay);
    if (!out) return Error{path + ": write error"};
    return {};
}

} // namespace umirope::game
