// Levels (Tiled JSON and ASCII), replays, and the shipped levels played from recorded inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "checkers/platform_check.hpp"
#include "umirope_game/game.hpp"
#include "umirope_tools/check.hpp"

using namespace umirope;
using namespace umirope::game;

namespace {

const std::string kSource = UMIROPE_SOURCE_DIR;

// A small valid Tiled map; tests break one thing at a time.
std::string tiled(const std::string& tileLayer, const std::string& objectLayer = "", const std::string& extra = "") {
    const std::string objects = objectLayer.empty() ? R"({"type": "objectgroup", "name": "objects", "objects": [
          {"id": 1, "type": "start", "x": 12, "y": 24, "point": true},
          {"id": 2, "type": "goal", "x": 24, "y": 8, "width": 8, "height": 16}]})"
                                                    : objectLayer;
    return R"({"width": 5, "height": 4, "tilewidth": 8, "tileheight": 8, "orientation": "orthogonal", )" + extra +
           R"("layers": [)" + tileLayer + ", " + objects + "]}";
}
const std::string kTiles = R"({"type": "tilelayer", "name": "solid", "width": 5, "height": 4,
    "data": [1,1,1,1,1, 1,0,0,0,1, 1,0,0,0,1, 1,1,1,1,1]})";

std::string errorOf(const std::string& json) {
    auto r = parseTiledLevel(json, "bad.tmj");
    return r.ok() ? std::string("(loaded)") : r.error().message;
}

Result<Replay> replayFile(const std::string& name) { return loadReplay(kSource + "/tests/data/" + name); }

// The rope's polyline, px, in double (exact: a float is a double).
std::vector<Vec2<double>> polylineOf(const Rope& r) {
    std::vector<Vec2<float>> pts;
    r.points(pts);
    std::vector<Vec2<double>> out;
    for (auto p : pts) out.push_back({static_cast<double>(p.x), static_cast<double>(p.y)});
    return out;
}

// The line's problems against the tiles and the platforms' boxes (platform_check.hpp); empty: good.
std::vector<std::string> lineProblems(const Game& g) {
    const Rope* r = g.rope();
    return r ? umirope::testing::checkLineWithBoxes(g.map(), polylineOf(*r), g.world().boxes())
             : std::vector<std::string>{};
}

} // namespace

TEST(TiledLevel, LoadsTilesAndObjects) {
    auto r = parseTiledLevel(tiled(kTiles), "ok.tmj");
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Level& l = r.value();
    EXPECT_EQ(l.map.width(), 5);
    EXPECT_EQ(l.map.height(), 4);
    EXPECT_EQ(l.map.solidCount(), 14);
    EXPECT_TRUE(l.map.solid(0, 0));
    EXPECT_FALSE(l.map.solid(1, 1));
    EXPECT_FLOAT_EQ(l.start.x, 12.0f);
    EXPECT_FLOAT_EQ(l.start.y, 24.0f);
    EXPECT_FLOAT_EQ(l.goal.h, 16.0f);
}

TEST(TiledLevel, SolidPropertyDecidesWhichTilesAreSolid) {
    // gid 1 solid, gid 2 decoration: only the gid-1 tiles are solid.
    const std::string layer = R"({"type": "tilelayer", "name": "solid", "width": 5, "height": 4,
        "data": [2,2,2,2,2, 1,0,0,0,1, 1,0,0,0,1, 1,1,1,1,1]})";
    const std::string sets = R"("tilesets": [{"firstgid": 1, "tiles": [
        {"id": 0, "properties": [{"name": "solid", "type": "bool", "value": true}]},
        {"id": 1, "properties": [{"name": "solid", "type": "bool", "value": false}]}]}], )";
    auto r = parseTiledLevel(tiled(layer, "", sets), "props.tmj");
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_FALSE(r.value().map.solid(0, 0));
    EXPECT_TRUE(r.value().map.solid(0, 1));
    EXPECT_EQ(r.value().map.solidCount(), 9);
}

