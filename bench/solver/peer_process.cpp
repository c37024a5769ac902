#include "peer_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace ballast::dem::bench {
namespace {

std::runtime_error system_error(const std::string& what) { return std::runtime_error(what + ": " + std::strerror(errno)); }

}  // namespace

PeerProcess::PeerProcess(const std::vector<std::string>& argv, const std::filesystem::path& log) : log_path_(log) {
  // A peer that dies while we write to it must show up as an error here, not end dem-bench.
  std::signal(SIGPIPE, SIG_IGN);
  int in[2], out[2];
  // Close-on-exec: the child keeps only the ends that dup2 puts on 0, 1 and 2.
  if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0) throw system_error("dem-bench: pipe");
  const int log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (log_fd < 0) throw system_error("dem-bench: cannot write " + log.string());
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int spawned = posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(in[0]);
  close(out[1]);
  if (spawned != 0) {
    close(in[1]);
    close(out[0]);
    close(log_fd);
    errno = spawned;
    throw system_error("dem-bench: cannot start " + argv.front());
  }
  to_child_ = fdopen(in[1], "w");
  from_child_ = fdopen(out[0], "r");
  log_ = fdopen(log_fd, "a");
}

PeerProcess::~PeerProcess() {
  std::fclose(to_child_);
  char line[4096];
  while (std::fgets(line, sizeof line, from_child_)) std::fputs(line, log_);
  std::fclose(from_child_);
  std::fclose(log_);
  int status = 0;
  waitpid(pid_, &status, 0);
}

void PeerProcess::send(const std::string& line) {
  if (std::fputs((line + "\n").c_str(), to_child_) < 0 || std::fflush(to_child_) != 0)
    throw std::runtime_error("dem-bench: the peer stopped reading its input; see " + log_path_.string());
}

std::string PeerProcess::await(const std::string& marker) {
  std::string line;
  char part[4096];
  while (std::fgets(part, sizeof part, from_child_)) {
    std::fputs(part, log_);
    line += part;
    if (line.back() != '\n') continue;  // a line longer than the buffer
    line.pop_back();
    if (line.rfind(marker, 0) == 0) {
      std::fflush(log_);
      return line;
    }
    line.clear();
  }
  std::fflush(log_);
  throw std::runtime_error("dem-bench: the peer ended before it printed " + marker + "; see " + log_path_.string());
}

}  // namespace ballast::dem::bench
