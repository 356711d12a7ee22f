#include "core/progress.h"

#include <cstdio>
#include <unistd.h>

namespace vsl {

Progress::Progress(std::string label, long total, bool quiet)
    : label_(std::move(label)), total_(total > 0 ? total : 1), quiet_(quiet),
      tty_(isatty(fileno(stderr)) != 0), start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(long done) {
  if (quiet_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  const int pct = int(100 * done / total_);
  if (tty_) {
    if (now - last_ < std::chrono::milliseconds(200) && done < total_) return;
    std::fprintf(stderr, "\r%s %ld/%ld (%d%%)", label_.c_str(), done, total_, pct);
    std::fflush(stderr);
  } else {
    if (pct / 10 == last_decile_) return;
    last_decile_ = pct / 10;
    std::fprintf(stderr, "%s %ld/%ld (%d%%)\n", label_.c_str(), done, total_, pct);
  }
  last_ = now;
}

void Progress::finish() {
  if (quiet_ || finished_) return;
  finished_ = true;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "%s%s done in %.2f s\n", tty_ ? "\r" : "", label_.c_str(), s);
}

}  // namespace vsl
