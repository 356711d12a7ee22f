// The sweep tools' command lines: flags with checked values and one
// positional scene. A bad one is a one-line error (vsl::fail) naming the
// flag, where std::atoi would have read "abc" as 0.
#pragma once

#include <cerrno>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace vsl::sweep {

class Args {
 public:
  Args(int argc, char** argv) : argc_(argc), argv_(argv) {}
  // Steps to the next argument; false past the last.
  bool next() {
    if (++i_ >= argc_) return false;
    arg_ = argv_[i_];
    return true;
  }
  const std::string& arg() const { return arg_; }
  bool positional() const { return !arg_.empty() && arg_[0] != '-'; }
  [[noreturn]] void unknown() const { fail("unknown option '", arg_, "'"); }

  // The current flag's value, taken from the next argument.
  std::string value() {
    if (i_ + 1 >= argc_) fail(arg_, ": missing value");
    return argv_[++i_];
  }
  long long integer(long long lo, long long hi) {
    const std::string flag = arg_, v = value();
    char* end = nullptr;
    errno = 0;
    const long long x = std::strtoll(v.c_str(), &end, 10);
    if (v.empty() || *end || errno || x < lo || x > hi)
      fail(flag, ": expected an integer from ", lo, " to ", hi, ", got '", v, "'");
    return x;
  }
  double real(double lo, double hi) {
    const std::string flag = arg_, v = value();
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end || errno || !(x >= lo && x <= hi))
      fail(flag, ": expected a number from ", lo, " to ", hi, ", got '", v, "'");
    return x;
  }

 private:
  int argc_;
  char** argv_;
  int i_ = 0;
  std::string arg_;
};

}  // namespace vsl::sweep
