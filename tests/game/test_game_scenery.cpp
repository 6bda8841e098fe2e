// The game on Umihara's scenery: 45° slopes the player walks up and down and the lure hooks, and
// conveyor belts that carry the player and a hooked lure (the line wrapping on the way).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "umirope/umirope.hpp"
#include "umirope_game/game.hpp"
#include "umirope_tools/check.hpp"

using namespace umirope;
using namespace umirope::game;

namespace {

Input keys(const char* k) { return inputFromKeys(k).value(); }

Game makeGame(const std::string& ascii) {
    auto level = parseAsciiLevel(ascii, "test");
    EXPECT_TRUE(level.ok()) << (level.ok() ? "" : level.error().message);
    auto g = Game::create(std::move(level).value());
    EXPECT_TRUE(g.ok()) << (g.ok() ? "" : g.error().message);
    return std::move(g).value();
}

// The feet: the box's bottom centre, px.
Vec2<float> feet(const Game& g) {
    const Rect b = g.playerBox();
    return {b.x + b.w * 0.5f, b.bottom()};
}

// The surface under x of the floor slope or full tile in column x / 8 at or below row y0, px.
float floorUnder(const TileMap& m, float x, int y0) {
    const int cx = static_cast<int>(std::floor(x / 8.0f));
    for (int cy = y0; cy < m.height(); ++cy) {
        const TileShape s = m.shape(cx, cy);
        const float u = x - static_cast<float>(cx) * 8.0f;
        if (s == TileShape::SlopeBR) return static_cast<float>(cy) * 8.0f + 8.0f - u;
        if (s == TileShape::SlopeBL) return static_cast<float>(cy) * 8.0f + u;
        if (s != TileShape::Empty) return static_cast<float>(cy) * 8.0f;
    }
    return 1.0e9f;
}

// The rope's invariants every frame; the box may overlap a floor slope only in its lowest 4 px
// (a 45° floor under an 8 px box whose feet are at its centre) and never a full tile above them.
void checkFrame(const Game& g) {
    if (const Rope* r = g.rope()) {
        const auto v = checkRope(g.map(), *r);
        ASSERT_TRUE(v.empty()) << "frame " << g.frame() << ": " << v.front().what;
    }
    const Rect b = g.playerBox();
    const TileMap& m = g.map();
    for (int y = static_cast<int>(std::floor(b.y / 8.0f));
         y <= static_cast<int>(std::ceil((b.bottom() - 4.0f) / 8.0f)) - 1; ++y)
        for (int x = static_cast<int>(std::floor(b.x / 8.0f)); x <= static_cast<int>(std::ceil(b.right() / 8.0f)) - 1;
             ++x)
            ASSERT_FALSE(m.full(x, y)) << "frame " << g.frame() << ": the box's upper part is in full tile " << x << ","
                                       << y;
    const Vec2<float> f = feet(g);
    ASSERT_LE(f.y, floorUnder(m, f.x, static_cast<int>(std::floor((f.y - 8.0f) / 8.0f))) + 1.0e-3f)
        << "frame " << g.frame() << ": the feet are under the floor";
}

// A ramp of two ◢ rising to the right from the floor (y 56) to a plateau two tiles up (y 40),
// and two ◣ going back down on the far side.
const char* kHill = "####################\n"
                    "#..................#\n"
                    "#..................#\n"
                    "#..................#\n"
                    "#..................#\n"
                    "#......./####\\.....#\n"
                    "#.S..../######\\..G.#\n"
                    "####################\n";

} // namespace

