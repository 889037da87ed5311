#pragma once
// Child processes of the campaign tool: a command run to its end with its output captured
// (sbatch, squeue, scontrol), and the wait status read as an exit code.
#include <filesystem>
#include <string>
#include <vector>

namespace uwx::campaign {

struct CommandResult {
  int code = -1;       ///< exit code; 127: could not be started; 128 + n: killed by signal n
  std::string output;  ///< stdout and stderr together
};

/// Run argv[0] (looked up on PATH) with the arguments, wait for it, capture what it prints.
CommandResult run_command(const std::vector<std::string>& argv);

/// waitpid's status as a shell's $?: the exit code, or 128 + the signal that ended it.
int exit_code_of(int wait_status);

/// The running executable (/proc/self/exe); empty where it cannot be read.
std::filesystem::path this_executable();

/// Whether `program` is an executable on PATH (or a path to one).
bool on_path(const std::string& program);

}  // namespace uwx::campaign
