#include "host/memory_budget.h"

#include <cstdio>
#include <unistd.h>

#include "core/error.h"
#include "host/virtual_light.h"
#include "shared/light.h"

namespace vsl {

std::uint64_t host_bytes_for(std::uint64_t lights, std::uint64_t rows) {
  // Per light: the traced record, the packed GPU record, and nanoflann's
  // index and query buffers (measured: ~200 B per light at 1e6 in all).
  const std::uint64_t per_light = sizeof(VirtualLight) + sizeof(shader::VslLight) + 64;
  const std::uint64_t matrix = rows * lights * 12;  // glm::vec3 per entry
  return lights * per_light + matrix;
}

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : 0;
}

void check_host_memory(std::uint64_t lights, std::uint64_t rows) {
  const std::uint64_t total = physical_memory_bytes();
  if (total == 0) return;
  const std::uint64_t need = host_bytes_for(lights, rows);
  if (need <= total / 10 * 8) return;
  const double gib = 1024.0 * 1024.0 * 1024.0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.1f GiB, more than 80 %% of this machine's %.1f GiB", double(need) / gib,
                double(total) / gib);
  fail("--lights ", lights, rows ? cat(" with --rows ", rows) : std::string(), ": needs about ", buf,
       rows ? "; use fewer rows or lights" : "; use fewer lights");
}

}  // namespace vsl
