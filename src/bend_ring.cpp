#include "umirope/bend_ring.hpp"

#include "umirope/detail/rope_impl.hpp"
#include "umirope/detail/world_impl.hpp"

namespace umirope {

template class BasicRope<Fixed, BendRing<Bend<Fixed>, kRetroBends>>;
template class BasicWorld<Fixed, BendRing<Bend<Fixed>, kRetroBends>>;
template class BasicRope<float, BendRing<Bend<float>, kRetroBends>>;
template class BasicWorld<float, BendRing<Bend<float>, kRetroBends>>;

} // namespace umirope
