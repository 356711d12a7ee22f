// Runs the vsl binary as a user would and captures its exit status and
// combined output.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace vsl::test {

struct RunResult {
  int status = -1;
  std::string output;
};

inline RunResult run_command(const std::string& cmd);

inline RunResult run_vsl(const std::string& args, const std::string& env = "") {
  return run_command(env + (env.empty() ? "" : " ") + "'" VSL_BINARY "' " + args + " 2>&1");
}

// `vsl view ...` on a virtual X display. xvfb-run -a takes the first free
// display from -n on; starting each test process elsewhere keeps parallel
// tests from racing for the same one. The X authority file lives in our own
// temporary directory (-f): xvfb-run's own one failed to clean up once in CI
// and then exited 5 in place of the command's status.
inline RunResult run_view(const std::string& args, const std::string& env = "") {
  std::string dir = "/tmp/vsl-xauth-XXXXXX";
  if (const char* t = std::getenv("TMPDIR"); t && *t) dir = std::string(t) + "/vsl-xauth-XXXXXX";
  if (!::mkdtemp(dir.data())) return {};
  const std::string first = std::to_string(100 + ::getpid() % 800);
  RunResult r = run_command(env + (env.empty() ? "" : " ") + "xvfb-run -a -n " + first + " -f '" + dir +
                            "/Xauthority' -s '-screen 0 1024x768x24' '" VSL_BINARY "' view " + args + " 2>&1");
  run_command("rm -rf '" + dir + "'");
  return r;
}

inline RunResult run_command(const std::string& cmd) {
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

// A user error as vsl reports one: exit 1, exactly one line of output,
// starting "vsl: error:", naming `needle`.
inline void expect_one_line_error(const RunResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.output.rfind("vsl: error: ", 0), 0u) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << "missing '" << needle << "' in: " << r.output;
}

}  // namespace vsl::test
