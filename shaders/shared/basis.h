// An orthonormal basis (t, b) around a unit vector n (Duff et al. 2017,
// "Building an Orthonormal Basis, Revisited"): branch-free but for the sign,
// continuous everywhere except across n.z = 0.
#ifndef VSL_SHARED_BASIS_H
#define VSL_SHARED_BASIS_H

#include "shared/lang.h"

VSL_BEGIN

VSL_INLINE void orthonormal_basis(vec3 n, OUT(vec3) t, OUT(vec3) b) {
  float s = n.z >= 0.0f ? 1.0f : -1.0f;
  float a = -1.0f / (s + n.z);
  float k = n.x * n.y * a;
  t = vec3(1.0f + s * n.x * n.x * a, s * k, -s * n.x);
  b = vec3(k, s + n.y * n.y * a, -n.y);
}

VSL_END

#endif
