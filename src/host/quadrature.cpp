#include "host/quadrature.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "shared/vsl.h"

namespace vsl {

namespace {

// Gauss-Kronrod 7/15 nodes and weights on [-1, 1] (Kronrod nodes; the odd
// ones are the Gauss nodes).
constexpr std::array<double, 8> kXk = {0.991455371120812639, 0.949107912342758525, 0.864864423359769073,
                                       0.741531185599394440, 0.586087235467691130, 0.405845151377397167,
                                       0.207784955007898468, 0.0};
constexpr std::array<double, 8> kWk = {0.022935322010529225, 0.063092092629978553, 0.104790010322250184,
                                       0.140653259715525919, 0.169004726639267903, 0.190350578064785410,
                                       0.204432940075298892, 0.209482141084727828};
constexpr std::array<double, 4> kWg = {0.129484966168869693, 0.279705391489276668, 0.381830050505118945,
                                       0.417959183673469388};

// Values are RGB; the error of a panel is its largest channel's.
using V = glm::dvec3;
using Fn = std::function<V(double)>;

double norm_max(const V& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// One panel: the Kronrod estimate and |K - G| as the error.
void gk15(const Fn& f, double a, double b, V& result, double& error) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const V fc = f(c);
  V k = fc * kWk[7], g = fc * kWg[3];
  for (int i = 0; i < 7; ++i) {
    const double x = h * kXk[i];
    const V s = f(c - x) + f(c + x);
    k += kWk[i] * s;
    if (i % 2 == 1) g += kWg[i / 2] * s;
  }
  result = k * h;
  error = norm_max((k - g) * h);
}

V adaptive(const Fn& f, double a, double b, double tol, int depth) {
  V r;
  double e;
  gk15(f, a, b, r, e);
  if (e <= tol || depth <= 0 || b - a < 1e-12) return r;
  const double m = 0.5 * (a + b);
  return adaptive(f, a, m, 0.5 * tol, depth - 1) + adaptive(f, m, b, 0.5 * tol, depth - 1);
}

// Integral over [a, b] split into n equal panels, each adaptive. The
// tolerance is relative to a first coarse estimate of the whole integral.
V integrate(const Fn& f, double a, double b, int n, double rel_tol) {
  double coarse = 0.0;
  const double h = (b - a) / n;
  for (int i = 0; i < n; ++i) {
    V r;
    double e;
    gk15(f, a + i * h, a + (i + 1) * h, r, e);
    coarse += norm_max(r);
  }
  const double tol = std::max(rel_tol * coarse, 1e-300) / n;
  V sum(0.0);
  for (int i = 0; i < n; ++i) sum += adaptive(f, a + i * h, a + (i + 1) * h, tol, 12);
  return sum;
}

V cone_quadrature_rgb(const glm::dvec3& axis, double sin2_a, const std::function<V(const glm::dvec3&)>& f,
                      double feature, double rel_tol);

void basis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
  const double s = n.z >= 0.0 ? 1.0 : -1.0;
  const double a = -1.0 / (s + n.z);
  const double k = n.x * n.y * a;
  t = glm::dvec3(1.0 + s * n.x * n.x * a, s * k, -s * n.x);
  b = glm::dvec3(k, s + n.y * n.y * a, -n.y);
}

double min_alpha(const shader::BrdfParams& b) { return std::min(b.alpha_t, b.alpha_b); }

}  // namespace

double cone_quadrature(const glm::dvec3& axis, double sin2_a,
                       const std::function<double(const glm::dvec3&)>& f, double feature,
                       double rel_tol) {
  return cone_quadrature_rgb(axis, sin2_a, [&](const glm::dvec3& w) { return V(f(w)); }, feature,
                             rel_tol).x;
}

namespace {

V cone_quadrature_rgb(const glm::dvec3& axis, double sin2_a, const std::function<V(const glm::dvec3&)>& f,
                      double feature, double rel_tol) {
  const double s2 = std::clamp(sin2_a, 0.0, 1.0);
  const double a = std::asin(std::sqrt(s2));
  glm::dvec3 t, b;
  basis(axis, t, b);
  feature = std::max(feature, 1e-4);
  const int n_theta = std::clamp(int(std::ceil(a / (0.5 * feature))), 2, 400);
  auto over_phi = [&](double theta) {
    const double st = std::sin(theta), ct = std::cos(theta);
    if (st <= 0.0) return V(0.0);
    const int n_phi = std::clamp(int(std::ceil(2.0 * M_PI * st / (0.5 * feature))), 4, 800);
    auto g = [&](double phi) {
      return f(t * (st * std::cos(phi)) + b * (st * std::sin(phi)) + axis * ct);
    };
    return st * integrate(g, 0.0, 2.0 * M_PI, n_phi, rel_tol);
  };
  return integrate(over_phi, 0.0, a, n_theta, rel_tol);
}

}  // namespace

glm::dvec3 vsl_quadrature(const shader::Receiver& r, const shader::VslLight& L, double rel_tol) {
  glm::vec3 axis;
  const float sin2 = shader::vsl_cone(r, L, axis);
  const double radius = L.p_radius.w;
  const double norm = 1.0 / (M_PI * radius * radius);
  double feature = min_alpha(r.brdf);
  if (shader::light_kind(L) == VL_SURFACE) feature = std::min(feature, min_alpha(shader::light_brdf(L)));
  // The reflected lobe is about twice as wide as alpha in direction space.
  feature = std::min(2.0 * feature, 1.0);
  auto f = [&](const glm::dvec3& w) { return V(shader::light_integrand(r, L, glm::vec3(w), false)); };
  return glm::dvec3(L.phi) * norm * cone_quadrature_rgb(glm::dvec3(axis), sin2, f, feature, rel_tol);
}

}  // namespace vsl
