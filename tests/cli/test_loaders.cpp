// Readers of untrusted text on bad input: each refusal names what was wrong, and every seed the
// fuzzers start from (fuzz/corpus) and every crash they ever found (tests/data/regress_*) is
// read without a crash. A regression file's name says which reader it is for:
// regress_<reader>_<what>, reader one of ascii_map, path, tiled, ascii_level, replay, snapshot.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "umirope/bend_ring.hpp"
#include "umirope/detail/read_file.hpp"
#include "umirope/path.hpp"
#include "umirope/snapshot.hpp"
#include "umirope/tilemap.hpp"
#include "umirope_tools/hash.hpp"
#if __has_include("umirope_game/level.hpp")
#include "umirope_game/input.hpp"
#include "umirope_game/level.hpp"
#define UMIROPE_HAVE_GAME 1
#endif

namespace umirope {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = UMIROPE_SOURCE_DIR;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

bool mentions(const Error& e, const std::string& what) { return e.message.find(what) != std::string::npos; }

TEST(ReadWholeFile, ReadsUpToTheLimitAndNamesTheFileOtherwise) {
    const fs::path dir = fs::temp_directory_path();
    const std::string file = (dir / "umirope_read_whole_file.txt").string();
    const std::string body(200000, 'x'); // several read chunks
    std::ofstream(file, std::ios::binary) << body;
    auto all = readWholeFile(file, "map");
    ASSERT_TRUE(all.ok()) << all.error().message;
    EXPECT_EQ(all.value(), body);
    EXPECT_TRUE(readWholeFile(file, "map", body.size()).ok()) << "exactly at the limit";
    auto over = readWholeFile(file, "map", body.size() - 1);
    ASSERT_FALSE(over.ok());
    EXPECT_EQ(over.error().message, file + ": map file is over 199999 bytes");
    auto mib = readWholeFile(file, "level", std::size_t{1} << 16);
    ASSERT_FALSE(mib.ok());
    EXPECT_EQ(mib.error().message, file + ": level file is over 65536 bytes");
    fs::remove(file);
    auto missing = readWholeFile(file, "path");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().message, file + ": cannot open path file");
    auto directory = readWholeFile(dir.string(), "replay");
    ASSERT_FALSE(directory.ok());
    EXPECT_EQ(directory.error().message, dir.string() + ": is a directory, not a replay file");
}

TEST(TileMapLoader, RefusesZeroNegativeAndAbsurdSizes) {
    auto zeroTile = TileMap::create(10, 10, 0);
    ASSERT_FALSE(zeroTile.ok());
    EXPECT_TRUE(mentions(zeroTile.error(), "tile size 0"));
    EXPECT_FALSE(TileMap::create(10, 10, -8).ok());
    EXPECT_FALSE(TileMap::create(10, 10, TileMap::kMaxTileSize + 1).ok());
    auto empty = TileMap::create(0, 10);
    ASSERT_FALSE(empty.ok());
    EXPECT_TRUE(mentions(empty.error(), "0x10"));
    EXPECT_FALSE(TileMap::create(-1, -1).ok());
    auto wide = TileMap::create(TileMap::kMaxSide + 1, 1, 1);
    ASSERT_FALSE(wide.ok());
    EXPECT_TRUE(mentions(wide.error(), "too large"));
    EXPECT_FALSE(TileMap::create(1 << 30, 1 << 30, 1).ok());
    EXPECT_FALSE(TileMap::create(65536, 65536, 1).ok()) << "2^32 tiles is over kMaxTiles";
    auto extent = TileMap::create(8192, 8, 4096);
    ASSERT_FALSE(extent.ok());
    EXPECT_TRUE(mentions(extent.error(), "16777216"));
    EXPECT_TRUE(TileMap::create(4096, 4096, 8).ok()) << "the largest documented map still loads";
}

TEST(TileMapLoader, AsciiErrorsNameSourceLineAndColumn) {
    auto bad = TileMap::fromAscii("####\n#..#\n#.x#\n", 8, "cave.txt");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message,
              "cave.txt:3:3: expected a tile ('#', '.', ' ', '/', '\\', '7', 'r', '<' or '>'), got 'x'");
    auto binary = TileMap::fromAscii(std::string("#\0#", 3), 8, "bin.txt");
    ASSERT_FALSE(binary.ok());
    EXPECT_TRUE(mentions(binary.error(), "bin.txt:1:2")) << binary.error().message;
    EXPECT_TRUE(mentions(binary.error(), "byte 0")) << binary.error().message;
    auto nothing = TileMap::fromAscii("; only a comment\n", 8, "empty.txt");
    ASSERT_FALSE(nothing.ok());
    EXPECT_TRUE(mentions(nothing.error(), "empty.txt"));
    auto zeroTile = TileMap::fromAscii("#.\n", 0, "t.txt");
    ASSERT_FALSE(zeroTile.ok());
    EXPECT_TRUE(mentions(zeroTile.error(), "t.txt: tile size 0"));
    const std::string tooWide(static_cast<std::size_t>(TileMap::kMaxSide) + 1, '.');
    auto wide = TileMap::fromAscii(tooWide, 1, "wide.txt");
    ASSERT_FALSE(wide.ok());
    EXPECT_TRUE(mentions(wide.error(), "too large"));
    auto missing = TileMap::loadAscii("/nonexistent/umirope/map.txt");
    ASSERT_FALSE(missing.ok());
    EXPECT_TRUE(mentions(missing.error(), "/nonexistent/umirope/map.txt"));
}

