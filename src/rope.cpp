#include "umirope/detail/rope_impl.hpp"

namespace umirope {
template class BasicRope<float>;
} // namespace umirope
