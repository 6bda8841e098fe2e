// Scripted-input tests of the gameplay layer, one per mechanic. Every run checks the rope's wrap
// invariants on every frame with the independent checker (umirope_tools/check.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "umirope_game/game.hpp"
#include "umirope_tools/check.hpp"

using namespace umirope;
using namespace umirope::game;

namespace {

Input keys(const char* k) { return inputFromKeys(k).value(); }

/// A script: runs of (frames, keys), as in a replay file.
struct Run {
    int frames;
    const char* keys;
};

Game makeGame(const std::string& ascii, const Preset& preset = umiharaPreset()) {
    auto level = parseAsciiLevel(ascii, "test");
    EXPECT_TRUE(level.ok()) << (level.ok() ? "" : level.error().message);
    auto g = Game::create(std::move(level).value(), preset);
    EXPECT_TRUE(g.ok()) << (g.ok() ? "" : g.error().message);
    return std::move(g).value();
}

/// Checks what must hold on every frame: the box is out of every solid tile, and the rope
/// (when there is one) keeps its wrap invariants.
void checkFrame(const Game& g) {
    const Rect b = g.playerBox();
    const TileMap& m = g.map();
    const float ts = static_cast<float>(m.tileSize());
    for (int y = static_cast<int>(std::floor(b.y / ts)); y <= static_cast<int>(std::ceil(b.bottom() / ts)) - 1; ++y)
        for (int x = static_cast<int>(std::floor(b.x / ts)); x <= static_cast<int>(std::ceil(b.right() / ts)) - 1; ++x)
            ASSERT_FALSE(m.solid(x, y)) << "frame " << g.frame() << ": the player's box overlaps solid tile " << x
                                        << "," << y;
    if (const Rope* r = g.rope()) {
        const auto violations = checkRope(m, *r);
        ASSERT_TRUE(violations.empty()) << "frame " << g.frame() << ": " << violations.front().what;
    }
}

/// Steps the game through a script, checking every frame; `each` sees the game after each frame.
template <class F>
void play(Game& g, const std::vector<Run>& script, F each) {
    for (const Run& r : script)
        for (int i = 0; i < r.frames; ++i) {
            g.step(keys(r.keys));
            checkFrame(g);
            if (::testing::Test::HasFatalFailure()) return;
            each(g);
        }
}
void play(Game& g, const std::vector<Run>& script) {
    play(g, script, [](const Game&) {});
}

// A room with a ceiling 32 px above the player's centre.
const char* kLowRoom = "##########\n"
                       "#........#\n"
                       "#........#\n"
                       "#........#\n"
                       "#........#\n"
                       "#...S..G.#\n"
                       "##########\n";

// Two ledges 96 px apart (12 tiles) under a ceiling block: the swing course.
std::string swingCourse() {
    std::vector<std::string> g(30, std::string(44, '.'));
    auto fill = [&](int x0, int y0, int x1, int y1) {
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) g[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = '#';
    };
    fill(0, 0, 43, 1);
    fill(0, 0, 0, 29);
    fill(43, 0, 43, 29);
    fill(0, 20, 19, 29);  // near ledge, its edge at x = 160 px
    fill(16, 10, 36, 11); // ceiling block, bottom face at y = 96 px
    fill(32, 20, 42, 29); // far ledge from x = 256 px
    g[19][14] = 'S';
    g[19][40] = 'G';
    std::string s;
    for (auto& r : g) s += r + "\n";
    return s;
}

} // namespace

TEST(GameLure, CastHooksACeiling) {
    Game g = makeGame(kLowRoom);
    const Vec2<float> anchor = g.playerAnchor();
    int hookedAt = -1;
    play(g, {{1, "UC"}, {20, "."}}, [&](const Game& s) {
        if (hookedAt < 0 && s.lure().state == LureState::Hooked) hookedAt = static_cast<int>(s.frame());
    });
    ASSERT_EQ(g.lure().state, LureState::Hooked);
    EXPECT_EQ(g.lure().platform, -1);
    EXPECT_FLOAT_EQ(g.lure().position.y, 8.0f); // the ceiling's bottom face
    EXPECT_FLOAT_EQ(g.lure().position.x, anchor.x);
    // 32 px at 4 px/frame: 8 frames of flight.
    EXPECT_EQ(hookedAt, 8);
    EXPECT_NEAR(g.restLength(), 32.0f, 1e-3f);
    EXPECT_EQ(g.stats().hooks, 1u);
}

