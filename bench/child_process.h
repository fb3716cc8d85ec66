// Running one benchmark size in a child process of its own (so that its peak RSS is its own).
#pragma once

#include <cstdio>
#include <optional>
#include <string>

namespace collbing::bench {

struct ChildOutput {
  std::string text;  ///< Everything the child wrote to stdout.
  bool ok = false;   ///< The child exited with status 0.
  int status = 0;    ///< pclose()'s status (a wait status).
};

/// Runs `command` through the shell and collects its stdout. nullopt when it cannot start.
inline std::optional<ChildOutput> runChild(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    std::perror("popen");
    return std::nullopt;
  }
  ChildOutput out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) {
    out.text += buf;
  }
  out.status = pclose(pipe);
  out.ok = out.status == 0;
  return out;
}

}  // namespace collbing::bench
