// Pictures of the game (render/game, issue 19): `umirope play --png/--gif` of the shipped wrap
// replays show the line where the simulation, recomputed here from the same level and inputs,
// has it; the tiles come from levels/tiles.png; the sea fills the pits; the door, the sprites;
// whole-number scales stay pixel-crisp; `umirope render 3` draws the game.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <stb/stb_image.h>

#include "support/cli_run.hpp"
#include "umirope_game/game.hpp"
#include "umirope_game/input.hpp"
#include "umirope_game/level.hpp"
#include "umirope_render/canvas.hpp"
#include "umirope_render/game_view.hpp"
#include "umirope_render/scenes.hpp"

using namespace umirope;
using namespace umirope::render;

namespace {

const std::string kSource = UMIROPE_SOURCE_DIR;

Image loadPng(const std::string& path) {
    Image img;
    int comp = 0;
    stbi_uc* px = stbi_load(path.c_str(), &img.width, &img.height, &comp, 4);
    if (!px) return img;
    img.rgba.assign(px, px + static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4);
    stbi_image_free(px);
    return img;
}

bool sameRgb(Color a, Color b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

float segmentDistance(Vec2<float> p, Vec2<float> a, Vec2<float> b) {
    const Vec2<float> d = b - a;
    const float len2 = dot(d, d);
    float t = len2 > 0.0f ? dot(p - a, d) / len2 : 0.0f;
    t = std::fmax(0.0f, std::fmin(1.0f, t));
    const Vec2<float> q = a + d * t - p;
    return std::sqrt(dot(q, q));
}

// Level N played headless here from its wrap replay, for frames frames.
game::Game playHere(int n, long long frames) {
    const std::string name = "level" + std::to_string(n);
    auto level = game::loadLevel(kSource + "/levels/" + name + ".tmj");
    EXPECT_TRUE(level.ok());
    auto replay = game::loadReplay(kSource + "/levels/" + name + ".wrap.replay");
    EXPECT_TRUE(replay.ok());
    game::Game g = game::Game::create(std::move(level).value()).value();
    for (long long f = 0; f < frames; ++f)
        g.step(f < static_cast<long long>(replay.value().frames.size())
                   ? replay.value().frames[static_cast<std::size_t>(f)]
                   : game::Input{});
    return g;
}

game::Game freshLevel(const std::string& file) {
    auto level = game::loadLevel(kSource + "/levels/" + file);
    EXPECT_TRUE(level.ok());
    return game::Game::create(std::move(level).value()).value();
}

} // namespace

TEST(GamePicture, ShippedWrapReplaysShowTheLineWhereTheSimulationHasIt) {
    // A frame of each wrap replay where the line is bent round a corner (tools/pictures draws
    // these): the PNG at scale 2 shows fishing-line pixels along every segment and none away
    // from the line.
    const struct {
        int level;
        long long frame;
    } shots[] = {{1, 80}, {2, 360}, {3, 870}, {4, 145}, {5, 95}, {6, 100}};
    for (const auto& shot : shots) {
        SCOPED_TRACE("level " + std::to_string(shot.level) + " frame " + std::to_string(shot.frame));
        const std::string png = umirope::testing::tempFilePath("umirope_game_picture_", ".png");
        const std::string name = "levels/level" + std::to_string(shot.level);
        const auto r =
            umirope::testing::runUmirope("play " + name + ".tmj --replay " + name + ".wrap.replay --frames " +
                                             std::to_string(shot.frame) + " --scale 2 --png '" + png + "' --json",
                                         kSource);
        ASSERT_EQ(r.code, 0) << r.err;
        const nlohmann::json j = nlohmann::json::parse(r.out);
        const Image img = loadPng(png);
        std::remove(png.c_str());
        ASSERT_GT(img.width, 0);
        const int k = 2;

        game::Game g = playHere(shot.level, shot.frame);
        const Vec2<int> size = levelPixels(g.level());
        EXPECT_EQ(img.width, size.x * k);
        EXPECT_EQ(img.height, size.y * k);
        std::vector<Vec2<float>> line;
        g.linePoints(line);
        ASSERT_GE(line.size(), 3u) << "the line is bent round a corner on this frame";
        ASSERT_NE(g.rope(), nullptr);
        EXPECT_GE(g.rope()->bends().size(), 1u);
        // The command's JSON says the same as the simulation here.
        ASSERT_EQ(j["rope"]["points"].size(), line.size());
        for (std::size_t i = 0; i < line.size(); ++i) {
            EXPECT_NEAR(j["rope"]["points"][i][0].get<float>(), line[i].x, 1e-3f);
            EXPECT_NEAR(j["rope"]["points"][i][1].get<float>(), line[i].y, 1e-3f);
        }

        auto pixel = [&](float x, float y, int dx, int dy) {
            return img.at((static_cast<int>(std::floor(x)) + dx) * k + k / 2,
                          (static_cast<int>(std::floor(y)) + dy) * k + k / 2);
        };
        // Along the line, away from the lure (its sprite) and the player (hers).
        int samples = 0, hits = 0;
        for (std::size_t i = 0; i + 1 < line.size(); ++i) {
            const Vec2<float> a = line[i], b = line[i + 1];
            const float len = std::sqrt(dot(b - a, b - a));
            for (float s = 0.0f; s <= len; s += 1.0f) {
                const Vec2<float> p = a + (b - a) * (len > 0.0f ? s / len : 0.0f);
                const Vec2<float> toLure = p - line.front(), toPlayer = p - line.back();
                if (std::sqrt(dot(toLure, toLure)) < 4.0f || std::sqrt(dot(toPlayer, toPlayer)) < 10.0f) continue;
                ++samples;
                bool hit = false;
                for (int dy = -1; dy <= 1 && !hit; ++dy)
                    for (int dx = -1; dx <= 1 && !hit; ++dx) hit = sameRgb(pixel(p.x, p.y, dx, dy), gameLook::kLine);
                hits += hit ? 1 : 0;
            }
        }
        EXPECT_GT(samples, 5);
        EXPECT_EQ(hits, samples) << "line samples with no fishing-line pixel within 1 px";
        int stray = 0, linePixels = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                if (!sameRgb(img.at(x, y), gameLook::kLine)) continue;
                ++linePixels;
                const Vec2<float> p{(static_cast<float>(x) + 0.5f) / k, (static_cast<float>(y) + 0.5f) / k};
                float best = 1e9f;
                for (std::size_t i = 0; i + 1 < line.size(); ++i)
                    best = std::fmin(best, segmentDistance(p, line[i], line[i + 1]));
                if (best > 1.5f) ++stray;
            }
        EXPECT_GT(linePixels, 0);
        EXPECT_EQ(stray, 0) << "fishing-line pixels away from the simulated line";
    }
}