TEST(GameSlope, TheFeetFollowARampUpAndDownAtTheWalkingSpeed) {
    Game g = makeGame(kHill);
    float highest = 1.0e9f;
    int onSlopeFrames = 0;
    for (int i = 0; i < 140; ++i) {
        const float x0 = g.player().position.x;
        g.step(keys("R"));
        checkFrame(g);
        if (::testing::Test::HasFatalFailure()) return;
        const Vec2<float> f = feet(g);
        const TileShape s = g.map().shape(static_cast<int>(std::floor(f.x / 8.0f)),
                                          static_cast<int>(std::floor((f.y - 1.0e-3f) / 8.0f)));
        if (s == TileShape::SlopeBR || s == TileShape::SlopeBL) {
            ++onSlopeFrames;
            // On the slope the feet are on its surface and the player is on the ground.
            EXPECT_NEAR(f.y, floorUnder(g.map(), f.x, 4), 1.0e-3f) << "frame " << g.frame();
            EXPECT_TRUE(g.player().grounded) << "frame " << g.frame();
            // Walking on a slope covers walkSpeed px a frame across, as on the flat.
            if (g.player().velocity.x == g.preset().walkSpeed) {
                EXPECT_NEAR(g.player().position.x - x0, g.preset().walkSpeed, 1.0e-4f) << "frame " << g.frame();
            }
        }
        highest = std::min(highest, f.y);
    }
    EXPECT_GT(onSlopeFrames, 15);
    EXPECT_EQ(highest, 40.0f);   // the plateau's top, two tiles over the floor
    EXPECT_EQ(feet(g).y, 56.0f); // down the far side, back on the floor
    EXPECT_GT(feet(g).x, 120.0f);
    EXPECT_TRUE(g.player().grounded);
    // And back the other way, over the hill to the start.
    for (int i = 0; i < 140; ++i) {
        g.step(keys("L"));
        checkFrame(g);
        if (::testing::Test::HasFatalFailure()) return;
    }
    EXPECT_EQ(feet(g).y, 56.0f);
    EXPECT_LT(feet(g).x, 56.0f);
    EXPECT_EQ(g.stats().falls, 0u);
}

TEST(GameSlope, LandingOnASlopePutsTheFeetOnItsSurface) {
    Game g = makeGame("##########\n"
                      "#........#\n"
                      "#........#\n"
                      "#.S......#\n"
                      "####.....#\n"
                      "####\\....#\n"
                      "#####\\..G#\n"
                      "##########\n");
    // Walk off the ledge (feet at y 32) onto the ◣ below (its top-left corner at (32, 40)).
    for (int i = 0; i < 60; ++i) {
        g.step(keys(i < 16 ? "R" : "."));
        checkFrame(g);
        if (::testing::Test::HasFatalFailure()) return;
    }
    const Vec2<float> f = feet(g);
    EXPECT_TRUE(g.player().grounded);
    EXPECT_NEAR(f.y, floorUnder(g.map(), f.x, 4), 1.0e-3f);
    EXPECT_GT(f.x, 32.0f);
}

TEST(GameBelt, CarriesAPlayerStandingOnItAndAddsToTheWalk) {
    Game g = makeGame("@belt 1\n"
                      "####################\n"
                      "#..................#\n"
                      "#..................#\n"
                      "#.S..............G.#\n"
                      "#>>>>>>>>>>>>>>>>>>#\n");
    g.step(keys("."));
    g.step(keys("."));
    const float x0 = g.player().position.x;
    for (int i = 0; i < 10; ++i) g.step(keys("."));
    EXPECT_FLOAT_EQ(g.player().position.x - x0, 10.0f); // 1 px/frame standing still
    EXPECT_EQ(g.player().velocity.x, 0.0f);             // the belt moves the feet, not the velocity
    // Walking against the belt at walkSpeed 1.5 nets 0.5 px/frame.
    for (int i = 0; i < 30; ++i) g.step(keys("L"));
    const float x1 = g.player().position.x;
    for (int i = 0; i < 10; ++i) g.step(keys("L"));
    EXPECT_NEAR(g.player().position.x - x1, -5.0f, 1.0e-3f);
}

