#pragma once
// Runs one SLURM client program (sbatch, squeue, sacct, scancel) with its output captured and a
// deadline, so that a hung controller can delay the runner but never freeze it.
#include <chrono>
#include <string>
#include <vector>

namespace flow {

struct ProcessResult {
  int exit_status = -1;  // exit code, 128 + signal, or -1 when it could not start or ran past the deadline
  bool timed_out = false;
  std::string out, err;
};

// The child gets its own process group (a Ctrl-C at the terminal must not kill a scancel that is
// cleaning up after it) and an empty signal mask; stdin is /dev/null.
ProcessResult run_process(const std::vector<std::string>& argv, std::chrono::milliseconds deadline);

}  // namespace flow
