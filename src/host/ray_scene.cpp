#include "host/ray_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <embree3/rtcore.h>

#include "core/error.h"
#include "scene/surface_material.h"
#include "scene/texture_lookup.h"

namespace vsl {

namespace {

const char* rtc_error_name(RTCError e) {
  switch (e) {
    case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
  }
  return "RTC_ERROR_(unknown code)";
}

bool finite3(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Embree's filter for intersection and occlusion queries: a hit on a
// cut-out's hole (alpha below its cutoff) is no hit.
void cutout_filter(const RTCFilterFunctionNArguments* args);

}  // namespace

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  const Scene* source = nullptr;          // for cut-outs' alpha
  std::vector<int> material_of;           // per triangle, when cut-outs exist
  std::string last_message;  // from the error callback (build time only)

  static void on_error(void* self, RTCError, const char* message) {
    static_cast<Impl*>(self)->last_message = message ? message : "";
  }

  // Throws if Embree reported an error since the last check.
  void check(const char* what) {
    const RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE)
      fail("Embree: ", rtc_error_name(e), ": ", what,
           last_message.empty() ? "" : ": ", last_message);
  }

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayScene::RayScene(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  if (scene.indices.size() % 3 != 0)
    fail("ray scene: ", scene.indices.size(), " indices is not a multiple of 3");
  for (std::uint32_t i : scene.indices)
    if (i >= scene.vertices.size())
      fail("ray scene: index ", i, " out of range (", scene.vertices.size(), " vertices)");

  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device)
    fail("Embree: ", rtc_error_name(rtcGetDeviceError(nullptr)), ": cannot create a device");
  rtcSetDeviceErrorFunction(impl_->device, &Impl::on_error, impl_.get());

  impl_->scene = rtcNewScene(impl_->device);
  impl_->check("rtcNewScene");
  // Robust traversal: no ray slips through a shared edge.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  impl_->check("scene flags");

  triangles_ = scene.triangle_count();
  if (triangles_ > 0) {
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    impl_->check("rtcNewGeometry");
    // Packed copies in buffers Embree allocates (and pads for its SIMD loads).
    auto* pos = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
        scene.vertices.size()));
    auto* idx = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), triangles_));
    if (!pos || !idx) {
      rtcReleaseGeometry(geom);
      impl_->check("geometry buffers");
      fail("Embree: geometry buffers not allocated");
    }
    for (std::size_t i = 0; i < scene.vertices.size(); ++i)
      std::memcpy(pos + 3 * i, &scene.vertices[i].position, 3 * sizeof(float));
    std::memcpy(idx, scene.indices.data(), scene.indices.size() * sizeof(std::uint32_t));
    bool cutouts = false;
    for (const Material& m : scene.materials) cutouts = cutouts || m.alpha_mode != AlphaMode::Opaque;
    if (cutouts) {
      impl_->source = &scene;
      impl_->material_of.resize(triangles_);
      for (std::size_t t = 0; t < triangles_; ++t) impl_->material_of[t] = material_of_triangle(scene, std::uint32_t(t));
      rtcSetGeometryUserData(geom, impl_.get());
      rtcSetGeometryIntersectFilterFunction(geom, &cutout_filter);
      rtcSetGeometryOccludedFilterFunction(geom, &cutout_filter);
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(impl_->scene, geom);  // geometry id 0
    rtcReleaseGeometry(geom);
    impl_->check("triangle geometry");
  }
  rtcCommitScene(impl_->scene);
  impl_->check("rtcCommitScene");
}

RayScene::~RayScene() = default;

namespace {

void cutout_filter(const RTCFilterFunctionNArguments* args) {
  const auto* impl = static_cast<const RayScene::Impl*>(args->geometryUserPtr);
  const Scene& scene = *impl->source;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned tri = RTCHitN_primID(args->hit, args->N, i);
    const int mi = tri < impl->material_of.size() ? impl->material_of[tri] : -1;
    if (mi < 0) continue;
    const Material& m = scene.materials[std::size_t(mi)];
    if (m.alpha_mode == AlphaMode::Opaque) continue;
    const SurfaceAttributes a =
        triangle_attributes(scene, tri, RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i));
    const float alpha = (m.base_color * sample_ref(scene, m.base_color_texture, a.uv0, a.uv1, true) * a.color).a;
    if (alpha_cut(m, alpha)) args->valid[i] = 0;
  }
}

}  // namespace

bool RayScene::intersect(const glm::vec3& o, const glm::vec3& d, float tmax, Hit& hit) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = o.x;
  rh.ray.org_y = o.y;
  rh.ray.org_z = o.z;
  rh.ray.tnear = 0.0f;
  rh.ray.dir_x = d.x;
  rh.ray.dir_y = d.y;
  rh.ray.dir_z = d.z;
  rh.ray.time = 0.0f;
  rh.ray.tfar = tmax;
  rh.ray.mask = 0xffffffffu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit.t = rh.ray.tfar;
  hit.triangle = rh.hit.primID;
  hit.u = rh.hit.u;
  hit.v = rh.hit.v;
  return true;
}