TEST(GamePicture, GifHoldsTheFramesFromTo) {
    const std::string gif = umirope::testing::tempFilePath("umirope_game_gif_", ".gif");
    const auto r = umirope::testing::runUmirope(
        "play levels/level1.tmj --replay levels/level1.wrap.replay --from 10 --to 50 --gif-step 4 --scale 1 --gif '" +
            gif + "'",
        kSource);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("wrote    " + gif + " (480x240, 11 frames)\n"), std::string::npos) << r.out; // 10, 14, ..., 50
    const std::string bytes = umirope::testing::slurpFile(gif);
    std::remove(gif.c_str());
    ASSERT_GE(bytes.size(), 13u);
    EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
    EXPECT_EQ(static_cast<unsigned char>(bytes[6]) | (static_cast<unsigned char>(bytes[7]) << 8), 480);
    EXPECT_EQ(static_cast<unsigned char>(bytes.back()), 0x3b); // the trailer
}

TEST(GamePicture, WholeNumberScalesArePixelCrisp) {
    const std::string one = umirope::testing::tempFilePath("umirope_crisp_", ".png");
    const std::string three = umirope::testing::tempFilePath("umirope_crisp_", ".png");
    for (const auto& [path, scale] : {std::pair{one, 1}, std::pair{three, 3}}) {
        const auto r =
            umirope::testing::runUmirope("play levels/level2.tmj --replay levels/level2.wrap.replay --frames 388 "
                                         "--scale " +
                                             std::to_string(scale) + " --png '" + path + "'",
                                         kSource);
        ASSERT_EQ(r.code, 0) << r.err;
    }
    const Image a = loadPng(one), b = loadPng(three);
    std::remove(one.c_str());
    std::remove(three.c_str());
    ASSERT_EQ(b.width, a.width * 3);
    ASSERT_EQ(b.height, a.height * 3);
    int differ = 0;
    for (int y = 0; y < b.height; ++y)
        for (int x = 0; x < b.width; ++x) differ += b.at(x, y) == a.at(x / 3, y / 3) ? 0 : 1;
    EXPECT_EQ(differ, 0) << "every picture pixel is one level pixel, repeated";
}

