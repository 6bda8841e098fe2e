// Compiled by ctest (tests/CMakeLists.txt, NoDiscard.*) with -Werror, twice: as is it must NOT
// compile (an ignored Result, Status or fallible call is a warning, so an error); with
// UMIROPE_USE_RESULTS defined it must (the control: the failure is the nodiscard, nothing else).
#include "umirope/umirope.hpp"

int main() {
    using namespace umirope;
    World world = World::create(WorldDef<float>{}).value();
    RopeDef<float> def; // length 0: refused
#ifdef UMIROPE_USE_RESULTS
    const auto id = world.createRope(def);
    const Status st = world.destroyRope(RopeId{});
    return id.ok() || st.ok() ? 1 : 0;
#else
    world.createRope(def);
    world.destroyRope(RopeId{});
    return 0;
#endif
}
