#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "umirope_tools/chain.hpp"
#include "umirope_tools/spring.hpp"

using namespace umirope;

namespace {

constexpr Vec2<float> kGravity{0.0f, 18.0f / 64.0f}; // px/frame², Umihara Kawase's

// Independent of the library's collision code: is p strictly inside a solid tile's square?
bool strictlyInsideSolid(const TileMap& map, Vec2<float> p) {
    const int ts = map.tileSize();
    const int cx = static_cast<int>(std::floor(p.x / static_cast<float>(ts)));
    const int cy = static_cast<int>(std::floor(p.y / static_cast<float>(ts)));
    if (!map.solid(cx, cy)) return false;
    const float x0 = static_cast<float>(cx * ts), y0 = static_cast<float>(cy * ts);
    return p.x > x0 && p.x < x0 + static_cast<float>(ts) && p.y > y0 && p.y < y0 + static_cast<float>(ts);
}

// A closed room 40×30 tiles of 8 px with a thick wall (columns 24..27, rows 0..21) near the
// right: a chain hooked at the top left swings into it.
TileMap wallRoom() {
    auto made = TileMap::create(40, 30, 8);
    EXPECT_TRUE(made.ok());
    TileMap map = std::move(made).value();
    for (int x = 0; x < 40; ++x) {
        map.setSolid(x, 0, true);
        map.setSolid(x, 29, true);
    }
    for (int y = 0; y < 30; ++y) {
        map.setSolid(0, y, true);
        map.setSolid(39, y, true);
    }
    for (int x = 24; x < 28; ++x)
        for (int y = 0; y < 22; ++y) map.setSolid(x, y, true);
    return map;
}

float speed(const Particle<float>& p) {
    const Vec2<float> v = p.velocity();
    return std::sqrt(v.x * v.x + v.y * v.y);
}

} // namespace

TEST(Chain, StartsEvenlySpacedOnTheLineFromAToB) {
    ChainDef def;
    def.endA = {10.0f, 20.0f};
    def.endB = {74.0f, 20.0f};
    def.length = 64.0f;
    def.segments = 8;
    auto made = Chain::create(def);
    ASSERT_TRUE(made.ok()) << made.error().message;
    const Chain& c = made.value();
    ASSERT_EQ(c.particles().size(), 9u);
    EXPECT_FLOAT_EQ(c.linkLength(), 8.0f);
    for (int i = 0; i <= 8; ++i) {
        EXPECT_FLOAT_EQ(c.particles()[static_cast<std::size_t>(i)].position.x, 10.0f + 8.0f * static_cast<float>(i));
        EXPECT_FLOAT_EQ(c.particles()[static_cast<std::size_t>(i)].position.y, 20.0f);
    }
    EXPECT_FLOAT_EQ(c.worstLinkError(), 0.0f);
}

TEST(Chain, HangingChainComesToRestWithEachLinkNearItsRestLength) {
    ChainDef def;
    def.endA = {100.0f, 20.0f};
    def.endB = {196.0f, 20.0f}; // starts horizontal: it has to fall and swing first
    def.length = 96.0f;
    def.segments = 16;
    def.iterations = 16;
    def.friction = 0.98f;
    auto made = Chain::create(def);
    ASSERT_TRUE(made.ok()) << made.error().message;
    Chain c = std::move(made).value();
    for (int f = 0; f < 1800; ++f) c.step(kGravity, nullptr);
    for (const auto& p : c.particles()) EXPECT_LT(speed(p), 0.01f);
    // Hanging straight down from the hook, each link within 1 % of 6 px.
    EXPECT_LT(c.worstLinkError(), 0.01f);
    EXPECT_NEAR(c.endB().position.x, 100.0f, 0.5f);
    EXPECT_NEAR(c.endB().position.y, 20.0f + 96.0f, 96.0f * 0.01f);
    EXPECT_FLOAT_EQ(c.endA().position.x, 100.0f);
    EXPECT_FLOAT_EQ(c.endA().position.y, 20.0f);
    // Each particle sits straight below the previous one.
    for (std::size_t i = 1; i < c.particles().size(); ++i) {
        EXPECT_NEAR(c.particles()[i].position.x, 100.0f, 0.5f);
        EXPECT_GT(c.particles()[i].position.y, c.particles()[i - 1].position.y);
    }
}

TEST(Chain, ParticlesNeverEnterSolidTilesWhenSwungFastIntoAWall) {
    const TileMap map = wallRoom();
    ChainDef def;
    def.endA = {40.0f, 12.0f};
    def.endB = {120.0f, 12.0f};
    def.length = 150.0f;
    def.segments = 20;
    def.velocityB = {40.0f, 30.0f}; // 5 tiles a frame at the tip: far more than a tile
    auto made = Chain::create(def, &map);
    ASSERT_TRUE(made.ok()) << made.error().message;
    Chain c = std::move(made).value();
    bool reachedWall = false;
    for (int f = 0; f < 600; ++f) {
        c.step(kGravity, &map);
        if (f % 50 == 0) {
            ASSERT_TRUE(c.setVelocity({25.0f, -10.0f}).ok()); // keep throwing it
        }
        for (std::size_t i = 0; i < c.particles().size(); ++i) {
            const Vec2<float> p = c.particles()[i].position;
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << "frame " << f << " particle " << i;
            ASSERT_FALSE(strictlyInsideSolid(map, p))
                << "frame " << f << " particle " << i << " at " << p.x << ", " << p.y;
            if (p.x >= 191.0f && p.y < 22 * 8) reachedWall = true; // flush on the wall's left face
        }
    }
    EXPECT_TRUE(reachedWall);
    EXPECT_GT(c.stats().blocks, 0u);
}

