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
  b.context = context_options(o);
  return validation_status(run_bench(b));
}

}  // namespace vsl
