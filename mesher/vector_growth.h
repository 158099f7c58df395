// Growth by half instead of the library's doubling, for the mesher's
// largest arrays (triangles, vertices): doubling leaves up to half of an
// array unused at the peak, which on a face of 10^6 triangles is tens of MB.
#pragma once

#include <cstddef>

namespace capmesh::mesher {

template <class Vector>
void reserve_one_more(Vector& v) {
    if (v.size() == v.capacity()) v.reserve(v.size() + v.size() / 2 + 16);
}

}  // namespace capmesh::mesher