TEST(GameLure, CastThatMeetsNothingComesBackAtMaximumLength) {
    std::string room = "##########\n";
    for (int i = 0; i < 38; ++i) room += "#........#\n";
    room += "#...S..G.#\n##########\n";
    Game g = makeGame(room);
    const Preset k = umiharaPreset();
    float longest = 0.0f;
    int turnedAt = -1, backAt = -1;
    std::vector<Vec2<float>> line;
    play(g, {{1, "UC"}, {60, "."}}, [&](const Game& s) {
        s.linePoints(line);
        float len = 0.0f;
        for (std::size_t i = 1; i < line.size(); ++i)
            len += std::sqrt(dot(line[i] - line[i - 1], line[i] - line[i - 1]));
        longest = std::max(longest, len);
        if (turnedAt < 0 && s.lure().state == LureState::Returning) turnedAt = static_cast<int>(s.frame());
        if (turnedAt >= 0 && backAt < 0 && s.lure().state == LureState::Idle) backAt = static_cast<int>(s.frame());
    });
    EXPECT_EQ(g.lure().state, LureState::Idle);
    EXPECT_EQ(g.stats().hooks, 0u);
    EXPECT_EQ(g.stats().misses, 1u);
    EXPECT_GE(longest, k.maxLine);
    EXPECT_LT(longest, k.maxLine + k.castSpeed);
    EXPECT_EQ(turnedAt, 26);          // 104 px out at 4 px/frame
    EXPECT_EQ(backAt - turnedAt, 13); // and back at 8 px/frame
}

TEST(GameRope, SwingFromACeilingCarriesThePlayerOverAGapAJumpCannotCross) {
    const std::string course = swingCourse();
    const float farLedge = 256.0f, ledgeTop = 160.0f;
    // Jumps: run right and jump on every frame from standing to past the edge; none lands on
    // the far ledge. Track how far right the box gets while still at ledge height.
    float bestJumpReach = 0.0f;
    for (int jumpFrame = 0; jumpFrame <= 40; ++jumpFrame) {
        Game g = makeGame(course);
        float reach = 0.0f;
        bool landedFar = false;
        play(g, {{jumpFrame, "R"}, {1, "RJ"}, {90, "R"}}, [&](const Game& s) {
            const Rect b = s.playerBox();
            if (b.bottom() <= ledgeTop && s.stats().falls == 0) reach = std::max(reach, b.right());
            if (s.player().grounded && b.x >= farLedge - b.w && s.stats().falls == 0) landedFar = true;
        });
        EXPECT_FALSE(landedFar) << "a jump on frame " << jumpFrame << " crossed the gap";
        bestJumpReach = std::max(bestJumpReach, reach);
    }
    EXPECT_LT(bestJumpReach, farLedge);

    // The swing: cast up-right at the ceiling block while running, swing out, let go.
    Game g = makeGame(course);
    bool landedFar = false;
    float landingX = 0.0f;
    int bendsSeen = 0;
    play(g, {{20, "R"}, {1, "RUC"}, {50, "R"}, {1, "RX"}, {60, "."}}, [&](const Game& s) {
        if (s.rope()) bendsSeen = std::max(bendsSeen, static_cast<int>(s.rope()->bends().size()));
        if (!landedFar && s.player().grounded && s.playerBox().x >= farLedge - s.playerBox().w) {
            landedFar = true;
            landingX = s.playerBox().x;
        }
    });
    EXPECT_EQ(g.stats().hooks, 1u);
    EXPECT_EQ(g.stats().falls, 0u);
    EXPECT_TRUE(landedFar);
    EXPECT_GE(landingX, farLedge - 8.0f);
    std::printf("[ swing ] best jump reaches x = %.1f px (far ledge at %.0f); the swing lands at x = %.1f px\n",
                static_cast<double>(bestJumpReach), static_cast<double>(farLedge), static_cast<double>(landingX));
}

