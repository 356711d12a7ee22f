// vsl: glossy global illumination with virtual spherical lights.
#include <cstdio>
#include <exception>

#include "app/commands.h"
#include "core/error.h"
#include "vsl_version.h"

int main(int argc, char** argv) {
  try {
    const vsl::Options o = vsl::parse_options(argc, argv);
    if (o.command == "help") {
      std::fputs(vsl::usage(argc > 2 ? o.scene : "").c_str(), stdout);
      return 0;
    }
    if (o.help) {
      std::fputs(vsl::usage(o.command).c_str(), stdout);
      return 0;
    }
    if (o.command == "version") {
      std::printf("vsl 0.1.0 (%s)\n", VSL_GIT_REVISION);
      return 0;
    }
    if (o.command == "devices") return vsl::cmd_devices(o);
    if (o.command == "lights") return vsl::cmd_lights(o);
    if (o.command == "compare") return vsl::cmd_compare(o);
    if (o.command == "merge") return vsl::cmd_merge(o);
    if (o.command == "view") return vsl::cmd_view(o);
    if (o.command == "bench") return vsl::cmd_bench(o);
    return vsl::cmd_render(o);
  } catch (const vsl::Error& e) {
    std::fprintf(stderr, "vsl: error: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "vsl: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vsl: internal error: %s\n", e.what());
    return 2;
  }
}
