#pragma once
// A point as doubles, for the filters and reports that measure in double: exact for float and
// Q16.16 (a double holds every value of both).

#include "umirope/scalar.hpp"
#include "umirope/vec2.hpp"

namespace umirope::detail {

/// v's coordinates as doubles, exactly, px.
template <class T>
Vec2<double> doublesOf(Vec2<T> v) {
    return {ScalarTraits<T>::toDouble(v.x), ScalarTraits<T>::toDouble(v.y)};
}

} // namespace umirope::detail