TEST(GameLook, TilesAreDrawnFromTheTileset) {
    const Image& art = tileset();
    ASSERT_EQ(art.width, 5 * kTileArtSize) << "levels/tiles.png, compiled in: 5 tiles of 8 px";
    ASSERT_EQ(art.height, kTileArtSize);
    game::Game g = freshLevel("level1.tmj");
    const Vec2<int> size = levelPixels(g.level());
    Canvas canvas(size.x, size.y);
    drawGame(canvas, g, {0, 0});
    const TileMap& map = g.map();
    // Rock inside the floor, the grassy top of the floor, the shadowed underside of the block.
    struct Case {
        int cx, cy;
        TileArt art;
    };
    for (const Case c : {Case{5, 25, TileArt::Rock}, Case{5, 20, TileArt::RockTop}, Case{20, 11, TileArt::RockUnder},
                         Case{20, 10, TileArt::RockTop}}) {
        SCOPED_TRACE(std::to_string(c.cx) + "," + std::to_string(c.cy));
        ASSERT_TRUE(map.solid(c.cx, c.cy));
        EXPECT_EQ(tileArtFor(map, c.cx, c.cy), c.art);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                EXPECT_EQ(canvas.pixel(c.cx * 8 + x, c.cy * 8 + y), art.at(static_cast<int>(c.art) * 8 + x, y));
    }
    // A thin ledge, open above and below.
    auto thin = game::parseAsciiLevel("#####\n#S..#\n#.#G#\n#...#\n#####\n", "thin.txt");
    ASSERT_TRUE(thin.ok()) << thin.error().message;
    EXPECT_EQ(tileArtFor(thin.value().map, 2, 2), TileArt::RockLedge);
    // level2's sign: the weeds tile, its transparent pixels showing the sky.
    game::Game g2 = freshLevel("level2.tmj");
    const Vec2<int> size2 = levelPixels(g2.level());
    Canvas c2(size2.x, size2.y);
    drawGame(c2, g2, {0, 0});
    ASSERT_FALSE(g2.level().decorations.empty());
    const Vec2<int> d = g2.level().decorations.front();
    int opaque = 0;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const Color want = art.at(static_cast<int>(TileArt::Weeds) * 8 + x, y);
            const Color got = c2.pixel(d.x * 8 + x, d.y * 8 + y);
            if (want.a >= 128) {
                ++opaque;
                EXPECT_EQ(got, want);
            } else {
                EXPECT_EQ(got, gameLook::kSky);
            }
        }
    EXPECT_GT(opaque, 8);
}

