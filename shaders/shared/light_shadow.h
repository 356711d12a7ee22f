// Where a virtual light's shadow maps sit (GpuLight.position and .axis),
// from the light itself: the host writes them into the shadow pass's
// entries (render/columns.cpp), and the columns rebuild them instead of
// loading them (shaders/columns.glsl), as lavapipe loads a light's records
// value by value for every pixel.
#ifndef VSL_SHARED_LIGHT_SHADOW_H
#define VSL_SHARED_LIGHT_SHADOW_H

#include "shared/config.h"
#include "shared/lang.h"
#include "shared/light.h"
#include "shared/types.h"

VSL_BEGIN

// frame: xyz the scene's bounding-sphere centre (a directional light's
// orthographic map looks at it), w CONFIG_LIGHT_LIFT times the scene's radius.
// Lights on surfaces and area emitters get a hemicube about n, its centre
// lifted off the surface on the light's side so the surface does not shadow
// its own light.
VSL_INLINE void light_shadow_placement(VslLight L, vec4 frame, INOUT(GpuLight) g) {
  int kind = light_kind(L);
  vec3 n = vec3(L.n_kind);
  g.axis = vec4(n, 0.0f);
  if (kind == VL_DIRECTIONAL) {
    g.position = vec4(vec3(frame), float(LIGHT_DIRECTIONAL));
    return;
  }
  bool hemi = kind == VL_SURFACE || kind == VL_AREA;
  vec3 p = vec3(L.p_radius);
  if (hemi) p += n * frame.w;
  g.position = vec4(p, float(hemi ? LIGHT_HEMI : LIGHT_POINT));
}

VSL_END

#endif
