#include "umirope/detail/world_impl.hpp"

namespace umirope {

template class BasicWorld<float>;

} // namespace umirope
