// Shadow-map projections shared by the shadow pass (vertex shader) and the
// lookup in the shading pass. Cube faces use vsl's own convention: face f
// looks along axis f/2 with sign + for even f; the other two axes, in cyclic
// order, are the image axes. Culling is off in the shadow pass, so the
// handedness of a face does not matter.
#ifndef VSL_SHARED_SHADOW_H
#define VSL_SHARED_SHADOW_H

#include "shared/basis.h"
#include "shared/config.h"
#include "shared/lang.h"
#include "shared/types.h"

VSL_BEGIN


VSL_INLINE float axis_component(vec3 v, int axis) {
  return axis == 0 ? v.x : (axis == 1 ? v.y : v.z);
}

// Clip coordinates of `rel` (point minus light position) on cube face `face`.
VSL_INLINE vec4 cube_face_clip(vec3 rel, int face, float near_z) {
  int axis = face / 2;
  float s = (face % 2 == 0) ? 1.0f : -1.0f;
  float z = s * axis_component(rel, axis);
  float u = axis_component(rel, (axis + 1) % 3);
  float v = axis_component(rel, (axis + 2) % 3);
  return vec4(u, v, near_z, z);
}

// Orthographic clip coordinates for a directional light: `rel` is the point
// minus the scene centre, `dir` the travel direction, `extent` the scene
// radius. Depth reversed like the cubes': 1 upstream, 0 downstream.
VSL_INLINE vec4 ortho_clip(vec3 rel, vec3 dir, float extent) {
  vec3 t;
  vec3 b;
  orthonormal_basis(dir, t, b);
  return vec4(dot(rel, t) / extent, dot(rel, b) / extent,
              (extent - dot(rel, dir)) / (2.0f * extent), 1.0f);
}

// The cube's own frame: world axes, or for LIGHT_HEMI a frame whose +z
// (face 4) is the emitting axis; face 5 (-z) is never rendered.
VSL_INLINE vec3 shadow_local(GpuLight light, vec3 rel) {
  if (int(light.position.w) != LIGHT_HEMI) return rel;
  vec3 n = vec3(light.axis);
  vec3 t;
  vec3 b;
  orthonormal_basis(n, t, b);
  return vec3(dot(rel, t), dot(rel, b), dot(rel, n));
}

// Where a point lands in a light's maps: (u, v) in [0,1], layer, depth.
// layer < 0: behind a hemisphere light, where it has no map. Callers treat
// such a point as shadowed: a light on a surface does not see through it
// (the sphere of a VSL reaches behind its surface, its centre does not).
struct ShadowCoord {
  vec2 uv;
  float layer;
  float depth;
  float texel_world;  // world size of one texel at this point
};

VSL_INLINE ShadowCoord shadow_coord(GpuLight light, vec3 x, float resolution) {
  ShadowCoord sc;
  if (int(light.position.w) == LIGHT_DIRECTIONAL) {
    vec4 c = ortho_clip(x - vec3(light.position), vec3(light.axis), light.shadow.z);
    sc.uv = vec2(c.x, c.y) * 0.5f + vec2(0.5f);
    sc.layer = light.shadow.x;
    sc.depth = c.z;
    sc.texel_world = 2.0f * light.shadow.z / resolution;
    return sc;
  }
  vec3 rel = shadow_local(light, x - vec3(light.position));
  vec3 a = abs(rel);
  int axis = (a.x >= a.y && a.x >= a.z) ? 0 : (a.y >= a.z ? 1 : 2);
  float comp = axis_component(rel, axis);
  int face = 2 * axis + (comp < 0.0f ? 1 : 0);
  if (face == 5 && int(light.position.w) == LIGHT_HEMI) {
    sc.uv = vec2(0.5f);
    sc.layer = -1.0f;
    sc.depth = 0.0f;
    sc.texel_world = 0.0f;
    return sc;
  }
  vec4 c = cube_face_clip(rel, face, light.shadow.y);
  float z = max(c.w, 1e-30f);
  sc.uv = vec2(c.x, c.y) / z * 0.5f + vec2(0.5f);
  sc.layer = light.shadow.x + float(face);
  sc.depth = c.z / z;
  sc.texel_world = 2.0f * z / resolution;
  return sc;
}

VSL_END

#endif
