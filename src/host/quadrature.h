// Deterministic quadrature of the VSL integral in double precision: the
// reference the Monte Carlo estimator (shaders/shared/vsl.h) is tested against.
#pragma once

#include <functional>

#include <glm/glm.hpp>

#include "shared/light.h"

namespace vsl {

// Integral over the cone {w : angle(w, axis) <= a} of f(w) dw, with
// sin^2(a) given, by nested adaptive Gauss-Kronrod (7/15) in (theta, phi).
// `feature` is the angular width (radians) of the narrowest peak f may have;
// the initial panels are a fraction of it so no peak is stepped over.
double cone_quadrature(const glm::dvec3& axis, double sin2_a,
                       const std::function<double(const glm::dvec3&)>& f, double feature,
                       double rel_tol = 1e-6);

// Phi / (pi r^2) * Integral_cone F(w) dw for one light and receiver, the
// quantity vsl_contribution estimates (no visibility).
glm::dvec3 vsl_quadrature(const shader::Receiver& r, const shader::VslLight& L, double rel_tol = 1e-6);

}  // namespace vsl