TEST(TiledLevel, ShapeAndConveyorPropertiesMakeSlopesAndBelts) {
    // gid 1 rock, gid 2 a ◢ (slope_br), gid 3 a belt moving left at 1.5 px/frame.
    const std::string layer = R"({"type": "tilelayer", "name": "solid", "width": 5, "height": 4,
        "data": [1,1,1,1,1, 1,0,0,0,1, 1,0,0,2,1, 1,3,3,1,1]})";
    const std::string sets = R"("tilesets": [{"firstgid": 1, "tiles": [
        {"id": 0, "properties": [{"name": "solid", "type": "bool", "value": true}]},
        {"id": 1, "properties": [{"name": "shape", "type": "string", "value": "slope_br"}]},
        {"id": 2, "properties": [{"name": "conveyor", "type": "float", "value": -1.5}]}]}], )";
    auto r = parseTiledLevel(tiled(layer, "", sets), "shapes.tmj");
    ASSERT_TRUE(r.ok()) << r.error().message;
    const TileMap& m = r.value().map;
    EXPECT_EQ(m.shape(3, 2), TileShape::SlopeBR);
    EXPECT_EQ(m.shape(1, 3), TileShape::Full);
    EXPECT_EQ(m.beltSpeed(1, 3), -1.5f);
    EXPECT_EQ(m.beltSpeed(2, 3), -1.5f);
    EXPECT_EQ(m.beltSpeed(3, 3), 0.0f);
    EXPECT_EQ(m.toAscii(), "#####\n#...#\n#../#\n@belt 1.5\n#<<##\n");
    // Bad values name the file, the tile and the value.
    auto bad = [&](const std::string& props) {
        const std::string set =
            R"("tilesets": [{"firstgid": 1, "tiles": [{"id": 1, "properties": [)" + props + "]}]}], ";
        return errorOf(tiled(layer, "", set));
    };
    const std::string wrongShape = bad(R"({"name": "shape", "type": "string", "value": "slope_up"})");
    EXPECT_NE(wrongShape.find("bad.tmj: tileset 0 tile 1: property \"shape\" is \"slope_up\""), std::string::npos)
        << wrongShape;
    EXPECT_NE(wrongShape.find("slope_br"), std::string::npos) << wrongShape;
    EXPECT_NE(bad(R"({"name": "shape", "type": "int", "value": 3})").find("property \"shape\" is number"),
              std::string::npos);
    const std::string fast = bad(R"({"name": "conveyor", "type": "float", "value": 1e30})");
    EXPECT_NE(fast.find("bad.tmj: tileset 0 tile 1: property \"conveyor\""), std::string::npos) << fast;
    EXPECT_NE(fast.find("not finite or over 4096"), std::string::npos) << fast;
    EXPECT_NE(bad(R"({"name": "conveyor", "type": "string", "value": "fast"})").find("must be a number"),
              std::string::npos);
    EXPECT_NE(bad(R"({"name": "shape", "type": "string", "value": "slope_tl"},
                     {"name": "conveyor", "type": "float", "value": 1})")
                  .find("a conveyor is a full tile"),
              std::string::npos);
}

TEST(AsciiLevel, ReadsSlopesAndBeltsThroughTheTileMapParser) {
    auto r = parseAsciiLevel("#######\n#S...G#\n#.../7#\n@belt 2.5\n#<<>>r#\n#######\n", "shapes.txt");
    ASSERT_TRUE(r.ok()) << r.error().message;
    const TileMap& m = r.value().map;
    EXPECT_EQ(m.shape(4, 2), TileShape::SlopeBR);
    EXPECT_EQ(m.shape(5, 2), TileShape::SlopeTR);
    EXPECT_EQ(m.shape(5, 3), TileShape::SlopeTL);
    EXPECT_EQ(m.beltSpeed(1, 3), -2.5f);
    EXPECT_EQ(m.beltSpeed(4, 3), 2.5f);
    EXPECT_EQ(m.toAscii(), "#######\n#.....#\n#.../7#\n@belt 2.5\n#<<>>r#\n#######\n");
    // A bad @belt is the tile map's message, with the level's file and line.
    auto bad = parseAsciiLevel("#####\n#S.G#\n@belt nan\n#>>>#\n", "belt.txt");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("belt.txt:3"), std::string::npos) << bad.error().message;
}

