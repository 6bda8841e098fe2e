// The README's library example, compiled and run, so the first thing a user copies works.
#include <gtest/gtest.h>

#include <string>

#include <umirope/umirope.hpp>
#include <umirope_tools/check.hpp>

using namespace umirope;

namespace {
int fail(const std::string& message) {
    ADD_FAILURE() << message;
    return 1;
}

int readmeExample(std::vector<Vec2<float>>& polyline) {
    const std::string path = std::string(UMIROPE_SOURCE_DIR) + "/tests/data/cases/box_loop.txt";
    // --- as in the README ---
    auto map = TileMap::loadAscii(path);
    if (!map) return fail(map.error().message);
    World world = World::create(WorldDef<float>{}, std::move(map).value()).value();
    RopeDef<float> def;
    def.endA = {20, 20};
    def.kindA = EndKind::Hooked;
    def.endB = {100, 20};
    def.length = 80;
    RopeId id = world.createRope(def).value();
    for (int frame = 0; frame < 600; ++frame) world.step();
    const Rope& rope = world.rope(id);
    // ---
    rope.points(polyline);
    EXPECT_TRUE(checkRope(*world.map(), rope).empty());
    return 0;
}
} // namespace

TEST(Readme, LibraryExampleRunsAndTheRopeWrapsTheBox) {
    std::vector<Vec2<float>> polyline;
    ASSERT_EQ(readmeExample(polyline), 0);
    // Swinging down from the hook, the rope catches the box's top-right corner (72, 32).
    ASSERT_GE(polyline.size(), 3u);
    bool corner = false;
    for (auto p : polyline) corner = corner || (p == Vec2<float>{72, 32});
    EXPECT_TRUE(corner);
}
