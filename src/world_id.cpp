// The world tags and id messages of world.hpp: not templates, so in their own file (the
// fixed-point hash check, tests/hash/, builds it without the float world).
#include <atomic>

#include "umirope/world.hpp"

namespace umirope {

std::uint32_t detail::newWorldTag() {
    static std::atomic<std::uint32_t> next{1};
    std::uint32_t tag = next.fetch_add(1, std::memory_order_relaxed);
    while (tag == 0) tag = next.fetch_add(1, std::memory_order_relaxed); // after 2^32 worlds
    return tag;
}

std::string detail::describe(RopeId id) {
    return "rope id {index " + std::to_string(id.index) + ", generation " + std::to_string(id.generation) + "}";
}

} // namespace umirope