bool RayScene::occluded(const glm::vec3& o, const glm::vec3& d, float tmax) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay ray;
  ray.org_x = o.x;
  ray.org_y = o.y;
  ray.org_z = o.z;
  ray.tnear = 0.0f;
  ray.dir_x = d.x;
  ray.dir_y = d.y;
  ray.dir_z = d.z;
  ray.time = 0.0f;
  ray.tfar = tmax;
  ray.mask = 0xffffffffu;
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(impl_->scene, &ctx, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar = -inf on a hit
}

bool RayScene::segment_occluded(const glm::vec3& from, const glm::vec3& to) const {
  const glm::vec3 d = to - from;
  if (!(glm::dot(d, d) > 0.0f)) return false;
  return occluded(from, d, 1.0f - 1e-4f);
}

int material_of_triangle(const Scene& scene, std::uint32_t triangle) {
  const std::uint64_t index = 3ull * triangle;
  auto holds = [&](const Primitive& p) {
    return index >= p.first_index && index < std::uint64_t(p.first_index) + p.index_count;
  };
  // Primitives are normally in index order: binary search, then verify.
  const auto it = std::upper_bound(
      scene.primitives.begin(), scene.primitives.end(), index,
      [](std::uint64_t i, const Primitive& p) { return i < p.first_index; });
  if (it != scene.primitives.begin() && holds(*(it - 1))) return (it - 1)->material;
  for (const Primitive& p : scene.primitives)
    if (holds(p)) return p.material;
  return -1;
}

SurfacePoint surface_at(const Scene& scene, const Hit& hit, const glm::vec3& ray_dir) {
  const Vertex& A = scene.vertices[scene.indices[3 * std::size_t(hit.triangle)]];
  const Vertex& B = scene.vertices[scene.indices[3 * std::size_t(hit.triangle) + 1]];
  const Vertex& C = scene.vertices[scene.indices[3 * std::size_t(hit.triangle) + 2]];
  const float w1 = hit.u;
  const float w2 = hit.v;
  const float w0 = 1.0f - w1 - w2;

  SurfacePoint s;
  s.p = w0 * A.position + w1 * B.position + w2 * C.position;
  const glm::vec3 m = glm::max(glm::max(glm::abs(A.position), glm::abs(B.position)),
                               glm::abs(C.position));
  s.magnitude = std::max(m.x, std::max(m.y, m.z));

  glm::vec3 ng = glm::cross(B.position - A.position, C.position - A.position);
  const float ng_len = glm::length(ng);
  if (ng_len > 0.0f && std::isfinite(ng_len)) {
    ng /= ng_len;
  } else {
    // A degenerate triangle (Embree does not report hits on those): face the ray.
    ng = -glm::normalize(ray_dir);
  }
  s.front = glm::dot(ng, ray_dir) < 0.0f;
  s.ng = s.front ? ng : -ng;

  glm::vec3 ns = w0 * A.normal + w1 * B.normal + w2 * C.normal;
  const float ns_len = glm::length(ns);
  if (ns_len > 1e-20f && std::isfinite(ns_len) && finite3(ns)) {
    ns /= ns_len;
    if (!s.front) ns = -ns;
    if (glm::dot(ns, s.ng) < 0.0f) ns = -ns;
  } else {
    ns = s.ng;
  }
  s.ns = ns;

  s.uv = w0 * A.uv + w1 * B.uv + w2 * C.uv;
  s.uv1 = w0 * A.uv1 + w1 * B.uv1 + w2 * C.uv1;
  s.color = w0 * A.color + w1 * B.color + w2 * C.color;
  s.tangent = glm::vec4(w0 * glm::vec3(A.tangent) + w1 * glm::vec3(B.tangent) +
                            w2 * glm::vec3(C.tangent),
                        A.tangent.w < 0.0f ? -1.0f : 1.0f);
  s.material = material_of_triangle(scene, hit.triangle);
  return s;
}

glm::vec3 offset_ray_origin(const glm::vec3& p, const glm::vec3& n, float magnitude) {
  // Wächter and Binder's constants: int_scale = 256 ULPs, float_scale = 1/65536.
  constexpr float kRelative = 256.0f / 8388608.0f;  // 256 * 2^-23
  constexpr float kFloatScale = 1.0f / 65536.0f;
  const float largest = std::max(std::fabs(p.x), std::max(std::fabs(p.y), std::fabs(p.z)));
  const float mag = std::isfinite(magnitude) && magnitude > 0.0f ? magnitude : 1.0f;
  const float e = std::max(kRelative * largest, kFloatScale * mag);
  return p + n * e;
}

}  // namespace vsl