TEST(PathLoader, RefusesNonFiniteHugeAndMalformedPoints) {
    for (const char* text : {"nan 3\n", "1 inf\n", "-inf 0\n", "1e39 0\n", "1 2 3\n", "1\n", "0x10 4\n", "1..2 3\n"}) {
        auto r = parsePath(std::string("0 0\n") + text, "p.path");
        ASSERT_FALSE(r.ok()) << text;
        EXPECT_TRUE(mentions(r.error(), "p.path:2:")) << text << " -> " << r.error().message;
    }
    auto far = parsePath("16777218 0\n", "far.path"); // 16777217 rounds to 2^24 as a float
    ASSERT_FALSE(far.ok());
    EXPECT_TRUE(mentions(far.error(), "16777216"));
    auto none = parsePath("; nothing\n# here\n", "none.path");
    ASSERT_FALSE(none.ok());
    EXPECT_TRUE(mentions(none.error(), "no points"));
    EXPECT_FALSE(resamplePath({{0, 0}, {1, 0}}, 0.0f).ok());
    EXPECT_FALSE(resamplePath({{0, 0}, {1, 0}}, std::nanf("")).ok());
    EXPECT_FALSE(resamplePath({{0, 0}, {16777216.0f, 16777216.0f}}, 1.0e-3f).ok()) << "over 10^7 frames";
}

// Reads a file with the reader its name (or corpus folder) says; true when it did not crash,
// which here means: it returned, with a value or an error that has a message.
// A snapshot input as fuzz/fuzz_snapshot.cpp takes it. A world that loads must save back to
// the same bytes, step, and stay finite (under `make sanitize`, UBSan also sees every step).
template <class T, class B>
bool readSnapshotLike(const std::vector<std::uint8_t>& body, bool sealed) {
    const std::vector<std::uint8_t> bytes = sealed ? detail::sealSnapshot<T, B>(body.data(), body.size()) : body;
    auto r = loadSnapshot<T, B>(bytes);
    if (!r.ok()) return !r.error().message.empty();
    auto& world = r.value();
    // A snapshot of the current version saves back to its own bytes; an older one (the version
    // 1 seeds) saves as the current version, which then round-trips.
    const std::vector<std::uint8_t> saved = saveSnapshot(world).value();
    const bool current = bytes.size() >= 12 && bytes[8] == (kSnapshotVersion & 0xffu) && bytes[9] == 0 &&
                         bytes[10] == 0 && bytes[11] == 0;
    if (current && saved != bytes) return false;
    if (!current) {
        auto again = loadSnapshot<T, B>(saved);
        if (!again.ok() || saveSnapshot(again.value()).value() != saved) return false;
    }
    if (world.ropeCount() > 64) return true;
    world.step(4);
    for (const auto& rope : world.ropes())
        for (const auto* e : {&rope.endA(), &rope.endB()})
            if (!ScalarTraits<T>::isFinite(e->position.x) || !ScalarTraits<T>::isFinite(e->position.y)) return false;
    return true;
}

bool readWith(const std::string& reader, const std::string& text, const std::string& name) {
    if (reader == "snapshot") {
        // The fuzzer's first byte: bit 0 the retro world (Q16.16, 16-bend ring) instead of the
        // float one, bit 1 the rest is a payload to seal with a valid header and checksum.
        if (text.empty()) return true;
        const auto mode = static_cast<std::uint8_t>(text[0]);
        const std::vector<std::uint8_t> body(text.begin() + 1, text.end());
        if (mode & 1) return readSnapshotLike<Fixed, BendRing<Bend<Fixed>, kRetroBends>>(body, mode & 2);
        return readSnapshotLike<float, std::deque<Bend<float>>>(body, mode & 2);
    }
    if (reader == "ascii_map") {
        // The fuzzer's first byte picks the tile size; read the rest with 8 px tiles.
        auto r = TileMap::fromAscii(text.empty() ? text : text.substr(1), 8, name);
        return r.ok() || !r.error().message.empty();
    }
    if (reader == "path") {
        auto r = parsePath(text, name);
        if (!r.ok()) return !r.error().message.empty();
        for (const auto& p : r.value())
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
        return true;
    }
#ifdef UMIROPE_HAVE_GAME
    if (reader == "tiled") {
        auto r = game::parseTiledLevel(text, name);
        return r.ok() || !r.error().message.empty();
    }
    if (reader == "ascii_level") {
        auto r = game::parseAsciiLevel(text, name);
        return r.ok() || !r.error().message.empty();
    }
    if (reader == "replay") {
        auto r = game::parseReplay(text, name);
        return r.ok() || !r.error().message.empty();
    }
#endif
    return true; // a reader this build does not have
}

TEST(Loaders, EveryFuzzSeedIsReadWithoutACrash) {
    int files = 0;
    for (const auto& dir : fs::directory_iterator(kSource / "fuzz" / "corpus")) {
        if (!dir.is_directory()) continue;
        for (const auto& f : fs::directory_iterator(dir.path())) {
            EXPECT_TRUE(readWith(dir.path().filename().string(), slurp(f.path()), f.path().string())) << f.path();
            ++files;
        }
    }
    EXPECT_GE(files, 10) << "the seed corpora are missing";
}

TEST(Loaders, EveryCrashRegressionIsReadWithoutACrash) {
    const fs::path data = kSource / "tests" / "data";
    for (const auto& f : fs::directory_iterator(data)) {
        const std::string name = f.path().filename().string();
        if (name.rfind("regress_", 0) != 0) continue;
        std::string reader;
        for (const char* r : {"ascii_map", "ascii_level", "path", "tiled", "replay", "snapshot"})
            if (name.rfind(std::string("regress_") + r + "_", 0) == 0) reader = r;
        ASSERT_FALSE(reader.empty()) << name << ": name it regress_<reader>_<what>";
        EXPECT_TRUE(readWith(reader, slurp(f.path()), name)) << name;
    }
}

} // namespace
} // namespace umirope
