// vsl compare: error metrics of a render against a reference (core/metrics.h).
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/false_colour.h"
#include "core/image.h"
#include "core/metrics.h"

namespace vsl {

int cmd_compare(const Options& o) {
  if (!o.json.empty()) check_writable(o.json);
  if (!o.error_image.empty()) check_writable(o.error_image);
  if (!o.diff_png.empty()) check_writable(o.diff_png);
  const Image img = read_exr(o.image);
  const Image ref = read_exr(o.reference);
  if (img.width != ref.width || img.height != ref.height)
    fail("size mismatch: '", o.image, "' is ", img.width, "x", img.height, " but reference '", o.reference, "' is ",
         ref.width, "x", ref.height);
  if (const std::size_t n = ref.count_nonfinite(); n > 0)
    fail(o.reference, ": reference has ", n, " non-finite values (NaN or Inf) in R, G, B");

  const Metrics m = compare_images(img, ref, o.threshold);
  const auto values = metric_values(m);
  for (const auto& [name, v] : values) std::printf("%-16s %.9g\n", name.c_str(), v);
  std::fflush(stdout);

  if (!o.json.empty()) {
    nlohmann::json j;
    j["image"] = o.image;
    j["reference"] = o.reference;
    j["width"] = img.width;
    j["height"] = img.height;
    j["threshold"] = o.threshold;
    for (const auto& [name, v] : values) {
      if (name == "pixels" || name == "nonfinite") j[name] = std::uint64_t(v);
      else j[name] = v;  // a NaN or Inf (no finite pixel, black reference) is written as null
    }
    const std::string text = j.dump(2) + "\n";
    AtomicFile f(o.json);
    f.write(text.data(), text.size());
    f.commit();
  }
  if (!o.error_image.empty()) {
    std::string command;
    for (const std::string& a : o.args) command += (command.empty() ? "" : " ") + a;
    write_exr(o.error_image, relative_error_image(img, ref),
              {{"vsl:command", command}, {"vsl:image", o.image}, {"vsl:reference", o.reference},
               {"vsl:errorMetric", "(x-r)^2/(r^2+0.01)"}});
  }
  if (!o.diff_png.empty())
    write_png_rgb8(o.diff_png, img.width, img.height, difference_picture(img, ref, o.diff_range));

  int status = 0;
  for (const auto& [name, limit] : o.fail_above) {
    double v = 0.0;
    for (const auto& [n, x] : values)
      if (n == name) v = x;
    if (!(v <= limit)) {  // NaN fails too
      std::fprintf(stderr, "vsl: %s %.9g is above %.9g\n", name.c_str(), v, limit);
      status = 4;
    }
  }
  return status;
}

}  // namespace vsl
