// Progress of a long stage on stderr: "render: shading 3/8 (37%)", rewritten in
// place on a terminal, one line per 10% otherwise (logs stay short).
#pragma once

#include <chrono>
#include <string>

namespace vsl {

class Progress {
 public:
  Progress(std::string label, long total, bool quiet);
  ~Progress();
  void update(long done);
  void finish();

 private:
  std::string label_;
  long total_;
  bool quiet_;
  bool tty_;
  bool finished_ = false;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace vsl