TEST(TiledLevel, ReadsBase64DataAndIgnoresFlipFlags) {
    // Row-major 5x4, little-endian uint32: first tile has the horizontal-flip bit set.
    std::string bytes;
    const unsigned ids[20] = {0x80000001u, 1, 1, 1, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 1, 1, 1, 1, 1};
    for (unsigned id : ids)
        for (int b = 0; b < 4; ++b) bytes.push_back(static_cast<char>((id >> (8 * b)) & 0xFF));
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string b64;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                           (i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0) |
                           (i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0);
        b64 += t[(n >> 18) & 63];
        b64 += t[(n >> 12) & 63];
        b64 += i + 1 < bytes.size() ? t[(n >> 6) & 63] : '=';
        b64 += i + 2 < bytes.size() ? t[n & 63] : '=';
    }
    const std::string layer =
        R"({"type": "tilelayer", "name": "solid", "width": 5, "height": 4, "encoding": "base64", "data": ")" + b64 +
        "\"}";
    auto r = parseTiledLevel(tiled(layer), "b64.tmj");
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r.value().map.solid(0, 0));
    EXPECT_EQ(r.value().map.solidCount(), 14);
}

TEST(TiledLevel, ErrorsNameTheFileAndWhatIsWrong) {
    struct Case {
        std::string json;
        std::string expected;
    };
    const std::string noLayer = R"({"width": 5, "height": 4, "tilewidth": 8, "tileheight": 8, "layers": [
        {"type": "objectgroup", "objects": []}]})";
    const Case cases[] = {
        {"{\"width\": 5,", "not valid JSON"},
        {"[1, 2]", "must be a JSON object"},
        {noLayer, "missing layer"},
        {tiled(R"({"type": "tilelayer", "width": 5, "height": 4, "data": [1,1,1]})"), "data has 3 tiles, expected 20"},
        {tiled(R"({"type": "tilelayer", "width": 6, "height": 4, "data": []})"), "is 6x4 tiles but the map is 5x4"},
        {tiled(
             R"({"type": "tilelayer", "width": 5, "height": 4, "data": [1,1,1,1,1, 1,0,"x",0,1, 1,0,0,0,1, 1,1,1,1,1]})"),
         "data[7] must be a tile id"},
        {tiled(
             R"({"type": "tilelayer", "width": 5, "height": 4, "data": [1,1,1,1,1, 1,0,-3,0,1, 1,0,0,0,1, 1,1,1,1,1]})"),
         "data[7] must be a tile id"},
        {tiled(R"({"type": "tilelayer", "width": "five", "height": 4, "data": []})"), "\"width\" must be a number"},
        {tiled(R"({"type": "tilelayer", "width": 5, "height": 4, "data": {}})"), "\"data\" must be an array"},
        {tiled(
             R"({"type": "tilelayer", "width": 5, "height": 4, "encoding": "base64", "compression": "zlib", "data": "AAAA"})"),
         "compression \"zlib\" is not supported"},
        {tiled(
             kTiles,
             R"({"type": "objectgroup", "objects": [{"id": 2, "type": "goal", "x": 24, "y": 8, "width": 8, "height": 16}]})"),
         "no player start"},
        {tiled(kTiles, R"({"type": "objectgroup", "objects": [{"id": 1, "type": "start", "x": "12", "y": 24}]})"),
         "\"x\" must be a number"},
        {tiled(kTiles, R"({"type": "objectgroup", "objects": [{"id": 1, "type": "start", "x": 12, "y": 24},
            {"id": 2, "type": "goal", "x": 24, "y": 8, "width": 8, "height": 16},
            {"id": 3, "type": "platform", "x": 8, "y": 8, "width": 8, "height": 8,
             "properties": [{"name": "path", "type": "object", "value": 9}]}]})"),
         "names object 9, which does not exist"},
        {tiled(kTiles, "", R"("tilesets": [{"firstgid": 1, "source": "rock.tsj"}], )"), "external"},
        {R"({"width": 5, "height": 4, "tilewidth": 8, "tileheight": 16, "layers": []})", "tiles must be square"},
        // Found by fuzz_tiled (tests/data/regress_tiled_tile_width_1e60): the message itself must
        // not convert a whole number too big for any integer.
        {R"({"width": 5, "height": 4, "tilewidth": 1e60, "tileheight": 8, "layers": []})",
         "\"tilewidth\" = 1e+60 is out of range"},
        {R"({"width": -1e300, "height": 4, "tilewidth": 8, "tileheight": 8, "layers": []})", "is out of range"},
        {R"({"width": 1e9, "height": 4, "tilewidth": 8, "tileheight": 8, "layers": []})",
         "\"width\" = 1000000000 is out of range"},
        {tiled(kTiles, R"({"type": "objectgroup", "objects": [{"id": 1, "type": "start", "x": 1e300, "y": 24}]})"),
         "\"x\" = 1e+300 is out of range"},
        {tiled(kTiles, R"({"type": "objectgroup", "objects": [{"id": 1, "type": "start", "x": 12, "y": 24},
            {"id": 2, "type": "goal", "x": 24, "y": 8, "width": 8, "height": 16},
            {"id": 3, "type": "stalk", "x": 8, "y": 8, "properties": [{"name": "segmentLength", "type": "float", "value": -1e40}]}]})"),
         "property \"segmentLength\" = -1e+40 is out of range"},
    };
    for (const Case& c : cases) {
        const std::string e = errorOf(c.json);
        EXPECT_NE(e.find("bad.tmj"), std::string::npos) << e;
        EXPECT_NE(e.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << e;
    }
}

