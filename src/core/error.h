// Errors: one exception type for user-facing failures (bad files, flags,
// resources). Its message is a single line naming the file and the object.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace vsl {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Concatenates streamable arguments into a string (GCC 12 has no <format>).
template <class... Args>
std::string cat(Args&&... args) {
  std::ostringstream s;
  (s << ... << std::forward<Args>(args));
  return s.str();
}

template <class... Args>
[[noreturn]] void fail(Args&&... args) {
  throw Error(cat(std::forward<Args>(args)...));
}

}  // namespace vsl
