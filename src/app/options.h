// One options struct for every subcommand, parsed once (pbrt-v4 habit): the
// same flags mean the same thing in render, view and bench.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/metrics.h"
#include "render/settings.h"

namespace vsl {

struct Options {
  std::string command;  // "render", "view", "lights", "compare", "devices", "help", "version"
  std::string scene = "cornell-glossy";
  std::string exr;      // -o; default "<scene stem>.exr"
  std::string png;      // --png; default: the EXR path with .png
  std::string stats;    // --stats
  std::string device;   // --device NAME|INDEX
  float exposure = 0.0f;
  double budget = 0.0;  // render --budget: seconds for the whole run; 0 = off
  bool validate = false;
  bool help = false;
  RenderSettings render;
  // --look-at EX,EY,EZ,TX,TY,TZ[,UX,UY,UZ] and --fov DEG (vertical) replace
  // the scene's camera (render and view alike).
  std::optional<std::array<float, 9>> look_at;
  float fov_degrees = 0.0f;  // 0 = the scene camera's
  // Light from far away (render, view, lights): --env FILE (.exr/.hdr,
  // equirectangular) turned --env-rotate DEG about +Y, or --sky R,G,B.
  std::string env;
  float env_rotate_degrees = 0.0f;
  std::optional<std::array<float, 3>> sky;
  // --subdivide N: split the non-emissive triangles until the scene has N
  // (scene/subdivide.h), for measuring scale on unchanged geometry.
  std::size_t subdivide = 0;
  // vsl view.
  int frames = 0;                 // --frames N: run N frames, then exit (0 = until closed)
  std::string screenshot;         // --screenshot FILE.exr|.png: written on exit (and by F12)
  std::string camera_path;        // --camera-path FILE: one scripted action per frame
  std::string window_shot;        // --window-shot FILE.png: the last frame's window, panel included
  // vsl bench.
  bool quick = false;       // --quick: the CI set
  std::string filter;       // --filter REGEX
  int repetitions = 1;      // --repetitions N
  bool list = false;        // --list
  std::set<std::string> given;    // every flag on the command line, for per-command defaults
  // Virtual lights (vsl lights; later render --method vsl).
  std::uint64_t lights = 10000;  // --lights: target count of virtual lights
  int radius_k = 10;             // --radius-k
  float radius_scale = 2.0f;     // --radius-scale (docs/radius.md)
  float radius_constant = 0.0f;  // --radius-constant F: F * scene radius; 0 = k-NN
  std::string json;              // --json
  // vsl compare IMAGE REFERENCE.
  std::string image;                                       // IMAGE
  std::string reference;                                   // REFERENCE
  std::vector<std::string> parts;                          // vsl merge OUT PARTS...
  std::string error_image;                                 // --error-image
  std::string diff_png;                                    // --diff-png
  float diff_range = 0.5f;                                 // --diff-range
  double threshold = kDefaultErrorThreshold;               // --threshold (fraction_over)
  std::vector<std::pair<std::string, double>> fail_above;  // --fail-above METRIC=VALUE, in order
  std::vector<std::string> args;  // the command line as given, for metadata
};

// Throws vsl::Error with a one-line message naming the flag and the value.
Options parse_options(int argc, const char* const* argv);

std::string usage(const std::string& command);

}  // namespace vsl