TEST(TiledLevel, NeverCrashesOnTruncatedOrMangledInput) {
    const std::string good = tiled(kTiles);
    for (std::size_t cut = 0; cut < good.size(); cut += 7)
        EXPECT_FALSE(parseTiledLevel(good.substr(0, cut), "cut.tmj").ok());
    for (std::size_t i = 0; i < good.size(); i += 5) {
        std::string m = good;
        m[i] = m[i] == '1' ? '"' : '1';
        (void)parseTiledLevel(m, "mangled.tmj"); // any answer but a crash
    }
    auto missing = loadLevel(kSource + "/levels/no-such-level.tmj");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("cannot open"), std::string::npos);
}

TEST(AsciiLevel, ReadsObjectsAndPaths) {
    auto r = parseAsciiLevel("; comment\n"
                             "@tile 16\n"
                             "#########\n"
                             "#..PP...#\n"
                             "#S.Y..GG#\n"
                             "#########\n"
                             "@path 0 3,1 5,1 speed 1.5 loop\n",
                             "a.txt");
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Level& l = r.value();
    EXPECT_EQ(l.map.tileSize(), 16);
    EXPECT_FLOAT_EQ(l.start.x, 24.0f);
    EXPECT_FLOAT_EQ(l.start.y, 48.0f);
    EXPECT_FLOAT_EQ(l.goal.x, 96.0f);
    EXPECT_FLOAT_EQ(l.goal.w, 32.0f);
    ASSERT_EQ(l.platforms.size(), 1u);
    EXPECT_FLOAT_EQ(l.platforms[0].size.x, 32.0f);
    ASSERT_EQ(l.platforms[0].path.size(), 2u);
    EXPECT_FLOAT_EQ(l.platforms[0].path[1].x, 80.0f);
    EXPECT_FLOAT_EQ(l.platforms[0].speed, 1.5f);
    EXPECT_TRUE(l.platforms[0].loop);
    ASSERT_EQ(l.stalks.size(), 1u);
    EXPECT_FLOAT_EQ(l.stalks[0].base.y, 48.0f);
}

