// One options struct for every subcommand, parsed once (pbrt-v4 habit): the
// same flags mean the same thing in render, view and bench.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/metrics.h"
#include "render/settings.h"

namespace vsl {

struct Options {
  std::string command;  // "render", "lights", "compare", "devices", "help", "version"
  std::string scene = "cornell-glossy";
  std::string exr;      // -o; default "<scene stem>.exr"
  std::string png;      // --png; default: the EXR path with .png
  std::string stats;    // --stats
  std::string device;   // --device NAME|INDEX
  float exposure = 0.0f;
  bool validate = false;
  bool help = false;
  RenderSettings render;
  // Virtual lights (vsl lights; later render --method vsl).
  std::uint64_t lights = 10000;  // --lights: target count of virtual lights
  int radius_k = 10;             // --radius-k
  float radius_scale = 2.0f;     // --radius-scale (docs/radius.md)
  float radius_constant = 0.0f;  // --radius-constant F: F * scene radius; 0 = k-NN
  std::string json;              // --json
  // vsl compare IMAGE REFERENCE.
  std::string image;                                       // IMAGE
  std::string reference;                                   // REFERENCE
  std::string error_image;                                 // --error-image
  double threshold = kDefaultErrorThreshold;               // --threshold (fraction_over)
  std::vector<std::pair<std::string, double>> fail_above;  // --fail-above METRIC=VALUE, in order
  std::vector<std::string> args;  // the command line as given, for metadata
};

// Throws vsl::Error with a one-line message naming the flag and the value.
Options parse_options(int argc, const char* const* argv);

std::string usage(const std::string& command);

}  // namespace vsl
