#pragma once
// Shared by the CLI tests: run the built `tarsus` binary (TARSUS_BINARY) and capture what
// it prints and its exit code.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace tarsus::cli_test {

struct Result {
  int exit_code = -1;
  std::string out;  // stdout (stderr is appended when merge_stderr)
};

// Any shell command line: its stdout and exit code.
inline Result run_shell(const std::string& cmd) {
  Result r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline Result run(const std::string& args, bool merge_stderr = false) {
  return run_shell(std::string("'") + TARSUS_BINARY + "' " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null"));
}

}  // namespace tarsus::cli_test
