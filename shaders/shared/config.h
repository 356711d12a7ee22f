// The constants both sides use, in one place: workgroup sizes (the shaders'
// local sizes and the host's dispatch counts), caps, and the epsilons of
// the estimators and the shadow maps. Plain #defines, so GLSL and C++ read
// the same values.
#ifndef VSL_SHARED_CONFIG_H
#define VSL_SHARED_CONFIG_H

// Workgroups: per-pixel passes are 8x8 tiles, per-item passes 64 wide.
#define CONFIG_PIXEL_GROUP 8
#define CONFIG_ITEM_GROUP 64

// A light on a surface is lifted this fraction of the scene radius off it,
// on its own side, for its shadow map (and a row's cube map off its pixel's
// surface), so the surface does not shadow its own light.
#define CONFIG_LIGHT_LIFT 1e-5

// Below this sin^2(a) (d/r above ~1e3) the cone is so small that F is
// constant over it to far better than float noise: the integral is
// F(w_c) * Omega, evaluated exactly instead of sampled.
#define VSL_FAR_SIN2 1e-6
// The facing early-out's margin, as a fraction of the centre's distance
// (about 0.06 degrees of the receiver's and the light's horizons).
#define VSL_FACING_MARGIN 1e-3
// Hard cap on iterations per (point, light): bounds the shader's loop.
#define VSL_MAX_SAMPLES 64
// A BRDF strategy runs only while the cone is at least 1 / this of its
// lobe's solid angle (shared/vsl.h): a wider lobe lands in the cone rarely.
#define VSL_STRATEGY_WIDTH 4.0
// When the cone is this much narrower than both lobes, only the cone
// strategy runs (uniform cone samples; still unbiased). It is exactly where
// no BRDF strategy would run either, so the balance heuristic there would be
// the same samples at the same weights by a costlier path (at 0.05 the pairs
// between took the full loop for the same value, up to rounding;
// docs/bench.md).
#define VSL_CONE_ONLY (1.0 / VSL_STRATEGY_WIDTH)

// Below this alpha the GGX lobe is narrower than float32 can evaluate
// stably (docs/method.md section 9); such surfaces are treated as this sharp.
#define VSL_MIN_ALPHA 1e-4

// Depth is reversed (1 at the near plane, toward 0 far away) with no far
// plane: a 90-degree face maps z in [near, inf) to depth = near / z, whose
// float32 precision is relative (~6e-8 of z at every distance). So the near
// plane can sit at 1e-6 of the scene's size and nothing next to a light (an
// occluder a few millimetres from it, a thin shelf it lies on) is clipped.
// The compare is "lit when the point's depth >= the map's" (GREATER_OR_EQUAL),
// the clear value 0, and the raster bias negative (away from the light).
#define SHADOW_NEAR_FRACTION 1e-6

#endif
