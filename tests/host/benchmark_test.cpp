// Light tracing and radius timings on cornell-glossy, printed, not asserted.
// Run with: vsl_tests --gtest_also_run_disabled_tests --gtest_filter='HostBenchmark*'
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "host/light_tracer.h"
#include "host/radius.h"
#include "host/ray_scene.h"
#include "scene/builtin.h"

using namespace vsl;

namespace {

// A /proc/self/status field in KiB (VmRSS, VmHWM), -1 if unavailable.
long status_kib(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  return -1;
}

// Resets the peak RSS (VmHWM) to the current RSS (Linux >= 4.0).
void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST(HostBenchmark, DISABLED_TraceAndRadiusOnCornellGlossy) {
  const Scene scene = load_scene("cornell-glossy");
  const RayScene rays(scene);
  std::printf("sizeof(VirtualLight) = %zu bytes, %zu triangles\n", sizeof(VirtualLight),
              scene.triangle_count());
  for (std::uint64_t target : {10000ull, 100000ull, 1000000ull}) {
    reset_peak();
    const long rss0 = status_kib("VmRSS");
    LightTraceOptions o;
    o.target_lights = target;
    auto t0 = std::chrono::steady_clock::now();
    LightSet set = trace_lights(rays, scene, o);
    const double t_trace = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const RadiusStats st = assign_radii(set.lights, scene, RadiusOptions{});
    const double t_radius = seconds_since(t0);
    const long peak = status_kib("VmHWM");
    std::printf(
        "%8llu lights (%llu paths): trace %.3f s, radius %.3f s, peak +%.1f MiB over %.1f MiB;"
        " radius min %.4g median %.4g max %.4g\n",
        (unsigned long long)set.lights.size(), (unsigned long long)set.paths, t_trace, t_radius,
        (peak - rss0) / 1024.0, rss0 / 1024.0, double(st.min), double(st.median), double(st.max));
  }
}