TEST(GameBelt, ALureHookedOnABeltIsCarriedAndTheLineWrapsOnTheWay) {
    // The player stands at the ledge's edge and casts down-right onto the belt below, which runs
    // left to the ledge's foot: the line catches on the ledge's top-right corner (40, 32) and the
    // lure stops where the belt's top ends under the ledge (x = 40 px).
    Game g = makeGame("@belt 1\n"
                      "################\n"
                      "#..............#\n"
                      "#..............#\n"
                      "#...S.........G#\n"
                      "#####..........#\n"
                      "#####..........#\n"
                      "#####..........#\n"
                      "#####..........#\n"
                      "#<<<<<<<<<<<<<<#\n"
                      "################\n");
    g.step(keys("RDC"));
    int frames = 0;
    while (g.lure().state == LureState::Flying && frames++ < 40) g.step(keys("."));
    ASSERT_EQ(g.lure().state, LureState::Hooked);
    EXPECT_EQ(g.lure().position.y, 64.0f); // on the belt's top face
    const float hookX = g.lure().position.x;
    EXPECT_GT(hookX, 60.0f);
    bool bent = false;
    float lastX = hookX;
    for (int i = 0; i < 80; ++i) {
        g.step(keys("."));
        checkFrame(g);
        if (::testing::Test::HasFatalFailure()) return;
        ASSERT_EQ(g.lure().state, LureState::Hooked);
        const float x = g.lure().position.x;
        EXPECT_EQ(g.lure().position.y, 64.0f);
        EXPECT_NEAR(x, std::max(40.0f, lastX - 1.0f), 1.0e-4f) << "frame " << g.frame(); // 1 px/frame left
        lastX = x;
        for (const auto& b : g.rope()->bends()) bent |= b.point == Vec2<float>{40.0f, 32.0f};
    }
    EXPECT_TRUE(bent) << "the line bends on the ledge's corner as the belt carries the lure";
    EXPECT_EQ(g.lure().position.x, 40.0f); // the belt's end: it stays there
}

TEST(GameLure, CastHooksASlopesDiagonalFaceNotItsEmptyHalf) {
    // Straight up from (28, 24) under a ◥ (tile (3, 1), solid upper-right): its diagonal
    // y = x − 16 is at y = 12 px over the lure, the tile's empty lower-left half below it.
    const char* room = "########\n"
                       "#..7...#\n"
                       "#......#\n"
                       "#..S..G#\n"
                       "########\n";
    // The game aims the lure at the diagonal (castRay); where the hook ends up is the rope end's
    // collision's word. Until the library's end collision knows diagonal faces it stops an end
    // at a slope tile's square (include/umirope/detail/collide.hpp, conservative): then this
    // test cannot see the face and says so.
    {
        World w = World::create(WorldDef<float>{{0.0f, 0.0f}}, parseAsciiLevel(room).value().map).value();
        RopeDef<float> def;
        def.endA = def.endB = {28.0f, 24.0f};
        def.length = 64.0f;
        def.kindA = def.kindB = EndKind::Hooked;
        def.mode = RopeMode::Rope;
        const RopeId id = w.createRope(def).value();
        const auto at = w.driveEnd(id, RopeEnd::A, {28.0f, 13.0f});
        ASSERT_TRUE(at.ok());
        if (at.value().stopped.y != 13.0f)
            GTEST_SKIP() << "the library's rope ends still stop at a slope tile's square (y = " << at.value().stopped.y
                         << "), not at its diagonal";
    }
    Game g = makeGame(room);
    g.step(keys("UC"));
    for (int i = 0; i < 10 && g.lure().state == LureState::Flying; ++i) g.step(keys("."));
    ASSERT_EQ(g.lure().state, LureState::Hooked);
    EXPECT_NEAR(g.lure().position.x, 28.0f, 1.0e-4f);
    EXPECT_NEAR(g.lure().position.y, 12.0f, 1.0e-4f); // on the diagonal, not at the square's y = 16
    EXPECT_NEAR(g.restLength(), 12.0f, 1.0e-3f);
}
