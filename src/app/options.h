// One options struct for every subcommand, parsed once (pbrt-v4 habit): the
// same flags mean the same thing in render, view and bench.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/settings.h"

namespace vsl {

struct Options {
  std::string command;  // "render", "devices", "help", "version"
  std::string scene = "cornell-glossy";
  std::string exr;      // -o; default "<scene stem>.exr"
  std::string png;      // --png; default: the EXR path with .png
  std::string stats;    // --stats
  std::string device;   // --device NAME|INDEX
  float exposure = 0.0f;
  bool validate = false;
  bool help = false;
  RenderSettings render;
  std::vector<std::string> args;  // the command line as given, for metadata
};

// Throws vsl::Error with a one-line message naming the flag and the value.
Options parse_options(int argc, const char* const* argv);

std::string usage(const std::string& command);

}  // namespace vsl