TEST(AsciiLevel, ErrorsNameFileLineAndProblem) {
    auto e = [](const char* text) {
        auto r = parseAsciiLevel(text, "b.txt");
        return r.ok() ? std::string("(loaded)") : r.error().message;
    };
    EXPECT_NE(e("####\n#SxG#\n####\n").find("b.txt:2:3: expected one of"), std::string::npos);
    EXPECT_NE(e("#####\n#..G#\n#####\n").find("no player start"), std::string::npos);
    // A short row would leave a hole in the wall: refused with its line, like the rope's maps.
    EXPECT_NE(e("#####\n#S.G\n#####\n").find("b.txt:2: row of 4 tiles, but line 1 has 5"), std::string::npos)
        << e("#####\n#S.G\n#####\n");
    EXPECT_NE(e("#####\n#S.G#\n#####\n@path 0 1,1\n").find("b.txt:4: @path names platform 0"), std::string::npos);
    EXPECT_NE(e("#####\n#SPG#\n#####\n@path 0 1;1\n").find("b.txt:4: expected a waypoint"), std::string::npos);
    EXPECT_NE(e("#####\n#SSG#\n#####\n").find("a second player start"), std::string::npos);
    EXPECT_NE(e("@fly\n#####\n#S.G#\n").find("unknown directive"), std::string::npos);
}

TEST(Replay, RoundTripsAndRejectsBadLines) {
    Replay r;
    r.level = "levels/level1.tmj";
    for (int i = 0; i < 30; ++i) r.frames.push_back(inputFromKeys("R").value());
    r.frames.push_back(inputFromKeys("RJ").value());
    r.frames.push_back(Input{});
    const std::string text = formatReplay(r);
    EXPECT_EQ(text, "umirope-replay 1\nlevel levels/level1.tmj\n30 R\n1 RJ\n1 .\n");
    auto back = parseReplay(text, "x.replay");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back.value().frames, r.frames);
    EXPECT_EQ(back.value().level, r.level);
    auto err = [](const char* t) {
        auto p = parseReplay(t, "y.replay");
        return p.ok() ? std::string("(loaded)") : p.error().message;
    };
    EXPECT_NE(err("3 R\n").find("y.replay:1: expected the header"), std::string::npos);
    EXPECT_NE(err("umirope-replay 1\n3 Q\n").find("y.replay:2: unknown key 'Q'"), std::string::npos);
    EXPECT_NE(err("umirope-replay 1\n0 R\n").find("y.replay:2: frame count"), std::string::npos);
    EXPECT_NE(err("umirope-replay 1\n5\n").find("expected keys"), std::string::npos);
    EXPECT_NE(err("").find("empty replay"), std::string::npos);
}

TEST(ShippedLevels, AllLoadAndStartOutsideTheScenery) {
    int loaded = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kSource + "/levels")) {
        const std::string ext = entry.path().extension().string();
        if (ext != ".tmj" && ext != ".txt") continue;
        auto level = loadLevel(entry.path().string());
        ASSERT_TRUE(level.ok()) << level.error().message;
        auto g = Game::create(std::move(level).value());
        ASSERT_TRUE(g.ok()) << g.error().message;
        ++loaded;
    }
    EXPECT_GE(loaded, 12); // six Tiled levels and their ASCII fallbacks
    int withPlatforms = 0, withStalks = 0;
    for (const char* name : {"level1.tmj", "level2.tmj", "level3.tmj"}) {
        auto l = loadLevel(kSource + "/levels/" + name);
        ASSERT_TRUE(l.ok()) << l.error().message;
        withPlatforms += l.value().platforms.empty() ? 0 : 1;
        withStalks += l.value().stalks.empty() ? 0 : 1;
    }
    EXPECT_GE(withPlatforms, 1);
    EXPECT_EQ(withStalks, 3);
}

TEST(ShippedLevels, TiledAndAsciiVersionsAreTheSameLevel) {
    for (const char* name : {"level1", "level2", "level3", "level4", "level5", "level6"}) {
        auto t = loadLevel(kSource + "/levels/" + name + ".tmj");
        auto a = loadLevel(kSource + "/levels/" + name + ".txt");
        ASSERT_TRUE(t.ok()) << t.error().message;
        ASSERT_TRUE(a.ok()) << a.error().message;
        EXPECT_EQ(t.value().map.toAscii(), a.value().map.toAscii()) << name;
        EXPECT_EQ(t.value().start.x, a.value().start.x) << name;
        EXPECT_EQ(t.value().start.y, a.value().start.y) << name;
        EXPECT_EQ(t.value().platforms.size(), a.value().platforms.size()) << name;
        EXPECT_EQ(t.value().stalks.size(), a.value().stalks.size()) << name;
        EXPECT_EQ(t.value().goal.x, a.value().goal.x) << name;
        EXPECT_EQ(t.value().goal.y, a.value().goal.y) << name;
        EXPECT_EQ(t.value().goal.w, a.value().goal.w) << name;
        EXPECT_EQ(t.value().goal.h, a.value().goal.h) << name;
        ASSERT_EQ(t.value().decorations.size(), a.value().decorations.size()) << name;
        for (std::size_t i = 0; i < t.value().decorations.size(); ++i)
            EXPECT_EQ(t.value().decorations[i], a.value().decorations[i]) << name << " decoration " << i;
    }
}

