#pragma once
// Running a program from a test: a shell command, or the hsri3d program itself (HSRI3D_BINARY,
// which every test program is given), with what it printed.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace hsri3d::test {

// Runs `cmd` in the shell; `output` receives what it wrote to standard output (add 2>&1 to the
// command for standard error too). Returns its exit code, -1 when it could not be started or did
// not exit normally.
inline int run_command(const std::string& cmd, std::string& output) {
  output.clear();
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, n);
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The hsri3d program with these arguments; standard error is included in `output`.
inline int run_program(const std::string& args, std::string& output) {
  return run_command(std::string(HSRI3D_BINARY) + " " + args + " 2>&1", output);
}

}  // namespace hsri3d::test
