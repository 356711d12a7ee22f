#include "app/commands.h"

namespace vsl {

ContextOptions context_options(const Options& o) {
  ContextOptions co;
  co.device = o.device;
  co.validation = o.validate;
  co.quiet = o.render.quiet;
  apply_validation_env(co);
  return co;
}

}  // namespace vsl
