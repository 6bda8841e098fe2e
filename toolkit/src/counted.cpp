#include "umirope_tools/counted.hpp"

#include "umirope/detail/rope_impl.hpp"
#include "umirope/fixed.hpp"

namespace umirope {

OpCounts& opCounts() {
    static thread_local OpCounts counts;
    return counts;
}

// The counted ropes that `umirope budget` measures.
template class BasicRope<Counted<float>>;
template class BasicRope<Counted<Fixed>>;

} // namespace umirope
