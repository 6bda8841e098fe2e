#include "umirope/fixed.hpp"

#include "umirope/detail/rope_impl.hpp"
#include "umirope/detail/world_impl.hpp"

namespace umirope {

namespace {
thread_local std::uint64_t overflowCount = 0;
} // namespace

std::uint64_t fixedOverflowCount() { return overflowCount; }
void resetFixedOverflowCount() { overflowCount = 0; }
void detail::noteFixedOverflow() { ++overflowCount; }

// The fixed-point rope and world run the same code as float.
template class BasicRope<Fixed>;
template class BasicWorld<Fixed>;

} // namespace umirope
