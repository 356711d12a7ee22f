#include "app/commands.h"
#include "bench/runner.h"
#include "gpu/context.h"

namespace vsl {

int cmd_bench(const Options& o) {
  BenchOptions b;
  b.quick = o.quick;
  b.json = o.json;
  b.filter = o.filter;
  b.repetitions = o.repetitions;
  b.list = o.list;
  b.device = o.device;
  ContextOptions env;
  apply_validation_env(env);
  b.validation = o.validate || env.validation;
  b.sync_validation = env.sync_validation;
  return validation_status(run_bench(b));
}

}  // namespace vsl
