#pragma once
/// @file ids.hpp
/// The names a world hands out: RopeId and BoxId. Each carries its entry in the world's one id
/// table, the entry's use (a generation) and the tag of the world that made it, so a stale id,
/// or one from another world, is refused instead of reaching what took its entry. Ropes and
/// boxes draw from the same table (detail/slot_pool.hpp): no index names a rope and a box.

#include <cstdint>

namespace umirope {

/// Names a rope of one world. The default id names no rope.
struct RopeId {
    std::uint32_t index = 0;      ///< entry in the world's id table
    std::uint32_t generation = 0; ///< the entry's use; 0 never names a rope
    std::uint32_t world = 0;      ///< tag of the world that made it; 0 never names a world
    friend bool operator==(RopeId, RopeId) = default;
};

/// Names a moving box of one world. The default id names no box.
struct BoxId {
    std::uint32_t index = 0;      ///< entry in the world's id table, shared with the ropes
    std::uint32_t generation = 0; ///< the entry's use; 0 never names a box
    std::uint32_t world = 0;      ///< tag of the world that made it
    friend bool operator==(BoxId, BoxId) = default;
};

} // namespace umirope
