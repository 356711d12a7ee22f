// A Vulkan context for tests, with the validation layer on whenever CTest
// sets VSL_VALIDATION (it always does); tests assert it stayed silent.
#pragma once

#include <memory>

#include "gpu/context.h"

namespace vsl::test {

inline std::unique_ptr<Context> make_test_context() {
  ContextOptions o;
  o.quiet = true;
  apply_validation_env(o);
  return std::make_unique<Context>(o);
}

}  // namespace vsl::test
