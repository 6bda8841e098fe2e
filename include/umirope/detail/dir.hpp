#pragma once
// A direction between two stored points, kept as the points themselves so that every sign taken
// of it is exact (predicates.hpp). State, not algorithm: certificates store their rays as Dirs.

#include "umirope/vec2.hpp"

namespace umirope::detail {

/// A direction: the vector to − from between two stored points (or exact constants).
template <class T>
struct Dir {
    Vec2<T> to{};
    Vec2<T> from{};
};

} // namespace umirope::detail
