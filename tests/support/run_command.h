// Running the built `dyncomic` command from tests, the way a user would.
#pragma once

#include <string>
#include <vector>

namespace dyncomic::testing {

struct CommandResult {
  int exit_code = -1;  // the process's exit status; 128+N when killed by signal N
  std::string out;     // standard output
  std::string err;     // standard error
};

// Runs the dyncomic executable with `args` (no shell involved), feeding
// `stdin_text` on standard input; waits at most `timeout_seconds`.
CommandResult run_dyncomic(const std::vector<std::string>& args, const std::string& stdin_text = "",
                           int timeout_seconds = 300);

// The same for another program, found on PATH (e.g. Assimp's `assimp export`);
// throws std::runtime_error when it cannot be started.
CommandResult run_program(const std::string& program, const std::vector<std::string>& args,
                          const std::string& stdin_text = "", int timeout_seconds = 300);

// Whether `program` is on PATH.
bool have_program(const std::string& program);

}  // namespace dyncomic::testing