TEST(GameLook, TheSeaFillsThePitsFromOneTileBelowTheFloor) {
    game::Game g1 = freshLevel("level1.tmj");
    ASSERT_TRUE(seaLevel(g1.map()).has_value());
    EXPECT_EQ(*seaLevel(g1.map()), 168);              // the floor's top is y = 160
    EXPECT_TRUE(inSea(g1.map(), {13 * 8 + 4, 200}));  // the small gap
    EXPECT_TRUE(inSea(g1.map(), {200, 230}));         // the big gap
    EXPECT_FALSE(inSea(g1.map(), {13 * 8 + 4, 150})); // above the surface
    EXPECT_FALSE(inSea(g1.map(), {40, 200}));         // inside the floor
    EXPECT_FALSE(seaLevel(freshLevel("level3.tmj").map()).has_value()) << "level 3 has no pit";
    const Vec2<int> size = levelPixels(g1.level());
    Canvas canvas(size.x, size.y);
    drawGame(canvas, g1, {0, 0});
    int water = 0, pit = 0;
    for (int y = 170; y < size.y; ++y)
        for (int x = 20 * 8; x < 32 * 8; ++x) {
            ++pit;
            const Color c = canvas.pixel(x, y);
            water += sameRgb(c, gameLook::kWater) || sameRgb(c, gameLook::kWaterDeep) ? 1 : 0;
        }
    EXPECT_EQ(water, pit);
    int foam = 0;
    for (int x = 20 * 8; x < 32 * 8; ++x) foam += sameRgb(canvas.pixel(x, 168), gameLook::kFoam) ? 1 : 0;
    EXPECT_GT(foam, 20) << "the surface";
}

TEST(GameLook, TheDoorThePlayerAndTheLureAreDrawnWhereTheyAre) {
    game::Game g = playHere(1, 40); // lure flying, player walking
    const Vec2<int> size = levelPixels(g.level());
    Canvas canvas(size.x, size.y);
    drawGame(canvas, g, {0, 0});
    const game::Rect door = g.level().goal;
    int leaf = 0, knob = 0, frame = 0;
    for (int y = static_cast<int>(door.y); y < static_cast<int>(door.bottom()); ++y)
        for (int x = static_cast<int>(door.x); x < static_cast<int>(door.right()); ++x) {
            const Color c = canvas.pixel(x, y);
            leaf += sameRgb(c, gameLook::kDoor) || sameRgb(c, gameLook::kDoorPanel) ? 1 : 0;
            knob += sameRgb(c, gameLook::kDoorKnob) ? 1 : 0;
            frame += sameRgb(c, gameLook::kDoorFrame) ? 1 : 0;
        }
    EXPECT_GT(leaf, 150) << "a door leaf with panels";
    EXPECT_GE(knob, 2) << "a knob";
    EXPECT_GT(frame, 40) << "a frame";
    // The player's sprite covers her box: none of its pixels is the sky, and it has her colours.
    const game::Rect box = g.playerBox();
    int sky = 0, pink = 0;
    for (int y = static_cast<int>(box.y); y < static_cast<int>(box.bottom()); ++y)
        for (int x = static_cast<int>(box.x); x < static_cast<int>(box.right()); ++x) {
            const Color c = canvas.pixel(x, y);
            sky += sameRgb(c, gameLook::kSky) ? 1 : 0;
            pink += sameRgb(c, Color{236, 96, 140}) ? 1 : 0;
        }
    EXPECT_GT(pink, 10);
    EXPECT_LT(sky, static_cast<int>(box.w * box.h)) << "the sprite is there";
    ASSERT_EQ(g.lure().state, game::LureState::Flying);
    const Color tip = canvas.pixel(static_cast<int>(std::floor(g.lure().position.x)),
                                   static_cast<int>(std::floor(g.lure().position.y)));
    EXPECT_TRUE(sameRgb(tip, Color{232, 48, 48}) || sameRgb(tip, Color{255, 236, 236})) << "the lure's red float";
}

