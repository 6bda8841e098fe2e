// A rope hooked above a box swings down, wraps the box's corner, and prints its bends.
#include <cstdio>
#include <string>
#include <utility>

#include <umirope/umirope.hpp>
#include <umirope/version.hpp>
using namespace umirope;

int fail(const std::string& message) {
    std::fprintf(stderr, "%s\n", message.c_str());
    return 1;
}

int main(int argc, char** argv) {
    const std::string path = argc > 1 ? argv[1] : "tests/data/cases/box_loop.txt";
    auto map = TileMap::loadAscii(path);                              // '#' solid, '.' empty, 8 px tiles
    if (!map) return fail(map.error().message);                       // "file:line: what was wrong"
    World world = World::create(WorldDef<float>{}, std::move(map).value()).value();
    RopeDef<float> def;
    def.endA = {20, 20};   def.kindA = EndKind::Hooked;               // the hook, px
    def.endB = {100, 20};  def.length = 80;                           // the player's end, px; set length, px
    RopeId id = world.createRope(def).value();                        // refused with a message if invalid
    for (int frame = 0; frame < 600; ++frame) world.step();           // fixed 60 Hz steps
    const Rope& rope = world.rope(id);                                // endB(), bends(), points(), trueLength()
    std::printf("umirope %s, bends: %zu\n", kVersionString, rope.bends().size());
    for (const Bend<float>& bend : rope.bends()) std::printf("bend (%g, %g)\n", bend.point.x, bend.point.y);
    return 0;
}
