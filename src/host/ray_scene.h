// CPU ray queries over the scene's triangles (Embree 3), and the surface
// point a hit describes. Used by the light tracer; a reference path tracer
// can use it too. One RayScene may serve any number of threads at once.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "scene/surface_material.h"

namespace vsl {

struct Hit {
  float t = 0.0f;              // distance along the (unit) ray direction
  std::uint32_t triangle = 0;  // indices[3*triangle .. 3*triangle+2]
  // Embree's barycentrics: p = (1-u-v) * v0 + u * v1 + v * v2.
  float u = 0.0f;
  float v = 0.0f;
};

class RayScene {
 public:
  // Copies the positions and indices it needs, so the Scene may go away
  // later (surface_at still needs it) unless a material is a cut-out (alpha
  // MASK or BLEND): then every query lets rays through the holes (an Embree
  // filter evaluates the material's alpha at the hit), and the Scene must
  // outlive this. Throws vsl::Error on an Embree error ("Embree:
  // RTC_ERROR_...: message") or an index out of range.
  explicit RayScene(const Scene& scene);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // The closest hit with 0 <= t <= tmax (tmax may be INFINITY). `dir` need
  // not be unit, t is then in units of |dir|. Both faces are hit.
  bool intersect(const glm::vec3& origin, const glm::vec3& dir, float tmax, Hit& hit) const;
  // Whether any triangle lies along the ray with 0 <= t <= tmax.
  bool occluded(const glm::vec3& origin, const glm::vec3& dir, float tmax) const;
  // Whether anything lies between two points that are already offset off
  // their surfaces (offset_ray_origin at both ends, pbrt's SpawnRayTo): the
  // segment stops 1e-4 of its length short of `to`. Offsetting only the
  // origin and aiming at the unmoved end hits the far surface itself at
  // grazing angles (the offset along one normal shortens the path to the
  // other surface by offset / cos).
  bool segment_occluded(const glm::vec3& from, const glm::vec3& to) const;

  std::size_t triangle_count() const { return triangles_; }

  struct Impl;  // Embree's objects (ray_scene.cpp; public for its filter callback)

 private:
  std::unique_ptr<Impl> impl_;
  std::size_t triangles_ = 0;
};

// What the light tracer and a path tracer need at a hit.
struct SurfacePoint {
  glm::vec3 p{0.0f};   // barycentric interpolation of the triangle's vertices
  glm::vec3 ng{0.0f};  // unit geometric normal, on the side the ray came from
  glm::vec3 ns{0.0f};  // unit interpolated normal, on the same side as ng
                       // (the geometric normal where it is degenerate or NaN)
  glm::vec2 uv{0.0f};
  glm::vec2 uv1{0.0f};
  glm::vec4 color{1.0f};  // COLOR_0
  glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // interpolated xyz (not renormalised
                                             // to ns; make_frame does that), w of v0
  int material = -1;   // Scene::materials index; -1 if no primitive holds it
  bool front = true;   // the ray hit the front (counter-clockwise) face
  float magnitude = 1.0f;  // largest |coordinate| of the triangle's vertices
};

// The surface at `hit` for a ray travelling along `ray_dir`. Orientation:
// ng faces -ray_dir; ns is the vertex normal, negated on the back face (as
// the G-buffer does), then negated again only if it still disagrees with ng
// (vertex normals wound against the triangle).
SurfacePoint surface_at(const Scene& scene, const Hit& hit, const glm::vec3& ray_dir);

// A ray hit's attributes, shading normal `n` (sp.ns, or the geometric normal
// where the caller needs it).
inline SurfaceAttributes attributes_of(const SurfacePoint& sp, glm::vec3 n) {
  SurfaceAttributes a;
  a.uv0 = sp.uv;
  a.uv1 = sp.uv1;
  a.color = sp.color;
  a.normal = n;
  a.tangent = sp.tangent;
  return a;
}

// Material of a triangle (the primitive holding it), -1 if none does.
int material_of_triangle(const Scene& scene, std::uint32_t triangle);

// A ray origin just off a surface point, on the side of `ng` (unit, pointing
// where the new ray goes), robust against re-hitting the surface. After
// Wächter and Binder, "A Fast and Robust Method for Avoiding Self-
// Intersection" (Ray Tracing Gems, 2019, ch. 6), with their offset sizes:
// 256 float ULPs (int_scale) of the coordinates, and an absolute floor of
// 1/65536 (float_scale) where coordinates approach 0. The change: the paper
// steps each coordinate by its own ULPs, so the step is not parallel to ng
// and, at a concave edge of rotated geometry, pushes points on the edge out
// through the adjacent face (a light leak: in HostRayScene's rotated-room
// test ~8% of the rays from points within 1e-5 (barycentric) of an edge
// escaped the closed room; ~0.2% with the step along ng, the rest from p
// itself rounding outside). Here the step is e * ng with
//   e = max(256 * 2^-23 * max_c |p_c|, magnitude / 65536),
// the paper's size along the normal only.
//
// `magnitude` is the size the floor is relative to: the paper fixes it at 1
// (unit-sized scenes); pass the largest |coordinate| of the vertices the
// point was interpolated from (SurfacePoint::magnitude), since the error of
// p is proportional to that, so that scenes of size 1e-3 get offsets 1e-3 as
// large.
glm::vec3 offset_ray_origin(const glm::vec3& p, const glm::vec3& ng_toward_new_ray,
                            float magnitude = 1.0f);

}  // namespace vsl
