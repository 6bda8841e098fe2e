// The world tags and id messages of world.hpp: not templates, so in their own file (the
// fixed-point hash check, tests/hash/, builds it without the float world).
#include <atomic>

#include "umirope/world.hpp"

namespace umirope {

namespace {
std::atomic<std::uint32_t> nextTag{1}; // the tag newWorldTag tries next
} // namespace

std::uint32_t detail::newWorldTag() {
    std::uint32_t tag = nextTag.fetch_add(1, std::memory_order_relaxed);
    while (tag == 0) tag = nextTag.fetch_add(1, std::memory_order_relaxed); // after 2^32 worlds
    return tag;
}

void detail::claimWorldTag(std::uint32_t tag) {
    // Raise the counter past tag (the top tag cannot be passed without wrapping to 0: left as is).
    std::uint32_t next = nextTag.load(std::memory_order_relaxed);
    while (next <= tag && tag != 0xffffffffu &&
           !nextTag.compare_exchange_weak(next, tag + 1, std::memory_order_relaxed)) {}
}

std::string detail::describe(RopeId id) {
    return "rope id {index " + std::to_string(id.index) + ", generation " + std::to_string(id.generation) + "}";
}

} // namespace umirope