TEST(ShippedLevels, DecorationTilesAreKeptForDrawingAndAreNeverSolid) {
    auto a = parseAsciiLevel("####\n#S~#\n#~G#\n####\n", "deco.txt");
    ASSERT_TRUE(a.ok()) << a.error().message;
    ASSERT_EQ(a.value().decorations.size(), 2u);
    EXPECT_EQ(a.value().decorations[0], (Vec2<int>{2, 1}));
    EXPECT_EQ(a.value().decorations[1], (Vec2<int>{1, 2}));
    EXPECT_FALSE(a.value().map.solid(2, 1));
    // level2's sign: three '~' cells (Tiled tile 2, `solid` false) on row 16.
    auto l2 = loadLevel(kSource + "/levels/level2.tmj");
    ASSERT_TRUE(l2.ok()) << l2.error().message;
    ASSERT_EQ(l2.value().decorations.size(), 3u);
    for (const auto& d : l2.value().decorations) EXPECT_EQ(d.y, 16);
}

namespace {
// Plays a shipped level from its recorded inputs, checking the rope's invariants every frame.
Game playRecorded(const std::string& levelFile, const std::string& replayName) {
    auto level = loadLevel(kSource + "/levels/" + levelFile);
    EXPECT_TRUE(level.ok()) << level.error().message;
    auto replay = replayFile(replayName);
    EXPECT_TRUE(replay.ok()) << replay.error().message;
    Game g = Game::create(std::move(level).value()).value();
    for (Input in : replay.value().frames) {
        g.step(in);
        const auto v = lineProblems(g);
        EXPECT_TRUE(v.empty()) << "frame " << g.frame() << ": " << v.front();
        if (!v.empty()) break;
    }
    return g;
}
} // namespace

TEST(ShippedLevels, Level1IsFinishedByTheRecordedInputs) {
    Game g = playRecorded("level1.tmj", "level1.replay");
    EXPECT_TRUE(g.goalReached());
    EXPECT_EQ(g.stats().falls, 0u);
    EXPECT_GE(g.stats().hooks, 1u);
    std::printf("[ level1 ] goal reached at frame %lld of %llu\n", g.goalFrame(),
                static_cast<unsigned long long>(g.frame()));
}

TEST(ShippedLevels, Levels2And3AreFinishedByTheirRecordedInputs) {
    // level2 rides the ferry (a moving platform); level3 rides the lift, hooks the overhang
    // and swings onto the high ledge.
    for (const char* name : {"level2", "level3"}) {
        Game g = playRecorded(std::string(name) + ".tmj", std::string(name) + ".replay");
        EXPECT_TRUE(g.goalReached()) << name;
        EXPECT_EQ(g.stats().falls, 0u) << name;
        std::printf("[ %s ] goal reached at frame %lld\n", name, g.goalFrame());
    }
}

TEST(ShippedLevels, Levels4And5OnSlopesAndBeltsAreFinishedByTheirRecordedInputs) {
    // level4 rides a belt and walks up a 45° ramp and off its tip; level5 walks down a slope, is
    // carried along a belt and walks up a ramp onto the plateau. Tiled and ASCII alike.
    for (const char* name : {"level4", "level5"}) {
        for (const char* ext : {".tmj", ".txt"}) {
            Game g = playRecorded(std::string(name) + ext, std::string(name) + ".replay");
            EXPECT_TRUE(g.goalReached()) << name << ext;
            EXPECT_EQ(g.stats().falls, 0u) << name << ext;
            EXPECT_GT(g.map().slopeCount(), 0) << name << ext;
            EXPECT_GT(g.map().beltCount(), 0u) << name << ext;
            std::printf("[ %s%s ] goal reached at frame %lld\n", name, ext, g.goalFrame());
        }
    }
}

