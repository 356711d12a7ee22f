// Runs shaders/vsl_eval.comp: the shared light contributions evaluated on
// the GPU for a list of cases, so tests can hold them against the CPU.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "gpu/context.h"
#include "shared/eval.h"

namespace vsl {

std::vector<glm::vec3> evaluate_on_gpu(Context& ctx, const std::vector<shader::EvalCase>& cases);

}  // namespace vsl
