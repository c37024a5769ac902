#pragma once
// A peer engine run as a child process and driven line by line: a line to its standard input, then
// its standard output read up to the next line that starts with a marker, every line copied to a log.
// dem-bench times a peer this way in chunks between runs of ours, so that both are timed within
// seconds of each other, in the same mood of this shared machine.
#include <sys/types.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace ballast::dem::bench {

class PeerProcess {
 public:
  // Starts argv[0] (looked up on PATH); its standard error goes to `log` as well.
  PeerProcess(const std::vector<std::string>& argv, const std::filesystem::path& log);
  ~PeerProcess();  // closes its input, so that it ends, and waits for it
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;

  // Stops the process and all its descendants (SIGSTOP), and lets them go on (SIGCONT). An idle
  // peer must not take a core from ours: an MPI rank waiting for its input line polls at full speed.
  void pause();
  void resume();

  void send(const std::string& line);
  // The next line of its output that starts with `marker`, without the newline. Throws, naming the
  // log, if the process ends first.
  std::string await(const std::string& marker);

 private:
  std::filesystem::path log_path_;
  pid_t pid_ = -1;
  std::FILE* to_child_ = nullptr;
  std::FILE* from_child_ = nullptr;
  std::FILE* log_ = nullptr;
};

}  // namespace ballast::dem::bench