TEST(ShippedLevels, Level4sWrapReplayBendsTheLineOnTheRampsTip) {
    // The ramp's top tile is a ◢ at (24, 14) with nothing to its right: its tip (200, 112) is a
    // convex corner of the scenery (one 45° sector), and the line bends there.
    for (const char* ext : {".tmj", ".txt"}) {
        auto level = loadLevel(kSource + "/levels/level4" + ext);
        ASSERT_TRUE(level.ok()) << level.error().message;
        EXPECT_EQ(level.value().map.shape(24, 14), TileShape::SlopeBR);
        EXPECT_TRUE(level.value().map.isConvexCorner(25, 14));
        auto replay = loadReplay(kSource + "/levels/level4.wrap.replay");
        ASSERT_TRUE(replay.ok()) << replay.error().message;
        Game g = Game::create(std::move(level).value()).value();
        int framesOnTip = 0;
        for (Input in : replay.value().frames) {
            g.step(in);
            if (const Rope* r = g.rope())
                for (const auto& b : r->bends()) framesOnTip += b.point == Vec2<float>{200.0f, 112.0f} ? 1 : 0;
        }
        EXPECT_GE(framesOnTip, 10) << ext;
        EXPECT_TRUE(g.goalReached()) << ext;
        std::printf("[ level4%s tip ] %d frames bent on the tip (200, 112), goal at frame %lld\n", ext, framesOnTip,
                    g.goalFrame());
    }
}

TEST(ShippedLevels, EachLevelHasAWrapReplayWhoseLineBendsRoundACornerOnTheWayToTheGoal) {
    // levels/levelN.wrap.replay: the pictures' replays (tools/pictures). Each bends the line
    // round a tile corner (a bend the independent checker accepts, on a convex corner) and still
    // reaches the door, on the Tiled level and on its ASCII twin alike.
    for (const char* name : {"level1", "level2", "level3", "level4", "level5"}) {
        for (const char* ext : {".tmj", ".txt"}) {
            SCOPED_TRACE(std::string(name) + ext);
            auto level = loadLevel(kSource + "/levels/" + name + ext);
            ASSERT_TRUE(level.ok()) << level.error().message;
            auto replay = loadReplay(kSource + "/levels/" + name + ".wrap.replay");
            ASSERT_TRUE(replay.ok()) << replay.error().message;
            Game g = Game::create(std::move(level).value()).value();
            std::size_t maxBends = 0;
            long long bentFrames = 0;
            for (Input in : replay.value().frames) {
                g.step(in);
                if (const Rope* r = g.rope()) {
                    const auto v = lineProblems(g);
                    ASSERT_TRUE(v.empty()) << "frame " << g.frame() << ": " << v.front();
                    maxBends = std::max(maxBends, r->bends().size());
                    bentFrames += r->bends().empty() ? 0 : 1;
                    for (const auto& b : r->bends()) {
                        // A bend sits on a tile corner (both coordinates on the 8 px grid) or on
                        // a platform's corner (level2's: the ferry wraps the line on the way).
                        bool onPlatform = false;
                        for (const auto& box : g.world().boxes())
                            onPlatform = onPlatform || ((b.point.x == box.lo.x || b.point.x == box.hi.x) &&
                                                        (b.point.y == box.lo.y || b.point.y == box.hi.y));
                        if (onPlatform) continue;
                        EXPECT_EQ(std::fmod(b.point.x, 8.0f), 0.0f) << "frame " << g.frame();
                        EXPECT_EQ(std::fmod(b.point.y, 8.0f), 0.0f) << "frame " << g.frame();
                    }
                }
            }
            EXPECT_GE(maxBends, 1u);
            EXPECT_GE(bentFrames, 10) << "the wrapped line shows for at least 10 frames";
            EXPECT_TRUE(g.goalReached());
            EXPECT_EQ(g.stats().falls, 0u);
            std::printf("[ %s%s wrap ] %lld frames with a bend, goal at frame %lld\n", name, ext, bentFrames,
                        g.goalFrame());
        }
    }
}

