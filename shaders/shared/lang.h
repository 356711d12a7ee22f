// Lets one header compile as GLSL (glslang) and as C++ (over GLM), so that
// the shader, the CPU reference and the tests share one implementation.
#ifndef VSL_SHARED_LANG_H
#define VSL_SHARED_LANG_H

#ifdef __cplusplus
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
namespace vsl::shader {
using glm::vec2; using glm::vec3; using glm::vec4; using glm::mat3; using glm::mat4;
using glm::ivec2; using glm::uvec2; using glm::uvec4;
using uint = std::uint32_t;
using glm::dot; using glm::cross; using glm::normalize; using glm::length; using glm::clamp;
using glm::mix; using glm::max; using glm::min; using glm::abs; using glm::sqrt;
using glm::sign; using glm::fract;
using std::cos; using std::sin; using std::asin; using std::pow; using std::floor; using std::ceil;
inline float inversesqrt(float x) { return 1.0f / std::sqrt(x); }
}  // namespace vsl::shader
#define VSL_BEGIN namespace vsl::shader {
#define VSL_END }
#define INOUT(T) T&
#define OUT(T) T&
// A read-only struct parameter: by reference on the CPU, where the large
// ones (a lobe sampler, a light) were copied per call and per sample.
#define CREF(T) const T&
#define VSL_INLINE inline
#else
#define VSL_BEGIN
#define VSL_END
#define INOUT(T) inout T
#define OUT(T) out T
#define CREF(T) T
#define VSL_INLINE
#endif

// A branch that only the CPU takes, around work whose result the code after
// it discards anyway: lavapipe runs both sides of every branch, and there
// the masking would cost more than the skipped work saves.
#ifdef __cplusplus
#define VSL_CPU_IF(c) if (c)
#else
#define VSL_CPU_IF(c)
#endif

#define VSL_PI 3.14159265358979323846
#define VSL_INV_PI 0.31830988618379067154

#endif
