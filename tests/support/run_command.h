// Runs a shell command and collects what it prints (stdout and stderr).
#pragma once

#include <string>

namespace c2g2::test {

struct CommandRun {
  int exit_code = -1;  // -1 when it did not exit normally
  std::string output;
};

CommandRun run_command(const std::string& command);
// `text` as one single-quoted shell word.
std::string shell_quote(const std::string& text);

}  // namespace c2g2::test