TEST(ShippedLevels, Level6sReplayCrossesTheSeaOnALineWrappedOverTheFerry) {
    // level6, the cable car: nothing to hook over the sea, so the lure is cast down-right onto
    // the ferry's top and the player steps off the cliff: the line bends on the ferry's top-left
    // corner and the bend moves with the ferry, which carries the player across, under the rock
    // that scrapes a rider off the ferry's top; let go over the far shore. Every frame the line
    // passes the tiles' checker and the exact test against the ferry's box (platform_check.hpp).
    for (const char* ext : {".tmj", ".txt"}) {
        SCOPED_TRACE(std::string("level6") + ext);
        auto level = loadLevel(kSource + "/levels/level6" + ext);
        ASSERT_TRUE(level.ok()) << level.error().message;
        auto replay = loadReplay(kSource + "/levels/level6.wrap.replay");
        ASSERT_TRUE(replay.ok()) << replay.error().message;
        Game g = Game::create(std::move(level).value()).value();
        ASSERT_EQ(g.world().boxes().size(), 1u);
        long long framesOnFerry = 0, firstOnFerry = -1;
        float ferryTravel = 0.0f, startX = g.platforms()[0].position.x;
        for (Input in : replay.value().frames) {
            g.step(in);
            const auto v = lineProblems(g);
            ASSERT_TRUE(v.empty()) << "frame " << g.frame() << ": " << v.front();
            // The game's platform and the world's box are one.
            EXPECT_EQ(g.world().boxes()[0].lo, g.platforms()[0].position) << "frame " << g.frame();
            if (const Rope* r = g.rope())
                if (umirope::testing::bendsOnBoxCorners(polylineOf(*r), g.world().boxes()) > 0) {
                    ++framesOnFerry;
                    if (firstOnFerry < 0)
                        firstOnFerry = static_cast<long long>(g.frame()), startX = g.platforms()[0].position.x;
                    ferryTravel = g.platforms()[0].position.x - startX;
                }
        }
        EXPECT_GE(framesOnFerry, 60) << "the line rides the ferry's corner for a second or more";
        EXPECT_GE(ferryTravel, 64.0f) << "the bend moved with the ferry";
        EXPECT_TRUE(g.goalReached());
        EXPECT_EQ(g.stats().falls, 0u);
        EXPECT_EQ(g.stats().cuts, 0u);
        std::printf("[ level6%s ] line bent on the ferry's corner for %lld frames from frame %lld (the ferry moved "
                    "%.2f px meanwhile), goal at frame %lld\n",
                    ext, framesOnFerry, firstOnFerry, static_cast<double>(ferryTravel), g.goalFrame());
    }
}

TEST(GameKeys, OneTableForTheReplayLettersTheWindowAndTheReadme) {
    // The replay letters are the table's.
    for (std::size_t i = 0; i < kButtons.size(); ++i) {
        auto in = inputFromKeys(std::string(1, kButtons[i].letter));
        ASSERT_TRUE(in.ok()) << kButtons[i].letter;
        EXPECT_EQ(in.value().bits, kButtons[i].button);
        EXPECT_EQ(keysOf(in.value()), std::string(1, kButtons[i].letter));
    }
    // The README's key table has one row per button, with the same key, letter and meaning.
    std::ifstream in(kSource + "/README.md");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string readme = ss.str();
    for (const auto& b : kButtons) {
        const std::string row =
            "| " + std::string(b.keyLabel) + " | `" + std::string(1, b.letter) + "` | " + std::string(b.what) + " |";
        EXPECT_NE(readme.find(row), std::string::npos) << "README.md lacks the row " << row;
    }
}

TEST(ShippedLevels, ReplayIsDeterministic) {
    Game a = playRecorded("level1.tmj", "level1.replay");
    Game b = playRecorded("level1.txt", "level1.replay");
    EXPECT_EQ(a.player().position, b.player().position);
    EXPECT_EQ(a.player().velocity, b.player().velocity);
    EXPECT_EQ(a.goalFrame(), b.goalFrame());
}
