// The non-finite guard (--check, and the tests): NaN and Inf values counted
// after each stage, so a bad value is traced to where it first appeared.
#pragma once

#include <cstddef>
#include <vector>

#include "gpu/context.h"
#include "host/mrcs.h"
#include "render/gbuffer_pass.h"
#include "shared/light.h"

namespace vsl {

std::size_t nonfinite_lights(const std::vector<shader::VslLight>& lights);
std::size_t nonfinite_matrix(const ReducedMatrix& m);
// Reads every G-buffer image back (after the frame: it leaves them in
// TRANSFER_SRC layout) and counts non-finite R, G, B values.
std::size_t nonfinite_gbuffer(Context& ctx, const GbufferPass& gbuffer, VkRect2D area = {});

}  // namespace vsl
