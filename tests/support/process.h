// Runs the vsl binary as a user would and captures its exit status and
// combined output.
#pragma once

#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace vsl::test {

struct RunResult {
  int status = -1;
  std::string output;
};

inline RunResult run_vsl(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + (env.empty() ? "" : " ") + "'" VSL_BINARY "' " + args + " 2>&1";
  RunResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

}  // namespace vsl::test
