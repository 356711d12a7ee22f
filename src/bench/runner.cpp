#include "bench/runner.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <unistd.h>
#include <vector>

#include "gpu/calibration.h"
#include "bench/cases.h"
#include "core/error.h"
#include "core/image.h"
#include "gpu/context.h"
#include "vsl_version.h"

namespace vsl {

int run_bench(const BenchOptions& o) {
  if (!o.filter.empty()) {
    try {
      std::regex re(o.filter, std::regex::extended);
    } catch (const std::regex_error& e) {
      fail("--filter: '", o.filter, "' is not a regular expression (", e.what(), ")");
    }
  }
  std::string tmp;
  if (!o.json.empty()) {
    check_writable(o.json);
    const std::filesystem::path p(o.json);
    tmp = (p.parent_path() / ("." + p.filename().string() + ".tmp-" + std::to_string(::getpid()))).string();
  }
  ContextOptions co = o.context;
  co.quiet = true;
  Context ctx(co);

  // The calibration kernel first (gpu/calibration.h).
  BenchConfig cfg;
  cfg.quick = o.quick;
  cfg.calibration = calibrate(ctx, o.quick ? 16384 : 65536);
  if (!(cfg.calibration.ns_per_sample > 0.0)) fail("bench: ", ctx.device_name(), " gives no GPU timestamps");

  register_cases(ctx, cfg);
  std::vector<std::string> args = {"vsl bench"};
  if (!o.filter.empty()) args.push_back("--benchmark_filter=" + o.filter);
  if (o.list) args.push_back("--benchmark_list_tests=true");
  if (o.repetitions > 1) args.push_back("--benchmark_repetitions=" + std::to_string(o.repetitions));
  if (!tmp.empty()) {
    args.push_back("--benchmark_out=" + tmp);
    args.push_back("--benchmark_out_format=json");
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  int argc = int(argv.size());
  benchmark::Initialize(&argc, argv.data());
  benchmark::AddCustomContext("vsl_version", VSL_GIT_REVISION);
  benchmark::AddCustomContext("vsl_device", ctx.device_name());
  benchmark::AddCustomContext("vsl_quick", o.quick ? "true" : "false");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", cfg.calibration.ns_per_sample);
  benchmark::AddCustomContext("vsl_calibration_ns_per_sample", buf);
  const std::size_t ran = benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (ran == 0 && !o.list) {
    if (!tmp.empty()) std::filesystem::remove(tmp);
    fail("bench: no case matches --filter '", o.filter, "' (see 'vsl bench --list')");
  }
  if (!tmp.empty() && !o.list) {
    std::error_code ec;
    std::filesystem::rename(tmp, o.json, ec);
    if (ec) {
      std::filesystem::remove(tmp);
      fail(o.json, ": cannot write: ", ec.message());
    }
  }
  return ctx.validation_messages();
}

}  // namespace vsl
