#include "peer_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace ballast::dem::bench {
namespace {

std::runtime_error system_error(const std::string& what) { return std::runtime_error(what + ": " + std::strerror(errno)); }

// root and every process below it, from the parent ids in /proc/<pid>/stat.
std::vector<pid_t> process_tree(pid_t root) {
  std::multimap<pid_t, pid_t> children;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto end_of_name = stat.rfind(')');  // the command's name may hold spaces and brackets
    if (end_of_name == std::string::npos) continue;
    std::istringstream fields(stat.substr(end_of_name + 1));
    char state = 0;
    pid_t parent = 0;
    if (fields >> state >> parent) children.emplace(parent, static_cast<pid_t>(std::stol(name)));
  }
  std::vector<pid_t> tree{root};
  for (std::size_t k = 0; k < tree.size(); ++k)
    for (auto [it, end] = children.equal_range(tree[k]); it != end; ++it) tree.push_back(it->second);
  return tree;
}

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
  resume();
  std::fclose(to_child_);
  char line[4096];
  while (std::fgets(line, sizeof line, from_child_)) std::fputs(line, log_);
  std::fclose(from_child_);
  std::fclose(log_);
  int status = 0;
  waitpid(pid_, &status, 0);
}

void PeerProcess::pause() {
  for (pid_t p : process_tree(pid_)) kill(p, SIGSTOP);
}

void PeerProcess::resume() {
  for (pid_t p : process_tree(pid_)) kill(p, SIGCONT);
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