TEST(Chain, RefusesBadDefinitionsWithAMessage) {
    ChainDef def;
    def.endB = {10.0f, 0.0f};
    def.length = 0.0f;
    auto r = Chain::create(def);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("length"), std::string::npos);
    def.length = 10.0f;
    def.segments = 0;
    r = Chain::create(def);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("segments"), std::string::npos);
    def.segments = 4;
    def.endB = {NAN, 0.0f};
    EXPECT_FALSE(Chain::create(def).ok());
    const TileMap map = wallRoom();
    def.endB = {200.0f, 20.0f}; // inside the wall
    def.endA = {190.0f, 20.0f};
    r = Chain::create(def, &map);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("inside a solid tile"), std::string::npos);
}

TEST(Chain, DriveEndStopsAtAFace) {
    const TileMap map = wallRoom();
    ChainDef def;
    def.endA = {40.0f, 41.0f};
    def.endB = {80.0f, 41.0f};
    def.length = 40.0f;
    def.segments = 4;
    auto made = Chain::create(def, &map);
    ASSERT_TRUE(made.ok());
    Chain c = std::move(made).value();
    auto at = c.driveEnd(true, {300.0f, 41.0f}, &map); // through the wall, which starts at x 192
    ASSERT_TRUE(at.ok());
    EXPECT_FLOAT_EQ(at.value().x, 192.0f);
    EXPECT_FLOAT_EQ(at.value().y, 41.0f);
    EXPECT_FALSE(c.driveEnd(true, {INFINITY, 0.0f}, &map).ok());
}

TEST(Spring, HangsStretchedByGravityOverStiffness) {
    SpringDef def;
    def.endA = {50.0f, 10.0f};
    def.endB = {50.0f, 70.0f};
    def.restLength = 60.0f;
    def.stiffness = 0.08f;
    def.damping = 0.1f;
    auto made = Spring::create(def);
    ASSERT_TRUE(made.ok()) << made.error().message;
    Spring s = std::move(made).value();
    for (int f = 0; f < 2000; ++f) s.step(kGravity, nullptr);
    // Hooke: k·stretch = g, so stretch = (18/64) / 0.08 = 3.515625 px.
    EXPECT_NEAR(s.currentLength(), 60.0f + kGravity.y / 0.08f, 1e-3f);
    EXPECT_LT(speed(s.endB()), 1e-4f);
    EXPECT_FLOAT_EQ(s.endA().position.y, 10.0f);
}

TEST(Spring, IsSlackWhenShorterThanItsRestLengthUnlessItPushes) {
    SpringDef def;
    def.endA = {0.0f, 0.0f};
    def.endB = {30.0f, 0.0f};
    def.restLength = 60.0f;
    auto slack = Spring::create(def);
    ASSERT_TRUE(slack.ok());
    EXPECT_FLOAT_EQ(slack.value().pullOnB().x, 0.0f);
    def.pushes = true;
    auto pushing = Spring::create(def);
    ASSERT_TRUE(pushing.ok());
    EXPECT_GT(pushing.value().pullOnB().x, 0.0f); // compressed: pushes B away from A
    def.endB = {90.0f, 0.0f};
    auto stretched = Spring::create(def);
    ASSERT_TRUE(stretched.ok());
    EXPECT_NEAR(stretched.value().pullOnB().x, -0.08f * 30.0f, 1e-6f); // pulls B back to A
}

TEST(Spring, EndsNeverEnterSolidTilesWhenSwungFastIntoAWall) {
    const TileMap map = wallRoom();
    SpringDef def;
    def.endA = {40.0f, 12.0f};
    def.endB = {150.0f, 12.0f};
    def.restLength = 140.0f;
    def.velocityB = {30.0f, 25.0f};
    auto made = Spring::create(def, &map);
    ASSERT_TRUE(made.ok()) << made.error().message;
    Spring s = std::move(made).value();
    bool reachedWall = false;
    for (int f = 0; f < 600; ++f) {
        s.step(kGravity, &map);
        const Vec2<float> p = s.endB().position;
        ASSERT_FALSE(strictlyInsideSolid(map, p)) << "frame " << f << " at " << p.x << ", " << p.y;
        if (p.x >= 191.0f && p.y < 22 * 8) reachedWall = true;
    }
    EXPECT_TRUE(reachedWall);
    EXPECT_FALSE(Spring::create(SpringDef{.restLength = -1.0f}).ok());
}
