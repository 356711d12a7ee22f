// The rendering methods: one enum for the host (vsl::Method) and the same
// values for the shaders (the METHOD specialization constant).
#ifndef VSL_SHARED_METHOD_H
#define VSL_SHARED_METHOD_H

#define METHOD_VSL 0
#define METHOD_VPL 1
#define METHOD_VPL_CLAMPED 2
#define METHOD_DIRECT 3
#define METHOD_PT 4
// Host only: passes of METHOD_VSL with shrinking radii (render/progressive.h).
#define METHOD_VSL_PROGRESSIVE 5

#ifdef __cplusplus
namespace vsl {
enum class Method {
  Vsl = METHOD_VSL,
  Vpl = METHOD_VPL,
  VplClamped = METHOD_VPL_CLAMPED,
  Direct = METHOD_DIRECT,
  Pt = METHOD_PT,
  VslProgressive = METHOD_VSL_PROGRESSIVE,
};
// The many-light methods: those the columns, rows and gather evaluate.
inline bool is_many_light(Method m) { return m == Method::Vsl || m == Method::Vpl || m == Method::VplClamped; }
// Methods that render in passes whose mean is the image (--spp passes,
// --time-limit, --checkpoint).
inline bool is_progressive(Method m) { return m == Method::Pt || m == Method::VslProgressive; }
}  // namespace vsl
#endif

#endif
