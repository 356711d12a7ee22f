// VSL radii (docs/method.md section 4): r_i = scale * distance from light i to
// its k-th nearest other light, found with a kd-tree over the positions, so
// the radius follows the local density and shrinks as lights are added.
#pragma once

#include <vector>

#include "host/virtual_light.h"
#include "scene/scene.h"

namespace vsl {

struct RadiusOptions {
  int k = 10;               // neighbour rank, >= 1
  float scale = 1.0f;       // multiplies the k-NN distance (not the constant radius)
  bool constant = false;    // every light gets constant_fraction * R
  float constant_fraction = 0.01f;  // of the scene's bounding-sphere radius R
};

struct RadiusStats {
  float min = 0.0f;
  float median = 0.0f;  // element n/2 of the sorted radii (the upper middle)
  float max = 0.0f;
};

// Sets VirtualLight::radius for every light; all radii come out finite and
// positive. Rules:
//   - "other" lights exclude the light itself; coincident lights count as
//     separate others (each at distance 0);
//   - fewer than k others: the distance to the farthest one;
//   - a k-th distance of 0 (more than k lights at one point, e.g. the
//     bounce-0 records of a point light): the distance to the nearest light
//     at another position, so a stack of coincident lights gets the radius
//     the stack's neighbourhood gives;
//   - all lights at one point: the constant radius.
// The constant radius is constant_fraction * scene.bounds.radius(), or of the
// lights' own bounding radius when the scene has no extent, or 1.
// Throws vsl::Error for k < 1, a non-finite position, or a scale <= 0.
RadiusStats assign_radii(std::vector<VirtualLight>& lights, const Scene& scene,
                         const RadiusOptions& options);

// The renderer's radii: the indirect lights (bounce >= 1) sized among
// themselves by assign_radii's rules, and radius 0 for the bounce-0 records,
// which sample the sources exactly (a VPL) and are not counted as anyone's
// neighbours: a stack of emitter samples or point-light records would
// otherwise shrink the spheres of the indirect lights near a source.
// Returns the indirect lights' statistics.
RadiusStats assign_indirect_radii(std::vector<VirtualLight>& lights, const Scene& scene,
                                  const RadiusOptions& options);

RadiusStats radius_stats(const std::vector<VirtualLight>& lights);

}  // namespace vsl