TEST(RenderScene, SceneThreeDrawsTheGame) {
    const std::string png = umirope::testing::tempFilePath("umirope_render3_", ".png");
    const std::string json = umirope::testing::tempFilePath("umirope_render3_", ".json");
    const auto r =
        umirope::testing::runUmirope("render 3 --frames 80 --scale 1 --input apps/demo/scripts/game_cast.txt --png '" +
                                         png + "' --json '" + json + "'",
                                     kSource);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("scene 3 (game): 80 frames\n"), std::string::npos) << r.out;
    const std::string text = umirope::testing::slurpFile(json);
    const nlohmann::json j = nlohmann::json::parse(text);
    // One line, as nlohmann writes it: keys in the documented order, numbers to 1/1000 in their
    // shortest form (docs/cli.md, "Rope traces").
    EXPECT_EQ(text, nlohmann::ordered_json::parse(text).dump() + "\n");
    EXPECT_NE(text.find("[[128.0,89.312],[128.0,96.0],"), std::string::npos) << text;
    const Image img = loadPng(png);
    std::remove(png.c_str());
    std::remove(json.c_str());
    ASSERT_EQ(j["ropes"].size(), 1u);
    EXPECT_EQ(j["ropes"][0]["name"], "line");
    const auto& pts = j["ropes"][0]["points"];
    ASSERT_EQ(pts.size(), 3u) << "the script bends the line round the block's corner";
    EXPECT_EQ(pts[1][0].get<float>(), 128.0f); // the block's lower-left corner, world px
    EXPECT_EQ(pts[1][1].get<float>(), 96.0f);
    // The line on the screen, through the view the scene used.
    const Vec2<float> off{j["ropes"][0]["view"]["offset"][0].get<float>(),
                          j["ropes"][0]["view"]["offset"][1].get<float>()};
    ASSERT_EQ(img.width, kScreenWidth);
    int hits = 0;
    for (int i = 0; i < 2; ++i) {
        const Vec2<float> a{pts[i][0].get<float>(), pts[i][1].get<float>()},
            b{pts[i + 1][0].get<float>(), pts[i + 1][1].get<float>()};
        const Vec2<float> m = (a + b) * 0.5f + off;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                hits +=
                    sameRgb(img.at(static_cast<int>(m.x) + dx, static_cast<int>(m.y) + dy), gameLook::kLine) ? 1 : 0;
    }
    EXPECT_GE(hits, 2) << "fishing line at the middle of both segments";
    // Tiles from the tileset, not a note: count rock pixels.
    int rock = 0;
    const Color stone = tileset().at(1, 1);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) rock += sameRgb(img.at(x, y), stone) ? 1 : 0;
    EXPECT_GT(rock, 1000);
}

TEST(RenderScene, SceneThreeRefusesALevelThatDoesNotLoad) {
    const auto r = umirope::testing::runUmirope("render 3 --level /nonexistent/level.tmj --png /tmp/never.png");
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err.rfind("umirope: /nonexistent/level.tmj", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
    const auto other = umirope::testing::runUmirope("render 2 --level '" + kSource + "/levels/level1.tmj'");
    EXPECT_EQ(other.code, 2);
    EXPECT_NE(other.err.find("render --level: must be given with scene 3 (the game) only"), std::string::npos)
        << other.err;
}

TEST(GameLook, SlopesAreTrianglesAndBeltStripesMove) {
    // A ◢ at (2, 2) and a belt at (1..4, 3) moving right at 1 px/frame.
    auto level = game::parseAsciiLevel("######\n#....#\n#S/.G#\n#>>>>#\n######\n", "look.txt");
    ASSERT_TRUE(level.ok()) << level.error().message;
    game::Game g = game::Game::create(std::move(level).value()).value();
    const Vec2<int> size = levelPixels(g.level());
    Canvas before(size.x, size.y);
    drawGame(before, g, {0, 0});
    // The slope: sky in its open upper-left half, rock in its lower-right half.
    EXPECT_EQ(before.pixel(2 * 8 + 1, 2 * 8 + 1), gameLook::kSky);
    EXPECT_NE(before.pixel(2 * 8 + 6, 2 * 8 + 6), gameLook::kSky);
    EXPECT_EQ(before.pixel(2 * 8 + 4, 2 * 8 + 4), gameLook::kSlopeFace); // on the diagonal
    // The belt's stripes: two frames later they have moved 2 px, half their 4 px period.
    int stripes = 0, moved = 0;
    g.step(game::Input{});
    g.step(game::Input{});
    Canvas after(size.x, size.y);
    drawGame(after, g, {0, 0});
    for (int x = 3 * 8; x < 4 * 8; ++x) {
        stripes += before.pixel(x, 3 * 8 + 2) == gameLook::kBeltLight ? 1 : 0;
        moved += before.pixel(x, 3 * 8 + 2) == after.pixel(x, 3 * 8 + 2) ? 0 : 1;
    }
    EXPECT_EQ(stripes, 4); // half of the tile's 8 columns
    EXPECT_EQ(moved, 8);   // every column swapped dark and light
}
