// vsl merge OUT.exr PARTS...: one image from the tiles and pass ranges of
// a render made in parts (core/image_merge.h).
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_merge.h"

namespace vsl {

int cmd_merge(const Options& o) {
  check_writable(o.exr);
  std::vector<ImagePart> parts;
  for (const std::string& p : o.parts) {
    std::error_code ec;
    if (std::filesystem::equivalent(p, o.exr, ec)) fail(o.exr, ": is also a part; merge into another file");
    parts.push_back(read_part(p));
  }
  MergedImage m = merge_parts(parts);
  std::string command = "vsl merge";
  for (std::size_t i = 2; i < o.args.size(); ++i) command += " " + o.args[i];
  m.meta.emplace_back("vsl:command", command);
  write_exr(o.exr, m.image, m.meta);  // atomic: a failed merge leaves OUT as it was
  if (!o.render.quiet)
    std::fprintf(stderr, "vsl: wrote %s (%dx%d from %zu parts: %d tiles x %d pass ranges)\n", o.exr.c_str(),
                 m.image.width, m.image.height, parts.size(), m.tiles, m.pass_ranges);
  return 0;
}

}  // namespace vsl