TEST(GameRope, LineWrapsAroundACornerAndUnwrapsWalkingBack) {
    // Hook the left face of a block hanging from the ceiling, then walk right under it paying
    // out line: the line bends on the block's bottom-left corner (80, 64) and straightens again
    // on the way back.
    std::string room = "##############################\n";
    for (int i = 0; i < 7; ++i) room += "#.........##.................#\n";
    room += "#............................#\n"
            "#............................#\n"
            "#...S.......................G#\n"
            "##############################\n";
    Game g = makeGame(room);
    play(g, {{1, "RUC"}, {20, "."}});
    ASSERT_EQ(g.lure().state, LureState::Hooked);
    EXPECT_FLOAT_EQ(g.lure().position.x, 80.0f); // the block's left face
    std::size_t most = 0;
    Vec2<float> bend{};
    play(g, {{60, "RD"}}, [&](const Game& s) {
        if (s.rope()->bends().size() > most) {
            most = s.rope()->bends().size();
            bend = s.rope()->bends().front().point;
        }
    });
    EXPECT_GT(g.playerBox().x, 110.0f);
    ASSERT_EQ(most, 1u);
    EXPECT_EQ(bend, (Vec2<float>{80.0f, 64.0f}));
    EXPECT_EQ(g.rope()->bends().size(), 1u);
    play(g, {{70, "L"}});
    EXPECT_LT(g.playerBox().x, 70.0f);
    EXPECT_EQ(g.rope()->bends().size(), 0u);
    EXPECT_GE(g.rope()->stats().unwraps, 1u);
}

TEST(GameRope, ReelingInLiftsThePlayer) {
    std::string room = "##########\n";
    for (int i = 0; i < 9; ++i) room += "#........#\n";
    room += "#...S..G.#\n##########\n"; // ceiling face y = 8, feet at y = 88: 72 px between
    Game g = makeGame(room);
    play(g, {{1, "UC"}, {20, "."}});
    ASSERT_EQ(g.lure().state, LureState::Hooked);
    const float feet = g.playerBox().bottom();
    const float rest = g.restLength();
    ASSERT_TRUE(g.player().grounded);
    float highest = feet;
    play(g, {{60, "U"}}, [&](const Game& s) { highest = std::min(highest, s.playerBox().bottom()); });
    EXPECT_FLOAT_EQ(g.restLength(), umiharaPreset().minLine);
    EXPECT_LT(g.restLength(), rest);
    EXPECT_FALSE(g.player().grounded);
    EXPECT_LT(highest, feet - 40.0f); // lifted by more than 40 px
    EXPECT_GE(g.playerBox().y, 8.0f); // and never into the ceiling
    std::printf("[ reel ] feet rose from y = %.1f to y = %.1f px\n", static_cast<double>(feet),
                static_cast<double>(highest));
}

TEST(GameRope, StretchedReleaseFlingsFartherThanASlackRelease) {
    // A long hall: the player hooks the ceiling up and to the right, then jumps on the same
    // frame and lets go on the same frame in both runs. The stretched run reels in (the rest
    // length shrinks, the spring pulls); the slack run pays line out. Only the spring differs.
    std::string room = "############################################################\n";
    for (int i = 0; i < 8; ++i) room += "#..........................................................#\n";
    room += "#...S...................................................G..#\n";
    room += "############################################################\n";
    auto fling = [&](const char* reel, float* releaseSpeed, float* stretchAtRelease) {
        Game g = makeGame(room);
        play(g, {{1, "RUC"}, {30, "."}});
        EXPECT_EQ(g.lure().state, LureState::Hooked);
        const float startX = g.playerBox().x;
        play(g, {{14, reel}});
        *stretchAtRelease = g.stretch();
        play(g, {{1, "X"}});
        *releaseSpeed = std::sqrt(dot(g.player().velocity, g.player().velocity));
        // Fly until landing.
        for (int i = 0; i < 200 && !g.player().grounded; ++i) {
            g.step(Input{});
            checkFrame(g);
        }
        EXPECT_TRUE(g.player().grounded);
        return g.playerBox().x - startX;
    };
    float vStretched = 0, vSlack = 0, sStretched = 0, sSlack = 0;
    const float stretched = fling("U", &vStretched, &sStretched);
    const float slack = fling("D", &vSlack, &sSlack);
    EXPECT_GT(sStretched, 10.0f);
    EXPECT_EQ(sSlack, 0.0f);
    EXPECT_GT(stretched, slack + 32.0f);
    EXPECT_GT(vStretched, vSlack);
    std::printf("[ fling ] stretched: %.1f px of stretch, %.2f px/frame at release, lands %.1f px away; "
                "slack: %.2f px/frame, %.1f px\n",
                static_cast<double>(sStretched), static_cast<double>(vStretched), static_cast<double>(stretched),
                static_cast<double>(vSlack), static_cast<double>(slack));
}

TEST(GamePlatform, HookOnAMovingPlatformFollowsIt) {
    const std::string room = "################################\n"
                             "#..............................#\n"
                             "#..............................#\n"
                             "#...PPPP.......................#\n"
                             "#..............................#\n"
                             "#..............................#\n"
                             "#..............................#\n"
                             "#..............................#\n"
                             "#.....S......................G.#\n"
                             "################################\n"
                             "@path 0 4,3 20,3 speed 0.5\n";
    Game g = makeGame(room);
    const float startX = g.playerBox().x;
    Vec2<float> firstHook{};
    int hookedFrames = 0;
    play(g, {{1, "UC"}, {120, "."}}, [&](const Game& s) {
        if (s.lure().state != LureState::Hooked) return;
        ASSERT_EQ(s.lure().platform, 0);
        const Platform& p = s.platforms()[0];
        const Vec2<float> expected = p.position + s.lure().offset;
        ASSERT_NEAR(s.rope()->endA().position.x, expected.x, 1e-3f) << "frame " << s.frame();
        ASSERT_NEAR(s.rope()->endA().position.y, expected.y, 1e-3f) << "frame " << s.frame();
        if (hookedFrames++ == 0) firstHook = s.rope()->endA().position;
    });
    ASSERT_GT(hookedFrames, 100);
    EXPECT_FLOAT_EQ(g.lure().offset.y, 8.0f); // on the platform's bottom face
    EXPECT_GT(g.rope()->endA().position.x - firstHook.x, 50.0f);
    EXPECT_GT(g.playerBox().x - startX, 20.0f); // the line drags the player along
}

TEST(GameStalk, BendsWhenBrushedAndSpringsBackToRest) {
    const std::string room = "####################\n"
                             "#..................#\n"
                             "#..................#\n"
                             "#..................#\n"
                             "#..S....Y.......G..#\n"
                             "####################\n";
    Game g = makeGame(room);
    ASSERT_EQ(g.stalks().size(), 1u);
    EXPECT_EQ(g.stalks()[0].tipOffset(), 0.0f);
    float most = 0.0f;
    play(g, {{60, "R"}}, [&](const Game& s) { most = std::max(most, s.stalks()[0].tipOffset()); });
    EXPECT_GT(most, 3.0f);
    ASSERT_GT(g.playerBox().x, 80.0f); // walked past it
    play(g, {{180, "."}});
    EXPECT_LT(g.stalks()[0].tipOffset(), 0.05f);
    // The base never moves and the links keep their length.
    const auto& pts = g.stalks()[0].points();
    EXPECT_EQ(pts.front().x, g.stalks()[0].restPoints().front().x);
    for (std::size_t i = 1; i < pts.size(); ++i) {
        const Vec2<float> d = pts[i] - pts[i - 1];
        EXPECT_NEAR(std::sqrt(dot(d, d)), 4.0f, 1e-3f);
    }
    std::printf("[ stalk ] tip pushed %.2f px, back to %.4f px after 3 s\n", static_cast<double>(most),
                static_cast<double>(g.stalks()[0].tipOffset()));
}

TEST(GamePlayer, NeverEntersASolidTileAtFortyPxPerFrame) {
    // One-tile floor and one-tile walls; a preset that lets the box reach 40 px/frame.
    Preset fast = umiharaPreset();
    fast.maxSpeed = 40.0f;
    fast.walkSpeed = 40.0f;
    fast.walkAccelFromRest = 40.0f;
    fast.walkAccel = 40.0f;
    fast.gravity = 8.0f;
    std::string room = "................................................\n";
    room += "..S...........................................G.\n";
    for (int i = 0; i < 20; ++i) room += "................................................\n";
    room += "...........#....................................\n";
    room += "................................................\n";
    room += "...........#......................#.............\n";
    room += "################################################\n";
    Game g = makeGame(room, fast);
    float fastest = 0.0f;
    play(g, {{30, "."}, {20, "R"}, {20, "L"}, {2, "J"}, {20, "R"}}, [&](const Game& s) {
        fastest = std::max({fastest, std::fabs(s.player().velocity.x), std::fabs(s.player().velocity.y)});
    });
    EXPECT_GE(fastest, 40.0f);
    EXPECT_EQ(g.stats().falls, 0u);
}
